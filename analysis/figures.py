"""The paper's Figs. 3-6 from stored runs, one function per figure (Agg backend)."""
import numpy as np
from matplotlib import ticker

from analysis.style import styled, subplots
from analysis import claims, profiles, reference, steady
from engines.units import TABLE1

MARKERS = {"+": "+", "x": "x", "*": "*", "o": "o", "^": "^", "s": "s"}   # Table 1 symbols


def marker(case):
    return MARKERS[TABLE1[case].symbol]


def first_bed(runs):
    """The runs on the lowest seed of each case: what Figs. 3, 5 and 6 show."""
    low = {}
    for r in runs:
        low[r.case] = min(low.get(r.case, r.meta["params"]["seed"]), r.meta["params"]["seed"])
    return [r for r in runs if r.meta["params"]["seed"] == low[r.case]]


def steady_of(run):
    return steady.steady(run.series["t_plus"], run.series["vt_plus"], run.meta["params"]["ramp_t_plus"])


@styled
def fig3(runs, case=5):
    """Top-layer velocity against t+ for one case; dashed: falls below its initial value."""
    fig, ax = subplots(figsize=(4.2, 3.4))
    for k, run in enumerate(r for r in first_bed(runs) if r.case == case):
        s = steady_of(run)
        t, v = run.series["t_plus"], np.abs(run.series["vt_plus"])
        ax.semilogy(t, np.where(v > 0, v, np.nan), "-" if s.trend == "rising" else "--", lw=1,
                    label=f"{k + 1}: $P_+$ = {run.p_plus:g} ({s.trend})")
    ax.axvspan(0, runs[0].meta["params"]["ramp_t_plus"] if runs else 20, color="0.9", zorder=0, lw=0)
    ax.set_xlabel("$t_+$ (grey: flow ramp)")
    ax.set_ylabel(r"$|v_{t,+}|$, top-layer mean streamwise velocity")
    ax.set_title(f"Case {case}: top layer (dashed: below its initial value)", fontsize=8)
    fig.legend(loc="lower center", ncol=3, fontsize=6, frameon=False)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    return fig


def by_point(runs, case):
    """{P+: [steady of each bed's run]} of one case, in P+ order (several seeds: an ensemble)."""
    points = {}
    for r in runs:
        if r.case == case:
            points.setdefault(r.p_plus, []).append(steady_of(r))
    return dict(sorted(points.items()))


@styled
def fig4(runs):
    """Steady v_t+ against P+ per case: the mean over beds, bars = bed-to-bed spread (one bed:
    the spread in the window); the power law is the claims' fit (claims.power_law) to every bed's steady
    resolved run below P+ = 10, its interval a bootstrap over beds and runs, as the tables give it; a run
    whose window still drifts is drawn apart and left out of the fit."""
    fig, ax = subplots(figsize=(4.2, 3.6))
    for case in sorted({r.case for r in runs}):
        points = by_point(runs, case)
        p = np.array(list(points))
        v = np.array([np.mean([s.value for s in st]) for st in points.values()])
        err = np.array([np.std([s.value for s in st], ddof=1) if len(st) > 1 else st[0].spread for st in points.values()])
        ok = np.array([all(s.state == "steady" for s in st) for st in points.values()])
        drifting = np.array([any(s.state == "drifting" for s in st) for st in points.values()])
        beds = max(len(st) for st in points.values())
        d_plus = next(r for r in runs if r.case == case).meta["case"]["d_plus"]
        line = ax.errorbar(p[ok], v[ok], yerr=np.minimum(err[ok], 0.999 * v[ok]), fmt=marker(case), ms=5, capsize=2,
                           lw=0.8, label=f"Case {case} (d+ = {d_plus:.1f}, {beds} bed{'s' if beds > 1 else ''})")
        bound = np.array([max(abs(s.value) + 2 * s.stderr for s in st) for st in points.values()])
        # open circles in the case's colour: Table 1's + and x symbols have no face to leave open
        locked = ~ok & ~drifting
        ax.plot(p[locked], bound[locked], "o", mfc="none", color=line[0].get_color(), ms=5)
        ax.plot(p[drifting], v[drifting], "s", mfc="none", color=line[0].get_color(), ms=5)
    states = {s.state for r in runs for s in [steady_of(r)]}
    if states - {"steady", "drifting"}:      # a legend entry only for a kind of point the figure draws
        ax.plot([], [], "o", mfc="none", color="0.3", label="no resolved motion: upper bound")
    if "drifting" in states:
        ax.plot([], [], "s", mfc="none", color="0.3", label="still drifting: left out of the fit")
    grid = np.geomspace(0.15, 30, 100)
    below = grid < reference.FIT_BELOW_P_PLUS
    law = claims.power_law(runs, claims.Ordinate())       # the claims' fit: a bootstrap over beds and runs
    if law is not None:
        ax.loglog(grid[below], law(grid[below]), "k-", lw=1,
                  label=f"fit $P_+<10$: $v_{{t,+}}$ = {law.c:.2g} $P_+^{{n}}$, n = {law.n:.2f} "
                        f"[{law.n_interval[0]:.2f}, {law.n_interval[1]:.2f}]")
    else:
        ax.plot([], [], " ", label="no fit: fewer than two steady resolved P+ below 10")
    ax.loglog(grid, reference.C_IMPLIED * grid ** reference.EXPONENT, ":", color="0.4", lw=1,
              label=f"paper: {reference.C_IMPLIED:.2g} $P_+^3$ (0.25 at $P_+$ = 3.6)")
    ax.set_xlabel("$P_+$, penetration depth (wall units)")
    ax.set_ylabel(r"steady $v_{t,+}$" + ("\n(bars: bed-to-bed spread)" if len(runs) > len(first_bed(runs))
                                          else "\n(bars: spread in the window)"))
    fig.legend(loc="lower center", ncol=2, fontsize=6, frameon=False)
    fig.tight_layout(rect=(0, 0.17, 1, 1))
    return fig


