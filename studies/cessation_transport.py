"""Cessation from developed transport (docs/studies/cessation_transport.md): the onset beds of cases 5 and 2
set moving at theta = 0.16, about twice the onset study's upper end, where the flux study finds the bed
transporting (0.2 mm: q* = 0.080 +- 0.003 over 213-320 t+), then theta lowered by 0.02 a step down to 0.06,
each step held 100 t+ in its own wall units (the last third of a step, 33 t+, holds the four batches of 5 t+
that analysis/decide.py needs to decide a trend), the flow coupled both ways, three beds a size. Each run
records its bedload flux q* beside the crossing count, so each step's flux can be decided as the flux study's
are. Declared on 2026-12-23, before its runs."""
from analysis import cessation
from store.declare import Study, run
from studies import onset
from studies.cessation import duration
from studies.shields import refresh, u_star
from engines import units

STEP_T_PLUS = 100.0
THETA_0, STEP, STEPS = 0.16, 0.02, 6          # 0.16, 0.14, ..., 0.06
CASES = (5, 2)


def chain(c, seed):
    theta = units.case(c, u_star=u_star(c, THETA_0)).shields
    return run(f"transport_case{c}_theta{THETA_0:g}_step{STEP:g}_seed{seed}", "shields", c, 3.6, seed,
               duration(theta, STEP, STEPS, STEP_T_PLUS), profile="coupled", u_star=u_star(c, THETA_0),
               iter_period=refresh(c, u_star(c, THETA_0)), stop_step_theta=STEP, stop_step_t_plus=STEP_T_PLUS)


RUNS = tuple(chain(c, seed) for seed in onset.SEEDS for c in CASES)
STUDY = Study("cessation_transport", "cessation from developed transport: theta = 0.16 lowered by 0.02 every "
              "100 t+ to 0.06, two sizes, three beds", RUNS, lambda root, out: cessation.report(RUNS, root, out, onset.RUNS))
