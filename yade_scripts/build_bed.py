"""Build and settle the sphere bed of one case and seed (paper's Problem set-up section).

A periodic cell (x streamwise, y spanwise) with a floor of fixed spheres (the paper's
bottom wall; a utils.wall in a periodic cell is far too slow) and a lid of fixed spheres
at the paper's domain height. Spheres are spread through the cell with a seeded random
cloud and small random velocities and fall to rest with no fluid flow. The medium is
quiescent fluid by default (the coupling on with zero flow: drag and buoyancy, no shear),
which damps the bed in a few t+; ``--medium vacuum`` settles without fluid, with
numerical damping, as a cross-check. Settled means engines/rest.py's criterion, the same
at every bed size (recorded in bed.json with the history of its checks).

Settling saves its state every ``--checkpoint-t-plus`` into DIR/settling/ (saved, then
reloaded, as flow runs do): a build killed, or stopped by ``--max-t-plus`` with status
"not settled" in bed.json, goes on from there when called again on the same folder
(with a larger ``--max-t-plus``), and a build that settled is not built again.

A bed of other contacts than the default (``--young-factor``, ``--friction``,
``--restitution``, ``--law``, ``--twist``; engines/contacts.py) is either settled from its own cloud, or, with
``--from BASE``, derived from the settled default bed BASE of the same bed set, case, seed and
u* (built first, in this process, if missing; waited for if another process builds it): the
same grains given the new friction, restitution and law (every contact remade by the new
functors), stiffened in place in stages to the new modulus (yade_scripts/settling.py), and
settled to rest again. A derived bed isolates the contacts from the bed-to-bed spread.

Feeds every flow run (yade_scripts/flow_run.py). Run headless:
    /usr/bin/python3 -m yade_scripts.build_bed --case 5 --preset quick --seed 1 --out DIR   (from the repository)
(or ``yade -n -x yade_scripts/build_bed.py ...``). Writes DIR/bed.yade.gz and DIR/bed.json.
``--threads N`` settles with N OpenMP threads: faster, and the saved bed is what every run
loads, but the bed itself is then not reproducible bit for bit from its seed.
"""
import argparse
import math
import os
import shutil
import sys


def _threads(argv):
    """--threads N, read before YADE starts (its OpenMP thread count is fixed at import)."""
    for k, a in enumerate(argv):
        if a.startswith("--threads"):
            return a.split("=", 1)[1] if "=" in a else (argv[k + 1] if k + 1 < len(argv) else "1")
    return None


if _threads(sys.argv[1:]):
    os.environ["OMP_NUM_THREADS"] = _threads(sys.argv[1:])
from store import params, paths  # noqa: E402
from store.setups import BEDSETS, bedset  # noqa: E402
from yade_scripts import preemption, scene, settling  # noqa: E402  (imports YADE)
from yade import O, pack, utils, Vector3  # noqa: E402
import numpy as np  # noqa: E402

from engines import concentration, coupling, measures, packing, rest, units  # noqa: E402
from engines.contacts import Contacts  # noqa: E402
from store import results  # noqa: E402

