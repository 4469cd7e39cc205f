"""How the steady top-layer velocity converges with the cell's area (issue 12), and its value
extrapolated to the paper's domain.

    /usr/bin/python3 -m analysis.convergence [--results results] [--p-plus 3.6] [--out DIR]

Reads the complete Case 5 runs of two ladders of cell presets at the quick depth, each of beds
built one way (analysis/layout.py): settled with the real contacts throughout (quick, cell20),
and pre-settled soft (quicksoft, cell20soft, cell40, cell80: grains 100 times softer on a 10
times longer step until at rest, then stiffened; the way the large beds are built, and a bed
of its own, 1-2 % denser, docs/physics.md). Within each ladder it groups the runs by cell area
and P+ and fits

    v_t+(A) = v_inf + b / sqrt(A)                                                    (C1)

by weighted least squares, each area weighted by the variance of its mean (the bed-to-bed
spread over its beds, but never below the ladder's pooled relative bed-to-bed spread over the
square root of their number: a single bed's run's standard error says nothing of how far
another bed would be, and two or three beds can agree by chance): the leading
finite-size term of a quantity set by fluctuations of N ~ A grains. The paper's domain,
400 x 100 wall units, is A = 40 000 / d+^2 d^2 (8 264 d^2 for Case 5); the extrapolated
value there and at A -> infinity come with 95 % intervals from the fit's covariance, scaled
up by the reduced chi-square where the areas scatter more than their sigmas (Birge ratio). With the depth presets
(depth12, depth32: the 20 x 12 d cell 12 d and 14.5 d deep, pre-settled soft) it also tabulates
v_t+ against bed depth at each P+, against cell20soft's 6 d bed, and (analysis/contacts.py) v_t+ on beds of other contacts against the
default bed's. Writes results/convergence/convergence.md, fig_convergence and fig_contacts (png|pdf).
"""
import argparse
import os
import sys
from dataclasses import dataclass

import numpy as np
from scipy import stats

from analysis import contacts, figures, layout, reference, results, runs as stored
from analysis.style import plt, save

LADDERS = (("settled with the real contacts", ("quick", "cell20")),
           ("pre-settled soft (K = 10)", ("quicksoft", "cell20soft", "cell40", "cell80")))
SOFT_LADDER = LADDERS[1][0]
DEPTH_PRESETS = ("cell20soft", "depth12", "depth32")     # 6, 12 and 14.5 d (32 wall units) on 20 x 12 d, soft


@dataclass(frozen=True)
class Fit:
    v_inf: float
    b: float
    covariance: np.ndarray
    dof: int

    def at(self, area):
        """(value, 95 % half-width) of C1 at ``area`` (d^2; infinity for the limit)."""
        x = np.array([1.0, 0.0 if np.isinf(area) else area ** -0.5])
        value = self.v_inf + self.b * x[1]
        return float(value), float(stats.norm.ppf(0.975) * np.sqrt(x @ self.covariance @ x))


def fit(areas, values, sigmas):
    """Weighted least squares of C1; ValueError with fewer than three areas."""
    a, v, s = (np.asarray(x, dtype=float) for x in (areas, values, sigmas))
    if len(np.unique(a)) < 3:
        raise ValueError(f"convergence: {len(np.unique(a))} cell areas; the fit needs three")
    design = np.column_stack([np.ones_like(a), a ** -0.5])
    w = 1.0 / s ** 2
    normal = design.T @ (design * w[:, None])
    coef = np.linalg.solve(normal, design.T @ (w * v))
    dof = len(a) - 2
    residual = v - design @ coef
    scale = max(1.0, float(np.sum(w * residual ** 2)) / dof) if dof > 0 else 1.0   # scatter beyond the sigmas
    return Fit(float(coef[0]), float(coef[1]), np.linalg.inv(normal) * scale, dof)


def preset_points(root, p_plus, presets, case=5):
    """[(preset, mean bed depth H+, mean steady v_t+, its sigma, beds)] of the presets' runs at this P+:
    sigma is the bed-to-bed standard error over several beds, else the run's own standard error."""
    out = []
    for name in presets:
        runs, _ = stored.load(os.path.join(root, name), warn=None)
        mine = [r for r in runs if r.case == case and abs(r.p_plus - p_plus) < 1e-9]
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


