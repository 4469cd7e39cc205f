"""Bed age (analysis/bed_age.py) on synthetic fluxes: an aged run is read from its age's end on, as a fresh run
is, and the threshold's rise is the aged beds' theta_c less the fresh ones', bed by bed."""
from types import SimpleNamespace

import numpy as np

from analysis import bed_age, flux
from engines import profile
from store.stored import StoredRun

THETA_C, A, B = 0.05, 5.0, 1.75


def synthetic(theta, seed, q, aged, rng, during_age=0.0):
    """A run at theta carrying q* = q (1 % noise) at theta, ``during_age`` through an age at theta = 0.05 first."""
    params = dict(seed=seed, ramp_t_plus=20.0, age_theta=0.05 if aged else 0.0, age_t_plus=100.0)
    end = profile.age_end(20.0, 0.05 / theta, 100.0) if aged else 20.0
    t = np.arange(0.0, end + 300.0 + 1e-9, 0.1)
    series = np.where(t < end, during_age, q) * (1 + 0.01 * rng.normal(size=t.size))
    meta = dict(params=params, case=dict(d=2e-4, shields_of_u_star=theta, d_plus=2.0))
    return StoredRun(f"{'aged' if aged else 'fresh'}_{theta:g}_{seed}", meta, dict(t_plus=t, q_star=series), {})


def test_an_aged_run_is_read_after_its_age_in_the_window_a_fresh_run_is_read_in():
    rng = np.random.default_rng(1)
    run = synthetic(0.10, 1, 0.02, True, rng, during_age=2e-4)    # a creep during the age, outside the window
    row = flux.run_flux(bed_age.after_age(run))
    end = profile.age_end(20.0, 0.5, 100.0)
    assert row["decision"].state == "steady" and abs(row["decision"].value - 0.02) < 0.001
    assert row["decision"].start + end - 20.0 >= end + 190.0      # the last third of the 320 t+ from the age's end on


def steady_row(theta, seed, q):
    """A flux row (analysis/flux.py run_flux) decided steady at q."""
    return dict(theta=theta, seed=seed, decision=SimpleNamespace(state="steady", value=q, stderr=0.01 * q))


def test_the_rise_is_the_aged_beds_threshold_less_the_fresh_ones_bed_by_bed():
    found = [(theta, seed, steady_row(theta, seed, A * (theta - THETA_C - 0.01 * seed) ** B),
              steady_row(theta, seed, A * (theta - THETA_C) ** B)) for theta in (0.08, 0.10, 0.12) for seed in (1, 2)]
    aged_c, fresh_c = bed_age.theta_c_by_bed(found, 2), bed_age.theta_c_by_bed(found, 3)
    assert set(aged_c) == set(fresh_c) == {1, 2}
    assert all(abs(aged_c[s] - fresh_c[s] - 0.01 * s) < 1e-9 for s in (1, 2))
    text = bed_age.markdown(found, [], 0.05, 100.0)
    assert "The rise: +0.015 (range +0.010 to +0.020 over 2 beds)" in text


def test_a_bed_whose_aged_flux_is_not_steady_at_a_theta_has_no_threshold_from_two_thetas():
    found = [(theta, 1, steady_row(theta, 1, 0.01), steady_row(theta, 1, 0.01)) for theta in (0.08, 0.10, 0.12)]
    found[0][2]["decision"] = SimpleNamespace(state="accelerating", value=0.01, stderr=0.001)
    assert bed_age.theta_c_by_bed(found, 2) == {} and "The rise" not in bed_age.markdown(found, [], 0.05, 100.0)
