"""The onset threshold an experiment would report (docs/studies/onset.md): the grains of cases 2 and 5
(d = 0.15 and 0.2 mm), then a smaller sand (0.1 mm), with the flow coupled both ways, at thetas around the Shields study's thresholds,
three beds each, each bed settled at its own u* (the Shields study's beds where its theta is the same),
held 40 t+ after the 20 t+ ramp; a bed is set moving when 3 grains cross a plane within that time. Then a
longer watch: the three beds of each size at the thetas where the 40 t+ onset is open, held 300 t+."""
from analysis import onset
from store.declare import Study, run
from studies.shields import refresh, u_star

THETA = {2: (0.06, 0.08, 0.1), 5: (0.035, 0.05, 0.06)}   # around each size's v_t+ crossing (Shields study)
WIDER = {2: (0.12,), 5: (0.08,)}                           # the next theta up, once the three beds of each above ran
# a third, smaller sand: case 2's quartz in water at 0.1 mm, on the 0.15 mm grid (no Shields run to centre it on)
SMALLER_D_MM, SMALLER_CASE = 0.1, 2
SMALLER = (0.06, 0.08, 0.1, 0.12)
# a finer grid where every size's 40 t+ interval spans 0.06 to 0.08 or more (declared on 2026-12-23, before its runs)
FINER = {(2, 0.0): (0.07,), (5, 0.0): (0.07,), (SMALLER_CASE, SMALLER_D_MM): (0.07,)}
SEEDS = (1, 2, 3)
DURATION_T_PLUS = 60.0                                     # 20 t+ ramp + onset.OBSERVE_T_PLUS
# the longer watch, by the rule of analysis.onset.to_watch on GRID_RUNS (each size's highest theta at which no bed
# moved in 40 t+, and every theta above it at which not every bed did): 0.15 mm declared on 2026-12-22, 0.1 and 0.2 mm on
# 2026-12-23, each before its runs. {(case, d_mm): thetas}
WATCH = {(2, 0.0): (0.06,), (5, 0.0): (0.05, 0.06), (SMALLER_CASE, SMALLER_D_MM): (0.06,)}
# the same rule on RUNS, once the finer grid ran, adds 0.07 to every size (declared on 2026-12-23, before its runs)
WATCH_FINER = {(2, 0.0): (0.07,), (5, 0.0): (0.07,), (SMALLER_CASE, SMALLER_D_MM): (0.07,)}
WATCH_T_PLUS = 300.0


def onset_run(c, theta, seed, d_mm=0.0, observe_t_plus=None):
    u = u_star(c, theta, d_mm)
    size = f"_d{d_mm:g}mm" if d_mm else ""
    watch = f"_watch{observe_t_plus:g}" if observe_t_plus else ""
    duration = DURATION_T_PLUS if not observe_t_plus else DURATION_T_PLUS - onset.OBSERVE_T_PLUS + observe_t_plus
    return run(f"onset_case{c}{size}_theta{theta:g}{watch}_seed{seed}", "shields", c, 3.6, seed, duration,
               profile="coupled", u_star=u, iter_period=refresh(c, u, d_mm), **({"d_mm": d_mm} if d_mm else {}))


GRID_RUNS = tuple(onset_run(c, theta, seed) for grid in (THETA, WIDER) for seed in SEEDS for c in sorted(grid)
                  for theta in grid[c]) + \
    tuple(onset_run(SMALLER_CASE, theta, seed, SMALLER_D_MM) for seed in SEEDS for theta in SMALLER)
FINER_RUNS = tuple(onset_run(c, theta, seed, d_mm) for (c, d_mm), thetas in FINER.items() for theta in thetas
                   for seed in SEEDS)
RUNS = GRID_RUNS + FINER_RUNS
WATCHED = tuple(onset_run(c, theta, seed, d_mm, observe_t_plus=WATCH_T_PLUS)
                for watch in (WATCH, WATCH_FINER) for (c, d_mm), thetas in watch.items() for theta in thetas
                for seed in SEEDS)
STUDY = Study("onset", "the onset an experiment would report: three grain sizes, three beds a theta, 40 t+ observed; "
              "the open thetas watched 300 t+", RUNS + WATCHED, lambda root, out: onset.report(RUNS, root, out, WATCHED))
