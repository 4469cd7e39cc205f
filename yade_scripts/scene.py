"""YADE scene pieces shared by the bed builder, the flow runs, the tests and the benchmark.

Contacts follow the paper's Eqs. 14-17: Hertz normal force with Tsuji rate damping for a
constant restitution e = 0.65, Cundall-Strack sliding, no rolling resistance. Twisting
resistance is left out of that law: YADE's Mindlin law offers only an elastic twisting spring
with no slip limit and no damping, not the paper's spring-dashpot-slider (docs/physics.md). The
"linear" law (engines/contacts.py) has a slip-limited twist, for measuring what twisting does.
"""
import math
import os

import numpy as np

from store import results
from engines import coupling, measures, units
from engines.contacts import Contacts, POISSON, PWAVE_FRACTION, TWIST_STIFFNESS, young_for_step
from engines.yade_boot import VERSION  # noqa: F401  (YADE's version, for the records)
from yade import (O, Matrix3, Vector3, utils, FrictMat, CohFrictMat, ForceResetter, InsertionSortCollider,
                  Bo1_Sphere_Aabb, InteractionLoop, Ig2_Sphere_Sphere_ScGeom, Ig2_Sphere_Sphere_ScGeom6D,
                  Ip2_FrictMat_FrictMat_MindlinPhys, Law2_ScGeom_MindlinPhys_Mindlin,
                  Ip2_CohFrictMat_CohFrictMat_CohFrictPhys, Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
                  NewtonIntegrator)


STATE, FLUID_FORCES = "state.yade.gz", "fluid_forces.npz"    # a saved state's files in its folder


def save_state(folder):
    """O.save the scene into folder/state.yade.gz, and the fluid forces its runner last set into
    folder/fluid_forces.npz: YADE does not save permanent forces, and a scene loaded without them
    feels no fluid until the runner's next refresh."""
    O.save(os.path.join(folder, STATE))
    forces = coupling.applied()
    if forces is not None:
        np.savez(os.path.join(folder, FLUID_FORCES), **dict(zip(("ids", "force", "torque"), forces)))


def load_state(folder, fluid_forces=True):
    """O.load folder/state.yade.gz, with its fluid forces unless told not to (restore_fluid_forces)."""
    O.load(os.path.join(folder, STATE))
    if fluid_forces:
        restore_fluid_forces(folder)


def restore_fluid_forces(folder):
    """Set the fluid forces saved in folder again on the scene just loaded from it (coupling.restore:
    it goes on as if never saved, to round-off); for a state saved without them (before 2026-12-15),
    the fluid forces of its state now (coupling.reapply)."""
    path = os.path.join(folder, FLUID_FORCES)
    if os.path.exists(path):
        with np.load(path) as saved:
            coupling.restore(saved["ids"], saved["force"], saved["torque"])
    elif coupling.refreshed():
        coupling.reapply()


def contact_record(case, contacts):
    """The record of a bed's contacts (bed.json "young_pa", "friction", ...): its step and modulus."""
    dt = contacts.dt_plus() * case.time
    twisting = (f"slip-limited at {contacts.twist:g} r |Fn|, spring {TWIST_STIFFNESS:g} ks r1 r2" if contacts.twist
                else "none")
    return dict(contacts.record(), dt_s=dt, dt_plus=contacts.dt_plus(), young_pa=young_for_step(case.rho_grain, case.d, dt),
                poisson=POISSON, pwave_fraction=PWAVE_FRACTION, twisting=twisting, rolling="none")


def grain_material(case, contacts, young):
    """The material of every sphere (bed, floor and lid): FrictMat for the Hertz law, CohFrictMat
    without cohesion or rolling moment, with the twist of ``contacts``, for the linear law."""
    common = dict(young=young, poisson=POISSON, density=case.rho_grain, frictionAngle=math.atan(contacts.friction),
                  label="grain")
    if contacts.law == "hertz":
        return FrictMat(**common)
    return CohFrictMat(isCohesive=False, momentRotationLaw=contacts.twist > 0, alphaKr=0.0, etaRoll=-1.0,
                       alphaKtw=TWIST_STIFFNESS, etaTwist=contacts.twist, **common)


def contact_setup(case, contacts=Contacts()):
    """Set O.dt from the contacts' step and add the grain material; returns its record."""
    record = contact_record(case, contacts)
    O.dt = record["dt_s"]
    O.materials.append(grain_material(case, contacts, record["young_pa"]))
    return record


