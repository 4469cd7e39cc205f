"""Bed surface (both definitions) and the top-layer measure."""
import numpy as np
import pytest

from engines import measures


def test_surface_definitions():
    # four columns 1 x 1; highest tops 3, 2, 2, 1 (radius 0.5)
    x = np.array([0.5, 1.5, 0.5, 1.5, 0.5]); y = np.array([0.5, 0.5, 1.5, 1.5, 0.5])
    z = np.array([2.5, 1.5, 1.5, 0.5, 0.5]); r = np.full(5, 0.5)
    assert measures.bed_surface(x, y, z, r, 2.0, 2.0, "max") == 3.0
    assert measures.bed_surface(x, y, z, r, 2.0, 2.0, "mean_top") == pytest.approx(2.0)
    # periodic positions outside the cell fold back in
    assert measures.bed_surface(x + 2.0, y - 2.0, z, r, 2.0, 2.0, "mean_top") == pytest.approx(2.0)
    with pytest.raises(ValueError, match="surface"):
        measures.bed_surface(x, y, z, r, 2.0, 2.0, "median")


def test_top_layer_takes_centroids_within_two_diameters():
    z = np.array([10.0, 8.5, 7.9, 11.0])
    v = np.array([1.0, 2.0, 100.0, 3.0])
    assert measures.top_layer_mean(z, v, surface=10.0, diameter=0.8) == pytest.approx(2.0)
    assert np.isnan(measures.top_layer_mean(z, v, surface=20.0, diameter=0.8))


def test_net_crossings_count_each_grain_once_a_period_with_its_sign():
    """Synthetic trajectories in a periodic cell 10 long: one grain crosses x = 10 once, one twice (x = 10 and
    20), one goes through and comes back, one goes upstream through x = 0, one stays."""
    start = np.array([9.0, 8.0, 9.5, 0.5, 3.0])
    path = [start, np.array([10.5, 15.0, 10.2, 0.2, 3.1]), np.array([11.0, 21.0, 9.9, -0.5, 3.2])]
    assert [measures.net_crossings(x, start, 10.0) for x in path[1:]] == [3, 2]    # 1 + 1 + 1, then 1 + 2 + 0 - 1
    assert measures.net_crossings(start, start, 10.0) == 0


def test_einstein_number_of_a_known_flux():
    """100 grains of 0.2 mm through a 1 mm wide plane in 1 s: q = 100 (pi d^3/6) / (W T)."""
    d, g1 = 2e-4, 1.65 * 9.81
    q = 100 * np.pi * d ** 3 / 6 / (1e-3 * 1.0)
    assert measures.einstein_number(100, np.pi * d ** 3 / 6, 1e-3, 1.0, d, g1) == pytest.approx(q / np.sqrt(g1 * d ** 3))


def test_particle_flux_of_uniform_motion_is_the_solid_fraction_times_the_speed():
    """A layer of grains all moving at U in a cell of plan area A: q = (total grain volume / A) U."""
    r, u, area = np.full(50, 1e-4), np.full(50, 0.02), 2e-6
    assert measures.particle_flux(u, r, area) == pytest.approx(50 * 4 / 3 * np.pi * 1e-12 * 0.02 / area)
    assert measures.particle_flux(-u, r, area) == -measures.particle_flux(u, r, area)
    assert measures.particle_flux(np.zeros(50), r, area) == 0.0


def test_particle_flux_averaged_over_time_is_the_flux_through_a_plane():
    """Synthetic trajectories of grains of mixed sizes at constant speeds in a periodic cell (L x W): the time
    mean of the cell-averaged flux equals the volume that crossed one plane over W T, to within one grain a
    crossing (the count is whole)."""
    rng = np.random.default_rng(3)
    length, width, seconds = 1e-2, 5e-3, 40.0
    r, u, x0 = rng.uniform(8e-5, 1.2e-4, 300), rng.exponential(2e-3, 300), rng.uniform(0, length, 300)
    q = measures.particle_flux(u, r, length * width)
    x = x0 + u * seconds
    crossed_volume = np.sum(4 / 3 * np.pi * r ** 3 * (np.floor(x / length) - np.floor(x0 / length)))
    assert crossed_volume / (width * seconds) == pytest.approx(q, rel=0.03)
    assert measures.einstein_flux(q, 2e-4, 1.65 * 9.81) == pytest.approx(q / np.sqrt(1.65 * 9.81 * 8e-12))
