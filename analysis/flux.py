"""The Shields threshold as the laminar experiments locate it (Lobkovsky et al. 2008): the bedload flux q* of each
bed held at a theta, then q* = a (theta - theta_c)^b with b free fitted to the resolved fluxes and extrapolated to
zero.

- A run's flux: the mean of its ``q_star`` series (engines/measures.py particle_flux) over the decision window of
  analysis/decide.py (the last third of the run: 213-320 t+ of a 320 t+ run), its standard error from batch
  means of five autocorrelation times, and its state by the same test: steady, locked (decided zero: a bed at
  rest), locking, accelerating or undecided. Only steady fluxes above zero enter the fit.
- A run the first cap leaves UNDECIDED (neither steady nor locked) is held to a second cap on its own bed
  (studies/flux.py HELD_LONGER), and the held run's state stands, the first cap's beside it; one still
  undecided there is reported so and enters no fit.
- The fit: for each theta_c below the lowest theta fitted, ln q* = ln a + b ln(theta - theta_c) by least squares;
  theta_c minimises the residual (profile least squares, MIN_THETAS distinct thetas at least). Its interval: a
  bootstrap over the beds (seeds) and, within each drawn bed, its thetas, as analysis/claims.py's power law.
  A bed enters the fit once it has steady fluxes at MIN_THETAS thetas of its own (MIN_THETAS_FIXED with b
  fixed), so that every draw can be fitted (a rule added on 2026-12-23, when the second bed had one theta).
- Viscous similarity: a run at another's theta and R* (d, u* and nu scaled) is a bed drawn as the others are, so
  its q* is judged against the 95 % prediction interval of a new bed's flux from the original beds' at that theta
  (Student t with n - 1 degrees of freedom on their spread, the twin's own standard error added in quadrature).
- The bed-height offset of Lobkovsky et al. (half a grain) changes nothing here: the coupled flow imposes its
  stress at the lid, the same at every height above the grains, so theta does not depend on where the bed's
  surface is put. Their theta came from the flow rate and the fluid depth, which the offset changes.
Every criterion here was fixed on 2026-12-23, before the runs of studies/flux.py existed.
"""
from dataclasses import dataclass, replace

import numpy as np
from scipy import stats

from analysis import decide, reference, shields
from analysis.steady import DEFAULT_WINDOW
from analysis.style import block, finish, styled, subplots
from store import stored

MIN_THETAS = 4            # three parameters and one degree of freedom
MIN_THETAS_FIXED = 3      # b fixed at Lobkovsky et al.'s: two parameters and one degree of freedom
BOOTSTRAP = 1000
SEED = 20080605           # the bootstrap's generator: the same interval at every regeneration
GRID = 400                # theta_c's profile grid, from 0 to the lowest theta fitted
UNDECIDED = ("locking", "accelerating", "undecided")   # the states a run is held longer for


def _decision(run, window=DEFAULT_WINDOW):
    return decide.decide(run.series["t_plus"], run.series["q_star"], run.meta["params"]["ramp_t_plus"], window)


def run_flux(run, window=DEFAULT_WINDOW, continued=True):
    """One bed at one theta: {d_mm, theta, seed, decision, first, held_to} of its q_star series over ``window``
    (``decision`` that of the run held longer, StoredRun.continued, where one is stored and ``continued``;
    ``first`` the run's own); None without the column."""
    if "q_star" not in run.series:
        return None
    c, p = run.meta["case"], run.meta["params"]
    first = _decision(run, window)
    longer = run.continued if continued else None
    return dict(name=run.name, d_mm=1e3 * c["d"], theta=round(c["shields_of_u_star"], 6), r_star=c["d_plus"],
                seed=p["seed"], first=first, decision=_decision(longer, window) if longer is not None else first,
                held_to=float(longer.series["t_plus"][-1]) if longer is not None else None)


def undecided_at_cap(found):
    """The names of the rows whose run's own cap left its flux UNDECIDED: the runs to hold longer."""
    return sorted(r["name"] for r in found if r["first"].state in UNDECIDED)


def fitted(row):
    return row["decision"].state == "steady" and row["decision"].value > 0


def _profile(theta, q, grid):
    """Residual sum of squares of ln q on ln(theta - theta_c), a row per theta_c of ``grid``, and (b, ln a)."""
    x = np.log(theta[None, :] - grid[:, None])
    y = np.log(q)[None, :]
    xm, ym = x.mean(axis=1, keepdims=True), y.mean(axis=1, keepdims=True)
    b = np.sum((x - xm) * (y - ym), axis=1) / np.sum((x - xm) ** 2, axis=1)
    log_a = ym[:, 0] - b * xm[:, 0]
    rss = np.sum((y - log_a[:, None] - b[:, None] * x) ** 2, axis=1)
    return rss, b, log_a


