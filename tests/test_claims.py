"""The claims' criteria (analysis/claims.py) on synthetic runs with a known law: what agrees, what differs,
what stays undecided."""
import numpy as np
import pytest

from analysis import claims
from store import stored
from tests import synthetic

P_PLUS = (0.36, 0.71, 1.4, 3.6, 7.1, 14.2)
VT, SLIP = claims.Ordinate(), claims.Ordinate(per_slip=True)


def ensemble(root, law, seeds=(1, 2, 3), scatter=0.03, **kw):
    """Runs of v_t+ = law(P+) on three beds, each bed off by a few per cent; returns the loaded runs."""
    rng = np.random.default_rng(7)
    for seed in seeds:
        factor = 1 + scatter * rng.normal()
        for p in P_PLUS:
            synthetic.write_run(root, "quick", 5, p, factor * law(p), bed_seed=seed, seed=seed, **kw)
    runs, _ = stored.load(f"{root}/quick", warn=None)
    return runs


def test_the_papers_law_agrees_with_every_fig4_claim(tmp_path):
    runs = ensemble(str(tmp_path), lambda p: 5.4e-3 * p ** 3 if p < 10 else 0.3 * 5.4e-3 * p ** 3)
    law = claims.power_law(runs, VT)
    assert law.n_interval[0] < 3 < law.n_interval[1] and law.n_interval[1] - law.n_interval[0] < 0.5
    verdicts = [c.verdict for c in claims.judge(runs, VT)]
    assert verdicts[:4] == [claims.AGREES] * 4                  # 0.25 at 3.6, n = 3, C, falls off
    assert claims.decades(runs, VT)[1] == pytest.approx(np.log10(0.3 * (14.2 / 0.36) ** 3), abs=0.05)


def test_a_law_five_times_faster_with_slope_four_differs_and_per_slip_it_agrees(tmp_path):
    runs = ensemble(str(tmp_path), lambda p: 1.25 * (p / 3.6) ** 4)          # 1.25 at 3.6: five times 0.25
    assert claims.value_at(runs, VT).verdict == claims.DIFFERS and claims.exponent(claims.power_law(runs, VT)).verdict \
        == claims.DIFFERS
    per_slip = claims.power_law(runs, SLIP)                 # v/u0 = v/P+: the slope one lower
    assert per_slip.n == pytest.approx(3.0, abs=0.05)
    assert claims.value_at(runs, SLIP).verdict == claims.AGREES                # 1.25 / 3.6 = 0.35


def test_a_drifting_window_leaves_the_claim_undecided_and_the_run_out_of_the_fit(tmp_path):
    runs = ensemble(str(tmp_path), lambda p: 5.4e-3 * p ** 3, drift=0.6)
    assert all(VT.steady(r).state == "drifting" for r in runs if r.p_plus > 1)
    assert claims.value_at(runs, VT).verdict == claims.UNDECIDED
    assert claims.exponent(claims.power_law(runs, VT)).verdict == claims.UNDECIDED


def test_the_trend_switch_needs_a_falling_run_below_and_a_rising_one_above(tmp_path):
    runs = ensemble(str(tmp_path), lambda p: 5.4e-3 * p ** 3, initial=0.05)   # 1.4 ends at 0.015, below 0.05
    assert claims.switch(runs, VT).verdict == claims.AGREES
    rising = ensemble(str(tmp_path / "b"), lambda p: 5.4e-3 * p ** 3)
    assert claims.switch(rising, VT).verdict == claims.DIFFERS


def test_the_profile_claims_find_the_break_and_say_when_the_bed_is_too_shallow(tmp_path):
    runs = ensemble(str(tmp_path), lambda p: 5.4e-3 * p ** 3, break_fraction=0.2, bed_depth=30.0)
    assert claims.slope_break(runs).verdict == claims.AGREES
    deep = ensemble(str(tmp_path / "b"), lambda p: 5.4e-3 * p ** 3, break_fraction=0.6)
    assert claims.slope_break(deep).verdict == claims.DIFFERS
    shallow = ensemble(str(tmp_path / "c"), lambda p: 5.4e-3 * p ** 3, bed_depth=15.0)
    assert claims.stop_height(shallow).verdict == claims.NOT_TESTABLE


def test_the_cross_case_scatter_is_judged_in_decades(tmp_path):
    collapsed = [synthetic.write_run(str(tmp_path), "study", c, 3.6, 0.25 * (1 + 0.1 * c)) for c in range(1, 7)]
    apart = [synthetic.write_run(str(tmp_path / "b"), "study", c, 3.6, 0.25 * 1.5 ** c) for c in range(1, 7)]
    load = lambda folders: [stored.load_run(f)[0] for f in folders]
    assert claims.collapse(load(collapsed), VT, 3.0).verdict == claims.AGREES
    assert claims.collapse(load(apart), VT, 3.0).verdict == claims.DIFFERS
    assert claims.collapse([], VT, 3.0).verdict == claims.UNDECIDED
    assert claims.collapse(load(collapsed)[:4], VT, 3.0).verdict == claims.UNDECIDED      # a case to come may widen it
    assert claims.collapse(load(apart)[:4], VT, 3.0).verdict == claims.DIFFERS            # past the edge already


def test_a_scatter_just_past_the_edge_reads_past_it(tmp_path):
    """A factor 1.998 is 0.3006 decades: past the 0.3 fixed before the runs, and its text says so."""
    runs = [stored.load_run(synthetic.write_run(str(tmp_path), "study", c, 3.6, v))[0]
            for c, v in ((1, 0.5), (2, 0.999), (3, 0.7))]
    claim = claims.collapse(runs, VT, 3.0)
    assert claim.verdict == claims.DIFFERS and claim.measured.startswith("0.301 decades over 3 of the 6 cases")


def test_a_case_with_several_beds_counts_with_their_mean(tmp_path):
    """Case 1 on two beds at 0.5 and 1.5 (mean 1.0), case 2 on one at 2.0: 0.301 decades, not the 0.602 of its
    slowest bed; the claim carries its number and says how many beds a case."""
    runs = [stored.load_run(synthetic.write_run(str(tmp_path), "study", c, 3.6, v, bed_seed=seed))[0]
            for c, v, seed in ((1, 0.5, 1), (1, 1.5, 2), (2, 2.0, 1))]
    claim = claims.collapse(runs, VT, 3.0)
    assert claim.value == pytest.approx(np.log10(2.0), abs=1e-3)
    assert claim.over == "2 of the 6 cases, 1-2 beds a case" and claim.verdict == claims.DIFFERS


def test_the_decades_name_their_least_value_and_how_many_beds_resolve_it(tmp_path):
    for seed in (1, 2, 3):
        for p in (1.4, 3.6, 7.1):
            synthetic.write_run(str(tmp_path), "quick", 5, p, 5.4e-3 * p ** 3, bed_seed=seed, seed=seed)
        synthetic.write_run(str(tmp_path), "quick", 5, 0.71, 1e-4 if seed == 2 else 0.0, bed_seed=seed, seed=seed)
    runs, _ = stored.load(f"{tmp_path}/quick", warn=None)
    claim, span = claims.decades(runs, VT)
    assert span == pytest.approx(np.log10(5.4e-3 * 7.1 ** 3 / 1e-4), abs=0.02)     # the one creeping bed alone
    assert claim.measured.endswith("(the least 0.0001 at P+ = 0.71, resolved on 1 of 3 beds)")
