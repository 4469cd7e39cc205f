"""Benchmark: what the fluid coupling costs on top of the bare DEM step, side by side.

On a settled bed (the quick preset's Case 5 bed, tiled periodically to the size wanted:
contacts are re-detected, the state is otherwise the settled one) under the P+ = 3.6 flow,
in one process and for the same number of steps, it times (a) the bare DEM: the same bed
with the fluid forces of one refresh frozen (so it moves as the coupled bed does, and the
difference is the refresh alone), (b) the DEM with this package's coupling refreshing every
50 steps, (c) the DEM with YADE's C++ HydroForceEngine applying the same prescribed profile
every step (its drag law, lift off, our concentrations). Each variant starts from the same
state; the variants are interleaved, repeated, and the median ms/step kept. YADE's own
per-engine timer gives the coupling's time directly as a second, drift-free measure. Then a
scaling run (bare and coupled) at about 1k, 4k and 16k spheres. Writes
results/bench/coupling.json.

    /usr/bin/python3 bench/coupling.py [--steps 2000] [--repeats 3] [--no-scaling]

Builds the quick bed first if it is missing (about 3 minutes). Takes about 6 minutes.
"""
import argparse
import os
import platform
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))
from yade_scripts import flow, scene  # noqa: E402  (imports YADE)
from yade_scripts.presets import bed_folder  # noqa: E402
from yade import O, HydroForceEngine, utils  # noqa: E402
import numpy as np  # noqa: E402

from analysis import results  # noqa: E402
from engines import concentration, coupling, profile, units  # noqa: E402

CASE = units.case(5)
P_PLUS = 3.6
ITER_PERIOD = 50
TILES = {"1k": (3, 1), "2k": (3, 2), "4k": (5, 2), "16k": (8, 5)}


def tile(bed_dir, nx, ny):
    """Load the bed and repeat it nx by ny times in the periodic cell; returns its record."""
    bed = flow.load_bed(bed_dir, CASE)
    length, width, height = bed["cell_m"]
    originals = list(O.bodies)
    O.interactions.clear()
    for i in range(nx):
        for j in range(ny):
            if i == j == 0:
                continue
            for b in originals:
                p = b.state.pos
                c = utils.sphere((p[0] + i * length, p[1] + j * width, p[2]), b.shape.radius, fixed=not b.dynamic,
                                 material=b.material, mask=b.mask)
                c.state.vel, c.state.angVel = b.state.vel, b.state.angVel
                O.bodies.append(c)
    scene.periodic_cell(nx * length, ny * width, height)
    return dict(bed, cell_m=[nx * length, ny * width, height])


def prepare(bed_dir, tiles, variant):
    bed = tile(bed_dir, *tiles)
    flow.fix_bottom_row(bed, CASE.d)
    surface = bed["surface_m"]["max"]
    ours = variant != "hfe"            # bare freezes the forces of one of our refreshes, lift included
    hydro = flow.hydro_params(CASE, bed, surface, P_PLUS, ramp_t_plus=0.0, lift=ours,
                              drag_law="difelice" if ours else "hfe")
    if variant == "bare":
        O.engines = scene.engines(coupling.runner(hydro, 10 ** 9))      # one refresh, then frozen
    elif variant == "coupled":
        O.engines = scene.engines(coupling.runner(hydro, ITER_PERIOD))
    else:
        O.engines = scene.engines(coupling.runner(hydro, 10 ** 9))      # only to compute phi once
        O.run(1, True)
        ours = coupling.current()
        area = bed["cell_m"][0] * bed["cell_m"][1]
        hfe = HydroForceEngine(densFluid=hydro.rho_fluid, viscoDyn=hydro.mu, zRef=hydro.slice_z0, deltaZ=hydro.slice_dz,
                               nCell=hydro.n_slices, vCell=area * hydro.slice_dz, gravity=hydro.gravity, ids=ours.ids,
                               expoRZ=hydro.expo_rz, lift=False, label="hfe")
        O.engines = scene.engines(hfe)
        hfe.initialization()
        hfe.phiPart = ours.phi.tolist()
        centres = concentration.slice_centres(hydro.slice_z0, hydro.slice_dz, hydro.n_slices)
        hfe.vxFluid = [0.0] + profile.fluid_velocity(centres, surface, hydro.shear_rate, hydro.penetration).tolist()
        O.forces.reset()
        for i in ours.ids:                     # the coupling's forces must not linger
            O.forces.setPermF(i, (0.0, 0.0, 0.0))
    return sum(1 for b in O.bodies if b.mask == coupling.MASK_BED)


