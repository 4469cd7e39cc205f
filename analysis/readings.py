"""Which reading of the paper reproduces its claims (docs/studies/readings.md): every claim against
every reading, by the criteria of analysis/claims.py.

Over the readings study's runs (the base reading's are the quick study's) and, for the cross-case
claim, the six cases at exactly P+ = 3.6 of table1: the verdicts and the measures, a row per reading
and ordinate, and fig_readings (Fig. 4 under today's reading beside the reading that agrees with most
claims).
"""
from dataclasses import dataclass

import numpy as np

from analysis import claims, held, robustness, style
from store import setups, stored
from analysis.style import styled, subplots

# (name, the run columns it changes, what it reads): "base" is the package's default; "lowering" combines the
# run readings that each lower v_t+ at P+ = 3.6 (beyond the rule fixed before the runs, which called for none)
READINGS = (("base", {}, "the package's default"),
            ("stokes", {"drag_law": "difelice_stokes"}, "f = eps^-chi on Stokes drag (f = 1 isolated)"),
            ("eps2", {"drag_law": "difelice_eps2"}, "f = (C_D Re/24) eps^(2 - chi)"),
            ("superficial", {"fluid_velocity": "superficial"}, "Eq. 9 gives the superficial velocity; a grain sees u/eps"),
            ("nobuoyancy", {"buoyancy": 0}, "no buoyancy"),
            ("meantop", {"surface": "mean_top"}, "fluid and window at the mean top"),
            ("cells4", {"conc_cell_d": 4}, "concentration on 4 d grid cells"),
            ("cells1", {"conc_cell_d": 1}, "concentration on 1 d grid cells"),
            ("grid4", {"fluid_grid_d": 4}, "Eq. 9 interpolated from a 4 d grid"),
            ("grid1", {"fluid_grid_d": 1}, "Eq. 9 interpolated from a 1 d grid"),
            ("lowering", {"drag_law": "difelice_eps2", "buoyancy": 0, "conc_cell_d": 4},
             "eps2, nobuoyancy and cells4 together"),
            ("lowering60", {"drag_law": "difelice_eps2", "buoyancy": 0, "conc_cell_d": 4, "duration_t_plus": 60.0},
             "lowering, run 60 t+ at P+ = 3.6 (its 30 t+ windows drift)"))
DEFAULTS = {"drag_law": "difelice", "fluid_velocity": "interstitial", "buoyancy": 1, "surface": "max",
            "conc_cell_d": 0.0, "fluid_grid_d": 0.0}     # and the run length of the bed set's domain
LOWER_BY = 0.7      # the rule fixed before the runs: a reading that lowers v_t+ at P+ = 3.6 below 0.7 x the default's
NEAR_BY = 2.0       # the rule fixed before the runs: within this factor of 0.25 at P+ = 3.6, run across the six cases


def reading_of(params):
    """The name of the reading a run's parameters make (None if no reading changes just those columns); a run
    length is a reading's only where it differs from the bed set's domain's."""
    defaults = dict(DEFAULTS, duration_t_plus=setups.bedset(params["preset"]).domain.duration_t_plus)
    changed = {k: params.get(k, v) for k, v in defaults.items() if params.get(k, v) != v}
    return next((name for name, columns, _ in READINGS if columns == changed), None)


def model_of(name):
    """The reading whose run columns are ``name``'s less its run length (the same model, run for as long as the
    domain's runs are: lowering60 across the six cases is lowering on the study beds, whose runs last 60 t+)."""
    columns = {k: v for k, v in dict((n, c) for n, c, _ in READINGS)[name].items() if k != "duration_t_plus"}
    return next(n for n, c, _ in READINGS if c == columns)


def mean_at(runs, ordinate=claims.Ordinate()):
    """The mean over ``runs`` at P+ = 3.6 of their steady top-layer velocity read by ``ordinate`` (NaN: none)."""
    found = claims.at_p_plus(runs, ordinate, claims.reference.GYR_SCHMID_P_PLUS)
    return np.mean([s.value for s in found.values()]) if found else np.nan


def near_paper(groups):
    """[(reading, ordinate)] of the rows whose v_t+ at P+ = 3.6 comes within NEAR_BY of the paper's 0.25."""
    paper = claims.reference.VT_AT_GYR_SCHMID
    return [(name, o) for name, *_ in READINGS if name in groups for o, runs in ordinates(name, groups[name])
            if paper / NEAR_BY <= mean_at(runs, o) <= NEAR_BY * paper]


def called_across_cases(groups):
    """The models (model_of) the rule calls for running across the six cases, in READINGS order."""
    called = {model_of(name) for name, _ in near_paper(groups)}
    return [name for name, *_ in READINGS if name in called]


