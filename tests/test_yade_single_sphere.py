"""The real engine in YADE on one sphere: terminal velocity, spin relaxation, release in a
uniform flow, lift in the shear profile, and survival of O.save/O.load."""
import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import brentq

from tests import yade_env as Y
from yade import O
from yade_scripts import scene

from engines import forces

pytestmark = pytest.mark.yade   # starts YADE

FLUID = forces.Fluid(Y.CASE.rho_fluid, Y.CASE.rho_fluid * Y.CASE.nu)
MASS = Y.CASE.rho_grain * np.pi * Y.D ** 3 / 6
TAU_SPIN = Y.CASE.rho_grain * Y.D ** 2 / (60 * FLUID.mu)


def terminal_velocity(law, buoyancy=True):
    weight = (Y.CASE.rho_grain - buoyancy * Y.CASE.rho_fluid) * Y.CASE.gravity * np.pi * Y.D ** 3 / 6
    excess = lambda v: 3 * np.pi * FLUID.mu * Y.D * forces.drag_factor(1.0, v, Y.D, FLUID, law) * v - weight
    return brentq(excess, 1e-6, 1.0, xtol=1e-14)


@pytest.mark.parametrize("law, buoyancy", [(law, True) for law in forces.DRAG_LAWS] + [("difelice", False)])
def test_sphere_in_still_fluid_reaches_terminal_velocity(law, buoyancy):
    """Every drag law and buoyancy on or off: the isolated grain's terminal velocity, where the drag
    balances its weight (less the displaced fluid's with buoyancy); an isolated grain is in clear fluid,
    so the readings of Di Felice that differ by powers of eps agree here."""
    sid = Y.single_sphere(Y.hydro_params(drag_law=law, buoyancy=buoyancy))
    scene.advance(int(0.08 / O.dt))          # ~20 drag response times
    v = Y.vector(O.bodies[sid].state.vel)
    expected = terminal_velocity(law, buoyancy)
    assert -v[2] == pytest.approx(expected, rel=0.01)
    assert abs(v[0]) + abs(v[1]) < 1e-9


def spin_decay_time(iter_period):
    sid = Y.single_sphere(Y.hydro_params(gravity=[0.0, 0.0, 0.0]), iter_period=iter_period, gravity=0.0)
    O.bodies[sid].state.angVel = (0.0, 100.0, 0.0)
    t, w = [], []
    for _ in range(30):
        scene.advance(10 * iter_period)
        t.append(O.time); w.append(O.bodies[sid].state.angVel[1])
    return -1.0 / np.polyfit(t, np.log(w), 1)[0], iter_period * O.dt


def test_spin_relaxes_with_time_constant_rho_d2_over_60_mu():
    tau, _ = spin_decay_time(10)
    assert tau == pytest.approx(TAU_SPIN, rel=0.01)


def test_spin_relaxation_at_paper_refresh_is_the_explicit_scheme():
    # with the torque held for a refresh interval h, Omega shrinks by (1 - h/tau) per refresh
    tau, h = spin_decay_time(50)
    assert tau == pytest.approx(-h / np.log(1 - h / TAU_SPIN), rel=1e-3)


def test_sphere_held_in_uniform_flow_then_released_reaches_the_fluid_velocity():
    # P = 1 m: u = S P exp(-1e-5) ~ 0.01 m/s, uniform over the sphere's path
    params = Y.hydro_params(shear_rate=0.01, penetration=1.0, surface=1e-5, lift=False, gravity=[0.0, 0.0, 0.0])
    sid = Y.single_sphere(params, gravity=0.0)
    O.bodies[sid].state.blockedDOFs = "xyz"
    scene.advance(500)
    assert O.bodies[sid].state.vel[0] == 0.0
    O.bodies[sid].state.blockedDOFs = ""
    scene.advance(int(0.1 / O.dt))
    u = 0.01 * np.exp(-1e-5)
    assert O.bodies[sid].state.vel[0] == pytest.approx(u, rel=1e-3)


def test_sphere_held_in_shear_profile_feels_saffman_lift():
    p_plus = 3.6
    params = Y.hydro_params(surface=Y.D / 2, shear_rate=Y.SHEAR, penetration=p_plus * Y.CASE.length, lift=True)
    sid = Y.single_sphere(params, pos=(0.05, 0.05, 0.0))
    O.bodies[sid].state.blockedDOFs = "xyz"          # held in place, free to spin up to omega/2
    scene.advance(int(30 * TAU_SPIN / O.dt))
    y = -Y.D / 2
    u = Y.SHEAR * params.penetration * np.exp(y / params.penetration)
    shear = Y.SHEAR * np.exp(y / params.penetration)
    spin = O.bodies[sid].state.angVel[1]
    assert spin == pytest.approx(shear / 2, rel=1e-6)
    lift = O.forces.permF(sid)[2] - FLUID.rho * np.pi * Y.D ** 3 / 6 * Y.CASE.gravity
    assert lift > 0
    assert lift == pytest.approx(1.615 * FLUID.mu * Y.D ** 2 * u * np.sqrt(shear / FLUID.nu), rel=1e-3)
    # and the drag on the held sphere is Eq. 10 at the local fluid velocity
    f = forces.drag_factor(1.0, u, Y.D, FLUID)
    assert O.forces.permF(sid)[0] == pytest.approx(3 * np.pi * FLUID.mu * Y.D * f * u, rel=1e-6)


RESUME = """
import sys, json
from engines import yade_boot
from yade import O
O.load({path!r})
O.run({steps}, True)
print(json.dumps([O.bodies[0].state.pos[2], O.bodies[0].state.vel[2]]))
"""


def test_coupling_survives_save_and_load_into_a_fresh_process(tmp_path):
    Y.single_sphere(Y.hydro_params())
    scene.advance(1000)                       # a multiple of iter_period: the next step refreshes
    path = str(tmp_path / "scene.yade.gz")
    O.save(path)
    scene.advance(2000)
    here = (O.bodies[0].state.pos[2], O.bodies[0].state.vel[2])
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run([sys.executable, "-c", RESUME.format(repo=repo, path=path, steps=2000)],
                         capture_output=True, text=True, check=True).stdout
    there = [float(x) for x in out.strip().splitlines()[-1].strip("[]").split(",")]
    assert there == pytest.approx(here, rel=1e-12)
    assert -there[1] > 0.9 * terminal_velocity("difelice") * (1 - np.exp(-O.time / 0.005))


def test_coupling_rebuilds_after_an_in_process_load(tmp_path):
    from engines import coupling
    Y.single_sphere(Y.hydro_params())
    scene.advance(100)
    before = coupling.current()
    path = str(tmp_path / "s.yade.gz")
    O.save(path); O.load(path)
    assert not before.is_current()
    assert coupling.current() is not before
