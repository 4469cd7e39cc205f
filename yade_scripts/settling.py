"""Settling a bed to rest, for yade_scripts/build_bed.py: the rest checks (engines/rest.py),
the settling checkpoint that lets a build be killed or stopped "not settled" and go on, and
the optional soft start (grains K^2 times softer on a K times longer step, then stiffened in
place in stages), and the settling step: never shorter than ``settle_step`` times the runs'
step (a bed at rest is a static state, which the step does not set: the step need only keep
the integration stable and the collisions resolved). Imports YADE.
"""
import os
import shutil
import time

import numpy as np

from store import params
from yade_scripts import preemption, scene
from yade import O
from engines import concentration, coupling, rest
from engines.contacts import Contacts

SETTLING = "settling"     # the folder of the settling checkpoint
ITER_PERIOD = 50          # the fluid's refresh in quiescent settling, steps of the default contacts


def refresh_s(case):
    """The settling fluid's refresh interval, s: ITER_PERIOD default steps, or the drag's stability
    limit where that is shorter (small u*: 26 steps for d = 0.15 mm at theta = 0.01)."""
    return min(ITER_PERIOD, params.max_iter_period(case)) * Contacts().dt_plus() * case.time


def soften(k, runner, stage=0, stages=1):
    """Stage ``stage`` of ``stages`` on the way from grains k^2 times softer on a k times longer
    step (stage 0) to the real contacts (stage = stages): the same collision time in steps, the
    fluid refreshed at the same interval. Between stages every contact's stiffness is scaled in
    place (scene.scale_stiffness), so no contact is remade and none jumps:
    the step shrinks first, then the stiffness grows. The step is never shorter than
    step_factor() times the real one."""
    grain = next(m for m in O.materials if m.label == "grain")
    real_young, real_dt = float(O.tags["real_young"]), float(O.tags["real_dt"])
    soft = float(k) ** ((stages - stage) / stages)            # k at stage 0, 1 at the last
    ratio = real_young / soft ** 2 / grain.young
    O.dt = real_dt * max(soft, step_factor())
    grain.young = real_young / soft ** 2
    scene.scale_stiffness(ratio)
    if runner is not None:                  # the same refresh interval in time as the default contacts'
        refresh = float(O.tags["settle_refresh_s"]) if "settle_refresh_s" in O.tags.keys() else ITER_PERIOD * real_dt
        runner.iterPeriod = max(1, int(round(refresh / O.dt)))


def step_factor():
    """The settling step's lower bound, in steps of the runs (1: the runs' own step)."""
    return float(O.tags["settle_step"]) if "settle_step" in O.tags.keys() else 1.0


def run_step():
    """Give the settled scene the runs' step back (flow runs step on the bed's O.dt)."""
    O.dt = float(O.tags["real_dt"])


def newton():
    """The scene's integrator now: every settling checkpoint reloads the scene, so an engine
    held from before a reload is no longer the one that runs."""
    return next(e for e in O.engines if e.label == "newton")


STIFFEN_STAGES = 8        # stages from the soft grains to the real ones, one a check (4 t+)


def check(case, meta):
    """One rest check of the scene now in O (engines/rest.py)."""
    ids, z, r, _ = scene.sphere_arrays(coupling.MASK_BED)
    _, zf, rf, _ = scene.sphere_arrays(coupling.MASK_FLOOR)
    phi = concentration.slice_profile(np.concatenate([z, zf]), np.concatenate([r, rf]), -case.d, meta["slice_dz_m"],
                                      meta["n_slices"], meta["cell_m"][0] * meta["cell_m"][1])
    return rest.sample(scene.free_speeds() / case.u_star, (z + r).max() / case.d, phi)


def save(out, history):
    """The settling state and its history, into out/settling/ (a hidden folder renamed)."""
    tmp, final = os.path.join(out, ".tmp-" + SETTLING), os.path.join(out, SETTLING)
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    scene.save_state(tmp)
    np.savez(os.path.join(tmp, "history.npz"), **{k: np.array([h[k] for h in history]) for k in history[0]})
    shutil.rmtree(final, ignore_errors=True)
    os.rename(tmp, final)


def holds(out, history):
    """Whether out/settling/ holds the state at the end of ``history`` (a checkpoint saved at its
    last check): a build stopped there leaves it as it is, so that its resumed build loads what
    the build in one go loaded, and goes on from there as it did (the contacts remade, the next
    stiffening stage applied once)."""
    path = os.path.join(out, SETTLING, "history.npz")
    return os.path.exists(path) and len(np.load(path)["mean"]) == len(history)


def _tag_on(name):
    return name in O.tags.keys() and O.tags[name] == "1"


