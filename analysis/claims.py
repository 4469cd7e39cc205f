"""The paper's claims, each measured on a set of runs and judged by a criterion fixed before the runs
(docs/studies/readings.md): agrees, differs, or undecided (the runs it needs are not steady, or not
there). Every interval carries the bed-to-bed spread: a t interval over the beds for a value at one
P+, a bootstrap over beds and, within them, runs for a fit.

A measure reads the runs through an ``Ordinate``: Fig. 4's v_t+ (Eq. 8) or v_t+/u0+, the top layer
measured from the surface the fluid uses or from the mean top.
"""
import functools
from dataclasses import dataclass, replace

import numpy as np
from scipy import stats

from analysis import choices, profiles, reference
from engines.units import TABLE1

READ_OFF = 1.5             # a value read off a log axis agrees within this factor
COLLAPSE_DECADES = 0.3     # cross-case scatter that a five-decade log plot shows as one curve (a factor 2)
MIN_DECADES = 4.0          # "nearly five orders of magnitude"
BREAK_RANGE = (0.10, 0.30)  # "the upper ~20 % of the bed"
BOOTSTRAP = 2000
SEED = 20101               # the bootstraps' generator: the same intervals at every regeneration
AGREES, DIFFERS, UNDECIDED, NOT_TESTABLE = "agrees", "differs", "undecided", "not testable"


@dataclass(frozen=True)
class Ordinate:
    """How a run's top-layer velocity is read: ``per_slip`` divides by u0+ (Fig. 5's normalisation),
    ``window`` names the surface the top layer is measured from ('fluid': the run's own; 'mean_top'), and
    ``chosen`` the analysis choices of analysis/choices.py (its steadiness rule, window, floors)."""
    per_slip: bool = False
    window: str = "fluid"
    chosen: choices.Choices = choices.DEFAULT

    def label(self):
        parts = (["v/u0"] if self.per_slip else []) + (["window from the mean top"] if self.window == "mean_top" else [])
        return " + ".join(parts)

    @property
    def column(self):
        """The time-series column this ordinate reads."""
        return "vt_plus_mean_top" if self.window == "mean_top" else "vt_plus"

    def steady(self, run):
        """The steady state of the run's top layer read this way (analysis/choices.py read), from the run held
        longer where one is attached and the choices read it."""
        if self.chosen.continued and run.continued is not None:
            run = run.continued
        column = self.column
        if column not in run.series:
            raise KeyError(f"{run.name} has no {column} column (run before it was recorded)")
        v = run.series[column] / (slip(run) if self.per_slip else 1.0)
        return choices.read(run.series["t_plus"], v, run.meta["params"]["ramp_t_plus"], self.chosen)


def slip(run):
    """u0+ of a run: the slip its flow imposed at the surface (P+ under Eq. 9, Eq. 7)."""
    return run.meta.get("effective_p_plus") or run.meta["params"]["P_plus"]


@dataclass(frozen=True)
class Claim:
    measured: str         # the measure, as text with its interval
    verdict: str
    value: float = float("nan")    # the number judged, where a claim judges one
    over: str = ""                 # what that number is taken over ("6 cases")


def t_interval(values, level=0.95):
    """(mean, low, high) of the mean of independent values (one a bed); one value: no interval."""
    v = np.asarray(values, dtype=float)
    if v.size < 2:
        return float(v.mean()), float("nan"), float("nan")
    half = stats.t.ppf(0.5 + level / 2, v.size - 1) * v.std(ddof=1) / np.sqrt(v.size)
    return float(v.mean()), float(v.mean() - half), float(v.mean() + half)


def bed_count(n):
    return f"{n} bed" + ("s" if n != 1 else "")


def overlaps(low, high, target, factor=READ_OFF):
    return low <= target * factor and high >= target / factor


def at_p_plus(runs, ordinate, p_plus):
    """{seed: Steady} of the runs at ``p_plus``."""
    return {r.meta["params"]["seed"]: ordinate.steady(r) for r in runs if r.p_plus == p_plus}


def value_at(runs, ordinate, p_plus=reference.GYR_SCHMID_P_PLUS, target=reference.VT_AT_GYR_SCHMID):
    """The steady value at P+ = 3.6 over the beds against the paper's 0.25."""
    found = at_p_plus(runs, ordinate, p_plus)
    if not found:
        return Claim("no run", UNDECIDED)
    if any(s.state == "drifting" for s in found.values()):
        return Claim(f"{sum(s.state == 'drifting' for s in found.values())} of {len(found)} beds drifting", UNDECIDED)
    mean, low, high = t_interval([s.value for s in found.values()])
    if np.isnan(low):                                  # one bed: judged on its value, with no interval to give
        low = high = mean
        text = f"{mean:.3g} (1 bed: no interval)"
    else:
        text = f"{mean:.3g} ({low:.3g} to {high:.3g}, {bed_count(len(found))})"
    return Claim(text, AGREES if overlaps(low, high, target) else DIFFERS)


