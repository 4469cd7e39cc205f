"""In-bed velocity profiles (paper Figs. 5 and 6): normalisation, slope change, vanishing height.

Heights are measured from the bottom wall: y+ + H+ (y+ from the bed surface, H+ the bed
depth). Fig. 5 normalises height by H+ and the particle velocity by the slip velocity
u0+ = P+ (Eq. 7 with S+ = 1), so that an exponential profile is a straight line on a log
velocity axis.
"""
import numpy as np

VANISH_FRACTION = 0.01   # "nearly vanishes": slice velocity below 1 % of the slip velocity u0+


def heights_plus(run):
    return run.profiles["y_plus"] + run.bed_depth_plus


def normalized(run, column="v_plus_mean"):
    """(height / H+, v+ / u0+) of the slices inside the bed with a defined velocity."""
    h = heights_plus(run) / run.bed_depth_plus
    v = run.profiles[column] / run.p_plus
    keep = np.isfinite(v) & (h > 0) & (h <= 1)
    return h[keep], v[keep]


def slope_change(height, v, floor=0.0):
    """Breakpoint of a two-segment straight-line fit of ln v against height.

    Uses slices with v > ``floor`` (0: every slice that moves forward); returns (height of the break, depth below the surface as a
    fraction of the bed, upper slope, lower slope), the break chosen to minimise the total
    squared residual with at least three slices on each side."""
    keep = v > floor
    h, y = height[keep], np.log(v[keep])
    order = np.argsort(h)
    h, y = h[order], y[order]
    if h.size < 6:
        raise ValueError(f"slope change: {h.size} slices with v > {floor:g}; need at least 6")
    best = None
    for k in range(3, h.size - 2):
        lower, upper = np.polyfit(h[:k], y[:k], 1, full=True), np.polyfit(h[k - 1:], y[k - 1:], 1, full=True)
        sse = sum(float(r[0]) if len(r) else 0.0 for r in (lower[1], upper[1]))
        if best is None or sse < best[0]:
            best = (sse, h[k - 1], upper[0][0], lower[0][0])
    _, h_break, s_up, s_low = best
    return float(h_break), float(1.0 - h_break), float(s_up), float(s_low)


def vanish_height(height_plus, v_plus, u0_plus, fraction=VANISH_FRACTION):
    """Largest height below which every slice moves slower than ``fraction`` u0+ (0 if none)."""
    order = np.argsort(height_plus)
    h, v = height_plus[order], v_plus[order]
    ok = np.isfinite(v)
    h, v = h[ok], v[ok]
    slow = np.abs(v) < fraction * u0_plus
    if not slow[0]:
        return 0.0
    first_fast = np.argmin(slow) if not slow.all() else len(slow)
    return float(h[first_fast - 1])


def leading_heights(run, column="v_plus_mean"):
    """y+ of the bed slices (y+ <= 0) where the particles move at least as fast as the fluid."""
    v, u, y = run.profiles[column], run.profiles["u_plus"], run.profiles["y_plus"]
    keep = np.isfinite(v) & (y <= 0)
    return y[keep & (v >= u)]
