"""The pieces of a flow run (yade_scripts/flow_run.py), importable for tests and tools.

A flow run loads a settled bed, fixes its bottom row, switches on the prescribed profile
with the fluid forces, and samples the top-layer velocity and slice profiles.
"""
import os
import shutil
import warnings

import numpy as np

from store import params, paths
from yade_scripts import compact_bed, scene
from yade import O

from store import results
from engines import brinkman, concentration, coupling, measures, profile, units
from engines.contacts import Contacts

FIXED_ROW_D = 0.6         # bed spheres with centres this many d above the floor's top are fixed
PROFILE_SLICE_D = 0.5     # slice thickness of the in-bed profiles, d
PROFILE_ABOVE_D = 4.0     # profiles reach this many d above the bed surface


def check_bed(folder, case, contacts=Contacts()):
    """The bed record of ``folder``; SystemExit naming what is wrong if the bed is missing, not
    settled or of another case or other contacts. Reads only."""
    path = bed_path(folder)
    record = os.path.join(folder, "bed.json")
    bed = results.read_json(record) if os.path.exists(record) else None
    row = units.case(case.case, case.convention)
    own = ("" if case.u_star == row.u_star else f" --u-star {case.u_star!r}") + \
        ("" if case.d == row.d else f" --d-mm {1e3 * case.d:g}") + ("" if case.nu == row.nu else f" --nu-mm2-s {1e6 * case.nu:g}")
    if contacts != Contacts():
        own += " " + " ".join(params.contact_options(contacts, "{:g}".format)) + " --from ITS_DEFAULT_CONTACT_BED"
    if bed is not None and bed.get("status", "settled") != "settled":
        raise SystemExit(f"bed: {folder} is not settled ({bed['settle']['why_not']}); continue "
                         f"it with yade_scripts/build_bed.py --case {case.case}{own} --out {folder} --max-t-plus LARGER")
    if not os.path.exists(path) or bed is None:
        raise SystemExit(f"bed: {path} is missing; build it with yade_scripts/build_bed.py "
                         f"--case {case.case}{own} --out {folder}")
    if (bed["case"]["case"], bed["case"]["convention"], bed["case"]["u_star"]) != (case.case, case.convention, case.u_star):
        raise SystemExit(f"bed: {path} belongs to case {bed['case']['case']} ({bed['case']['convention']}, u* = "
                         f"{bed['case']['u_star']:g} m/s), not case {case.case} ({case.convention}, u* = {case.u_star:g} m/s)")
    if bed["case"]["d"] != case.d:
        raise SystemExit(f"bed: {path} has grains of d = {bed['case']['d']:g} m, not {case.d:g} m")
    if bed["case"].get("nu", units.NU) != case.nu:
        raise SystemExit(f"bed: {path} settled in a fluid of nu = {bed['case'].get('nu', units.NU):g} m^2/s, not {case.nu:g}")
    if Contacts.of(bed) != contacts:
        raise SystemExit(f"bed: {path} has the contacts {Contacts.of(bed)}, not {contacts}")
    return bed


def bed_path(folder):
    """The file of the bed's state in ``folder`` (paths.bed_state), its scene's name if there is none."""
    return paths.bed_state(folder) or os.path.join(folder, paths.BED_SCENE)


def load_bed(folder, case, contacts=Contacts(), remake_contacts=False):
    """O.load the bed in ``folder`` after check_bed, or rebuild it from its compact state (compact_bed.py),
    which only a run that remakes its contacts can start from; returns its record."""
    bed = check_bed(folder, case, contacts)
    path = bed_path(folder)
    if path.endswith(paths.BED_COMPACT):
        if not remake_contacts:
            raise SystemExit(f"remake_contacts: the bed {path} is stored compact, its contacts remade; "
                             "a run from it must remake its own (remake_contacts 1)")
        compact_bed.rebuild(path)
    else:
        O.load(path)
    return bed


def fix_bottom_row(bed, d):
    """The paper fixes the bottom row of particles: here the spheres resting on the floor."""
    limit = bed["bottom_m"] + FIXED_ROW_D * d
    fixed = [b for b in O.bodies if b.mask == coupling.MASK_BED and b.state.pos[2] < limit]
    for b in fixed:
        b.dynamic = False
        b.state.vel = b.state.angVel = (0, 0, 0)
    return len(fixed)


BRINKMAN_POINTS = 800     # heights of the tabulated Brinkman profile


def brinkman_table(case, bed, permeability="drag"):
    """[z, u, du/dz] of Brinkman's equation with the bed's porosity (engines/brinkman.py)."""
    z_phi, phi = bed["porosity_profile"]["z_m"], bed["porosity_profile"]["phi"]
    z, u, du = brinkman.solve(z_phi, phi, case.d, case.shear_rate, bed["bottom_m"], z_phi[-1], permeability,
                              BRINKMAN_POINTS)
    return [z.tolist(), u.tolist(), du.tolist()]


