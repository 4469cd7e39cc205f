"""The smoke study: a 66-sphere bed and two short Case 5 runs, the whole pipeline in a minute (the tests')."""
from store.declare import Study, run
from studies import figures_of_the_paper

RUNS = tuple(run(f"case5_P{p:g}_seed1", "smoke", 5, p) for p in (3.6, 0.71))
STUDY = Study("smoke", "two 1.5 t+ runs on a 66-sphere bed: the pipeline end to end (about a minute)", RUNS,
              figures_of_the_paper.report("smoke", "smoke"))
