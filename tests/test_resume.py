"""A flow run killed with SIGKILL and started again gives the numbers of one never stopped, with its
contacts as loaded and remade in memory order at every checkpoint."""
import io
import os
import random
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from store import results
from tests.conftest import REPO
from store.paths import bed_folder, run_folder

pytestmark = pytest.mark.yade   # starts YADE

TABLE = ("description case P_plus preset seed duration_t_plus ramp_t_plus checkpoint_t_plus remake_contacts\n"
         "resume 5 3.6 'smoke' 1 1.5 0.5 0.3 0\n"
         "resume_remade 5 3.6 'smoke' 1 1.5 0.5 0.3 1\n")
LINES = {"resume": 2, "resume_remade": 3}
PYTHON = "/usr/bin/python3"


def prepared(smoke_study, root):
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    table = os.path.join(root, "resume.table")
    open(table, "w").write(TABLE)
    return table


def start(root, table, name):
    env = dict(os.environ, STUDY_RESULTS=root)
    return subprocess.Popen([PYTHON, "yade_scripts/flow_run.py", f"{table}:{LINES[name]}"], cwd=REPO, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def kill_after_a_checkpoint(root, table, name, rng):
    """Start the run, wait for a checkpoint past t+ = 0, SIGKILL it at a random moment after;
    True if the kill landed while the run was still running (not after it had completed)."""
    proc = start(root, table, name)
    folder = os.path.join(run_folder(root, "smoke", name), "checkpoints")
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if os.path.isdir(folder) and any(d.isdigit() and int(d) > 0 for d in os.listdir(folder)):
            break
        time.sleep(0.02)
    time.sleep(rng.uniform(0.0, 0.25))          # the rest of the 1.5 t+ takes about 0.6 s here
    proc.send_signal(signal.SIGKILL)
    killed = proc.wait() == -signal.SIGKILL
    meta = os.path.join(run_folder(root, "smoke", name), "meta.json")
    return killed and os.path.exists(meta) and results.read_json(meta)["status"] == "running"


def finish(root, table, name):
    proc = start(root, table, name)
    assert proc.wait(timeout=300) == 0


def outputs(root, name):
    run = run_folder(root, "smoke", name)
    state = np.load(os.path.join(run, "final_state.npz"))
    return open(os.path.join(run, "timeseries.csv")).read(), {k: state[k] for k in state.files}


@pytest.fixture(scope="module")
def uninterrupted(smoke_study, tmp_path_factory):
    """{run name: outputs} of each line run in one go."""
    root = str(tmp_path_factory.mktemp("straight"))
    table = prepared(smoke_study, root)
    for name in LINES:
        finish(root, table, name)
    return {name: outputs(root, name) for name in LINES}


@pytest.mark.parametrize("name, kills", [("resume", 1), ("resume", 2), ("resume_remade", 2)])
def test_killed_and_resumed_run_equals_an_uninterrupted_one(smoke_study, uninterrupted, tmp_path, name, kills):
    seed = random.randrange(10 ** 6)
    rng = random.Random(seed)
    root = str(tmp_path)
    table = prepared(smoke_study, root)
    mid_run = [kill_after_a_checkpoint(root, table, name, rng) for _ in range(kills)]
    assert any(mid_run), f"never killed mid-run (seed {seed})"
    finish(root, table, name)
    series, state = outputs(root, name)
    expected_series, expected_state = uninterrupted[name]
    assert series == expected_series, f"time series differ (kill seed {seed})"
    for key, value in expected_state.items():
        assert np.array_equal(state[key], value), f"{key} differs (kill seed {seed})"
    meta = results.read_json(os.path.join(run_folder(root, "smoke", name), "meta.json"))
    # a kill can land before the restarted process resumes (while YADE imports): at most one per kill
    assert 1 <= meta["resumed"] <= sum(mid_run) and meta["wall_time_s"] > 0
    rows = series.strip().splitlines()[1:]
    t = [float(r.split(",")[0]) for r in rows]
    assert len(t) == 16 and np.all(np.diff(t) > 0)            # no duplicated or missing row


def test_remade_contacts_keep_the_physics_and_the_flow_clock(uninterrupted):
    """Remade at every checkpoint, the run samples the same t+ and moves as the run with its contacts
    as loaded, to round-off at first (the same forces summed in another order), within the chaos after."""
    plain, remade = (np.genfromtxt(io.StringIO(uninterrupted[name][0]), delimiter=",", names=True) for name in LINES)
    assert np.array_equal(plain["t_plus"], remade["t_plus"]) and np.array_equal(plain["ramp"], remade["ramp"])
    first = slice(1, 4)                       # t+ = 0.1-0.3, before the second checkpoint
    assert not np.array_equal(plain["vt_plus"], remade["vt_plus"])
    assert np.allclose(remade["vt_plus"][first], plain["vt_plus"][first], rtol=1e-9, atol=0)
    assert remade["vt_plus"][-1] == pytest.approx(plain["vt_plus"][-1], rel=0.05)


def test_a_finished_run_is_skipped(smoke_study, tmp_path):
    root = str(tmp_path)
    table = prepared(smoke_study, root)
    finish(root, table, "resume")
    meta = os.path.join(run_folder(root, "smoke", "resume"), "meta.json")
    before = os.stat(meta).st_mtime_ns, open(meta).read()
    out = subprocess.run([PYTHON, "yade_scripts/flow_run.py", f"{table}:2"], cwd=REPO, capture_output=True,
                         text=True, env=dict(os.environ, STUDY_RESULTS=root))
    assert out.returncode == 0 and "already complete" in out.stdout
    assert (os.stat(meta).st_mtime_ns, open(meta).read()) == before
