"""The paper against the package (docs/findings.md): its numbers, each computed from the committed runs of
the studies that measure it, by the same analysis their pages use."""
import functools

import numpy as np

from engines import units
from analysis import bed_methods, cessation, choices, claims, contacts, convergence, exponent, figures, flux, flux_choices
from analysis import held, onset, readings, reference, robustness, sensitivity, shields, thresholds
from store import paths, stored
from store.declare import Study
import studies.cessation
import studies.contacts
import studies.convergence
import studies.ensemble
import studies.flux
import studies.onset
import studies.quick
import studies.readings
import studies.sensitivity
import studies.settling
import studies.shields
import studies.sweeps
import studies.table1

VT = claims.Ordinate()
P36 = reference.GYR_SCHMID_P_PLUS
D_PLUS = units.case(5).d_plus
NEAR = (1.0 / D_PLUS, 1.6 / D_PLUS)      # P/d near the threshold: Case 5's P+ = 1 to 1.6
FLOWS = {"coupled": "coupled 1-D fluid", "exponential": "Eq. 9 at P+ = 3.6"}
SIZE_MODELS = {"C1": "1/sqrt(A)", "C2": "1/A", "C0": "none"}


def loaded(root, *declared):
    """The complete runs under ``root`` of the declared runs of some studies, each with the run that continues
    it to the cap attached where one is stored (analysis/held.py)."""
    return held.with_continuations(stored.of_declared([r for d in declared for r in d], root)[0], root)


def at(runs, p_plus=P36, case=5):
    return [r for r in runs if r.p_plus == p_plus and r.case == case]


def interval_text(values):
    mean, low, high = claims.t_interval(values)
    return f"{mean:.3g}" + (f" ({low:.3g} to {high:.3g})" if not np.isnan(low) else " (one bed)")


def span(values, spec):
    """'low to high', or one value where they agree to the shown digits."""
    low, high = format(min(values), spec), format(max(values), spec)
    return low if low == high else f"{low} to {high}"


def headline(root):
    """v_t+ at P+ = 3.6 of Case 5 on every set-up, over the paper's 0.25."""
    quick_runs = loaded(root, studies.quick.RUNS, studies.ensemble.RUNS)
    rows = ["| set-up | beds | steady v_t+ at P+ = 3.6, mean (95 % over beds) | over the paper's 0.25 |",
            "|---|---|---|---|"]
    for name, runs in (("quick cell, 10 x 6 d, 6 d deep (quick, ensemble)", quick_runs),
                       ("12 x 8 d, 8 d deep (table1)", loaded(root, studies.table1.RUNS))):
        values = [VT.steady(r).value for r in at(runs)]
        if values:
            rows.append(f"| {name} | {len(values)} | {interval_text(values)} | {np.mean(values) / reference.VT_AT_GYR_SCHMID:.2g} |")
    runs = loaded(root, studies.convergence.RUNS, studies.quick.RUNS, studies.ensemble.RUNS, studies.settling.RUNS)
    for title, sets in convergence.LADDERS:
        pts, _ = convergence.points(runs, P36, sets)
        models = convergence.fits(pts) if pts else "no runs"
        if isinstance(models, str):
            continue
        fitted = [(name, m) for (name, _), m in zip(convergence.MODELS, models) if not isinstance(m, str)]
        values = [m.at(reference.paper_area(D_PLUS))[0] for _, m in fitted]
        which = ", ".join(SIZE_MODELS[name] for name, _ in fitted)
        rows.append(f"| the paper's domain, beds {title}: {len(fitted)} of {len(models)} size models ({which}; "
                    f"{len(pts)} cell areas; convergence) | - | "
                    f"{span(values, '.3g')} | {span([v / reference.VT_AT_GYR_SCHMID for v in values], '.2g')} |")
    return "\n".join(rows)


