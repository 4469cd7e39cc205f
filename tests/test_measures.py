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
