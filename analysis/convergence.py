"""How the steady top-layer velocity converges with the cell's area, and its value at the paper's
domain under three models of the size effect.

Two ladders of Case 5 bed sets at the quick depth, each of beds built one way (store/setups.py): real
contacts throughout (quick, cell20, and cell40real: its 960 d^2 beds settled with real contacts on the
large beds' step, contacts remade) and pre-settled soft (quicksoft, cell20soft, cell40, cell80: grains
100 times softer on a 10 times longer step until at rest, then stiffened; 1-2 % denser, docs/physics.md).
Within each ladder the runs are grouped by cell area and P+ and fitted by weighted least squares,

    v_t+(A) = v_inf + b A^-k,   k = 1/2 (C1: fluctuations of N ~ A grains), k = 1 (C2), and v_t+ = v_inf (C0),

each area weighted by the variance of its mean (the bed-to-bed spread over its beds, never below the
ladder's pooled relative bed-to-bed spread over the square root of their number: one bed's run's
standard error says nothing of another bed). The paper's domain, 400 x 100 wall units, is
A = 40 000 / d+^2 d^2 (8 264 d^2 for Case 5); each model's value there comes with a 95 % interval from
the fit's covariance, scaled by the reduced chi-square where the areas scatter more than their sigmas
(Birge ratio), and the spread across the models is what the size effect's form leaves open. The depth
bed sets (depth12, depth32: the 20 x 12 d cell 12 d and 14.5 d deep, soft-built) give v_t+ against bed
depth at each P+, against cell20soft's 6 d bed.
"""
from dataclasses import dataclass

import numpy as np
from scipy import stats

from analysis import figures, reference
from store import setups
from analysis.style import save, styled, subplots

LADDERS = (("settled with the real contacts", ("quick", "cell20", "cell40real")),
           ("pre-settled soft (K = 10)", ("quicksoft", "cell20soft", "cell40", "cell80")))
SOFT_LADDER = LADDERS[1][0]
DEPTH_PRESETS = ("cell20soft", "depth12", "depth32")     # 6, 12 and 14.5 d (32 wall units) on 20 x 12 d, soft


MODELS = (("C1", 0.5), ("C2", 1.0), ("C0", None))     # v_inf + b A^-k; C0: no size effect


@dataclass(frozen=True)
class Fit:
    v_inf: float
    b: float
    covariance: np.ndarray
    dof: int
    power: float = 0.5           # k of A^-k (None: no size effect)
    chi2: float = 0.0            # the weighted squared residual, before any scaling

    def at(self, area):
        """(value, 95 % half-width) of the model at ``area`` (d^2; infinity for the limit)."""
        x = np.array([1.0, 0.0 if np.isinf(area) or self.power is None else area ** -self.power])[:len(self.covariance)]
        value = self.v_inf + (self.b * x[1] if len(x) > 1 else 0.0)
        return float(value), float(stats.norm.ppf(0.975) * np.sqrt(x @ self.covariance @ x))


def fit(areas, values, sigmas, power=0.5):
    """Weighted least squares of v_inf + b A^-power (power None: v_inf alone); ValueError with fewer
    areas than the model has coefficients plus one."""
    a, v, s = (np.asarray(x, dtype=float) for x in (areas, values, sigmas))
    columns = [np.ones_like(a)] + ([] if power is None else [a ** -power])
    if len(np.unique(a)) < len(columns) + 1:
        needs = ("two", "three")[len(columns) - 1]
        raise ValueError(f"convergence: {len(np.unique(a))} cell areas; the fit needs {needs}")
    design = np.column_stack(columns)
    w = 1.0 / s ** 2
    normal = design.T @ (design * w[:, None])
    coef = np.linalg.solve(normal, design.T @ (w * v))
    dof = len(a) - len(columns)
    residual = v - design @ coef
    chi2 = float(np.sum(w * residual ** 2))
    scale = max(1.0, chi2 / dof) if dof > 0 else 1.0   # scatter beyond the sigmas
    return Fit(float(coef[0]), float(coef[1]) if power is not None else 0.0, np.linalg.inv(normal) * scale, dof,
               power, chi2)


def preset_points(runs, p_plus, presets, case=5):
    """[(bed set, mean bed depth H+, mean steady v_t+, its sigma, beds)] of the runs on the bed sets at this
    P+: sigma is the bed-to-bed standard error over several beds, else the run's own standard error."""
    out = []
    for name in presets:
        mine = [r for r in runs if r.meta["params"]["preset"] == name and r.case == case and abs(r.p_plus - p_plus) < 1e-9]
        if not mine:
            continue
        steady = [figures.steady_of(r) for r in mine]
        values = np.array([s.value for s in steady])
        sigma = (values.std(ddof=1) / np.sqrt(len(values)) if len(values) > 1 else steady[0].stderr)
        out.append((name, float(np.mean([r.bed_depth_plus for r in mine])), float(values.mean()),
                    max(float(sigma), 1e-12), len(values)))
    return out


