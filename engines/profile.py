"""The prescribed fluid velocity u(z) x-hat inside and above the bed (paper Eqs. 6, 7, 9).

Axes: x streamwise, y spanwise, z bed-normal (the paper's y). ``surface`` is the bed
surface height z_s; below it the Brinkman solution with no pressure gradient decays over
the penetration depth P, above it the flow is linear with shear rate S. Continuity of u
and du/dz at z_s gives the slip velocity u0 = S P (Eq. 7); in wall units (S+ = 1) this
is Eq. 9: u+ = y+ + P+ above, P+ exp(y+/P+) below.
"""
import numpy as np

RAMP_SHAPES = ("cosine", "linear")
KINDS = ("exponential", "brinkman", "coupled")  # Eq. 9, a tabulated profile (engines/brinkman.py), or the
                                                # flow coupled both ways (engines/fluid1d.py)


def slip_velocity(shear_rate, penetration):
    """Eq. 7: u0 = S P."""
    return shear_rate * penetration


def fluid_velocity(z, surface, shear_rate, penetration):
    """Eqs. 6 and 9: streamwise fluid velocity at heights ``z`` (m/s)."""
    y = np.asarray(z, dtype=float) - surface
    u0 = slip_velocity(shear_rate, penetration)
    inside = u0 * np.exp(np.minimum(y, 0.0) / penetration)
    return np.where(y >= 0.0, shear_rate * y + u0, inside)


def fluid_shear(z, surface, shear_rate, penetration):
    """du/dz of Eq. 9: S above the surface, S exp(y/P) below (1/s)."""
    y = np.asarray(z, dtype=float) - surface
    return shear_rate * np.exp(np.minimum(y, 0.0) / penetration)


def vorticity(z, surface, shear_rate, penetration):
    """Fluid vorticity curl(u x-hat) = (du/dz) y-hat, as an (N, 3) array."""
    shear = fluid_shear(z, surface, shear_rate, penetration)
    out = np.zeros(shear.shape + (3,))
    out[..., 1] = shear
    return out


def ramp(t_plus, duration=20.0, shape="cosine"):
    """Start-up factor in [0, 1] multiplying the whole profile, over 0 < t+ < duration.

    The paper ramps over 0 < t+ < 20 without saying how. ``cosine`` (default),
    (1 - cos(pi t/T))/2, starts and ends with zero acceleration of the fluid, so neither
    end of the ramp gives the bed a jolt; ``linear`` is the simplest alternative.
    """
    if shape not in RAMP_SHAPES:
        raise ValueError(f"ramp_shape: {shape!r} not allowed (allowed: {', '.join(RAMP_SHAPES)})")
    if duration <= 0:
        return np.ones_like(np.asarray(t_plus, dtype=float))
    s = np.clip(np.asarray(t_plus, dtype=float) / duration, 0.0, 1.0)
    return 0.5 * (1.0 - np.cos(np.pi * s)) if shape == "cosine" else s


def step_ends(ramp_t_plus, step_fraction, step_t_plus):
    """The t+ at which each step of a flow lowered step by step ends (a cessation run): the k-th step (k = 0
    from the flow's start, through the ramp) has the stress 1 - k step_fraction of the first and lasts
    step_t_plus / (1 - k step_fraction) t+ of the first u*, that is step_t_plus in the wall units of its own,
    lower, u* (u*^2 is proportional to the stress), as a run at that stress alone would count them. Every step
    whose stress is above 0."""
    count = int(np.floor((1.0 - 1e-12) / step_fraction)) + 1
    return ramp_t_plus + np.cumsum(step_t_plus / (1.0 - step_fraction * np.arange(count)))


def step_index(t_plus, ramp_t_plus, step_fraction, step_t_plus):
    """Which step (step_ends) t+ falls in: 0 through the ramp and the first step; 0 throughout when
    step_fraction = 0 (the flow held)."""
    t = np.asarray(t_plus, dtype=float)
    if step_fraction == 0:
        return np.zeros_like(t)
    ends = step_ends(ramp_t_plus, step_fraction, step_t_plus)
    return np.minimum(np.searchsorted(ends, t, side="right"), len(ends) - 1).astype(float)


def stress_steps(t_plus, ramp_t_plus, step_fraction, step_t_plus):
    """The factor on the lid's stress rho u*^2 of a flow lowered step by step (a cessation run):
    1 - k step_fraction over the k-th step (step_index), so that the Shields number of the k-th step is
    theta_0 (1 - k step_fraction); step_fraction = 0: exactly 1."""
    if step_fraction == 0:
        return np.ones_like(np.asarray(t_plus, dtype=float))
    return 1.0 - step_index(t_plus, ramp_t_plus, step_fraction, step_t_plus) * step_fraction


def age_end(ramp_t_plus, age_fraction, age_t_plus):
    """The t+ at which a bed's ageing under a weaker flow ends: the ramp, then ``age_t_plus`` in the wall units of
    the ageing flow's own u* (u*^2 is proportional to the stress, as in step_ends)."""
    return ramp_t_plus + age_t_plus / age_fraction


def aged_level(t_plus, ramp_t_plus, age_fraction, age_t_plus):
    """The factor on the lid's stress of a run whose bed ages first under a weaker flow (a bed-age run):
    ``age_fraction`` (theta_age / theta) through the ramp and the age (age_end), then 1; age_fraction = 1:
    exactly 1 (no ageing)."""
    t = np.asarray(t_plus, dtype=float)
    if age_fraction == 1:
        return np.ones_like(t)
    return np.where(t < age_end(ramp_t_plus, age_fraction, age_t_plus), age_fraction, 1.0)
