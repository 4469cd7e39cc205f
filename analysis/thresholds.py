"""The thresholds an experiment would report, by the criteria fixed before their runs (docs/studies/shields.md):

- onset: a bed at rest, the flow ramped to theta and held for an observation time; the grains are set
  moving when the net count through a plane (timeseries ``n_crossed``, engines/measures.py) grows by
  MOVED_GRAINS within it. theta_c lies between the highest theta at which no bed moves and the lowest
  from which every bed does;
- cessation: a moving bed, theta lowered step by step, each step held until steady or locked; theta_c,stop
  lies between the lowest theta at which grains still cross the plane and the next step below.
Pure functions of time series: no YADE.
"""
import numpy as np

from analysis import steady

MOVED_GRAINS = 3


def grains_crossed(t_plus, n_crossed, start_t_plus, observe_t_plus):
    """How many grains crossed the plane (net) in the window [start, start + observe] of t+, its ends taken to
    the nearest sample (a run's t+ lands on its sampling grid only to round-off)."""
    t, n = np.asarray(t_plus, dtype=float), np.asarray(n_crossed, dtype=float)
    inside, reached = steady.on_grid(t, start_t_plus, start_t_plus + observe_t_plus)
    if not inside.any() or not reached:
        raise ValueError(f"observe_t_plus: the series ends at t+ = {t[-1]:g}, before the observation window "
                         f"[{start_t_plus:g}, {start_t_plus + observe_t_plus:g}] does")
    return float(n[inside][-1] - n[inside][0])


def set_moving(t_plus, n_crossed, start_t_plus, observe_t_plus, grains=MOVED_GRAINS):
    return grains_crossed(t_plus, n_crossed, start_t_plus, observe_t_plus) >= grains


def onset(sweep):
    """(highest theta at which no bed moved, lowest theta from which every bed moved) of ``sweep``, a list of
    (theta, [moved, ...] one per bed); None where the sweep does not reach it. Between them the beds
    disagree: theta_c's interval carries the bed-to-bed spread."""
    sweep = sorted(sweep)
    none = [theta for theta, beds in sweep if not any(beds)]
    every = [theta for k, (theta, beds) in enumerate(sweep) if all(all(b) for _, b in sweep[k:])]
    return (max(none) if none else None), (min(every) if every else None)


def cessation(steps):
    """(the next step below, the lowest theta at which grains still crossed) of ``steps``, a list of
    (theta, crossed) in the order they were run, theta falling; None where the steps do not reach it."""
    thetas = [theta for theta, _ in steps]
    if any(b >= a for a, b in zip(thetas, thetas[1:])):
        raise ValueError("steps: theta must fall from one step to the next")
    moving = [theta for theta, crossed in steps if crossed]
    stopped = [theta for theta, crossed in steps if not crossed and (not moving or theta < min(moving))]
    return (max(stopped) if stopped else None), (min(moving) if moving else None)


def compared(a, b):
    """How theta_c's interval ``a`` = (low, high] stands to ``b``: 'below', 'above' (apart: intervals that
    only meet at an end are apart, each end being a theta run) or 'overlapping'; 'undecided' if an end is
    missing."""
    if None in (*a, *b):
        return "undecided"
    return "below" if a[1] <= b[0] else "above" if a[0] >= b[1] else "overlapping"


def hysteresis(onset_interval, cessation_interval):
    """'onset above cessation' when the two intervals are apart (the bed needs more to start than to keep
    moving), 'none resolved' when they overlap, 'undecided' when an end is missing."""
    on_low, stop_high = onset_interval[0], cessation_interval[1]
    if None in (on_low, stop_high):
        return "undecided"
    return "onset above cessation" if on_low >= stop_high else "none resolved"
