"""Today's benchmark numbers (docs/benchmarks.md), from the measurements committed in reference/bench/
(each a bench/*.py result, with its machine and commit) and from the committed runs' and beds' records."""
import glob
import os
import statistics

from store import paths, results, stored
from store.declare import Study
from store.params import SPEC
from studies import (bed_age, cessation, convergence, decided, ensemble, flux, onset, quick, readings, sensitivity,
                     shields, table1)

PAPER_SPHERES = 136_000       # the paper's domain for Case 5 (studies/paper.py's largest bed set)
STEPS_PER_T_PLUS = 1 / 2e-4   # at the collision step
PAPER_STEPS = 100.0 * STEPS_PER_T_PLUS    # a paper run: 100 t+
RUN_STEPS = 30.0 * STEPS_PER_T_PLUS       # a 30 t+ run of the convergence study
TARGETS = dict(remade_over_loaded=0.65, second_thread=1.4)   # at the largest bed: what remade contacts should reach


def measured(root, name):
    path = os.path.join(root, "bench", f"{name}.json")
    return results.read_json(path) if os.path.exists(path) else None


def cpu_of(machine):
    return f"{machine.get('cpu', '?')}, {machine.get('cores', '?')} cores"


def arithmetic(root):
    m = measured(root, "arithmetic")
    if m is None:
        return "Not measured yet: /usr/bin/python3 -m bench.arithmetic."
    ops = list(next(iter(m["operations"].values())))
    lines = [f"On {cpu_of(m['machine'])} (commit {m.get('git_commit', '?')[:10]}): units in the last place by which each "
             f"operation's results differ from the package's arithmetic (0: the same bits).", "",
             "| arithmetic | " + " | ".join(ops) + " |", "|---" * (len(ops) + 1) + "|"]
    lines += [f"| {name} | " + " | ".join(str(v[o]) for o in ops) + " |" for name, v in m["operations"].items()]
    run = m.get("run")
    if run:
        lines += ["", f"A run under each arithmetic ({run['steps']} steps of the quick bed under the P+ = 3.6 flow, the "
                      f"fastest grain at {run['largest_speed']:.2g} u*): its grains' streamwise velocities end, at most, "
                      + "; ".join(f"{d:.1g} u* from the package's ({name})" for name, d in run["max_difference"].items()
                                  if name != "package (x86-64-v3)") + "."]
    c = m["cost"]
    lines += ["", f"The cost: {c['steps']} steps of the quick bed under the P+ = 3.6 flow in fresh processes, pinned and "
                  f"unpinned in turn, {c['rounds']} of each: median {c['median_s']['pinned']:.2f} s pinned against "
                  f"{c['median_s']['unpinned']:.2f} s unpinned, a ratio of {c['pinned_over_unpinned']:.3f} ("
                  f"{'within' if c['pinned_over_unpinned'] <= 1.05 else 'beyond'} the 5 % the pinning may cost)."]
    return "\n".join(lines)


def flow_speed(root):
    """Every flow-speed measurement (reference/bench/flow_speed*.json, one a CPU), each with its lines."""
    found = [results.read_json(p) for p in sorted(glob.glob(os.path.join(root, "bench", "flow_speed*.json")))]
    if not found:
        return "Not measured yet: /usr/bin/python3 -m bench.flow_speed BED ..."
    out = []
    for m in found:
        cpu = m["beds"][0]["machine"]["cpu"]
        out += [f"On {cpu}:", "", *speed_table(m), "", *warm_up(m), speed_targets(m), "", paper_run(m), ""]
    return "\n".join(out[:-1])


