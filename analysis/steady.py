"""Steady-state value of a run's top-layer velocity and its trend (paper Figs. 3 and 4).

Steady window: the last third of the run, but never before the ramp has finished
(t+ >= ramp_t_plus). The steady value is the window's mean; its spread is the standard
deviation of the window, and its uncertainty the standard error of the means of four
equal blocks of the window (blocks, because successive samples are correlated).
Initial value: the mean of |v_t+| over t+ <= 1, when the ramp is below 1 % of the flow:
the settling residual the paper mentions. The trend is "rising" when the steady value is
above the initial value, "falling" otherwise (the paper's solid and dashed lines in Fig. 3).
A steady value is "resolved" motion when it exceeds RESOLVED_SIGMA standard errors and the
initial value. Its drift: the window's second half against its first, as a fraction of the value
(``drift``) and in standard errors of the difference (``drift_sigma``, each half's error from
HALF_BATCHES batch means, which carry the correlation of successive samples). Resolved motion
whose halves differ by more than DRIFT_TOLERANCE of the value and by more than DRIFT_SIGMA
errors is "drifting", not steady: its window is still on its way, and it enters no fit. A locked bed gives values at the noise level (1e-8 u* and below, of either
sign), or a steady creep far below its settling residual (2.8e-12 u* with a standard error of
5e-13 in one study run, against 3e-6 at the start), which a power-law fit must not use.
"""
from dataclasses import dataclass

import numpy as np

from engines.rest import INITIAL_T_PLUS, settling_residual  # noqa: F401  (the residual is the flow runner's too)

WINDOW_FRACTION = 1.0 / 3.0
BLOCKS = 4
RESOLVED_SIGMA = 2.0
HALF_BATCHES = 5
DRIFT_TOLERANCE = 0.10     # halves within 10 % of the value: steady, however small its noise
DRIFT_SIGMA = 2.0          # halves within two standard errors of their difference: steady, however noisy
Z95 = 1.959963984540054    # the normal distribution's 97.5 % point
WINDOW_TEXT = ("steady value = mean of v_t+ over the last third of the run, never before the ramp ends; "
               "spread = its standard deviation there; stderr = standard error of the means of four blocks "
               "of that window; initial value = mean |v_t+| over t+ <= 1; trend rising/falling = steady value "
               "above/below the initial value; resolved = steady value above 2 stderr and rising; drifting = resolved "
               "but the window's halves differ by more than 10 % of the value and 2 standard errors (batch means)")


@dataclass(frozen=True)
class Steady:
    value: float
    spread: float
    stderr: float
    start: float
    initial: float
    drift: float = 0.0          # (second half - first half) / |value| of the window
    drift_sigma: float = 0.0    # the same difference in its standard errors
    tested: str = ""            # the state another test decided (analysis/choices.py), in place of the 10 % rule

    @property
    def state(self):
        """locked (no resolved motion), steady, or drifting (resolved, its window not yet steady)."""
        if self.tested:
            return self.tested
        if not self.resolved:
            return "locked"
        return "steady" if abs(self.drift) <= DRIFT_TOLERANCE or abs(self.drift_sigma) <= DRIFT_SIGMA else "drifting"

    @property
    def trend(self):
        return "rising" if self.value > self.initial else "falling"

    @property
    def resolved(self):
        return self.value > RESOLVED_SIGMA * self.stderr and self.trend == "rising"


# the windows a careful reader could average over: (name, its rule for the window's start from the run's end)
WINDOWS = {"last third": lambda end, ramp: max(ramp, 2.0 * end / 3.0),
           "last half": lambda end, ramp: max(ramp, end / 2.0),
           "after t+ = 40": lambda end, ramp: max(ramp, 40.0)}
DEFAULT_WINDOW = "last third"


def on_grid(t, start, end):
    """(which samples of ``t`` lie in [start, end], whether ``t`` reaches end), each end taken to the nearest
    sample: a run's t+ lands on its sampling grid only to round-off."""
    t = np.asarray(t, dtype=float)
    half = 0.5 * float(np.median(np.diff(t))) if t.size > 1 else 0.0
    return (t >= start - half) & (t < end + half), bool(t.size) and t[-1] >= end - half


def window_start(t, ramp_t_plus, window=DEFAULT_WINDOW):
    """Where the averaging window named ``window`` (WINDOWS) starts on a run sampled at ``t``."""
    if window not in WINDOWS:
        raise ValueError(f"window: {window!r} not allowed (allowed: {', '.join(WINDOWS)})")
    return WINDOWS[window](float(t[-1]), float(ramp_t_plus))


def steady(t, v, ramp_t_plus=20.0, initial=None, window=DEFAULT_WINDOW):
    """Steady value of the signal v(t) over ``window`` (the last third by default); the window starts at the
    ramp's end at the earliest. Its trend is judged against ``initial``, by default the mean |v| over
    t+ <= INITIAL_T_PLUS (the settling residual)."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    start = window_start(t, ramp_t_plus, window)
    w = v[t >= start]
    if w.size < BLOCKS:
        raise ValueError(f"steady: only {w.size} samples after t+ = {start:g}; run longer than the ramp")
    blocks = [b.mean() for b in np.array_split(w, BLOCKS)]
    initial = settling_residual(t, v) if initial is None else initial
    value = float(w.mean())
    return Steady(value, float(w.std()), float(np.std(blocks, ddof=1) / np.sqrt(BLOCKS)), start, initial,
                  *drift(w, value))


def flag(*states):
    """The note a ratio of steady values carries: " (drifting)" if one of them still drifts, " (not resolved)"
    if one is locked, "" when both are steady."""
    found = {s.state for s in states}
    return " (drifting)" if "drifting" in found else " (not resolved)" if "locked" in found else ""


def batch_error(w, batches=HALF_BATCHES):
    """(mean, standard error) of a correlated series from the means of ``batches`` equal batches."""
    means = [b.mean() for b in np.array_split(np.asarray(w, dtype=float), batches)]
    return float(np.mean(means)), float(np.std(means, ddof=1) / np.sqrt(batches))


def drift(w, value):
    """(relative change, change in standard errors) from the first half of ``w`` to the second."""
    if len(w) < 2 * HALF_BATCHES:
        return 0.0, 0.0
    (m1, e1), (m2, e2) = (batch_error(h) for h in np.array_split(np.asarray(w, dtype=float), 2))
    change = m2 - m1
    error = np.hypot(e1, e2)
    return (float(change / abs(value)) if value else float("inf") * np.sign(change),
            float(change / error) if error > 0 else (0.0 if change == 0 else float("inf") * np.sign(change)))


def ratio_half_width(value, stderr, base, base_stderr):
    """The 95 % half-width of value / base, from the two standard errors (independent runs)."""
    return Z95 * value / base * np.hypot(stderr / value, base_stderr / base)
