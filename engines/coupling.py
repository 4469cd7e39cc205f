"""The PyRunner that applies engines.forces to every free sphere of a YADE scene.

Usage (in a scene script)::

    from engines import coupling
    O.engines = [..., coupling.runner(params, iter_period=50), NewtonIntegrator(...)]

Every ``iter_period`` steps the runner reads the states of the free spheres, computes the
slice concentration, samples the prescribed profile and sets permanent forces and torques
(``O.forces.setPermF/setPermT``), which act until the next refresh. The parameters live in
``O.tags['hydro']`` (JSON), so a scene saved with ``O.save`` and loaded in a fresh process
rebuilds its coupling on the first call; permanent forces are not saved by YADE, so a
loaded scene gets them back at that call. Fixed spheres (floor, fixed bottom row, lid) get
no fluid force; lid spheres are moved with the fluid velocity at their height.

This is the only module of ``engines`` that imports YADE (through engines.yade_boot).
"""
import json
from collections import deque
from dataclasses import dataclass, asdict, field
from itertools import chain
from operator import attrgetter

import numpy as np

from . import yade_boot  # noqa: F401  (makes YADE importable, one thread by default)
from yade import O, PyRunner, Vector3
from yade._utils import coordsAndDisplacements

from . import concentration, forces, profile

TAG = "hydro"
COMMAND = "import engines.coupling as _hc; _hc.refresh()"
FLOOR_BIT, LID_BIT = 2, 4                        # Body.mask bits marking floor and lid spheres
MASK_BED, MASK_FLOOR, MASK_LID = 1, 1 | FLOOR_BIT, 1 | LID_BIT   # all share bit 1, so all collide


@dataclass
class HydroParams:
    """Everything the coupling needs; SI units. ``shear_rate = 0`` is quiescent fluid."""
    surface: float                 # bed surface height z_s, m
    shear_rate: float              # S, 1/s
    penetration: float             # P, m
    slice_z0: float                # bottom of the concentration slices, m
    slice_dz: float                # slice thickness, m
    n_slices: int
    time_unit: float = 1.0         # nu/u*^2, s: t+ = (O.time - flow_start) / time_unit
    flow_start: float = 0.0        # O.time at which the ramp starts, s
    ramp_t_plus: float = 20.0      # ramp duration in t+ (paper: 0 < t+ < 20)
    ramp_shape: str = "cosine"
    rho_fluid: float = 1000.0
    mu: float = 1.0e-3
    gravity: list = field(default_factory=lambda: [0.0, 0.0, -9.81])
    drag_law: str = "difelice"
    expo_rz: float = forces.EXPO_RZ
    lift: bool = True
    sampling: str = "point"        # see engines.concentration.sample
    profile_table: list = None     # [z, u, du/dz] (m, m/s, 1/s) replacing Eq. 9 (e.g. a Brinkman profile)

    def validate(self):
        if self.drag_law not in forces.DRAG_LAWS:
            raise ValueError(f"drag_law: {self.drag_law!r} not allowed (allowed: {', '.join(forces.DRAG_LAWS)})")
        if self.sampling not in concentration.SAMPLING:
            raise ValueError(f"sampling: {self.sampling!r} not allowed (allowed: {', '.join(concentration.SAMPLING)})")
        if self.ramp_shape not in profile.RAMP_SHAPES:
            raise ValueError(f"ramp_shape: {self.ramp_shape!r} not allowed (allowed: {', '.join(profile.RAMP_SHAPES)})")
        if not self.penetration > 0:
            raise ValueError(f"penetration: {self.penetration!r} must be > 0")
        return self