def speed_table(m):
    """The ms a step of each bed, way and thread count, and their ratios."""
    lines = [f"{m['steps']} steps a block, {m['rounds']} processes of each thread count taking turns (commit "
             f"{m.get('git_commit', '?')[:10]}); ms a step, medians:", "",
             "| bed | bodies | CPU | loaded, 1 thread | remade, 1 | loaded, 2 | remade, 2 | remade over loaded (1 thread) | "
             "second thread (remade) | second thread (loaded) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for b in m["beds"]:
        med = {int(k): v for k, v in b["median_ms"].items()}
        ratio, gain = b["remade_over_loaded"], b["two_threads_gain"]
        lines.append(f"| {'/'.join(b['bed'].rstrip('/').split('/')[-3:])} | "
                     f"{b['n_bodies']} | {b['machine']['cpu']} | {med[1]['loaded']:.2f} | {med[1]['remade']:.2f} | "
                     f"{med[2]['loaded']:.2f} | {med[2]['remade']:.2f} | {ratio['1']:.2f} | x{gain['remade']:.2f} | "
                     f"x{gain['loaded']:.2f} |")
    return lines


def warm_up(m):
    """The line of the untimed first steps' cost, with an empty line after it (none if not recorded)."""
    if not all("warmup_median_ms" in b for b in m["beds"]):
        return []
    return [f"The first {m['beds'][0]['warmup_steps']} steps after a load or a remake, untimed above, cost more "
            "(ms a step, one thread, loaded / remade): " + "; ".join(
                f"{b['n_bodies']} bodies {b['warmup_median_ms']['1']['loaded']:.0f} / "
                f"{b['warmup_median_ms']['1']['remade']:.0f}" for b in m["beds"]) + ".", ""]


def speed_targets(m):
    """The targets judged at the largest bed, and the hours of a 30 t+ run of each bed."""
    largest = max(m["beds"], key=lambda b: b["n_bodies"])
    ratio, gain = largest["remade_over_loaded"]["1"], largest["two_threads_gain"]["remade"]
    hours = "; ".join(f"{b['n_bodies']} bodies {RUN_STEPS * b['median_ms']['1']['remade'] / 3.6e6:.1f} h on one thread, "
                      f"{RUN_STEPS * b['median_ms']['2']['remade'] / 3.6e6:.1f} h on two" for b in m["beds"])
    return (f"At {largest['n_bodies']} bodies, remade over loaded on one thread {ratio:.2f} (target at most "
            f"{TARGETS['remade_over_loaded']:g}: {'met' if ratio <= TARGETS['remade_over_loaded'] else 'not met'}); "
            f"the second thread x{gain:.2f} (target at least x{TARGETS['second_thread']:g}: "
            f"{'met' if gain >= TARGETS['second_thread'] else 'not met'}). A 30 t+ run ({RUN_STEPS:.0f} steps), contacts "
            f"remade: {hours}.")


def paper_run(m):
    """A paper run's hours at the largest bed's cost a sphere."""
    largest = max(m["beds"], key=lambda b: b["n_bodies"])
    per_sphere = {t: largest["median_ms"][t]["remade"] / largest["n_bodies"] for t in ("1", "2")}
    hours = {t: PAPER_SPHERES * per_sphere[t] * PAPER_STEPS / 3.6e6 for t in per_sphere}
    return (f"A paper run (136 000 spheres, 100 t+, {PAPER_STEPS:.0f} steps) at the largest bed's cost a sphere, "
            f"contacts remade: {hours['1']:.0f} h on one thread ({hours['1']:.0f} core-hours), {hours['2']:.0f} h on "
            f"two ({2 * hours['2']:.0f} core-hours); a lower bound where the contact loop grows faster than "
            f"the sphere count (memory).")


RUN_GROUPS = (("quick, ensemble, readings", quick.RUNS + ensemble.RUNS + readings.ON_QUICK_BEDS),
              ("shields", shields.RUNS), ("onset", onset.RUNS), ("cessation", cessation.RUNS),
              ("table1, readings across the cases (study beds)", table1.RUNS + readings.ACROSS),
              ("readings on the deep bed (depth32)", readings.DEEP),
              ("sensitivity (quick beds and two larger)", sensitivity.RUNS),
              ("decided: runs held to 300 t+ from t+ = 0, or to rest", decided.RUNS),
              ("flux (onset beds, 320 t+; 620 where held longer)", flux.STUDY.runs),
              ("bed age (flux beds, aged first)", bed_age.RUNS))


def runs_cost(root):
    """Wall time of the runs by study group and CPU (meta.json's wall_time_s; a bed's build not included)."""
    lines = ["| runs | CPU | runs | t+ a run | median wall time | fastest | slowest | in all |", "|---|---|---|---|---|---|---|---|"]
    for name, declared in RUN_GROUPS:
        by_cpu = {}
        for r in stored.of_declared(declared, root)[0]:
            by_cpu.setdefault(r.meta["machine"]["cpu"], []).append((r.meta["wall_time_s"], round(r.series["t_plus"][-1])))
        for cpu, found in sorted(by_cpu.items()):
            t = [w for w, _ in found]
            made = sorted({x for _, x in found})     # a run ended at rest is shorter than its table line
            lengths = "/".join(f"{x:g}" for x in made) if len(made) <= 3 else f"{made[0]:g}-{made[-1]:g}"
            lines.append(f"| {name} | {cpu} | {len(t)} | {lengths} | {statistics.median(t):.0f} s | {min(t):.0f} s | "
                         f"{max(t):.0f} s | {sum(t) / 3600:.1f} h |")
    return "\n".join(lines + ["", "Each run on one thread, most of them beside another job on the second core."])


def builds(root):
    """The largest beds' builds (bed.json: wall time, threads, CPU, method)."""
    lines = ["| bed | spheres | CPU | threads | method | at rest at t+ | wall time |", "|---|---|---|---|---|---|---|"]
    for path in sorted(glob.glob(os.path.join(root, "*", "beds", "*", "bed.json"))):
        bed = results.read_json(path)
        if bed["n_spheres"] < 6000 or bed.get("status") != "settled":
            continue
        method = f"K = {bed.get('presettle', 1):g}" + (f", step x {bed.get('settle_step', 1):g}" if bed.get("settle_step", 1) > 1
                                                        else "") + (", contacts remade" if bed.get("remake_contacts") else "")
        lines.append(f"| {os.path.relpath(os.path.dirname(path), root)} | {bed['n_spheres']} | {bed['machine']['cpu']} | "
                     f"{bed['threads']} | {method} | {bed['settle']['t_plus']:.1f} | {bed['wall_time_s'] / 60:.0f} min |")
    return "\n".join(lines)


LARGEST_BED = os.path.join("cell80", "beds", "case5_seed1", "bed.json")    # the 80 x 48 d bed's record


def bodies_of(record):
    """A bed's bodies: its spheres, its floor's and its lid's (a lattice like the floor, scene.sphere_layer)."""
    return record["n_spheres"] + 2 * record["floor_spheres"]


def compact(root):
    """The committed beds' scenes against their compact state (bench/compact_size.py), by bed set."""
    m = measured(root, "compact_size")
    if m is None:
        return "Not measured yet: /usr/bin/python3 -m bench.compact_size."
    lines = [f"On {cpu_of(m['machine'])} (commit {m.get('git_commit', '?')[:10]}), medians by bed set:", "",
             "| bed set | beds | bodies | contacts | scene | compact | bytes a body, compact | load | rebuild |",
             "|---|---|---|---|---|---|---|---|---|"]
    sets = {}
    for b in m["beds"]:
        sets.setdefault(b["bed"].split(os.sep)[0], []).append(b)
    med = lambda beds, k: statistics.median(b[k] for b in beds)   # noqa: E731
    for name, beds in sorted(sets.items()):
        lines.append(f"| {name} | {len(beds)} | {med(beds, 'bodies'):.0f} | {med(beds, 'contacts'):.0f} | "
                     f"{med(beds, 'scene_bytes') / 1e3:.0f} KB | {med(beds, 'compact_bytes') / 1e3:.0f} KB | "
                     f"{statistics.median(b['compact_bytes'] / b['bodies'] for b in beds):.0f} | "
                     f"{med(beds, 'load_s'):.2f} s | {med(beds, 'rebuild_s'):.2f} s |")
    scenes, compacts = (sum(b[k] for b in m["beds"]) for k in ("scene_bytes", "compact_bytes"))
    per_body = compacts / sum(b["bodies"] for b in m["beds"])
    largest = bodies_of(results.read_json(os.path.join(root, LARGEST_BED)))
    stored_compact = sorted(glob.glob(os.path.join(root, "*", "beds", "*", paths.BED_COMPACT)))
    kept = "; ".join(f"{os.path.relpath(os.path.dirname(p), root)} ({os.path.getsize(p) / 1e6:.1f} MB)" for p in stored_compact)
    return "\n".join(lines + ["", f"All {len(m['beds'])} committed scenes: {scenes / 1e6:.1f} MB, {compacts / 1e6:.1f} MB "
                              f"compact. At {per_body:.0f} bytes a body the 80 x 48 d bed ({largest} bodies) would "
                              f"take about {per_body * largest / 1e6:.1f} MB (scaled, not measured).", "",
                              "Beds committed compact, their scenes too large to commit and every committed run on them "
                              f"remaking its contacts: {kept or 'none yet'}."])


BUILD_RATIO_BEDS = "cell40real"   # the 6 380-sphere real-contact beds, built on more than one CPU


def build_minutes(root, cpu):
    """The median build of the BUILD_RATIO_BEDS beds on ``cpu``, minutes (None if none was built there)."""
    found = [results.read_json(p) for p in glob.glob(os.path.join(root, BUILD_RATIO_BEDS, "beds", "*", "bed.json"))]
    minutes = [b["wall_time_s"] / 60 for b in found if b["machine"]["cpu"] == cpu and b.get("threads") == 1]
    return statistics.median(minutes) if minutes else None


def largest_plan(root):
    """The 80 x 48 d bed's build and runs (studies/convergence.py LARGE) on each CPU that has not measured that
    bed: the CPU's flow step on a bed both CPUs measured, times the ratio of the largest bed's step to that bed's
    on the CPU that measured both; the bed's build, its recorded build times the two CPUs' ratio on the
    BUILD_RATIO_BEDS beds. Scaled, not measured."""
    record = results.read_json(os.path.join(root, LARGEST_BED))
    largest = bodies_of(record)
    found = [results.read_json(p) for p in sorted(glob.glob(os.path.join(root, "bench", "flow_speed*.json")))]
    measured_it = [m for m in found if any(b["n_bodies"] == largest for b in m["beds"])]
    if not measured_it:
        return "Not measured yet: /usr/bin/python3 -m bench.flow_speed on the 80 x 48 d bed."
    plans = [cpu_plan(root, m, measured_it[0], record) for m in found if m not in measured_it]
    return "\n\n".join(p for p in plans if p) or "Every CPU measured has measured the 80 x 48 d bed."


def cpu_plan(root, m, full, record):
    """The plan's paragraph for the CPU of measurement ``m`` (None without a bed in common with ``full``)."""
    largest = bodies_of(record)
    common = {b["n_bodies"] for b in m["beds"]} & {b["n_bodies"] for b in full["beds"]}
    if not common:
        return None
    n, cpu, full_cpu = max(common), m["beds"][0]["machine"]["cpu"], full["beds"][0]["machine"]["cpu"]
    ratio = {t: remade_ms(full, largest, t) / remade_ms(full, n, t) for t in ("1", "2")}
    ms = {t: remade_ms(m, n, t) * ratio[t] for t in ratio}
    own, base = build_minutes(root, cpu), build_minutes(root, record["machine"]["cpu"])
    built = record["wall_time_s"] / 60
    bed = (f"the bed on one thread, about {built * own / base:.0f} min (its {built:.0f} min on the "
           f"{record['machine']['cpu']} times {own / base:.2f}, the two CPUs' builds of the {BUILD_RATIO_BEDS} beds), "
           "its settling resumable from its checkpoints" if own and base
           else "the bed, its build not scaled (no build of the same beds on both CPUs)")
    runs = "; ".join(f"{r.description}, {r.params['duration_t_plus']:g} t+: {run_hours(r, ms['1']):.1f} h on one "
                     f"thread, {run_hours(r, ms['2']):.1f} h on two" for r in convergence.LARGE if r.bedset == "cell80")
    every = SPEC["checkpoint_t_plus"].default
    return (f"On {cpu}: a flow step of the {largest} bodies, contacts remade, about {ms['1']:.0f} ms on one thread "
            f"and {ms['2']:.0f} ms on two (its {n}-body step times the {full_cpu}'s measured {largest}/{n} ratio, "
            f"x{ratio['1']:.2f} and x{ratio['2']:.2f}). In pieces: {bed}; then each run, checkpointed every {every:g} "
            f"t+ (a stop loses at most {every * STEPS_PER_T_PLUS * ms['2'] / 6e4:.0f} min on two threads): {runs}. "
            "Scaled, not measured.")


def remade_ms(measurement, bodies, threads):
    """A flow-speed measurement's median ms a step, contacts remade, on its bed of ``bodies`` at ``threads``."""
    return next(b for b in measurement["beds"] if b["n_bodies"] == bodies)["median_ms"][threads]["remade"]


def run_hours(run, ms):
    """Hours of a declared run at ``ms`` a step."""
    return run.params["duration_t_plus"] * STEPS_PER_T_PLUS * ms / 3.6e6


REBUILDS = "rebuilds"          # reference/bench/rebuilds/<bed set>/<bed>/bed.json: a committed bed built again elsewhere
NOT_COMPARED = ("machine", "git_commit", "wall_time_s")


def rebuilds(root):
    """Each committed bed built again on another machine, against its reference record: the recorded numbers
    (surfaces, porosity profile, coordination, overlap, the settling history) that differ, if any."""
    lines = ["| bed | built on (commit) | rebuilt on (commit) | threads | recorded fields compared | differing |",
             "|---|---|---|---|---|---|"]
    for path in sorted(glob.glob(os.path.join(root, "bench", REBUILDS, "*", "*", "bed.json"))):
        bed = os.path.relpath(os.path.dirname(path), os.path.join(root, "bench", REBUILDS))
        again, first = results.read_json(path), results.read_json(os.path.join(root, bed.split(os.sep)[0], "beds",
                                                                               bed.split(os.sep)[1], "bed.json"))
        keys = sorted((set(again) | set(first)) - set(NOT_COMPARED))
        differing = [k for k in keys if again.get(k) != first.get(k)]
        lines.append(f"| {bed} | {first['machine']['cpu']} ({first['git_commit'][:7]}) | {again['machine']['cpu']} "
                     f"({again['git_commit'][:7]}) | {first['threads']}, {again['threads']} | {len(keys)} | "
                     f"{', '.join(differing) or 'none: the same bits'} |")
    return "\n".join(lines) if len(lines) > 2 else "No bed rebuilt elsewhere yet."


def report(root, out):
    return {"arithmetic": arithmetic(root), "flow_speed": flow_speed(root), "runs": runs_cost(root), "builds": builds(root),
            "rebuilds": rebuilds(root), "compact": compact(root), "largest_plan": largest_plan(root)}


STUDY = Study("benchmarks", "what the package costs, by CPU and date", report=report, doc=paths.DOCS + "/benchmarks.md")
