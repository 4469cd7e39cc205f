"""The Shields threshold as experiments measure it: the bedload flux q* of each bed held 300 t+ at thetas from
below the onset study's intervals to about twice their upper end, extrapolated to zero (analysis/flux.py). The
onset study's beds and flow (coupled both ways, each bed settled at its own u*), three grain sizes, three beds a
theta. Where the onset study already watched a theta 300 t+, its run is this study's run (run again, it gains
the q_star column, bit for bit in the others). Grid and cap declared on 2026-12-23, before the runs.

A run whose flux its cap leaves neither steady nor locked (analysis/flux.py UNDECIDED) is held to a second cap,
HOLD_T_PLUS observed, made again from t+ = 0 on its own bed, so that over the first cap it is the committed run bit
for bit (tests/test_flux.py), and ends short of the second cap if its bed is at rest again past the first
(yade_scripts/flow_run.py stop_at_rest_t_plus). The held run's state stands; one still undecided there enters no
fit. Rule and second cap declared on 2026-12-23, before any run was held longer. A run joins HELD_LONGER as it is
committed: tests/test_flux.py fails while a committed run the rule takes is missing from it, or one it does not
take is in it.

Viscous similarity: the run at theta = 0.16 on the 0.2 mm bed of seed 1 made again with d, u* and nu scaled by
L, L^(1/2) and L^(3/2) (L = SIMILARITY_L), the same theta and R* in a fluid 2.83 times as viscous as water; its
flux is judged against the three beds' at that theta (analysis/flux.py similarity), once steady: the twin is held
longer by the same rule as the sweep's runs. The scaled u* is no power of two, so the twin rounds otherwise and is
a bed of its own, not the same run (that is tests/test_similarity.py, at L = 4). Declared on 2026-12-23, before
its run."""
from analysis import flux, flux_choices, held
from engines import units
from store.declare import Run, Study
from studies import onset

CAP_T_PLUS = onset.WATCH_T_PLUS           # observed after the ramp
HIGHER = (0.08, 0.10, 0.12, 0.14, 0.16)   # up to about twice the onset intervals' upper end, 0.08
GRID = {(5, 0.0): (0.05, 0.06, 0.07) + HIGHER,                              # 0.2 mm: onset 0.05-0.08
        (2, 0.0): (0.06, 0.07, 0.09) + HIGHER,                              # 0.15 mm: onset 0.06-0.08
        (onset.SMALLER_CASE, onset.SMALLER_D_MM): (0.06, 0.07, 0.09) + HIGHER}   # 0.1 mm: onset 0.07-0.08
SEEDS = onset.SEEDS
HOLD_T_PLUS = 2 * CAP_T_PLUS              # the second cap, observed after the ramp
HELD_LONGER = ("flux_case5_theta0.08_seed2", "flux_case5_theta0.14_seed2",    # locking, undecided at the first
               "flux_case5_theta0.16_twin2_seed1", "flux_case5_theta0.14_seed3")  # undecided, locking
SIMILARITY_L = 2.0
TWIN_OF = "flux_case5_theta0.16_seed1"


def flux_run(c, theta, seed, d_mm=0.0):
    """The onset study's watch of that bed and theta if it declares one, else the same run named flux_..."""
    watch = onset.onset_run(c, theta, seed, d_mm, observe_t_plus=CAP_T_PLUS)
    if watch in onset.WATCHED:
        return watch
    return Run(watch.description.replace("onset_", "flux_", 1).replace(f"_watch{CAP_T_PLUS:g}", ""), watch.params)


def held_longer(r):
    """The run ``r`` on its bed, held to the second cap, or ended at rest past the first (flow_run.py)."""
    to, first = (r.params["ramp_t_plus"] + cap for cap in (HOLD_T_PLUS, CAP_T_PLUS))
    return Run(held.held_name(r.bedset, r.description, to),
               dict(r.params, duration_t_plus=to, stop_at_rest_t_plus=first))


def twin(r, scale=SIMILARITY_L):
    """The run ``r`` at its theta and R* with d, u* and nu scaled by ``scale``, ``scale``^(1/2) and ^(3/2)."""
    p = r.params
    d_mm = 1e3 * units.case(p["case"]).d * scale
    return Run(r.description.replace("_seed", f"_twin{scale:g}_seed"),
               dict(p, d_mm=d_mm, u_star=p["u_star"] * scale ** 0.5, nu_mm2_s=1e6 * units.NU * scale ** 1.5))


RUNS = tuple(flux_run(c, theta, seed, d_mm) for (c, d_mm), thetas in GRID.items() for theta in sorted(thetas)
             for seed in SEEDS)
TWIN = twin(next(r for r in RUNS if r.description == TWIN_OF))
LONGER = {r.description: held_longer(r) for r in RUNS + (TWIN,) if r.description in HELD_LONGER}


def report(root, out):
    """The flux page's blocks: the sweep, its threshold and the similarity (analysis/flux.py), and theta_c under
    each reading (analysis/flux_choices.py)."""
    done, missing = flux.loaded(RUNS, root, LONGER)
    blocks = flux.report(flux.flux_rows(done), missing, flux.twin_row(TWIN, root, LONGER), out)
    blocks["choices"] = flux_choices.table(flux_choices.fitted_readings(done))
    return blocks


STUDY = Study("flux", "the Shields threshold from the bedload flux: three grain sizes, eight thetas to twice the "
              f"onset, three beds each, 300 t+ ({HOLD_T_PLUS:g} where undecided), extrapolated to zero",
              RUNS + (TWIN,) + tuple(LONGER.values()), report)
