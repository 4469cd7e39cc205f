"""Benchmark: which floating-point operations on a bed's and a run's path depend on the CPU, and what
pinning them (engines/arithmetic.py) costs, side by side.

    /usr/bin/python3 -m bench.arithmetic [--rounds 6] [--steps 2000]

1. Every numpy or OpenBLAS operation the package computes with, on inputs of the package's range,
   in processes of three arithmetics on this machine: the package's (numpy below AVX-512, OpenBLAS's
   Haswell kernels: every x86-64-v3 CPU), numpy free to use AVX-512 (what an unpinned process does on
   an AVX-512 CPU), and a CPU without AVX2 and FMA emulated (numpy's and glibc's dispatch masked, OpenBLAS
   on its SSE3 kernels). The inputs are made by exact arithmetic, so each operation is compared alone.
   Reported per operation: by at most how many units in the last place its results differ from the
   package's (0: the same bits).
2. A run under each arithmetic: the same flow-run stretch (the quick bed of seed 1 under the P+ = 3.6
   flow, ``--steps`` steps after the ramp's first refresh), and how far its grains' velocities end from
   the package's.
3. The cost: that stretch in a fresh process, pinned and unpinned in turn, ``--rounds`` times each; the
   median wall times and their ratio. Neighbouring processes see the same machine.
Writes results/bench/arithmetic.json. Builds nothing: the quick bed comes from reference/.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

from engines import arithmetic
from store import paths, results

NO_AVX2 = dict(NPY_DISABLE_CPU_FEATURES="AVX512F AVX512CD AVX512_SKX AVX2 FMA3 AVX F16C",
               GLIBC_TUNABLES="glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-AVX512F", OPENBLAS_CORETYPE="Prescott")
ARITHMETICS = {"package (x86-64-v3)": {}, "numpy free (AVX-512 where the CPU has it)": dict(NPY_DISABLE_CPU_FEATURES=""),
               "no AVX2 and FMA (emulated)": NO_AVX2}
OPERATIONS = """
import json, numpy as np
from scipy.linalg import solve_banded
from engines import arithmetic, concentration, forces
rng = np.random.default_rng(7)                          # inputs by exact arithmetic only: the same bits everywhere
re = rng.uniform(1e-4, 30.0, 20000)                     # grain Reynolds numbers of the bed and the top layer
eps = rng.uniform(0.36, 1.0, 20000)
z = rng.uniform(0.0, 1.0e-3, 20000)
v = rng.normal(0, 0.01, (20000, 3))
n = 400
ab = np.vstack([-np.ones(n), 2.5 + rng.uniform(0, 1, n), -np.ones(n)])
ops = dict(
    exp=np.exp(-z / 3e-4), log10=np.log10(re), power=eps ** (1.0 - forces.di_felice_exponent(re)),
    sqrt=np.sqrt(re), cos=np.cos(np.pi * z / 1e-3), sum=np.array([z.sum()]),
    einsum=np.einsum("ij,ij->i", v, v), interp=np.interp(z, np.linspace(0, 1e-3, 97), np.linspace(0, 0.6, 97)),
    bincount=concentration.slice_volumes(z, 1e-4, -2e-4, 1e-4, 14),
    dot=np.array([v[:, 0] @ v[:, 1]]), solve_banded=solve_banded((1, 1), ab, rng.normal(size=n)))
print(json.dumps(dict(pinned=arithmetic.pinned(), ops={k: x.tobytes().hex() for k, x in ops.items()})))
"""
STRETCH = """
import json, time
from store import paths
from yade_scripts import flow, scene
from engines import units
from yade import O
case = units.case(5)
bed = flow.load_bed(paths.bed_folder(paths.REFERENCE, "quick", 5, 1), case)
flow.fix_bottom_row(bed, case.d)
flow.install(case, bed, bed["surface_m"]["max"], 3.6, 50, ramp_t_plus=0.0)
scene.advance(50)
start = time.perf_counter()
scene.advance({steps})
seconds = time.perf_counter() - start
print(json.dumps(dict(seconds=seconds, vx=[b.state.vel[0] / case.u_star for b in O.bodies if b.dynamic])))
"""


def in_process(code, env):
    out = subprocess.run([sys.executable, "-c", code], cwd=paths.REPO, env=paths.script_env(**env), capture_output=True,
                         text=True, check=True)
    return out.stdout.strip().splitlines()[-1]


def ulps(a_hex, b_hex):
    """The largest difference in units in the last place between two float64 arrays given as hex bytes."""
    import numpy as np
    a, b = (np.frombuffer(bytes.fromhex(h), dtype=np.int64) for h in (a_hex, b_hex))
    return int(np.max(np.abs(a - b))) if a.size else 0


def operations():
    found = {name: json.loads(in_process(OPERATIONS, env)) for name, env in ARITHMETICS.items()}
    base = found["package (x86-64-v3)"]["ops"]
    return {name: {op: ulps(base[op], bits) for op, bits in f["ops"].items()} for name, f in found.items()}


def stretch(steps, env):
    return json.loads(in_process(STRETCH.format(steps=steps), dict(env, OMP_NUM_THREADS="1")))


def cost(rounds, steps):
    times = {"pinned": [], "unpinned": []}
    for _ in range(rounds):
        for name, env in (("pinned", {}), ("unpinned", dict(NPY_DISABLE_CPU_FEATURES=""))):
            times[name].append(stretch(steps, env)["seconds"])
    med = {k: statistics.median(v) for k, v in times.items()}
    return dict(steps=steps, rounds=rounds, seconds=times, median_s=med, pinned_over_unpinned=med["pinned"] / med["unpinned"])


def divergence(steps):
    """The largest difference of the free grains' streamwise velocities (u*) after ``steps`` steps of the
    same run under each arithmetic, from the package's."""
    import numpy as np
    vx = {name: np.array(stretch(steps, env)["vx"]) for name, env in ARITHMETICS.items()}
    base = vx["package (x86-64-v3)"]
    return dict(steps=steps, largest_speed=float(np.abs(base).max()),
                max_difference={name: float(np.abs(v - base).max()) for name, v in vx.items()})


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--rounds", type=int, default=6)
    p.add_argument("--steps", type=int, default=2000)
    a = p.parse_args(argv)
    out = dict(machine=results.machine(), cpu_flags_v3=sorted(arithmetic.V3_FLAGS & arithmetic.cpu_flags()),
               operations=operations(), run=divergence(a.steps), cost=cost(a.rounds, a.steps),
               git_commit=results.git_commit())
    for name, ops in out["operations"].items():
        print(f"{name:42s} " + "  ".join(f"{op} {n}" for op, n in ops.items()))
    c = out["cost"]
    print(f"cost: {c['steps']} steps of the quick bed under flow, {c['rounds']} rounds each, alternating: "
          f"pinned {c['median_s']['pinned']:.2f} s, unpinned {c['median_s']['unpinned']:.2f} s "
          f"(median), ratio {c['pinned_over_unpinned']:.3f}")
    results.write_json(os.path.join(paths.REPO, "results", "bench", "arithmetic.json"), out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
