"""The analysis choices (analysis/choices.py) and the robustness of the claims to them (analysis/robustness.py),
on synthetic runs built so that one choice reverses one verdict."""
import numpy as np
import pytest

from analysis import choices, claims, robustness
from store import stored
from tests import synthetic

P_PLUS = (0.36, 0.71, 1.4, 3.6, 7.1, 14.2)
PAPER = lambda p: 5.4e-3 * p ** 3 if p < 10 else 0.3 * 5.4e-3 * p ** 3   # noqa: E731


def beds(root, drifting_at=None, seeds=(1, 2, 3)):
    """The paper's law on three beds; with ``drifting_at``, one more run a bed at that P+, a hundred times above the
    law and still growing by half over its window: left out of the fit unless drifting runs are kept."""
    rng = np.random.default_rng(7)
    for seed in seeds:
        factor = 1 + 0.03 * rng.normal()
        for p in P_PLUS:
            synthetic.write_run(root, "quick", 5, p, factor * PAPER(p), bed_seed=seed, seed=seed)
        if drifting_at:
            synthetic.write_run(root, "quick", 5, drifting_at, 100 * PAPER(drifting_at), bed_seed=seed, seed=seed,
                                drift=0.5)
    return stored.load(f"{root}/quick", warn=None)[0]


def robust(runs, name):
    every = robustness.judged(lambda o: claims.judge(runs, o), claims.Ordinate())
    return every[claims.CLAIMS.index(name)]


PAPERS = "the paper's measure (every run, floored at its settling residual)"


def test_a_drifting_run_kept_reverses_the_exponent_and_only_the_choices_that_keep_it_are_named(tmp_path):
    runs = beds(str(tmp_path), drifting_at=0.5)
    n = robust(runs, "n (paper 3)")
    assert n.verdict == claims.AGREES
    assert n.reversals == ("drifting runs kept", PAPERS)       # the paper's measure counts every run
    assert n.mark == robustness.FRAGILE_MARK and n.holds == (7, 11)   # undecided under the trend test and after t+ = 40
    text = robustness.reversals([("synthetic", [n])], names=["n (paper 3)"])
    assert f"synthetic, n (paper 3): agrees under 7 of 11 choices; drifting runs kept; {PAPERS}: differs" in text


def test_without_the_drifting_run_the_exponent_holds_under_every_choice_that_decides_it(tmp_path):
    n = robust(beds(str(tmp_path)), "n (paper 3)")
    assert n.verdict == claims.AGREES and not n.reversals and n.mark == robustness.AGREES_MARK
    assert set(n.flips) <= {"the trend test", "window: after t+ = 40"}     # too short for them: undecided only
    assert dict(n.under)[PAPERS] == claims.AGREES
    assert all(dict(n.under)[f] == claims.UNDECIDED for f in n.flips)


def test_the_table_of_choices_counts_what_each_changes(tmp_path):
    runs = beds(str(tmp_path), drifting_at=0.5)
    rows = [("synthetic", robustness.judged(lambda o: claims.judge(runs, o), claims.Ordinate()))]
    table = robustness.by_choice(rows).splitlines()
    kept = next(line for line in table if line.startswith("| drifting runs kept |"))
    assert int(kept.split("|")[4]) >= 1                  # the exponent at least, agrees -> differs
    matrix = robustness.matrix(rows)
    assert matrix.splitlines()[2].split(" | ")[claims.CLAIMS.index("n (paper 3)") + 1] == robustness.FRAGILE_MARK


def test_a_run_too_short_for_the_trend_test_is_undecided_under_it(tmp_path):
    run = stored.load_run(synthetic.write_run(str(tmp_path), "quick", 5, 3.6, 1.0, duration=30.0, noise=0.01))[0]
    t, v = run.series["t_plus"], run.series["vt_plus"]
    assert choices.read(t, v, 20.0).state == "steady"                               # the 10 % rule
    assert choices.read(t, v, 20.0, choices.Choices(rule="test")).state == "drifting"  # 10 t+: two 5 t+ batches
    assert choices.read(t, v, 20.0, choices.Choices(window="after t+ = 40")).state == "drifting"


def test_the_fig5_floor_moves_the_break_onto_the_slices_above_it(tmp_path):
    run = stored.load_run(synthetic.write_run(str(tmp_path), "quick", 5, 3.6, 1.0, decay=(0.05, 0.02)))[0]
    h, v = claims.profiles.normalized(run)
    floor = 1e-3
    assert np.count_nonzero(v > floor) < np.count_nonzero(v > 0)
    assert claims.break_fraction(run, floor) == pytest.approx(0.2, abs=0.05)


def test_a_choice_outside_its_range_names_the_field():
    with pytest.raises(ValueError, match="rule: 'majority' not allowed"):
        choices.Choices(rule="majority")
    with pytest.raises(ValueError, match="window: 'all' not allowed"):
        choices.Choices(window="all")
