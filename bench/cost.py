"""Benchmark: the cost of a sphere-step at 1 and 2 OpenMP threads, and the paper study's cost.

    /usr/bin/python3 -m bench.cost [--rounds 2] [--cycles 20]

For 1 and 2 threads in turn (a fresh process each, since YADE fixes its thread count at
start; the order alternates over ``--rounds`` so that the machine's drift falls on both),
tiles the quick Case 5 bed to about 4k and 16k spheres under the P+ = 3.6 flow and times
alternating blocks of bare and coupled steps with YADE's engine timers (bench/coupling.py's
method). Reports the median microseconds per sphere-step, the coupling's share of the
coupled step, and from them the projected cost of one paper run and of the 36-run study at
1, 8, 16 and 32 threads. Writes results/bench/cost.json.

The projection is Amdahl's law with what was measured: the coupling runs in Python on one
thread whatever OMP_NUM_THREADS says, so its time per step is serial; the rest of the step
is assumed to keep the parallel efficiency measured at 2 threads (an optimistic bound beyond
2: memory bandwidth and YADE's serial collider phases make it fall). More than one thread
makes runs not bitwise reproducible.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIZES = ("4k", "16k")
THREADS = (1, 2)
PROJECT_THREADS = (1, 8, 16, 32)
PAPER_SPHERES = (60_000, 136_000, 144_000)    # the paper's domain over Table 1's cases (Case 5: 136 000)
STEPS_PER_T_PLUS = 5000                       # 1 / DT_PLUS (yade_scripts/scene.py)
PAPER_T_PLUS = 100.0                          # the paper study's run, t+
STUDY_RUNS = 41                               # 6 cases x 6 P+, and five more at P+ = 3.6


def measure(cycles):
    """In this process (its OMP_NUM_THREADS): [{threads, n, bare and coupled us/sphere-step, coupling ms/step}]."""
    from bench import coupling as bench
    from store.paths import bed_folder
    from yade import O
    bed_dir = bed_folder(os.path.join(REPO, "results"), "quick", 5, 1)
    rows = []
    for size in SIZES:
        n = bench.prepare(bed_dir, bench.TILES[size])
        ms, engine_ms = bench.alternate(("bare", "coupled"), cycles, bench.ITER_PERIOD, f"{size} x {O.numThreads} threads")
        bare, coupled, own = statistics.median(ms["bare"]), statistics.median(ms["coupled"]), statistics.median(engine_ms)
        rows.append(dict(threads=O.numThreads, n_spheres=n, bare_us=bare * 1e3 / n, coupled_us=coupled * 1e3 / n,
                         coupling_ms=own, coupling_share=own / coupled))
    return rows


def project(rows):
    """Paper-run and study core-hours and wall hours from the measured rows (the 16k bed's)."""
    big = {r["threads"]: r for r in rows if r["n_spheres"] == max(x["n_spheres"] for x in rows)}
    one, two = big[1], big[2]
    serial = one["coupling_ms"] / one["n_spheres"] * 1e3                # us/sphere-step, Python, one thread
    parallel_1 = one["coupled_us"] - serial
    efficiency = parallel_1 / (2 * (two["coupled_us"] - two["coupling_ms"] / two["n_spheres"] * 1e3))
    out = {"parallel_efficiency_at_2": efficiency, "serial_us_per_sphere_step": serial, "runs": []}
    for n in PAPER_SPHERES:
        for t in PROJECT_THREADS:
            us = serial + parallel_1 / (t * min(1.0, efficiency) if t > 1 else 1)
            wall_h = us * 1e-6 * n * STEPS_PER_T_PLUS * PAPER_T_PLUS / 3600
            out["runs"].append(dict(n_spheres=n, threads=t, us_per_sphere_step=us, wall_h=wall_h, core_h=wall_h * t,
                                    study_core_h=wall_h * t * STUDY_RUNS))
    return out


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--cycles", type=int, default=20)
    p.add_argument("--measure", action="store_true", help=argparse.SUPPRESS)    # one process's part
    a = p.parse_args(argv)
    if a.measure:
        print("ROWS " + json.dumps(measure(a.cycles)), flush=True)
        return 0
    from store import results
    commit, machine = results.git_commit(), results.machine()
    rows = []
    for k in range(a.rounds):
        for t in (THREADS if k % 2 == 0 else THREADS[::-1]):
            from store.paths import script_env
            env = script_env(OMP_NUM_THREADS=str(t))
            out = subprocess.run(["/usr/bin/python3", os.path.abspath(__file__), "--measure", "--cycles", str(a.cycles)],
                                 env=env, capture_output=True, text=True, check=True, cwd=REPO)
            rows += json.loads(next(line for line in out.stdout.splitlines() if line.startswith("ROWS "))[5:])
            print(f"round {k + 1}/{a.rounds}, {t} thread(s): done", flush=True)
    med = []
    for t in THREADS:
        for n in sorted({r["n_spheres"] for r in rows}):
            mine = [r for r in rows if r["threads"] == t and r["n_spheres"] == n]
            med.append({key: statistics.median(r[key] for r in mine) for key in mine[0]})
    out = dict(rows=rows, medians=med, projection=project(med), machine=machine, git_commit=commit,
               cycles=a.cycles, rounds=a.rounds)
    results.write_json(os.path.join(REPO, "results", "bench", "cost.json"), out)
    for r in med:
        print(f"{r['threads']} thread(s), {r['n_spheres']:.0f} spheres: bare {r['bare_us']:.3f} us/sphere-step, coupled "
              f"{r['coupled_us']:.3f}, coupling {100 * r['coupling_share']:.1f} % of the step")
    for r in out["projection"]["runs"]:
        print(f"paper run, {r['n_spheres']} spheres, {r['threads']} threads: {r['wall_h']:.1f} h wall, "
              f"{r['core_h']:.0f} core-h; 41 runs {r['study_core_h']:.0f} core-h")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