@functools.lru_cache(maxsize=4)
def judged_readings(root):
    """The readings study's runs under ``root``, judged (the verdicts, the abstract and the matrix read them)."""
    return readings.judge_all(studies.readings.ON_QUICK_BEDS, root, studies.readings.ACROSS_DECLARED, studies.readings.DEEP)


@functools.lru_cache(maxsize=4)
def robust_of(root):
    return robust_rows(root, judged_readings(root))


@functools.lru_cache(maxsize=4)
def flux_runs(root):
    """The flux study's stored runs under ``root``, loaded once for every block that reads them."""
    return flux.loaded(studies.flux.RUNS, root, studies.flux.LONGER)[0]


@functools.lru_cache(maxsize=4)
def flux_rows(root):
    """The flux study's rows under ``root`` (the abstract, the threshold line and the Shields diagram read them)."""
    return flux.flux_rows(flux_runs(root))


def table1_judge(root, cross):
    """judge(ordinate) of table1's runs (the study beds, six cases, 60 t+), its cross-case claim over the base
    reading's runs among ``cross``."""
    runs = loaded(root, studies.table1.RUNS)
    base = readings.read_by(VT, readings.by_reading(cross).get("base", []))
    return lambda o: claims.judge(runs, o, base)


def robust_rows(root, judged):
    """[(row label, [Robust])]: table1 (v_t+ and v/u0) first, then every reading on the quick beds."""
    judge = table1_judge(root, judged.cross)
    first = [(f"table1{' + ' + o.label() if o.label() else ''} (study beds, 60 t+)", robustness.judged(judge, o))
             for o in (VT, claims.Ordinate(per_slip=True))]
    return first + readings.robust_rows(judged.groups, judged.cross, judged.deep)


def verdicts(root):
    """Every claim against every reading as a matrix of marks (readings in rows, analysis/robustness.py), the
    choices that reverse a verdict, and the lines that the readings study's page gives at length."""
    judged = judged_readings(root)
    groups, table = judged.groups, judged.rows
    robust = robust_of(root)
    lines = [robustness.matrix(robust), "", "Verdicts a choice reverses (the choices: docs/studies/readings.md):", "",
             robustness.reversals(robust)]
    ends = (scatter_line(table), bed_scatter_line(judged.cross), most_line(table)) if table else ()
    lines += [part for line in ends if line for part in ("", line)]
    complete = {run.name for run in judged.cross + judged.deep}
    to_run = len(judged.missing) + sum(r.description not in complete for r in studies.readings.ACROSS + studies.readings.DEEP)
    lines += ["", readings.combination_rule(groups)] if groups else []
    lines += ["", f"{len(studies.readings.RUNS) - to_run} of the readings study's {len(studies.readings.RUNS)} runs are "
                  f"complete ({to_run} to run); a reading's row counts only its complete runs."]
    return "\n".join(lines)


SCATTER = claims.CLAIMS.index("cross-case scatter at P+ = 3.6")


def scatter_line(table):
    """Each model's cross-case scatter at P+ = 3.6 on its own ordinate (v/u0 shares it: one P+), to the edge's precision."""
    run = [(n, cs[SCATTER]) for n, o, cs in table if not o.label() and not np.isnan(cs[SCATTER].value)]
    return (f"The cross-case scatter at P+ = {P36:g} (at most {claims.COLLAPSE_DECADES:g} decades over the six agrees; "
            f"a case with several beds counts with their mean): "
            + ", ".join(f"{n} {c.value:.3f} over {c.over} ({c.verdict})" for n, c in run) + ".")


