"""analysis/surface.py: the highest sphere above the mean top against cell area, extrapolated
by the generalized Pareto tail of the column tops; on synthetic beds with a known answer."""
import numpy as np
import pytest

from analysis import surface
from store import results
from engines import measures, units


def test_column_tops_give_both_bed_surfaces():
    rng = np.random.default_rng(3)
    x, y, z = rng.uniform(0, 10, 500), rng.uniform(0, 6, 500), rng.uniform(0, 5, 500)
    r = np.full(500, 0.5)
    tops = measures.column_tops(x, y, z, r, 10.0, 6.0)
    assert tops.size == 60 and tops.max() == measures.bed_surface(x, y, z, r, 10, 6, "max")
    assert tops.mean() == measures.bed_surface(x, y, z, r, 10, 6, "mean_top")


@pytest.mark.parametrize("n", [100, 8264])
def test_a_bounded_tail_is_extrapolated_to_its_end(n):
    """Uniform column tops on [-0.5, 0.5] d: a generalized Pareto tail of shape -1; the median
    highest of n is 0.5 - (1 - 0.5^(1/n))."""
    rng = np.random.default_rng(1)
    groups = [rng.uniform(-0.5, 0.5, 240) for _ in range(20)]
    median, spread, boot = surface.predict(groups, n, resamples=20)
    exact = 0.5 - (1 - 0.5 ** (1 / n))
    assert median == pytest.approx(exact, abs=0.01) and spread[0] <= median <= spread[1] and boot[0] <= median <= boot[1]
    assert surface.tail_fit(np.concatenate(groups))[1] == pytest.approx(-1.0, abs=0.15)


def test_an_exponential_tail_grows_as_log_n():
    """Exponential column tops (shape 0): the median highest of n is -ln(1 - 0.5^(1/n)) - 1."""
    rng = np.random.default_rng(2)
    groups = [rng.exponential(1.0, 500) - 1.0 for _ in range(40)]
    for n in (60, 8264):
        exact = -np.log(1 - 0.5 ** (1 / n)) - 1.0
        assert surface.predict(groups, n, resamples=2)[0] == pytest.approx(exact, rel=0.1)


def test_too_few_columns_for_the_tail_are_refused():
    fit = surface.tail_fit(np.random.default_rng(0).uniform(-0.5, 0.5, 1000))
    with pytest.raises(ValueError, match="too few"):
        surface.highest_quantile(fit, 2)


def _bed(root, preset, name, length_d, width_d, tops_d, d=2e-4, case=5):
    folder = root / preset / "beds" / name
    folder.mkdir(parents=True)
    c = units.case(case)
    results.write_json(str(folder / "bed.json"), dict(case=dict(case=case, convention="u_star", d=d, u_star=c.u_star,
                                                                 d_plus=c.d_plus), cell_m=[length_d * d, width_d * d, 1.0]))
    results.write_csv(str(folder / "surface.csv"), ("top_m",), [(t * d,) for t in tops_d])


def test_the_report_reads_beds_and_checks_the_largest(tmp_path, monkeypatch):
    monkeypatch.setattr(surface, "BOOTSTRAP", 20)
    rng = np.random.default_rng(4)
    for k in range(4):
        _bed(tmp_path, "quick", f"case5_seed{k}", 10, 6, 3 + rng.uniform(-0.5, 0.5, 60))
    _bed(tmp_path, "cell20", "case5_seed1", 20, 12, 3 + rng.uniform(-0.5, 0.5, 240))
    _bed(tmp_path, "shields", "case5_ustar0.02_seed1", 10, 6, 9 + rng.uniform(-5, 5, 60))   # another u*: left out
    (tmp_path / "shields" / "beds" / "case5_ustar0.02_seed1" / "bed.json").write_text(
        (tmp_path / "shields" / "beds" / "case5_ustar0.02_seed1" / "bed.json").read_text().replace('"u_star": 0.011', '"u_star": 0.02'))
    text = surface.report(str(tmp_path), str(tmp_path / "out"))["surface"]
    assert "| cell20/case5_seed1 | 240 | 240 |" in text and "shields" not in text
    assert "Check, fitted without the largest beds (cell20/case5_seed1, 240 columns each)" in text
    assert (tmp_path / "out" / "fig_surface.png").exists()
    assert "the tail fit needs two or more" in surface.report(str(tmp_path / "none"), str(tmp_path / "out"))["surface"]


def test_each_set_of_grains_counts_once(tmp_path):
    """A bitwise copy of a bed is named beside it, not pooled twice; a derived bed is left out."""
    tops = 3 + np.random.default_rng(2).uniform(-0.5, 0.5, 60)
    _bed(tmp_path, "quick", "case5_seed1", 10, 6, tops)
    _bed(tmp_path, "contacts", "case5_seed1", 10, 6, tops)
    _bed(tmp_path, "contacts", "case5_E10_seed1", 10, 6, tops - 0.01)
    record = tmp_path / "contacts" / "beds" / "case5_E10_seed1" / "bed.json"
    results.write_json(str(record), dict(results.read_json(str(record)), derived_from=dict(folder="x")))
    found = surface.beds(str(tmp_path))
    assert [name for name, _, _ in found] == ["contacts/case5_seed1 = quick/case5_seed1"]
    assert np.allclose(found[0][2], tops - tops.mean())
