"""The run options of the paper's readings: Eq. 9 on a fluid grid, the concentration on cells of the grid,
and Eq. 9 read as the superficial velocity (docs/physics.md, readings)."""
import numpy as np
import pytest

from engines import concentration, coupling, profile, units
from tests import yade_env  # noqa: F401  (YADE importable)
from store import params
from yade_scripts import flow

pytestmark = pytest.mark.yade   # starts YADE

CASE = units.case(5)
BED = dict(bottom_m=CASE.d, lid_z_m=45.5 * CASE.d, slice_dz_m=0.5 * CASE.d, n_slices=96)
SURFACE, P_PLUS = 7.0 * CASE.d, 3.6


def gridded(grid_d):
    p = coupling.HydroParams(surface=SURFACE, shear_rate=CASE.shear_rate, penetration=P_PLUS * CASE.length,
                             slice_z0=0.0, slice_dz=1.0, n_slices=1,
                             profile_table=flow.grid_table(CASE, BED, SURFACE, P_PLUS, grid_d))
    return lambda z: coupling.prescribed(p, z)


def test_eq9_on_a_grid_is_exact_at_the_nodes_and_linear_between():
    u = gridded(2.0)
    nodes = BED["bottom_m"] + 2.0 * CASE.d * np.arange(20)
    exact = profile.fluid_velocity(nodes, SURFACE, CASE.shear_rate, P_PLUS * CASE.length)
    assert np.allclose(u(nodes)[0], exact, rtol=1e-14, atol=0)
    mid = 0.5 * (nodes[:-1] + nodes[1:])
    assert np.allclose(u(mid)[0], 0.5 * (exact[:-1] + exact[1:]), rtol=1e-14)
    # inside the bed the exponential is convex: the grid gives more velocity than Eq. 9 between its nodes
    inside = mid[mid + CASE.d < SURFACE]
    assert np.all(u(inside)[0] > profile.fluid_velocity(inside, SURFACE, CASE.shear_rate, P_PLUS * CASE.length))
    # above the surface Eq. 9 is linear, and so is the grid: no error at all there (past the node above it)
    above = SURFACE + CASE.d * np.array([2.5, 10.0, 30.0])
    assert np.allclose(u(above)[0], profile.fluid_velocity(above, SURFACE, CASE.shear_rate, P_PLUS * CASE.length),
                       rtol=1e-12)


def test_a_finer_grid_converges_to_eq9_at_second_order():
    z = np.linspace(BED["bottom_m"] + 2 * CASE.d, SURFACE - 2 * CASE.d, 3001)   # where Eq. 9 is smooth
    exact = profile.fluid_velocity(z, SURFACE, CASE.shear_rate, P_PLUS * CASE.length)
    err = [np.abs(gridded(h)(z)[0] - exact).mean() for h in (1.0, 0.5)]
    assert err[0] / err[1] == pytest.approx(4.0, rel=0.1)


def test_concentration_cells_tile_the_domain_from_one_below_the_wall():
    assert flow.concentration_cells(CASE, BED) == (-CASE.d, BED["slice_dz_m"], BED["n_slices"])
    z0, dz, n = flow.concentration_cells(CASE, BED, 4.0)
    assert dz == 4.0 * CASE.d and z0 == BED["bottom_m"] - dz and z0 + n * dz > BED["lid_z_m"] + CASE.d
    # a coarse cell averages the surface's jump: the top grains see a fraction between bed and fluid
    z = np.repeat(np.arange(0.5, 6.0) * CASE.d, 50)          # six packed layers, 50 grains each
    area = 50 * CASE.d ** 2
    fine = concentration.sample(concentration.slice_profile(z, CASE.d / 2, -CASE.d, CASE.d / 2, 40, area),
                                [5.5 * CASE.d], -CASE.d, CASE.d / 2)
    coarse = concentration.sample(concentration.slice_profile(z, CASE.d / 2, z0, dz, n, area), [5.5 * CASE.d], z0, dz)
    assert coarse[0] < fine[0]


def test_the_superficial_reading_divides_velocity_and_vorticity_by_eps():
    u = np.array([[0.03, 0.0, 0.0], [0.01, 0.0, 0.0]])
    vort = np.array([[0.0, 121.0, 0.0], [0.0, 50.0, 0.0]])
    ui, wi = coupling.interstitial(u, vort, np.array([0.0, 0.6]))
    assert np.array_equal(ui[0], u[0]) and np.array_equal(wi[0], vort[0])     # clear fluid: unchanged
    assert ui[1, 0] == pytest.approx(0.01 / 0.4) and wi[1, 1] == pytest.approx(50 / 0.4)


def test_the_readings_are_refused_where_they_mean_nothing():
    with pytest.raises(ValueError, match="fluid_grid_d"):
        params.check(dict(profile="coupled", fluid_grid_d=2.0))
    with pytest.raises(ValueError, match="fluid_velocity"):
        params.check(dict(profile="brinkman", fluid_velocity="superficial"))
    with pytest.raises(ValueError, match="conc_cell_d"):
        params.check(dict(conc_cell_d=0.2))
    defaults = params.check({})
    assert (defaults["drag_law"], defaults["buoyancy"], defaults["fluid_velocity"], defaults["conc_cell_d"],
            defaults["fluid_grid_d"]) == ("difelice", 1, "interstitial", 0.0, 0.0)


def test_a_bed_age_is_refused_unless_a_coupled_flow_below_the_runs_theta_holds_it():
    theta = params.run_case(params.check({})).shields
    aged = dict(profile="coupled", age_theta=0.5 * theta)
    assert params.check(aged)["age_theta"] == 0.5 * theta
    for bad in (dict(aged, profile="exponential"), dict(aged, age_theta=theta), dict(aged, stop_step_theta=0.01)):
        with pytest.raises(ValueError, match="^age_theta: .* not allowed"):
            params.check(bad)
    with pytest.raises(ValueError, match="^age_t_plus:"):
        params.check(dict(aged, age_t_plus=0.5))