def bed_scatter_line(cross):
    """The cross-case scatter set of beds by set of beds, for the models run on more than one, and the models whose
    scatter lies nearer the edge than the base reading's moves from one set to the next."""
    by_model = readings.scatter_by_model(cross)
    moves, near = readings.near_the_edge(by_model)
    if np.isnan(moves):
        return ""
    several = {name: scatter for name, scatter in by_model.items() if len(scatter) > 1}
    beds = "; ".join(f"{name} " + ", ".join(f"seed {seed} {v:.3f}" for seed, v in scatter.items())
                     for name, scatter in several.items())
    sides = "; ".join(f"{name} {side(scatter)}" for name, scatter in several.items() if name != "base")
    return (f"The cross-case scatter bed by bed (the study beds, a set of six a seed): {beds} decades"
            + (f" ({sides})" if sides else "") + ". The base "
            f"reading's moves by {moves:.3f} decades from one set of beds to the next, so one bed a case cannot decide "
            f"a scatter nearer the edge ({claims.COLLAPSE_DECADES:g}) than that: "
            + (", ".join(near) + " (declared on the beds of seeds 2 and 3 too)" if near else "no model's is") + ".")


def side(scatter):
    """Where a model's scatter lies against the edge, set of beds by set of beds."""
    past = sum(v > claims.COLLAPSE_DECADES for v in scatter.values())
    return ("past the edge on every set" if past == len(scatter) else "inside it on every set" if not past
            else f"past it on {past} of {len(scatter)} sets")


def most_line(table):
    """The most claims one reading reproduces at once, and which readings reach it."""
    top = max(readings.score(cs) for _, _, cs in table)
    names = [readings.label(n, o) for n, o, cs in table if readings.score(cs) == top]
    return (f"The most claims one reading reproduces at once: {top} of {len(claims.CLAIMS)} ({', '.join(names)}); "
            + ("every reading leaves at least one claim unreproduced." if top < len(claims.CLAIMS) else
               "those readings reproduce them all."))


def fig4(root):
    """table1's fit of v_t+ = C P+^n over all cases, and Case 5's local slopes on the quick beds."""
    law = claims.power_law(loaded(root, studies.table1.RUNS), VT)
    lines = []
    if law is not None:
        lines.append(f"table1, all cases, the steady resolved runs below P+ = 10: n = {law.n:.2f} "
                     f"(95 %: {law.n_interval[0]:.2f} to {law.n_interval[1]:.2f}, {law.points} runs"
                     + (f", {law.drifting} drifting left out" if law.drifting else "") +
                     f"); the paper's 3 {'lies inside' if law.n_interval[0] <= 3 <= law.n_interval[1] else 'lies outside'}.")
        lines += ["", exponent_table(root)]
    means = {}
    for r in loaded(root, studies.quick.RUNS, studies.ensemble.RUNS):
        s = VT.steady(r)
        if s.state == "steady":
            means.setdefault(r.p_plus, []).append(s.value)
    p = sorted(means)
    lines += ["", "| Case 5 on the quick beds: P+ from | to | beds | local slope d ln v_t+ / d ln P+ |", "|---|---|---|---|"]
    for a, b in zip(p, p[1:]):
        slope = np.log(np.mean(means[b]) / np.mean(means[a])) / np.log(b / a)
        lines.append(f"| {a:g} | {b:g} | {min(len(means[a]), len(means[b]))} | {slope:.2f} |")
    return "\n".join(lines)


def exponent_table(root):
    """n of table1 (v_t+ and v/u0) and of the quick beds, with its intervals three ways (analysis/exponent.py)."""
    sets = (("table1, v_t+", loaded(root, studies.table1.RUNS), VT),
            ("table1, v/u0", loaded(root, studies.table1.RUNS), claims.Ordinate(per_slip=True)),
            ("quick and ensemble, v_t+", loaded(root, studies.quick.RUNS, studies.ensemble.RUNS), VT))
    found = [(label, exponent.exponent(runs, o)) for label, runs, o in sets]
    return "\n".join([exponent.HEADER] + [exponent.markdown(e, label) for label, e in found if e is not None])