def fluid_grid(case, bed, dz_d):
    """[z0, dz, n] of the coupled flow: from the floor's top plane to the lid spheres' bottom,
    cells as near ``dz_d`` diameters as fill it exactly."""
    z0, top = bed["bottom_m"], bed["lid_z_m"] - 0.5 * case.d
    n = max(2, int(round((top - z0) / (dz_d * case.d))))
    return [z0, (top - z0) / n, n]


def concentration_cells(case, bed, cell_d=0.0):
    """(z0, dz, n) of the cells whose solid fraction the drag sees: the bed's slices of d/2 (``cell_d``
    0), or cells ``cell_d`` diameters tall from one cell below the floor's top plane (the wall) to
    above the lid, as on a fluid grid fixed to the domain."""
    if not cell_d:
        return -case.d, bed["slice_dz_m"], bed["n_slices"]
    dz = cell_d * case.d
    z0 = bed["bottom_m"] - dz
    return z0, dz, int(np.ceil((bed["lid_z_m"] + case.d - z0) / dz)) + 1


def grid_table(case, bed, surface, p_plus, grid_d):
    """[z, u, du/dz] of Eq. 9 at the nodes of a fluid grid of spacing ``grid_d`` d from the floor's
    top plane to past the lid: a grain sees the nodes' values interpolated linearly
    (coupling.prescribed), as the paper interpolates its fluid grid onto the centroids."""
    dz = grid_d * case.d
    z = bed["bottom_m"] + dz * np.arange(int(np.ceil((bed["lid_z_m"] + case.d - bed["bottom_m"]) / dz)) + 2)
    p = p_plus * case.length
    return [z.tolist(), profile.fluid_velocity(z, surface, case.shear_rate, p).tolist(),
            profile.fluid_shear(z, surface, case.shear_rate, p).tolist()]


def hydro_params(case, bed, surface, p_plus, profile_kind="exponential", permeability="drag", iter_period=50,
                 fluid_dz_d=0.1, sweeps=None, conc_cell_d=0.0, fluid_grid_d=0.0, stop_step_theta=0.0,
                 stop_step_t_plus=50.0, age_theta=0.0, age_t_plus=100.0, **options):
    """Coupling parameters of the flow over ``bed``; the ramp starts now.

    ``profile_kind="brinkman"`` replaces Eq. 9 by the bed's own Brinkman profile, ``"coupled"``
    by the flow coupled both ways, driven by rho u*^2 at the lid (P+ unused by both); with
    ``stop_step_theta`` > 0 that stress is lowered by so much Shields number every ``stop_step_t_plus``
    after the ramp and one step (a cessation run; the units and the contacts stay those of the case's u*);
    with ``age_theta`` > 0 it is first the stress of that theta, through the ramp and ``age_t_plus`` of its
    own wall units (a bed-age run).
    ``conc_cell_d`` > 0: the drag sees the solid fraction of cells that many d tall
    (concentration_cells); ``fluid_grid_d`` > 0: Eq. 9 interpolated from a grid (grid_table)."""
    if profile_kind not in profile.KINDS:
        raise ValueError(f"profile: {profile_kind!r} not allowed (allowed: {', '.join(profile.KINDS)})")
    if profile_kind == "brinkman":
        options["profile_table"] = brinkman_table(case, bed, permeability)
    if profile_kind == "exponential" and fluid_grid_d:
        options["profile_table"] = grid_table(case, bed, surface, p_plus, fluid_grid_d)
    if profile_kind == "coupled":
        options.update(fluid_grid=fluid_grid(case, bed, fluid_dz_d), wall_stress=case.rho_fluid * case.u_star ** 2,
                       refresh_s=iter_period * O.dt, stress_step=stop_step_theta / case.shields,
                       stress_step_t_plus=stop_step_t_plus)
        if age_theta:
            options.update(age_fraction=age_theta / case.shields, age_t_plus=age_t_plus)
    if sweeps is not None and sweeps.amplitude_plus > 0:       # none at all otherwise: the same bits as before
        options["sweeps"] = dict(sweeps.record(), u_star=case.u_star, wall_unit=case.length)
    z0, dz, n = concentration_cells(case, bed, conc_cell_d)
    return coupling.HydroParams(
        surface=surface, shear_rate=case.shear_rate, penetration=p_plus * case.length, slice_z0=z0,
        slice_dz=dz, n_slices=n, time_unit=case.time, flow_start=O.time,
        rho_fluid=case.rho_fluid, mu=case.rho_fluid * case.nu, gravity=[0.0, 0.0, -case.gravity], **options)


