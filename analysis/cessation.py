"""The cessation threshold by the criterion fixed before its runs (docs/studies/cessation.md,
analysis/thresholds.py), and its hysteresis against the onset.

Each run: a bed set moving at theta_0, then theta lowered by a step (the run's ``stop_step_theta``), each
step lasting ``stop_step_t_plus`` in the wall units of its own u* (engines/profile.py step_ends). A step's
first stop_step_t_plus - OBSERVE_T_PLUS let the bed answer the lower flow; over its last OBSERVE_T_PLUS
(the onset study's T_obs, in the same units) the bed still moves when thresholds.MOVED_GRAINS or more
grains cross the plane. theta_c,stop lies between the highest step at which no bed moved and the lowest
from which every bed still did (thresholds.onset over the steps); a bed's own (thresholds.cessation) is in
the table.
"""
import numpy as np

from analysis import onset, shields, steady, thresholds
from analysis.style import block, styled, subplots
from engines import profile
from store import stored

OBSERVE_T_PLUS = onset.OBSERVE_T_PLUS        # the onset study's T_obs: the same sensitivity to a moving bed
BED_MARKERS = ("o", "s", "^")


def steps_of(run):
    """[(theta, grains crossed over the step's last OBSERVE_T_PLUS in its own wall units, the state of v_t+ over
    that window: analysis/steady.py, judged against the run's settling residual as every run is)] of a cessation
    run, theta falling, over the steps that end within it."""
    c, p = run.meta["case"], run.meta["params"]
    step, theta0 = p["stop_step_t_plus"], c["shields_of_u_star"]
    if not p.get("stop_step_theta") or step < OBSERVE_T_PLUS:
        raise ValueError(f"stop_step_t_plus: a cessation run needs steps of at least {OBSERVE_T_PLUS:g} t+ "
                         f"(run {run.name}: stop_step_theta {p.get('stop_step_theta')!r}, steps of {step!r} t+)")
    fraction = p["stop_step_theta"] / theta0
    ends = profile.step_ends(p["ramp_t_plus"], fraction, step)
    t, crossed, vt = run.series["t_plus"], run.series["n_crossed"], run.series["vt_plus"]
    residual, out = steady.settling_residual(t, vt), []
    for k, end in enumerate(ends[ends <= p["duration_t_plus"] + 1e-9]):
        observe = OBSERVE_T_PLUS / (1.0 - k * fraction)           # in t+ of theta_0's u*
        inside = (t >= end - observe) & (t <= end + 1e-9)
        out.append((theta0 * (1.0 - k * fraction), thresholds.grains_crossed(t, crossed, end - observe, observe),
                    steady.steady(t[inside], vt[inside], end - observe, initial=residual).state))
    return out


def run_row(run):
    c, p = run.meta["case"], run.meta["params"]
    steps = steps_of(run)
    return dict(name=run.name, d_mm=1e3 * c["d"], r_star=c["d_plus"], seed=p["seed"], steps=steps,
                stopped=thresholds.cessation([(theta, n >= thresholds.MOVED_GRAINS) for theta, n, _ in steps]))


def rows(declared, root):
    done, missing = stored.of_declared(declared, root)
    return sorted(map(run_row, done), key=lambda r: (r["d_mm"], r["seed"])), missing


def intervals(out):
    """{d_mm: (highest step at which no bed moved, lowest step from which every bed still moved)}."""
    by_size = {}
    for r in out:
        for theta, n, _ in r["steps"]:
            by_size.setdefault(r["d_mm"], {}).setdefault(round(theta, 6), []).append(n >= thresholds.MOVED_GRAINS)
    return {d: thresholds.onset(sorted(steps.items())) for d, steps in sorted(by_size.items())}


def markdown(out, missing, onset_rows=()):
    lines = ["| d, mm | bed | theta, step by step | grains crossed over each step's last 40 t+ | v_t+ there | "
             "stopped between |", "|---|---|---|---|---|---|"]
    lines += [f"| {r['d_mm']:g} | {r['seed']} | {', '.join(f'{theta:.3g}' for theta, _, _ in r['steps'])} | "
              f"{', '.join(str(round(n)) for _, n, _ in r['steps'])} | {', '.join(s for _, _, s in r['steps'])} | "
              f"{shields.interval_text(*r['stopped'])} |" for r in out]
    started = onset.intervals(onset_rows)
    lines += ["", f"Cessation thresholds (a bed still moves at a step: {thresholds.MOVED_GRAINS} grains or more crossed "
              "the plane over the step's last 40 t+; the interval runs from the highest step at which no bed moved to "
              "the lowest from which every bed still did), beside the onset study's and the laminar experiments:", "",
              "| d, mm | beds | theta_c, cessation | theta_c, onset | hysteresis | laminar experiments, cessation |",
              "|---|---|---|---|---|---|"]
    for d, stop in intervals(out).items():
        start = started.get(d, (None, None))
        lines.append(f"| {d:g} | {sum(r['d_mm'] == d for r in out)} | {shields.interval_text(*stop)} | "
                     f"{shields.interval_text(*start)} | {thresholds.hysteresis(start, stop)} | "
                     f"{shields.laminar_text(*stop)} |")
    lines += stored.left_out(missing)
    return "\n".join(lines) + "\n"


@styled
def figure(out):
    """Grains crossed over each step's observation window against the step's theta, one line a bed (a colour
    a size, a marker a bed), the criterion's level dashed: the staircase each bed came down."""
    fig, ax = subplots(figsize=(4.2, 3.2))
    for r in out:
        theta, n = np.array([step[:2] for step in r["steps"]]).T
        colour = shields.size_style(r["d_mm"])[0]
        ax.plot(theta, np.maximum(n, 0.5), "-", marker=BED_MARKERS[(r["seed"] - 1) % len(BED_MARKERS)], ms=3.5,
                mfc="none", color=colour, lw=0.8, label=f"d = {r['d_mm']:g} mm, bed {r['seed']}")
    ax.axhline(thresholds.MOVED_GRAINS, color="0.4", ls="--", lw=0.7, label="still moving from here")
    ax.set_yscale("log")
    ax.invert_xaxis()
    ax.set_xlabel(r"$\theta$ of the step (lowered to the right)")
    ax.set_ylabel("grains crossed, a step's last 40 $t_+$\n(0 drawn at 0.5)")
    ax.legend(fontsize=5)
    fig.tight_layout()
    return fig


def report(declared, root, out, onset_declared=()):
    """The cessation study's block, and fig_cessation in ``out``."""
    onset_rows = onset.rows(onset_declared, root)[0]
    return block("cessation", *rows(declared, root), lambda o, m: markdown(o, m, onset_rows), figure, out)
