"""docs/physics.md's drag response times and refresh limits are the code's: the page quotes them, and
this test says when the code or the cases no longer give them. The response time itself is checked
against its analytic limit: an isolated sphere in Stokes flow relaxes in m / (3 pi mu d) divided by
Di Felice's f (Eq. 10 at Re = 0)."""
import os
import re

import numpy as np

from engines import forces, units
from store import params

PAGE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "docs", "physics.md")


def page():
    return " ".join(open(PAGE).read().split())


def fluid(case):
    return forces.Fluid(case.rho_fluid, case.rho_fluid * case.nu)


def test_an_isolated_spheres_response_time_is_stokes_over_the_crowding_factor():
    c = units.case(5)
    mass = c.rho_grain * np.pi * c.d ** 3 / 6
    stokes = mass / (3 * np.pi * c.rho_fluid * c.nu * c.d)
    for eps in (1.0, 0.58, 0.36):
        f = forces.drag_factor(eps, 0.0, c.d, fluid(c), "difelice")
        assert np.isclose(forces.drag_response_time(c.d, c.rho_grain, eps, fluid(c)), stokes / f, rtol=1e-12)
    assert forces.drag_response_time(c.d, c.rho_grain, 0.36, fluid(c)) < forces.drag_response_time(
        c.d, c.rho_grain, 0.58, fluid(c)) < forces.drag_response_time(c.d, c.rho_grain, 1.0, fluid(c))


def test_the_physics_pages_drag_response_times_are_the_codes():
    found = re.search(r"the drag response time m/\(3 pi mu d f\) of a Case 5 grain is about ([\d.]+) ms = ([\d.]+) t\+ "
                      r"isolated, ([\d.]+) t\+ in a bed at phi = ([\d.]+) \(f = (\d+)\) and ([\d.]+) t\+ at random close "
                      r"packing \(phi = ([\d.]+), f = (\d+)\)", page())
    assert found, "docs/physics.md no longer states the drag response times"
    ms, iso, loose, phi_loose, f_loose, packed, phi_packed, f_packed = (float(v) for v in found.groups())
    c = units.case(5)
    tau = lambda phi: forces.drag_response_time(c.d, c.rho_grain, 1 - phi, fluid(c))
    assert [ms, iso] == [round(tau(0.0) * 1e3, 1), round(tau(0.0) / c.time, 2)]
    assert [loose, packed] == [round(tau(phi_loose) / c.time, 3), round(tau(phi_packed) / c.time, 3)]
    assert phi_packed == params.PHI_MAX
    assert [f_loose, f_packed] == [round(float(forces.drag_factor(1 - phi, 0.0, c.d, fluid(c), "difelice")))
                                   for phi in (phi_loose, phi_packed)]


def test_the_physics_pages_refresh_limits_are_the_codes():
    found = re.search(r"refresh <= drag response time in a bed at phi = ([\d.]+): (\d+)-(\d+) steps by case", page())
    assert found, "docs/physics.md no longer states the refresh's stability limits"
    limits = [params.max_iter_period(units.case(k)) for k in units.TABLE1]
    assert float(found.group(1)) == params.PHI_MAX
    assert [int(found.group(2)), int(found.group(3))] == [min(limits), max(limits)]
    assert min(limits) > 50                      # the default refresh (50 steps) is stable in every case