def fit_points(runs, ordinate, below=reference.FIT_BELOW_P_PLUS):
    """{seed: [(P+, value)]} of the steady resolved runs below ``below``, and the count left out drifting."""
    beds, drifting = {}, 0
    for r in runs:
        if r.p_plus >= below:
            continue
        s = ordinate.steady(r)
        drifting += s.state == "drifting"
        if s.state == "steady":
            beds.setdefault(r.meta["params"]["seed"], []).append((r.p_plus, s.value))
    return beds, drifting


def line(points):
    """(n, C, C of n = 3) of the least-squares line ln v = ln C + n ln P+ through [(P+, v)]."""
    p, v = np.log(np.array(points).T)
    dp = p - p.mean()
    n = float(np.dot(dp, v - v.mean()) / np.dot(dp, dp))
    return n, float(np.exp(v.mean() - n * p.mean())), float(np.exp(np.mean(v - 3.0 * p)))


@dataclass(frozen=True)
class Fit:
    n: float
    n_interval: tuple
    c: float
    c3: float             # C of v = C P+^3
    c3_interval: tuple
    points: int
    drifting: int

    def __call__(self, p_plus):
        return self.c * p_plus ** self.n


def resolved_for_fit(runs, ordinate, below=reference.FIT_BELOW_P_PLUS):
    """The sorted (case, P+) of the runs whose motion is resolved below P+ = 10, steady or still drifting:
    where further beds carry the fit's bed-to-bed spread."""
    return sorted({(r.case, r.p_plus) for r in runs if r.p_plus < below and ordinate.steady(r).resolved})


def power_law(runs, ordinate, below=reference.FIT_BELOW_P_PLUS):
    """v = C P+^n over the steady resolved runs below P+ = 10, with a bootstrap over beds and, within
    each drawn bed, its runs; None if fewer than two distinct P+ remain."""
    beds, drifting = fit_points(runs, ordinate, below)
    law = _bootstrapped(tuple((k, tuple(sorted(b))) for k, b in sorted(beds.items())))
    return None if law is None else replace(law, drifting=drifting)


@functools.lru_cache(maxsize=256)
def _bootstrapped(beds):
    """The Fit of ((seed, ((P+, v), ...)), ...), sorted (the same draws whatever order the runs come in);
    cached: the analysis choices often leave a reading's points as they were."""
    beds = dict(beds)
    points = [pt for b in beds.values() for pt in b]
    if len({p for p, _ in points}) < 2:
        return None
    n, c, c3 = line(points)
    rng = np.random.default_rng(SEED)
    keys = sorted(beds)
    sizes = [len(beds[k]) for k in keys]
    starts = np.cumsum([0] + sizes[:-1])
    x, y = np.log(np.array([pt for k in keys for pt in beds[k]]).T)
    draws = []
    for _ in range(BOOTSTRAP):        # beds, then each drawn bed's runs: the generator's calls in that order
        idx = np.concatenate([starts[k] + rng.integers(sizes[k], size=sizes[k])
                              for k in rng.integers(len(keys), size=len(keys))])
        xs, ys = x[idx], y[idx]
        if xs.max() > xs.min():       # two distinct P+ at least
            dx = xs - xs.mean()
            slope = np.dot(dx, ys - ys.mean()) / np.dot(dx, dx)
            draws.append((slope, np.exp(ys.mean() - slope * xs.mean()), np.exp(np.mean(ys - 3.0 * xs))))
    d = np.array(draws)
    n_band, c3_band = (tuple(float(x) for x in np.percentile(d[:, k], [2.5, 97.5])) for k in (0, 2))
    return Fit(float(n), n_band, float(c), float(c3), c3_band, len(points), 0)


def exponent(law):
    if law is None:
        return Claim("fewer than two steady resolved P+ below 10", UNDECIDED)
    text = f"{law.n:.2f} ({law.n_interval[0]:.2f} to {law.n_interval[1]:.2f}; {law.points} runs" + \
        (f", {law.drifting} drifting left out" if law.drifting else "") + ")"
    return Claim(text, AGREES if law.n_interval[0] <= reference.EXPONENT <= law.n_interval[1] else DIFFERS)


