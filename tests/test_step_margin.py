"""docs/physics.md's case for the settling step, against the committed quick bed of seed 1: the margins and
the collision lengths it quotes are the bed's (a test, so that the page says when a rebuilt bed no longer
matches)."""
import json
import os
import re

import numpy as np
import pytest

from tests import yade_env as Y
from yade import O
from yade_scripts import scene

pytestmark = pytest.mark.yade   # starts YADE

BED = os.path.join(Y.REPO_ROOT, "reference", "quick", "beds", "case5_seed1")
PAGE = os.path.join(Y.REPO_ROOT, "docs", "physics.md")
SAFETY = 0.8       # YADE's GlobalStiffnessTimeStepper.timestepSafetyCoefficient default
RUN_FACTOR = 3     # the settling step over the runs' (F, docs/physics.md)


def quoted():
    text = " ".join(open(PAGE).read().split())
    found = re.search(r"is at least ([\d.]+) times the runs' step \(median ([\d.]+)\); YADE's "
                      r"GlobalStiffnessTimeStepper would assign 0\.8 times that .*?, at least ([\d.]+) times the "
                      r"runs' step\. F = 3 stays inside this, with a margin of ([\d.]+)", text)
    assert found, "docs/physics.md no longer states the settling step's margins"
    return [float(v) for v in found.groups()]


def test_the_settling_steps_margins_in_the_physics_page_are_the_committed_beds():
    O.reset()
    O.load(os.path.join(BED, "bed.yade.gz"))
    margins = scene.step_margins(json.load(open(os.path.join(BED, "bed.json")))["dt_s"])
    assert len(margins) > 300 and np.all(margins > 1)
    measured = [margins.min(), np.median(margins), SAFETY * margins.min(), margins.min() / RUN_FACTOR]
    assert quoted() == [round(v, 1) for v in measured]


def test_the_hertz_collision_lengths_in_the_physics_page_follow_from_the_beds_modulus():
    """Johnson's duration of a Hertz impact, t_c = 2.87 (m*^2 / (R* E*^2 v))^(1/5), in settling steps."""
    bed = json.load(open(os.path.join(BED, "bed.json")))
    mass = Y.CASE.rho_grain * np.pi * Y.D ** 3 / 6
    young = bed["young_pa"] / (2 * (1 - bed["poisson"] ** 2))
    steps = [2.87 * ((mass / 2) ** 2 / (Y.D / 4 * young ** 2 * v)) ** 0.2 / (RUN_FACTOR * bed["dt_s"])
             for v in (Y.CASE.u_star, 0.3 * Y.CASE.u_star)]
    text = " ".join(open(PAGE).read().split())
    found = re.search(r"A Hertz collision at 1 u\* in Case 5 lasts about (\d+) steps at F = 3, a rattler's 0\.3 u\* "
                      r"about (\d+)\.", text)
    assert found and [int(v) for v in found.groups()] == [round(s) for s in steps]
