"""Which reading of the paper reproduces its claims (docs/studies/readings.md): each run-changing reading alone
on the quick beds of seeds 1-3 at Case 5's six P+, the base reading first, then the others P+ = 3.6 and 1.4
first; the base reading's runs are the quick and ensemble studies' own (the same folders). Then the readings the
rule calls for across the six cases, on the study beds at P+ = 3.6; and every model at P+ = 3.6 on a bed deep enough
for Fig. 6's claim, the depth32 bed of seed 1."""
from analysis import readings
from store.declare import Study, run
from studies.quick import CASE5_P_PLUS
from studies import table1

ORDER = (3.6, 1.4, 7.1, 0.71, 14.2, 0.36)     # the P+ that decide most claims first
assert sorted(ORDER) == sorted(CASE5_P_PLUS)
LONG_AT = 3.6           # a reading that sets its own run length runs at this P+ only
# the base reading at every P+ first (the row every other is read against), then the others P+ by P+
ON_QUICK_BEDS = tuple(run((f"readings_{name}_" if columns else "") + f"case5_P{p:g}_seed{seed}", "quick", 5, p, seed,
                          **columns)
                      for first in (True, False) for p in ORDER for name, columns, _ in readings.READINGS
                      if (not columns) == first and ("duration_t_plus" not in columns or p == LONG_AT) for seed in (1, 2, 3))
# The models the rule (analysis.readings.called_across_cases) called for on the runs at P+ = 3.6, the combination
# first: each across the six cases on the study beds at P+ = 3.6, beside table1's own runs of the base reading there
# (on the beds of seeds 1-3; tests/test_readings_analysis.py checks that the rule still calls for just these)
ACROSS_CASES = ("lowering", "stokes", "eps2", "nobuoyancy", "cells4", "cells1", "grid1")
COLUMNS = dict((name, columns) for name, columns, _ in readings.READINGS)
# The models whose scatter over the study beds of seed 1 lies nearer the edge (0.3 decades) than the base reading's
# moves from one set of six beds to the next (table1's beds of seeds 1-3; analysis.readings.near_the_edge, which
# tests/test_readings_analysis.py checks against this list): across the cases on the beds of seeds 2 and 3 as well,
# the one nearest the edge first, so that their verdicts carry three beds a case as the base reading's does
MORE_BEDS_ACROSS = ("eps2", "nobuoyancy", "cells4")


def across(name, seed):
    """The six cases at P+ = 3.6 under the model ``name`` on the study beds of ``seed``."""
    return tuple(run(f"readings_{name}_study_case{c}_P{table1.FIG5_P_PLUS:g}_seed{seed}", "study", c, table1.FIG5_P_PLUS, seed,
                     **COLUMNS[name]) for c in range(1, 7))


ACROSS = tuple(r for name in ACROSS_CASES for r in across(name, 1)) + tuple(
    r for name in MORE_BEDS_ACROSS for seed in (2, 3) for r in across(name, seed))
ACROSS_DECLARED = tuple(r for r in table1.RUNS if r.params["P_plus"] == table1.FIG5_P_PLUS) + ACROSS
# Fig. 6's claim needs a bed deeper than its 28 wall units, which the quick beds (15) are not: every model, the base
# reading first, at P+ = 3.6 on the depth32 bed of seed 1 (14.5 d, 34 wall units) as this package builds it. The
# convergence study's run of that name was made on the bed an older commit built (docs/benchmarks.md, the
# rebuilds), another bed: the base reading runs again here, so that every model meets the same grains
DEEP_BEDSET = "depth32"
DEEP_MODELS = tuple(name for name, columns, _ in readings.READINGS if "duration_t_plus" not in columns)
DEEP = tuple(run(f"readings_{name}_{DEEP_BEDSET}_case5_P{LONG_AT:g}_seed1", DEEP_BEDSET, 5, LONG_AT, 1, **COLUMNS[name])
             for name in DEEP_MODELS)
RUNS = ON_QUICK_BEDS + ACROSS + DEEP
STUDY = Study("readings", "every claim of the paper against every reading of its model and measure", RUNS,
              lambda root, out: readings.report(ON_QUICK_BEDS, root, out, ACROSS_DECLARED, DEEP),
              columns=("drag_law", "fluid_velocity", "buoyancy", "surface", "conc_cell_d", "fluid_grid_d"))
