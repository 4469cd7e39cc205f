"""The onset study's analysis (analysis/onset.py) on synthetic runs whose crossings are known."""
import numpy as np

from analysis import onset
import studies.onset
from store import paths
from store.stored import StoredRun

D, NU, G, S = 2e-4, 1e-6, 9.81, 2.65


def bed(theta, seed, rate, duration=60.0):
    """A run at ``theta`` whose net crossing count grows at ``rate`` grains a t+ after the 20 t+ ramp."""
    T = np.arange(0.0, duration + 1e-4, 0.1)
    u_star = np.sqrt(theta * (S - 1) * G * D)
    crossed = np.floor(rate * np.clip(T - 20.0, 0, None))
    vt = 1e-3 * rate * (1 - np.exp(-np.clip(T - 20.0, 0, None))) + 1e-9
    case = dict(d=D, d_plus=u_star * D / NU, shields_of_u_star=theta, time_unit_s=NU / u_star ** 2,
                rho_grain=S * 1000.0, rho_fluid=1000.0, gravity=G)
    return StoredRun(f"theta{theta:g}_seed{seed}", dict(case=case, cell_m=[2e-3, 1.2e-3, 1e-2],
                                                  params=dict(seed=seed, duration_t_plus=duration, ramp_t_plus=20.0)),
               dict(t_plus=T, vt_plus=vt, n_crossed=crossed), {})


def test_a_bed_moves_when_three_grains_cross_and_its_flux_is_the_einstein_number():
    moving, still = onset.run_row(bed(0.06, 1, 0.25)), onset.run_row(bed(0.06, 2, 0.04))
    assert moving["crossed"] == 10 and moving["moved"]
    assert still["crossed"] == 1 and not still["moved"]
    seconds = 40.0 * NU / (0.06 * (S - 1) * G * D)
    expected = 10 * np.pi * D ** 3 / 6 / (1.2e-3 * seconds) / np.sqrt((S - 1) * G * D ** 3)
    assert np.isclose(moving["q_star"], expected, rtol=1e-12) and moving["observe_t_plus"] == 40.0
    assert np.isclose(still["q_star"], 0.1 * moving["q_star"], rtol=1e-12)


def sweep():
    """Three beds at each theta: none move at 0.04, one at 0.05, all from 0.06."""
    rates = {0.04: (0.0, 0.02, 0.04), 0.05: (0.0, 0.2, 0.0), 0.06: (0.2, 0.3, 0.1), 0.08: (1.0, 0.8, 0.5)}
    return [onset.run_row(bed(theta, k + 1, r)) for theta, beds in rates.items() for k, r in enumerate(beds)]


def test_the_interval_runs_from_no_bed_moving_to_every_bed_moving_and_the_table_says_so():
    rows = sweep()
    assert onset.intervals(rows) == {0.2: (0.04, 0.06)}
    text = onset.markdown(rows, ["onset_x (no results)"])
    assert "| 0.2 | 0.05 |" in text and "1 of 3" in text and "| 0.2 | 0.04 to 0.06 |" in text
    assert "Ouriemi: below" in text and "onset_x (no results)" in text


def test_the_figure_fills_a_theta_where_every_bed_moved_and_leaves_it_open_where_none_did():
    fig = onset.figure(sweep())
    marks = {round(line.get_ydata()[0], 6): line for line in fig.axes[0].lines
             if line.get_marker() == "s" and len(line.get_ydata()) == 1}
    assert sorted(marks) == [0.04, 0.05, 0.06, 0.08]
    assert marks[0.04].get_markerfacecolor() == "none" and marks[0.08].get_markerfacecolor() != "none"
    assert marks[0.05].get_fillstyle() == "bottom"


def test_a_longer_watch_counts_the_grains_that_cross_after_its_first_40_t_plus():
    """A creep of one grain in 40 t+ is at rest by the 40 t+ criterion and moving over 300 t+."""
    short, watched = onset.run_row(bed(0.06, 1, 0.025)), onset.run_row(bed(0.06, 1, 0.025, duration=320.0))
    assert short["crossed"] == watched["crossed_first"] == 1 and not short["moved"]
    assert watched["crossed"] == 7 and watched["moved"] and watched["observe_t_plus"] == 300.0
    text = onset.watch_markdown([watched], [short, onset.run_row(bed(0.06, 2, 0.0))])
    assert "| 0.2 | 0.06 | 1 | 1 (1) | 7 | yes |" in text
    assert "Held 7.5 times longer (300 t+)" in text
    assert "0.2 mm at theta = 0.06 (1.5 s), 1 of 1 (in their 40 t+ runs, 0 of 1)" in text