def cross_case_rule(groups):
    """The markdown line of the rows within NEAR_BY of the paper's 0.25 at P+ = 3.6: the readings the rule fixed
    before the runs calls for running across the six cases."""
    near = [label(name, o) for name, o in near_paper(groups)]
    return (f"Within a factor {NEAR_BY:g} of 0.25 at P+ = 3.6, so called for across the six cases (the study beds at "
            "P+ = 3.6): " + (", ".join(near) if near else "none") + "; the models run there: "
            + ", ".join(called_across_cases(groups)) + ".")


def combination_rule(groups):
    """The markdown line of what the rule fixed before the runs calls for: the readings whose v_t+ at P+ = 3.6
    is below LOWER_BY times the default's, to be combined."""
    base = mean_at(groups.get("base", []))
    single = [name for name, columns, _ in READINGS if len(columns) == 1 and "duration_t_plus" not in columns]
    ratios = {name: mean_at(groups[name]) / base for name in single if name in groups}
    ratios = {n: r for n, r in ratios.items() if np.isfinite(r)}
    if not ratios:
        return "No single reading has run at P+ = 3.6 yet."
    lowest = min(ratios, key=ratios.get)
    called = sorted(n for n, r in ratios.items() if r < LOWER_BY)
    return ("v_t+ at P+ = 3.6 over the default's, by reading: " + ", ".join(f"{n} {r:.2f}" for n, r in ratios.items())
            + f". The lowest is {lowest} ({ratios[lowest]:.2f}); the rule (below {LOWER_BY:g}) calls for "
            + (f"combining {', '.join(called)}." if called else "no combination.") + combined(groups, base))


def combined(groups, base):
    """The sentence of each combination run so far: its v_t+ at P+ = 3.6 over the default's, beside the product
    of its readings' own ratios, and how many of its beds' windows still drift."""
    out = []
    for name, columns, _ in READINGS:
        parts = [n for n, c, _ in READINGS if len(c) == 1 and c.items() <= columns.items()]
        if len(parts) < 2 or name not in groups:
            continue
        found = claims.at_p_plus(groups[name], claims.Ordinate(), claims.reference.GYR_SCHMID_P_PLUS)
        states = [s.state for s in found.values()]
        alone = np.prod([mean_at(groups[n]) / base for n in parts if n in groups])
        out.append(f" {name} ({' + '.join(parts)}): {mean_at(groups[name]) / base:.2f}, against {alone:.2f} for the product "
                   f"of its parts alone; {states.count('drifting')} of {claims.bed_count(len(states))} drifting.")
    return "".join(out)


def ordinates(name, runs):
    """[(ordinate, the runs it reads)]: v_t+ and v_t+/u0+ over every run of the reading, and for the base
    reading also the top layer measured from the mean top, over the runs that recorded it."""
    out = [(claims.Ordinate(), runs), (claims.Ordinate(per_slip=True), runs)]
    mean_top = [claims.Ordinate(window="mean_top"), claims.Ordinate(per_slip=True, window="mean_top")]
    recorded = read_by(mean_top[0], runs)
    if name == "base" and recorded:
        out += [(o, recorded) for o in mean_top]
    return out


def read_by(ordinate, runs):
    """The runs that recorded the column ``ordinate`` reads."""
    return [r for r in runs if ordinate.column in r.series]


def grouped(declared, root):
    """({reading: [StoredRun]} of the declared runs complete under ``root``, the declared runs not complete)."""
    found, _ = stored.of_declared(declared, root)
    groups = {}
    for run in held.with_continuations(found, root):
        name = reading_of(run.meta["params"])
        if name is not None:
            groups.setdefault(name, []).append(run)
    complete = {run.name for run in found}
    return groups, [r for r in declared if r.description not in complete]


def by_reading(runs):
    """{reading: [StoredRun]} of ``runs``."""
    out = {}
    for run in runs:
        out.setdefault(reading_of(run.meta["params"]), []).append(run)
    return out


def judges(groups, cross, deep=()):
    """[(reading, ordinate, judge)] in READINGS order, ``judge(ordinate)`` the row's [Claim] read by an ordinate
    (its choices changed, for analysis/robustness.py); a row's cross-case claim over the runs of its model
    (model_of) among ``cross``, the six cases at P+ = 3.6, and its Fig. 6 claim over its model's runs among
    ``deep`` (a bed deeper than Fig. 6's height) where there are any."""
    across, deeper = by_reading(cross), by_reading(deep)

    def judge_of(name, runs):
        return lambda o: claims.judge(runs, o, read_by(o, across.get(model_of(name), [])), deeper.get(model_of(name), []))
    return [(name, o, judge_of(name, runs)) for name, *_ in READINGS
            for o, runs in (ordinates(name, groups[name]) if name in groups else ())]


