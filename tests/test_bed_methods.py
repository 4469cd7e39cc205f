"""analysis.bed_methods on synthetic runs with a known answer: each method's ratio to the quick
bed of the same seed, and the mean over the seeds with its standard error."""
import numpy as np

from analysis import bed_methods
from tests.synthetic import write_run

TABLE = """description case P_plus preset seed duration_t_plus ramp_t_plus
soft_case5_P3.6_seed1 5 3.6 'quicksoft' 1 40 20
soft_case5_P3.6_seed2 5 3.6 'quicksoft' 2 40 20
soft_case5_P3.6_seed3 5 3.6 'quicksoft' 3 40 20
long_case5_P3.6_seed1 5 3.6 'quicklong' 1 40 20
"""


def test_ratios_to_the_quick_bed_of_the_same_seed(tmp_path):
    table = tmp_path / "settling.table"
    table.write_text(TABLE)
    root = str(tmp_path / "results")
    quick = {1: 1.0, 2: 1.2, 3: 0.9}                 # bed-to-bed spread of the quick beds
    factor = {1: 1.10, 2: 1.04, 3: 1.16}             # each soft bed against its own seed's
    for seed, v in quick.items():
        write_run(root, "quick", 5, 3.6, v, bed_seed=seed)
        write_run(root, "quicksoft", 5, 3.6, v * factor[seed], bed_seed=seed, name=f"soft_case5_P3.6_seed{seed}")
    out, missing = bed_methods.rows(root, str(table))
    assert missing == ["long_case5_P3.6_seed1 (no results)"]
    ratios = {r["seed"]: r["ratio"] for r in out}
    assert all(abs(ratios[s] - factor[s]) < 1e-4 for s in quick)     # the synthetic runs' own 1e-6 offset aside
    mean, se, n = bed_methods.summary(out)[("quicksoft", 3.6)]
    f = np.array(list(factor.values()))
    assert n == 3 and abs(mean - f.mean()) < 1e-4 and abs(se - f.std(ddof=1) / np.sqrt(3)) < 1e-4
    text = bed_methods.markdown(out, missing, [])
    assert "| quicksoft | 3.6 | 1.1 | 0.035 | 3 |" in text and "long_case5_P3.6_seed1 (no results)" in text