def test_the_watch_holds_the_thetas_where_the_onset_is_open():
    assert onset.to_watch(sweep()) == {0.2: (0.04, 0.05)}
    every = [r for r in sweep() if r["theta"] >= 0.06]
    assert onset.to_watch(every) == {}                                  # every bed moved at every theta: none open


def test_a_watch_that_sets_the_open_thetas_moving_lowers_the_onset_interval_and_one_that_does_not_keeps_it():
    short = sweep()
    creeping = [onset.run_row(bed(theta, k, 0.02, duration=320.0)) for theta in (0.04, 0.05) for k in (1, 2, 3)]
    assert onset.watched_intervals(creeping, short) == {0.2: (None, 0.04)}
    still = [onset.run_row(bed(theta, k, 0.0, duration=320.0)) for theta in (0.04, 0.05) for k in (1, 2, 3)]
    assert onset.watched_intervals(still, short) == {0.2: (0.05, 0.06)}
    assert "The onset interval over the watch: 0.2 mm 0.05 to 0.06 (40 t+: 0.04 to 0.06)." in \
        onset.watch_summary(still, short)
    assert "Of the watched beds at rest in their 40 t+ runs, 0 of 5 moved within the 300 t+." in \
        onset.watch_summary(still, short)
    assert "Of the watched beds at rest in their 40 t+ runs, 5 of 5 moved" in onset.watch_summary(creeping, short)


def test_a_theta_watched_on_only_some_of_its_beds_stands_by_its_40_t_plus_runs():
    short = sweep()
    still = [onset.run_row(bed(0.04, k, 0.0, duration=320.0)) for k in (1, 2, 3)]
    one_creeping = [onset.run_row(bed(0.05, 1, 0.02, duration=320.0))]      # 1 of the 3 beds at 0.05 watched
    assert onset.watched_intervals(still + one_creeping, short) == {0.2: (0.04, 0.06)}
    assert onset.watched_intervals(one_creeping, short) == {}
    assert "no size watched on every bed of a theta yet" in onset.watch_summary(one_creeping, short)


def test_the_figure_sets_the_interval_over_the_watch_dashed_beside_the_40_t_plus_one():
    still = [onset.run_row(bed(theta, k, 0.0, duration=320.0)) for theta in (0.04, 0.05) for k in (1, 2, 3)]
    ax = onset.figure(sweep(), still).axes[0]
    bars = {c.get_label(): c for c in ax.containers}
    spans = {label: tuple(np.round(np.sort(bar.lines[2][0].get_segments()[0][:, 1]), 6)) for label, bar in bars.items()}
    assert spans == {"onset in 40 t+, d = 0.2 mm": (0.04, 0.06), "onset in 300 t+, d = 0.2 mm": (0.05, 0.06)}
    assert bars["onset in 300 t+, d = 0.2 mm"].lines[2][0].get_linestyle()[0][1] is not None      # dashed
    assert bars["onset in 40 t+, d = 0.2 mm"].lines[2][0].get_linestyle()[0][1] is None           # solid


def _watch_by_size(watch):
    return {(d_mm or {2: 0.15, 5: 0.2}[c]): set(thetas) for (c, d_mm), thetas in watch.items()}


def _rule_on(runs):
    beds = onset.rows(runs, paths.REFERENCE)[0]
    return {round(d, 6): {float(f"{t:.3g}") for t in thetas} for d, thetas in onset.to_watch(beds).items()}  # theta from u*


def test_the_declared_watch_is_the_rule_applied_to_the_committed_40_t_plus_runs_of_its_grid():
    assert _rule_on(studies.onset.GRID_RUNS) == _watch_by_size(studies.onset.WATCH)


def test_the_finer_watch_holds_what_the_rule_adds_once_the_finer_grid_ran():
    first, rule = _watch_by_size(studies.onset.WATCH), _rule_on(studies.onset.RUNS)
    assert {d: thetas - first.get(d, set()) for d, thetas in rule.items()} == _watch_by_size(studies.onset.WATCH_FINER)