def stop_heights(root):
    """Fig. 6 where it can be tested: Case 5 at P+ = 3.6, the base reading, on every committed bed deeper than the
    paper's 28 wall units (the convergence study's deeper beds), each bed by the readings' criterion."""
    runs = [r for r in at(loaded(root, studies.convergence.RUNS)) if r.bed_depth_plus >= reference.VANISH_HEIGHT_PLUS]
    if not runs:
        return "No committed bed is deeper than the paper's 28 wall units: Fig. 6 is not testable on the runs."
    rows = ["| bed | bed depth H+ | grains nearly stop below y+ + H+ = | that is, below the top by | "
            "against the paper's 28 |", "|---|---|---|---|---|"]
    below = []
    for r in sorted(runs, key=lambda r: r.bed_depth_plus):
        claim, height = claims.stop_height([r]), claims.height_of_rest(r)
        below.append(r.bed_depth_plus - height)
        rows.append(f"| {r.meta['preset']['name']}, seed {r.meta['params']['seed']} | {r.bed_depth_plus:.1f} | "
                    f"{height:.1f} | {below[-1]:.1f} | {claim.verdict} |")
    return "\n".join(rows + ["", f"Measured from the top, the grains stop {span(below, '.0f')} wall units down on "
                                  f"{'every bed' if len(below) > 1 else 'the one bed'}; at that depth, the paper's "
                                  f"28 wall units above the floor would be a bed "
                                  f"{reference.VANISH_HEIGHT_PLUS + np.mean(below):.0f} wall units deep."]
                     + deep_readings(root))


def deep_readings(root):
    """The height of rest of every model the readings study has run on its deep bed, the base reading first, and
    where its Fig. 5 slope changes there (the claim judges that on the quick beds)."""
    deep = readings.by_reading(stored.of_declared(studies.readings.DEEP, root)[0])
    found = [(name, deep[name][0]) for name in studies.readings.DEEP_MODELS if name in deep]
    if not found:
        return []
    parts = []
    for name, r in found:
        height = claims.height_of_rest(r)
        parts.append(f"{name} {height:.1f} ({r.bed_depth_plus - height:.1f} below the top; Fig. 5's slope change at "
                     f"{100 * claims.break_fraction(r):.0f} % of the depth)")
    slice_plus = np.median(np.diff(np.sort(found[0][1].profiles["y_plus"])))
    edge = reference.VANISH_HEIGHT_PLUS / claims.READ_OFF
    return ["", f"On the readings' deep bed ({studies.readings.DEEP_BEDSET}, seed 1, P+ = {P36:g}), by model: "
            + ", ".join(parts) + f"; {len(found)} of {len(studies.readings.DEEP_MODELS)} models run there. A height of rest "
            f"comes in the profile's slices of {slice_plus:.2f} wall units, and the criterion's edge, "
            f"{reference.VANISH_HEIGHT_PLUS:g} / {claims.READ_OFF:g}, is {edge:.2f}: one slice can turn the verdict."]


