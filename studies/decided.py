"""The runs near the threshold decided, not cut: every run below P+ = 2 whose state enters a claim (table1's, the
quick and ensemble studies' and the readings study's, with the lowering readings' at 3.6) made again on its own bed and held to CAP_T_PLUS, so that its state is
decided (analysis/decide.py: steady, locking, accelerating, or undecided at the cap). Over its first 30 or 60 t+
each is, bit for bit, the committed run it continues (tests/test_decided.py); the committed run stays, so the
first window's value stands beside the decided one. Beside them, the quick beds' runs far from the threshold
(P+ >= 7), held as long, on which the test's false alarms are counted (analysis/decide.py calibration). The cap
and both sets were declared on 2026-12-23, before the runs. A held run ends short of the cap once its bed is at
rest again from REST_FROM_T_PLUS on (yade_scripts/flow_run.py stop_at_rest_t_plus): declared on 2026-12-23,
after the first seven held runs, which ran to the cap, and before the others; the report shows where it
would have ended those seven, and in which state."""
from analysis import held
from store.declare import Run, Study
from store.stored import of_declared
from studies import ensemble, quick, readings, table1

CAP_T_PLUS = held.CAP_T_PLUS
BELOW_P_PLUS = 2.0          # where the first window's verdicts move with the analysis (docs/findings.md)
FAR_P_PLUS = 7.0            # where no trend is expected once the ramp ends
REST_FROM_T_PLUS = 100.0    # 40 t+ past the longest first window: the rest stop's earliest end


def held_to_cap(r):
    """The run ``r`` on its bed, held to the cap (named with its bed set: table1 and quick share descriptions)."""
    return Run(held.held_name(r.bedset, r.description, CAP_T_PLUS),
               dict(r.params, duration_t_plus=CAP_T_PLUS, stop_at_rest_t_plus=REST_FROM_T_PLUS))


def far_short(root):
    """table1's 60 t+ runs far from the threshold, where the test's false alarms are counted too."""
    return of_declared([r for r in table1.RUNS if r.params["P_plus"] >= FAR_P_PLUS], root)[0]


CUT = tuple(r for s in (quick, ensemble, table1) for r in s.RUNS if r.params["P_plus"] < BELOW_P_PLUS)
# the readings' own runs below P+ = 2 on the quick beds, and the lowering combination's at 3.6 (its windows
# drift there): declared on 2026-12-23, after the runs above, to be run after them
READINGS_CUT = tuple(r for r in readings.ON_QUICK_BEDS if r.description.startswith("readings_") and (
    r.params["P_plus"] < BELOW_P_PLUS or (r.description.startswith("readings_lowering_") and r.params["P_plus"] == 3.6)))
CALIBRATION = tuple(r for s in (quick, ensemble) for r in s.RUNS if r.params["P_plus"] >= FAR_P_PLUS)
CONTINUED = CUT + CALIBRATION + READINGS_CUT            # the committed runs, in the order of their held runs
RUNS = tuple(held_to_cap(r) for r in CONTINUED)
STUDY = Study("decided", f"the runs below P+ = {BELOW_P_PLUS:g} of table1, quick, ensemble and readings held to "
              f"{CAP_T_PLUS:g} t+, each state decided; the quick beds' runs at P+ >= {FAR_P_PLUS:g} as long, to "
              f"calibrate the test", RUNS,
              lambda root, out: held.report(CONTINUED, RUNS, far_short(root), root, out, REST_FROM_T_PLUS))
