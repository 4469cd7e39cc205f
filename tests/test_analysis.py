"""Analysis on synthetic results with known answers (no YADE)."""
import io
import os

import numpy as np
import pytest

from analysis import profiles, report, steady
from store import stored
from store.declare import Run
from studies import figures_of_the_paper
from tests import synthetic


def test_steady_value_of_a_relaxing_signal():
    t = np.arange(0, 60.01, 0.1)
    rng = np.random.default_rng(2)
    v = 0.3 * (1 - np.exp(-t / 4)) + 0.01 * rng.normal(size=t.size)
    s = steady.steady(t, v, ramp_t_plus=20)
    assert s.start == pytest.approx(40.0)                     # last third, after the ramp
    assert s.value == pytest.approx(0.3, abs=3 * s.stderr + 1e-3)
    assert s.spread == pytest.approx(0.01, rel=0.2)
    assert s.trend == "rising"
    falling = steady.steady(t, 0.05 * np.exp(-t / 3) + 1e-4, ramp_t_plus=20)
    assert falling.trend == "falling"


def test_motion_is_resolved_only_above_its_noise_and_its_settling_residual():
    t = np.arange(0, 60.01, 0.1)
    creep = np.where(t <= 1, 3e-6, 2.8e-12 * (1 + 1e-3 * np.sin(t)))   # a locked bed's steady creep
    s = steady.steady(t, creep, ramp_t_plus=20)
    assert s.value > 2 * s.stderr and s.trend == "falling" and not s.resolved
    moving = steady.steady(t, np.where(t <= 1, 3e-6, 0.5 + 1e-3 * np.sin(t)), ramp_t_plus=20)
    assert moving.resolved
    noise = steady.steady(t, 1e-9 * np.random.default_rng(3).normal(size=t.size), ramp_t_plus=20)
    assert not noise.resolved


def test_steady_window_never_starts_inside_the_ramp():
    t = np.arange(0, 24.01, 0.1)
    assert steady.steady(t, np.ones_like(t), ramp_t_plus=20).start == pytest.approx(20.0)
    with pytest.raises(ValueError, match="steady"):
        steady.steady(t[t < 19], np.ones((t < 19).sum()), ramp_t_plus=20)


def test_fig5_normalisation_and_slope_change(tmp_path):
    synthetic.write_run(str(tmp_path), "x", 5, 3.6, 0.25, bed_depth=30.0, break_fraction=0.2)
    run = stored.load(str(tmp_path / "x"))[0][0]
    h, v = profiles.normalized(run)
    assert h.max() <= 1 and h.min() > 0
    # height is (y+ + H+)/H+ and the velocity is divided by u0+ = P+
    y = run.profiles["y_plus"]
    i = np.argmin(np.abs(y + 3.25))
    assert (y[i] + 30) / 30 in h
    assert v[np.argmin(np.abs(h - (y[i] + 30) / 30))] == pytest.approx(run.profiles["v_plus_mean"][i] / 3.6)
    h_break, depth, s_up, s_low = profiles.slope_change(h, v)
    assert depth == pytest.approx(0.2, abs=0.02)
    assert s_up == pytest.approx(1 / 0.05, rel=0.03) and s_low == pytest.approx(1 / 0.5, rel=0.05)


def test_vanish_height():
    h = np.arange(0.5, 30, 1.0)
    v = np.where(h < 20, 1e-4, 1.0)
    assert profiles.vanish_height(h, v, u0_plus=3.6) == pytest.approx(19.5)
    assert profiles.vanish_height(h, np.ones_like(h), u0_plus=3.6) == 0.0


def test_incomplete_runs_are_left_out_by_name(tmp_path):
    root = str(tmp_path)
    synthetic.write_run(root, "x", 5, 3.6, 0.25)
    synthetic.write_run(root, "x", 5, 7.1, 2.0, status="running")
    synthetic.write_run(root, "x", 5, 1.4, 0.01, status="failed: blow-up at t+ = 3")
    warn = io.StringIO()
    runs, skipped = stored.load(os.path.join(root, "x"), warn=warn)
    assert [r.p_plus for r in runs] == [3.6]
    assert len(skipped) == 2 and "case5_P7.1_seed1 (running)" in warn.getvalue()
    assert "case5_P1.4_seed1" in warn.getvalue()


