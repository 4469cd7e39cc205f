"""Sweep events against the mean flow: what the events do to the top layer.

For each complete run of the sweep study (Case 5), after the ramp: the fraction of
time the top layer moves (v_t+ above MOVING_U_STAR), the mean and the peak v_t+, the mean v_t+
during the events and between them, the top layer's mean advance (d) with the share of its
forward motion it gave back, and the spheres displaced by more than one diameter at the end;
then, for each P+ and amplitude, the event seeds together against the run of the same P+
without events. The events of a run are regenerated from its seed (engines/sweeps.py) and
marked on a figure of v_t+(t+).
"""
import numpy as np

from store import stored
from analysis.style import block, styled, subplots
from engines import sweeps

MOVING_U_STAR = 1e-3      # the top layer "moves" when its mean streamwise velocity exceeds this (u*)
STILL_U_STAR = 1e-5       # a mean after the ramp below this is a still bed (locked: 1e-13 to 1e-9): no ratio to it


def events_of(run):
    """The run's Sweeps record, its events' start times within the run (t+) and each event's
    mean spanwise structure over the cell (engines/sweeps.py cell_mean: a cell narrower than the
    streak spacing feels an event between nearly 0 and 1 of its amplitude, by where its centre
    falls)."""
    p, off = run.meta["params"], sweeps.Sweeps()          # engines/sweeps.py's defaults where a run lacks a column
    s = sweeps.Sweeps(p.get("sweep_amplitude", off.amplitude_plus), p.get("sweep_interval", off.interval_plus),
                      p.get("sweep_duration", off.duration_plus), p.get("sweep_spacing", off.spacing_plus),
                      p.get("sweep_inrush", off.inrush_ratio), seed=p.get("sweep_seed", off.seed))
    starts, centres = sweeps.events(s)
    within = (starts < run.series["t_plus"][-1]) & (s.amplitude_plus > 0)
    width_plus = run.meta["cell_m"][1] / run.meta["case"]["length_unit_m"]
    return s, starts[within], sweeps.cell_mean(s.spacing_plus, centres[within], width_plus)


def in_events(t_plus, starts, duration):
    """True where t+ falls inside an event [start, start + duration]."""
    inside = np.zeros(len(t_plus), dtype=bool)
    for t0 in starts:
        inside |= (t_plus >= t0) & (t_plus <= t0 + duration)
    return inside


def _mean(values):
    return float(values.mean()) if values.size else float("nan")


def measures(run):
    """The run's amplitude, event seed, events and their strengths in the cell; after the ramp:
    fraction of time moving, mean and peak v_t+, mean v_t+ during the events
    and between them (nan where there are none), the top layer's mean streamwise advance (d,
    the integral of v_t+ over t+ over d+) and the share of its forward motion it gave back
    (an elastic response gives back much, grains moving on little); spheres displaced at the end."""
    t, v = run.series["t_plus"], run.series["vt_plus"]
    after = t >= run.meta["params"]["ramp_t_plus"]
    s, starts, strengths = events_of(run)
    inside = in_events(t, starts, s.duration_plus)
    displaced = run.series.get("n_displaced")
    d_plus = run.meta["case"]["d_plus"]
    advance, forward = (float(np.trapz(x, t[after])) / d_plus for x in (v[after], np.maximum(v[after], 0.0)))
    return dict(amplitude=s.amplitude_plus, seed=s.seed, events=len(starts), strengths=strengths,
                moving=float(np.mean(v[after] > MOVING_U_STAR)), mean=float(v[after].mean()),
                peak=float(v[after].max()), during=_mean(v[after & inside]), between=_mean(v[after & ~inside]),
                advance=advance, recovered=1.0 - advance / forward if forward > 0 else float("nan"),
                displaced=float(displaced[-1]) if displaced is not None else float("nan"))


def rows(declared, root):
    done, missing = stored.of_declared(declared, root)
    out = [dict(run=run, p_plus=run.p_plus, **measures(run)) for run in done]
    return sorted(out, key=lambda x: (x["p_plus"], x["amplitude"], x["seed"])), missing


