"""The decided study's report: each run held to its cap beside the committed run it continues (the first window's
value and state, by the 10 % rule of analysis/steady.py and by the test of analysis/decide.py, against the held
run's), and the test's calibration: its false alarms on the runs far from the threshold, its power on drifts
added to their own noise, beside the 10 % rule's."""
from dataclasses import replace

import numpy as np

from analysis import decide, figures, steady
from analysis.style import block, styled, subplots
from engines import rest
from store import stored
from store.paths import run_folder

LATE_WINDOWS = ((100.0, 200.0), (200.0, 300.0))   # a held run's windows once its flow has long developed
CAP_T_PLUS = 300.0                                 # how long a run near the threshold is held (studies/decided.py)


def held_name(bedset, description, cap=CAP_T_PLUS):
    """The name of a run held to ``cap``: its bed set's and its own (table1 and quick share descriptions)."""
    return f"{bedset}_{description}_to{cap:g}"


def with_continuations(runs, root, cap=CAP_T_PLUS):
    """``runs``, each with its continuation to ``cap`` attached (StoredRun.continued) where one is stored complete
    under ``root``: the claims then read the decided run (analysis/choices.py ``continued``)."""
    out = []
    for r in runs:
        bedset = r.meta["params"]["preset"]
        longer = stored.load_run(run_folder(root, bedset, held_name(bedset, r.name, cap)))[0]
        out.append(replace(r, continued=longer) if longer is not None else r)
    return out


def pairs(cut, held, root):
    """[(cut Run or None, held Run or None, the held run's declared name)] of declared Runs in matching order."""
    load = lambda r: stored.load_run(run_folder(root, r.bedset, r.description))[0]   # noqa: E731
    return [(load(c), load(h), h.description) for c, h in zip(cut, held)]


def decision(run, window=decide.DEFAULT_WINDOW):
    t, v = run.series["t_plus"], run.series["vt_plus"]
    return decide.decide(t, v, run.meta["params"]["ramp_t_plus"], window)


def same_start(cut, held):
    """Whether the held run's samples up to the cut run's end equal the cut run's, bit for bit, in every column
    the cut run has."""
    n = cut.series["t_plus"].size
    return all(np.array_equal(cut.series[k], held.series[k][:n], equal_nan=True) for k in cut.series)


def _value(d):
    return f"{d.value:.3g} ± {d.stderr:.2g}" if np.isfinite(d.stderr) else f"{d.value:.3g}"


def states_table(found):
    lines = ["| run | P+ | first window: v_t+, 10 % rule, test | held to | held: v_t+ (last third), state | decay, t+ |"
             " same bits |", "|---|---|---|---|---|---|---|"]
    for cut, held, _ in found:
        first, last = decision(cut), decision(held)
        decay = f"{last.decay_t_plus:.3g}" if np.isfinite(last.decay_t_plus) else "-"
        lines.append(f"| {held.name} | {held.p_plus:g} | {_value(first)}, {figures.steady_of(cut).state}, {first.state} | "
                     f"{held.series['t_plus'][-1]:g} | {_value(last)}, {last.state} | {decay} | "
                     f"{'yes' if same_start(cut, held) else 'NO'} |")
    return "\n".join(lines)


def old_flags(t, v):
    """Whether the 10 % rule (analysis/steady.py) calls the window (t, v) drifting, were it resolved."""
    change, sigma = steady.drift(v, float(np.mean(v)))
    return abs(change) > steady.DRIFT_TOLERANCE and abs(sigma) > steady.DRIFT_SIGMA


def late_windows(runs):
    """{"run, a-b t+": (t, v)} of the held runs' LATE_WINDOWS."""
    out = {}
    for r in runs:
        t, v = r.series["t_plus"], r.series["vt_plus"]
        for a, b in LATE_WINDOWS:
            inside, reached = steady.on_grid(t, a, b)
            if reached:
                out[f"{r.name}, {a:g}-{b:g} t+"] = (t[inside], v[inside])
    return out


def flagged(sets):
    """The line naming each window the test flags, with its slope over its length (of its mean) and z: a slope
    many times the batches' noise may be the run's own slow relaxation, not a false alarm."""
    found = []
    for windows in sets.values():
        for name, (t, v) in windows.items():
            line = decide.trend(t, v)
            if line.batches >= decide.MIN_BATCHES and line.p_value < decide.ALPHA:
                found.append(f"{name} ({100 * line.slope * line.span / line.mean:+.2g} % over the window, "
                             f"z = {line.z:.1f})")
    return "Windows the test flags: " + ("; ".join(found) if found else "none") + "."


