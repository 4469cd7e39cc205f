"""The onset threshold by the criterion fixed before its runs (docs/studies/onset.md, analysis/thresholds.py).

Each run: a bed at rest, the flow ramped to theta over the run's ramp and held to its end; the observation
time T_obs is the time after the ramp. A bed is set moving when the net count through the plane
(``n_crossed``) grows by thresholds.MOVED_GRAINS within T_obs; its flux is the Einstein number q* over T_obs
(engines/measures.py). theta_c lies between the highest theta at which no bed moved and the lowest from
which every bed did (thresholds.onset): the interval carries the bed-to-bed spread. Each run's state
(locked, steady or drifting: analysis/steady.py) says whether its window had settled by the end.
"""
import numpy as np

from analysis import reference, shields, steady, thresholds
from analysis.style import block, styled, subplots
from engines import measures
from store import stored

OBSERVE_T_PLUS = 40.0     # T_obs of the onset runs; the longer watch holds its theta longer
# the criterion's count of grains through the plane, and two stricter readings of it (declared on 2026-12-23)
COUNTS = (thresholds.MOVED_GRAINS, 5, 10)


def run_row(run):
    """One bed at one theta: its crossings and q* over T_obs, and its v_t+ state."""
    c, p = run.meta["case"], run.meta["params"]
    t = run.series["t_plus"]
    observe = p["duration_t_plus"] - p["ramp_t_plus"]
    crossed = thresholds.grains_crossed(t, run.series["n_crossed"], p["ramp_t_plus"], observe)
    first = thresholds.grains_crossed(t, run.series["n_crossed"], p["ramp_t_plus"], min(observe, OBSERVE_T_PLUS))
    last = thresholds.grains_crossed(t, run.series["n_crossed"], p["ramp_t_plus"] + max(observe - OBSERVE_T_PLUS, 0.0),
                                     min(observe, OBSERVE_T_PLUS))
    seconds = observe * c["time_unit_s"]
    d = c["d"]
    q_star = measures.einstein_number(crossed, np.pi * d ** 3 / 6.0, run.meta["cell_m"][1], seconds, d,
                                      (c["rho_grain"] / c["rho_fluid"] - 1.0) * c["gravity"])
    return dict(name=run.name, d_mm=1e3 * d, theta=c["shields_of_u_star"], r_star=c["d_plus"], seed=p["seed"],
                observe_t_plus=observe, observe_s=seconds, crossed=crossed, crossed_first=first, crossed_last=last,
                moved=crossed >= thresholds.MOVED_GRAINS,
                q_star=float(q_star), steady=steady.steady(t, run.series["vt_plus"], p["ramp_t_plus"]))


def rows(declared, root):
    done, missing = stored.of_declared(declared, root)
    return sorted(map(run_row, done), key=lambda r: (r["d_mm"], r["theta"], r["seed"])), missing


def by_theta(out):
    """{d_mm: [(theta, [row of each bed])]} in rising theta."""
    found = {}
    for r in out:
        found.setdefault(r["d_mm"], {}).setdefault(round(r["theta"], 6), []).append(r)
    return {d: sorted(thetas.items()) for d, thetas in sorted(found.items())}


def _onset(sweep):
    """thresholds.onset of [(theta, [row of each bed])], by whether each bed moved."""
    return thresholds.onset([(theta, [b["moved"] for b in beds]) for theta, beds in sweep])


def intervals(out):
    """{d_mm: (no bed moved up to, every bed moved from)} by thresholds.onset."""
    return {d: _onset(sweep) for d, sweep in by_theta(out).items()}


def _span(values, fmt):
    lo, hi = min(values), max(values)
    return fmt.format(lo) if lo == hi else f"{fmt.format(lo)} to {fmt.format(hi)}"


