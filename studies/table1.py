"""Table 1's six cases at Case 5's six P/d (P+ scaled with d+), and every case at exactly P+ = 3.6 (the
paper's Fig. 5), on 12 x 8 d beds of 851 spheres 8 d deep, one per case, 60 t+ a run; then, where the motion
is resolved below P+ = 10, the same runs on beds of seeds 2 and 3."""
from store.declare import Study, run
from studies import figures_of_the_paper
from studies.quick import p_plus_values

FIG5_P_PLUS = 3.6


def case_runs(bedset, seed=1):
    scaled = tuple((c, p) for c in range(1, 7) for p in p_plus_values(c))
    extra = tuple((c, FIG5_P_PLUS) for c in range(1, 7) if FIG5_P_PLUS not in p_plus_values(c))
    return tuple(run(f"case{c}_P{p:g}_seed{seed}", bedset, c, p, seed) for c, p in scaled + extra)


# (case, P+) where the seed-1 bed's motion is resolved below P+ = 10 (analysis.claims.resolved_for_fit on the
# committed runs, which tests/test_tables.py checks): run again on beds of seeds 2 and 3, so that Fig. 4's fit
# is a bootstrap over three beds a case
RESOLVED_BELOW_10 = ((1, 0.581), (1, 1.145), (1, 2.945), (1, 3.6), (1, 5.809), (2, 0.83), (2, 2.135), (2, 3.6),
                     (2, 4.212), (2, 8.423), (3, 0.878), (3, 2.258), (3, 3.6), (3, 4.454), (3, 8.907), (4, 1.527),
                     (4, 3.6), (4, 3.927), (4, 7.745), (5, 3.6), (5, 7.1), (6, 3.273), (6, 3.6), (6, 6.455))
SEED1 = case_runs("study")
MORE_BEDS = tuple(r for seed in (2, 3) for r in case_runs("study", seed)
                  if (r.params["case"], r.params["P_plus"]) in RESOLVED_BELOW_10)
RUNS = SEED1 + MORE_BEDS
STUDY = Study("table1", "Table 1's six cases at six P/d and at P+ = 3.6 on 851-sphere beds, three beds a case "
              "where the motion is resolved below P+ = 10", RUNS,
              figures_of_the_paper.report("study", "table1"))
