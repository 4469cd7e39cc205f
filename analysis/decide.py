"""The state of a run near the threshold, decided with its noise in mind.

A run's top-layer velocity v(t) is correlated over about a wall time unit and, on the small quick beds, over
several (tau_int = 2.9 t+ over 100-200 t+ of the quick bed of seed 1 at P+ = 3.6, a 200 t+ sweeps run), and
tau_int estimated on a short window comes out too short (0.5 t+ on 10 t+ windows of that run). So the trend is
tested on batch means (Flyvbjerg & Petersen 1989's blocking) whose batches are long against the correlation:
over a decision window (analysis/steady.py's WINDOWS; by default the last third of the run, never before
the ramp ends), batches of max(BATCH_TAU tau_int, BATCH_MIN_T_PLUS), tau_int by Sokal's automatic window
(Madras & Sokal 1988: tau(M) = 1 + 2 sum_{k=1..M} rho_k at the smallest M >= SOKAL_C tau(M)) on the residuals
about a parabola (a trend, straight or bending, would lengthen it). The batch means' least-squares slope is tested two-sided at
ALPHA with n - 2 degrees of freedom; the mean's standard error is theirs over sqrt(n).
The state:
- locked: the window's mean not above the settling residual (the bed's motion before the flow reaches it),
  whatever the window's length, or not resolved (at most RESOLVED_SIGMA standard errors): the bed is at rest;
- undecided: a mean above the settling residual over fewer than MIN_BATCHES batches, too short a window to
  test a trend;
- steady: resolved, no significant trend;
- locking: resolved and falling significantly; accelerating: resolved and rising significantly.
A run that is locking or locked carries its decay time: -1 / the slope of ln v over the samples after the ramp
whose v lies above the settling residual.
Every criterion here was fixed on 2026-12-23, before the runs held to 300 t+ (studies/decided.py) existed; its
false alarms on the runs far from the threshold and its power on drifts added to their noise: calibration().
One order was changed on 2026-12-24, after three held runs had ended undecided at rest: the settling-residual
arm of "locked" needs no batches, so it is read before the batch count (a window at rest too short for four
batches of its own slow noise was called undecided before; the rest stop ends runs on such windows).
"""
from dataclasses import dataclass

import numpy as np
from scipy import stats

from analysis.steady import DEFAULT_WINDOW, RESOLVED_SIGMA, settling_residual, window_start

SOKAL_C = 5.0
BATCH_TAU = 5.0
BATCH_MIN_T_PLUS = 5.0
MIN_BATCHES = 4
ALPHA = 0.05
STATES = ("steady", "locked", "locking", "accelerating", "undecided")


def autocorrelation_time(x):
    """Integrated autocorrelation time of the series ``x`` in samples (1 for white noise), Sokal's window."""
    x = np.asarray(x, dtype=float) - np.mean(x)
    n = x.size
    if n < 2 or not np.any(x):
        return 1.0
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n]
    taus = 2.0 * np.cumsum(acf / acf[0]) - 1.0
    beyond = np.nonzero(np.arange(n) >= SOKAL_C * taus)[0]
    return float(max(1.0, taus[beyond[0] if beyond.size else n - 1]))


@dataclass(frozen=True)
class Trend:
    """A straight line through the batch means of a correlated series."""
    mean: float
    mean_stderr: float
    slope: float              # per unit of t
    slope_stderr: float
    tau: float                # integrated autocorrelation time of the residuals, in units of t
    batches: int
    span: float               # the window's length

    @property
    def p_value(self):
        """Two-sided p of 'no trend' (1 when there are too few batches to say)."""
        if self.batches < 3 or not self.slope_stderr > 0:
            return 1.0 if self.batches < 3 or self.slope == 0 else 0.0
        return float(2 * stats.t.sf(abs(self.slope / self.slope_stderr), self.batches - 2))

    @property
    def z(self):
        return self.slope / self.slope_stderr if self.slope_stderr > 0 else 0.0

    @property
    def change(self):
        """The line's change over the window, as a fraction of |mean|."""
        return self.slope * self.span / abs(self.mean) if self.mean else float("inf")