CLOUDS = ("rsa", "makecloud")   # engines/packing.py (O(N)), or YADE's SpherePack.makeCloud (O(N^2): the earliest committed beds)
CLOUD_FRACTION = 0.3      # solid fraction of the initial cloud (the earliest committed beds: 0.2 with makeCloud)
BED_FRACTION = 0.58       # packing assumed to size the sphere count for the target depth
FLOOR_JITTER = 0.25       # floor spheres moved up or down by up to this many d
START_SPEED = 0.1         # rms of the initial random velocities, in u*
SLICE_D = 0.5             # concentration slice thickness, in d
SETTLED, NOT_SETTLED = "settled", "not settled"
MAX_T_PLUS = 200.0        # default settling limit, in t+ of the case's own friction velocity


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", type=int, required=True, help="Table 1 case, 1-6")
    p.add_argument("--preset", default="quick", help=f"the bed set: one of {', '.join(BEDSETS)}")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--convention", default="u_star", help=f"one of {', '.join(units.CONVENTIONS)}")
    p.add_argument("--u-star", type=float, default=0.0, help=f"{params.SPEC['u_star'].meaning}")
    p.add_argument("--d-mm", type=float, default=0.0, help=f"{params.SPEC['d_mm'].meaning}")
    p.add_argument("--nu-mm2-s", type=float, default=0.0, help=f"{params.SPEC['nu_mm2_s'].meaning}")
    for name in params.CONTACT_FIELDS:
        p.add_argument("--" + name.replace("_", "-"), type=type(params.SPEC[name].default), default=params.SPEC[name].default,
                       help=params.SPEC[name].meaning)
    p.add_argument("--from", dest="from_", metavar="BASE", default=None,
                   help="derive the bed from the settled default-contact bed in BASE (built first if missing)")
    p.add_argument("--medium", choices=("fluid", "vacuum"), default="fluid")
    p.add_argument("--vacuum-damping", type=float, default=0.6, help="numerical damping in vacuum")
    p.add_argument("--presettle", type=int, default=None,
                   help="settle first with grains K^2 times softer and a K times longer step, until at rest, then "
                        "stiffen them in stages and settle until at rest again (1: off; default: the bed set's method's)")
    p.add_argument("--settle-step", type=float, default=None,
                   help="settle on a step at least this many times the runs' (1-4; default: the bed set's method's); the saved bed "
                        "has the runs' step")
    p.add_argument("--remake-contacts", action=argparse.BooleanOptionalAction, default=None,
                   help="after each settling checkpoint's reload, remake every contact in the collider's order with its "
                        "state (the same physics; the contact loop up to 1.6 times faster, bench/reload.py; Hertz law "
                        "only; default: the bed set's method's)")
    p.add_argument("--keep-fluid-forces", action=argparse.BooleanOptionalAction, default=None,
                   help="save the fluid forces with each settling checkpoint and set them again after its reload (YADE "
                        "does not save them: otherwise the grains feel no fluid until the next refresh; default: the bed "
                        "set's method's)")
    p.add_argument("--damping", type=float, default=0.0,
                   help="numerical damping in fluid until first at rest, then off until at rest again (0-0.9)")
    p.add_argument("--cloud", choices=CLOUDS, default=CLOUDS[0], help="how the initial cloud is drawn")
    p.add_argument("--cloud-fraction", type=float, default=CLOUD_FRACTION,
                   help=f"solid fraction of the initial cloud, 0.05-{packing.MAX_FRACTION} (denser: a shorter fall)")
    c = rest.Criterion()
    p.add_argument("--rest-mean", type=float, default=c.mean_speed, help="at rest: mean speed below this, u*")
    p.add_argument("--rest-quantile-speed", type=float, default=c.quantile_speed,
                   help=f"at rest: {100 * c.quantile:g}th percentile of the speeds below this, u*")
    p.add_argument("--rest-surface", type=float, default=c.surface_d, help="at rest: surface moved less than this, d")
    p.add_argument("--rest-porosity", type=float, default=c.porosity, help="at rest: slice concentrations changed less")
    p.add_argument("--max-t-plus", type=float, default=None,
                   help=f"stop after this settling time: 'not settled' (default {MAX_T_PLUS:g} t+ of the case's own u*: "
                        f"a larger u* makes the same fall last more t+)")
    p.add_argument("--extra-t-plus", type=float, default=0.0,
                   help="settle this much longer once at rest (to measure what longer settling changes)")
    p.add_argument("--checkpoint-t-plus", type=float, default=5.0, help="settling checkpoint interval, t+")
    p.add_argument("--threads", type=int, default=1, help="OpenMP threads (more than 1: the bed is not bitwise reproducible)")
    p.add_argument("--out", required=True, help="folder for bed.yade.gz and bed.json")
    a = p.parse_args(argv)
    if a.preset not in BEDSETS:
        p.exit(2, f"error: preset: {a.preset!r} not allowed ({', '.join(BEDSETS)})\n")
    for name in ("presettle", "settle_step", "remake_contacts", "keep_fluid_forces"):      # not given: the bed set's method's
        if getattr(a, name) is None:
            setattr(a, name, getattr(bedset(a.preset).method, name))
    for name in ("u_star", "d_mm", "nu_mm2_s") + params.CONTACT_FIELDS:
        if not params.SPEC[name].ok(getattr(a, name)):
            p.exit(2, f"error: {name.replace('_', '-')}: {getattr(a, name)} not allowed ({params.SPEC[name].allowed})\n")
    try:
        a.contacts = Contacts.of(vars(a))
    except ValueError as e:
        p.exit(2, f"error: {e}\n")
    if a.remake_contacts and a.contacts.law != "hertz":
        p.exit(2, "error: remake-contacts: only with law hertz (the linear law's contact history cannot be set "
                  "from Python); pass --no-remake-contacts\n")
    if a.from_ is not None and a.contacts == Contacts():
        p.exit(2, "error: from: a bed derived from another needs other contacts (--young-factor, --friction, "
                  "--restitution, --law or --twist)\n")
    a.case_ = units.case(a.case, a.convention, a.u_star or None, params.diameter(a.d_mm),
                         params.viscosity(a.nu_mm2_s)) if 1 <= a.case <= 6 else None
    if a.max_t_plus is None and a.case_ is not None:
        a.max_t_plus = MAX_T_PLUS * units.case(a.case, a.convention).time / a.case_.time
    for name, ok, allowed in (("case", a.case_ is not None, "1 to 6"), ("cloud-fraction", 0.05 <= a.cloud_fraction <= packing.MAX_FRACTION,
                               f"0.05 to {packing.MAX_FRACTION}"),
                              ("max-t-plus", a.max_t_plus > 0, "> 0"), ("threads", a.threads >= 1, ">= 1"),
                              ("extra-t-plus", a.extra_t_plus >= 0, ">= 0"), ("damping", 0 <= a.damping <= 0.9, "0 to 0.9"),
                              ("presettle", 1 <= a.presettle <= 20, "1 to 20"),
                              ("settle-step", 1 <= a.settle_step <= 4, "1 to 4"),
                              ("checkpoint-t-plus", a.checkpoint_t_plus >= c.check_t_plus, f">= {c.check_t_plus:g}")):
        if not ok:
            p.exit(2, f"error: {name}: {getattr(a, name.replace('-', '_'))} not allowed ({allowed})\n")
    a.criterion = rest.Criterion(mean_speed=a.rest_mean, quantile_speed=a.rest_quantile_speed, surface_d=a.rest_surface,
                                 porosity=a.rest_porosity)
    return a


