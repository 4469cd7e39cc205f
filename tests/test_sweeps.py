"""The sweep-event generator (engines/sweeps.py): seeded, its statistics recovered from long
sequences, zero amplitude the plain profile."""
import numpy as np
import pytest

from engines import sweeps

ON = sweeps.Sweeps(amplitude_plus=3.0, seed=7)


def test_the_same_seed_gives_the_same_events_another_seed_others():
    a, b, c = sweeps.events(ON), sweeps.events(ON), sweeps.events(sweeps.Sweeps(amplitude_plus=3.0, seed=8))
    assert all(np.array_equal(x, y) for x, y in zip(a, b)) and not np.array_equal(a[0], c[0])


def test_long_sequences_recover_the_mean_interval_and_the_duration():
    s = sweeps.Sweeps(amplitude_plus=1.0, interval_plus=100.0, duration_plus=20.0, seed=3)
    starts, _ = sweeps.events(s)
    assert np.mean(np.diff(starts)) == pytest.approx(100.0, rel=0.05)      # 4096 events: 1.6 % standard error
    grid = np.linspace(-5.0, 25.0, 3001)                                     # each event's own window, 0.01 t+
    lengths = [np.count_nonzero(sweeps.envelope(s, starts[k:k + 1], starts[k] + grid)) * 0.01 for k in range(0, 4096, 41)]
    assert np.mean(lengths) == pytest.approx(20.0, abs=0.02)
    ends = np.maximum.accumulate(starts + s.duration_plus)                   # the union of the events' supports
    gaps = np.clip(starts[1:] - ends[:-1], 0, None)
    on = 1 - gaps.sum() / (ends[-1] - starts[0])
    assert on == pytest.approx(1 - np.exp(-20.0 / 100.0), rel=0.05)        # Poisson: P(an event is on)


def test_zero_amplitude_is_the_plain_profile_exactly():
    off = sweeps.Sweeps(amplitude_plus=0.0)
    starts, centres = sweeps.events(off)
    du, dw, dshear = sweeps.excess(off, starts, centres, 55.0, np.linspace(0, 50, 20), np.ones(20), np.ones(20, bool),
                                   np.ones(20))
    assert not du.any() and not dw.any() and not dshear.any()


def test_an_event_is_a_streak_with_an_inrush_toward_the_bed_and_no_inflow_into_it():
    starts, centres = sweeps.events(ON)
    t = starts[0] + 0.5 * ON.duration_plus                                  # the first event at its peak
    y = (centres[0] + np.array([0.0, 0.5])) * ON.spacing_plus                # its centre, and half a spacing off
    du, dw, _ = sweeps.excess(ON, starts[:1], centres[:1], t, y, np.ones(2), np.array([True, True]))
    assert du[0] == pytest.approx(3.0) and du[1] == pytest.approx(0.0, abs=1e-12)
    assert dw[0] == pytest.approx(-0.4 * 3.0)
    inside = sweeps.excess(ON, starts[:1], centres[:1], t, y[:1], np.array([0.2]), np.array([False]))
    assert inside[0][0] == pytest.approx(0.6) and inside[1][0] == 0.0        # the profile's shape in the bed, no inrush
    sloped = sweeps.excess(ON, starts[:1], centres[:1], t, y[:1], np.array([0.2]), np.array([False]), np.array([50.0]))
    assert sloped[2][0] == pytest.approx(3.0 * 50.0) and inside[2][0] == 0.0  # the excess's gradient: amplitude x slope


def test_an_events_mean_over_the_cell_is_its_structure_averaged_across_the_span():
    for centre in (0.0, 0.17, 0.5, 0.917):
        y = np.linspace(0.0, 13.2, 20001)
        numeric = np.trapz(0.5 * (1 + np.cos(2 * np.pi * (y / 100.0 - centre))), y) / 13.2
        assert sweeps.cell_mean(100.0, centre, 13.2) == pytest.approx(numeric, rel=1e-6)
        assert sweeps.cell_mean(100.0, centre, 100.0) == pytest.approx(0.5, abs=1e-12)      # a whole spacing
        assert sweeps.cell_mean(100.0, centre, 1e-6) == pytest.approx(0.5 * (1 + np.cos(2 * np.pi * centre)), abs=1e-6)
