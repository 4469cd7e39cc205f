"""Benchmark: what the fluid coupling costs on top of the bare DEM step, side by side.

On a settled bed (the quick study's Case 5 bed, tiled periodically to the size wanted:
contacts are re-detected, the state is otherwise the settled one) under the P+ = 3.6 flow,
one scene alternates blocks of the same number of steps between three variants:
(a) bare: the DEM with the fluid forces of the last refresh frozen (the bed moves as the
coupled one does, so the difference is the refreshing alone), (b) coupled: this package's
coupling refreshing every 50 steps, (c) hfe: YADE's C++ HydroForceEngine applying the same
prescribed profile every step (its drag law, lift off, our concentrations). Switching is
done between timed blocks (the PyRunner's iterPeriod, the HydroForceEngine's ``dead``),
and the block order rotates from cycle to cycle. Neighbouring blocks see the same bed and
the same machine: this virtual machine's speed drifts by tens of per cent over minutes,
which separate runs of a few seconds each cannot tell from the effect. Reported: the median
ms/step of each variant, the overheads from those medians (the paired one too: the median
over cycles of coupled/bare), and the coupling's own time from YADE's per-engine timer.
Then the same for bare and coupled at about 1k, 4k and 16k spheres. Writes
results/bench/coupling.json.

    /usr/bin/python3 -m bench.coupling [--cycles 400] [--block 50] [--no-scaling]

Builds the quick bed first if it is missing (about 3 minutes). Takes about 5 minutes.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time

from yade_scripts import flow, scene  # noqa: E402  (imports YADE)
from store import paths  # noqa: E402
from store.paths import bed_folder, run_folder  # noqa: E402
from yade import O, HydroForceEngine, utils  # noqa: E402
import numpy as np  # noqa: E402

from store import results  # noqa: E402
from engines import concentration, coupling, profile, units  # noqa: E402

CASE = units.case(5)
P_PLUS = 3.6
ITER_PERIOD = 50
FROZEN = 10 ** 9                   # an iterPeriod that never comes: the forces stay as they are
VARIANTS = ("bare", "coupled", "hfe")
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


def hydro_force_engine(hydro, bed, ours, surface):
    """YADE's HydroForceEngine with our concentrations and the full-strength Eq. 9 profile."""
    area = bed["cell_m"][0] * bed["cell_m"][1]
    hfe = HydroForceEngine(densFluid=hydro.rho_fluid, viscoDyn=hydro.mu, zRef=hydro.slice_z0, deltaZ=hydro.slice_dz,
                           nCell=hydro.n_slices, vCell=area * hydro.slice_dz, gravity=hydro.gravity, ids=ours.ids,
                           expoRZ=hydro.expo_rz, lift=False, dead=True, label="hfe")
    hfe.initialization()
    hfe.phiPart = ours.phi.tolist()
    centres = concentration.slice_centres(hydro.slice_z0, hydro.slice_dz, hydro.n_slices)
    hfe.vxFluid = [0.0] + profile.fluid_velocity(centres, surface, hydro.shear_rate, hydro.penetration).tolist()
    return hfe


def prepare(bed_dir, tiles):
    """The tiled bed under the flow, with both engines in place; returns the sphere count."""
    bed = tile(bed_dir, *tiles)
    flow.fix_bottom_row(bed, CASE.d)
    surface = bed["surface_m"]["max"]
    hydro = flow.hydro_params(CASE, bed, surface, P_PLUS, ramp_t_plus=0.0)
    O.engines = scene.engines(coupling.runner(hydro, ITER_PERIOD))
    scene.advance(1)                                    # the first refresh: the coupling and its phi
    O.engines = O.engines[:-1] + [hydro_force_engine(hydro, bed, coupling.current(), surface), O.engines[-1]]
    return sum(1 for b in O.bodies if b.mask == coupling.MASK_BED)


def engine(label):
    return next(e for e in O.engines if e.label == label)


def switch(variant):
    """Make the scene run ``variant`` from the next step on (untimed)."""
    runner, hfe = engine("hydro"), engine("hfe")
    ours = coupling.current()
    if variant == "hfe":
        for i in ours.ids:                          # our forces must not act alongside HFE's
            O.forces.setPermF(i, (0.0, 0.0, 0.0))
            O.forces.setPermT(i, (0.0, 0.0, 0.0))
    elif not hfe.dead:
        ours.refresh()                              # back from HFE: our forces of now
    runner.iterPeriod = ITER_PERIOD if variant == "coupled" else FROZEN
    hfe.dead = variant != "hfe"


def time_block(variant, steps):
    """(ms/step, the coupling's own ms/step) of ``steps`` steps of ``variant``.

    The time is the sum of YADE's per-engine timers (a steady clock read around each engine,
    in the simulation thread): O.run(n, True) returns only at the next of its 40 ms polls,
    which would put up to 40 ms of idling into every block."""
    switch(variant)
    for e in O.engines:
        e.execTime = 0
    O.run(steps, True)
    per_step = 1e-6 / steps
    return sum(e.execTime for e in O.engines) * per_step, engine("hydro").execTime * per_step


