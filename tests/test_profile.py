"""Eq. 9: the prescribed profile, its shear and vorticity, and the start-up ramp."""
import numpy as np
import pytest

from engines import profile


@pytest.mark.parametrize("p_plus", [0.36, 1.4, 3.6, 14.2])
def test_wall_units_profile_is_eq9_and_continuous(p_plus):
    # given S+ = 1 (S = 1, lengths in wall units), when evaluated around the surface
    eps = 1e-9
    above, below = profile.fluid_velocity([eps, -eps], 0.0, 1.0, p_plus)
    s_above, s_below = profile.fluid_shear([eps, -eps], 0.0, 1.0, p_plus)
    # then u0+ = P+, and u and du/dz are continuous at y = 0
    assert above == pytest.approx(p_plus, abs=1e-8)
    assert below == pytest.approx(p_plus, abs=1e-8)
    assert s_above == pytest.approx(1.0) and s_below == pytest.approx(1.0, abs=1e-8)
    y = np.array([-2 * p_plus, -p_plus, 5.0])
    assert np.allclose(profile.fluid_velocity(y, 0.0, 1.0, p_plus),
                       [p_plus * np.exp(-2), p_plus * np.exp(-1), 5.0 + p_plus])


def test_dimensional_profile_and_slip_velocity():
    s, p, zs = 121.0, 3.6 * 9.09e-5, 0.002
    assert profile.slip_velocity(s, p) == pytest.approx(0.0396, rel=1e-3)
    z = zs - np.array([p, 2 * p])
    assert np.allclose(profile.fluid_velocity(z, zs, s, p), s * p * np.exp([-1, -2]))
    # the shear is the derivative of the velocity
    zz = np.linspace(zs - 5 * p, zs + 5 * p, 2001)
    num = np.gradient(profile.fluid_velocity(zz, zs, s, p), zz)
    assert np.allclose(num[1:-1], profile.fluid_shear(zz, zs, s, p)[1:-1], rtol=2e-3)


def test_vorticity_is_shear_along_y():
    w = profile.vorticity([0.5, -0.5], 0.0, 2.0, 1.0)
    assert w.shape == (2, 3)
    assert np.allclose(w[:, 0], 0) and np.allclose(w[:, 2], 0)
    assert np.allclose(w[:, 1], [2.0, 2.0 * np.exp(-0.5)])


@pytest.mark.parametrize("shape", profile.RAMP_SHAPES)
def test_ramp_runs_from_zero_to_one_monotonically(shape):
    t = np.linspace(-1, 25, 300)
    r = profile.ramp(t, 20.0, shape)
    assert r[0] == 0.0 and r[-1] == 1.0 and np.all(np.diff(r) >= 0)
    assert profile.ramp(10.0, 20.0, shape) == pytest.approx(0.5)


def test_cosine_ramp_starts_and_ends_without_a_jolt():
    h = 1e-4
    for t in (h, 20 - h):
        slope = (profile.ramp(t + h, 20, "cosine") - profile.ramp(t - h, 20, "cosine")) / (2 * h)
        assert abs(slope) < 1e-4


def test_unknown_ramp_is_refused():
    with pytest.raises(ValueError, match="ramp_shape"):
        profile.ramp(1.0, 20.0, "tanh")


def test_a_cessation_runs_steps_each_last_the_same_t_plus_of_their_own_u_star():
    ends = profile.step_ends(20.0, 0.125, 50.0)
    lengths = np.diff(np.concatenate([[20.0], ends]))
    assert len(ends) == 8 and ends[0] == 70.0                     # the ramp and one step at full stress
    assert np.allclose(lengths * (1 - 0.125 * np.arange(8)), 50.0, rtol=1e-14)   # u*^2 proportional to the stress
    t = np.array([0.0, 69.9, 70.0, ends[1] - 1e-9, ends[1], ends[-2], 1e6])
    assert profile.stress_steps(t, 20.0, 0.125, 50.0).tolist() == [1.0, 1.0, 0.875, 0.875, 0.75, 0.125, 0.125]
    assert len(profile.step_ends(20.0, 1 / 6, 50.0)) == 6          # 1/6 not exact: no step at zero stress


def test_a_flow_held_has_its_stress_factor_exactly_one():
    t = np.linspace(0.0, 500.0, 101)
    assert np.array_equal(profile.stress_steps(t, 20.0, 0.0, 50.0), np.ones_like(t))


def test_a_bed_age_lasts_its_t_plus_in_the_weaker_flows_own_wall_units_then_the_stress_is_the_runs():
    end = profile.age_end(20.0, 0.5, 100.0)
    assert end == 220.0                                          # u*^2 proportional to the stress: 100 / 0.5
    t = np.array([0.0, 20.0, end - 1e-9, end, 1e4])
    assert profile.aged_level(t, 20.0, 0.5, 100.0).tolist() == [0.5, 0.5, 0.5, 1.0, 1.0]
    assert np.array_equal(profile.aged_level(t, 20.0, 1.0, 100.0), np.ones_like(t))   # no age: exactly one
