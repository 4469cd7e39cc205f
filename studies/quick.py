"""The quick study (./run_all.sh): Case 5 at the paper's six P+ (Fig. 3) on the quick bed of seed 1,
a 10 x 6 d cell of 399 spheres 6 d deep, 30 t+ a run."""
from engines import units
from store.declare import Study, run
from studies import figures_of_the_paper

CASE5_P_PLUS = (0.36, 0.71, 1.4, 3.6, 7.1, 14.2)   # the paper's Fig. 3


def p_plus_values(case_number, convention="u_star"):
    """The six P+ of a case: Case 5's P/d ratios times the case's d+ (the paper: "0.1 to 10 times the
    particle diameter")."""
    ratio = units.case(case_number, convention).d_plus / units.case(5, convention).d_plus
    return tuple(round(p * ratio, 3) for p in CASE5_P_PLUS)


def case5_runs(seed, bedset="quick", prefix=""):
    return tuple(run(f"{prefix}case5_P{p:g}_seed{seed}", bedset, 5, p, seed) for p in CASE5_P_PLUS)


RUNS = case5_runs(1)
STUDY = Study("quick", "Case 5, the paper's six P+, one 399-sphere bed (the main job, minutes)", RUNS,
              figures_of_the_paper.report("quick", "quick"))