def momentum_budget(case, area):
    """Streamwise fluid force on the free spheres per unit bed area, against tau_w = rho u*^2.

    The paper prescribes the flow; nothing makes the bed's drag balance the flow's shear
    stress. A ratio far from 1 measures how far the prescribed profile is from momentum
    balance."""
    now = coupling.current()
    force, _ = now.compute()
    per_area = float(force[:, 0].sum()) / area
    tau_w = case.rho_fluid * case.u_star ** 2
    out = dict(fluid_force_per_area_pa=per_area, tau_w_pa=tau_w, ratio=per_area / tau_w)
    if now.grid is not None:
        out["coupled_fluid"] = now.budget()
    return out


class Recorder:
    """Samples the time series and the slice profiles of the bed spheres."""

    def __init__(self, case, surface, bed, mean_top):
        """``bed``: the bed.json record, or a run's meta.json (both carry bottom_m and cell_m);
        ``mean_top``: the bed's mean-top surface, from which the top layer is also measured."""
        self.case, self.surface, self.d, self.mean_top = case, surface, case.d, mean_top
        self.z0, self.dz = bed["bottom_m"] - case.d, PROFILE_SLICE_D * case.d
        self.n = int(np.ceil((surface + PROFILE_ABOVE_D * case.d - self.z0) / self.dz))
        self.area, self.length = bed["cell_m"][0] * bed["cell_m"][1], bed["cell_m"][0]
        self.submerged_gravity = (case.rho_grain - case.rho_fluid) / case.rho_fluid * case.gravity
        self.rows, self.profiles = [], []
        self.start = None                  # the bed spheres' positions at t+ = 0 (for n_displaced)
        self.rebind()

    def rebind(self):
        """Take the bed spheres of the scene now in O (after a load the bodies are new)."""
        self.bed = [b for b in O.bodies if b.mask == coupling.MASK_BED]

    def arrays(self):
        """(z, radius, vx, vz, speed, mass) of the bed spheres."""
        return np.array([(b.state.pos[2], b.shape.radius, b.state.vel[0], b.state.vel[2], b.state.vel.norm(),
                          b.state.mass) for b in self.bed]).T

    def moved(self):
        """(bed spheres more than one diameter from where they were at t+ = 0, their net crossings of the
        cell's streamwise period since then: measures.net_crossings); positions in a periodic cell are not
        wrapped, so a sphere that left the cell counts."""
        pos = np.array([tuple(b.state.pos) for b in self.bed])
        if self.start is None:
            self.start = pos
        return (int(np.count_nonzero(np.sum((pos - self.start) ** 2, axis=1) > self.d ** 2)),
                measures.net_crossings(pos[:, 0], self.start[:, 0], self.length))

    def sample(self, t_plus, ramp, keep_profile):
        z, r, vx, vz, speed, mass = self.arrays()
        displaced, crossed = self.moved()
        us = self.case.u_star
        top = z >= self.surface - measures.TOP_LAYER_DEPTH * self.d
        layer2 = (z < self.surface - 2 * self.d) & (z >= self.surface - 4 * self.d)
        row = (t_plus, measures.top_layer_mean(z, vx, self.surface, self.d) / us,
               (vx[layer2].mean() if layer2.any() else np.nan) / us,
               measures.top_layer_mean(z, vz, self.surface, self.d) / us, speed.max() / us,
               0.5 * np.sum(mass * speed ** 2) / (mass.sum() * us ** 2), int(top.sum()), ramp,
               *slip(self.case, self.surface), displaced,
               measures.top_layer_mean(z, vx, self.mean_top, self.d) / us, crossed,
               measures.einstein_flux(measures.particle_flux(vx, r, self.area), self.d, self.submerged_gravity))
        self.rows.append(row)
        if keep_profile:
            self.profiles.append(concentration.slice_average(z, r, vx, self.z0, self.dz, self.n))
        return row

    def profile_table(self, hydro):
        """Rows of PROFILES: now, and averaged over the kept samples (wall units)."""
        z, r, vx, _, _, _ = self.arrays()
        centres = concentration.slice_centres(self.z0, self.dz, self.n)
        final = concentration.slice_average(z, r, vx, self.z0, self.dz, self.n)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)     # slices empty at every sample
            mean = np.nanmean(np.array(self.profiles), axis=0) if self.profiles else final
        phi = concentration.slice_profile(z, r, self.z0, self.dz, self.n, self.area)
        u = coupling.prescribed(hydro, centres)[0] if hydro.fluid_grid is None else \
            coupling.current().fluid_velocity(centres)          # full strength, or the coupled flow now
        lp, us = self.case.length, self.case.u_star
        return [((c - self.surface) / lp, f / us, m / us, uu / us, p)
                for c, f, m, uu, p in zip(centres, final, mean, u, phi)]


