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

from . import concentration, fluid1d, forces, profile, sweeps

TAG = "hydro"
FLUID_TAG = "fluid1d"      # O.tags: the coupled fluid's state (JSON), saved with the scene
MIN_EPS = 0.05             # fluid fraction floor of a fluid cell (a cell nearly filled by one fixed sphere)
STEADY_S = 1e30            # a backward-Euler step this long is F1's steady state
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
    buoyancy: bool = True          # the fluid's hydrostatic push (the paper never names it)
    superficial: bool = False      # the profile is the superficial velocity U; a grain sees U / eps
    sampling: str = "point"        # see engines.concentration.sample
    profile_table: list = None     # [z, u, du/dz] (m, m/s, 1/s) replacing Eq. 9 (e.g. a Brinkman profile)
    fluid_grid: list = None        # [z0, dz, n]: the flow coupled both ways (engines/fluid1d.py) instead
    wall_stress: float = 0.0       # rho u*^2 at the lid (Pa), coupled flow only
    refresh_s: float = 0.0         # the refresh interval (s), coupled flow only
    stress_step: float = 0.0       # the lid's stress lowered by this fraction of its first value every step (coupled
    stress_step_t_plus: float = 50.0   # flow only; engines/profile.py stress_steps): a cessation run; 0: held
    age_fraction: float = 1.0      # the lid's stress this fraction of its own through the ramp and age_t_plus of
    age_t_plus: float = 0.0        # the weaker flow's wall units (coupled flow only; profile.aged_level): 1: no age
    sweeps: dict = None            # engines/sweeps.py's Sweeps record, with u_star and wall_unit (m): events on

    def validate(self):
        if self.drag_law not in forces.DRAG_LAWS:
            raise ValueError(f"drag_law: {self.drag_law!r} not allowed (allowed: {', '.join(forces.DRAG_LAWS)})")
        if self.sampling not in concentration.SAMPLING:
            raise ValueError(f"sampling: {self.sampling!r} not allowed (allowed: {', '.join(concentration.SAMPLING)})")
        if self.ramp_shape not in profile.RAMP_SHAPES:
            raise ValueError(f"ramp_shape: {self.ramp_shape!r} not allowed (allowed: {', '.join(profile.RAMP_SHAPES)})")
        if not self.penetration > 0:
            raise ValueError(f"penetration: {self.penetration!r} must be > 0")
        if self.fluid_grid is not None and not (self.refresh_s > 0 and self.fluid_grid[2] >= 2):
            raise ValueError("fluid_grid: a coupled flow needs refresh_s > 0 and at least 2 cells")
        if self.stress_step and self.fluid_grid is None:
            raise ValueError(f"stress_step: {self.stress_step!r} not allowed without a coupled flow (allowed: 0)")
        if self.age_fraction != 1 and (self.fluid_grid is None or self.stress_step or not 0 < self.age_fraction < 1):
            raise ValueError(f"age_fraction: {self.age_fraction!r} not allowed (allowed: 1, or 0 to 1 with a coupled "
                             "flow held after its age, no stress_step)")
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
        self.grid = fluid1d.Grid(*self.params.fluid_grid) if self.params.fluid_grid is not None else None
        if self.params.sweeps is not None:
            sw = dict(self.params.sweeps)
            self.sweep_scale = (sw.pop("u_star"), sw.pop("wall_unit"))
            self.sweeps = sweeps.Sweeps(**sw)
            self.sweep_events = sweeps.events(self.sweeps)
        if self.grid is not None:
            fz, fr = [b.state.pos[2] for b in fixed], [b.shape.radius for b in fixed]
            self.phi_fixed_cells = self._cells(np.asarray(fz), np.asarray(fr))
            self.state = (json.loads(O.tags[FLUID_TAG]) if FLUID_TAG in O.tags.keys() else
                          dict(U=[0.0] * self.grid.n, extra=[0.0] * self.grid.n, eps=[1.0] * self.grid.n,
                               impulse=dict(wall=0.0, floor=0.0, drag=0.0, extra=0.0, sweep=0.0, steps=0,
                                            momentum0=0.0)))

    def _slices(self, z, radius):
        p = self.params
        area = O.cell.hSize[0, 0] * O.cell.hSize[1, 1]
        return concentration.slice_profile(np.asarray(z), np.asarray(radius), p.slice_z0,
                                           p.slice_dz, p.n_slices, area)

    def _cells(self, z, radius):
        area = O.cell.hSize[0, 0] * O.cell.hSize[1, 1]
        return concentration.slice_profile(z, radius, self.grid.z0, self.grid.dz, self.grid.n, area)

    def is_current(self):
        """False once O has been reset or loaded (cached states then belong to another scene)."""
        if O.tags[TAG] != self.tag or len(O.bodies) != self.n_bodies:
            return False
        return self.probe is None or O.bodies[self.probe[0]].state == self.probe[1]

    def _coordinates(self, axis):
        """One coordinate of every free sphere: in one C++ call for every body where body ids
        are their indices, else state by state."""
        if self.all_ids_in_order:
            return np.asarray(coordsAndDisplacements(axis)[0])[self.index]
        return np.array([s.pos[axis] for s in self.states])

    def read_states(self):
        """(z, vel, spin) of the free spheres as arrays: (N,), (N, 3), (N, 3); velocities and
        spins through vectors()."""
        return self._coordinates(2), vectors(self.states, "vel"), vectors(self.states, "angVel")

    def read_y(self):
        """Spanwise positions of the free spheres (sweep events only)."""
        return self._coordinates(1)

    def lid_stress(self, ahead_s=0.0):
        """The stress at the lid (Pa) ``ahead_s`` from now: rho u*^2, ramped and lowered step by step."""
        p = self.params
        t_plus = (O.time + ahead_s - p.flow_start) / p.time_unit
        return p.wall_stress * float(profile.ramp(t_plus, p.ramp_t_plus, p.ramp_shape)) * self.stress_level(t_plus)

    def stress_level(self, t_plus):
        """The lid stress's factor at t+ (ramp apart): a cessation run's steps, a bed-age run's weaker flow first."""
        p = self.params
        return float(profile.stress_steps(t_plus, p.ramp_t_plus, p.stress_step, p.stress_step_t_plus)) * \
            float(profile.aged_level(t_plus, p.ramp_t_plus, p.age_fraction, p.age_t_plus))

    def ramp_factor(self):
        p = self.params
        return float(profile.ramp((O.time - p.flow_start) / p.time_unit, p.ramp_t_plus, p.ramp_shape))

    def fluid_at(self, z, y=None):
        """Ramped fluid velocity (N, 3) and vorticity (N, 3) at heights z (and, with sweep events
        on, spanwise positions y)."""
        p = self.params
        factor = self.ramp_factor()
        if p.sampling == "slice":
            z = concentration.centre_of_slice(z, p.slice_z0, p.slice_dz)
        speed, shear = prescribed(p, z)
        u, vort = np.zeros((len(z), 3)), np.zeros((len(z), 3))
        u[:, 0], vort[:, 1] = factor * speed, factor * shear
        if p.sweeps is not None and y is not None:
            self._add_sweeps(u, vort, z, y, speed, shear, factor, prescribed(p, [self._sweep_top()])[0][0])
        return u, vort

    def _sweep_top(self):
        """The top of the viscous layer, where a sweep's excess has its full amplitude (m)."""
        return self.params.surface + self.sweeps.layer_plus * self.sweep_scale[1]

    def _add_sweeps(self, u, vort, z, y, speed, shear, factor, base):
        """engines/sweeps.py's events on the run's own profile (speed, shear; ``base`` its speed at
        the top of the viscous layer): the excess follows the profile's shape below the top of the
        viscous layer, so it enters the bed as the profile does."""
        p, (u_star, wall) = self.params, self.sweep_scale
        t_plus = (O.time - p.flow_start) / p.time_unit
        below = z < self._sweep_top()
        du, dw, dshear = sweeps.excess(self.sweeps, *self.sweep_events, t_plus, np.asarray(y) / wall,
                                       np.where(below, speed / base, 1.0), z >= p.surface,
                                       np.where(below, shear / base, 0.0))
        scale = factor * u_star                      # engines/sweeps.py's excess is in u*
        u[:, 0] += scale * du
        u[:, 2] += scale * dw
        vort[:, 1] += scale * dshear

    def fluid_velocity(self, z):
        """The ramped streamwise fluid velocity at heights z now (interstitial, m/s)."""
        if self.grid is None:
            return self.ramp_factor() * prescribed(self.params, z)[0]
        return self._interstitial(np.asarray(z, dtype=float))[0]

    def _interstitial(self, z):
        """u and du/dz of the coupled fluid at heights z, linear in the cells; above the top cell
        the lid's stress continues the profile (clear fluid)."""
        g, U, eps = self.grid, np.asarray(self.state["U"]), np.asarray(self.state["eps"])
        u = U / eps
        du = np.gradient(u, g.dz)
        top = g.centres[-1]
        shear_top = self.lid_stress() / self.params.mu
        above = z > top
        return (np.where(above, u[-1] + shear_top * (z - top), fluid1d.interpolate(g, u, z)),
                np.where(above, shear_top, fluid1d.interpolate(g, du, z)))

    def compute(self, advance=False):
        """Fluid force and torque on the free spheres now, without applying them. A coupled flow
        is stepped over the coming refresh interval first when ``advance`` (refresh does)."""
        p = self.params
        z, vel, spin = self.read_states()
        self.phi = self.phi_fixed + self._slices(z, 0.5 * self.diameter)
        phi_at = concentration.sample(self.phi, z, p.slice_z0, p.slice_dz, p.sampling)
        if self.grid is not None:
            return self._coupled(z, vel, spin, phi_at, advance)
        u, vort = self.fluid_at(z, self.read_y() if p.sweeps is not None else None)
        if p.superficial:
            u, vort = interstitial(u, vort, phi_at)
        return forces.fluid_forces(vel, spin, self.diameter, u, vort, phi_at, self.fluid,
                                   p.gravity, p.drag_law, p.lift, p.expo_rz, p.buoyancy)

    def _coupled(self, z, vel, spin, phi_at, advance):
        """Forces under the coupled flow; with ``advance`` the fluid first takes one implicit step
        (engines/fluid1d.py), receiving exactly the drag the spheres get and, one step late,
        their lift's streamwise part. During the start-up ramp the fluid is F1's steady state over
        the bed at rest (its Brinkman profile), times the ramp: from rest, the lid's stress would
        take the viscous time of the domain, (100 wall units)^2 = 10^4 t+, to reach the bed."""
        p, g = self.params, self.grid
        eps_i = 1.0 - phi_at
        u_now = np.zeros_like(vel)
        speed_now, shear_now = self._interstitial(z)
        u_now[:, 0] = speed_now
        sweep = self._coupled_sweeps(z, speed_now, shear_now) if p.sweeps is not None else None
        if sweep is not None:
            u_now += sweep[0]
        rel = vel - u_now
        c = 3.0 * np.pi * p.mu * self.diameter * forces.drag_factor(eps_i, np.sqrt(np.einsum("ij,ij->i", rel, rel)),
                                                                     self.diameter, self.fluid, p.drag_law, p.expo_rz)
        if advance:
            eps = np.maximum(1.0 - self.phi_fixed_cells - self._cells(z, 0.5 * self.diameter), MIN_EPS)
            area = O.cell.hSize[0, 0] * O.cell.hSize[1, 1]
            ramp = float(profile.ramp((O.time + p.refresh_s - p.flow_start) / p.time_unit, p.ramp_t_plus, p.ramp_shape))
            if "steady" not in self.state:           # F1's steady state over the bed at rest, at the first stress
                self.state["steady"] = fluid1d.step(g, np.zeros(g.n), eps, STEADY_S, p.rho_fluid, p.mu,
                                                    p.wall_stress * self.stress_level(0.0), area, z, c,
                                                    np.zeros(len(z))).U.tolist()
            if ramp < 1.0:                           # the start-up: that state, ramped, as a prescribed flow
                self.state.update(U=(ramp * np.asarray(self.state["steady"])).tolist(), eps=eps.tolist())
            else:
                if not self.state["impulse"]["steps"]:   # the ramp's end: its limit, the steady state itself
                    self.state["U"] = self.state["steady"]
                imp = self.state["impulse"]
                self._lower_step(imp)
                st = fluid1d.step(g, np.asarray(self.state["U"]), eps, p.refresh_s, p.rho_fluid, p.mu,
                                  self.lid_stress(p.refresh_s), area, z, c, vel[:, 0], np.asarray(self.state["extra"]))
                if not imp["steps"]:
                    imp["momentum0"] = fluid1d.momentum_per_area(g, np.asarray(self.state["U"]), p.rho_fluid)
                for key, value in (("wall", st.wall_stress), ("floor", st.floor_stress), ("drag", st.drag_per_area),
                                   ("extra", st.extra_per_area)):
                    imp[key] += p.refresh_s * value
                imp["steps"] += 1
                self.state.update(U=st.U.tolist(), eps=eps.tolist())
        u, vort = np.zeros_like(vel), np.zeros_like(vel)
        u[:, 0], vort[:, 1] = self._interstitial(z)
        if advance and ramp >= 1.0:
            u[:, 0] = st.u_grain                         # the velocity the fluid's drag sink used
        if sweep is not None:                            # its momentum comes from outside the 1-D fluid
            u, vort = u + sweep[0], vort + sweep[1]
            if advance and ramp >= 1.0:
                area = O.cell.hSize[0, 0] * O.cell.hSize[1, 1]
                imp["sweep"] = imp.get("sweep", 0.0) + p.refresh_s * float(c @ sweep[0][:, 0]) / area
        rel = vel - u
        force = -c[:, None] * rel
        if p.buoyancy:
            force += forces.buoyancy(self.diameter, self.fluid, p.gravity)
        if p.lift:
            lift = forces.saffman_lift(rel, vort, self.diameter, self.fluid) + \
                forces.magnus_lift(rel, spin, vort, self.diameter, self.fluid)
            force += lift
            if advance and ramp >= 1.0:
                self.state["extra"] = fluid1d.spread(g, z, lift[:, 0]).tolist()
        if advance:
            O.tags[FLUID_TAG] = json.dumps(self.state)
        return force, forces.viscous_torque(spin, vort, self.diameter, self.fluid)

    def _lower_step(self, imp):
        """At a cessation run's step down (or a bed-age run's step up), the whole fluid to the new stress at once:
        its velocity times the ratio of the new level to the last (the steady flow is linear in the stress over a
        bed at rest). Changed from the lid alone, the change would take the domain's viscous time, ~10^4 t+, to
        reach the bed; an experiment sets its flow and waits for it. The momentum so changed is the budget's
        ``rescale_impulse``."""
        p = self.params
        level = self.stress_level((O.time + p.refresh_s - p.flow_start) / p.time_unit)
        last = self.state.get("stress_level", self.stress_level(0.0))
        if level == last:
            return
        before = np.asarray(self.state["U"])
        after = before * (level / last if last > 0 else 0.0)
        imp["rescale"] = imp.get("rescale", 0.0) + fluid1d.momentum_per_area(self.grid, after, p.rho_fluid) - \
            fluid1d.momentum_per_area(self.grid, before, p.rho_fluid)
        self.state.update(U=after.tolist(), stress_level=level)

    def _coupled_sweeps(self, z, speed, shear):
        """(velocity, vorticity) excess (N, 3) of the sweep events on the coupled flow's own
        profile now (``speed``, ``shear`` at z); the drag it adds is not taken from the 1-D fluid
        (a sweep brings momentum from the outer flow, which the 1-D fluid does not hold):
        budget() reports it apart."""
        u, vort = np.zeros((len(z), 3)), np.zeros((len(z), 3))
        base = max(float(self._interstitial(np.array([self._sweep_top()]))[0][0]), np.finfo(float).tiny)  # 0 at rest
        self._add_sweeps(u, vort, z, self.read_y(), speed, shear, self.ramp_factor(), base)
        return u, vort

    def budget(self):
        """The coupled fluid's momentum budget per unit area since the ramp ended (Pa s): its
        momentum change against the impulses of the lid, the floor, the drag and the lift (and of a cessation
        run's steps down, rescale)."""
        imp = self.state["impulse"]
        change = fluid1d.momentum_per_area(self.grid, np.asarray(self.state["U"]), self.params.rho_fluid) \
            - imp["momentum0"]
        supplied = imp["wall"] - imp["floor"] - imp["drag"] - imp["extra"] + imp.get("rescale", 0.0)
        return dict(momentum_change=change, wall_impulse=imp["wall"], floor_impulse=imp["floor"],
                    drag_impulse=imp["drag"], lift_impulse=imp["extra"], refreshes=imp["steps"],
                    sweep_impulse=imp.get("sweep", 0.0), rescale_impulse=imp.get("rescale", 0.0),
                    residual=(change - supplied) / max(abs(imp["wall"]), 1e-300))

    def set_forces(self, advance):
        """Compute the fluid forces now (compute) and set them as permanent forces and torques."""
        set_permanent(self.ids, *self.compute(advance))

    def refresh(self):
        self.set_forces(advance=True)
        factor = self.ramp_factor()
        if self.lid and (factor != self.lid_factor or self.grid is not None):   # constant once the ramp is over
            u_lid = self.fluid_at(self.lid_z)[0][:, 0] if self.grid is None else self.fluid_velocity(self.lid_z)
            for s, u in zip(self.lid, u_lid.tolist()):
                s.vel = (u, 0.0, 0.0)
            self.lid_factor = factor


