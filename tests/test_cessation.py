"""The cessation study's analysis (analysis/cessation.py) on synthetic staircases whose crossings are known,
and its hysteresis against the onset study's interval."""
import numpy as np
import pytest

from analysis import cessation, onset
from engines import profile
from store.stored import StoredRun
from tests.test_onset import bed as onset_bed, D, NU, G, S

RAMP, STEP = 20.0, 50.0


def staircase(seed, counts, theta0=0.08, step_theta=0.01):
    """A cessation run whose net crossings grow evenly, by counts[k] grains over the k-th step's observation
    window (its last 40 t+ of its own u*: 40 / (1 - k f) t+ of theta0's), theta0 - k step_theta."""
    fraction = step_theta / theta0
    ends = profile.step_ends(RAMP, fraction, STEP)[:len(counts)]
    last = np.ceil(ends[-1] * 10 - 1e-6) / 10                  # the run's end on its 0.1 t+ sampling grid
    t = np.arange(0.0, last + 0.05, 0.1)
    k = np.minimum(np.searchsorted(ends, t, side="right"), len(counts) - 1)
    rate = np.where(t < RAMP, 0.0, np.asarray(counts)[k] * (1 - k * fraction) / 40.0)
    crossed = np.floor(np.concatenate([[0.0], np.cumsum(rate[1:] * np.diff(t))]) + 1e-9)
    vt = 0.1 * rate + 1e-3 * np.sin(2 * np.pi * t / 3.7)   # steady within a step, noise about 0 where it stopped
    u_star = np.sqrt(theta0 * (S - 1) * G * D)
    case = dict(d=D, d_plus=u_star * D / NU, shields_of_u_star=theta0, time_unit_s=NU / u_star ** 2)
    params = dict(seed=seed, duration_t_plus=float(last), ramp_t_plus=RAMP, stop_step_theta=step_theta,
                  stop_step_t_plus=STEP)
    return StoredRun(f"stairs_seed{seed}", dict(case=case, params=params), dict(t_plus=t, n_crossed=crossed, vt_plus=vt), {})


def test_a_steps_grains_are_counted_over_its_last_forty_t_plus_and_a_bed_stops_below_its_last_moving_step():
    run = staircase(1, (40, 20, 8, 3, 0))
    steps = cessation.steps_of(run)
    assert [round(theta, 6) for theta, _, _ in steps] == [0.08, 0.07, 0.06, 0.05, 0.04]
    assert [round(n) for _, n, _ in steps] == [40, 20, 8, 3, 0]
    assert [state for _, _, state in steps] == ["steady"] * 4 + ["locked"]
    assert cessation.run_row(run)["stopped"] == pytest.approx((0.04, 0.05))


def test_a_run_without_steps_of_forty_t_plus_is_refused():
    run = staircase(1, (10, 0))
    run.meta["params"]["stop_step_t_plus"] = 30.0
    with pytest.raises(ValueError, match="stop_step_t_plus"):
        cessation.steps_of(run)


def test_the_interval_over_beds_and_the_hysteresis_against_the_onset():
    beds = [cessation.run_row(staircase(s, rates)) for s, rates in
            ((1, (40, 20, 8, 0, 0)), (2, (40, 20, 2, 0, 0)), (3, (40, 12, 4, 4, 0)))]
    assert {d: tuple(round(x, 6) for x in i) for d, i in cessation.intervals(beds).items()} == {0.2: (0.04, 0.07)}
    started = [onset.run_row(onset_bed(theta, 1, rate)) for theta, rate in ((0.06, 0.0), (0.08, 1.0))]
    text = cessation.markdown(beds, [], started)
    assert "| 0.2 | 3 | 0.04 to 0.07 | 0.06 to 0.08 | none resolved |" in text
    onset_above = [onset.run_row(onset_bed(theta, 1, rate)) for theta, rate in ((0.075, 0.0), (0.08, 1.0))]
    assert "| onset above cessation |" in cessation.markdown(beds, [], onset_above)


def test_the_figure_draws_each_beds_staircase_with_zero_at_half_a_grain():
    beds = [cessation.run_row(staircase(1, (40, 20, 0)))]
    line = cessation.figure(beds).axes[0].lines[0]
    assert np.allclose(line.get_xdata(), [0.08, 0.07, 0.06]) and np.allclose(line.get_ydata(), [40, 20, 0.5])


def test_a_step_creeping_to_rest_far_below_the_settling_residual_is_locked_not_drifting():
    run = staircase(1, (40, 0, 0))
    t, vt = run.series["t_plus"], run.series["vt_plus"]
    stopped = t > profile.step_ends(RAMP, 0.01 / 0.08, STEP)[0]
    vt[stopped] = 1e-8 * np.exp(-(t[stopped] - t[stopped][0]) / 30.0)   # decaying, every sample positive
    assert [state for _, _, state in cessation.steps_of(run)] == ["steady", "locked", "locked"]


def test_the_figure_tells_the_beds_of_one_size_apart_by_marker_and_the_sizes_by_colour():
    beds = [cessation.run_row(staircase(s, (40, 20, 0))) for s in (1, 2)]
    first, second = cessation.figure(beds).axes[0].lines[:2]
    assert first.get_marker() != second.get_marker() and first.get_color() == second.get_color()