def contact_functors(contacts):
    """(geometry, physics, law) functors of the contacts' law; the linear law's moment law runs
    without cohesion and incrementally, as its slip limit needs."""
    if contacts.law == "hertz":
        return (Ig2_Sphere_Sphere_ScGeom(), Ip2_FrictMat_FrictMat_MindlinPhys(en=contacts.restitution),
                Law2_ScGeom_MindlinPhys_Mindlin())
    return (Ig2_Sphere_Sphere_ScGeom6D(), Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(),
            Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True, useIncrementalForm=True))


def scale_stiffness(ratio):
    """Scale every real contact's stiffness in place (Hertz kno, kso; linear kn, ks, ktw: all
    proportional to E), so no contact is remade and none jumps."""
    if ratio == 1.0:
        return
    for i in O.interactions:
        if i.isReal:
            for name in ("kno", "kso") if hasattr(i.phys, "kno") else ("kn", "ks", "ktw"):
                setattr(i.phys, name, getattr(i.phys, name) * ratio)


def engines(hydro_runner, damping=0.0, gravity=units.GRAVITY, contacts=Contacts()):
    """The engine list: contacts, then the fluid forces (if any), then integration."""
    geometry, physics, law = contact_functors(contacts)
    return [e for e in (
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()]),
        InteractionLoop([geometry], [physics], [law]),
        hydro_runner,
        NewtonIntegrator(gravity=(0, 0, -gravity), damping=damping, label="newton"),
    ) if e is not None]


FROZEN_STEP = ("ForceResetter", "InsertionSortCollider", "InteractionLoop")   # the engines alive in it


def remake_contacts():
    """Remake every contact in the collider's sweep order and give each its state back (geometry and
    physics, every attribute Python can set; the read-only ones are the functors' outputs, computed
    again at the next step). The physics is unchanged: the next steps give the same forces, summed in
    another order. Why: the contact loop walks the contacts' objects in the container's order, and
    in a scene loaded from its file or settled for long they lie scattered in memory; remade in sweep
    order they lie in order: the contact loop alone costs up to 1.6 times less (bench/reload.py), a
    whole flow step on one thread the same, and a second thread pays (bench/flow_speed.py).

    The Hertz law's contacts only: the linear law's geometry (ScGeom6D) keeps part of its history
    (the initial orientations) where Python cannot set it. Returns make_contacts' contacts not made."""
    saved = contact_states()
    O.interactions.clear()
    return make_contacts(saved)


def contact_states():
    """{(id1, id2): (geometry, physics)} of every real contact, each the dict of its settable attributes."""
    real = [i for i in O.interactions if i.isReal]
    if any(type(i.geom).__name__ != "ScGeom" for i in real):
        raise ValueError("remake_contacts: only the Hertz law's contacts (ScGeom) can be remade with their state")
    return {(i.id1, i.id2): tuple({k: v for k, v in obj.dict().items() if k in _settable(obj)}
                                  for obj in (i.geom, i.phys)) for i in real}


def make_contacts(saved):
    """Make the contacts of a scene without any, in the collider's sweep order, and give those in ``saved``
    (contact_states) their state. The collider and the contact functors make them in one frozen step: only
    they run, no sphere moves, the fluid is not refreshed, and periodic engines keep their schedule in moving
    steps; the clock advances by O.dt. A saved contact the collider does not make is one whose spheres no
    longer overlap (a loaded scene erases it at its next step; or two fixed lid spheres that touch exactly,
    with no force). Returns the sorted (id1, id2) of such contacts."""
    saved = dict(saved)
    dead = [e.dead for e in O.engines]
    for e in O.engines:
        e.dead = type(e).__name__ not in FROZEN_STEP
    O.step()
    O.forces.f(0, sync=True)           # the frozen step's forces summed, so that the next reset clears them
    for e, was in zip(O.engines, dead):
        e.dead = was
        if hasattr(e, "iterLast"):
            e.iterLast += 1
    for i in O.interactions:
        state = saved.pop((i.id1, i.id2), None)
        if state is not None:
            for obj, values in zip((i.geom, i.phys), state):
                for name, value in values.items():
                    setattr(obj, name, value)
    return sorted(saved)


_SETTABLE = {}


def _settable(obj):
    """The attributes of ``obj``'s class that Python can set."""
    cls = type(obj)
    if cls not in _SETTABLE:
        _SETTABLE[cls] = tuple(k for k in obj.dict() if getattr(cls, k).fset is not None)
    return _SETTABLE[cls]


def advance(steps):
    """Run ``steps`` DEM steps in this thread; bit for bit what O.run(steps, True) does.

    O.run(n, True) returns only at the next of its 40 ms polls: 5000 smoke-bed steps in chunks
    of 500 took 1.27 s that way against 1.02 s here; for a quick run's 0.1 t+ chunks (~0.55 s)
    the ~20 ms mean wait is ~4 %."""
    step = O.step
    for _ in range(int(steps)):
        step()


