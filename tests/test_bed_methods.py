"""analysis.bed_methods on synthetic runs with a known answer: each method's ratio to the quick
bed of the same seed, and the mean over the seeds with its standard error."""
import numpy as np

from analysis import bed_methods
from store.declare import Run
from tests.synthetic import write_run

RUNS = [Run(f"soft_case5_P3.6_seed{seed}", dict(case=5, P_plus=3.6, preset="quicksoft", seed=seed)) for seed in (1, 2, 3)] + \
    [Run("long_case5_P3.6_seed1", dict(case=5, P_plus=3.6, preset="quicklong", seed=1))]


def test_ratios_to_the_quick_bed_of_the_same_seed(tmp_path):
    root = str(tmp_path / "results")
    quick = {1: 1.0, 2: 1.2, 3: 0.9}                 # bed-to-bed spread of the quick beds
    factor = {1: 1.10, 2: 1.04, 3: 1.16}             # each soft bed against its own seed's
    for seed, v in quick.items():
        write_run(root, "quick", 5, 3.6, v, bed_seed=seed)
        write_run(root, "quicksoft", 5, 3.6, v * factor[seed], bed_seed=seed, name=f"soft_case5_P3.6_seed{seed}")
    out, missing = bed_methods.rows(RUNS, root)
    assert missing == ["long_case5_P3.6_seed1 (no results)"]
    ratios = {r["seed"]: r["ratio"] for r in out}
    assert all(abs(ratios[s] - factor[s]) < 1e-4 for s in quick)     # the synthetic runs' own 1e-6 offset aside
    mean, se, n = bed_methods.summary(out)[("quicksoft", 3.6)]
    f = np.array(list(factor.values()))
    assert n == 3 and abs(mean - f.mean()) < 1e-4 and abs(se - f.std(ddof=1) / np.sqrt(3)) < 1e-4
    text = bed_methods.markdown(out, missing)
    assert "| quicksoft | 3.6 | 1.1 | 0.035 | 3 |" in text and "long_case5_P3.6_seed1 (no results)" in text
