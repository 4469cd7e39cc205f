"""analysis/shields.py: the empirical threshold curves' limits, the Shields number and grain
Reynolds number of a run, and the threshold criteria on sweeps with a known answer."""
import numpy as np
import pytest

from analysis import reference, shields
from engines import units


def test_soulsby_whitehouse_limits():
    assert reference.soulsby_whitehouse(0.0) == pytest.approx(0.30)
    assert reference.soulsby_whitehouse(1.0) == pytest.approx(0.055, rel=1e-3)      # 1 m boulders
    d = np.logspace(-4.6, -3.4, 50)     # falls over fine sand (D* = 1 to 10), before its trough and the coarse rise
    assert reference.d_star(d[-1]) < 11 and np.all(np.diff(reference.soulsby_whitehouse(d)) < 0)


def test_guo_viscous_asymptote_and_minimum():
    small = np.array([1e-3, 1e-2])
    assert np.allclose(reference.guo(small) * small, np.exp(-1.7148), rtol=1e-3)   # slope -1
    r = np.logspace(0, 2, 400)
    theta = reference.guo(r)
    assert 5 < r[np.argmin(theta)] < 30 and 0.02 < theta.min() < 0.04            # the Shields curve's trough


@pytest.mark.parametrize("case_number,theta", [(2, 0.01), (5, 0.15), (5, 0.06)])
def test_a_runs_shields_number_and_grain_reynolds_number(case_number, theta):
    d = units.case(case_number).d
    c = units.case(case_number, u_star=units.u_star_for_shields(d, theta))
    assert c.shields == pytest.approx(theta, rel=1e-12)
    assert c.d_plus == pytest.approx(shields.grain_reynolds(theta, reference.d_star(d)), rel=1e-12)


def test_guos_threshold_for_grains_lies_on_guos_curve():
    for d in (1.5e-4, 2e-4, 1e-3):
        dstar = reference.d_star(d)
        theta = shields.guo_for_grains(dstar)
        assert theta == pytest.approx(float(reference.guo(shields.grain_reynolds(theta, dstar))), rel=1e-10)


def test_bracket_takes_the_last_switch_to_motion():
    theta = [0.01, 0.02, 0.04, 0.08]
    assert shields.bracket(theta, [True, False, True, True]) == (0.02, 0.04)
    assert shields.bracket(theta, [True] * 4) == (None, 0.01)
    assert shields.bracket(theta, [False] * 4) == (0.08, None)


def test_crossing_recovers_a_power_law_threshold():
    theta_c, n = 0.047, 3.0
    theta = np.array([0.01, 0.02, 0.035, 0.06, 0.1, 0.15])
    v = shields.V_SMALL * (theta / theta_c) ** n
    estimate, low, high = shields.crossing(theta, v)
    assert (low, high) == (0.035, 0.06) and estimate == pytest.approx(theta_c, rel=1e-12)
    v[2] = -1e-9                                              # a locked run below: the bracket's middle
    assert shields.crossing(theta, v)[0] == pytest.approx(np.sqrt(0.035 * 0.06))
    assert shields.crossing(theta, np.zeros(6))[0] is None


def test_the_study_reads_a_table_finds_each_threshold_and_draws_the_diagram(tmp_path):
    """Six synthetic runs per grain size: v_t+ = V_SMALL (theta / 0.047)^3, locked below 0.03."""
    from store import results
    from tests import synthetic
    from store.declare import Run
    root, runs = tmp_path / "results", []
    for case in (2, 5):
        d = units.case(case).d
        for theta in (0.01, 0.02, 0.035, 0.06, 0.1, 0.15):
            name = f"shields_case{case}_theta{theta:g}_coupled_seed1"
            c = units.case(case, u_star=units.u_star_for_shields(d, theta))
            v = shields.V_SMALL * (theta / 0.047) ** 3 if theta > 0.03 else -1e-6
            folder = synthetic.write_run(str(root), "shields", case, 3.6, v, name=name,
                                         params=dict(profile="coupled", preset="shields"))
            meta = results.read_json(f"{folder}/meta.json")
            results.write_json(f"{folder}/meta.json", dict(meta, case=dict(c.record())))
            runs.append(Run(name, dict(preset="shields")))
    runs.append(Run("shields_case5_theta0.2_coupled_seed1", dict(preset="shields")))   # never run
    text = shields.report(runs, str(root), str(tmp_path / "out"))["shields"]
    for d_mm in (0.15, 0.2):
        row = next(line for line in text.splitlines() if line.startswith(f"| {d_mm:g} | coupled | 6 |"))
        assert "| 0.02 to 0.035 |" in row and "0.047 (0.035 to 0.06)" in row
        # at 0.03 the power law's own 0.047 * 3^(1/3); at 0.003 between the locked run and the first moving one
        low_level, high_level = row.split(" | ")[6].split(" and ")
        assert high_level == f"{0.047 * 3 ** (1 / 3):.3g}" and 0.02 < float(low_level) <= 0.035
    assert "Not available (left out): shields_case5_theta0.2_coupled_seed1 (no results)." in text
    assert (tmp_path / "out" / "fig_shields.png").stat().st_size > 10000


def test_a_threshold_is_judged_inside_below_or_above_the_laminar_band():
    (source, _, _, theta, pm), = reference.LAMINAR_THRESHOLDS
    assert reference.laminar_verdict(theta - 2 * pm, theta - pm) == [(source, "overlaps")]     # touching counts
    assert reference.laminar_verdict(0.0, theta - 1.01 * pm) == [(source, "below")]
    assert reference.laminar_verdict(theta + 1.01 * pm, 1.0) == [(source, "above")]
    assert shields.laminar_text(None, 0.01) == "Ouriemi: below"                          # below the sweep's first run
    assert shields.laminar_text(None, None) == "-"