def fingerprint(path):
    """SHA-256 of every body's id, position, orientation, velocity and spin in the scene saved at
    ``path`` (loaded into O): equal for two scenes that are the same bed bit for bit."""
    import hashlib
    O.load(path)
    states = np.array([(b.id, *b.state.pos, *b.state.ori, *b.state.vel, *b.state.angVel) for b in O.bodies])
    return hashlib.sha256(states.tobytes()).hexdigest()


def periodic_cell(length, width, height):
    """A periodic box; set after any SpherePack.toSimulation, which resets it."""
    O.periodic = True
    O.cell.hSize = Matrix3(length, 0, 0, 0, width, 0, 0, 0, height)


def sphere_layer(z, diameter, length, width, mask, rng=None, jitter=0.0):
    """Fixed spheres on a square lattice of pitch ``diameter`` at height z (floor or lid).

    ``jitter`` (in diameters) moves each sphere up or down at random, so that the bed
    settling on the floor does not crystallise on a perfect lattice.
    """
    nx, ny = max(1, round(length / diameter)), max(1, round(width / diameter))
    dx, dy = length / nx, width / ny
    ids = []
    for i in range(nx):
        for j in range(ny):
            dz = jitter * diameter * (rng.uniform(-1, 1) if rng is not None else 0.0)
            b = utils.sphere((dx * (i + 0.5), dy * (j + 0.5), z + dz), 0.5 * diameter,
                             fixed=True, material="grain", mask=mask)
            ids.append(O.bodies.append(b))
    return ids


def sphere_arrays(mask=None):
    """(ids, z, radius, vx) of the spheres, optionally only those with ``b.mask == mask``."""
    rows = [(b.id, b.state.pos[2], b.shape.radius, b.state.vel[0]) for b in O.bodies
            if mask is None or b.mask == mask]
    a = np.array(rows, dtype=float).reshape(-1, 4)
    return a[:, 0].astype(int), a[:, 1], a[:, 2], a[:, 3]


def write_column_tops(path, length, width):
    """surface.csv: the highest sphere top of every d-wide column of the bed (engines/measures.py
    column_tops; the bed surface's statistics against cell size, analysis/surface.py)."""
    ids, z, r, _ = sphere_arrays(coupling.MASK_BED)
    x = np.array([O.bodies[int(i)].state.pos[0] for i in ids])
    y = np.array([O.bodies[int(i)].state.pos[1] for i in ids])
    tops = measures.column_tops(x, y, z, r, length, width)
    results.write_csv(path, ("top_m",), [(t,) for t in tops])


def free_speeds():
    """Speeds of the dynamic bed spheres (m/s)."""
    return np.array([b.state.vel.norm() for b in O.bodies if b.dynamic and b.mask == coupling.MASK_BED])


def max_relative_overlap():
    """Largest overlap r1 + r2 - |x2 - x1| over the smaller diameter, over all real contacts, from
    the positions: a scene just loaded (a settling checkpoint) has no penetration depths until its
    next step."""
    worst = 0.0
    for i in O.interactions:
        if i.isReal:
            b1, b2 = O.bodies[i.id1], O.bodies[i.id2]
            shift = O.cell.hSize * Vector3(*i.cellDist) if O.periodic else Vector3.Zero
            gap = (b2.state.pos + shift - b1.state.pos).norm()
            r1, r2 = b1.shape.radius, b2.shape.radius
            worst = max(worst, (r1 + r2 - gap) / (2.0 * min(r1, r2)))
    return worst


def step_margins(dt):
    """sqrt(m / k) over ``dt`` for every dynamic sphere in contact, k the sum of its contacts' normal and
    shear stiffnesses: how far the step lies below each grain's own time scale of its contacts (docs/physics.md)."""
    k = {}
    for i in O.interactions:
        if i.isReal:
            for end in (i.id1, i.id2):
                k[end] = k.get(end, 0.0) + i.phys.kn + i.phys.ks
    return np.array([(O.bodies[b].state.mass / k[b]) ** 0.5 / dt for b in sorted(k) if O.bodies[b].dynamic])


def coordination(mask):
    """Mean number of real contacts of the dynamic spheres with ``b.mask == mask``."""
    free = {b.id for b in O.bodies if b.dynamic and b.mask == mask}
    ends = [k for i in O.interactions if i.isReal for k in (i.id1, i.id2) if k in free]
    return len(ends) / max(1, len(free))