def fit(points, b=None):
    """(theta_c, a, b) of q* = a (theta - theta_c)^b through [(theta, q*)], q* > 0; None with fewer than
    MIN_THETAS distinct thetas (MIN_THETAS_FIXED with ``b`` given: then q*^(1/b) is a straight line in theta,
    and theta_c where it reaches zero)."""
    theta, q = (np.array(v, dtype=float) for v in zip(*points)) if points else (np.array([]), np.array([]))
    if b is not None:
        if np.unique(theta).size < MIN_THETAS_FIXED:
            return None
        slope, intercept = np.polyfit(theta, q ** (1.0 / b), 1)
        return float(-intercept / slope), float(slope ** b), float(b)
    if np.unique(theta).size < MIN_THETAS:
        return None
    top = theta.min() * (1 - 1e-6)
    grid = np.linspace(0.0, top, GRID)
    rss, _, _ = _profile(theta, q, grid)
    k = int(np.argmin(rss))
    fine = np.linspace(grid[max(k - 1, 0)], grid[min(k + 1, GRID - 1)], 101)
    rss, b, log_a = _profile(theta, q, fine)
    j = int(np.argmin(rss))
    return float(fine[j]), float(np.exp(log_a[j])), float(b[j])


@dataclass(frozen=True)
class Threshold:
    theta_c: float
    interval: tuple
    a: float
    b: float
    b_interval: tuple
    points: int
    beds: int


def entering(rows, b=None):
    """{seed: [(theta, q*)]} of the beds whose own steady fluxes could fix the fit (MIN_THETAS distinct thetas,
    MIN_THETAS_FIXED with b fixed): a bed of fewer would leave a bootstrap draw of it alone unfitted."""
    beds = {}
    for r in sorted(rows, key=lambda r: (r["seed"], r["theta"])):
        if fitted(r):
            beds.setdefault(r["seed"], []).append((r["theta"], r["decision"].value))
    least = MIN_THETAS if b is None else MIN_THETAS_FIXED
    return {seed: points for seed, points in beds.items() if len({t for t, _ in points}) >= least}


def bed_by_bed(rows, b=None):
    """{seed: (theta_c, a, b)} of each entering bed fitted alone: how far the beds agree before they are pooled."""
    return {seed: fit(points, b) for seed, points in entering(rows, b).items()}


def threshold(rows, b=None):
    """The Threshold of one grain size's flux rows, with the bootstrap over beds (b free, or fixed at ``b``);
    None if it cannot be fitted (analysis/flux.py entering: which beds enter)."""
    beds = entering(rows, b)
    points = [pt for b in beds.values() for pt in b]
    best = fit(points, b)
    if best is None:
        return None
    rng = np.random.default_rng(SEED)
    keys = sorted(beds)
    draws = []
    for _ in range(BOOTSTRAP):
        chosen = [beds[keys[k]] for k in rng.integers(len(keys), size=len(keys))]
        found = fit([bed[i] for bed in chosen for i in rng.integers(len(bed), size=len(bed))], b)
        if found is not None:
            draws.append(found)
    d = np.array(draws) if draws else np.full((1, 3), np.nan)
    band = lambda k: tuple(float(x) for x in np.percentile(d[:, k], [2.5, 97.5]))   # noqa: E731
    return Threshold(best[0], band(0), best[1], best[2], band(2), len(points), len(beds))


def loaded(declared, root, longer=None):
    """(the declared runs stored, each with its run held longer attached where that is stored, the names of the
    rest, the held runs not yet stored among them). ``longer``: {a declared run's description: its run held
    longer (a Run)}."""
    names = {r.description for r in declared}
    longer = {first: h for first, h in (longer or {}).items() if first in names}
    done, missing = stored.of_declared(declared, root)
    held, missing_held = stored.of_declared(list(longer.values()), root)
    held = {h.name: h for h in held}
    done = [replace(r, continued=held.get(longer[r.name].description)) if r.name in longer else r for r in done]
    return done, missing + [f"{r.name} (no q_star column)" for r in done if "q_star" not in r.series] + missing_held


def flux_rows(done, window=DEFAULT_WINDOW, continued=True):
    """The flux rows (run_flux) of stored runs, by size, theta and seed."""
    found = [f for f in (run_flux(r, window, continued) for r in done) if f is not None]
    return sorted(found, key=lambda r: (r["d_mm"], r["theta"], r["seed"]))


def rows(declared, root, longer=None):
    """(flux rows of the declared runs that have a q_star series, the names of the rest, the held runs not yet
    stored among them): loaded, then flux_rows."""
    done, missing = loaded(declared, root, longer)
    return flux_rows(done), missing