def markdown(out, missing):
    lines = ["| d, mm | theta | R* | beds | moved | grains crossed | q* over T_obs | states | T_obs, t+ (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for d, sweep in by_theta(out).items():
        for theta, beds in sweep:
            states = [b["steady"].state for b in beds]
            lines.append(f"| {d:g} | {theta:.3g} | {beds[0]['r_star']:.3g} | {len(beds)} | "
                         f"{sum(b['moved'] for b in beds)} of {len(beds)} | {', '.join(str(round(b['crossed'])) for b in beds)} | "
                         f"{_span([b['q_star'] for b in beds], '{:.2g}')} | "
                         f"{', '.join(f'{states.count(s)} {s}' for s in ('locked', 'steady', 'drifting') if s in states)} | "
                         f"{_span([b['observe_t_plus'] for b in beds], '{:g}')} "
                         f"({_span([b['observe_s'] for b in beds], '{:.2g}')}) |")
    lines += ["", f"Onset thresholds (a bed moved: {thresholds.MOVED_GRAINS} grains or more crossed the plane within "
              "T_obs; the interval runs from the highest theta at which no bed moved to the lowest from which every "
              "bed did), against the laminar experiments:", "",
              "| d, mm | theta_c, onset | laminar experiments |", "|---|---|---|"]
    lines += [f"| {d:g} | {shields.interval_text(low, high)} | {shields.laminar_text(low, high)} |"
              for d, (low, high) in intervals(out).items()]
    lines += stored.left_out(missing)
    return "\n".join(lines) + "\n"


def _interval_bar(ax, d, low, high, colour, shift, label, dashed=False):
    """theta_c's interval for size ``d`` as a bar beside its beds, at ``shift`` times the R* of its middle."""
    mid = np.sqrt(low * high)
    bar = ax.errorbar(shields.grain_reynolds(mid, reference.d_star(1e-3 * d)) * shift, mid,
                      yerr=[[mid - low], [high - mid]], fmt="_", ms=8, color=colour, capsize=2, label=label)
    if dashed:
        bar.lines[2][0].set_linestyle("--")


@styled
def figure(out, watched=()):
    """The Shields diagram: each theta of each size with the share of its beds set moving (filled: every
    bed, half-filled: some, open: none) and the onset interval (bar), the interval over the longer watch of
    ``watched`` beside it (dashed), the laminar band and the turbulent curves."""
    fig, ax = subplots(figsize=(4.2, 3.6))
    shields.curves(ax)
    longer = watched_intervals(watched, out) if watched else {}
    for (d, sweep), (low, high) in zip(by_theta(out).items(), intervals(out).values()):
        colour, marker = shields.size_style(d)
        for j, (theta, beds) in enumerate(sweep):
            share = sum(b["moved"] for b in beds) / len(beds)
            ax.plot(beds[0]["r_star"], theta, marker, ms=5, color=colour, mfc=colour if share > 0 else "none",
                    fillstyle="full" if share in (0, 1) else "bottom", label=f"beds, d = {d:g} mm" if j == 0 else None)
        if low is not None and high is not None:
            _interval_bar(ax, d, low, high, colour, 1.1, f"onset in 40 t+, d = {d:g} mm")
        if None not in longer.get(d, (None,)):
            _interval_bar(ax, d, *longer[d], colour, 1.25, f"onset in {watched[0]['observe_t_plus']:g} t+, d = {d:g} mm",
                          dashed=True)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("$R_* = u_* d / \\nu$")
    ax.set_ylabel("$\\theta$")
    ax.set_title("onset: grains crossing a plane within $T_{obs}$ (coupled flow)", fontsize=7)
    ax.legend(fontsize=4.5, loc="upper right")
    fig.tight_layout()
    return fig


def _bed(row):
    """A row's size, theta and bed: the key that pairs a watched bed with its 40 t+ run."""
    return row["d_mm"], round(row["theta"], 6), row["seed"]


def to_watch(out):
    """{d_mm: thetas} the longer watch holds: each size's highest theta at which no bed moved within T_obs, and
    every theta above it at which not every bed did (where the onset's interval is open)."""
    found = {}
    for d, sweep in by_theta(out).items():
        low, high = _onset(sweep)
        if low is not None:
            found[d] = tuple(theta for theta, _ in sweep if theta >= low and (high is None or theta < high))
    return found


def watched_intervals(watched, short):
    """{d_mm: (low, high)} of theta_c for an observation as long as the watch's. A theta watched on every bed of
    its 40 t+ runs enters by its watch; each theta above the highest such one enters by its 40 t+ runs (once the
    whole watch ran, every bed there moved within 40 t+, by the rule of to_watch). Every other theta, one
    watched on only some of its beds among them, enters neither end."""
    held, found = by_theta(watched), {}
    for d, sweep in by_theta(short).items():
        beds_at = {theta: len(beds) for theta, beds in sweep}
        whole = [(theta, beds) for theta, beds in held.get(d, []) if len(beds) == beds_at.get(theta)]
        if whole:
            top = max(theta for theta, _ in whole)
            above = [(theta, beds) for theta, beds in sweep if theta > top]
            found[d] = _onset(whole + above)
    return found


def watch_markdown(watched, short):
    """The longer watch, bed by bed, beside the same bed's 40 t+ run at that theta: the count within the watch's
    first 40 t+ (the same flow to that time) and within all of it."""
    alone = {_bed(r): r for r in short}
    lines = ["| d, mm | theta | bed | crossed in the first 40 t+ (its 40 t+ run) | crossed in T_obs | moved | "
             "q* over T_obs | state | T_obs, t+ (s) |", "|---|---|---|---|---|---|---|---|---|"]
    for w in watched:
        same = alone.get(_bed(w))
        lines.append(f"| {w['d_mm']:g} | {w['theta']:.3g} | {w['seed']} | {round(w['crossed_first'])} "
                     f"({round(same['crossed']) if same else 'not run'}) | {round(w['crossed'])} | "
                     f"{'yes' if w['moved'] else 'no'} | {w['q_star']:.2g} | {w['steady'].state} | "
                     f"{w['observe_t_plus']:g} ({w['observe_s']:.2g}) |")
    return "\n".join(lines + ["", watch_summary(watched, short)])


def watch_summary(watched, short):
    """How many watched beds moved at each size and theta, against the same beds in their 40 t+ runs, and the
    onset interval each size's watch gives beside its 40 t+ one."""
    before = {_bed(r): r for r in short}
    longest = max(w["observe_t_plus"] for w in watched)
    parts = []
    for d, sweep in by_theta(watched).items():
        for theta, beds in sweep:
            alone = [before[_bed(b)] for b in beds if _bed(b) in before]
            parts.append(f"{d:g} mm at theta = {theta:.3g} ({_span([b['observe_s'] for b in beds], '{:.2g}')} s), "
                         f"{sum(b['moved'] for b in beds)} of {len(beds)} (in their 40 t+ runs, "
                         f"{sum(r['moved'] for r in alone)} of {len(alone)})")
    resting = [b for b in watched if _bed(b) in before and not before[_bed(b)]["moved"]]
    short_intervals = intervals(short)
    spans = [f"{d:g} mm {shields.interval_text(*i)} (40 t+: {shields.interval_text(*short_intervals[d])})"
             for d, i in watched_intervals(watched, short).items()]
    return (f"Held {longest / OBSERVE_T_PLUS:g} times longer ({longest:g} t+), the watched beds that moved by the same "
            f"count of {thresholds.MOVED_GRAINS} grains: {'; '.join(parts)}. Of the watched beds at rest in their "
            f"40 t+ runs, {sum(b['moved'] for b in resting)} of {len(resting)} moved within the {longest:g} t+. "
            f"The onset interval over the watch: "
            f"{'; '.join(spans) if spans else 'no size watched on every bed of a theta yet'}.")


def moved_by(out, grains, counted="crossed_first"):
    """The rows with ``moved`` read again: ``grains`` or more crossed in their ``counted`` window."""
    return [dict(r, moved=r[counted] >= grains) for r in out]


def count_table(found, watched):
    """How the onset interval moves with the reading of 'moved': the count within the first 40 t+ (COUNTS), and
    a rate, the bed still moving at the end of its watch (the count of the criterion within its last 40 t+)."""
    readings = {f"{k} grains or more in the first 40 t+": intervals(moved_by(found, k)) for k in COUNTS}
    if watched:
        rate = moved_by(watched, thresholds.MOVED_GRAINS, "crossed_last")
        readings[f"still moving at the end of the watch ({thresholds.MOVED_GRAINS} grains or more in its last "
                 f"{OBSERVE_T_PLUS:g} t+)"] = watched_intervals(rate, found)
    sizes = sorted({d for i in readings.values() for d in i})
    lines = ["| reading of 'moved' | " + " | ".join(f"d = {d:g} mm: theta_c (against Ouriemi et al. 2007)" for d in sizes)
             + " |", "|---" * (len(sizes) + 1) + "|"]
    for label, found_intervals in readings.items():
        cells = [f"{shields.interval_text(*found_intervals[d])} ({shields.laminar_text(*found_intervals[d])})"
                 if d in found_intervals else "-" for d in sizes]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def report(declared, root, out, watched=()):
    """The onset study's blocks, and fig_onset in ``out``: the onset at T_obs = 40 t+ over ``declared``, and the
    longer watch of ``watched`` beside the same beds' 40 t+ runs."""
    found, missing = rows(declared, root)
    long, left = rows(watched, root)
    blocks = block("onset", found, missing, markdown, lambda beds: figure(beds, long), out)
    blocks["watch"] = "\n".join(([watch_markdown(long, found)] if long else []) + stored.left_out(left)).strip()
    blocks["counts"] = count_table(found, long) if found else "No complete run yet."
    return blocks