def bed_spread(named):
    """The pooled relative bed-to-bed standard deviation of preset_points' rows with several beds
    (None if none has): what one bed alone may be off by, which its run's standard error is not."""
    several = [(n - 1, (s * np.sqrt(n) / v) ** 2) for _, _, v, s, n in named if n > 1 and v > 0]
    return float(np.sqrt(sum(k * r for k, r in several) / sum(k for k, _ in several))) if several else None


def widened(named, spread):
    """preset_points' rows with each sigma raised to at least ``spread`` times its value over
    sqrt(beds): a single bed's run's standard error says nothing of another bed, and two or
    three beds can agree by chance (two 40 x 24 d beds within 1.6 %: their standard error alone
    would weigh that area ten times the others)."""
    return [(name, h, v, max(s, spread * v / np.sqrt(n)) if spread else s, n) for name, h, v, s, n in named]


def area(name):
    domain = setups.BEDSETS[name].domain
    return domain.length * domain.width


def points(runs, p_plus, presets, case=5):
    """([(area in d^2, mean steady v_t+, its sigma, beds)], bed spread) of a ladder's runs at this P+;
    no area's sigma below the ladder's bed-to-bed spread over sqrt(beds) (widened)."""
    named = preset_points(runs, p_plus, presets, case)
    spread = bed_spread(named)
    return [(area(name), v, s, n) for name, _, v, s, n in widened(named, spread)], spread


def depth_markdown(p_plus, pts):
    """v_t+ against bed depth on the 20 x 12 d cell, each against the deepest bed's."""
    if not pts:
        return ""
    deepest = max(pts, key=lambda x: x[1])
    lines = [f"### Bed depth, 20 x 12 d cell, pre-settled soft, P+ = {p_plus:g}", "",
             "| bed set | bed depth H+ | beds | steady v_t+ | sigma | against the deepest |", "|---|---|---|---|---|---|"]
    lines += [f"| {name} | {h:.1f} | {n} | {v:.4g} | {s:.2g} | {v / deepest[2]:.3g} |" for name, h, v, s, n in
              sorted(pts, key=lambda x: x[1])]
    return "\n".join(lines + [""])


def markdown(title, p_plus, pts, result, d_plus, spread=None):
    lines = [f"### {title[0].upper() + title[1:]}, P+ = {p_plus:g}", "", "| cell area, d^2 | beds | steady v_t+ | sigma of the mean |",
             "|---|---|---|---|"]
    lines += [f"| {a:g} | {n} | {v:.4g} | {s:.2g} |" for a, v, s, n in pts]
    if spread:
        lines += ["", f"No sigma below the bed-to-bed spread of the areas with several beds, {100 * spread:.2g} % "
                      "(pooled relative standard deviation), over the square root of the beds: a single run's "
                      "standard error says nothing of another bed, and a few beds can agree by chance."]
    if isinstance(result, str):
        return "\n".join(lines + ["", result, ""])
    area_paper = reference.paper_area(d_plus)
    lines += ["", f"| model | v_inf | b | chi^2 / dof | at the paper's domain (A = {area_paper:.0f} d^2, 95 %) | "
                  "A -> infinity |", "|---|---|---|---|---|---|"]
    for (name, _), model in zip(MODELS, result):
        if isinstance(model, str):
            lines.append(f"| {name} | {model} | | | | |")
            continue
        paper, inf = model.at(area_paper), model.at(np.inf)
        lines.append(f"| {name} | {model.v_inf:.4g} | {model.b:.4g} | "
                     f"{model.chi2:.2g} / {model.dof} | {paper[0]:.3g} +- {paper[1]:.2g} | {inf[0]:.3g} +- {inf[1]:.2g} |")
    values = [m.at(area_paper)[0] for m in result if not isinstance(m, str)]
    if len(values) > 1:
        lines += ["", f"Across the models the paper's domain lies at {min(values):.3g} to {max(values):.3g} "
                      f"({100 * (max(values) / min(values) - 1):.0f} % apart): the size effect's form is open to that."]
    return "\n".join(lines + [""])


def fits(pts):
    """[Fit or why not] of MODELS on a ladder's points; a string if none can be fitted."""
    out = []
    for _, power in MODELS:
        try:
            out.append(fit([x[0] for x in pts], [x[1] for x in pts], [x[2] for x in pts], power))
        except ValueError as e:
            out.append(str(e))
    return out if not all(isinstance(m, str) for m in out) else out[0]


