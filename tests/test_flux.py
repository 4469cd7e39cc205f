"""The flux threshold (analysis/flux.py) on synthetic fluxes of known theta_c."""
import numpy as np
import pytest

from analysis import decide, flux


def flux_rows(theta_c, a, b, thetas, seeds, noise, rng, locked_below=None):
    """Rows as analysis/flux.py makes them from runs, each bed's flux q* = a (theta - theta_c)^b times a
    lognormal bed-to-bed factor, steady; a bed at or below theta_c is locked."""
    out = []
    for seed in seeds:
        bed = np.exp(rng.normal(0, noise))
        for theta in thetas:
            q = a * (theta - theta_c) ** b * bed * np.exp(rng.normal(0, noise / 2)) if theta > theta_c else 0.0
            trend = decide.Trend(q, 0.01 * q, 0.0, 1.0, 1.0, 10, 100.0)
            out.append(dict(name=f"t{theta}_s{seed}", d_mm=0.2, theta=theta, r_star=2.0, seed=seed,
                            decision=decide.Decision("steady" if q > 0 else "locked", trend, 0.0, 200.0, 300.0)))
    return out


def test_the_fit_through_exact_fluxes_returns_their_threshold_and_exponent():
    thetas = np.array([0.08, 0.1, 0.12, 0.14, 0.16])
    found = flux.fit(list(zip(thetas, 3.0 * (thetas - 0.065) ** 1.5)))
    assert found == pytest.approx((0.065, 3.0, 1.5), rel=1e-3)


def test_a_threshold_from_noisy_beds_carries_the_true_value_in_its_interval():
    rng = np.random.default_rng(7)
    rows = flux_rows(0.07, 2.0, 1.5, (0.05, 0.06, 0.08, 0.1, 0.12, 0.14, 0.16), (1, 2, 3), 0.15, rng)
    law = flux.threshold(rows)
    assert law.interval[0] <= 0.07 <= law.interval[1]
    assert law.interval[1] - law.interval[0] < 0.04
    assert law.points == 15 and law.beds == 3          # the locked beds at 0.05 and 0.06 enter no fit


def test_fewer_than_four_thetas_with_a_flux_give_no_threshold():
    rng = np.random.default_rng(8)
    assert flux.threshold(flux_rows(0.07, 2.0, 1.5, (0.06, 0.08, 0.1, 0.12), (1, 2), 0.1, rng)) is None


def test_the_threshold_is_below_every_theta_it_is_fitted_to():
    rng = np.random.default_rng(9)
    rows = flux_rows(0.0, 1.0, 1.0, (0.1, 0.12, 0.14, 0.16), (1, 2, 3), 0.05, rng)
    law = flux.threshold(rows)
    assert 0.0 <= law.theta_c < 0.1


def test_with_the_exponent_fixed_three_thetas_give_the_threshold():
    thetas = np.array([0.08, 0.12, 0.16])
    found = flux.fit(list(zip(thetas, 2.0 * (thetas - 0.06) ** 1.75)), b=1.75)
    assert found == pytest.approx((0.06, 2.0, 1.75), rel=1e-6)
    rng = np.random.default_rng(10)
    law = flux.threshold(flux_rows(0.06, 2.0, 1.75, (0.08, 0.12, 0.16), (1, 2, 3), 0.1, rng), b=1.75)
    assert law.interval[0] <= 0.06 <= law.interval[1] and law.b == 1.75
    assert flux.threshold(flux_rows(0.06, 2.0, 1.75, (0.08, 0.12, 0.16), (1, 2, 3), 0.1, rng)) is None   # b free