def time_steps(steps, warmup=100):
    O.run(warmup, True)
    O.timingEnabled = True
    for e in O.engines:
        e.execTime = 0
    start = time.perf_counter()
    O.run(steps, True)
    ms = (time.perf_counter() - start) / steps * 1e3
    engine = {e.label or type(e).__name__: e.execTime / steps / 1e6 for e in O.engines}
    O.timingEnabled = False
    return ms, engine


def measure(bed_dir, tiles, variant, steps):
    n = prepare(bed_dir, tiles, variant)
    ms, per_engine = time_steps(steps)
    return n, ms, per_engine


def quick_preset_time(root="results"):
    """The quick preset's wall time here: its bed, and its six runs two at a time."""
    bed = results.read_json(os.path.join(bed_folder(root, "quick", 5, 1), "bed.json"))
    runs = [results.read_json(os.path.join(root, "quick", "runs", d, "meta.json"))["wall_time_s"]
            for d in sorted(os.listdir(os.path.join(root, "quick", "runs")))]
    return dict(bed_s=bed["wall_time_s"], runs_s=sum(runs), runs_two_at_a_time_s=sum(runs) / 2,
                total_estimate_s=bed["wall_time_s"] + sum(runs) / 2)


def machine():
    model = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    return dict(cpu=model, cores=os.cpu_count(), python=platform.python_version(), yade=scene.VERSION,
                threads=O.numThreads)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--no-scaling", action="store_true")
    a = p.parse_args(argv)
    bed_dir = bed_folder("results", "quick", 5, 1)
    if not os.path.exists(os.path.join(bed_dir, "bed.json")):
        subprocess.check_call(["/usr/bin/python3", "-m", "yade_scripts.study", "beds", "--preset", "quick"])
    times = {v: [] for v in ("bare", "coupled", "hfe")}
    engine_ms = []
    for r in range(a.repeats):
        for variant in times:
            n, ms, per_engine = measure(bed_dir, TILES["2k"], variant, a.steps)
            times[variant].append(ms)
            if variant == "coupled":
                engine_ms.append(per_engine["hydro"])
            print(f"repeat {r + 1}/{a.repeats} {variant:8s} {n} spheres: {ms:.3f} ms/step", flush=True)
    med = {v: statistics.median(t) for v, t in times.items()}
    out = dict(bare_ms_per_step=med["bare"], coupled_ms_per_step=med["coupled"], hfe_ms_per_step=med["hfe"],
               overhead=(med["coupled"] - med["bare"]) / med["bare"], hfe_overhead=(med["hfe"] - med["bare"]) / med["bare"],
               coupling_engine_ms_per_step=statistics.median(engine_ms),
               engine_overhead=statistics.median(engine_ms) / (med["coupled"] - statistics.median(engine_ms)),
               n_spheres=n, iter_period=ITER_PERIOD,
               steps=a.steps, repeats=a.repeats, all_ms_per_step=times, machine=machine(),
               git_commit=results.git_commit())
    if not a.no_scaling:
        out["scaling"] = {}
        for name in ("1k", "4k", "16k"):
            steps = max(200, a.steps * 2000 // (400 * TILES[name][0] * TILES[name][1]))
            row = {}
            for variant in ("bare", "coupled"):
                n, ms, _ = measure(bed_dir, TILES[name], variant, steps)
                row[variant + "_us_per_sphere_step"] = ms * 1e3 / n
            row.update(n_spheres=n, steps=steps, overhead=row["coupled_us_per_sphere_step"] / row["bare_us_per_sphere_step"] - 1)
            out["scaling"][name] = row
            print(f"scaling {name}: {row}", flush=True)
    try:
        out["quick_preset_wall_s"] = quick_preset_time()
    except (OSError, KeyError):
        out["quick_preset_wall_s"] = None
    results.write_json(os.path.join("results", "bench", "coupling.json"), out)
    print(f"bare {med['bare']:.3f} ms/step, coupled {med['coupled']:.3f} (overhead {100 * out['overhead']:.1f} %), "
          f"HydroForceEngine {med['hfe']:.3f} ({100 * out['hfe_overhead']:.1f} %); results/bench/coupling.json", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
