"""analysis.sweeps on synthetic runs with known answers."""
import os

import numpy as np
import pytest

import analysis.sweeps
from store import results
from engines import sweeps
from tests import synthetic

def test_sweep_table_measures_and_marks_the_events(tmp_path):
    root = str(tmp_path)
    synthetic.write_run(root, "quick", 5, 1.0, 1e-6, name="plain", duration=400.0)
    swept = synthetic.write_run(root, "quick", 5, 1.0, 5e-3, name="swept", duration=400.0,
                                params=dict(sweep_amplitude=3.0, sweep_seed=4))
    series = results.read_csv(os.path.join(swept, "timeseries.csv"))
    series["n_displaced"][-1] = 7.0
    results.write_csv(os.path.join(swept, "timeseries.csv"), results.TIMESERIES,
                      np.column_stack([series[k] for k in results.TIMESERIES]))
    declared = synthetic.declared(root, "quick")
    out, missing = analysis.sweeps.rows(declared, root)
    assert not missing and [r["amplitude"] for r in out] == [0.0, 3.0]
    plain, swept_row = out
    assert plain["moving"] == 0.0 and plain["events"] == 0
    assert swept_row["moving"] == pytest.approx(1.0) and swept_row["displaced"] == 7.0
    starts, centres = sweeps.events(sweeps.Sweeps(amplitude_plus=3.0, seed=4))
    assert swept_row["events"] == np.count_nonzero(starts < 400.0) > 0
    width_plus = 1.2e-3 / 1e-4                                   # the synthetic cell's width over its wall unit
    assert list(swept_row["strengths"]) == pytest.approx(list(sweeps.cell_mean(100.0, centres[starts < 400.0], width_plus)))
    assert "| 1 | 3 | 4 |" in analysis.sweeps.report(declared, root, str(tmp_path / "out"))["sweeps"]


def test_the_top_layer_moving_only_during_the_events_is_measured_so(tmp_path):
    """v_t+ = 1e-2 inside the events, 0 between: the means during and between, the time
    moving and the seeds' summary against the plain run recover it exactly."""
    root = str(tmp_path)
    synthetic.write_run(root, "quick", 5, 1.0, 1e-6, name="plain", duration=400.0)
    swept = synthetic.write_run(root, "quick", 5, 1.0, 0.0, name="swept", duration=400.0,
                                params=dict(sweep_amplitude=3.0, sweep_seed=4))
    series = results.read_csv(os.path.join(swept, "timeseries.csv"))
    s = sweeps.Sweeps(amplitude_plus=3.0, seed=4)
    starts, _ = sweeps.events(s)
    inside = analysis.sweeps.in_events(series["t_plus"], starts, s.duration_plus)
    assert inside.any() and not inside.all()
    series["vt_plus"] = np.where(inside, 1e-2, 0.0)
    results.write_csv(os.path.join(swept, "timeseries.csv"), results.TIMESERIES,
                      np.column_stack([series[k] for k in results.TIMESERIES]))
    out, _ = analysis.sweeps.rows(synthetic.declared(root, "quick"), root)
    r = out[1]
    after = series["t_plus"] >= 20.0
    assert r["during"] == pytest.approx(1e-2) and r["between"] == 0.0
    assert r["moving"] == pytest.approx(np.mean(inside[after]))
    within = [t0 for t0 in starts if t0 + s.duration_plus > 20.0 and t0 < 400.0]
    time_inside = sum(min(t0 + s.duration_plus, 400.0) - max(t0, 20.0) for t0 in within)
    edge = 1e-2 * 0.1 / 2.2                               # one sample step at each end of an event
    assert r["advance"] == pytest.approx(1e-2 * time_inside / 2.2, abs=2 * edge * len(within))
    assert 2 * edge * len(within) < 0.05 * r["advance"]
    assert r["recovered"] == pytest.approx(0.0, abs=1e-12)     # never moving back: nothing given back
    plain, swept_group = analysis.sweeps.by_amplitude(out)
    assert np.isnan(swept_group["ratio"])                  # the plain bed is still: no ratio
    assert swept_group["moving"] == r["moving"] and swept_group["seeds"] == 1 and plain["amplitude"] == 0.0