def effective_p_plus(case, hydro):
    """Slip velocity at the surface over S, in wall units: P+ itself for Eq. 9 (Eq. 7); for the
    coupled flow it comes out of the run (its time series), so None here."""
    if hydro.fluid_grid is not None:
        return None
    return float(coupling.prescribed(hydro, [hydro.surface])[0][0]) / case.shear_rate / case.length


def slip(case, surface):
    """(u0+, decay depth+) of the flow now: the fluid velocity at the surface, and how far below
    it the velocity falls to u0/e (NaN if it does not within the profile's reach)."""
    now = coupling.current()
    z = surface - np.linspace(0.0, PROFILE_DECAY_D * case.d, 400)
    u = now.fluid_velocity(z)
    if not u[0] > 0:
        return 0.0, float("nan")
    below = np.nonzero(u < u[0] / np.e)[0]
    depth = surface - z[below[0]] if below.size else float("nan")
    return float(u[0]) / case.u_star, depth / case.length


PROFILE_DECAY_D = 6.0     # the decay depth is looked for this many d below the surface


def install(case, bed, surface, p_plus, iter_period, **options):
    """Replace the bed's engines by the flow run's; returns the coupling parameters."""
    hydro = hydro_params(case, bed, surface, p_plus, iter_period=iter_period, **options)
    O.engines = scene.engines(coupling.runner(hydro, iter_period), contacts=Contacts.of(bed))
    return hydro


CHECKPOINTS = "checkpoints"


def latest_checkpoint(out):
    """The newest complete checkpoint folder of a run (complete: renamed into place), or None."""
    folder = os.path.join(out, CHECKPOINTS)
    done = sorted(d for d in os.listdir(folder) if d.isdigit()) if os.path.isdir(folder) else []
    return os.path.join(folder, done[-1]) if done else None


def save_checkpoint(out, sample, recorder):
    """Scene and recorder after ``sample`` samples, into checkpoints/<sample>; older ones go.

    Written into a hidden folder and renamed, so a kill leaves either the old checkpoint or
    the new one, never half of one."""
    folder = os.path.join(out, CHECKPOINTS)
    tmp = os.path.join(folder, f".tmp-{sample:08d}")
    if os.path.isdir(tmp):
        shutil.rmtree(tmp)
    os.makedirs(tmp)
    scene.save_state(tmp)
    np.savez(os.path.join(tmp, "recorder.npz"), rows=np.array(recorder.rows, dtype=float),
             profiles=np.array(recorder.profiles, dtype=float).reshape(len(recorder.profiles), recorder.n),
             start=np.asarray(recorder.start, dtype=float))
    os.rename(tmp, os.path.join(folder, f"{sample:08d}"))
    for old in os.listdir(folder):
        if old != f"{sample:08d}":
            shutil.rmtree(os.path.join(folder, old), ignore_errors=True)


def restore_checkpoint(path, recorder, remake=False):
    """Load a checkpoint with its fluid forces (scene.load_state), with ``remake`` remake its contacts
    (remake_contacts), and put the recorder back as it was; returns its sample index."""
    scene.load_state(path)
    if remake:
        remake_contacts()
    data = np.load(os.path.join(path, "recorder.npz"))
    recorder.rebind()
    recorder.rows = [tuple(r) for r in data["rows"]]
    recorder.profiles = list(data["profiles"])
    recorder.start = data["start"]
    return int(os.path.basename(path))


def remake_contacts():
    """scene.remake_contacts in a flow run: its frozen step advances O.time by O.dt, which is not
    flow time, so the flow's start moves on by as much (every t+ of the run, the ramp's and the
    sweep events' among them, is counted from it): the run goes on as if the step had not been."""
    before = O.time
    scene.remake_contacts()
    coupling.set_params(flow_start=coupling.current().params.flow_start + (O.time - before))


def t_plus(case):
    """The flow time now, t+ since the ramp started (frozen steps not counted)."""
    return (O.time - coupling.current().params.flow_start) / case.time


def save_final_state(path):
    """ids, positions, velocities and spins of every body, for comparison without YADE."""
    a = np.array([(b.id, *b.state.pos, *b.state.vel, *b.state.angVel) for b in O.bodies])
    np.savez(path + ".tmp.npz", ids=a[:, 0].astype(int), pos=a[:, 1:4], vel=a[:, 4:7], ang_vel=a[:, 7:10])
    os.replace(path + ".tmp.npz", path)
