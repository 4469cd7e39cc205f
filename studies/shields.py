"""The Shields threshold the model predicts: the grains of cases 2 and 5 (d = 0.15 and 0.2 mm) under six
friction velocities (theta = 0.01 to 0.15), each on a quick-sized bed settled at its own u*, with the flow
coupled both ways and with Eq. 9 at P+ = 3.6."""
from analysis import shields
from engines import units
from store.declare import Study, run
from store.params import SPEC, diameter, max_iter_period

CASES = (2, 5)
THETA = (0.01, 0.02, 0.035, 0.06, 0.1, 0.15)
PROFILES = (("coupled", "coupled"), ("eq9", "exponential"))


def u_star(case, theta, d_mm=0.0):
    return round(units.u_star_for_shields(units.case(case, d=diameter(d_mm)).d, theta), 6)


def refresh(case, u, d_mm=0.0):
    """The case's 50 steps, or the drag's stability limit where that is shorter (small u*, fine grains)."""
    return min(SPEC["iter_period"].default, max_iter_period(units.case(case, u_star=u, d=diameter(d_mm))))


RUNS = tuple(run(f"shields_case{c}_theta{theta:g}_{name}_seed1", "shields", c, 3.6, profile=kind, u_star=u_star(c, theta),
                 iter_period=refresh(c, u_star(c, theta)))
             for c in CASES for theta in THETA for name, kind in PROFILES)
STUDY = Study("shields", "the Shields threshold: two grain sizes, theta 0.01-0.15, coupled flow and Eq. 9", RUNS,
              lambda root, out: shields.report(RUNS, root, out))
