"""Slice concentration from exact sphere-slice volumes, and slice sampling."""
import numpy as np
import pytest
from scipy.integrate import quad

from engines import concentration as C


def test_slices_of_one_sphere_add_up_to_its_volume():
    r, dz = 1e-4, 0.37e-4
    for zc in (0.0, 0.123e-4, 1.01e-4):
        vol = C.slice_volumes([zc], [r], -5e-4, dz, 40)
        assert vol.sum() == pytest.approx(4 / 3 * np.pi * r ** 3, rel=1e-12)


def test_cap_volume_halves_and_clips():
    r = 2.0
    assert C.cap_volume(r, 0.0, r) == pytest.approx(2 / 3 * np.pi * r ** 3)
    assert C.cap_volume(r, -10.0, 10.0) == pytest.approx(4 / 3 * np.pi * r ** 3)
    assert C.cap_volume(r, 3.0, 4.0) == 0.0


def test_cap_volume_is_the_integral_of_the_cross_sections():
    r = 1.3
    for a, b in ((-1.3, -0.2), (0.3, 1.0), (-0.7, 1.3), (-2.0, 0.4)):
        lo, hi = max(a, -r), min(b, r)
        expected = quad(lambda t: np.pi * (r * r - t * t), lo, hi)[0]
        assert C.cap_volume(np.array([r]), np.array([a]), np.array([b]))[0] == pytest.approx(expected, rel=1e-13)


def test_square_layer_concentration():
    # one sphere per d x d column, slice = whole sphere height: phi = (pi/6 d^3)/(d^2 d)
    d = 1.0
    phi = C.slice_profile(np.zeros(16), np.full(16, 0.5), -0.5, 1.0, 1, area=16 * d * d)
    assert phi[0] == pytest.approx(np.pi / 6)


def test_slice_average_of_a_constant_and_empty_slices():
    z = np.array([0.0, 0.3, 0.5])
    avg = C.slice_average(z, np.full(3, 0.2), np.full(3, 7.0), -0.5, 0.25, 8)
    filled = np.isfinite(avg)
    assert np.allclose(avg[filled], 7.0) and not filled.all()


def test_sampling_modes():
    prof = np.array([0.0, 0.2, 0.4, 0.6])
    assert C.sample(prof, [1.5], 0.0, 1.0, "slice")[0] == 0.2
    assert C.sample(prof, [1.0], 0.0, 1.0, "point")[0] == pytest.approx(0.1)
    assert C.sample(prof, [-1.0, 9.0], 0.0, 1.0, "slice").tolist() == [0.0, 0.0]
    assert C.centre_of_slice([1.2, 2.99], 0.0, 1.0).tolist() == [1.5, 2.5]
    with pytest.raises(ValueError, match="sampling"):
        C.sample(prof, [1.0], 0.0, 1.0, "cubic")