def correlation_time(t, v):
    """tau_int of v(t) about a parabola through it, in units of t (samples evenly spaced): the noise's, not
    the trend's, whether the trend is straight or bends (a decay)."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    return autocorrelation_time(v - np.polyval(np.polyfit(t, v, 2), t)) * (t[-1] - t[0]) / (t.size - 1)


def trend(t, v, batch=None):
    """The Trend of v(t) (samples evenly spaced in t) over its batch means, batches of ``batch`` (default
    BATCH_TAU tau_int, at least BATCH_MIN_T_PLUS) from the window's start; the few samples past the last whole batch are left out."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    tau = correlation_time(t, v)
    length = batch or max(BATCH_TAU * tau, BATCH_MIN_T_PLUS)
    step = (t[-1] - t[0]) / (t.size - 1)
    per = max(1, int(round(length / step)))
    n = t.size // per
    span = float(t[-1] - t[0])
    if n < 2:
        return Trend(float(v.mean()), float("inf"), 0.0, float("inf"), tau, n, span)
    x, y = (a[:n * per].reshape(n, per).mean(axis=1) for a in (t, v))
    slope, intercept = np.polyfit(x, y, 1)
    residual = np.sum((y - slope * x - intercept) ** 2) / max(n - 2, 1)
    return Trend(float(y.mean()), float(y.std(ddof=1) / np.sqrt(n)), float(slope),
                 float(np.sqrt(residual / np.sum((x - x.mean()) ** 2))) if n > 2 else float("inf"), tau, n, span)


@dataclass(frozen=True)
class Decision:
    state: str
    trend: Trend
    floor: float              # the settling residual
    start: float              # the window, t+
    end: float
    decay_t_plus: float = float("nan")

    @property
    def value(self):
        return self.trend.mean

    @property
    def stderr(self):
        return self.trend.mean_stderr


def decay_time(t, v, ramp_t_plus, floor):
    """-1 / the slope of ln v after the ramp over the samples above ``floor`` (nan if fewer than ten, inf if
    ln v does not fall)."""
    keep = (t >= ramp_t_plus) & (v > floor) & (v > 0)
    if np.count_nonzero(keep) < 10:
        return float("nan")
    slope = np.polyfit(t[keep], np.log(v[keep]), 1)[0]
    return float(-1.0 / slope) if slope < 0 else float("inf")


def decide(t, v, ramp_t_plus=20.0, window=DEFAULT_WINDOW):
    """The Decision on the series v(t) of one run."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    start = window_start(t, ramp_t_plus, window)
    inside = t >= start
    floor = settling_residual(t, v)
    if np.count_nonzero(inside) < 4:
        raise ValueError(f"decide: only {np.count_nonzero(inside)} samples after t+ = {start:g}; run longer")
    line = trend(t[inside], v[inside])
    if not line.mean > floor:
        state = "locked"
    elif line.batches < MIN_BATCHES:
        state = "undecided"
    elif not line.mean > RESOLVED_SIGMA * line.mean_stderr:
        state = "locked"
    elif line.p_value >= ALPHA:
        state = "steady"
    else:
        state = "locking" if line.slope < 0 else "accelerating"
    decay = decay_time(t, v, ramp_t_plus, floor) if state in ("locked", "locking") else float("nan")
    return Decision(state, line, floor, start, float(t[-1]), decay)


DRIFTS = (0.05, 0.1, 0.2, 0.5, 1.0)    # synthetic linear drifts across the window, as fractions of its mean


def far_from_threshold(runs, p_plus=7.0):
    """The runs at P+ >= ``p_plus`` under Eq. 9 without sweeps: where no trend is expected once the ramp ends."""
    return [r for r in runs if r.p_plus >= p_plus and r.meta["params"].get("profile", "exponential") == "exponential"
            and not r.meta["params"].get("sweep_amplitude")]


def windows_of(run, window=DEFAULT_WINDOW):
    """(t, v) of a run's decision window."""
    t, v = run.series["t_plus"], run.series["vt_plus"]
    inside = t >= window_start(t, run.meta["params"]["ramp_t_plus"], window)
    return t[inside], v[inside]


def false_alarms(series):
    """(tested, flagged at ALPHA, the z-scores' sample standard deviation, nan below two) over (t, v) windows
    without a trend; a window too short to test (fewer than MIN_BATCHES batches) is not tested."""
    lines = [trend(t, v) for t, v in series]
    tested = [line for line in lines if line.batches >= MIN_BATCHES]
    flagged = sum(line.p_value < ALPHA for line in tested)
    spread = float(np.std([line.z for line in tested], ddof=1)) if len(tested) > 1 else float("nan")
    return len(tested), flagged, spread


def power(series, drift):
    """The fraction of testable windows whose trend is flagged once a linear drift of ``drift`` times the
    window's mean, across the window, is added to its own samples."""
    found = []
    for t, v in series:
        tilted = v + drift * np.mean(v) * (t - t[0]) / (t[-1] - t[0])
        line = trend(t, tilted)
        if line.batches >= MIN_BATCHES:
            found.append(line.p_value < ALPHA)
    return float(np.mean(found)) if found else float("nan")


def binomial_interval(k, n, level=0.95):
    """Clopper-Pearson interval of a rate k / n."""
    lo = stats.beta.ppf((1 - level) / 2, k, n - k + 1) if k > 0 else 0.0
    hi = stats.beta.ppf(1 - (1 - level) / 2, k + 1, n - k) if k < n else 1.0
    return float(lo), float(hi)
