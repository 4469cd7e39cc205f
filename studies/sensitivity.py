"""What moves v_t+ (Case 5, P+ = 1.4, 3.6 and 7.1): the quick bed of seed 1 with one thing changed (lift off,
refresh every 25 or 100 steps, the mean-top surface, HydroForceEngine's drag), a cell twice as long and wide
and a bed twice as deep, each against the base run of the same P+."""
from analysis import sensitivity
from store.declare import Study, run

P_PLUS = (1.4, 3.6, 7.1)
# (name, bed set, column changed, value)
VARIANTS = (("base", "quick", None, None), ("lift0", "quick", "lift", 0), ("refresh25", "quick", "iter_period", 25),
            ("refresh100", "quick", "iter_period", 100), ("meantop", "quick", "surface", "mean_top"),
            ("draghfe", "quick", "drag_law", "hfe"), ("wide", "cell20", None, None), ("deep", "quickdeep", None, None))
RUNS = tuple(run(f"sens_{name}_case5_P{p:g}_seed1", bedset, 5, p, **({column: value} if column else {}))
             for name, bedset, column, value in VARIANTS for p in P_PLUS)


def report(root, out):
    return sensitivity.report(RUNS, root, out)


STUDY = Study("sensitivity", "lift, refresh period, surface, drag law, cell and bed depth, one change each", RUNS,
              report, columns=("drag_law", "iter_period", "lift", "surface"))