def budget(root):
    """What the set-up moves v_t+ at P+ = 3.6 by: each factor from its own study."""
    rows = ["| set-up choice | study | factor on v_t+ at P+ = 3.6 |", "|---|---|---|"]
    runs = loaded(root, studies.convergence.RUNS, studies.quick.RUNS, studies.ensemble.RUNS, studies.settling.RUNS)
    soft = convergence.LADDERS[1][1]
    pts, _ = convergence.points(runs, P36, soft)
    models = convergence.fits(pts) if len(pts) > 1 else "no fit"
    if not isinstance(models, str):
        base = next(v for a, v, _, _ in pts if a == min(x[0] for x in pts))
        values = [m.at(reference.paper_area(D_PLUS))[0] / base for m in models if not isinstance(m, str)]
        rows.append(f"| the cell, from the quick cell to the paper's domain (soft-built ladder, {len(values)} size models) | "
                    f"convergence | {min(values):.2f} to {max(values):.2f} |")
    depth = convergence.preset_points(runs, P36, convergence.DEPTH_PRESETS)
    if len(depth) > 1:
        shallow, deep = min(depth, key=lambda x: x[1]), max(depth, key=lambda x: x[1])
        rows.append(f"| the bed's depth, {shallow[1]:.0f} to {deep[1]:.0f} wall units (20 x 12 d) | convergence | "
                    f"{deep[2] / shallow[2]:.2f} |")
    found, _ = sensitivity.rows(studies.contacts.RUNS, root, contacts.BASES)
    ratios = [r["ratio"] for r in found if r["p_plus"] == P36]
    if ratios:
        rows.append(f"| the contacts: modulus x10-1000, friction, restitution, twisting | contacts | "
                    f"{min(ratios):.2f} to {max(ratios):.2f} |")
    varied, _ = sensitivity.rows(studies.sensitivity.RUNS, root)
    numerical = [r for r in varied if r["p_plus"] == P36 and r["variant"] != "meantop"]
    if numerical:
        rows.append(f"| the numerical parameters, one at a time ({', '.join(r['variant'] for r in numerical)}; the "
                    f"quick bed of seed 1) | sensitivity | {min(r['ratio'] for r in numerical):.2f} to "
                    f"{max(r['ratio'] for r in numerical):.2f} |")
    found, _ = bed_methods.rows(studies.settling.RUNS, root)
    summary = {m: v for (m, p), v in bed_methods.summary(found).items() if p == P36}
    if summary:
        rows.append("| how the bed settled (mean ratio over three seeds) | settling | " +
                    ", ".join(f"{m} {mean:.2f}" for m, (mean, _, _) in sorted(summary.items())) + " |")
    side = convergence.methods_at(runs, convergence.area("cell40"), P36)
    if len(side) > 1:
        (_, n_real, v, s), (_, n_soft, v_soft, s_soft) = side
        rows.append(f"| how the bed settled at 960 d^2: real contacts throughout ({n_real} "
                    f"bed{'s' if n_real > 1 else ''}) against pre-settled soft ({n_soft}) | convergence | {convergence.ratio_text(v, s, v_soft, s_soft)} |")
    long_runs = [r for r in loaded(root, studies.sweeps.RUNS) if r.p_plus == P36 and r.meta["params"].get("sweep_amplitude", 0) == 0]
    short = [r for r in loaded(root, studies.quick.RUNS) if r.p_plus == P36 and r.meta["params"]["seed"] == 1]
    if long_runs and short:
        rows.append(f"| the run's length, 200 t+ against 30 t+ (bed of seed 1) | sweeps, quick | "
                    f"{figures.steady_of(long_runs[0]).value / figures.steady_of(short[0]).value:.2f} |")
    claim = ["", sensitivity.factor_of_two(varied, " (P+ = 1.4, 3.6 and 7.1, docs/studies/sensitivity.md)")]
    return "\n".join(rows + (claim if varied else []))


def steadiness(root):
    """How many runs near the threshold still drift across their window, by the 10 % rule and by the trend test
    (analysis/choices.py), each read from its run held to 300 t+ where one is committed."""
    runs = loaded(root, studies.quick.RUNS, studies.ensemble.RUNS, studies.table1.RUNS)
    near = [r for r in runs if NEAR[0] <= r.p_plus / r.meta["case"]["d_plus"] <= NEAR[1]]
    held_longer = sum(r.continued is not None for r in near)

    def count(ordinate):
        states = [ordinate.steady(r).state for r in near]
        return {s: states.count(s) for s in ("steady", "drifting", "locked")}
    rule, test = count(VT), count(claims.Ordinate(chosen=choices.Choices(rule="test")))
    return (f"Of the {len(near)} committed Eq. 9 runs of quick, ensemble and table1 with P/d between {NEAR[0]:.2f} and "
            f"{NEAR[1]:.2f} (P+ = 1 to 1.6 for Case 5; {held_longer} of them read held longer, to 300 t+ or to rest), by the 10 % rule "
            f"{rule['steady']} are steady, {rule['drifting']} still drift across their averaging window and "
            f"{rule['locked']} are locked: a drifting value enters no fit and no claim. By the trend test, "
            f"{test['steady']} are steady, {test['locked']} locked and {test['drifting']} drifting or undecided "
            "(a quick bed's 30 t+ run is too short for it).")