def nearest(runs, case, p_plus):
    """The first bed's run of a case with P+ closest to p_plus (in log), or None."""
    mine = [r for r in first_bed(runs) if r.case == case]
    return min(mine, key=lambda r: abs(np.log(r.p_plus / p_plus))) if mine else None


@styled
def fig5(runs, p_plus=reference.GYR_SCHMID_P_PLUS):
    """Normalised in-bed profiles at P+ closest to 3.6 per case, with the slope change marked."""
    fig, ax = subplots(figsize=(4.2, 3.2))
    for case in sorted({r.case for r in runs}):
        run = nearest(runs, case, p_plus)
        h, v = profiles.normalized(run)
        line, = ax.semilogx(np.where(v > 0, v, np.nan), h, marker(case) + "-", ms=4, lw=0.8,
                            label=f"Case {case}, $P_+$ = {run.p_plus:g}")
        try:
            h_break = profiles.slope_change(h, v)[0]
            ax.axhline(h_break, color=line.get_color(), ls=":", lw=0.8)
        except ValueError:
            pass
    ax.axhline(1 - reference.SLOPE_CHANGE_FRACTION, color="0.5", ls="--", lw=0.8, label="paper: slope change ~20 % down")
    ax.set_xlabel(r"$\bar v_+ / u_{0,+}$ (time-averaged slice mean)")
    ax.set_ylabel(r"$(y_+ + H_+)/H_+$")
    ax.set_title("dotted: fitted slope change", fontsize=8)
    ax.legend(loc="lower right", fontsize=6)
    fig.tight_layout()
    return fig


@styled
def fig6(runs, case=5, p_values=(1.4, 3.6)):
    """Particle (dashed) and fluid (solid) velocity profiles, one panel per P+."""
    fig, axes = subplots(1, len(p_values), figsize=(5.6, 3.0), sharey=True)
    for ax, p, label in zip(np.atleast_1d(axes), p_values, "AB"):
        run = nearest(runs, case, p)
        if run is None:
            continue
        h = profiles.heights_plus(run)
        ax.plot(run.profiles["u_plus"], h, "-", color="C0", lw=1, label="fluid $u_+$")
        ax.plot(run.profiles["v_plus_mean"], h, "--", marker=".", ms=3, color="C3", lw=1, label=r"particles $\bar v_+$")
        ax.axhline(run.bed_depth_plus, color="0.5", lw=0.6)
        ax.axhline(reference.VANISH_HEIGHT_PLUS, color="0.5", ls=":", lw=0.8, label="paper: 28")
        ax.set_title(f"({label}) Case {case}, $P_+$ = {run.p_plus:g}", fontsize=8)
        ax.set_xlabel("velocity (wall units)")
        ax.set_xlim(left=0)
    np.atleast_1d(axes)[0].set_ylabel("$y_+ + H_+$ (grey: bed surface)")
    np.atleast_1d(axes)[0].legend(loc="lower right", fontsize=6)
    fig.tight_layout()
    return fig


@styled
def fig7(runs):
    """Beyond the paper: the cross-case collapse, v_t+ / u0+ (u0+ = P+ under Eq. 9) against P/d
    (= P+ / d+), every case's resolved runs; the mean over beds, bars = bed-to-bed spread."""
    fig, ax = subplots(figsize=(4.2, 3.2))
    for case in sorted({r.case for r in runs}):
        d_plus = next(r for r in runs if r.case == case).meta["case"]["d_plus"]
        points = {p: st for p, st in by_point(runs, case).items() if all(s.state == "steady" for s in st)}
        if not points:
            continue
        p = np.array(list(points))
        ratio = np.array([np.mean([s.value for s in st]) for st in points.values()]) / p
        err = np.array([np.std([s.value for s in st], ddof=1) if len(st) > 1 else 0.0 for st in points.values()]) / p
        ax.errorbar(p / d_plus, ratio, yerr=err, fmt=marker(case), ms=5, capsize=2, lw=0.8,
                    label=f"Case {case} (d+ = {d_plus:.1f})")
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(ticker.FixedLocator([0.1, 0.2, 0.3, 0.5, 1, 2, 3, 5, 10, 20]))
    ax.xaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel("$P/d = P_+ / d_+$")
    ax.set_ylabel(r"steady $v_{t,+} / u_{0,+}$")
    ax.set_title("steady resolved runs; u0+ = P+ under Eq. 9", fontsize=8)
    ax.legend(fontsize=6)
    fig.tight_layout()
    return fig


FIGURES = {"fig3": fig3, "fig4": fig4, "fig5": fig5, "fig6": fig6, "fig7": fig7}