def points(root, p_plus, presets, case=5):
    """([(area in d^2, mean steady v_t+, its sigma, beds)], bed spread) of a ladder's runs at this P+;
    no area's sigma below the ladder's bed-to-bed spread over sqrt(beds) (widened)."""
    named = preset_points(root, p_plus, presets, case)
    spread = bed_spread(named)
    return [(layout.PRESETS[name].length * layout.PRESETS[name].width, v, s, n)
            for name, _, v, s, n in widened(named, spread)], spread


def depth_markdown(p_plus, pts):
    """v_t+ against bed depth on the 20 x 12 d cell, each against the deepest bed's."""
    if not pts:
        return ""
    deepest = max(pts, key=lambda x: x[1])
    lines = [f"### Bed depth, 20 x 12 d cell, pre-settled soft, P+ = {p_plus:g}", "",
             "| preset | bed depth H+ | beds | steady v_t+ | sigma | against the deepest |", "|---|---|---|---|---|---|"]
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
    paper, inf = result.at(reference.paper_area(d_plus)), result.at(np.inf)
    lines += ["", f"C1: v_inf = {result.v_inf:.4g}, b = {result.b:.4g}; at the paper's domain "
              f"(A = {reference.paper_area(d_plus):.0f} d^2): **{paper[0]:.3g} +- {paper[1]:.2g}** (95 %); A -> infinity: "
              f"{inf[0]:.3g} +- {inf[1]:.2g}.", ""]
    return "\n".join(lines)


def study(root, p_values, d_plus):
    """(markdown lines, [(P+, ladder index, title, points, fit or why not)], [(P+, depth points)])."""
    text, cells, depths = [], [], []
    for p_plus in p_values:
        section, spreads = [], {}
        for k, (title, presets) in enumerate(LADDERS):
            pts, spreads[title] = points(root, p_plus, presets)
            if not pts:
                continue
            try:
                result = fit([x[0] for x in pts], [x[1] for x in pts], [x[2] for x in pts])
            except ValueError as e:
                result = str(e)
            section.append(markdown(title, p_plus, pts, result, d_plus, spreads[title]))
            cells.append((p_plus, k, title, pts, result))
        deep = widened(preset_points(root, p_plus, DEPTH_PRESETS), spreads[SOFT_LADDER])   # all soft-built beds
        if deep:
            depths.append((p_plus, deep))
        if section or deep:
            text += [f"## P+ = {p_plus:g}", ""] + section + [depth_markdown(p_plus, deep)]
    return text, cells, depths


def figure(cells, depths, d_plus):
    """A row per P+: steady v_t+ (2 sigma bars) against A^(-1/2) per ladder with its fit C1, and
    against bed depth; linear axes, each row its own scale."""
    p_values = sorted({c[0] for c in cells} | {d[0] for d in depths})
    fig, axes = plt.subplots(len(p_values), 2, figsize=(7.2, 2.6 * len(p_values)), squeeze=False)
    for (by_area, by_depth), p_plus in zip(axes, p_values):
        for _, k, title, pts, result in (c for c in cells if c[0] == p_plus):
            areas = np.array([x[0] for x in pts])
            line = by_area.errorbar(areas ** -0.5, [x[1] for x in pts], yerr=[2 * x[2] for x in pts], fmt="os"[k],
                                    mfc="none" if k else None, label=title)
            if not isinstance(result, str):
                xs = np.linspace(0, areas.min() ** -0.5, 20)
                by_area.plot(xs, result.v_inf + result.b * xs, "-", lw=0.8, color=line[0].get_color())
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


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--results", default="results")
    p.add_argument("--p-plus", type=float, action="append")
    p.add_argument("--out", default=None, help="folder for convergence.md and the figures (default RESULTS/convergence)")
    a = p.parse_args(argv)
    from engines import units
    d_plus = units.case(5).d_plus
    text, cells, depths = study(a.results, a.p_plus or (1.4, 3.6, 7.1), d_plus)
    folder = a.out or os.path.join(a.results, "convergence")
    os.makedirs(folder, exist_ok=True)
    text = ["# Convergence of v_t+ with the cell's area and the bed's depth (Case 5)", ""] + text + \
        [contacts.section(a.results, folder)]
    if not (cells or depths or text[-1]):
        names = [n for _, presets in LADDERS for n in presets] + list(DEPTH_PRESETS[1:]) + ["contacts"]
        print(f"error: no Case 5 run of {', '.join(names)} under {a.results}", file=sys.stderr)
        return 1
    results.atomic_write(os.path.join(folder, "convergence.md"), "\n".join(text) + "\n")
    if cells or depths:
        save(figure(cells, depths, d_plus), folder, "fig_convergence")
    print(f"convergence -> {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