def threshold_table(root):
    """theta_c by size, flow and criterion (the Shields study's v_t+ crossing for each flow; the onset and
    cessation studies' grains crossed for the coupled flow, and their hysteresis) against the laminar band."""
    crossing = {key: th["crossing"] for key, th in shields.thresholds(shields.rows(studies.shields.RUNS, root)[0]).items()}
    beds = onset.rows(studies.onset.RUNS, root)[0]
    started, counts = onset.intervals(beds), onset.by_theta(beds)
    stairs = cessation.rows(studies.cessation.RUNS, root)[0]
    stopped = cessation.intervals(stairs)
    rows = ["| d, mm | D* | flow | v_t+ crossing 0.01 (30 t+, one bed a theta) | laminar experiments, crossing | "
            "onset: 3 grains crossed within T_obs (beds a theta) | laminar experiments, onset | cessation (beds) | "
            "hysteresis |", "|---|---|---|---|---|---|---|---|---|"]
    for d, flow in sorted(set(crossing) | {(d, "coupled") for d in set(started) | set(stopped)}):
        if (d, flow) in crossing:
            est, low, high = crossing[(d, flow)]
            cells = [f"{'-' if est is None else f'{est:.3g}'} ({shields.interval_text(low, high)})",
                     shields.laminar_text(low, high)]
        else:
            cells = ["not run", "-"]
        if flow != "coupled":
            cells += ["-"] * 4
        else:
            on, stop = started.get(d), stopped.get(d)
            beds_a_theta = "/".join(map(str, sorted({len(b) for _, b in counts.get(d, [])})))
            cells += [f"{shields.interval_text(*on)} ({beds_a_theta})", shields.laminar_text(*on)] if on else ["not run", "-"]
            cells += [f"{shields.interval_text(*stop)} ({sum(r['d_mm'] == d for r in stairs)})",
                      thresholds.hysteresis(on or (None, None), stop)] if stop else ["not run", "-"]
        rows.append(f"| {d:g} | {float(reference.d_star(1e-3 * d)):.2f} | {FLOWS.get(flow, flow)} | " + " | ".join(cells) + " |")
    watched = onset.rows(studies.onset.WATCHED, root)[0]
    return "\n".join(rows + ["", between_sizes(started)] + (["", onset.watch_summary(watched, beds)] if watched else []))


def between_sizes(started):
    """Each size's onset interval against the next size's (thresholds.compared): whether the criterion
    resolves a difference between neighbouring sizes, and which way theta_c goes with d."""
    closed = sorted((d, i) for d, i in started.items() if None not in i)
    if len(closed) < 2:
        return "Fewer than two sizes with a closed onset interval yet."
    pairs = [(d1, d2, thresholds.compared(i1, i2)) for (d1, i1), (d2, i2) in zip(closed, closed[1:])]
    words = {"overlapping": "overlap", "below": "lie apart, the smaller size's lower",
             "above": "lie apart, the smaller size's higher"}
    text = "; ".join(f"those of {d1:g} and {d2:g} mm {words[how]}" for d1, d2, how in pairs)
    resolved = any(how != "overlapping" for _, _, how in pairs)
    widest = max(high for _, (_, high) in closed) / min(low for _, (low, _) in closed)
    verdict = ("the grains counted on these beds do not resolve a difference between the sizes (thresholds that "
               f"differ by up to x{widest:.2g} would not show on these thetas)." if not resolved else
               "the criterion resolves a difference between the sizes where the intervals lie apart.")
    return f"The onset intervals, size against the next size up: {text}: {verdict}"


