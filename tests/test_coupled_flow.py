"""The flow coupled both ways in a YADE scene (profile='coupled'): the fluid's momentum
changes by exactly the impulses it receives, and its start is the bed's Brinkman profile."""
import os

import numpy as np
import pytest

from engines import coupling, units
from tests import yade_env  # noqa: F401  (YADE importable)
from yade import O
from yade_scripts import flow, scene
from store.paths import bed_folder

pytestmark = pytest.mark.yade   # starts YADE

CASE = units.case(5)
RAMP_T_PLUS = 0.2


def coupled_smoke_run(root, refreshes, iter_period=50, **steps):
    bed = flow.load_bed(bed_folder(root, "smoke", 5, 1), CASE)
    flow.fix_bottom_row(bed, CASE.d)
    hydro = flow.install(CASE, bed, bed["surface_m"]["max"], 3.6, iter_period, profile_kind="coupled",
                         ramp_t_plus=RAMP_T_PLUS, fluid_dz_d=0.25, **steps)
    ramp_steps = int(np.ceil(RAMP_T_PLUS * CASE.time / O.dt))
    scene.advance(ramp_steps + refreshes * iter_period)
    return bed, hydro, coupling.current()


def test_coupled_fluid_momentum_closes_over_refreshes(smoke_study):
    bed, hydro, now = coupled_smoke_run(smoke_study.root, 12)
    budget = now.budget()
    assert budget["refreshes"] >= 10 and abs(budget["residual"]) < 1e-9
    assert budget["drag_impulse"] > 0 and budget["wall_impulse"] > 0
    assert hydro.fluid_grid is not None and hydro.wall_stress == pytest.approx(CASE.rho_fluid * CASE.u_star ** 2)


def test_coupled_flow_starts_from_the_beds_steady_profile_and_shears_at_u_star_above(smoke_study):
    bed, hydro, now = coupled_smoke_run(smoke_study.root, 1)
    z0, dz, n = hydro.fluid_grid
    above = np.linspace(bed["surface_m"]["max"] + 2 * CASE.d, z0 + (n - 1.5) * dz, 20)
    shear = np.diff(now.fluid_velocity(above)) / np.diff(above)
    assert np.allclose(shear, CASE.shear_rate, rtol=1e-3)      # tau = rho u*^2: S = u*^2/nu above the bed
    u0_plus, decay_plus = flow.slip(CASE, bed["surface_m"]["max"])
    assert 0.05 < u0_plus < 10 and 0 < decay_plus < 10


def test_a_cessation_runs_lid_stress_drops_step_by_step_and_the_fluids_momentum_still_closes(smoke_study):
    # 12 refreshes after the ramp, 0.12 t+: steps end 0.025, 0.056, 0.098 and 0.160 t+ after it, so the fourth
    bed, hydro, now = coupled_smoke_run(smoke_study.root, 12, stop_step_theta=0.2 * CASE.shields, stop_step_t_plus=0.025)
    factor = 0.4
    assert hydro.stress_step == pytest.approx(0.2)
    assert now.lid_stress() == pytest.approx(hydro.wall_stress * factor, rel=1e-12)
    z0, dz, n = hydro.fluid_grid
    above = np.linspace(bed["surface_m"]["max"] + 2 * CASE.d, z0 + (n - 1.5) * dz, 20)
    shear = np.diff(now.fluid_velocity(above)) / np.diff(above)
    assert np.allclose(shear, factor * CASE.shear_rate, rtol=1e-3)    # the clear fluid's shear: the lowered stress
    budget = now.budget()
    assert abs(budget["residual"]) < 1e-9
    assert budget["rescale_impulse"] < 0 and budget["wall_impulse"] < 0.8 * budget["refreshes"] * hydro.refresh_s * hydro.wall_stress


@pytest.mark.parametrize("refreshes, factor", [(2, 0.5), (12, 1.0)])
def test_a_bed_age_runs_flow_starts_at_the_weaker_stress_and_steps_up_to_its_own(smoke_study, refreshes, factor):
    # theta_age half the run's: 0.025 t+ of its own u* end 0.05 t+ after the ramp, between 2 and 12 refreshes
    bed, hydro, now = coupled_smoke_run(smoke_study.root, refreshes, age_theta=0.5 * CASE.shields, age_t_plus=0.025)
    assert hydro.age_fraction == pytest.approx(0.5)
    assert now.lid_stress() == pytest.approx(hydro.wall_stress * factor, rel=1e-12)
    z0, dz, n = hydro.fluid_grid
    above = np.linspace(bed["surface_m"]["max"] + 2 * CASE.d, z0 + (n - 1.5) * dz, 20)
    shear = np.diff(now.fluid_velocity(above)) / np.diff(above)
    assert np.allclose(shear, factor * CASE.shear_rate, rtol=1e-3)    # never the full stress before the age ends
    budget = now.budget()
    assert abs(budget["residual"]) < 1e-9
    assert (budget.get("rescale_impulse", 0.0) > 0) == (factor == 1.0)


def permanent_forces(ids):
    """The permanent forces of the scene now: the forces after a step in which only the ForceResetter
    runs (in a scene just loaded that has none, O.forces.permF reads past its end and crashes YADE)."""
    for e in O.engines:
        e.dead = type(e).__name__ != "ForceResetter"
    O.step()
    O.forces.f(0, sync=True)
    return np.array([list(O.forces.f(i)) for i in ids])


@pytest.mark.parametrize("kept", [True, False])
def test_a_restored_checkpoint_has_its_fluid_forces_and_the_fluid_not_advanced(smoke_study, tmp_path, kept):
    """YADE does not save permanent forces: a scene just loaded would feel no fluid until the
    runner's next refresh. A checkpoint keeps them beside its scene and flow.restore_checkpoint sets
    them again, to the bit; one saved without them (before 2026-12-15) gets the forces of its state
    now, from the coupled fluid as it was saved (not stepped again)."""
    bed, _, _ = coupled_smoke_run(smoke_study.root, 3)
    runner = next(e for e in O.engines if e.label == "hydro")
    scene.advance(runner.iterLast + runner.iterPeriod + 1 - O.iter)    # one step past the next refresh
    ids = coupling.current().ids
    before = np.array([list(O.forces.permF(i)) for i in ids])
    recorder = flow.Recorder(CASE, bed["surface_m"]["max"], bed, bed["surface_m"]["mean_top"])
    flow.save_checkpoint(str(tmp_path), 1, recorder)
    if not kept:
        os.remove(os.path.join(flow.latest_checkpoint(str(tmp_path)), scene.FLUID_FORCES))
    fluid = O.tags[coupling.FLUID_TAG]
    flow.restore_checkpoint(flow.latest_checkpoint(str(tmp_path)), recorder)
    after = permanent_forces(ids)
    assert O.tags[coupling.FLUID_TAG] == fluid
    assert np.abs(before[:, 0]).max() > 0                      # drag from the flow, not buoyancy alone
    if kept:
        assert np.array_equal(after, before)
    else:                                                      # one step's motion apart
        np.testing.assert_allclose(after, before, rtol=0, atol=1e-3 * np.abs(before).max())
