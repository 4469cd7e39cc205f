"""Whether how a bed settled changes its runs: the quick runs at P+ = 1.4 and 3.6 on the quick beds of
seeds 1-3 settled 20 t+ longer, pre-settled soft, and built as the largest beds are, each against the
quick run on the bed of the same seed."""
from analysis import bed_methods
from store.declare import Study, run

P_PLUS = (1.4, 3.6)
BEDSETS = ("quicklong", "quicksoft", "quickremade")
RUNS = tuple(run(f"{b}_case5_P{p:g}_seed{seed}", b, 5, p, seed) for b in BEDSETS for seed in (1, 2, 3) for p in P_PLUS)
STUDY = Study("settling", "the quick beds settled longer, soft, and as the largest beds are", RUNS,
              lambda root, out: bed_methods.report(RUNS, root))