def by_amplitude(out):
    """For each (P+, amplitude): the event seeds' runs together, against the P+'s run without
    events (``plain``, None where it is missing): mean over the seeds of the time moving, the
    mean v_t+ and its ratio to the plain run's (nan where the plain bed is still: its mean below
    STILL_U_STAR), and the range of the spheres displaced."""
    groups = {}
    for r in out:
        groups.setdefault((r["p_plus"], r["amplitude"]), []).append(r)
    summary = []
    for (p, a), runs in sorted(groups.items()):
        plain = groups.get((p, 0.0), [None])[0]
        mean = float(np.mean([r["mean"] for r in runs]))
        summary.append(dict(p_plus=p, amplitude=a, seeds=len(runs), moving=float(np.mean([r["moving"] for r in runs])),
                            mean=mean,
                            ratio=mean / plain["mean"] if plain and plain["mean"] > STILL_U_STAR else float("nan"),
                            displaced=(min(r["displaced"] for r in runs), max(r["displaced"] for r in runs)),
                            plain_displaced=plain["displaced"] if plain else float("nan")))
    return summary


def _events(r):
    return f"{r['events']} ({', '.join(f'{x:.2f}' for x in r['strengths'])})" if r["events"] else "0"


def markdown(out, missing):
    lines = ["| P+ | amplitude, u* | event seed | events (strength in the cell) | time moving | mean v_t+ | peak v_t+ |"
             " v_t+ during events | between events | top layer's advance, d | given back | displaced > 1 d |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r['p_plus']:g} | {r['amplitude']:g} | {r['seed']} | {_events(r)} | {100 * r['moving']:.0f} % |"
              f" {r['mean']:.3g} | {r['peak']:.3g} | {r['during']:.3g} | {r['between']:.3g} | {r['advance']:.2g} |"
              f" {100 * r['recovered']:.0f} % | {r['displaced']:.0f} |"
              for r in out]
    lines += ["", "Each amplitude, its event seeds together, against the run of the same P+ without events "
              f"(A = 0; the ratio is of the mean v_t+ after the ramp, nan where the bed without events is still, "
              f"its mean below {STILL_U_STAR:g}):", "",
              "| P+ | amplitude, u* | seeds | time moving | mean v_t+ | ratio to A = 0 | displaced > 1 d (A = 0) |",
              "|---|---|---|---|---|---|---|"]
    lines += [f"| {g['p_plus']:g} | {g['amplitude']:g} | {g['seeds']} | {100 * g['moving']:.0f} % | {g['mean']:.3g} |"
              f" {g['ratio']:.3g} | {g['displaced'][0]:.0f}-{g['displaced'][1]:.0f} ({g['plain_displaced']:.0f}) |"
              for g in by_amplitude(out)]
    lines += stored.left_out(missing)
    return "\n".join(lines) + "\n"


@styled
def figure(out):
    p_values = sorted({r["p_plus"] for r in out})
    fig, axes = subplots(len(p_values), 1, figsize=(5.0, 1.8 * len(p_values)), squeeze=False, sharex=True)
    for ax, p in zip(axes[:, 0], p_values):
        for r in (x for x in out if x["p_plus"] == p):
            plain = r["amplitude"] == 0                  # on top, dashed: the runs with events share its start
            line, = ax.plot(r["run"].series["t_plus"], r["run"].series["vt_plus"], lw=0.7,
                            **(dict(color="k", ls="--", zorder=3) if plain else {}),
                            label="no events" if plain else f"A = {r['amplitude']:g}, seed {r['seed']}")
            s, starts, _ = events_of(r["run"])
            for t0 in starts:
                ax.axvspan(t0, t0 + s.duration_plus, color=line.get_color(), alpha=0.12, lw=0)
        ax.set_yscale("symlog", linthresh=1e-4)
        ax.set_ylabel(f"$v_{{t,+}}$, $P_+$ = {p:g}", fontsize=7)
        ax.legend(fontsize=5, ncol=2)
    axes[-1, 0].set_xlabel("$t_+$ (shaded: sweep events)")
    fig.tight_layout()
    return fig


def report(declared, root, out):
    """The sweep study's block, and fig_sweeps in ``out``."""
    return block("sweeps", *rows(declared, root), markdown, figure, out)