def twin_row(twin, root, longer=None):
    """The flux row of the similarity twin (a declared Run) under ``root``, None while it is not stored."""
    found = rows([twin], root, longer)[0]
    return found[0] if found else None


def by_size(found):
    out = {}
    for r in found:
        out.setdefault(r["d_mm"], []).append(r)
    return out


def _flux_text(d):
    return f"{d.value:.2g} ({d.state})" if d.state != "locked" else "0 (locked)"


def _cell(r):
    if r["held_to"] is None:
        return _flux_text(r["decision"])
    return f"{_flux_text(r['first'])}, held to {r['held_to']:g} t+: {_flux_text(r['decision'])}"


def flux_table(found):
    lines = ["| d, mm | theta | beds: q* over the last third (state) |", "|---|---|---|"]
    for d_mm, sized in by_size(found).items():
        for theta in sorted({r["theta"] for r in sized}):
            cells = "; ".join(f"seed {r['seed']}: {_cell(r)}" for r in sized if r["theta"] == theta)
            lines.append(f"| {d_mm:g} | {theta:.3g} | {cells} |")
    return lines


def interval_text(law):
    return f"{law.interval[0]:.3f}-{law.interval[1]:.3f}" if law.beds > 1 else "one bed: no interval"


def alone_text(sized):
    """Each entering bed's theta_c and b fitted alone (b free); theta_c = 0 is the fit's bound."""
    fits = bed_by_bed(sized)
    return "; ".join(f"seed {seed}: " + (f"{c:.3f}" if c > 0 else "0 (its bound)") + f", b {b:.2f}"
                     for seed, (c, _, b) in fits.items()) or "-"


def threshold_row(d_mm, sized):
    """A size's row of the threshold table: theta_c and b with their intervals, against the experiments, each
    bed alone, and theta_c with b fixed at Lobkovsky et al.'s."""
    law, fixed = threshold(sized), threshold(sized, reference.LOBKOVSKY_FLUX_EXPONENT[0])
    with_b = f"fewer than {MIN_THETAS_FIXED} thetas"
    if fixed:
        judged = f"; {fixed.points} fluxes, {fixed.beds} beds: {shields.laminar_text(*fixed.interval)}" \
            if fixed.beds > 1 else ""
        with_b = f"{fixed.theta_c:.3f} ({interval_text(fixed)}{judged})"
    if law is None:
        return (f"| {d_mm:g} | fewer than {MIN_THETAS} thetas with a steady flux | - | - | {with_b} | "
                f"{sum(map(fitted, sized))} | - | - |")
    lo, hi = law.interval
    if law.beds < 2:                # a bed-to-bed interval is what the comparison is judged on
        return (f"| {d_mm:g} | {law.theta_c:.3f} (one bed: no interval) | {law.b:.2f} | - | {with_b} | {law.points}, 1 | "
                "not judged on one bed | not judged on one bed |")
    return (f"| {d_mm:g} | {law.theta_c:.3f} ({interval_text(law)}) | {law.b:.2f} ({law.b_interval[0]:.2f}-"
            f"{law.b_interval[1]:.2f}) | {alone_text(sized)} | {with_b} | {law.points}, {law.beds} | {shields.laminar_text(lo, hi)} | "
            f"{reference.laminar_verdict(lo, hi, reference.REGIME_NOT_STATED)[0][1]} |")


def summary(found):
    """A sentence a size: theta_c b free and with b fixed, each with its interval over beds and where it lies
    against the laminar experiments once two beds enter it."""
    b = reference.LOBKOVSKY_FLUX_EXPONENT[0]

    def said(law, label):
        if law is None:
            return f"{label}, not fitted yet"
        if law.beds < 2:
            return f"{label}, {law.theta_c:.3f} from one bed, not judged"
        return (f"{label}, {law.theta_c:.3f} ({interval_text(law)} over {law.beds} beds; "
                f"{shields.laminar_text(*law.interval)})")
    return " ".join(f"d = {d_mm:g} mm: theta_c {said(threshold(sized), 'b free')}; "
                    f"{said(threshold(sized, b), f'b = {b:g}')}." for d_mm, sized in by_size(found).items())


def markdown(found, missing):
    b, pm = reference.LOBKOVSKY_FLUX_EXPONENT
    head = ["", "theta_c from q* = a (theta - theta_c)^b, b free, over the steady fluxes above zero (95 %: bootstrap "
            "over beds and, within them, thetas), against the laminar experiments:", "",
            f"| d, mm | theta_c | b (Lobkovsky et al. 2008: {b:g} ± {pm:g}) | each bed alone: theta_c, b | "
            f"theta_c with b = {b:g} | fluxes, beds | laminar experiments | Rice et al. (2017), regime not stated |",
            "|---|---|---|---|---|---|---|---|"]
    rows = [threshold_row(d_mm, sized) for d_mm, sized in by_size(found).items()]
    older = sum(m.endswith("(no q_star column)") for m in missing)
    made = len(found) + sum(r["held_to"] is not None for r in found)      # a row held longer is two runs
    left = [f"Still to run: {len(missing)} of the sweep's {made + len(missing)} runs (yade_scripts/flux.table; "
            f"the similarity twin apart), "
            f"{older} of them watched before runs recorded q*, to be run again."] if missing else []
    return "\n".join(flux_table(found) + head + rows + [""] * bool(left) + left) + "\n"


