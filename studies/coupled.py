"""The flow coupled both ways (engines/fluid1d.py: a 1-D fluid driven by rho u*^2 that takes back the grains'
drag) on the quick beds of seeds 1-3; P+ comes out of the run."""
from analysis import runs_table
from store.declare import Study, run

RUNS = tuple(run(f"case5_coupled_seed{seed}", "quick", 5, 3.6, seed, profile="coupled") for seed in (1, 2, 3))
STUDY = Study("coupled", "the flow coupled both ways on the three quick beds", RUNS,
              lambda root, out: runs_table.report(RUNS, root))
