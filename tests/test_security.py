"""A running study opens no listening socket beyond loopback (YADE's launcher would open servers on all interfaces)."""
import os
import shutil
import subprocess
import time

import pytest

from store import results
from tests import sockets
from tests.conftest import REPO
from store.paths import bed_folder, run_folder

pytestmark = pytest.mark.yade   # starts YADE

REFERENCE = os.path.join(REPO, "tests", "reference", "smoke.json")


def test_smoke_study_listens_on_loopback_only(smoke_study):
    # the watcher works: yade-batch's status page is seen, on loopback
    batch = [a for a, cmd in smoke_study.sockets.items() if "yade-batch" in cmd]
    assert batch and all(sockets.is_loopback(addr) for addr, _ in batch)
    exposed = {a: c for a, c in smoke_study.sockets.items() if not sockets.is_loopback(a[0])}
    assert not exposed, f"listening beyond loopback: {exposed}"
    # bed builder and flow runs listen on nothing at all
    assert all("yade-batch" in cmd for cmd in smoke_study.sockets.values())
    assert "127.0.0.1:" in smoke_study.output or "localhost:" in smoke_study.output   # address printed


def test_the_watcher_sees_what_the_yade_launcher_exposes(tmp_path):
    # negative control: YADE's own launcher listens on all interfaces
    script = tmp_path / "idle.py"
    script.write_text("import time\ntime.sleep(6)\n")
    proc = subprocess.Popen(["yade", "-n", "-x", str(script)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    seen, deadline = {}, time.time() + 30
    while proc.poll() is None and time.time() < deadline:
        seen.update(sockets.listening(proc.pid))
        time.sleep(0.1)
    proc.wait(timeout=30)
    assert any(not sockets.is_loopback(addr) for addr, _ in seen), seen


def test_the_launcher_path_gives_the_numbers_of_yade_itself(smoke_study, tmp_path):
    """yade -n -x flow_run.py and /usr/bin/python3 flow_run.py (tools/yade-job) agree exactly."""
    root = str(tmp_path)
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    env = dict(os.environ, STUDY_RESULTS=root, OMP_NUM_THREADS="1")
    subprocess.run(["yade", "-n", "-j1", "-x", "yade_scripts/flow_run.py", "yade_scripts/smoke.table:3"], cwd=REPO,
                   env=env, check=True, capture_output=True, timeout=300)
    ours = results.read_json(os.path.join(run_folder(smoke_study.root, "smoke", "case5_P3.6_seed1"), "meta.json"))
    theirs = results.read_json(os.path.join(run_folder(root, "smoke", "case5_P3.6_seed1"), "meta.json"))
    assert theirs["final_vt_plus"] == ours["final_vt_plus"]
    assert results.read_csv(os.path.join(run_folder(root, "smoke", "case5_P3.6_seed1"), "timeseries.csv"))["vt_plus"].tolist() == \
        results.read_csv(os.path.join(run_folder(smoke_study.root, "smoke", "case5_P3.6_seed1"), "timeseries.csv"))["vt_plus"].tolist()