def build(args):
    case, pre = args.case_, bedset(args.preset)
    d = case.d
    length, width, depth = pre.domain.metres(case)
    lid_z = pre.domain.lid_plus * case.length + 0.5 * d
    rng = np.random.default_rng(args.seed)
    O.reset()
    contacts = scene.contact_setup(case, args.contacts)
    scene.periodic_cell(length, width, lid_z + d)
    floor = scene.sphere_layer(0.5 * d, d, length, width, coupling.MASK_FLOOR, rng, FLOOR_JITTER)
    scene.sphere_layer(lid_z, d, length, width, coupling.MASK_LID)
    bottom = d                                   # top plane of the floor: the paper's wall
    n = int(round(BED_FRACTION * length * width * depth / (np.pi * d ** 3 / 6)))
    top = min(lid_z - d, bottom + 0.5 * d + BED_FRACTION * depth / args.cloud_fraction)
    if args.cloud == "rsa":
        try:
            cloud = [(c, 0.5 * d) for c in packing.random_cloud(n, length, width, bottom + 0.5 * d, top, d, rng)]
        except ValueError as e:
            raise SystemExit(f"error: {e}") from None
    else:
        cloud = pack.SpherePack()
        if cloud.makeCloud((0, 0, bottom + 0.5 * d), (length, width, top), rMean=0.5 * d, rRelFuzz=0, num=n,
                           periodic=True, seed=args.seed) != n:
            raise SystemExit(f"depth: {n} spheres do not fit a cloud below the lid; lower the domain's depth")
    for centre, r in cloud:
        vel = rng.normal(0.0, START_SPEED * case.u_star, 3)
        b = utils.sphere(centre, r, material="grain", mask=coupling.MASK_BED)
        b.state.vel = Vector3(*vel)
        O.bodies.append(b)
    n_slices = int(np.ceil((lid_z + d) / (SLICE_D * d))) + 2
    meta = dict(contacts, n_spheres=n, floor_spheres=len(floor), bottom_m=bottom, lid_z_m=lid_z,
                cell_m=[length, width, lid_z + d], slice_dz_m=SLICE_D * d, n_slices=n_slices)
    settling_engines(case, args, meta, args.presettle)
    return case, pre, meta


