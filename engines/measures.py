"""What the paper measures, as pure functions of sphere arrays (heights in m).

Bed surface (the paper gives two definitions, see docs/physics.md):
- ``max``: the maximum particle height, i.e. the highest sphere top (Problem set-up
  section: what the paper's computations used; the default);
- ``mean_top``: the mean, over columns one diameter wide, of the highest sphere top in
  each column ("the average value of the topmost point on the set of uppermost
  particles", Theory section).
"""
import numpy as np

SURFACE_METHODS = ("max", "mean_top")
TOP_LAYER_DEPTH = 2.0   # the paper's top layer: centroids within 2 d of the surface


def bed_surface(x, y, z, radius, length, width, method="max", column=None):
    """Height of the bed surface by the named definition."""
    top = np.asarray(z) + radius
    if method == "max":
        return float(top.max())
    if method != "mean_top":
        raise ValueError(f"surface: {method!r} not allowed (allowed: {', '.join(SURFACE_METHODS)})")
    return float(column_tops(x, y, z, radius, length, width, column).mean())


def column_tops(x, y, z, radius, length, width, column=None):
    """The highest sphere top of each column of the cell (squares of side ``column``, default
    the largest diameter, fitted to the periodic cell), for the columns holding a sphere; the
    mean is the "mean_top" surface, the maximum the "max" surface."""
    top = np.asarray(z) + radius
    column = column or 2.0 * float(np.max(radius))
    nx, ny = (max(1, int(np.floor(side / column * (1 + 1e-9)))) for side in (length, width))   # 10 d / d is 10
    ix = (np.floor(np.mod(x, length) / length * nx).astype(int)) % nx
    iy = (np.floor(np.mod(y, width) / width * ny).astype(int)) % ny
    highest = np.full(nx * ny, -np.inf)
    np.maximum.at(highest, ix * ny + iy, top)
    return highest[np.isfinite(highest)]


def net_crossings(x, x_start, length):
    """Net number of grains that crossed the planes x = k ``length`` (one plane of a periodic cell, seen
    once a period) since their positions ``x_start``: sum of floor(x / L) - floor(x_start / L), positions
    unwrapped (YADE leaves them so). A grain that went downstream through the plane and back counts 0."""
    x, x_start = np.asarray(x, dtype=float), np.asarray(x_start, dtype=float)
    return int(np.sum(np.floor(x / length) - np.floor(x_start / length)))


def einstein_number(crossings, grain_volume, width, seconds, d, submerged_gravity):
    """q* = q / sqrt((s - 1) g d^3), q = crossings V / (W T) the volumetric flux per unit width (m^2/s);
    ``submerged_gravity`` = (s - 1) g."""
    return einstein_flux(crossings * grain_volume / (width * seconds), d, submerged_gravity)


def particle_flux(vx, radius, area):
    """The depth-integrated volumetric particle flux per unit width, q = sum_i V_i u_i / (L_x L_y) (m^2/s), of
    spheres of radii ``radius`` and streamwise velocities ``vx`` in a periodic cell of plan area ``area``: the
    mean over the cell of the solid volume flux integrated over the depth, as DEM bedload studies define it
    (Maurin et al. 2015); its time mean is the crossing rate of ``net_crossings`` times a grain's volume over the width)."""
    return float(np.sum(4.0 / 3.0 * np.pi * np.asarray(radius, dtype=float) ** 3 * np.asarray(vx, dtype=float)) / area)


def einstein_flux(q, d, submerged_gravity):
    """q* = q / sqrt((s - 1) g d^3) of a flux per unit width q (m^2/s); ``submerged_gravity`` = (s - 1) g."""
    return q / np.sqrt(submerged_gravity * d ** 3)


def top_layer_mean(z, values, surface, diameter, depth=TOP_LAYER_DEPTH):
    """Mean of ``values`` over spheres whose centroids lie within ``depth`` d of the surface.

    Spheres above the surface (lifted out of the bed) count too; NaN if there are none.
    """
    sel = np.asarray(z) >= surface - depth * diameter
    return float(np.mean(np.asarray(values)[sel])) if sel.any() else float("nan")
