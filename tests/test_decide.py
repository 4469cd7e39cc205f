"""The steadiness test that knows its noise (analysis/decide.py), on synthetic series of known correlation."""
import numpy as np
import pytest

from analysis import decide

DT = 0.1


def ar1(n, phi, sigma, rng):
    """An AR(1) series: tau_int = (1 + phi) / (1 - phi) samples."""
    e = rng.normal(0, sigma, n)
    x = np.empty(n)
    x[0] = e[0] / np.sqrt(1 - phi ** 2)
    for k in range(1, n):
        x[k] = phi * x[k - 1] + e[k]
    return x


def test_the_autocorrelation_time_of_white_noise_is_one_sample_and_of_ar1_its_known_value():
    rng = np.random.default_rng(1)
    assert decide.autocorrelation_time(rng.normal(size=20000)) == pytest.approx(1.0, abs=0.1)
    assert decide.autocorrelation_time(ar1(50000, 0.9, 1.0, rng)) == pytest.approx(19.0, rel=0.1)
    assert decide.autocorrelation_time(np.zeros(50)) == 1.0


def test_false_alarms_on_correlated_noise_without_a_trend_lie_near_the_nominal_rate():
    """300 windows of 100 t+ of AR(1) noise with tau_int = 1.9 t+ (the committed runs' 90th percentile): the
    batch-mean test flags about ALPHA of them; a test on single samples would flag far more."""
    rng = np.random.default_rng(2)
    t = np.arange(1000) * DT
    series = [(t, 1.0 + ar1(t.size, 0.9, 0.05, rng)) for _ in range(300)]
    tested, flagged, spread = decide.false_alarms(series)
    lo, hi = decide.binomial_interval(flagged, tested)
    assert tested == 300 and lo <= decide.ALPHA <= hi and flagged / tested < 0.1
    assert 0.7 < spread < 1.4


def test_a_drift_large_against_the_noise_is_found_and_a_small_one_mostly_not():
    rng = np.random.default_rng(3)
    t = np.arange(1000) * DT
    series = [(t, 1.0 + ar1(t.size, 0.9, 0.05, rng)) for _ in range(100)]
    assert decide.power(series, 0.5) > 0.95
    assert decide.power(series, 0.005) < 0.2


@pytest.mark.parametrize("shape, state", [
    (lambda t: 0.5 + 0 * t, "steady"),
    (lambda t: 0.5 * np.exp(-(t - 20) / 60), "locking"),
    (lambda t: 0.5 * (1 + (t - 20) / 100), "accelerating"),
    (lambda t: 1e-9 + 0 * t, "locked")])
def test_each_state_is_told_on_a_series_of_its_kind(shape, state):
    rng = np.random.default_rng(4)
    t = np.arange(3001) * DT
    v = shape(t) * (1 + ar1(t.size, 0.9, 0.01, rng))
    v[t <= 1] = 1e-6                         # the settling residual before the flow
    decision = decide.decide(t, v, 20.0)
    assert decision.state == state
    if state == "locking":
        assert decision.decay_t_plus == pytest.approx(60.0, rel=0.1)


def test_a_window_too_short_for_its_correlation_is_undecided():
    """A 30 t+ run has a 10 t+ window after its 20 t+ ramp: two 5 t+ batches, too few to test a trend."""
    rng = np.random.default_rng(5)
    t = np.arange(301) * DT
    v = 0.5 + ar1(t.size, 0.9, 0.01, rng)
    v[t <= 1] = 1e-6                         # the settling residual before the flow
    decision = decide.decide(t, v, 20.0)
    assert decision.trend.batches < decide.MIN_BATCHES and decision.state == "undecided"


def test_a_bed_back_at_rest_is_locked_however_short_its_window():
    """A window below the settling residual needs no trend test: the same short window at rest is locked,
    and a slow noise that leaves it fewer than four batches does not make it undecided."""
    rng = np.random.default_rng(6)
    t = np.arange(301) * DT
    v = 1e-9 * (1 + ar1(t.size, 0.99, 0.05, rng))
    v[t <= 1] = 1e-6
    decision = decide.decide(t, v, 20.0)
    assert decision.trend.batches < decide.MIN_BATCHES and decision.state == "locked"
    v[t > 1] += 2e-6                         # the same noise just above the residual: too short to say
    assert decide.decide(t, v, 20.0).state == "undecided"


def test_a_window_it_does_not_know_is_refused():
    with pytest.raises(ValueError, match="window: 'all' not allowed"):
        decide.window_start(np.arange(10.0), 0.0, "all")
