"""The bed surface's own size effect: the highest sphere, an extreme value, against cell area.

The paper puts the bed surface at the highest particle; its height above the mean of the
column tops (the highest sphere top of each d-wide column, surface.csv beside each bed.json)
grows with the number of columns N, i.e. with the cell's area in d^2. From the settled beds
alone, with no flow: the measured excess (max - mean top) / d of every bed against its
area, and an extreme-value extrapolation. The column tops of all beds, each less its bed's
mean, are pooled; their upper tail above the TAIL_QUANTILE is a generalized Pareto
distribution (peaks over threshold, fitted by maximum likelihood); the highest of N
columns taken as independent then has the quantiles F^-1(q^(1/N)). Reported: the median
of that highest top for the paper's domain (400 x 100 wall units, 40 000 / d+^2 d^2) with
two intervals, the 5-95 % range of the highest top itself and the 90 % bootstrap interval
of its median (beds resampled); and the same prediction, fitted without the beds of the largest
area, against what those beds measured.
"""
import glob
import os

import numpy as np
from scipy import stats

from analysis import reference
from store import results
from analysis.style import finish, save, styled, subplots
from engines import units

TAIL_QUANTILE = 0.8        # the tail above this quantile of the pooled column tops is fitted
BOOTSTRAP = 200            # resamples of the beds for the median's interval


def beds(root, presets=None, case=5):
    """[(name, bed record, column tops / d less their mean)] of every bed of ``case`` (at its own
    friction velocity: not the Shields sweep's) with a surface.csv. Each set of grains counts once:
    a bed derived from another (other contacts, the same grains), a bed settled on past rest (the same
    bed later, preset quicklong) and a bed whose column tops repeat one already read (the contacts
    bed set's seed-1 bed is the quick one, bit for bit) are skipped, the copy's name added to the first's."""
    found = []
    for path in sorted(glob.glob(os.path.join(root, "*", "beds", "*", "surface.csv"))):
        folder = os.path.dirname(path)
        preset = os.path.basename(os.path.dirname(os.path.dirname(folder)))
        bed = results.read_json(os.path.join(folder, "bed.json"))
        if (presets and preset not in presets) or bed["case"]["case"] != case or "derived_from" in bed or \
                bed.get("extra_t_plus", 0) > 0 or bed["case"]["u_star"] != units.case(case, bed["case"]["convention"]).u_star:
            continue
        tops = results.read_csv(path)["top_m"] / bed["case"]["d"]
        name = f"{preset}/{os.path.basename(folder)}"
        same = next((x for x in found if np.array_equal(x[2], tops)), None)
        if same is not None:
            same[0] += f" = {name}"
            continue
        found.append([name, bed, tops])
    return [(name, bed, tops - tops.mean()) for name, bed, tops in found]


def area_d2(bed):
    return bed["cell_m"][0] * bed["cell_m"][1] / bed["case"]["d"] ** 2


def tail_fit(deviations, quantile=TAIL_QUANTILE):
    """(threshold, shape xi, scale, tail fraction) of the generalized Pareto upper tail."""
    x = np.sort(np.asarray(deviations, dtype=float))
    u = float(np.quantile(x, quantile))
    excess = x[x > u] - u
    xi, _, sigma = stats.genpareto.fit(excess, floc=0.0)
    return u, float(xi), float(sigma), excess.size / x.size


def highest_quantile(fit, n, q=0.5):
    """The q-quantile of the highest of n columns drawn from the fitted distribution's tail."""
    u, xi, sigma, p = fit
    exceed = 1.0 - q ** (1.0 / n)                 # P(one column above the answer)
    if exceed >= p:
        raise ValueError(f"surface: {n} columns are too few for the tail above the {1 - p:.0%} quantile")
    return u + float(stats.genpareto.ppf(1.0 - exceed / p, xi, loc=0.0, scale=sigma))


def predict(groups, n, rng=None, resamples=None):
    """(median, (5 %, 95 %) of the highest top, (5 %, 95 %) bootstrap of the median) for n columns
    from the pooled deviations of ``groups`` (one array per bed)."""
    rng = rng or np.random.default_rng(1)
    fit = tail_fit(np.concatenate(groups))
    boot = [highest_quantile(tail_fit(np.concatenate([groups[k] for k in rng.integers(0, len(groups), len(groups))])), n)
            for _ in range(resamples or BOOTSTRAP)]
    return (highest_quantile(fit, n), (highest_quantile(fit, n, 0.05), highest_quantile(fit, n, 0.95)),
            tuple(np.quantile(boot, (0.05, 0.95))))


