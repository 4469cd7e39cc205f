"""The quick study on beds of seeds 2 and 3: with the quick study's runs, every figure and fit of Case 5
carries the bed-to-bed spread of three beds."""
from store.declare import Study
from studies import figures_of_the_paper
from studies.quick import case5_runs

SEEDS = (2, 3)
RUNS = tuple(r for seed in SEEDS for r in case5_runs(seed))
STUDY = Study("ensemble", "the quick study on beds of seeds 2 and 3: three beds for every figure", RUNS,
              figures_of_the_paper.report("quick", "quick", "ensemble"))