def abstract(root):
    """The findings in a few sentences, each number from the blocks below it."""
    runs = loaded(root, studies.table1.RUNS)
    values = [VT.steady(r).value for r in at(runs)]
    mean, low, high = claims.t_interval(values)
    e = exponent.exponent(runs)
    rows = robust_of(root)
    marks = [r.mark for _, robust in rows for r in robust]
    fragile = marks.count(robustness.FRAGILE_MARK)
    switch = [robust[claims.CLAIMS.index("trend switch in 1.4 < P+ < 3.6")].verdict for _, robust in rows]
    flux_runs = len(flux_rows(root))
    return " ".join([
        f"At P+ = {P36:g}, Gyr and Schmid's slip, the package's Case 5 top layer moves at v_t+ = {mean:.2g} "
        f"({low:.2g} to {high:.2g} over {len(values)} beds of the 12 x 8 d cell), {mean / reference.VT_AT_GYR_SCHMID:.1f} "
        "times the paper's 0.25; the parts of the set-up the paper leaves open move it little (sections 1 and 2).",
        f"Fig. 4's exponent over the six cases is n = {e.n:.2f} ({e.by_cases[0]:.2f} to {e.by_cases[1]:.2f} over cases "
        f"and beds), but {e.well_resolved:.2f} over the {e.well_points} runs with {exponent.WELL_RESOLVED:g} <= P+ < 10: "
        "a slope near the paper's 3 comes from the few slow runs near the threshold (section 4).",
        f"Of the {len(marks)} verdicts of the claims against the readings, {fragile} are fragile (one analysis choice "
        f"reverses them) and {marks.count(robustness.UNDECIDED_MARK)} undecided. Fig. 3's trend switch, judged on "
        f"the beds whose runs at P+ = 1.4 and 3.6 are both decided, agrees on {switch.count(claims.AGREES)} of "
        f"{len(rows)} rows, differs on {switch.count(claims.DIFFERS)} and is undecided on "
        f"{switch.count(claims.UNDECIDED)} (section 3).",
        f"The flux study, which locates the Shields threshold as the laminar experiments do, has {flux_runs} of its "
        f"{len(studies.flux.RUNS)} runs with a flux committed; the comparison with laminar experiments rests on one stated value, "
        f"Ouriemi et al. (2007), theta_c = {reference.LAMINAR_THRESHOLDS[0][3]:g} +- "
        f"{reference.LAMINAR_THRESHOLDS[0][4]:g} (section 6)."])


def flux_threshold(root):
    found = flux_rows(root)
    if not found:
        return "No flux run committed yet."
    readings = flux_choices.fitted_readings(flux_runs(root))
    return (flux.summary(found) + " Under the other readings of the same runs (docs/studies/flux.md): "
            + flux_choices.robustness(readings) + " Lobkovsky et al.'s offset of the bed height by half a grain "
            "changes nothing here: the coupled flow sets its stress at the lid, the same at every height. "
            + flux.similarity_text(flux.twin_row(studies.flux.TWIN, root, studies.flux.LONGER), found))


def figures_shown(root):
    """The figures docs/findings.md and the README show: Fig. 4 of table1 with each run's state, the verdicts
    matrix, and the Shields diagram."""
    runs = sorted(loaded(root, studies.table1.RUNS), key=lambda r: (r.case, r.p_plus, r.meta["params"]["seed"]))
    return {"fig4_states": figures.fig4(runs), "verdicts": robustness.figure(robust_of(root)),
            "shields": shields.figure(shields.rows(studies.shields.RUNS, root)[0],
                                      flux.for_diagram(flux_rows(root)))}


def report(root, out):
    return {name: make(root) for name, make in (("abstract", abstract), ("headline", headline), ("verdicts", verdicts),
                                                ("fig4", fig4), ("budget", budget), ("steadiness", steadiness),
                                                ("stop_heights", stop_heights), ("thresholds", threshold_table),
                                                ("flux_threshold", flux_threshold))}


STUDY = Study("findings", "the paper's claims against the package's, every number from the committed runs",
              report=report, doc=paths.DOCS + "/findings.md", figures=figures_shown)
