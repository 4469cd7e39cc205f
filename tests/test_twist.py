"""The twisting variant (engines/contacts.py law "linear"): the Hertz full-slip torque it is
sized by, and YADE's CohFrictMat moment law on one contact: a twisting spring up to the slip
limit twist r |F_n|, then sliding at it; no rolling moment; no moment with twist = 0."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from tests import yade_env as Y
from yade import O, utils
from yade_scripts import scene

from engines.contacts import Contacts, twist_slip_limit

pytestmark = pytest.mark.yade   # starts YADE


def test_the_twist_slip_limit_is_the_hertz_full_slip_torque():
    """M = integral of mu p(rho) rho over the contact disc, p Hertzian, a = sqrt(R delta) with R = d/4."""
    d, mu, overlap, force = 2e-4, 0.5, 1.3e-3, 1.0
    a = math.sqrt(0.25 * d * overlap * d)
    p0 = 3 * force / (2 * math.pi * a ** 2)
    # rho = a sin(s): the pressure's square root becomes a cosine
    torque = quad(lambda s: mu * p0 * math.cos(s) * (a * math.sin(s)) ** 2 * 2 * math.pi * a * math.cos(s),
                  0, math.pi / 2)[0]
    assert twist_slip_limit(mu, overlap) == pytest.approx(torque / (0.5 * d * force), rel=1e-9)
    assert twist_slip_limit(mu, 4 * overlap) == pytest.approx(2 * twist_slip_limit(mu, overlap), rel=1e-12)
    assert twist_slip_limit(mu, 1.3e-3) == pytest.approx(0.0106, abs=5e-5)      # the table's 0.01


def test_the_linear_law_needs_no_dashpot_and_the_hertz_law_no_twist():
    assert Contacts(restitution=1, law="linear", twist=0.1).label() == "_linear_tw0.1"
    for bad, field in ((dict(law="linear"), "restitution"), (dict(twist=0.1), "twist"), (dict(law="x"), "law")):
        with pytest.raises(ValueError, match=f"^{field}: "):
            Contacts(**bad)


def twisted_pair(twist, spin, overlap=1e-3, steps=4000):
    """Sphere 2 pressed onto sphere 1 by a fixed overlap and spun about their normal; returns
    (the torques about the normal on sphere 1 at each step, |F_n|, k_tw, the bending moment)."""
    contacts = Contacts(restitution=1, law="linear", twist=twist)
    O.reset()
    scene.contact_setup(Y.CASE, contacts)
    r = 0.5 * Y.D
    one = O.bodies.append(utils.sphere((0, 0, 0), r, material="grain", fixed=True))
    two = O.bodies.append(utils.sphere((0, 0, 2 * r - overlap * Y.D), r, material="grain", fixed=True))
    O.bodies[two].state.angVel = (0, 0, spin)
    O.engines = scene.engines(None, gravity=0.0, contacts=contacts)
    torques = []
    for _ in range(steps):
        O.step()
        torques.append(O.forces.t(one)[2])
    phys = O.interactions[one, two].phys
    return np.array(torques), phys.normalForce.norm(), phys.ktw, phys.moment_bending.norm()


def test_the_twisting_moment_is_a_spring_up_to_its_slip_limit():
    twist, spin = 0.05, 0.1           # rad/s: the slip limit after some 1 000 steps
    torque, normal, ktw, bending = twisted_pair(twist, spin)
    limit = twist * 0.5 * Y.D * normal
    rising = np.abs(torque) < 0.9 * limit
    assert 10 < rising.sum() < torque.size - 100                              # both regimes are sampled
    growth = np.diff(np.abs(torque))[rising[1:] & rising[:-1] & (np.abs(torque[:-1]) > 0)]
    assert growth == pytest.approx(ktw * spin * O.dt, rel=1e-6)               # dM = k_tw dtheta
    assert np.abs(torque[-100:]) == pytest.approx(limit, rel=1e-9)
    assert bending == 0.0


def test_without_twist_the_same_law_gives_no_moment():
    torque, normal, _, _ = twisted_pair(0.0, 50.0, steps=200)
    assert normal > 0 and np.all(torque == 0.0)
