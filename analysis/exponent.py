"""How far Fig. 4's exponent n of v = C P+^n can be trusted over the runs of several cases and beds: beside the
fit of analysis/claims.py (its bootstrap draws beds, seeds pooled across cases), a bootstrap that draws cases,
then each drawn case's beds, then each drawn bed's runs (the cases are what the fit spans in P+; seed k of one
case shares nothing with seed k of another); the range of n with each run left out in turn; and the slope of
the well-resolved runs alone (WELL_RESOLVED <= P+ < 10), where no run creeps near its settling residual.
Fixed on 2026-12-23 before these intervals were computed.
"""
from dataclasses import dataclass

import numpy as np

from analysis import claims, reference

WELL_RESOLVED = 2.0
BOOTSTRAP = 2000
SEED = 20102


@dataclass(frozen=True)
class Exponent:
    n: float
    by_beds: tuple          # claims.power_law's 95 % interval (beds drawn, seeds pooled)
    by_cases: tuple         # 95 %: cases, their beds, the beds' runs drawn
    left_out: tuple         # (least, largest) n with one run left out
    well_resolved: float    # n over WELL_RESOLVED <= P+ < 10
    well_resolved_band: tuple
    points: int
    well_points: int


def points(runs, ordinate, low=0.0, below=reference.FIT_BELOW_P_PLUS):
    """{case: {seed: [(P+, v)]}} of the steady resolved runs with low <= P+ < below."""
    out = {}
    for r in runs:
        if low <= r.p_plus < below:
            s = ordinate.steady(r)
            if s.state == "steady":
                out.setdefault(r.case, {}).setdefault(r.meta["params"]["seed"], []).append((r.p_plus, s.value))
    return {c: {k: sorted(v) for k, v in sorted(b.items())} for c, b in sorted(out.items())}


def _slope(pts):
    return claims.line(pts)[0] if len({p for p, _ in pts}) >= 2 else np.nan


def by_cases(nested, draws=BOOTSTRAP, seed=SEED):
    """The 95 % interval of n over draws of cases, their beds and the beds' runs."""
    rng = np.random.default_rng(seed)
    cases = list(nested.values())
    found = []
    for _ in range(draws):
        sample = []
        for case in (cases[k] for k in rng.integers(len(cases), size=len(cases))):
            beds = list(case.values())
            for bed in (beds[k] for k in rng.integers(len(beds), size=len(beds))):
                sample += [bed[i] for i in rng.integers(len(bed), size=len(bed))]
        found.append(_slope(sample))
    found = np.array(found)
    return tuple(float(x) for x in np.percentile(found[np.isfinite(found)], [2.5, 97.5]))


def flat(nested):
    return [pt for case in nested.values() for bed in case.values() for pt in bed]


def left_out(pts):
    """(least, largest) n with one point left out in turn."""
    n = [_slope(pts[:i] + pts[i + 1:]) for i in range(len(pts))]
    return float(np.nanmin(n)), float(np.nanmax(n))


def exponent(runs, ordinate=claims.Ordinate()):
    """The Exponent of the runs read by ``ordinate``; None with fewer than two distinct P+."""
    nested, well = points(runs, ordinate), points(runs, ordinate, WELL_RESOLVED)
    law = claims.power_law(runs, ordinate)
    if law is None:
        return None
    pts = flat(nested)
    return Exponent(law.n, law.n_interval, by_cases(nested), left_out(pts), _slope(flat(well)),
                    by_cases(well) if len(flat(well)) > 2 else (np.nan, np.nan), len(pts), len(flat(well)))


def markdown(e, label):
    """One table row of ``e`` (the header is HEADER)."""
    inside = lambda band: "inside" if band[0] <= reference.EXPONENT <= band[1] else "outside"   # noqa: E731
    return (f"| {label} | {e.n:.2f} ({e.points}) | {e.by_beds[0]:.2f} to {e.by_beds[1]:.2f} ({inside(e.by_beds)}) | "
            f"{e.by_cases[0]:.2f} to {e.by_cases[1]:.2f} ({inside(e.by_cases)}) | {e.left_out[0]:.2f} to "
            f"{e.left_out[1]:.2f} | {e.well_resolved:.2f} ({e.well_points}; {e.well_resolved_band[0]:.2f} to "
            f"{e.well_resolved_band[1]:.2f}, {inside(e.well_resolved_band)}) |")


HEADER = ("| runs | n (runs) | 95 %, beds drawn | 95 %, cases, beds and runs drawn | one run left out | "
          f"n over {WELL_RESOLVED:g} <= P+ < 10 (runs; 95 % over cases and beds) |\n|---|---|---|---|---|---|")
