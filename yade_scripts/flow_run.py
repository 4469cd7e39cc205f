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

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0]))))
from yade_scripts import flow, scene  # noqa: E402  (imports YADE)
from yade_scripts.presets import bed_folder, preset, run_folder  # noqa: E402
from yade import O, utils  # noqa: E402
import numpy as np  # noqa: E402

from engines import profile, units  # noqa: E402
from analysis import results  # noqa: E402

SAMPLE_T_PLUS = 0.1       # time-series sampling interval, t+
AVERAGE_FRACTION = 0.25   # profiles are also time-averaged over this last fraction of the run
RUNAWAY_U_STAR = 1.0e3    # a sphere faster than this many u* means the run blew up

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
    results_root=os.environ.get("STUDY_RESULTS", "results"),  # holds <preset>/beds and <preset>/runs
)
from yade.params import table as P  # noqa: E402


def description():
    tag = O.tags["description"] if "description" in O.tags.keys() else ""
    return tag if tag and tag != "default" else f"case{P.case}_P{P.P_plus:g}_seed{P.seed}"


def main():
    wall = time.time()
    case = units.case(P.case, P.convention)
    pre = preset(P.preset)
    out = run_folder(P.results_root, P.preset, description())
    done = os.path.join(out, "meta.json")
    if os.path.exists(done) and results.read_json(done).get("status") == "complete":
        print(f"run {description()}: already complete in {out}; skipped", flush=True)
        return
    bed_dir = bed_folder(P.results_root, P.preset, P.case, P.seed)
    bed = flow.load_bed(bed_dir, case)
    n_fixed = flow.fix_bottom_row(bed, case.d)
    surface = bed["surface_m"][P.surface]
    meta = dict(params=dict(P.__dict__), description=description(), case=case.record(), preset=pre.record(),
                bed=dict(folder=bed_dir, n_spheres=bed["n_spheres"], bed_depth_plus=bed["bed_depth_plus"],
                         surface_m=bed["surface_m"], git_commit=bed["git_commit"]),
                surface_used=P.surface, surface_m=surface, bed_depth_plus=(surface - bed["bottom_m"]) / case.length,
                n_fixed_bottom=n_fixed, dt_s=O.dt, dt_plus=O.dt / case.time, yade_version=scene.VERSION,
                git_commit=results.git_commit(), threads=O.numThreads, status="running")
    results.write_json(done, meta)
    hydro = flow.install(case, bed, surface, P.P_plus, P.iter_period, ramp_t_plus=P.ramp_t_plus,
                         ramp_shape=P.ramp_shape, drag_law=P.drag_law, lift=bool(P.lift), sampling=P.sampling)
    recorder = flow.Recorder(case, surface, bed)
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
            results.write_csv(os.path.join(out, "timeseries.csv"), results.TIMESERIES, recorder.rows)
    results.write_csv(os.path.join(out, "timeseries.csv"), results.TIMESERIES, recorder.rows)
    results.write_csv(os.path.join(out, "profiles.csv"), results.PROFILES, recorder.profile_table(hydro))
    from yade.export import VTKExporter
    VTKExporter(os.path.join(out, "spheres")).exportSpheres(what=dict(vel="b.state.vel"))
    meta.update(status=status, n_spheres=len(recorder.bed), steps=O.iter, wall_time_s=time.time() - wall,
                final_vt_plus=recorder.rows[-1][1], momentum_budget=flow.momentum_budget(case, recorder.area))
    results.write_json(done, meta)
    print(f"run {meta['description']}: {status}; results in {out}", flush=True)
    if status != "complete":
        raise SystemExit(1)


main()