def test_the_papers_figures_report_and_table1(tmp_path):
    root = str(tmp_path)
    for case in (4, 5):
        for p in (0.36, 0.71, 1.4, 3.6, 7.1, 14.2):
            synthetic.write_run(root, "s", case, p, 5e-3 * p ** 3, noise=0.02, seed=int(10 * p) + case)
    synthetic.write_run(root, "s", 6, 3.6, 0.2, status="running")
    out = tmp_path / "out"
    blocks = figures_of_the_paper.make("s", synthetic.declared(root, "s"), root, str(out))
    for name in ("fig3", "fig4", "fig5", "fig6", "fig7"):
        assert (out / f"{name}.png").stat().st_size > 10000 and (out / f"{name}.pdf").exists()
    text = blocks["report"]
    assert "case6_P3.6_seed1 (running)" in text
    assert "| 3.0" in text or "| 2.9" in text        # n of the fit, judged: the law is v = 5e-3 P+^3
    assert "| 5 | 3.6 |" in text
    assert (out / "table1.csv").read_text().count("\n") == 7 and "| 5 |" in blocks["table1"]


def test_the_papers_figures_without_runs_say_so(tmp_path):
    assert figures_of_the_paper.make("none", [], str(tmp_path), str(tmp_path))["report"] == "No complete run yet."


def test_ensemble_fit_includes_bed_to_bed_scatter(tmp_path):
    # given three beds per P+ whose steady values scatter by a factor exp(+-0.3) around 5e-3 P^3
    root = str(tmp_path)
    factors = {1: np.exp(-0.3), 2: 1.0, 3: np.exp(0.3)}
    for bed, f in factors.items():
        for p in (0.71, 1.4, 3.6, 7.1):
            synthetic.write_run(root, "e", 5, p, f * 5e-3 * p ** 3, seed=int(10 * p) + bed, bed_seed=bed)
    runs, _ = stored.load(os.path.join(root, "e"))
    from analysis import claims, figures
    points = figures.by_point(runs, 5)
    assert [len(v) for v in points.values()] == [3, 3, 3, 3]
    verdict = claims.exponent(claims.power_law(runs, claims.Ordinate()))
    assert "12 runs" in verdict.measured and verdict.verdict == "agrees"
    single = [r for r in runs if r.meta["params"]["seed"] == 2]
    wide, narrow = claims.power_law(runs, claims.Ordinate()), claims.power_law(single, claims.Ordinate())
    assert wide.n_interval[1] - wide.n_interval[0] > 0.05 > 5 * (narrow.n_interval[1] - narrow.n_interval[0])
    assert "3 beds" in claims.value_at(runs, claims.Ordinate()).measured
    assert claims.value_at(single, claims.Ordinate()).measured.endswith("(1 bed: no interval)")   # not "x to x"
    assert len(figures.first_bed(runs)) == 4


def test_sensitivity_ratios_against_the_base_run(tmp_path):
    from analysis import sensitivity
    root = str(tmp_path)
    runs = []
    for name, preset, factor in (("base", "quick", 1.0), ("lift0", "quick", 0.25), ("wide", "cell20", 1.5)):
        for p in (1.4, 3.6):
            desc = f"sens_{name}_case5_P{p:g}_seed1"
            runs.append(Run(desc, dict(case=5, P_plus=p, preset=preset, seed=1, lift=0 if name == "lift0" else 1)))
            synthetic.write_run(root, preset, 5, p, factor * 5e-3 * p ** 3, name=desc, seed=int(10 * p))
    out, missing = sensitivity.rows(runs, root)
    assert not missing and len(out) == 4                       # base lines are not compared with themselves
    ratio = {(r["variant"], r["p_plus"]): r["ratio"] for r in out}
    assert ratio[("lift0", 3.6)] == pytest.approx(0.25, rel=0.02)
    assert ratio[("wide", 1.4)] == pytest.approx(1.5, rel=0.02)
    text = sensitivity.markdown(out, missing)
    assert "| lift0 | 3.6 |" in text and "| no |" in text.replace(" (not resolved)", "")
    assert ("2 of 4 ratios lie within a factor 2 of the base run; outside it: lift0 at P+ = 1.4 (0.25" in text
            and ", lift0 at P+ = 3.6 (0.25" in text)
    assert "| lift0 | 3.6 |" in sensitivity.report(runs, root, str(tmp_path / "out"))["sensitivity"]
    assert (tmp_path / "out" / "fig_sensitivity.png").exists()