def analyse(found):
    groups = [dev for _, _, dev in found]
    d_plus = found[0][1]["case"]["d_plus"]
    paper = reference.paper_area(d_plus)
    out = dict(rows=[(name, area_d2(bed), dev.size, float(dev.max())) for name, bed, dev in found],
               paper_area_d2=paper, paper=predict(groups, paper), fit=tail_fit(np.concatenate(groups)), d_plus=d_plus)
    areas = np.array([area_d2(bed) for _, bed, _ in found])
    largest = np.flatnonzero(areas == areas.max())
    rest = [g for k, g in enumerate(groups) if k not in largest]
    if len(rest) >= 2:
        n = groups[largest[0]].size
        out["check"] = ([found[k][0] for k in largest], n, [float(groups[k].max()) for k in largest], predict(rest, n))
    return out


def markdown(out):
    u, xi, sigma, p = out["fit"]
    med, spread, boot = out["paper"]
    lines = ["| bed | area, d^2 | columns | highest top - mean top, d |", "|---|---|---|---|"]
    lines += [f"| {name} | {a:.0f} | {n} | {x:.3f} |" for name, a, n, x in out["rows"]]
    lines += ["", f"Tail of the pooled column tops (less each bed's mean): above {u:.3f} d (the {TAIL_QUANTILE:.0%} "
              f"quantile), generalized Pareto shape {xi:.3f}, scale {sigma:.3f} d"
              + (f" (bounded: upper end {u - sigma / xi:.3f} d above the mean top)" if xi < 0 else "") + ".", "",
              f"The paper's domain (400 x 100 wall units = {out['paper_area_d2']:.0f} d^2 at d+ = {out['d_plus']:.2f}): "
              f"highest top {med:.3f} d above the mean top (median; the highest top itself 5-95 %: {spread[0]:.3f} to "
              f"{spread[1]:.3f} d; the median's 90 % bootstrap interval over the beds: {boot[0]:.3f} to {boot[1]:.3f} d)."]
    if "check" in out:
        names, n, measured, (m, s, b) = out["check"]
        lines += ["", f"Check, fitted without the largest beds ({', '.join(names)}, {n} columns each): predicted "
                  f"{m:.3f} d (5-95 %: {s[0]:.3f} to {s[1]:.3f}), measured {', '.join(f'{x:.3f}' for x in measured)} d."]
    return "\n".join(lines) + "\n"


@styled
def figure(out):
    fig, ax = subplots(figsize=(4.2, 3.2))
    a = np.array([r[1] for r in out["rows"]])
    ax.plot(a, [r[3] for r in out["rows"]], "o", ms=4, label="beds: highest top - mean top")
    u, xi, sigma, p = out["fit"]
    grid = np.geomspace(max(a.min() / 2, 1.0 / (1.0 - TAIL_QUANTILE) * 2), out["paper_area_d2"] * 2, 60)
    n = grid                                      # columns d wide: one per d^2
    ax.plot(grid, [highest_quantile(out["fit"], k) for k in n], "k-", lw=1, label="tail fit: median")
    ax.fill_between(grid, [highest_quantile(out["fit"], k, 0.05) for k in n],
                    [highest_quantile(out["fit"], k, 0.95) for k in n], color="0.85", lw=0, label="5-95 %")
    ax.axvline(out["paper_area_d2"], color="C3", ls=":", lw=1, label="the paper's domain")
    return finish(fig, ax, "cell area, $d^2$ (columns)", "highest top - mean top, $d$", xscale="log")


def report(root, out, case=5):
    """The surface study's block over every settled bed of ``case`` under ``root``, fig_surface in ``out``."""
    found = beds(root, case=case)
    if len(found) < 2:
        return {"surface": f"{len(found)} beds of case {case} with column tops; the tail fit needs two or more."}
    result = analyse(found)
    save(figure(result), out, "fig_surface")
    return {"surface": markdown(result)}
