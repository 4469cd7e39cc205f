"""The in-bed velocity profile a bed implies: Brinkman's equation with its measured porosity.

The paper's Eq. 5 with no pressure gradient and effective viscosity mu is u'' = u / B(z),
B the local permeability ("conductance"); for uniform B it gives Eq. 6, u = u0 exp(y/P)
with P = sqrt(B), and matching u' = S above the bed gives u0 = S P (Eq. 7). Here B varies
with the bed's slice concentration phi(z). Two permeabilities (``law``):
- ``drag`` (default, consistent with the flow runs): the fixed-bed limit of this package's
  Eq. 10 drag, B = eps d^2 / (18 phi f(eps)), f the Di Felice factor at Re -> 0 (Eq. 3 with
  f/eps = (mu/B) u);
- ``carman_kozeny``: B = eps^3 d^2 / (180 phi^2).
The equation is linear, so it is integrated upwards from the floor with u = 0, u' = 1
(the growing solution, integrated in its stable direction; adaptive DOP853 at rtol 1e-12
resolves the kinks of phi(z)) and scaled to u' = S at the top.
"""
import numpy as np
from scipy.integrate import solve_ivp

from engines import forces

LAWS = ("drag", "carman_kozeny")


def permeability(phi, d, law="drag", fluid=forces.Fluid()):
    """B (m^2) at concentration phi; infinite where phi = 0."""
    phi = np.asarray(phi, dtype=float)
    eps = 1.0 - phi
    with np.errstate(divide="ignore"):
        if law == "drag":
            return eps * d ** 2 / (18.0 * phi * forces.drag_factor(eps, 0.0, d, fluid, "difelice"))
        if law == "carman_kozeny":
            return eps ** 3 * d ** 2 / (180.0 * phi ** 2)
    raise ValueError(f"permeability: {law!r} not allowed (allowed: {', '.join(LAWS)})")


def solve(z_phi, phi, d, shear_rate, z_bottom, z_top, law="drag", points=2001):
    """(z, u, du/dz) from z_bottom (u = 0) to z_top (du/dz = S), on ``points`` equally spaced
    heights, or on the heights ``points`` if it is an array (include the bed surface there
    to read u0 without interpolation error).

    phi(z) is the slice concentration, linear between the heights ``z_phi`` (constant
    beyond them)."""
    nodes = np.asarray(z_phi, dtype=float)
    inv_b = 1.0 / permeability(phi, d, law)          # 0 where phi = 0

    def rhs(z, y):
        return [y[1], np.interp(z, nodes, inv_b) * y[0]]

    z_out = np.linspace(z_bottom, z_top, points) if np.isscalar(points) else np.unique(np.append(points, z_top))
    sol = solve_ivp(rhs, (z_bottom, z_top), [0.0, 1.0], method="DOP853", t_eval=z_out, rtol=1e-12,
                    atol=1e-14 * (z_top - z_bottom))
    if not sol.success:
        raise RuntimeError(f"brinkman: integration failed: {sol.message}")
    scale = shear_rate / sol.y[1, -1]
    return z_out, sol.y[0] * scale, sol.y[1] * scale


def effective_penetration(z, u, surface, shear_rate):
    """Slip velocity u0 at the surface and the effective P = u0 / S (the paper's Eq. 7);
    u0 is interpolated linearly unless the surface is one of the heights z."""
    u0 = float(np.interp(surface, z, u))
    return u0, u0 / shear_rate