def interstitial(u, vort, phi):
    """The interstitial velocity and vorticity a grain sees where the profile gives the superficial
    (Darcy) velocity U: U / eps and U' / eps, eps = 1 - phi at the grain (the variation of eps with
    height left out, as the paper's Eq. 3 does for a uniform bed)."""
    eps = (1.0 - np.asarray(phi, dtype=float))[:, None]
    return u / eps, vort / eps


def set_permanent(ids, force, torque):
    """Set (N, 3) force and torque arrays as the permanent forces and torques of N bodies: map() with
    no Python loop; a list converts to Vector3 ~5x faster than Vector3(x, y, z)."""
    deque(map(O.forces.setPermF, ids, force.tolist()), maxlen=0)
    deque(map(O.forces.setPermT, ids, torque.tolist()), maxlen=0)


def vectors_of(getter, items):
    """(N, 3) array of the Vector3 that ``getter`` returns for each of N items.

    Unpacked by Vector3.__getinitargs__ inside map(), with no Python-level loop: 0.7 us a
    vector, against 0.9 us for indexing it three times and 8 us for iterating it."""
    flat = chain.from_iterable(map(Vector3.__getinitargs__, map(getter, items)))
    return np.fromiter(flat, float, 3 * len(items)).reshape(-1, 3)


