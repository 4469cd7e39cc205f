"""One flow run of the study: a settled bed under the paper's prescribed flow (Figs. 3-6).

Loads the bed of its case and seed, fixes the bottom row of bed spheres, switches on the
exponential-in-bed / linear-above profile (Eq. 9) with a ramp over 0 < t+ < 20 and the
fluid forces of Eqs. 10-13, and records the top-layer velocity v_t+ (centroids within 2 d
of the bed surface) and slice-averaged profiles. Writes, under
results/<preset>/runs/<description>/: timeseries.csv, profiles.csv, meta.json and a VTK
snapshot of the spheres.

Parameters come from one line of a yade-batch table (yade_scripts/*.table):
    yade-batch yade_scripts/quick.table yade_scripts/flow_run.py
or, for one line, headless without the batch:
    /usr/bin/python3 yade_scripts/flow_run.py yade_scripts/quick.table:4
Every parameter and its unit is listed in the readParamsFromTable call below.
"""
import os
import sys
import time
import warnings

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))
from yade_scripts import scene  # noqa: E402  (imports YADE)
from yade_scripts.presets import preset  # noqa: E402
from yade import O, utils  # noqa: E402
import numpy as np  # noqa: E402

from engines import concentration, coupling, measures, profile, units  # noqa: E402
from analysis import results  # noqa: E402

FIXED_ROW_D = 0.6         # bed spheres with centres this many d above the floor's top are fixed
SAMPLE_T_PLUS = 0.1       # time-series sampling interval, t+
PROFILE_SLICE_D = 0.5     # slice thickness of the in-bed profiles, d
PROFILE_ABOVE_D = 4.0     # profiles reach this many d above the bed surface
AVERAGE_FRACTION = 0.25   # profiles are also time-averaged over this last fraction of the run
RUNAWAY_U_STAR = 1.0e3    # a sphere faster than this many u* means the run blew up
TIMESERIES = ("t_plus", "vt_plus", "vt_plus_layer2", "vz_top_plus", "max_speed_plus",
              "kinetic_energy_plus", "n_top", "ramp")

utils.readParamsFromTable(
    tableFileLine=sys.argv[1] if len(sys.argv) > 1 else None,
    case=5,                  # Table 1 case, 1-6
    P_plus=3.6,              # penetration depth P+ = P u*/nu (u0+ = P+)
    preset="quick",          # domain and bed, see yade_scripts/presets.py
    seed=1,                  # bed seed: which bed of the case
    duration_t_plus=30.0,    # flow time after the ramp starts, t+ = t u*^2/nu
    iter_period=50,          # collision steps per fluid-force refresh (paper: Dtp/Dtc = 50)
    lift=1,                  # 1: Saffman + Magnus lift (paper), 0: none
    drag_law="difelice",     # "difelice" (paper) or "hfe" (YADE's HydroForceEngine law)
    surface="max",           # bed surface definition: "max" (paper's set-up) or "mean_top"
    sampling="point",        # fluid fields at sphere centres ("point") or slice values ("slice")
    ramp_shape="cosine",     # start-up ramp over ramp_t_plus: "cosine" or "linear"
    ramp_t_plus=20.0,        # ramp duration, t+ (paper: 20)
    convention="u_star",     # how Table 1 is read: "u_star" or "d_plus" (engines/units.py)
    results_root="results",  # folder holding <preset>/beds and <preset>/runs
)
from yade.params import table as P  # noqa: E402


def bed_folder(root, preset_name, case_number, seed):
    return os.path.join(root, preset_name, "beds", f"case{case_number}_seed{seed}")


def description():
    tag = O.tags["description"] if "description" in O.tags.keys() else ""
    return tag if tag and tag != "default" else f"case{P.case}_P{P.P_plus:g}_seed{P.seed}"