class Coupling:
    """The coupling of one loaded scene: cached body lists, refreshed in place."""

    def __init__(self, params):
        self.params = params.validate()
        self.fluid = forces.Fluid(params.rho_fluid, params.mu)
        self.tag = O.tags[TAG]
        self.n_bodies = len(O.bodies)
        spheres = [b for b in O.bodies if b.shape.__class__.__name__ == "Sphere"]
        is_free = [b.dynamic and not b.mask & LID_BIT for b in spheres]
        free = [b for b, f in zip(spheres, is_free) if f]
        fixed = [b for b, f in zip(spheres, is_free) if not f]
        self.ids = [b.id for b in free]
        self.index = np.array(self.ids, dtype=int)
        self.all_ids_in_order = [b.id for b in O.bodies] == list(range(len(O.bodies)))
        self.states = [b.state for b in free]
        self.diameter = np.array([2.0 * b.shape.radius for b in free])
        self.lid = [b.state for b in spheres if b.mask & LID_BIT]
        self.lid_z = np.array([s.pos[2] for s in self.lid])
        self.phi_fixed = self._slices([b.state.pos[2] for b in fixed], [b.shape.radius for b in fixed])
        self.probe = (self.ids[0], self.states[0]) if self.ids else None
        self.phi = self.phi_fixed
        self.lid_factor = None                  # ramp factor the lid velocities were last set for

    def _slices(self, z, radius):
        p = self.params
        area = O.cell.hSize[0, 0] * O.cell.hSize[1, 1]
        return concentration.slice_profile(np.asarray(z), np.asarray(radius), p.slice_z0,
                                           p.slice_dz, p.n_slices, area)

    def is_current(self):
        """False once O has been reset or loaded (cached states then belong to another scene)."""
        if O.tags[TAG] != self.tag or len(O.bodies) != self.n_bodies:
            return False
        return self.probe is None or O.bodies[self.probe[0]].state == self.probe[1]

    def read_states(self):
        """(z, vel, spin) of the free spheres as arrays: (N,), (N, 3), (N, 3).

        Heights come in one C++ call for every body; velocities and spins through vectors()."""
        if self.all_ids_in_order:
            z = np.asarray(coordsAndDisplacements(2)[0])[self.index]
        else:
            z = np.array([s.pos[2] for s in self.states])
        return z, vectors(self.states, "vel"), vectors(self.states, "angVel")

    def ramp_factor(self):
        p = self.params
        return float(profile.ramp((O.time - p.flow_start) / p.time_unit, p.ramp_t_plus, p.ramp_shape))

    def fluid_at(self, z):
        """Ramped fluid velocity (N, 3) and vorticity (N, 3) at heights z."""
        p = self.params
        factor = self.ramp_factor()
        if p.sampling == "slice":
            z = concentration.centre_of_slice(z, p.slice_z0, p.slice_dz)
        speed, shear = prescribed(p, z)
        u, vort = np.zeros((len(z), 3)), np.zeros((len(z), 3))
        u[:, 0], vort[:, 1] = factor * speed, factor * shear
        return u, vort

    def compute(self):
        """Fluid force and torque on the free spheres now, without applying them."""
        p = self.params
        z, vel, spin = self.read_states()
        self.phi = self.phi_fixed + self._slices(z, 0.5 * self.diameter)
        phi_at = concentration.sample(self.phi, z, p.slice_z0, p.slice_dz, p.sampling)
        u, vort = self.fluid_at(z)
        return forces.fluid_forces(vel, spin, self.diameter, u, vort, phi_at, self.fluid,
                                   p.gravity, p.drag_law, p.lift, p.expo_rz)

    def refresh(self):
        force, torque = self.compute()
        # map() with no Python loop; a list converts to Vector3 ~5x faster than Vector3(x, y, z)
        deque(map(O.forces.setPermF, self.ids, force.tolist()), maxlen=0)
        deque(map(O.forces.setPermT, self.ids, torque.tolist()), maxlen=0)
        factor = self.ramp_factor()
        if self.lid and factor != self.lid_factor:     # constant once the ramp is over
            u_lid, _ = self.fluid_at(self.lid_z)
            for s, u in zip(self.lid, u_lid[:, 0].tolist()):
                s.vel = (u, 0.0, 0.0)
            self.lid_factor = factor


def vectors(states, attribute):
    """(N, 3) array of one Vector3 attribute of N states.

    Unpacked by Vector3.__getinitargs__ inside map(), with no Python-level loop: 0.7 us a
    vector, against 0.9 us for indexing it three times and 8 us for iterating it."""
    flat = chain.from_iterable(map(Vector3.__getinitargs__, map(attrgetter(attribute), states)))
    return np.fromiter(flat, float, 3 * len(states)).reshape(-1, 3)


def prescribed(params, z):
    """Full-strength fluid velocity u(z) and shear du/dz of a coupling's profile.

    Eq. 9 unless the parameters carry a ``profile_table``: then linear interpolation in the
    table, u = 0 below it and u' = S above it."""
    z = np.asarray(z, dtype=float)
    if params.profile_table is None:
        return (profile.fluid_velocity(z, params.surface, params.shear_rate, params.penetration),
                profile.fluid_shear(z, params.surface, params.shear_rate, params.penetration))
    tz, tu, tdu = (np.asarray(c, dtype=float) for c in params.profile_table)
    above = z > tz[-1]
    u = np.where(above, tu[-1] + params.shear_rate * (z - tz[-1]), np.interp(z, tz, tu, left=0.0))
    return u, np.where(above, params.shear_rate, np.interp(z, tz, tdu, left=0.0))


_current = None


def current():
    """The coupling of the scene now in O, rebuilt from O.tags after a reset or load."""
    global _current
    if _current is None or not _current.is_current():
        _current = Coupling(HydroParams(**json.loads(O.tags[TAG])))
    return _current


def refresh():
    """The PyRunner's command: recompute and apply the fluid forces."""
    current().refresh()


def runner(params, iter_period=50, label="hydro"):
    """Store ``params`` in O.tags and return the PyRunner that applies them."""
    O.tags[TAG] = json.dumps(asdict(params.validate()))
    return PyRunner(command=COMMAND, iterPeriod=int(iter_period), initRun=True, label=label)


def set_params(**changes):
    """Change coupling parameters of the current scene (e.g. switch the flow on)."""
    params = dict(json.loads(O.tags[TAG]), **changes)
    O.tags[TAG] = json.dumps(asdict(HydroParams(**params).validate()))
