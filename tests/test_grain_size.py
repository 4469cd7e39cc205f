"""Another sand than the cases' (run column d_mm) or another fluid (nu_mm2_s): a case's densities with other grains
or a more viscous fluid, a bed of their own, and the grain size and viscosity through the bed's command line."""
import pytest

from engines import units
from store import params
from store.paths import bed_folder
from studies import pipeline


def test_a_grain_diameter_keeps_the_cases_densities_fluid_and_friction_velocity():
    own, smaller = units.case(2), units.case(2, d=1e-4)
    assert (smaller.d, smaller.u_star, smaller.rho_grain, smaller.nu) == (1e-4, own.u_star, own.rho_grain, own.nu)
    assert smaller.shields == pytest.approx(1.5 * own.shields) and smaller.d_plus == pytest.approx(own.d_plus / 1.5)
    assert units.case(2, "d_plus", d=1e-4).d_plus == pytest.approx(units.TABLE1[2].d_plus)


def test_a_run_of_other_grains_has_its_case_and_a_bed_of_its_own_named_after_them():
    values = params.check(dict(case=2, d_mm=0.1, u_star=0.009, iter_period=30))   # finer grains respond faster
    assert params.run_case(values).d == 1e-4
    bed = pipeline.bed_of(dict(preset="shields", case=2, seed=3, u_star=0.009, d_mm=0.1))
    assert bed_folder("r", *bed).endswith("shields/beds/case2_d0.1mm_ustar0.009_seed3")
    command = pipeline.bed_command(bed, "r")
    assert command[command.index("--d-mm") + 1] == "0.1" and "--d-mm" not in pipeline.bed_command(bed[:5] + (0.0,) + bed[6:])


@pytest.mark.parametrize("d_mm", [0.01, 2.0, -0.1])
def test_a_grain_diameter_outside_its_range_is_refused_naming_the_field(d_mm):
    with pytest.raises(ValueError, match=r"d_mm: .* not allowed \(0, or 0.05 <= d_mm <= 1\)"):
        params.check(dict(d_mm=d_mm))


def test_a_viscosity_scales_the_wall_units_and_gives_its_fluids_runs_a_bed_of_their_own():
    own, viscous = units.case(5), units.case(5, nu=2e-6)
    assert viscous.length == pytest.approx(2 * own.length) and viscous.d_plus == pytest.approx(own.d_plus / 2)
    assert viscous.shields == own.shields and units.case(5, "d_plus", nu=2e-6).d_plus == pytest.approx(units.TABLE1[5].d_plus)
    assert params.run_case(params.check(dict(case=5, nu_mm2_s=2.0))).nu == 2e-6
    bed = pipeline.bed_of(dict(preset="shields", case=5, seed=1, u_star=0.03, d_mm=0.4, nu_mm2_s=2.5))
    assert bed_folder("r", *bed).endswith("shields/beds/case5_d0.4mm_nu2.5_ustar0.03_seed1")
    command = pipeline.bed_command(bed, "r")
    assert command[command.index("--nu-mm2-s") + 1] == "2.5" and "--nu-mm2-s" not in pipeline.bed_command(bed[:6] + (0.0,))


@pytest.mark.parametrize("nu", [0.01, 2000.0, -1.0])
def test_a_viscosity_outside_its_range_is_refused_naming_the_field(nu):
    with pytest.raises(ValueError, match=r"nu_mm2_s: .* not allowed \(0, or 0.1 <= nu_mm2_s <= 1000\)"):
        params.check(dict(nu_mm2_s=nu))