def settling_engines(case, args, meta, soft):
    """The settling engines (the quiescent fluid, unless in vacuum) and the settling tags; with
    ``soft`` > 1 the grains start soft^2 times softer on a soft times longer step."""
    hydro = coupling.HydroParams(surface=0.0, shear_rate=0.0, penetration=case.d, slice_z0=-case.d,
                                 slice_dz=meta["slice_dz_m"], n_slices=meta["n_slices"], time_unit=case.time,
                                 rho_fluid=case.rho_fluid, mu=case.rho_fluid * case.nu,
                                 gravity=[0.0, 0.0, -case.gravity])
    fluid = args.medium == "fluid"
    refresh = settling.refresh_s(case)
    runner = coupling.runner(hydro, max(1, int(round(refresh / O.dt)))) if fluid else None
    O.engines = scene.engines(runner, damping=args.damping if fluid else args.vacuum_damping, contacts=args.contacts)
    O.tags["settle_undamped_from"] = "-1"       # the check from which the fluid settles undamped
    O.tags["settle_real_from"] = "-1"           # the check from which the contacts are the real ones
    O.tags["real_young"], O.tags["real_dt"] = repr(meta["young_pa"]), repr(meta["dt_s"])
    O.tags["settle_refresh_s"] = repr(refresh)
    O.tags["settle_stage"], O.tags["settle_soft"] = "0", repr(float(soft))
    O.tags["settle_step"] = repr(float(args.settle_step))
    O.tags["settle_remake_contacts"] = "1" if args.remake_contacts else "0"
    O.tags["settle_keep_fluid_forces"] = "1" if args.keep_fluid_forces and fluid else "0"
    settling.soften(soft, runner)                # soft = 1 and settle_step = 1 leave the scene as it is


BASE_FIELDS = ("n_spheres", "floor_spheres", "bottom_m", "lid_z_m", "cell_m", "slice_dz_m", "n_slices")


def derive(args):
    """The scene of a bed of other contacts, from its settled base bed (--from): new friction and
    restitution at once (every contact remade), the new modulus in stages from the base's."""
    case, pre = args.case_, bedset(args.preset)
    base = results.read_json(os.path.join(args.from_, "bed.json"))
    own = (pre.name, case.case, case.u_star, args.seed, Contacts(), case.d)
    found = (base["preset"]["name"], base["case"]["case"], base["case"]["u_star"], base["seed"],
             Contacts.of(base), base["case"]["d"])
    if found != own:
        raise SystemExit(f"from: {args.from_} is the bed of {found}, not of (preset, case, u*, seed, default contacts, "
                         f"d) {own}")
    O.load(os.path.join(args.from_, "bed.yade.gz"))
    grain = next(m for m in O.materials if m.label == "grain")
    grain.frictionAngle = math.atan(args.contacts.friction)
    if args.contacts.law != found[4].law:       # every sphere given the new law's material, at the base's modulus
        grain.label = "base"
        grain = scene.grain_material(case, args.contacts, grain.young)
        O.materials.append(grain)
        for b in O.bodies:
            b.material = grain
    if (args.contacts.friction, args.contacts.restitution, args.contacts.law) != (
            found[4].friction, found[4].restitution, found[4].law):
        O.interactions.clear()                    # remade at the next step, by the new engines' fresh collider
    meta = dict(scene.contact_record(case, args.contacts), **{k: base[k] for k in BASE_FIELDS},
                derived_from=dict(folder=args.from_, git_commit=base["git_commit"], t_plus=O.time / case.time))
    settling_engines(case, args, meta, math.sqrt(args.contacts.young_factor))
    return case, pre, meta


def describe(case, meta):
    """Bed depth, both surfaces and the porosity profile of the settled bed."""
    ids, z, r, _ = scene.sphere_arrays(coupling.MASK_BED)
    xy = np.array([[O.bodies[int(i)].state.pos[0], O.bodies[int(i)].state.pos[1]] for i in ids])
    length, width = meta["cell_m"][0], meta["cell_m"][1]
    surfaces = {m: measures.bed_surface(xy[:, 0], xy[:, 1], z, r, length, width, m)
                for m in measures.SURFACE_METHODS}
    _, zf, rf, _ = scene.sphere_arrays(coupling.MASK_FLOOR)
    zs = np.concatenate([z, zf]); rs = np.concatenate([r, rf])
    phi = concentration.slice_profile(zs, rs, -case.d, meta["slice_dz_m"], meta["n_slices"], length * width)
    centres = concentration.slice_centres(-case.d, meta["slice_dz_m"], meta["n_slices"])
    bottom = meta["bottom_m"]
    return dict(surface_m=surfaces, bed_depth_plus={m: (s - bottom) / case.length for m, s in surfaces.items()},
                bed_depth_d={m: (s - bottom) / case.d for m, s in surfaces.items()},
                porosity_profile={"z_m": centres.tolist(), "phi": phi.tolist()},
                max_relative_overlap=scene.max_relative_overlap(), coordination=scene.coordination(coupling.MASK_BED))


