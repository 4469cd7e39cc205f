"""A run that may end at rest (stop_at_rest_t_plus) ends at the first checkpoint at which its bed is at rest again
(engines/rest.py flow_at_rest), and up to there it is the run held to its duration, bit for bit."""
import io
import os
import shutil
import subprocess

import numpy as np
import pytest

from engines import rest
from store import results
from store.paths import bed_folder, run_folder
from tests.conftest import REPO

TABLE = ("description case P_plus preset seed duration_t_plus ramp_t_plus checkpoint_t_plus stop_at_rest_t_plus\n"
         "at_rest 5 0.3 'smoke' 1 12 0.5 1 6\n"
         "held 5 0.3 'smoke' 1 12 0.5 1 0\n")


def series(t, level, floor_level=1e-3):
    """A run's (t, v_t+, fastest speed): the settling residual ``floor_level`` over t+ <= 1, then ``level``."""
    v = np.where(t <= 1.0, floor_level, level)
    return t, v, v * 3


def test_a_bed_is_at_rest_once_the_last_third_of_its_run_lies_below_its_settling_residual():
    t = np.arange(0.0, 120.01, 0.1)
    assert rest.flow_at_rest(*series(t, 1e-12), after_t_plus=100.0)
    assert not rest.flow_at_rest(*series(t, 1e-12), after_t_plus=150.0)      # not before the t+ it is asked from
    assert not rest.flow_at_rest(*series(t, 2e-3), after_t_plus=100.0)       # moving faster than it settled
    t_, v, fastest = series(t, 1e-12)
    fastest[t > 100.0] = 0.5                                                  # one grain still moving
    assert not rest.flow_at_rest(t_, v, fastest, 100.0)
    t = np.arange(0.0, 130.01, 0.1)
    v = np.where(t < 85.0, 1.0, 1e-12)                                        # at rest from t+ = 85 on
    v[t <= 1.0] = 1e-3
    upto = lambda end: (t[t <= end + 1e-9], v[t <= end + 1e-9], 0 * v[t <= end + 1e-9])   # noqa: E731
    assert not rest.flow_at_rest(*upto(120.0), 100.0)                          # its last third from 80 on
    assert rest.flow_at_rest(*upto(130.0), 100.0)                              # from 86.7 on


@pytest.mark.yade
def test_a_run_ends_at_rest_short_of_its_duration_as_the_run_held_to_it_bit_for_bit(smoke_study, tmp_path):
    root = str(tmp_path)
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    table = os.path.join(root, "rest.table")
    open(table, "w").write(TABLE)
    for line in (2, 3):
        subprocess.run(["/usr/bin/python3", "yade_scripts/flow_run.py", f"{table}:{line}"], cwd=REPO, check=True,
                       env=dict(os.environ, STUDY_RESULTS=root), stdout=subprocess.DEVNULL)
    stopped, held = (np.genfromtxt(io.StringIO(open(os.path.join(run_folder(root, "smoke", n), "timeseries.csv")).read()),
                                   delimiter=",", names=True) for n in ("at_rest", "held"))
    meta = results.read_json(os.path.join(run_folder(root, "smoke", "at_rest"), "meta.json"))
    assert meta["status"] == "complete" and meta["stopped_at_rest"]["t_plus"] == pytest.approx(stopped["t_plus"][-1])
    assert 6.0 - 1e-6 <= stopped["t_plus"][-1] < 12.0 - 1e-6 and held["t_plus"][-1] == pytest.approx(12.0)
    assert all(np.array_equal(stopped[k], held[k][:stopped.size], equal_nan=True) for k in stopped.dtype.names)
    assert rest.flow_at_rest(held["t_plus"], held["vt_plus"], held["max_speed_plus"], 6.0)   # and stays at rest