def for_diagram(found):
    """[(d_mm, R*, theta_c, interval, reading)] of each size's threshold fitted over two beds or more, b free and
    with b fixed at Lobkovsky et al.'s (the reading names which), for the Shields diagram."""
    b = reference.LOBKOVSKY_FLUX_EXPONENT[0]
    out = []
    for d_mm, sized in by_size(found).items():
        r_star = float(np.mean([r["r_star"] for r in sized]))
        for law, reading in ((threshold(sized), "b free"), (threshold(sized, b), f"b = {b:g}")):
            if law is not None and law.beds > 1:
                out.append((d_mm, r_star, law.theta_c, law.interval, reading))
    return out


@styled
def figure(found):
    """q* against theta for each size (open: a bed at rest, drawn at the axis' floor), with its fit."""
    fig, ax = subplots(figsize=(4.2, 3.4))
    floor = 1e-6
    for d_mm, sized in by_size(found).items():
        colour, marker = shields.size_style(d_mm)
        ok = [r for r in sized if fitted(r)]
        rest = [r for r in sized if not fitted(r)]
        ax.plot([r["theta"] for r in ok], [r["decision"].value for r in ok], marker, color=colour, ms=4,
                label=f"d = {d_mm:g} mm")
        ax.plot([r["theta"] for r in rest], [floor] * len(rest), marker, color=colour, mfc="none", ms=4)
        law = threshold(sized)
        if law is not None:          # drawn down to a hundredth of the least flux: the extrapolation's tail
            theta = np.linspace(law.theta_c * 1.001, max(r["theta"] for r in sized), 400)
            q = law.a * (theta - law.theta_c) ** law.b
            shown = q >= 0.01 * min(r["decision"].value for r in ok)
            ax.plot(theta[shown], q[shown], "-", color=colour, lw=0.8,
                    label=f"fit, theta_c = {law.theta_c:.3f}" + (" (one bed)" if law.beds < 2 else ""))
    return finish(fig, ax, "$\\theta$", "$q^*$ (open: at rest)", yscale="log", legend=5)


def similarity(twin, originals, level=0.95):
    """(the twin's q*, the ``level`` prediction interval of a new bed's q* from the steady ``originals``, inside or
    not); None with fewer than two steady originals or the twin not steady."""
    q = np.array([r["decision"].value for r in originals if fitted(r)])
    if q.size < 2 or not fitted(twin):
        return None
    value = twin["decision"].value
    half = stats.t.ppf(0.5 + level / 2, q.size - 1) * np.sqrt(q.var(ddof=1) * (1 + 1 / q.size)
                                                             + twin["decision"].stderr ** 2)
    lo, hi = float(q.mean() - half), float(q.mean() + half)
    return value, (lo, hi), bool(lo <= value <= hi)


def similarity_text(row, found):
    """The similarity line of the flux page: the twin's flux row (None: not committed) against the original beds at
    its theta and R*."""
    if row is None:
        return "Viscous similarity: its run (d, u* and nu scaled, theta and R* kept) is not committed yet."
    same = [r for r in found if r["theta"] == row["theta"] and abs(r["r_star"] - row["r_star"]) < 1e-6 * row["r_star"]]
    head = (f"Viscous similarity: at theta = {row['theta']:.3g}, R* = {row['r_star']:.3g}, grains of {row['d_mm']:g} mm, "
            f"q* = {_cell(row)}")
    if not fitted(row):
        return head + "; not judged until its flux is steady (held longer, as the sweep's runs are)."
    judged = similarity(row, same)
    if judged is None:
        return head + f", against {len(same)} original beds: not judged (fewer than two of them steady)."
    value, (lo, hi), inside = judged
    return (head + f", against the {len(same)} original beds' 95 % prediction interval of a new bed, {lo:.3g}-{hi:.3g}: "
            + ("the same flux." if inside else "a different flux."))


def report(found, missing, twin, out):
    """The flux page's blocks from the sweep's flux rows (flux_rows), the runs still missing and the twin's row."""
    blocks = block("flux", found, missing, markdown, figure, out)
    blocks["similarity"] = similarity_text(twin, found)
    return blocks