def coefficient(law):
    if law is None:
        return Claim("no fit", UNDECIDED)
    lo, hi = law.c3_interval
    return Claim(f"{law.c3:.2g} ({lo:.2g} to {hi:.2g})",
                 AGREES if overlaps(lo, hi, reference.C_IMPLIED) else DIFFERS)


def fall_off(runs, ordinate, law, p_plus=14.2):
    """v at P+ = 14.2 against the fitted law there: below the bootstrap band of the law means 'falls off'."""
    found = at_p_plus(runs, ordinate, p_plus)
    if law is None or not found:
        return Claim("no fit or no run at 14.2", UNDECIDED)
    mean, low, high = t_interval([s.value for s in found.values()])
    high = mean if np.isnan(high) else high
    predicted = law(p_plus)
    return Claim(f"{mean:.3g} against the fit's {predicted:.3g}", AGREES if high < predicted else DIFFERS)


def switch(runs, ordinate, falls=reference.THRESHOLD_P_PLUS[0], rises=reference.THRESHOLD_P_PLUS[1]):
    """Fig. 3's trend: falling at 1.4 and rising at 3.6 on at least two thirds of the beds, over the beds whose
    two runs are decided (steady or locked; two beds at least), or over every bed where the choices count every
    run."""
    low, high = at_p_plus(runs, ordinate, falls), at_p_plus(runs, ordinate, rises)
    beds = sorted(set(low) & set(high))
    if not beds:
        return Claim("no bed with both runs", UNDECIDED)
    if ordinate.chosen.switch_decided:
        decided = [b for b in beds if "drifting" not in (low[b].state, high[b].state)]
        if len(decided) < 2:
            return Claim(f"{len(decided)} of {bed_count(len(beds))} with both runs decided", UNDECIDED)
        beds = decided
    ok = [low[b].trend == "falling" and high[b].trend == "rising" for b in beds]
    text = "; ".join(f"seed {b}: {low[b].trend} at {falls:g}, {high[b].trend} at {rises:g}" for b in beds)
    return Claim(text, AGREES if 3 * sum(ok) >= 2 * len(ok) else DIFFERS)


def decades(runs, ordinate):
    """log10 of the largest over the smallest steady resolved value (the mean over a P+'s resolved beds), and
    where the least lies: a P+ where one bed creeps and the others rest enters with the creeping bed alone.
    With the floor at the settling residual every run counts, its value floored at its settling residual."""
    by_p, beds = {}, {}
    floored = ordinate.chosen.floor == "settling residual"
    for r in runs:
        key = (r.case, r.p_plus)
        beds[key] = beds.get(key, 0) + 1
        s = ordinate.steady(r)
        if floored and np.isfinite(s.value):
            by_p.setdefault(key, []).append(max(s.value, s.initial))
        elif s.state == "steady":
            by_p.setdefault(key, []).append(s.value)
    if len(by_p) < 2:
        return Claim("fewer than two steady resolved P+", UNDECIDED), 0.0
    means = {key: float(np.mean(v)) for key, v in by_p.items()}
    least = min(means, key=means.get)
    span = float(np.log10(max(means.values()) / means[least]))
    where = f"the least {means[least]:.2g} at P+ = {least[1]:g}, resolved on {len(by_p[least])} of {bed_count(beds[least])}"
    return Claim(f"{span:.2f} decades ({where})", AGREES if span >= MIN_DECADES else DIFFERS), span


def decades_apart(values):
    """How many decades the largest of some positive values lies above the least."""
    return float(np.log10(max(values) / min(values)))


def collapse(cross_case, ordinate, span, p_plus=reference.GYR_SCHMID_P_PLUS):
    """The six cases' scatter at exactly P+ = 3.6, in decades, beside the decades the data span; a case with
    several beds counts with the mean of their steady values. With a case still to run the claim agrees with
    nothing yet, and differs once the cases run already lie past the edge."""
    values = {}
    try:
        for r in cross_case:
            if r.p_plus == p_plus:
                values.setdefault(r.case, []).append(ordinate.steady(r))
    except KeyError:
        values = {}
    if len(values) < 2:
        return Claim("not run", UNDECIDED)
    if any(s.state != "steady" for beds in values.values() for s in beds):
        return Claim("a case not steady at 3.6", UNDECIDED)
    scatter = decades_apart([np.mean([s.value for s in beds]) for beds in values.values()])
    spanned = f"{span:.1f}" if span > 0 else "not measured"
    cases = f"{len(values)} cases" if len(values) == len(TABLE1) else f"{len(values)} of the {len(TABLE1)} cases"
    beds = sorted({len(b) for b in values.values()})
    cases += f", {bed_count(beds[0])} a case" if len(beds) == 1 else f", {beds[0]}-{beds[-1]} beds a case"
    if scatter > COLLAPSE_DECADES:
        verdict = DIFFERS           # a case still to come can only widen the scatter
    else:
        verdict = AGREES if len(values) == len(TABLE1) else UNDECIDED
    return Claim(f"{scatter:.3f} decades over {cases} (the data span {spanned})", verdict,   # 3 places: a case may
                 scatter, cases)                                                            # lie at the edge


