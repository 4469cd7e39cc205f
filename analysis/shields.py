"""The Shields threshold the model predicts, beside the empirical curves.

Each run of the Shields study is one grain size under one friction velocity (theta = rho u*^2 /
((rho_p - rho) g d), R* = u* d / nu = d+), with the flow coupled both ways or prescribed by
Eq. 9 at P+ = 3.6. Its steady v_t+ is analysis/steady.py's. The critical Shields number of a
grain size and flow, by two criteria, each an interval between two runs of the sweep:
- onset: the lowest theta from which every run of the sweep has resolved motion
  (analysis/steady.py: a rising steady value above 2 standard errors); theta_c lies between
  it and the run below;
- crossing: the lowest theta from which every run has v_t+ above V_SMALL; theta_c is where
  log v_t+ against log theta crosses log V_SMALL between those two runs.
"""
import numpy as np
from scipy import optimize

from analysis import reference, steady
from store import stored
from analysis.style import block, styled, subplots
from engines import units

V_SMALL = 1.0e-2          # u*: the "small value" of the crossing criterion
OTHER_SMALL = (3.0e-3, 3.0e-2)     # the crossing at these small values too: how much the choice matters
PAPER = "paper's Table 1 (theta_crit against its d+)"


def grain_reynolds(theta, dstar):
    """R* = u* d / nu of the Shields number theta for grains of size D*: sqrt(theta) D*^1.5."""
    return np.sqrt(theta) * np.asarray(dstar, dtype=float) ** 1.5


def guo_for_grains(dstar):
    """Guo's critical Shields number for grains of size D*: the theta with theta = guo(R*(theta))."""
    return float(optimize.brentq(lambda t: t - reference.guo(grain_reynolds(t, dstar)), 1e-4, 10.0, xtol=1e-12))


def bracket(theta, above):
    """(below, first) of a sweep sorted by theta: ``first`` the lowest theta from which every
    run is ``above``, ``below`` the run before it; None where the sweep does not reach."""
    theta, above = np.asarray(theta, dtype=float), np.asarray(above, dtype=bool)
    k = len(above)
    while k > 0 and above[k - 1]:
        k -= 1
    return (float(theta[k - 1]) if k > 0 else None), (float(theta[k]) if k < len(theta) else None)


def crossing(theta, v, level=V_SMALL):
    """(estimate, below, first): where log v crosses log ``level`` between the bracket's runs,
    linear in log theta; the estimate is None where the bracket is open, and the bracket's
    geometric mean where the run below has no positive v."""
    theta, v = np.asarray(theta, dtype=float), np.asarray(v, dtype=float)
    low, high = bracket(theta, v > level)
    if low is None or high is None:
        return None, low, high
    v_low, v_high = v[theta == low][0], v[theta == high][0]
    if v_low <= 0:
        return float(np.sqrt(low * high)), low, high
    f = np.log(level / v_low) / np.log(v_high / v_low)
    return float(np.exp(np.log(low) + f * np.log(high / low))), low, high


def run_row(run):
    c = run.meta["case"]
    p = run.meta["params"]
    t, v = run.series["t_plus"], run.series["vt_plus"]
    s = steady.steady(t, v, p["ramp_t_plus"])
    window = t >= s.start
    u0 = run.series.get("u0_plus")
    decay = run.series.get("decay_plus")
    return dict(name=run.name, case=p["case"], d_mm=1e3 * c["d"], u_star=c["u_star"], theta=c["shields_of_u_star"],
                r_star=c["d_plus"], profile=p.get("profile", "exponential"), p_plus=p["P_plus"], steady=s,
                u0_plus=float(np.mean(u0[window])) if u0 is not None else float("nan"),
                decay_plus=float(np.mean(decay[window])) if decay is not None else float("nan"),
                displaced=float(run.series["n_displaced"][-1]) if "n_displaced" in run.series else float("nan"))


