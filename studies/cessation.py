"""The cessation threshold an experiment would report (docs/studies/cessation.md): a bed of cases 2 and 5 set
moving at the onset study's highest theta, on that run's bed, with the flow coupled both ways, then theta
lowered step by step, each step held 50 t+ (10 to answer the lower flow, the onset study's 40 observed); three
beds a size. Against the onset study's interval: the hysteresis, if there is one."""
import math

from analysis import cessation
from engines import profile, units
from store import setups
from store.declare import Study, run
from studies import onset
from studies.shields import refresh, u_star

STEP_T_PLUS = 50.0
# (theta_0, the step down, steps): from the onset study's highest theta to below its lowest
CHAINS = {5: (0.08, 0.01, 6), 2: (0.12, 0.02, 5)}
SEEDS = onset.SEEDS
RAMP_T_PLUS = setups.bedset("shields").domain.ramp_t_plus


def duration(theta, step, steps, step_t_plus=STEP_T_PLUS):
    """A run's length: to the end of its last step (engines/profile.py step_ends), on the 0.1 t+ sampling grid."""
    end = profile.step_ends(RAMP_T_PLUS, step / theta, step_t_plus)[steps - 1]
    return math.ceil(end * 10 - 1e-6) / 10


RUNS = tuple(run(f"cessation_case{c}_theta{theta:g}_step{step:g}_seed{seed}", "shields", c, 3.6, seed,
                 duration(units.case(c, u_star=u_star(c, theta)).shields, step, n),
                 profile="coupled", u_star=u_star(c, theta), iter_period=refresh(c, u_star(c, theta)),
                 stop_step_theta=step, stop_step_t_plus=STEP_T_PLUS)
             for seed in SEEDS for c, (theta, step, n) in sorted(CHAINS.items(), reverse=True))
STUDY = Study("cessation", "the cessation an experiment would report: a moving bed, theta lowered step by step, "
              "against the onset", RUNS, lambda root, out: cessation.report(RUNS, root, out, onset.RUNS))
