"""Steady-state value of a run's top-layer velocity and its trend (paper Figs. 3 and 4).

Steady window: the last third of the run, but never before the ramp has finished
(t+ >= ramp_t_plus). The steady value is the window's mean; its spread is the standard
deviation of the window, and its uncertainty the standard error of the means of four
equal blocks of the window (blocks, because successive samples are correlated).
Initial value: the mean of |v_t+| over t+ <= 1, when the ramp is below 1 % of the flow:
the settling residual the paper mentions. The trend is "rising" when the steady value is
above the initial value, "falling" otherwise (the paper's solid and dashed lines in Fig. 3).
A steady value is "resolved" motion when it exceeds RESOLVED_SIGMA standard errors and the
initial value. A locked bed gives values at the noise level (1e-8 u* and below, of either
sign), or a steady creep far below its settling residual (2.8e-12 u* with a standard error of
5e-13 in one study run, against 3e-6 at the start), which a power-law fit must not use.
"""
from dataclasses import dataclass

import numpy as np

INITIAL_T_PLUS = 1.0
WINDOW_FRACTION = 1.0 / 3.0
BLOCKS = 4
RESOLVED_SIGMA = 2.0
Z95 = 1.959963984540054    # the normal distribution's 97.5 % point
WINDOW_TEXT = ("steady value = mean of v_t+ over the last third of the run, never before the ramp ends; "
               "spread = its standard deviation there; stderr = standard error of the means of four blocks "
               "of that window; initial value = mean |v_t+| over t+ <= 1; trend rising/falling = steady value "
               "above/below the initial value; resolved = steady value above 2 stderr and rising")


@dataclass(frozen=True)
class Steady:
    value: float
    spread: float
    stderr: float
    start: float
    initial: float

    @property
    def trend(self):
        return "rising" if self.value > self.initial else "falling"

    @property
    def resolved(self):
        return self.value > RESOLVED_SIGMA * self.stderr and self.trend == "rising"


def window_start(t, ramp_t_plus):
    return max(float(ramp_t_plus), float(t[-1]) - WINDOW_FRACTION * (float(t[-1]) - float(t[0])))


def steady(t, v, ramp_t_plus=20.0):
    """Steady value of the signal v(t); the window starts at the ramp's end at the earliest."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    start = window_start(t, ramp_t_plus)
    w = v[t >= start]
    if w.size < BLOCKS:
        raise ValueError(f"steady: only {w.size} samples after t+ = {start:g}; run longer than the ramp")
    blocks = [b.mean() for b in np.array_split(w, BLOCKS)]
    initial = float(np.mean(np.abs(v[t <= INITIAL_T_PLUS])))
    return Steady(float(w.mean()), float(w.std()), float(np.std(blocks, ddof=1) / np.sqrt(BLOCKS)), start, initial)


def ratio_half_width(value, stderr, base, base_stderr):
    """The 95 % half-width of value / base, from the two standard errors (independent runs)."""
    return Z95 * value / base * np.hypot(stderr / value, base_stderr / base)
