"""theta_c under other readings (analysis/flux_choices.py): the verdict's robustness, on laws built to flip and on
synthetic runs of known threshold."""
from analysis import flux, flux_choices
from store.declare import Run
from tests import synthetic


def law(theta_c, lo, hi, beds=3):
    return flux.Threshold(theta_c, (lo, hi), 1.0, 1.75, (1.5, 2.0), 12, beds)


def test_a_reading_that_judges_otherwise_makes_the_verdict_fragile_and_one_over_a_single_bed_does_not_judge():
    found = [("ours", law(0.05, 0.04, 0.06), law(0.05, 0.04, 0.06)),
             ("window", law(0.10, 0.08, 0.12), law(0.05, 0.04, 0.07)),     # overlaps the 0.09-0.15 band
             ("one bed", law(0.02, 0.0, 0.1, beds=1), None)]
    free = flux_choices.holds(found, 1, "b free")
    assert free.startswith("b free, theta_c 0.020 to 0.100 over the readings; Ouriemi: below under 1 of the 2 readings")
    assert "(fragile: window give another verdict)" in free
    assert "not judged (fewer than two beds fitted) under one bed" in free
    fixed = flux_choices.holds(found, 2, "b = 1.75")
    assert "Ouriemi: below under 2 of the 2 readings that judge it" in fixed and "fragile" not in fixed


def test_every_reading_of_steady_runs_finds_their_threshold_below_the_laminar_band(tmp_path):
    """Two beds at five thetas, q* = (theta - 0.03)^1.75 steady from the ramp on: every window and the first caps
    read the same flux, so every reading gives theta_c near 0.03 and the same verdict."""
    root, declared = str(tmp_path), []
    for seed in (1, 2):
        for k, theta in enumerate((0.06, 0.08, 0.10, 0.12, 0.14)):
            name = f"flux_t{theta:g}_s{seed}"
            synthetic.write_run(root, "shields", 5, 3.6, 1.0, noise=0.01, duration=320.0, bed_seed=seed,
                                seed=10 * seed + k, name=name, flux_per_vt=(theta - 0.03) ** 1.75 * (1 + 0.02 * seed),
                                case_meta=dict(d=2e-4, shields_of_u_star=theta))
            declared.append(Run(name, dict(preset="shields", seed=seed, duration_t_plus=320.0, ramp_t_plus=20.0)))
    text = flux_choices.table(flux_choices.fitted_readings(flux.loaded(declared, root)[0]))
    rows = [line for line in text.splitlines() if line.startswith("| 0.2 |")]
    assert [r.split(" | ")[1] for r in rows] == [name for name, _ in flux_choices.READINGS]
    assert all(abs(float(r.split(" | ")[2].split()[0]) - 0.03) < 0.01 for r in rows)
    assert "b free, theta_c" in text and "Ouriemi: below under 4 of the 4 readings that judge it" in text
    assert "fragile" not in text