def thresholds(out):
    """{(d_mm, profile): dict(onset=(below, first), crossing=(estimate, below, first), dstar)}."""
    found = {}
    for key in sorted({(r["d_mm"], r["profile"]) for r in out}):
        sweep = sorted((r for r in out if (r["d_mm"], r["profile"]) == key), key=lambda r: r["theta"])
        theta = [r["theta"] for r in sweep]
        found[key] = dict(onset=bracket(theta, [r["steady"].resolved for r in sweep]),
                          crossing=crossing(theta, [r["steady"].value for r in sweep]),
                          others=[crossing(theta, [r["steady"].value for r in sweep], level)[0] for level in OTHER_SMALL],
                          dstar=float(reference.d_star(1e-3 * key[0])), n=len(sweep))
    return found


def rows(declared, root):
    done, missing = stored.of_declared(declared, root)
    return sorted(map(run_row, done), key=lambda x: (x["d_mm"], x["profile"], x["theta"])), missing


def interval_text(low, high):
    return f"{low:.3g} to {high:.3g}" if low is not None and high is not None else \
        (f"below {high:.3g}" if high is not None else (f"above {low:.3g}" if low is not None else "-"))


def markdown(out, missing):
    lines = ["| d, mm | flow | u*, m/s | theta | R* | steady v_t+ | stderr | state | u0+ | decay P+ | displaced > 1 d |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['d_mm']:g} | {r['profile']} | {r['u_star']:.4g} | {r['theta']:.3g} | {r['r_star']:.3g} | "
              f"{r['steady'].value:.3g} | {r['steady'].stderr:.2g} | {r['steady'].state} | "
              f"{r['u0_plus']:.3g} | {r['decay_plus']:.3g} | {r['displaced']:.0f} |" for r in out]
    lines += ["", f"Critical Shields numbers (criteria: analysis/shields.py; v_t+ small = {V_SMALL:g}), with "
              "Soulsby & Whitehouse (1997) and Guo (2002) at the same grains:", "",
              "| d, mm | flow | runs | D* | onset of resolved motion | v_t+ crossing, estimate (interval) | "
              f"crossing {' and '.join(f'{x:g}' for x in OTHER_SMALL)} | Soulsby-Whitehouse (turbulent) | "
              "Guo (turbulent) | laminar experiments (crossing interval against their band) |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for (d_mm, profile), th in thresholds(out).items():
        est, low, high = th["crossing"]
        sw = float(reference.soulsby_whitehouse(1e-3 * d_mm))
        g = guo_for_grains(th["dstar"])
        lines.append(f"| {d_mm:g} | {profile} | {th['n']} | {th['dstar']:.2f} | {interval_text(*th['onset'])} | "
                     f"{'-' if est is None else f'{est:.3g}'} ({interval_text(low, high)}) | "
                     f"{' and '.join('-' if x is None else f'{x:.3g}' for x in th['others'])} | {sw:.3g} | {g:.3g} | "
                     f"{laminar_text(low, high)} |")
    lines += ["", "The laminar experiments: " + "; ".join(
        f"{src}, {flow}: theta_c = {theta:g} +- {pm:g} ({what})" for src, flow, what, theta, pm in reference.LAMINAR_THRESHOLDS)
        + ". Soulsby-Whitehouse and Guo are fits to turbulent-flow data."]
    lines += stored.left_out(missing)
    return "\n".join(lines) + "\n"


SIZE_STYLES = {0.15: ("C0", "o"), 0.2: ("C3", "s")}      # the cases' two sands; any other grain size: ("C2", "^")


def size_style(d_mm):
    """(colour, marker) of a grain size on every threshold figure."""
    return SIZE_STYLES.get(round(d_mm, 6), ("C2", "^"))


def laminar_text(low, high):
    """Each laminar experiment's verdict on a threshold interval (its first author); an open end is open."""
    if low is None and high is None:
        return "-"
    low, high = (0.0 if low is None else low), (np.inf if high is None else high)
    return ", ".join(f"{src.split(' et al.')[0]}: {verdict}" for src, verdict in reference.laminar_verdict(low, high))


def curves(ax):
    d = np.logspace(-5, -2.5, 200)                          # grain diameters, m
    sw = reference.soulsby_whitehouse(d)
    ax.plot(grain_reynolds(sw, reference.d_star(d)), sw, "k-", lw=1, label="Soulsby & Whitehouse (1997), turbulent")
    r = np.logspace(-0.5, 2.0, 200)
    ax.plot(r, reference.guo(r), "k--", lw=1, label="Guo (2002), turbulent")
    for k, (src, flow, _, theta, pm) in enumerate(reference.LAMINAR_THRESHOLDS):
        ax.axhspan(theta - pm, theta + pm, color=f"C{k + 2}", alpha=0.18, lw=0,
                   label=f"{src.split(', ')[0]}, {flow}: {theta:g} $\\pm$ {pm:g}")
    for src, flow, _, theta, pm in reference.REGIME_NOT_STATED:
        ax.axhspan(theta - pm, theta + pm, fill=False, hatch="///", ec="0.8", lw=0,
                   label=f"{src.split(', ')[0]}, {flow}: {theta:g} $\\pm$ {pm:g}")
    ax.plot([row.d_plus for row in units.TABLE1.values()], [row.theta_crit for row in units.TABLE1.values()],
            "kx", ms=5, label=PAPER)


@styled
def figure(out, from_flux=()):
    """A panel per flow: the runs (filled: resolved motion), the onset bracket (bar) and the
    v_t+ = V_SMALL crossing with its bracket (star), beside the empirical curves; on the coupled flow's panel
    also ``from_flux``, [(d_mm, R*, theta_c, (low, high), reading)] of the flux study (diamond, its 95 % bar: open
    with b free, filled with b fixed, drawn a little to the right)."""
    found = thresholds(out)
    profiles = sorted({p for _, p in found})
    fig, axes = subplots(1, len(profiles), figsize=(3.3 * len(profiles), 3.6), sharey=True, squeeze=False)
    for ax, profile in zip(axes[0], profiles):
        curves(ax)
        for (d_mm, kind), th in found.items():
            if kind != profile:
                continue
            colour, marker = size_style(d_mm)
            mine = [x for x in out if (x["d_mm"], x["profile"]) == (d_mm, kind)]
            for k, x in enumerate(mine):
                ax.plot(x["r_star"], x["theta"], marker, ms=4, color=colour, mfc=colour if x["steady"].resolved else "none",
                        label=f"runs, d = {d_mm:g} mm" if k == 0 else None)
            for (low, high), est, fmt, what in ((th["onset"], None, "_", "onset"), (th["crossing"][1:], th["crossing"][0], "*",
                                                                               f"$v_{{t+}}$ = {V_SMALL:g}")):
                if low is None or high is None:
                    continue
                mid = est if est is not None else np.sqrt(low * high)
                ax.errorbar(grain_reynolds(mid, th["dstar"]) * (1.08 if fmt == "*" else 1.0), mid,
                            yerr=[[mid - low], [high - mid]], fmt=fmt, ms=7, color=colour, lw=1.2, capsize=2,
                            label=f"{what}, d = {d_mm:g} mm")
        for d_mm, r_star, theta_c, (low, high), reading in (from_flux if profile == "coupled" else ()):
            free = reading == "b free"
            ax.errorbar(r_star * (1.0 if free else 1.12), theta_c, yerr=[[theta_c - low], [high - theta_c]], fmt="D",
                        ms=5, mfc="white" if free else size_style(d_mm)[0], color=size_style(d_mm)[0], capsize=2,
                        label=f"flux to zero ({reading}), d = {d_mm:g} mm")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("$R_* = u_* d / \\nu$")
        ax.set_title("flow coupled both ways" if profile == "coupled" else f"{profile} profile", fontsize=7)
    axes[0][0].set_ylabel("$\\theta$")
    shown = {}
    for ax in axes[0]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            shown.setdefault(label, handle)
    fig.legend(list(shown.values()), list(shown), loc="lower center", ncol=2, fontsize=5, frameon=False)
    fig.tight_layout(rect=(0, 0.06 + 0.022 * ((len(shown) + 1) // 2), 1, 1))
    return fig


def report(declared, root, out):
    """The Shields study's block, and fig_shields in ``out``."""
    return block("shields", *rows(declared, root), markdown, figure, out)
