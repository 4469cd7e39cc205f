"""The paper's own domain, 400 x 100 wall units with a 32 wall-unit bed (60 000 to 144 000 spheres), the 41
runs of table1 at 100 t+: a cluster's study (docs/benchmarks.md gives its cost)."""
from store.declare import Study
from studies import figures_of_the_paper
from studies.table1 import case_runs

RUNS = case_runs("paper")
STUDY = Study("paper", "table1 in the paper's 400 x 100 wall-unit domain: a cluster's job", RUNS,
              figures_of_the_paper.report("paper", "paper"))
