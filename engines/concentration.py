"""Particle concentration phi in horizontal slices, from exact sphere-slice volumes.

This is the volume average YADE's HydroForceEngine.averageProfile performs (its
non-point-particle branch): each sphere adds to every slice it crosses the volume of the
part of it between the slice's planes. Slices are [z0 + k dz, z0 + (k+1) dz), k < n.
"""
import numpy as np

SAMPLING = ("point", "slice")


def cap_volume(radius, a, b):
    """Volume of a sphere of ``radius`` between heights a < b relative to its centre.

    pi (r^2 (b - a) - (b^3 - a^3)/3), factored: libm's pow is ~50x slower than a product
    when its argument is exactly +-r, as half of the clipped values are."""
    a = np.minimum(np.maximum(a, -radius), radius)
    b = np.minimum(np.maximum(b, -radius), radius)
    return np.pi * (b - a) * (radius * radius - (a * a + a * b + b * b) / 3.0)


def slice_volumes(z, radius, z0, dz, n, weights=None):
    """Volume of sphere inside each of the ``n`` slices, each sphere's part times its weight.

    z, radius: sphere centre heights and radii (m). Spheres or parts of spheres outside
    [z0, z0 + n dz) are not counted.
    """
    z = np.asarray(z, dtype=float)
    radius = np.broadcast_to(np.asarray(radius, dtype=float), z.shape)
    weights = np.ones_like(z) if weights is None else np.asarray(weights, dtype=float)
    volume = np.zeros(n)
    if z.size == 0:
        return volume
    first = np.floor((z - radius - z0) / dz).astype(int)
    for k in range(int(np.ceil(2.0 * radius.max() / dz)) + 1):
        cell = first + k
        lower = z0 + cell * dz - z
        part = cap_volume(radius, lower, lower + dz)
        ok = (cell >= 0) & (cell < n) & (part > 0.0)
        volume += np.bincount(cell[ok], weights=part[ok] * weights[ok], minlength=n)
    return volume


def slice_profile(z, radius, z0, dz, n, area):
    """Solid fraction of each of the ``n`` slices; ``area``: horizontal cell area (m^2)."""
    return slice_volumes(z, radius, z0, dz, n) / (area * dz)


def slice_average(z, radius, values, z0, dz, n):
    """Volume-weighted mean of ``values`` over the sphere parts in each slice (NaN if empty)."""
    volume = slice_volumes(z, radius, z0, dz, n)
    weighted = slice_volumes(z, radius, z0, dz, n, values)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(volume > 0, weighted / volume, np.nan)


def sample(profile, z, z0, dz, mode="point"):
    """The slice quantity ``profile`` seen at heights ``z``.

    ``point``: linear interpolation between slice centres (constant beyond the end
    slices), a smooth field for the drag law. ``slice``: the value of the slice that
    contains z, as HydroForceEngine does; heights outside the slices get 0.
    """
    if mode not in SAMPLING:
        raise ValueError(f"sampling: {mode!r} not allowed (allowed: {', '.join(SAMPLING)})")
    z = np.asarray(z, dtype=float)
    if mode == "point":
        centres = z0 + (np.arange(len(profile)) + 0.5) * dz
        return np.interp(z, centres, profile)
    cell = np.floor((z - z0) / dz).astype(int)
    inside = (cell >= 0) & (cell < len(profile))
    return np.where(inside, np.asarray(profile)[np.clip(cell, 0, len(profile) - 1)], 0.0)


def slice_centres(z0, dz, n):
    """Heights of the slice centres."""
    return z0 + (np.arange(n) + 0.5) * dz


def centre_of_slice(z, z0, dz):
    """Height of the centre of the slice containing each z."""
    return z0 + (np.floor((np.asarray(z, dtype=float) - z0) / dz) + 0.5) * dz