def vectors(states, attribute):
    """(N, 3) array of one Vector3 attribute of N states."""
    return vectors_of(attrgetter(attribute), states)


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


def refreshed():
    """Whether the scene now in O has a fluid runner that has set its forces at least once."""
    runner = next((e for e in O.engines if isinstance(e, PyRunner) and e.command == COMMAND), None)
    return runner is not None and runner.nDone > 0


def applied():
    """(ids, forces, torques) the fluid runner of the scene now last set on the free spheres, or
    None before its first refresh (or with no runner). YADE does not save permanent forces with a
    scene: a checkpoint keeps these beside it, and ``restore`` sets them again after O.load."""
    if not refreshed():
        return None
    ids = current().ids
    return (np.asarray(ids, dtype=int), vectors_of(O.forces.permF, ids), vectors_of(O.forces.permT, ids))


def restore(ids, force, torque):
    """Set again, after O.load, the fluid forces that ``applied`` read before the save: the scene
    goes on as if it had not been saved (to round-off: a loaded scene sums its contacts in another
    order)."""
    set_permanent(np.asarray(ids).tolist(), np.asarray(force), np.asarray(torque))


def reapply():
    """Set the fluid forces of the scene now in O from its state now, without advancing a coupled
    fluid: for a scene saved without its fluid forces (a checkpoint written before ``applied``
    existed), which would feel no fluid until the runner's next refresh (up to its whole period)."""
    current().set_forces(advance=False)


def runner(params, iter_period=50, label="hydro"):
    """Store ``params`` in O.tags and return the PyRunner that applies them."""
    O.tags[TAG] = json.dumps(asdict(params.validate()))
    return PyRunner(command=COMMAND, iterPeriod=int(iter_period), initRun=True, label=label)


def set_params(**changes):
    """Change coupling parameters of the current scene (e.g. switch the flow on)."""
    params = dict(json.loads(O.tags[TAG]), **changes)
    O.tags[TAG] = json.dumps(asdict(HydroParams(**params).validate()))
