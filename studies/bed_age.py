"""Bed age (docs/studies/bed_age.md): the flux study's 0.2 mm beds held first under a weaker coupled flow, at
theta = 0.05 (where the onset study's watched beds stay at rest over 300 t+: 0 of 3 moved) for 100 t+ of its
own wall units (the onset study's beds at rest lock within 40 t+), then stepped at once to theta = 0.08, 0.10
and 0.12 and held 300 t+ there, three beds each. Each bed's flux is set beside the flux study's run of the
same bed and theta, set moving fresh (analysis/bed_age.py). Under no flow a DEM bed at rest does not age (its
grains do not move), so the age is under a flow too weak to move it, as the beds of experiments are. Declared
on 2026-12-23, before its runs."""
from analysis import bed_age
from engines import profile, units
from store.declare import Run, Study
from studies import flux, onset

CASE = 5
AGE_THETA, AGE_T_PLUS = 0.05, 100.0
THETAS = (0.08, 0.10, 0.12)


def aged(fresh):
    """A flux study's run with the age first: its 300 t+ at its theta follow the age's end."""
    p = fresh.params
    fraction = AGE_THETA / units.case(p["case"], u_star=p["u_star"]).shields
    end = profile.age_end(p["ramp_t_plus"], fraction, AGE_T_PLUS)
    return Run(fresh.description.replace("flux_", "aged_", 1).replace("onset_", "aged_", 1),
               dict(p, age_theta=AGE_THETA, age_t_plus=AGE_T_PLUS, duration_t_plus=round(end + flux.CAP_T_PLUS, 1)))


FRESH = tuple(flux.flux_run(CASE, theta, seed) for theta in THETAS for seed in onset.SEEDS)
RUNS = tuple(map(aged, FRESH))
STUDY = Study("bed_age", f"bed age: the 0.2 mm beds held {AGE_T_PLUS:g} t+ at theta = {AGE_THETA:g} first, then "
              "at 0.08, 0.10 and 0.12 for 300 t+, beside the same beds set moving fresh", RUNS,
              lambda root, out: bed_age.report(RUNS, FRESH, root, out, AGE_THETA, AGE_T_PLUS))
