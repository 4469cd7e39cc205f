"""Runs decided, not cut: a held run continues its committed run bit for bit (studies/decided.py), and no claim
takes a run whose state its criterion excludes (analysis/claims.py against the states analysis/steady.py gives
each run directly)."""
import re

import numpy as np
import pytest

from analysis import claims, held, steady
from store import paths
from studies import decided, findings, table1
from tests import synthetic


def committed_pairs():
    return [(c, h) for c, h, _ in held.pairs(decided.CONTINUED, decided.RUNS, paths.REFERENCE)
            if c is not None and h is not None]


def test_every_committed_held_run_starts_as_the_run_it_continues_bit_for_bit():
    pairs = committed_pairs()
    assert all(held.same_start(c, h) for c, h in pairs), [h.name for c, h in pairs if not held.same_start(c, h)]
    assert all(h.series["t_plus"][-1] >= decided.CAP_T_PLUS - 0.05 or h.meta.get("stopped_at_rest") for _, h in pairs)


def test_a_committed_held_run_ends_short_of_its_cap_only_where_its_bed_is_at_rest():
    for _, h in committed_pairs():
        if h.series["t_plus"][-1] < decided.CAP_T_PLUS - 0.05:
            assert held.rest_stop(h, decided.REST_FROM_T_PLUS) == pytest.approx(h.series["t_plus"][-1]), h.name


def test_same_start_holds_for_a_continuation_and_sees_one_sample_changed(tmp_path):
    from store import stored
    cut = stored.load_run(synthetic.write_run(str(tmp_path), "quick", 5, 1.4, 0.01, duration=30.0, name="cut"))[0]
    held_run = stored.load_run(synthetic.write_run(str(tmp_path), "quick", 5, 1.4, 0.01, duration=60.0, name="held"))[0]
    assert held_run.series["t_plus"].size > cut.series["t_plus"].size and held.same_start(cut, held_run)
    held_run.series["vt_plus"][5] = np.nextafter(held_run.series["vt_plus"][5], 1.0)
    assert not held.same_start(cut, held_run)


def test_a_stored_continuation_is_read_in_place_of_its_cut_run_unless_the_choice_says_otherwise(tmp_path):
    from analysis import choices
    from store import stored
    root = str(tmp_path)
    synthetic.write_run(root, "quick", 5, 1.4, 0.01, duration=30.0, drift=0.6, name="case5_P1.4_seed1")
    synthetic.write_run(root, "quick", 5, 1.4, 0.01, duration=300.0, name=held.held_name("quick", "case5_P1.4_seed1"))
    cut = stored.load_run(f"{root}/quick/runs/case5_P1.4_seed1")[0]
    [run] = held.with_continuations([cut], root)
    assert run.continued is not None and run.continued.series["t_plus"][-1] == 300.0
    assert claims.Ordinate().steady(run).state == "steady"
    assert claims.Ordinate(chosen=choices.Choices(continued=False)).steady(run).state == "drifting"
    assert held.with_continuations([cut], str(tmp_path / "elsewhere"))[0].continued is None


def direct_state(run, per_slip=False):
    run = run.continued or run                 # the claims read a run held longer where one is stored
    v = run.series["vt_plus"] / (claims.slip(run) if per_slip else 1.0)
    return steady.steady(run.series["t_plus"], v, run.meta["params"]["ramp_t_plus"]).state


def test_the_exponent_takes_exactly_the_runs_below_p10_that_are_steady():
    runs = findings.loaded(paths.REFERENCE, table1.RUNS)
    for per_slip in (False, True):
        law = claims.power_law(runs, claims.Ordinate(per_slip=per_slip))
        below = [r for r in runs if r.p_plus < 10]
        states = [direct_state(r, per_slip) for r in below]
        assert law.points == states.count("steady") and law.drifting == states.count("drifting")


def test_the_trend_switch_counts_only_beds_whose_two_runs_are_decided():
    runs = findings.loaded(paths.REFERENCE, table1.RUNS)
    claim = claims.switch(runs, claims.Ordinate())
    named = {int(s) for s in re.findall(r"seed (\d+):", claim.measured)}
    at = lambda p: {r.meta["params"]["seed"]: direct_state(r) for r in runs if r.p_plus == p}   # noqa: E731
    low, high = at(1.4), at(3.6)
    decided_beds = {b for b in set(low) & set(high) if "drifting" not in (low[b], high[b])}
    if len(decided_beds) >= 2:
        assert named == decided_beds
    else:
        assert claim.verdict == claims.UNDECIDED and not named


def test_a_held_run_ending_a_round_off_short_of_its_cap_gives_both_late_windows(tmp_path):
    from store import stored
    path = synthetic.write_run(str(tmp_path), "quick", 5, 7.1, 4.7, duration=300.0, name="held")
    run = stored.load_run(path)[0]
    run.series["t_plus"] = run.series["t_plus"] * (1.0 - 1e-11)     # as a run's t+ sums its steps
    windows = held.late_windows([run])
    assert list(windows) == ["held, 100-200 t+", "held, 200-300 t+"]
    assert all(abs(t[0] - a) < 0.5 and abs(t[-1] - b) < 0.5 for (t, _), (a, b) in zip(windows.values(), held.LATE_WINDOWS))


def test_a_window_the_test_flags_is_named_with_its_slope():
    rng = np.random.default_rng(3)
    t = np.arange(100.0, 200.0 + 1e-9, 0.1)
    noise = 0.001 * rng.normal(size=t.size)
    sets = {"set": {"flat": (t, 1.0 + noise), "falling": (t, 1.0 - 0.01 * (t - 100.0) / 100.0 + noise)}}
    line = held.flagged(sets)
    assert line.startswith("Windows the test flags: falling (-1 % over the window") and "flat" not in line
    assert held.flagged({"set": {"flat": (t, 1.0 + noise)}}) == "Windows the test flags: none."