def alternate(variants, cycles, steps, label):
    """Blocks of each variant, in an order rotating each cycle; ms/step and engine ms/step lists."""
    O.timingEnabled = True
    for v in variants:                              # warm-up, untimed
        time_block(v, steps)
    ms = {v: [] for v in variants}
    engine_ms = []
    start = time.monotonic()
    for c in range(cycles):
        for v in variants[c % len(variants):] + variants[:c % len(variants)]:
            t, e = time_block(v, steps)
            ms[v].append(t)
            if v == "coupled":
                engine_ms.append(e)
        if (c + 1) % max(1, cycles // 10) == 0 or c + 1 == cycles:
            eta = (time.monotonic() - start) * (cycles - c - 1) / (c + 1)
            medians = ", ".join(f"{v} {statistics.median(ms[v]):.3f}" for v in variants)
            print(f"{label}: cycle {c + 1}/{cycles} ({100 * (c + 1) // cycles} %, ETA {eta:.0f} s), "
                  f"median ms/step so far: {medians}", flush=True)
    O.timingEnabled = False
    return ms, engine_ms


def summary(ms, engine_ms):
    med = {v: statistics.median(t) for v, t in ms.items()}
    out = {f"{v}_ms_per_step": m for v, m in med.items()}
    ratios = np.array(ms["coupled"]) / np.array(ms["bare"])
    resampled = np.median(np.random.default_rng(0).choice(ratios, (2000, len(ratios))), axis=1)
    out.update(overhead=med["coupled"] / med["bare"] - 1, overhead_paired=float(np.median(ratios)) - 1,
               overhead_paired_ci95=(np.percentile(resampled, [2.5, 97.5]) - 1).tolist(),
               coupling_engine_ms_per_step=statistics.median(engine_ms))
    out["engine_overhead"] = out["coupling_engine_ms_per_step"] / (med["coupled"] - out["coupling_engine_ms_per_step"])
    if "hfe" in med:
        out["hfe_overhead"] = med["hfe"] / med["bare"] - 1
    return out


def quick_study_time(root="results"):
    """The quick study's wall time here: its bed, and its six runs two at a time."""
    from studies import quick
    bed = results.read_json(os.path.join(bed_folder(root, "quick", 5, 1), "bed.json"))
    runs = [results.read_json(os.path.join(run_folder(root, "quick", r.description), "meta.json"))["wall_time_s"]
            for r in quick.RUNS]
    return dict(bed_s=bed["wall_time_s"], runs_s=sum(runs), runs_two_at_a_time_s=sum(runs) / 2,
                total_estimate_s=bed["wall_time_s"] + sum(runs) / 2)


def machine():
    return dict(results.machine(), yade=scene.VERSION, threads=O.numThreads)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--cycles", type=int, default=400)
    p.add_argument("--block", type=int, default=ITER_PERIOD, help="steps per timed block (a multiple of 50)")
    p.add_argument("--no-scaling", action="store_true")
    a = p.parse_args(argv)
    if a.cycles < 1 or a.block < ITER_PERIOD or a.block % ITER_PERIOD:
        sys.exit(f"--cycles must be >= 1 and --block a positive multiple of {ITER_PERIOD}")
    commit = results.git_commit()                   # the code that runs, whatever is edited meanwhile
    bed_dir = bed_folder("results", "quick", 5, 1)
    if not os.path.exists(os.path.join(bed_dir, "bed.json")):
        subprocess.check_call(["/usr/bin/python3", "-m", "studies", "beds", "quick"], env=paths.script_env())
    n = prepare(bed_dir, TILES["2k"])
    ms, engine_ms = alternate(VARIANTS, a.cycles, a.block, f"{n} spheres")
    out = dict(summary(ms, engine_ms), n_spheres=n, iter_period=ITER_PERIOD, block_steps=a.block, cycles=a.cycles,
               all_ms_per_step=ms, machine=machine(), git_commit=commit)
    if not a.no_scaling:
        out["scaling"] = {}
        for name in ("1k", "4k", "16k"):
            n = prepare(bed_dir, TILES[name])
            cycles = max(20, a.cycles * 1000 // n)
            row = summary(*alternate(("bare", "coupled"), cycles, a.block, f"scaling {n} spheres"))
            row.update(n_spheres=n, cycles=cycles, bare_us_per_sphere_step=row["bare_ms_per_step"] * 1e3 / n,
                       coupled_us_per_sphere_step=row["coupled_ms_per_step"] * 1e3 / n)
            out["scaling"][name] = row
    try:
        out["quick_study_wall_s"] = quick_study_time()
    except (OSError, KeyError):
        out["quick_study_wall_s"] = None
    results.write_json(os.path.join("results", "bench", "coupling.json"), out)
    print(f"bare {out['bare_ms_per_step']:.3f} ms/step, coupled {out['coupled_ms_per_step']:.3f} "
          f"(overhead {100 * out['overhead']:.1f} %, paired {100 * out['overhead_paired']:.1f} %, "
          f"engine timer {100 * out['engine_overhead']:.1f} %), HydroForceEngine {out['hfe_ms_per_step']:.3f} "
          f"({100 * out['hfe_overhead']:.1f} %); results/bench/coupling.json", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