def test_a_bed_with_fewer_thetas_than_a_fit_needs_enters_neither_the_fit_nor_the_count_of_beds():
    rng = np.random.default_rng(11)
    full = flux_rows(0.06, 2.0, 1.75, (0.08, 0.1, 0.12, 0.14, 0.16), (1,), 0.05, rng)
    one = flux_rows(0.06, 2.0, 1.75, (0.16,), (2,), 0.05, rng)
    assert flux.threshold(full + one) == flux.threshold(full) and flux.threshold(full + one).beds == 1
    assert flux.threshold(full + one, b=1.75).beds == 1 and flux.for_diagram(full + one) == []


def test_the_threshold_with_b_fixed_is_judged_against_the_laminar_experiments_once_two_beds_enter_it():
    rng = np.random.default_rng(12)
    two = flux_rows(0.06, 2.0, 1.75, (0.08, 0.12, 0.16), (1, 2), 0.05, rng)
    row = flux.threshold_row(0.2, two)
    assert "2 beds: Ouriemi: below" in row and "fewer than four" not in row
    assert "beds:" not in flux.threshold_row(0.2, [r for r in two if r["seed"] == 1])


def test_the_summary_judges_a_threshold_against_the_laminar_experiments_only_over_two_beds():
    rng = np.random.default_rng(13)
    two = flux_rows(0.06, 2.0, 1.75, (0.08, 0.1, 0.12, 0.14, 0.16), (1, 2), 0.05, rng)
    assert flux.summary(two).count("over 2 beds; Ouriemi: below") == 2
    one = flux.summary([r for r in two if r["seed"] == 1])
    assert one.count("from one bed, not judged") == 2 and "Ouriemi" not in one


def test_the_runs_held_longer_are_exactly_the_committed_runs_their_first_cap_left_undecided():
    import studies.flux
    from store import paths
    found, _ = flux.rows(studies.flux.RUNS + (studies.flux.TWIN,), paths.REFERENCE)
    assert flux.undecided_at_cap(found) == sorted(studies.flux.HELD_LONGER)


def test_every_committed_run_held_longer_starts_as_its_first_caps_run_bit_for_bit_and_reaches_its_cap():
    import studies.flux
    from analysis import held
    from store import paths, stored
    for first, longer in studies.flux.LONGER.items():
        cut = stored.load_run(paths.run_folder(paths.REFERENCE, longer.bedset, first))[0]
        run = stored.load_run(paths.run_folder(paths.REFERENCE, longer.bedset, longer.description))[0]
        if cut is not None and run is not None:
            assert held.same_start(cut, run), longer.description
            assert run.series["t_plus"][-1] >= longer.params["duration_t_plus"] - 0.05 or run.meta.get("stopped_at_rest")


def test_a_run_held_longer_decides_the_flux_and_the_first_caps_state_is_kept_beside_it(tmp_path):
    from store.declare import Run
    from tests import synthetic
    root, case = str(tmp_path), dict(d=2e-4, shields_of_u_star=0.14)
    first = Run("flux_a", dict(preset="shields", seed=2, duration_t_plus=320.0, ramp_t_plus=20.0))
    longer = Run("shields_flux_a_to620", dict(first.params, duration_t_plus=620.0))
    synthetic.write_run(root, "shields", 5, 3.6, 0.5, noise=0.02, drift=0.6, duration=320.0, bed_seed=2,
                        name="flux_a", flux_per_vt=0.1, case_meta=case)
    found, missing = flux.rows([first], root, {"flux_a": longer})
    assert found[0]["decision"].state == "accelerating" and flux.undecided_at_cap(found) == ["flux_a"]
    assert missing == ["shields_flux_a_to620 (no results)"] and found[0]["held_to"] is None
    synthetic.write_run(root, "shields", 5, 3.6, 0.5, noise=0.02, duration=620.0, bed_seed=2,
                        name="shields_flux_a_to620", flux_per_vt=0.1, case_meta=case)
    [row], missing = flux.rows([first], root, {"flux_a": longer})
    assert missing == [] and row["first"].state == "accelerating" and row["held_to"] == 620.0
    assert row["decision"].state == "steady" and abs(row["decision"].value - 0.05) < 0.002
    assert flux.fitted(row)
    assert "(accelerating), held to 620 t+: 0.05 (steady)" in flux.flux_table([row])[2]


