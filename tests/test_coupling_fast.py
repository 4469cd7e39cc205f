"""The coupling's fast read/write path gives exactly the forces of a straightforward refresh."""
import numpy as np
import pytest

from engines import concentration, coupling, forces, profile, units
from tests import yade_env  # noqa: F401
from yade import O
from yade_scripts import flow, scene
from store.paths import bed_folder

pytestmark = pytest.mark.yade   # starts YADE

CASE = units.case(5)


def straightforward(c):
    """The refresh written plainly: every body's Vector3s read one by one, the same physics."""
    p = c.params
    bodies = [O.bodies[i] for i in c.ids]
    z = np.array([b.state.pos[2] for b in bodies])
    vel = np.array([[b.state.vel[k] for k in range(3)] for b in bodies])
    spin = np.array([[b.state.angVel[k] for k in range(3)] for b in bodies])
    d = np.array([2 * b.shape.radius for b in bodies])
    allz = np.array([b.state.pos[2] for b in O.bodies])
    allr = np.array([b.shape.radius for b in O.bodies])
    area = O.cell.hSize[0, 0] * O.cell.hSize[1, 1]
    phi = concentration.slice_profile(allz, allr, p.slice_z0, p.slice_dz, p.n_slices, area)
    ramp = profile.ramp((O.time - p.flow_start) / p.time_unit, p.ramp_t_plus, p.ramp_shape)
    u = np.zeros((len(z), 3))
    u[:, 0] = ramp * profile.fluid_velocity(z, p.surface, p.shear_rate, p.penetration)
    vort = ramp * profile.vorticity(z, p.surface, p.shear_rate, p.penetration)
    return forces.fluid_forces(vel, spin, d, u, vort, concentration.sample(phi, z, p.slice_z0, p.slice_dz),
                               forces.Fluid(p.rho_fluid, p.mu), p.gravity, p.drag_law, p.lift)


def test_fast_refresh_equals_straightforward_refresh_on_a_moving_bed(smoke_study):
    bed = flow.load_bed(bed_folder(smoke_study.root, "smoke", 5, 1), CASE)
    flow.fix_bottom_row(bed, CASE.d)
    flow.install(CASE, bed, bed["surface_m"]["max"], 3.6, 50, ramp_t_plus=2.0)
    scene.advance(2500)                                   # the top of the bed is moving now
    c = coupling.current()
    c.refresh()
    applied_f = np.array([[O.forces.permF(i)[k] for k in range(3)] for i in c.ids])
    applied_t = np.array([[O.forces.permT(i)[k] for k in range(3)] for i in c.ids])
    force, torque = straightforward(c)
    assert np.abs(force[:, 0]).max() > 0 and np.abs([b.state.vel[0] for b in O.bodies if b.dynamic]).max() > 0
    np.testing.assert_allclose(applied_f, force, rtol=1e-13, atol=1e-22)
    np.testing.assert_allclose(applied_t, torque, rtol=1e-13, atol=1e-26)
