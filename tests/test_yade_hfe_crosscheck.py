"""Cross-check against a peer no one here wrote: YADE's own C++ HydroForceEngine.

On the same spheres and the same prescribed profile, with the HydroForceEngine drag law,
lift off and slice sampling, the force our engine computes for each sphere equals what
HydroForceEngine applies, and so do the slice concentrations."""
import os
import re

import numpy as np
import pytest

from tests import yade_env as Y
from yade import O, pack, utils, Vector3, HydroForceEngine, ForceResetter

from engines import concentration, coupling, profile
from yade_scripts import scene

pytestmark = pytest.mark.yade   # starts YADE

LENGTH, WIDTH, HEIGHT = 6 * Y.D, 5 * Y.D, 20 * Y.D
DZ = Y.D / 3
PAGE = os.path.join(Y.REPO_ROOT, "docs", "physics.md")


def loose_bed(seed=1):
    """Spheres in a 6 d x 5 d x 7 d block with random velocities; a few fixed."""
    O.reset()
    scene.contact_setup(Y.CASE)
    scene.periodic_cell(LENGTH, WIDTH, HEIGHT)
    cloud = pack.SpherePack()
    cloud.makeCloud((0, 0, Y.D), (LENGTH, WIDTH, 8 * Y.D), rMean=Y.D / 2, rRelFuzz=0, num=90,
                    periodic=True, seed=seed)
    rng = np.random.default_rng(seed)
    for centre, r in cloud:
        b = utils.sphere(centre, r, material="grain")
        b.state.vel = Vector3(*rng.normal(0, 0.02, 3))
        O.bodies.append(b)
    for i in range(0, 90, 15):
        O.bodies[i].dynamic = False
    n = int(np.ceil(HEIGHT / DZ))
    params = Y.hydro_params(surface=6 * Y.D, shear_rate=Y.SHEAR, penetration=1.6 * Y.D, slice_z0=0.0,
                            slice_dz=DZ, n_slices=n, drag_law="hfe", lift=False, sampling="slice")
    O.engines = [ForceResetter(), coupling.runner(params)]   # no ForceResetter: setPermF is lost
    return params, n


def hfe_engine(params, n, ids):
    hfe = HydroForceEngine(densFluid=params.rho_fluid, viscoDyn=params.mu, zRef=params.slice_z0,
                           deltaZ=DZ, nCell=n, vCell=LENGTH * WIDTH * DZ, gravity=params.gravity,
                           ids=ids, expoRZ=params.expo_rz, lift=False)
    O.engines = [ForceResetter(), hfe]
    hfe.initialization()
    return hfe


def test_drag_equals_hydroforceengine_to_1e_9():
    params, n = loose_bed()
    ours = coupling.current()
    force, _ = ours.compute()
    assert max(ours.phi) > 0.3                      # a bed, not a dilute cloud
    hfe = hfe_engine(params, n, ours.ids)
    hfe.phiPart = ours.phi.tolist()                 # see the averageProfile tests below
    centres = concentration.slice_centres(params.slice_z0, DZ, n)
    u = profile.fluid_velocity(centres, params.surface, params.shear_rate, params.penetration)
    hfe.vxFluid = [0.0] + u.tolist()                # HydroForceEngine: cell j reads entry j + 1
    scene.advance(1)
    theirs = np.array([[O.forces.f(i)[k] for k in range(3)] for i in ours.ids])
    rel = np.linalg.norm(theirs - force, axis=1) / np.linalg.norm(theirs, axis=1)
    assert rel.max() < 1e-9
    assert len(ours.ids) == 90 - 6                  # fixed spheres are not among those forced


def sphere_heights():
    return np.array([b.state.pos[2] for b in O.bodies]), np.array([b.shape.radius for b in O.bodies])


def test_concentration_equals_hfe_average_profile_for_centres_mid_slice():
    params, n = loose_bed()
    for b in O.bodies:                              # move every centre to the middle of its slice
        p = b.state.pos
        b.state.pos = (p[0], p[1], float(concentration.centre_of_slice(p[2], 0.0, DZ)))
    z, r = sphere_heights()
    ours = concentration.slice_profile(z, r, 0.0, DZ, n, LENGTH * WIDTH)
    hfe = hfe_engine(params, n, [])
    hfe.averageProfile()
    assert np.allclose(hfe.phiPart, ours, rtol=1e-12, atol=1e-15)


def hfe_like_profile(z, r, dz, n, area):
    """averageProfile's arithmetic, written out: for each slice the sphere spans, it takes
    the interval [(n - nPart - 1) dz + delta, (n - nPart) dz + delta] about the centre
    (delta: centre height within its slice), i.e. the slice mirrored about the centre's
    slice, clipped only at -r below and r above, with no check that it still meets the
    sphere (so a slice can even receive a negative volume)."""
    volume = np.zeros(n)
    for zc, rc in zip(z, r):
        home = int(np.floor(zc / dz))
        delta = zc - home * dz
        for cell in range(max(0, int(np.floor((zc - rc) / dz))), min(n - 1, int(np.floor((zc + rc) / dz))) + 1):
            lo = max((cell - home - 1) * dz + delta, -rc)
            hi = min((cell - home) * dz + delta, rc)
            volume[cell] += np.pi * rc ** 2 * (hi - lo + (lo ** 3 - hi ** 3) / (3 * rc ** 2))
    return volume / (area * dz)


def test_hfe_average_profile_mirrors_each_sphere_about_its_slice_centre():
    """YADE 2023.02a's averageProfile misplaces sphere volume (hfe_like_profile).

    Reproducing it exactly shows the difference from our exact profile is that alone. If a
    YADE release fixes it, this test fails: then HFE's profile should equal ours directly."""
    params, n = loose_bed()
    z, r = sphere_heights()
    hfe = hfe_engine(params, n, [])
    hfe.averageProfile()
    area = LENGTH * WIDTH
    assert np.allclose(hfe.phiPart, hfe_like_profile(z, r, DZ, n, area), rtol=1e-12, atol=1e-15)
    exact = concentration.slice_profile(z, r, 0.0, DZ, n, area)
    assert np.abs(np.array(hfe.phiPart) - exact).max() > 0.01
    excess = 100 * (sum(hfe.phiPart) / exact.sum() - 1)    # not even the total is conserved
    quoted = re.search(r"the total is not conserved \(\+([\d.]+) % in the test bed with slices of d/3\)",
                       " ".join(open(PAGE).read().split()))
    assert quoted, "docs/physics.md no longer states averageProfile's excess volume"
    assert abs(excess) > 0.1 and round(excess, 1) == float(quoted.group(1))


def test_fixed_spheres_get_no_fluid_force():
    loose_bed()
    scene.advance(1)
    ids = coupling.current().ids
    fixed = [b.id for b in O.bodies if not b.dynamic]
    assert fixed and not set(fixed) & set(ids)
    assert all(O.forces.permF(i).norm() == 0 for i in fixed if i < max(ids))
    assert all(O.forces.permF(i).norm() > 0 for i in ids)