def steady_flux(q, stderr, theta=0.16, r_star=4.55, seed=1):
    trend = decide.Trend(q, stderr, 0.0, 1.0, 1.0, 10, 100.0)
    return dict(name=f"s{seed}", d_mm=0.2, theta=theta, r_star=r_star, seed=seed,
                decision=decide.Decision("steady", trend, 0.0, 200.0, 300.0))


def test_the_twin_keeps_its_runs_theta_and_r_star_in_another_fluid():
    import studies.flux
    from store import params
    of = next(r for r in studies.flux.RUNS if r.description == studies.flux.TWIN_OF)
    twin, own = (params.run_case(params.check(dict(r.params, description="x"))) for r in (studies.flux.TWIN, of))
    assert twin.shields == pytest.approx(own.shields, rel=1e-12) and twin.d_plus == pytest.approx(own.d_plus, rel=1e-12)
    assert twin.d == pytest.approx(2 * own.d) and twin.nu == pytest.approx(2 ** 1.5 * own.nu)


def test_a_twin_is_judged_against_a_new_beds_prediction_interval_from_the_original_beds():
    originals = [steady_flux(q, 0.002, seed=s) for s, q in ((1, 0.080), (2, 0.087), (3, 0.080))]
    value, (lo, hi), inside = flux.similarity(steady_flux(0.083, 0.002), originals)
    half = 4.302653 * np.sqrt(np.var([0.080, 0.087, 0.080], ddof=1) * 4 / 3 + 0.002 ** 2)   # t(0.975, 2 df)
    assert inside and (lo, hi) == pytest.approx((np.mean([0.080, 0.087, 0.080]) - half, np.mean([0.08, 0.087, 0.08]) + half))
    assert not flux.similarity(steady_flux(0.12, 0.002), originals)[2]
    assert flux.similarity(steady_flux(0.083, 0.002), originals[:1]) is None


def test_the_committed_twin_moves_as_the_original_beds_do():
    import studies.flux
    from store import paths, stored
    twin = flux.twin_row(studies.flux.TWIN, paths.REFERENCE, studies.flux.LONGER)
    text = flux.similarity_text(twin, flux.rows(studies.flux.RUNS, paths.REFERENCE, studies.flux.LONGER)[0])
    assert twin and round(twin["held_to"]) == 620 and flux.fitted(twin), text    # committed, held longer, steady
    assert "the same flux." in text, text


def test_each_bed_fitted_alone_shows_a_pure_power_law_at_the_fits_bound():
    thetas = (0.08, 0.1, 0.12, 0.14)
    rows = [steady_flux(3.0 * (t - 0.05) ** 1.75, 1e-4, theta=t, seed=1) for t in thetas] + \
        [steady_flux(40.0 * t ** 3.0, 1e-4, theta=t, seed=2) for t in thetas]     # theta_c = 0
    fits = flux.bed_by_bed(rows)
    assert fits[1][0] == pytest.approx(0.05, abs=1e-3) and fits[2][0] == 0.0
    assert flux.alone_text(rows) == "seed 1: 0.050, b 1.75; seed 2: 0 (its bound), b 3.00"


def test_the_shields_diagram_gets_both_readings_of_a_size_fitted_over_two_beds():
    rng = np.random.default_rng(17)
    two = flux_rows(0.06, 2.0, 1.75, (0.08, 0.1, 0.12, 0.14, 0.16), (1, 2), 0.05, rng)
    drawn = flux.for_diagram(two)
    assert [(d, reading) for d, _, _, _, reading in drawn] == [(0.2, "b free"), (0.2, "b = 1.75")]
    assert all(lo <= c <= hi for _, _, c, (lo, hi), _ in drawn)
