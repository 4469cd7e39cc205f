"""Turbulent sweep events (engines/sweeps.py) on the quick bed of seed 1, 200 t+ a run: P+ = 0.71-3.6 with
events of 0, 4 and 6 u* for two event seeds, and 2 u* at P+ = 1.4."""
from analysis import sweeps
from store.declare import Study, run

P_PLUS = (0.71, 1.0, 1.4, 3.6)          # below and near the mean-flow threshold, and Gyr & Schmid's slip
AMPLITUDES = (4.0, 6.0)                 # u* at the top of the viscous layer, at every P+
SEEDS = (1, 2)
BRACKET = ((1.4, 2.0, 1),)              # the weaker events that bracket the amplitude at which the grains go
DURATION = 200.0                        # two events at the default mean interval of 100 t+
EVENTS = ((0.0, 1),) + tuple((a, k) for a in AMPLITUDES for k in SEEDS)
RUNS = tuple(run(f"sweep_A{a:g}_s{k}_case5_P{p:g}_seed1", "sweeps", 5, p, duration_t_plus=DURATION,
                 sweep_amplitude=a, sweep_seed=k)
             for p, a, k in [(p, a, k) for p in P_PLUS for a, k in EVENTS] + list(BRACKET))
STUDY = Study("sweeps", "sweep events against the mean flow, 21 runs of 200 t+", RUNS,
              lambda root, out: sweeps.report(RUNS, root, out))
