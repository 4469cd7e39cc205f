"""Benchmark: a flow run's step with its contacts as loaded (the default) against remade in memory order
(run column remake_contacts), on one and two OpenMP threads, side by side.

    /usr/bin/python3 -m bench.flow_speed BED_FOLDER [BED_FOLDER ...] [--rounds 3] [--steps 500] [--warmup 100]

For each settled bed, processes of one and of two threads take turns (1, 2, 1, 2, ...: ``--rounds`` of
each). In each process the bed is loaded, its bottom row fixed and the P+ = 3.6 flow switched on at
full strength (Case 5, a refresh every 50 steps, as a flow run after its ramp), and the two ways
alternate: load the scene again and step ``--steps`` steps with its contacts as loaded; load it again,
remake its contacts with their state (scene.remake_contacts) and step as many. Each way first steps
``--warmup`` steps untimed: the first steps after a load or a remake cost several times more (the
collider's first sweeps), which the timed steps must not average in; that transient is recorded apart
(ms a step over the warm-up). Only the steps are timed. Reported per bed: the median ms a step of each way and thread count, remade over loaded, and two
threads over one. Writes results/bench/flow_speed.json (--out).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

from store import paths, results

ONE = """
import json, time
from engines import units
from store import results
from yade_scripts import flow, scene
from yade import O
case = units.case(5)
folder, steps, rounds, warmup = {folder!r}, {steps}, {rounds}, {warmup}
times, transient = dict(loaded=[], remade=[]), dict(loaded=[], remade=[])
for _ in range(rounds):
    for way in ("loaded", "remade"):
        bed = flow.load_bed(folder, case)
        flow.fix_bottom_row(bed, case.d)
        if way == "remade":
            scene.remake_contacts()
        flow.install(case, bed, bed["surface_m"]["max"], 3.6, 50, ramp_t_plus=0.0)
        scene.advance(1)
        start = time.perf_counter()
        scene.advance(warmup)
        transient[way].append(1e3 * (time.perf_counter() - start) / max(warmup, 1))
        start = time.perf_counter()
        scene.advance(steps)
        times[way].append(1e3 * (time.perf_counter() - start) / steps)
print(json.dumps(dict(times=times, transient=transient, threads=O.numThreads, n=len(O.bodies),
                      machine=results.machine())))
"""


def measure(folder, threads, steps, rounds, warmup):
    out = subprocess.run([sys.executable, "-c", ONE.format(folder=os.path.abspath(folder), steps=steps, rounds=rounds,
                                                           warmup=warmup)],
                         cwd=paths.REPO, env=paths.script_env(OMP_NUM_THREADS=str(threads)), capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def bed_speed(folder, rounds, steps, warmup):
    """{threads: {way: [ms a step]}} over ``rounds`` processes of each thread count, taking turns."""
    found = {t: dict(loaded=[], remade=[]) for t in (1, 2)}
    first = {t: dict(loaded=[], remade=[]) for t in (1, 2)}
    for _ in range(rounds):
        for threads in (1, 2):
            got = measure(folder, threads, steps, 1, warmup)
            for way in ("loaded", "remade"):
                found[threads][way] += got["times"][way]
                first[threads][way] += got["transient"][way]
    median = {t: {w: statistics.median(v) for w, v in ways.items()} for t, ways in found.items()}
    return dict(bed=folder, n_bodies=got["n"], ms_per_step=found, median_ms=median, warmup_steps=warmup,
                warmup_median_ms={t: {w: statistics.median(v) for w, v in ways.items()} for t, ways in first.items()},
                remade_over_loaded={t: median[t]["remade"] / median[t]["loaded"] for t in median},
                two_threads_gain={w: median[1][w] / median[2][w] for w in ("loaded", "remade")},
                machine=got["machine"])


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("beds", nargs="+")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--steps", type=int, default=500)
    p.add_argument("--warmup", type=int, default=100)
    p.add_argument("--out", default=os.path.join(paths.REPO, "results", "bench", "flow_speed.json"),
                   help="where to write (the reference keeps one file a CPU: reference/bench/flow_speed*.json)")
    a = p.parse_args(argv)
    out = dict(steps=a.steps, rounds=a.rounds, beds=[bed_speed(b, a.rounds, a.steps, a.warmup) for b in a.beds],
               git_commit=results.git_commit())
    for b in out["beds"]:
        m = b["median_ms"]
        print(f"{b['bed']} ({b['n_bodies']} bodies): loaded {m[1]['loaded']:.2f} / {m[2]['loaded']:.2f} ms a step "
              f"(1 / 2 threads), remade {m[1]['remade']:.2f} / {m[2]['remade']:.2f}; remade over loaded "
              f"{b['remade_over_loaded'][1]:.2f} (1 thread), second thread x{b['two_threads_gain']['remade']:.2f} "
              f"(remade), x{b['two_threads_gain']['loaded']:.2f} (loaded)", flush=True)
    results.write_json(a.out, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
