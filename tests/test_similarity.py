"""Dynamic similarity: two flow runs with the same dimensionless groups (theta, R* = d+, the density ratio,
the contacts' dimensionless stiffness and restitution, t+) but other dimensional d, u* and nu give the same
dimensionless motion.

With g fixed, theta and R* fixed leave one scale free: d -> L d, u* -> L^(1/2) u*, nu -> L^(3/2) nu, and then
the time unit nu/u*^2 -> L^(1/2), the modulus the step implies -> L, every force -> L^3 and every torque ->
L^4. At L = 4 every one of these factors is a power of two, by which a floating-point product or sum
scales exactly; so the scaled run is the run itself, bit for bit, wherever the operations round alike on
scaled operands (every one but the few that take a dimensional number through a rounded function)."""
import numpy as np
import pytest

from engines import coupling, units
from tests import yade_env  # noqa: F401  (YADE importable)
from store.paths import bed_folder
from yade import O, Matrix3
from yade_scripts import flow, scene

pytestmark = pytest.mark.yade   # starts YADE

L = 4.0                   # the length scale; its square root and its 3/2 power are powers of two too
STEPS = 600               # 0.12 t+ of flow at full strength: twelve refreshes


def scaled_case(case, factor):
    return units.Case(case.case, case.convention, case.d * factor, case.u_star * factor ** 0.5, case.nu * factor ** 1.5)


def scaled_bed(bed, factor):
    out = dict(bed, bottom_m=bed["bottom_m"] * factor, lid_z_m=bed["lid_z_m"] * factor,
               slice_dz_m=bed["slice_dz_m"] * factor, cell_m=[c * factor for c in bed["cell_m"]])
    out["surface_m"] = {k: v * factor for k, v in bed["surface_m"].items()}
    return out


def scale_scene(factor):
    """The loaded scene made ``factor`` times larger: lengths, masses (L^3), inertias (L^5), velocities
    (L^1/2), spins (L^-1/2), the modulus (L) and the step (L^1/2); contacts made anew from the positions."""
    O.interactions.clear()
    for b in O.bodies:
        s = b.state
        s.pos, s.refPos = s.pos * factor, s.refPos * factor
        b.shape.radius *= factor
        s.mass *= factor ** 3
        s.inertia *= factor ** 5
        s.vel, s.angVel = s.vel * factor ** 0.5, s.angVel * factor ** -0.5
    for m in O.materials:
        m.young *= factor
    O.cell.hSize = Matrix3(O.cell.hSize) * factor
    O.dt *= factor ** 0.5


def run(root, factor):
    """(v / u*, z / d) of every free bed sphere after STEPS steps of the P+ = 3.6 flow on the smoke bed scaled
    by factor, and the coupling's parameters."""
    case = units.case(5)
    bed = flow.load_bed(bed_folder(root, "smoke", 5, 1), case)
    flow.fix_bottom_row(bed, case.d)
    scale_scene(factor)
    case, bed = scaled_case(case, factor), scaled_bed(bed, factor)
    flow.install(case, bed, bed["surface_m"]["max"], 3.6, 50, ramp_t_plus=0.0)
    scene.advance(STEPS)
    free = [b for b in O.bodies if b.dynamic and b.mask == coupling.MASK_BED]
    vel = np.array([tuple(b.state.vel) for b in free]) / case.u_star
    height = np.array([b.state.pos[2] for b in free]) / case.d
    return vel, height, coupling.current().params


@pytest.fixture(scope="module")
def both(smoke_study):
    return run(smoke_study.root, 1.0), run(smoke_study.root, L)


def test_the_scaled_run_has_the_same_dimensionless_groups(both):
    (_, _, small), (_, _, large) = both
    for p in (small, large):
        assert p.shear_rate * p.time_unit == pytest.approx(1.0)                      # S+ = 1 in both
    assert large.penetration / large.slice_dz == pytest.approx(small.penetration / small.slice_dz, rel=1e-15)
    assert large.time_unit == 2.0 * small.time_unit and large.mu == 8.0 * small.mu


def test_the_scaled_run_moves_as_the_run_itself(both):
    (v1, z1, _), (v4, z4, _) = both
    moving = np.abs(v1[:, 0]).max()
    assert moving > 1e-2                                    # the flow moved the top grains in 0.12 t+
    assert np.max(np.abs(v4 - v1)) <= 1e-9 * moving and np.max(np.abs(z4 - z1)) <= 1e-12 * z1.max()