def rows(groups, cross, deep=()):
    """[(reading, ordinate, [Claim])] of judges(), under the package's choices."""
    return [(name, o, judge(o)) for name, o, judge in judges(groups, cross, deep)]


def robust_rows(groups, cross, deep=()):
    """[(row label, [analysis.robustness.Robust])] of every reading and ordinate."""
    return [(label(name, o), robustness.judged(judge, o)) for name, o, judge in judges(groups, cross, deep)]


def not_run(declared):
    """The markdown table of the declared runs not complete: how many, by reading and P+."""
    ps = sorted({r.params["P_plus"] for r in declared})
    count = {}
    for r in declared:
        key = (reading_of(r.params), r.params["P_plus"])
        count[key] = count.get(key, 0) + 1
    lines = [f"Not yet run or not complete: {len(declared)} runs (beds of seeds 1-3), by reading and P+:", "",
             "| reading | " + " | ".join(f"{p:g}" for p in ps) + " |", "|---" * (len(ps) + 1) + "|"]
    for name, *_ in READINGS:
        if any((name, p) in count for p in ps):
            lines.append(f"| {name} | " + " | ".join(str(count.get((name, p), "")) for p in ps) + " |")
    return "\n".join(lines)


def label(name, ordinate):
    return name + (f" + {ordinate.label()}" if ordinate.label() else "")


def score(claims_of_row):
    return sum(c.verdict == claims.AGREES for c in claims_of_row)


def blocks(table_rows, missing=()):
    """{"readings": what each reads, "verdicts": reading x claim, "measures": the measured values}."""
    head = "| reading | " + " | ".join(claims.CLAIMS) + " | agrees |"
    rule = "|---" * (len(claims.CLAIMS) + 2) + "|"
    verdicts = [head, rule] + [f"| {label(n, o)} | " + " | ".join(c.verdict for c in cs) + f" | {score(cs)} |"
                               for n, o, cs in table_rows]
    measures = [head.replace(" agrees |", ""), "|---" * (len(claims.CLAIMS) + 1) + "|"] + [
        f"| {label(n, o)} | " + " | ".join(c.measured for c in cs) + " |" for n, o, cs in table_rows]
    if missing:
        measures += ["", not_run(missing)]
    what = ["| reading | what it reads |", "|---|---|"] + [f"| {n} | {w} |" for n, _, w in READINGS]
    return {"readings": "\n".join(what), "verdicts": "\n".join(verdicts), "measures": "\n".join(measures)}


def best(table_rows):
    """The row that agrees with most claims (the first such, in READINGS order)."""
    return max(table_rows, key=lambda row: score(row[2]))


@styled
def figure(groups, table_rows):
    """Fig. 4 (steady value against P+, every bed) under today's reading beside the best reading."""
    top = best(table_rows)
    panels = [("base", claims.Ordinate()), top[:2]]
    fig, axes = subplots(1, 2, figsize=(7.2, 3.4), sharey=False)
    grid = np.geomspace(0.3, 20, 100)
    for ax, (name, ordinate) in zip(axes, panels):
        runs = groups.get(name, [])
        for state, style_ in (("steady", "o"), ("drifting", "s"), ("locked", "x")):
            pts = [(r.p_plus, s.value) for r in runs for s in [ordinate.steady(r)] if s.state == state and s.value > 0]
            if pts:
                p, v = np.array(pts).T
                ax.loglog(p, v, style_, ms=4, mfc="none" if state != "steady" else None, label=state)
        law = claims.power_law(runs, ordinate)
        if law is not None:
            below = grid < claims.reference.FIT_BELOW_P_PLUS
            ax.loglog(grid[below], law(grid[below]), "k-", lw=1, label=f"fit: n = {law.n:.2f}")
        ax.loglog(grid, claims.reference.C_IMPLIED * grid ** 3, ":", color="0.4", lw=1, label="paper: 0.25 at 3.6, n = 3")
        ax.set_title(label(name, ordinate), fontsize=8)
        ax.set_xlabel("$P_+$")
        ax.set_ylabel(r"steady $v_{t,+}/u_{0,+}$" if ordinate.per_slip else r"steady $v_{t,+}$")
        ax.legend(fontsize=6)
    fig.tight_layout()
    return fig


def scatter_by_model(cross, ordinate=claims.Ordinate()):
    """{model: {seed: the six cases' scatter at P+ = 3.6 on that seed's study beds, in decades}} over ``cross``."""
    return {name: claims.scatter_by_bed(runs, ordinate) for name, runs in by_reading(cross).items()}