def load_bed(case):
    folder = bed_folder(P.results_root, P.preset, P.case, P.seed)
    path = os.path.join(folder, "bed.yade.gz")
    if not os.path.exists(path):
        raise SystemExit(f"bed: {path} is missing; build it with yade_scripts/build_bed.py "
                         f"--case {P.case} --preset {P.preset} --seed {P.seed} --out {folder}")
    bed = results.read_json(os.path.join(folder, "bed.json"))
    if bed["case"]["case"] != P.case or bed["case"]["convention"] != P.convention:
        raise SystemExit(f"bed: {path} belongs to case {bed['case']['case']} ({bed['case']['convention']}), "
                         f"not case {P.case} ({P.convention})")
    O.load(path)
    return bed


def fix_bottom_row(bed, d):
    """The paper fixes the bottom row of particles: spheres resting on the floor."""
    limit = bed["bottom_m"] + FIXED_ROW_D * d
    fixed = [b for b in O.bodies if b.mask == coupling.MASK_BED and b.state.pos[2] < limit]
    for b in fixed:
        b.dynamic = False
        b.state.vel = b.state.angVel = (0, 0, 0)
    return len(fixed)


class Recorder:
    """Samples the time series and the slice profiles from the sphere arrays."""

    def __init__(self, case, surface, bed):
        self.case, self.surface, self.d = case, surface, case.d
        self.z0, self.dz = bed["bottom_m"] - case.d, PROFILE_SLICE_D * case.d
        self.n = int(np.ceil((surface + PROFILE_ABOVE_D * case.d - self.z0) / self.dz))
        self.area = bed["cell_m"][0] * bed["cell_m"][1]
        self.bed = [b for b in O.bodies if b.mask == coupling.MASK_BED]
        self.rows, self.profiles = [], []

    def arrays(self):
        a = np.array([(b.state.pos[2], b.shape.radius, b.state.vel[0], b.state.vel[2], b.state.vel.norm(),
                       b.state.mass) for b in self.bed])
        return a.T

    def sample(self, t_plus, ramp, keep_profile):
        z, r, vx, vz, speed, mass = self.arrays()
        us = self.case.u_star
        top = z >= self.surface - measures.TOP_LAYER_DEPTH * self.d
        layer2 = (z < self.surface - 2 * self.d) & (z >= self.surface - 4 * self.d)
        row = (t_plus, measures.top_layer_mean(z, vx, self.surface, self.d) / us,
               (vx[layer2].mean() if layer2.any() else np.nan) / us,
               measures.top_layer_mean(z, vz, self.surface, self.d) / us, speed.max() / us,
               0.5 * np.sum(mass * speed ** 2) / (mass.sum() * us ** 2), int(top.sum()), ramp)
        self.rows.append(row)
        if keep_profile:
            self.profiles.append(concentration.slice_average(z, r, vx, self.z0, self.dz, self.n))
        return row

    def profile_table(self, hydro):
        z, r, vx, _, _, _ = self.arrays()
        centres = concentration.slice_centres(self.z0, self.dz, self.n)
        final = concentration.slice_average(z, r, vx, self.z0, self.dz, self.n)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)     # slices empty at every sample
            mean = np.nanmean(np.array(self.profiles), axis=0) if self.profiles else final
        phi = concentration.slice_profile(z, r, self.z0, self.dz, self.n, self.area)
        u = profile.fluid_velocity(centres, hydro.surface, hydro.shear_rate, hydro.penetration)
        lp, us = self.case.length, self.case.u_star
        return [((c - self.surface) / lp, f / us, m / us, uu / us, p)
                for c, f, m, uu, p in zip(centres, final, mean, u, phi)]


def momentum_budget(case, area):
    """Streamwise fluid force on the free spheres per unit bed area, against tau_w = rho u*^2.

    The paper prescribes the flow; nothing makes the bed's drag balance the flow's shear
    stress. A ratio far from 1 measures how far the prescribed profile is from momentum
    balance."""
    force, _ = coupling.current().compute()
    per_area = float(force[:, 0].sum()) / area
    tau_w = case.rho_fluid * case.u_star ** 2
    return dict(fluid_force_per_area_pa=per_area, tau_w_pa=tau_w, ratio=per_area / tau_w)


