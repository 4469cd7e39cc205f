"""Brinkman's equation with variable porosity against the analytic exponential solution."""
import numpy as np
import pytest

from engines import brinkman, forces

D = 2e-4


def test_uniform_bed_gives_the_exponential_of_eq6_and_u0_equal_s_p():
    # given a uniform bed (phi = 0.6 below z = 0) and clear fluid above
    phi0, s = 0.6, 121.0
    p = np.sqrt(brinkman.permeability(phi0, D))
    z_phi = np.array([-40 * p, -1e-12, 1e-12, 10 * p])
    phi = np.array([phi0, phi0, 0.0, 0.0])
    heights = np.linspace(-40 * p, 5 * p, 4501)
    heights[np.argmin(np.abs(heights))] = 0.0           # the surface on the grid
    z, u, du = brinkman.solve(z_phi, phi, D, s, z_bottom=-40 * p, z_top=5 * p, points=heights)
    u0, p_eff = brinkman.effective_penetration(z, u, 0.0, s)
    inside = (z <= 0) & (z >= -10 * p)
    # then the in-bed profile is u0 exp(z/P) to 1e-6, and u0 = S P (Eq. 7)
    assert np.max(np.abs(u[inside] / u0 - np.exp(z[inside] / p))) < 1e-6
    assert u0 == pytest.approx(s * p, rel=1e-6) and p_eff == pytest.approx(p, rel=1e-6)
    above = z > 1e-9
    assert np.allclose(u[above], u0 + s * z[above], rtol=1e-6)


def test_permeabilities():
    # Carman-Kozeny at eps = 0.4: sqrt(B)/d ~ 0.03 (physics notes)
    assert np.sqrt(brinkman.permeability(0.6, D, "carman_kozeny")) / D == pytest.approx(0.0314, abs=5e-4)
    # the drag law's fixed-bed limit: B = eps d^2 / (18 phi f)
    f = forces.di_felice_factor(0.4, 0.0)
    assert brinkman.permeability(0.6, D, "drag") == pytest.approx(0.4 * D ** 2 / (18 * 0.6 * f))
    assert np.isinf(brinkman.permeability(0.0, D))
    with pytest.raises(ValueError, match="permeability"):
        brinkman.permeability(0.5, D, "ergun")


def test_looser_top_layer_lets_the_flow_in_deeper():
    s = 121.0
    z_phi = np.linspace(-20 * D, 2 * D, 45)
    dense = np.where(z_phi < 0, 0.6, 0.0)
    graded = np.clip(0.6 * (-z_phi) / D, 0, 0.6)            # phi falls from 0.6 to 0 over the top d
    results = []
    for phi in (dense, graded):
        z, u, _ = brinkman.solve(z_phi, phi, D, s, -20 * D, 2 * D)
        results.append(brinkman.effective_penetration(z, u, 0.0, s)[1])
    assert results[1] > 2 * results[0]