def near_the_edge(by_model):
    """(how far the base reading's scatter moves from one set of six beds to the next, the models whose scatter on
    the beds of seed 1 lies nearer the edge than that): one bed a case cannot decide those. (nan, ()) with fewer
    than two sets of beds of the base reading."""
    base = by_model.get("base", {})
    if len(base) < 2:
        return float("nan"), ()
    moves = max(base.values()) - min(base.values())
    return moves, tuple(name for name, scatter in by_model.items()
                        if name != "base" and 1 in scatter and abs(scatter[1] - claims.COLLAPSE_DECADES) < moves)


def across_cases(cross, p_plus=claims.reference.GYR_SCHMID_P_PLUS):
    """The table of each model's v_t+ case by case at P+ = 3.6 on the study beds (the cross-case claim's
    values; a window that is not steady says its state)."""
    found = {}
    for r in cross:
        if r.p_plus == p_plus and r.meta["params"]["seed"] == 1:
            found.setdefault(reading_of(r.meta["params"]), {})[r.case] = claims.Ordinate().steady(r)
    cases = sorted({c for row in found.values() for c in row})
    text = {name: {c: f"{s.value:.3g}" if s.state == "steady" else s.state for c, s in row.items()}
            for name, row in found.items()}
    base = found.get("base", {})
    for name, row in found.items():
        if name != "base" and base:
            text[f"{name} / base"] = {c: f"{s.value / base[c].value:.2f}" for c, s in row.items()
                                      if c in base and s.state == base[c].state == "steady"}
    lines = [f"v_t+ at P+ = {p_plus:g} case by case (the study beds, seed 1), and each reading's over the base's:", "",
             "| reading | " + " | ".join(f"case {c}" for c in cases) + " |", "|---" * (len(cases) + 1) + "|"]
    lines += [f"| {name} | " + " | ".join(row.get(c, "-") for c in cases) + " |" for name, row in text.items()]
    return "\n".join(lines)


def pending(declared, found, where):
    """The markdown line of the ``declared`` runs not among ``found``, counted by reading ('' if none)."""
    complete = {run.name for run in found}
    count = {}
    for r in declared:
        if r.description not in complete:
            count[reading_of(r.params)] = count.get(reading_of(r.params), 0) + 1
    return (f"\n\n{where}, not yet run or not complete: " + ", ".join(f"{name} {n}" for name, n in count.items()) + "."
            if count else "")


@dataclass(frozen=True)
class Judged:
    groups: dict          # {reading: [StoredRun]} on the quick beds
    missing: list         # the quick-bed runs declared and not complete
    cross: list           # the complete runs across the six cases
    deep: list            # the complete runs on the deep bed
    rows: list            # rows(): [(reading, ordinate, [Claim])], empty without a base run


def mean_top_reach(groups, cross):
    """The line that says how many of the base reading's runs the window from the mean top can read."""
    window = claims.Ordinate(window="mean_top")
    base, across = groups["base"], by_reading(cross).get("base", [])
    return (f"The window from the mean top reads the runs that recorded it (`{window.column}`): "
            f"{len(read_by(window, base))} of the base reading's {len(base)} quick-bed runs and "
            f"{len(read_by(window, across))} of its {len(across)} runs across the six cases; the others were made before "
            "the runs recorded that column.")


def judge_all(declared, root, cross_declared=(), deep_declared=()):
    """Every reading's claims over the complete runs under ``root`` of the three declared sets."""
    groups, missing = grouped(declared, root)
    cross, _ = stored.of_declared(cross_declared, root)
    deep, _ = stored.of_declared(deep_declared, root)
    return Judged(groups, missing, cross, deep, rows(groups, cross, deep) if "base" in groups else [])


def report(declared, root, out, cross_declared=(), deep_declared=()):
    """The readings study's blocks, and fig_readings in ``out``."""
    judged = judge_all(declared, root, cross_declared, deep_declared)
    groups, missing, cross, deep, table_rows = judged.groups, judged.missing, judged.cross, judged.deep, judged.rows
    if "base" not in groups:
        return {"readings": "No run of the base reading yet.", "verdicts": "", "measures": "", "robustness": ""}
    style.save(figure(groups, table_rows), out, "fig_readings")
    out_blocks = blocks(table_rows, missing)
    if cross:
        out_blocks["measures"] += "\n\n" + across_cases(cross)
    out_blocks["measures"] += pending(cross_declared, cross, "Across the six cases (the study beds at P+ = 3.6)")
    out_blocks["measures"] += pending(deep_declared, deep, "On the deep bed (Fig. 6)")
    out_blocks["measures"] += "\n\n" + mean_top_reach(groups, cross)
    out_blocks["verdicts"] += "\n\n" + combination_rule(groups) + "\n\n" + cross_case_rule(groups)
    robust = robust_rows(groups, cross, deep)
    out_blocks["robustness"] = "\n\n".join([robustness.variants_text(), robustness.matrix(robust),
                                             robustness.by_choice(robust), robustness.reversals(robust)])
    return out_blocks