def scatter_by_bed(runs, ordinate, p_plus=reference.GYR_SCHMID_P_PLUS):
    """{seed: the six cases' scatter at P+ = 3.6 on that seed's beds, in decades}, over the seeds whose beds
    have every case steady there: how far the cross-case scatter moves from one set of beds to the next."""
    by_seed = {}
    for r in runs:
        if r.p_plus == p_plus:
            by_seed.setdefault(r.meta["params"]["seed"], {})[r.case] = ordinate.steady(r)
    return {seed: decades_apart([s.value for s in cases.values()]) for seed, cases in sorted(by_seed.items())
            if len(cases) == len(TABLE1) and all(s.state == "steady" for s in cases.values())}


def break_fraction(run, floor=0.0):
    """Where a run's ln v against depth changes slope, as a fraction of its bed's depth, over the slices whose
    v/u0 exceeds ``floor`` (nan without a profile or with fewer than six such slices)."""
    try:
        return profiles.slope_change(*profiles.normalized(run), floor)[1]
    except ValueError:
        return np.nan


def slope_break(runs, p_plus=reference.GYR_SCHMID_P_PLUS, floor=0.0):
    """Fig. 5: the break of ln v against depth, as a fraction of the bed's depth, over the beds (the slices
    above ``floor`` of u0)."""
    fractions = [f for f in (break_fraction(r, floor) for r in runs if r.p_plus == p_plus) if not np.isnan(f)]
    if not fractions:
        return Claim("no profile", UNDECIDED)
    mean, low, high = t_interval(fractions)
    low, high = (mean, mean) if np.isnan(low) else (low, high)
    text = f"{100 * mean:.0f} % ({100 * low:.0f} to {100 * high:.0f} %) of the depth, {bed_count(len(fractions))}"
    return Claim(text, AGREES if low <= BREAK_RANGE[1] and high >= BREAK_RANGE[0] else DIFFERS)


def height_of_rest(run):
    """y+ + H+ below which the run's grains nearly stop (analysis/profiles.py's vanish_height)."""
    return profiles.vanish_height(profiles.heights_plus(run), run.profiles["v_plus_mean"], slip(run))


def stop_height(runs, p_plus=reference.GYR_SCHMID_P_PLUS):
    """Fig. 6: the height below which the grains nearly stop, where the bed is deep enough to tell."""
    mine = [r for r in runs if r.p_plus == p_plus]
    if not mine:
        return Claim("no run", UNDECIDED)
    depth = min(r.bed_depth_plus for r in mine)
    if depth < reference.VANISH_HEIGHT_PLUS:
        return Claim(f"beds {depth:.0f} wall units deep", NOT_TESTABLE)
    heights = [height_of_rest(r) for r in mine]
    mean, low, high = t_interval(heights)
    low, high = (mean, mean) if np.isnan(low) else (low, high)
    return Claim(f"{mean:.1f} wall units, {bed_count(len(heights))}", AGREES if overlaps(low, high, reference.VANISH_HEIGHT_PLUS) else DIFFERS)


CLAIMS = ("v_t+ at P+ = 3.6 (paper ~0.25)", "n (paper 3)", "C of C P+^3 (paper ~5.4e-3)", "falls off above P+ = 10",
          "cross-case scatter at P+ = 3.6", "trend switch in 1.4 < P+ < 3.6", "decades (paper nearly 5)",
          "Fig. 5 slope change (paper ~20 %)", "Fig. 6: grains stop below 28 wall units")


def judge(runs, ordinate, cross_case=(), deep=()):
    """[Claim] of CLAIMS for a reading's runs (one case, several beds), its cross-case runs, and its runs on a
    bed deep enough for Fig. 6 (where there are none, Fig. 6 is judged on ``runs``)."""
    law = power_law(runs, ordinate)
    span_claim, span = decades(runs, ordinate)
    return [value_at(runs, ordinate), exponent(law), coefficient(law), fall_off(runs, ordinate, law),
            collapse(cross_case, ordinate, span), switch(runs, ordinate), span_claim,
            slope_break(runs, floor=ordinate.chosen.profile_floor),
            stop_height(deep or runs)]
