"""The Shields threshold as experiments measure it: the bedload flux q* of each bed held 300 t+ at thetas from
below the onset study's intervals to about twice their upper end, extrapolated to zero (analysis/flux.py). The
onset study's beds and flow (coupled both ways, each bed settled at its own u*), three grain sizes, three beds a
theta. Where the onset study already watched a theta 300 t+, its run is this study's run (run again, it gains
the q_star column, bit for bit in the others). Grid and cap declared on 2026-12-23, before the runs.

A run whose flux its cap leaves neither steady nor locked (analysis/flux.py UNDECIDED) is held to a second cap,
HOLD_T_PLUS observed, made again from t+ = 0 on its own bed, so that over the first cap it is the committed run bit
for bit (tests/test_flux.py); the held run's state stands, and one still undecided there enters no fit. Rule and
second cap declared on 2026-12-23, before any run was held longer. A run joins HELD_LONGER as it is committed:
tests/test_flux.py fails while a committed run the rule takes is missing from it, or one it does not take is in it."""
from analysis import flux, held
from store.declare import Run, Study
from studies import onset

CAP_T_PLUS = onset.WATCH_T_PLUS           # observed after the ramp
HIGHER = (0.08, 0.10, 0.12, 0.14, 0.16)   # up to about twice the onset intervals' upper end, 0.08
GRID = {(5, 0.0): (0.05, 0.06, 0.07) + HIGHER,                              # 0.2 mm: onset 0.05-0.08
        (2, 0.0): (0.06, 0.07, 0.09) + HIGHER,                              # 0.15 mm: onset 0.06-0.08
        (onset.SMALLER_CASE, onset.SMALLER_D_MM): (0.06, 0.07, 0.09) + HIGHER}   # 0.1 mm: onset 0.07-0.08
SEEDS = onset.SEEDS
HOLD_T_PLUS = 2 * CAP_T_PLUS              # the second cap, observed after the ramp
HELD_LONGER = ("flux_case5_theta0.08_seed2", "flux_case5_theta0.14_seed2")   # locking, undecided at the first


def flux_run(c, theta, seed, d_mm=0.0):
    """The onset study's watch of that bed and theta if it declares one, else the same run named flux_..."""
    watch = onset.onset_run(c, theta, seed, d_mm, observe_t_plus=CAP_T_PLUS)
    if watch in onset.WATCHED:
        return watch
    return Run(watch.description.replace("onset_", "flux_", 1).replace(f"_watch{CAP_T_PLUS:g}", ""), watch.params)


def held_longer(r):
    """The run ``r`` on its bed, held to the second cap."""
    to = r.params["ramp_t_plus"] + HOLD_T_PLUS
    return Run(held.held_name(r.bedset, r.description, to), dict(r.params, duration_t_plus=to))


RUNS = tuple(flux_run(c, theta, seed, d_mm) for (c, d_mm), thetas in GRID.items() for theta in sorted(thetas)
             for seed in SEEDS)
LONGER = {r.description: held_longer(r) for r in RUNS if r.description in HELD_LONGER}
STUDY = Study("flux", "the Shields threshold from the bedload flux: three grain sizes, eight thetas to twice the "
              f"onset, three beds each, 300 t+ ({HOLD_T_PLUS:g} where undecided), extrapolated to zero",
              RUNS + tuple(LONGER.values()), lambda root, out: flux.report(RUNS, LONGER, root, out))