def load(out):
    """(history, wall seconds spent) of a saved settling state, loaded into O; ([], 0) if none.
    With the build's ``remake_contacts`` every contact is remade in the collider's order with its
    state (scene.remake_contacts: the same physics, a contact loop up to 1.6 times faster); with its
    ``keep_fluid_forces`` the fluid forces saved with the state are set again (scene.load_state),
    so that the grains do not wait for the next refresh without buoyancy and drag."""
    folder = os.path.join(out, SETTLING)
    if not os.path.exists(os.path.join(folder, "history.npz")):
        return [], 0.0
    scene.load_state(folder, fluid_forces=False)
    if _tag_on("settle_keep_fluid_forces"):              # the build's choice, as the state records it
        scene.restore_fluid_forces(folder)
    if _tag_on("settle_remake_contacts"):
        scene.remake_contacts()
    data = np.load(os.path.join(folder, "history.npz"))
    keys = list(data.keys())
    return [{k: data[k][i] for k in keys} for i in range(len(data["mean"]))], float(O.tags["settle_wall_s"])


def rest_counts_from():
    """The first check the rest criterion counts: the settling undamped and with the real contacts."""
    return max(0, int(O.tags["settle_undamped_from"]), int(O.tags["settle_real_from"]))


def first_at_rest(history, crit, soft):
    """When the settling of ``history`` (the checks so far, of a build resumed) was first at rest
    as the build counts it: with the real contacts and undamped, so never in a soft or damped phase."""
    if soft > 1 and int(O.tags["settle_real_from"]) < 0:
        return None
    start = rest_counts_from()
    return next((h["t_plus"] for k, h in enumerate(history) if k >= start and rest.at_rest(history[start:k + 1], crit)[0]),
                None)


def settle(case, meta, args, history, spent):
    """Check every check_t_plus until at rest or max-t-plus; checkpoint on the way.
    Returns (at rest, why not, wall seconds spent including earlier segments)."""
    crit = args.criterion
    per_checkpoint = max(1, int(round(args.checkpoint_t_plus / crit.check_t_plus)))
    start = time.time()
    soft = float(O.tags["settle_soft"]) if "settle_soft" in O.tags.keys() else args.presettle
    first_rest = first_at_rest(history, crit, soft)
    while True:
        t_plus = O.time / case.time
        done, why = rest.at_rest(history[rest_counts_from():], crit)
        stage = int(O.tags["settle_stage"])
        if soft > 1 and int(O.tags["settle_real_from"]) < 0 and (done or stage > 0):
            stage += 1                                       # soft settling over: stiffen, a stage a check
            soften(soft, next((e for e in O.engines if e.label == "hydro"), None), stage, STIFFEN_STAGES)
            O.tags["settle_stage"] = str(stage)
            if stage == STIFFEN_STAGES:
                O.tags["settle_real_from"] = str(len(history))
            done, why = False, f"stiffening the grains, stage {stage} of {STIFFEN_STAGES}, at t+ = {t_plus:.1f}"
        if done and args.medium == "fluid" and newton().damping > 0:     # damped settling over: finish undamped
            newton().damping, O.tags["settle_undamped_from"] = 0.0, str(len(history))
            done, why = False, f"at rest with damping at t+ = {t_plus:.1f}; settling on undamped"
        first_rest = t_plus if done and first_rest is None else first_rest
        if done and t_plus < first_rest + args.extra_t_plus - 1e-9:
            done, why = False, f"at rest since t+ = {first_rest:.1f}; settling {args.extra_t_plus:g} t+ longer"
        if done or t_plus >= args.max_t_plus - 1e-9:
            meta["first_at_rest_t_plus"] = first_rest
            k, j = int(O.tags["settle_undamped_from"]), int(O.tags["settle_real_from"])
            meta["damped_until_t_plus"] = float(history[k - 1]["t_plus"]) if k > 0 else None
            meta["soft_until_t_plus"] = float(history[j - 1]["t_plus"]) if j > 0 else None
            return done, why, spent + time.time() - start
        scene.advance(max(1, int(round(crit.check_t_plus * case.time / O.dt))))
        history.append(dict(check(case, meta), t_plus=O.time / case.time))
        h = history[-1]
        print(f"settling t+ = {h['t_plus']:7.2f}  mean |v| = {h['mean']:.2e} u*  q{100 * crit.quantile:g} = "
              f"{h['quantile']:.2e}  max = {h['max']:.2e} u*  surface {h['surface_d']:.3f} d  "
              f"({100 * h['t_plus'] / args.max_t_plus:4.1f} % of max-t-plus, {spent + time.time() - start:.0f} s)",
              flush=True)
        if len(history) % per_checkpoint == 0:
            O.tags["settle_wall_s"] = repr(spent + time.time() - start)
            save(args.out, history)
            load(args.out)                      # go on from what was saved, as a resumed build would
            if preemption.requested():
                preemption.stop(f"bed {args.out} at t+ = {h['t_plus']:.2f}")