def test_decades_span_only_resolved_motion(tmp_path):
    # a locked run (constant settling residual, no rise) must not stretch the span
    root = str(tmp_path)
    for p in (1.4, 3.6, 7.1):
        synthetic.write_run(root, "d", 5, p, 5e-3 * p ** 3, seed=int(10 * p))
    synthetic.write_run(root, "d", 5, 0.71, 0.0)
    runs, _ = stored.load(os.path.join(root, "d"))
    from analysis import claims
    claim, span = claims.decades(runs, claims.Ordinate())
    assert span == pytest.approx(3 * np.log10(7.1 / 1.4), rel=1e-3) and claim.verdict == "differs"


def _runs_of(root, specs):
    """Complete synthetic runs of (case, d+, P+, steady v_t+) specs, loaded."""
    for case, d_plus, p, v in specs:
        synthetic.write_run(root, "study", case, p, v, d_plus=d_plus)
    return stored.load(os.path.join(root, "study"))[0]


def test_collapse_on_p_plus_is_tested_on_the_cases_at_exactly_3_6(tmp_path):
    from analysis import claims
    vt = claims.Ordinate()
    same = _runs_of(str(tmp_path / "a"), [(1, 1.8, 3.6, 1.0), (2, 1.3, 3.6, 1.1)])
    assert claims.collapse(same, vt, 2.0).verdict == "undecided"           # two of the six cases run
    six = _runs_of(str(tmp_path / "c"), [(c, 1.8, 3.6, 1.0 + 0.1 * c) for c in range(1, 7)] + [(5, 2.2, 1.4, 0.1)])
    assert claims.collapse(six, vt, 2.0).verdict == "agrees"
    apart = _runs_of(str(tmp_path / "b"), [(1, 1.8, 3.6, 1.0), (2, 1.3, 3.6, 2.5), (5, 2.2, 1.4, 0.1)])
    assert claims.collapse(apart, vt, 2.0).verdict == "differs"
    assert claims.collapse(apart[:1], vt, 2.0).verdict == "undecided"


def test_collapse_table_compares_v_over_u0_at_one_p_over_d(tmp_path):
    # the same P/d = 1.64 at d+ = 2.2 and 1.3: P+ = 3.6 and 2.13; v/u0 = 0.3 in both
    runs = _runs_of(str(tmp_path), [(5, 2.2, 3.6, 1.08), (2, 1.3, 2.132, 0.6396)])
    row = next(line for line in report.collapse_table(runs).splitlines() if line.startswith("| 1.6 |"))
    assert row == "| 1.6 | 2.132, 0.299 | 3.6, 0.299 | 1.00 | 1.69 |"


def test_trend_switch_in_every_case_at_case_5s_p_over_d(tmp_path):
    locked = -1e-6                       # relaxes from the 1e-6 settling residual to ~0: falling
    specs = [(5, 2.2, 0.71, locked), (5, 2.2, 1.4, locked), (5, 2.2, 3.6, 1.0), (2, 1.3, 0.83, locked), (2, 1.3, 2.13, 0.6)]
    text, verdict = report.claim_threshold(_runs_of(str(tmp_path / "a"), specs))
    assert verdict == "agrees" and text == "case 2: falling to 0.83, rising from 2.13; case 5: falling to 1.4, rising from 3.6"
    specs[-1] = (2, 1.3, 2.13, locked)   # case 2 still falling at Case 5's switch P/d
    text, verdict = report.claim_threshold(_runs_of(str(tmp_path / "b"), specs))
    assert verdict == "differs" and text.startswith("case 2: falling to 2.13;")