def methods_at(runs, area_d2, p_plus):
    """The two bed methods side by side at one cell area: [(ladder, beds, mean steady v_t+, sigma)], each sigma
    widened by its whole ladder's bed-to-bed spread, as in its fit (points)."""
    out = []
    for title, presets in LADDERS:
        pts, _ = points(runs, p_plus, presets)
        out += [(title, n, v, s) for a, v, s, n in pts if a == area_d2]
    return out


def ratio_text(v, s, v_ref, s_ref):
    """v / v_ref with its sigma from both (independent beds)."""
    r = v / v_ref
    return f"{r:.3g} +- {r * np.hypot(s / v, s_ref / v_ref):.2g}"


def study(runs, p_values, d_plus):
    """(markdown lines, [(P+, ladder index, title, points, fits or why not)], [(P+, depth points)])."""
    text, cells, depths = [], [], []
    for p_plus in p_values:
        section, spreads = [], {}
        for k, (title, presets) in enumerate(LADDERS):
            pts, spreads[title] = points(runs, p_plus, presets)
            if not pts:
                continue
            result = fits(pts)
            section.append(markdown(title, p_plus, pts, result, d_plus, spreads[title]))
            cells.append((p_plus, k, title, pts, result))
        side = methods_at(runs, area("cell40"), p_plus)
        if len(side) > 1:
            section.append("\n".join([f"### The two bed methods at 960 d^2, P+ = {p_plus:g}", "",
                                       "| method | beds | steady v_t+ | sigma | against the soft-built |", "|---|---|---|---|---|"] +
                                      [f"| {t} | {n} | {v:.4g} | {s:.2g} | "
                                       f"{ratio_text(v, s, *side[-1][2:]) if k < len(side) - 1 else '1'} |"
                                       for k, (t, n, v, s) in enumerate(side)]
                                      + [""]))
        deep = widened(preset_points(runs, p_plus, DEPTH_PRESETS), spreads.get(SOFT_LADDER))   # all soft-built beds
        if deep:
            depths.append((p_plus, deep))
        if section or deep:
            text += [f"## P+ = {p_plus:g}", ""] + section + [depth_markdown(p_plus, deep)]
    return text, cells, depths


@styled
def figure(cells, depths, d_plus):
    """A row per P+: steady v_t+ (2 sigma bars) against A^(-1/2) per ladder with its fit C1, and
    against bed depth; linear axes, each row its own scale."""
    p_values = sorted({c[0] for c in cells} | {d[0] for d in depths})
    fig, axes = subplots(len(p_values), 2, figsize=(7.2, 2.6 * len(p_values)), squeeze=False)
    for (by_area, by_depth), p_plus in zip(axes, p_values):
        for _, k, title, pts, result in (c for c in cells if c[0] == p_plus):
            areas = np.array([x[0] for x in pts])
            line = by_area.errorbar(areas ** -0.5, [x[1] for x in pts], yerr=[2 * x[2] for x in pts], fmt="os"[k],
                                    mfc="none" if k else None, label=title)
            for model, ls in zip(result if not isinstance(result, str) else (), ("-", "--", ":")):
                if not isinstance(model, str):
                    xs = np.linspace(0, areas.min() ** -0.5, 40)
                    by_area.plot(xs, model.v_inf + model.b * xs ** (2 * (model.power or 0)), ls, lw=0.8,
                                 color=line[0].get_color())
        for deep in (d for q, d in depths if q == p_plus):
            by_depth.errorbar([x[1] for x in deep], [x[2] for x in deep], yerr=[2 * x[3] for x in deep], fmt="s-",
                              mfc="none", label="20 x 12 d cell, soft-built")
        if not any(q == p_plus for q, _ in depths):
            by_depth.text(0.5, 0.5, "no depth runs yet", transform=by_depth.transAxes, ha="center", color="0.5")
        by_area.axvline(reference.paper_area(d_plus) ** -0.5, color="0.5", lw=0.6, ls=":", label="the paper's domain")
        by_area.set_xlabel(r"$A^{-1/2}$ (1/d)")
        by_depth.set_xlabel("bed depth $H_+$")
        for ax in (by_area, by_depth):
            ax.set_ylabel(rf"steady $v_{{t,+}}$, $P_+$ = {p_plus:g}")
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=5)
    fig.tight_layout()
    return fig


def report(runs, root, out, p_values=(1.4, 3.6, 7.1)):
    """The convergence study's blocks over ``runs`` (loaded), its figure in ``out``."""
    from engines import units
    d_plus = units.case(5).d_plus
    text, cells, depths = study(runs, p_values, d_plus)
    if cells or depths:
        save(figure(cells, depths, d_plus), out, "fig_convergence")
    return {"convergence": "\n".join(text) if text else "No complete run yet."}