def main(argv):
    args = parse(argv)
    preemption.install()
    if args.from_ is not None:                # the base first, here or by whoever is building it
        make(argparse.Namespace(**dict(vars(args), out=args.from_, from_=None, contacts=Contacts())), wait=True)
    make(args)


def make(args, wait=False):
    """Build, or go on settling, the bed of ``args`` in args.out; with ``wait``, wait for another
    process building it instead of refusing."""
    lock = results.hold_lock(args.out, wait)    # held until this process ends
    if lock is None:
        raise SystemExit(f"bed: another process is building {args.out}; not started")
    bed_json = os.path.join(args.out, "bed.json")
    old = results.read_json(bed_json) if os.path.exists(bed_json) else {}
    if old.get("status", SETTLED) == SETTLED and paths.bed_state(args.out) is not None:
        print(f"bed: {args.out} is already settled; not built again", flush=True)
        return
    resuming = os.path.exists(os.path.join(args.out, settling.SETTLING))
    commit = (old.get("git_commit") if resuming else None) or results.git_commit()   # the code that started the bed
    case, pre, meta = build(args) if args.from_ is None else derive(args)
    history, spent = settling.load(args.out)
    if history:
        print(f"bed: continuing from its settling state at t+ = {history[-1]['t_plus']:.2f}", flush=True)
    done, why, wall = settling.settle(case, meta, args, history, spent)
    meta.update(describe(case, meta))
    h = history[-1]
    meta.update(case=case.record(), preset=pre.record(), seed=args.seed, medium=args.medium,
                cloud=args.cloud, cloud_fraction=args.cloud_fraction, extra_t_plus=args.extra_t_plus, damping=args.damping,
                presettle=args.presettle if args.from_ is None else math.sqrt(args.contacts.young_factor),
                settle_step=args.settle_step, remake_contacts=args.remake_contacts,
                keep_fluid_forces=args.keep_fluid_forces,
                status=SETTLED if done else NOT_SETTLED,
                settle=dict(t_plus=float(h["t_plus"]), steps=O.iter, mean_speed_u_star=float(h["mean"]),
                            quantile_speed_u_star=float(h["quantile"]), max_speed_u_star=float(h["max"]),
                            criterion=args.criterion.record(), why_not=why,
                            history={k: np.asarray([x[k] for x in history]).round(6).tolist()
                                     for k in ("t_plus", "mean", "quantile", "max", "surface_d")}),
                yade_version=scene.VERSION, git_commit=commit, machine=results.machine(),
                wall_time_s=wall, threads=O.numThreads)
    os.makedirs(args.out, exist_ok=True)
    if done:
        settling.run_step()
        scene.write_column_tops(os.path.join(args.out, "surface.csv"), meta["cell_m"][0], meta["cell_m"][1])
        tmp = os.path.join(args.out, ".tmp-bed.yade.gz")
        O.save(tmp)
        os.replace(tmp, os.path.join(args.out, "bed.yade.gz"))
    elif not settling.holds(args.out, history):   # a checkpoint just saved is what a resumed build must load
        O.tags["settle_wall_s"] = repr(wall)
        settling.save(args.out, history)
    results.write_json(bed_json, meta)
    if not done:
        raise SystemExit(f"settling: not at rest at t+ = {h['t_plus']:.1f} (max-t-plus): {why}; kept as "
                         f"'not settled' in {args.out}: call again with a larger --max-t-plus to go on")
    shutil.rmtree(os.path.join(args.out, settling.SETTLING), ignore_errors=True)
    print(f"bed saved: {args.out} ({meta['n_spheres']} spheres, H+ = {meta['bed_depth_plus']['max']:.1f}, "
          f"settled at t+ = {h['t_plus']:.1f}, {wall:.0f} s)", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