def main():
    wall = time.time()
    case = units.case(P.case, P.convention)
    pre = preset(P.preset)
    out = os.path.join(P.results_root, P.preset, "runs", description())
    done = os.path.join(out, "meta.json")
    if os.path.exists(done) and results.read_json(done).get("status") == "complete":
        print(f"run {description()}: already complete in {out}; skipped", flush=True)
        return
    bed = load_bed(case)
    n_fixed = fix_bottom_row(bed, case.d)
    surface = bed["surface_m"][P.surface]
    meta = dict(params=dict(P.__dict__), description=description(), case=case.record(), preset=pre.record(),
                bed=dict(folder=bed_folder(P.results_root, P.preset, P.case, P.seed),
                         n_spheres=bed["n_spheres"], bed_depth_plus=bed["bed_depth_plus"],
                         surface_m=bed["surface_m"], git_commit=bed["git_commit"]),
                surface_used=P.surface, surface_m=surface, n_fixed_bottom=n_fixed, dt_s=O.dt,
                dt_plus=O.dt / case.time, yade_version=scene.boot.VERSION, git_commit=results.git_commit(),
                threads=O.numThreads, status="running")
    results.write_json(os.path.join(out, "meta.json"), meta)
    hydro = coupling.HydroParams(
        surface=surface, shear_rate=case.shear_rate, penetration=P.P_plus * case.length,
        slice_z0=-case.d, slice_dz=bed["slice_dz_m"], n_slices=bed["n_slices"], time_unit=case.time,
        flow_start=O.time, ramp_t_plus=P.ramp_t_plus, ramp_shape=P.ramp_shape, rho_fluid=case.rho_fluid,
        mu=case.rho_fluid * case.nu, gravity=[0.0, 0.0, -case.gravity], drag_law=P.drag_law,
        lift=bool(P.lift), sampling=P.sampling)
    O.engines = scene.engines(coupling.runner(hydro, P.iter_period))
    recorder = Recorder(case, surface, bed)
    steps_per_sample = max(1, int(round(SAMPLE_T_PLUS * case.time / O.dt)))
    n_samples = int(round(P.duration_t_plus / SAMPLE_T_PLUS))
    start, status = time.time(), "complete"
    recorder.sample(0.0, 0.0, False)
    for k in range(1, n_samples + 1):
        O.run(steps_per_sample, True)
        t_plus = (O.time - hydro.flow_start) / case.time
        ramp = float(profile.ramp(t_plus, P.ramp_t_plus, P.ramp_shape))
        row = recorder.sample(t_plus, ramp, k > (1 - AVERAGE_FRACTION) * n_samples)
        if not np.isfinite(row[4]) or row[4] > RUNAWAY_U_STAR:
            status = f"failed: blow-up at t+ = {t_plus:.2f} (max speed {row[4]:.3g} u*)"
            print(status, flush=True)
            break
        if k % 10 == 0 or k == n_samples:
            spent = time.time() - start
            print(f"t+ = {t_plus:7.2f} / {P.duration_t_plus:g} ({100 * k / n_samples:5.1f} %)  v_t+ = {row[1]:.3e}"
                  f"  ETA {spent / k * (n_samples - k):6.0f} s", flush=True)
            results.write_csv(os.path.join(out, "timeseries.csv"), TIMESERIES, recorder.rows)
    results.write_csv(os.path.join(out, "timeseries.csv"), TIMESERIES, recorder.rows)
    results.write_csv(os.path.join(out, "profiles.csv"), ("y_plus", "v_plus", "v_plus_mean", "u_plus", "phi"),
                      recorder.profile_table(hydro))
    from yade.export import VTKExporter
    VTKExporter(os.path.join(out, "spheres")).exportSpheres(what=dict(vel="b.state.vel"))
    meta.update(status=status, n_spheres=len(recorder.bed), steps=O.iter, wall_time_s=time.time() - wall,
                final_vt_plus=recorder.rows[-1][1], bed_depth_plus=(surface - bed["bottom_m"]) / case.length,
                momentum_budget=momentum_budget(case, recorder.area))
    results.write_json(os.path.join(out, "meta.json"), meta)
    print(f"run {meta['description']}: {status}; results in {out}", flush=True)
    if status != "complete":
        raise SystemExit(1)


main()