def calibration_rows(sets):
    """Rows of the false-alarm table: {label: [(t, v)]} -> its tested windows, the test's flags and rate (95 %),
    its z-scores' spread, and the 10 % rule's flags on the same windows."""
    lines = ["| windows without a trend | windows | tested (4 batches or more) | test flags at 5 % | rate (95 %) |"
             " z spread (1 if calibrated) | 10 % rule flags |", "|---|---|---|---|---|---|---|"]
    for label, windows in sets.items():
        series = list(windows.values())
        tested, flags, spread = decide.false_alarms(series)
        lo, hi = decide.binomial_interval(flags, tested) if tested else (np.nan, np.nan)
        rate = f"{flags / tested:.2f} ({lo:.2f}-{hi:.2f})" if tested else "-"
        old = sum(old_flags(t, v) for t, v in series)
        spread_text = f"{spread:.2f}" if np.isfinite(spread) else "-"
        lines.append(f"| {label} | {len(series)} | {tested} | {flags} | {rate} | {spread_text} | {old} of {len(series)} |")
    return "\n".join(lines)


def power_rows(series):
    lines = ["| drift added across the window (of its mean) | test finds it | 10 % rule finds it |", "|---|---|---|"]
    for drift in decide.DRIFTS:
        tilted = [(t, v + drift * np.mean(v) * (t - t[0]) / (t[-1] - t[0])) for t, v in series]
        old = np.mean([old_flags(t, v) for t, v in tilted])
        lines.append(f"| {100 * drift:g} % | {decide.power(series, drift):.2f} | {old:.2f} |")
    return "\n".join(lines)


def calibration(short_far, held_far):
    """The calibration block: false alarms on the 60 t+ runs far from the threshold (their decision windows) and
    on the held ones' late windows; power on drifts added to the windows that can be tested."""
    sets = {"60 t+ runs on the study beds, P+ >= 7, last third": {r.name: decide.windows_of(r) for r in short_far},
            "held quick runs, P+ >= 7, 100-200 and 200-300 t+": late_windows(held_far)}
    testable = [w for ws in sets.values() for w in ws.values() if decide.trend(*w).batches >= decide.MIN_BATCHES]
    return "\n\n".join([calibration_rows(sets), flagged(sets), f"Power, on the {len(testable)} testable windows "
                        "above with a linear drift added to their own samples:", power_rows(testable)])


def rest_stop(run, after_t_plus):
    """The first checkpoint t+ >= ``after_t_plus`` at which the held run's bed is at rest (engines/rest.py
    flow_at_rest), the rule flow_run.py applies with stop_at_rest_t_plus; None if it never is."""
    t, v, fastest = (run.series[k] for k in ("t_plus", "vt_plus", "max_speed_plus"))
    every = run.meta["params"].get("checkpoint_t_plus", 5.0)
    for end in np.arange(np.ceil(after_t_plus / every) * every, t[-1] + 0.5 * every, every):
        upto = t <= end + 1e-6
        if rest.flow_at_rest(t[upto], v[upto], fastest[upto], after_t_plus):
            return float(t[upto][-1])
    return None


def rest_stop_table(found, after_t_plus):
    """Where the rest stop ends each held run, and its state there against its state at its own end: the same,
    wherever the bed stays at rest."""
    lines = [f"| run | at rest from, t+ (the rule, from t+ = {after_t_plus:g}) | state there | state at its end, t+ |",
             "|---|---|---|---|"]
    for _, held, _ in found:
        end, at = float(held.series["t_plus"][-1]), rest_stop(held, after_t_plus)
        there = "-"
        if at is not None:
            upto = held.series["t_plus"] <= at + 1e-6
            there = decide.decide(held.series["t_plus"][upto], held.series["vt_plus"][upto],
                                  held.meta["params"]["ramp_t_plus"]).state
        ended = "at rest, stopped" if held.meta.get("stopped_at_rest") else "held"
        lines.append(f"| {held.name} | {'never' if at is None else f'{at:g}'} | {there} | "
                     f"{decision(held).state}, {end:g} ({ended}) |")
    return "\n".join(lines)


@styled
def figure(found):
    """v_t+ of each held run against t+, its first window's end marked."""
    fig, ax = subplots(figsize=(6.0, 3.6))
    for cut, held, _ in found:
        ax.plot(held.series["t_plus"], np.abs(held.series["vt_plus"]), lw=0.6, label=f"{held.name} ({decision(held).state})")
        ax.axvline(cut.series["t_plus"][-1], color="0.6", lw=0.4, ls=":")
    ax.set_yscale("log")
    ax.set_xlabel("t+")
    ax.set_ylabel("|v_t+| (dotted: the first run's end)")
    ax.legend(fontsize=5, loc="lower left")
    fig.tight_layout()
    return fig


def report(cut, held, far_short, root, out, rest_after_t_plus):
    """{block: markdown} of the decided study: the held runs beside their first windows, and the calibration."""
    every = pairs(cut, held, root)
    found = [(c, h, n) for c, h, n in every if c is not None and h is not None]
    missing = [n for c, h, n in every if h is None]
    far_held = [h for c, h, _ in found if h.p_plus >= 7]
    blocks = block("held", found, missing, lambda f, m: states_table(f) + (
        f"\n\nStill to run: {len(m)} of the {len(every)} held runs (yade_scripts/decided.table lists them)." if m else ""),
        figure, out)
    blocks["calibration"] = calibration(decide.far_from_threshold(far_short), far_held)
    blocks["rest_stop"] = rest_stop_table(found, rest_after_t_plus)
    return blocks
