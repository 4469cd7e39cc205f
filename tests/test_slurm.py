"""The study through a real SLURM: the same results as yade-batch, requeued runs that end as
runs never stopped, and a failing task that leaves the others and is named by the analysis."""
import os
import shutil
import time

import numpy as np
import pytest

from store import results
from store.paths import bed_folder, run_folder
from tests.conftest import REPO
from tests.test_failed_jobs import with_a_broken_bed

pytestmark = [pytest.mark.yade, pytest.mark.slurm]   # starts YADE (and a one-node SLURM)

SMOKE_RUNS = ("case5_P3.6_seed1", "case5_P0.71_seed1")
LONG = "description case P_plus preset seed duration_t_plus ramp_t_plus checkpoint_t_plus\n" + "".join(
    f"{name} 5 3.6 'smoke' 1 8 0.5 1\n" for name in ("straight", "requeued", "warned"))


def outputs(root, name):
    run = run_folder(root, "smoke", name)
    state = np.load(os.path.join(run, "final_state.npz"))
    return open(os.path.join(run, "timeseries.csv")).read(), {k: state[k] for k in state.files}


def submit(slurm, root, *extra, table=None):
    """./run_all.sh through SLURM: the smoke study, or a table file of one's own."""
    return slurm.run(["./run_all.sh", table or "smoke", "--scheduler", "slurm", "--results", root, *extra], cwd=REPO,
                     timeout=600)


def slurm_folder(root, study="smoke"):
    return os.path.join(root, "slurm", study)


def job_ids(root, study="smoke"):
    return results.read_json(os.path.join(slurm_folder(root, study), "jobs.json"))


def test_smoke_through_slurm_gives_the_results_of_yade_batch(slurm, smoke_study, tmp_path):
    root = str(tmp_path / "results")
    out = submit(slurm, root, "--wait")
    assert out.returncode == 0, out.stdout + out.stderr
    assert "submitted beds" in out.stdout and "follow with: squeue" in out.stdout
    for name in SMOKE_RUNS:
        mine, theirs = outputs(root, name), outputs(smoke_study.root, name)
        assert mine[0] == theirs[0]
        assert all(np.array_equal(mine[1][k], theirs[1][k]) for k in theirs[1])
    assert os.path.exists(os.path.join(root, "reports", "smoke", "report.md"))


def wait_for_checkpoint(root, name, timeout=120):
    folder = os.path.join(run_folder(root, "smoke", name), "checkpoints")
    deadline = time.time() + timeout
    while time.time() < deadline:
        if os.path.isdir(folder) and any(d.isdigit() and int(d) > 0 for d in os.listdir(folder)):
            return
        time.sleep(0.05)
    raise TimeoutError(f"{name}: no checkpoint after {timeout} s")


CRED_RESOLUTION_S = 2       # slurmd revokes a killed job's credential at a time in whole seconds


def requeued_and_released(slurm, task, released):
    """Whether SLURM has done with a requeued task's last run: squeue shows it PENDING (no longer COMPLETING:
    slurmd has ended the killed run and revoked its credential) and the node has left COMPLETING, for longer
    than the revocation's time resolution (``released``: when each task was first seen so). A start forced
    before that reaches slurmd as the launch of a job whose credential it revoked in that second ("already
    killed, do not launch batch job"), and the task fails."""
    state = slurm.run(["squeue", "-h", "-j", task, "-o", "%T"]).stdout.strip()
    node = slurm.run(["sinfo", "-h", "-N", "-o", "%T"]).stdout.strip()
    if state != "PENDING" or "completing" in node:
        released.pop(task, None)
        return False
    return time.time() - released.setdefault(task, time.time()) > CRED_RESOLUTION_S


def test_runs_requeued_or_warned_while_running_end_as_a_run_never_stopped(slurm, smoke_study, tmp_path):
    root = str(tmp_path / "results")
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    table = os.path.join(root, "long.table")
    open(table, "w").write(LONG)
    out = submit(slurm, root, table=table)
    assert out.returncode == 0, out.stdout + out.stderr
    array = job_ids(root, "long")["runs-smoke-case5_seed1"]
    tasks = {"requeued": f"{array}_1", "warned": f"{array}_2"}
    wait_for_checkpoint(root, "requeued")
    assert slurm.run(["scontrol", "requeue", tasks["requeued"]]).returncode == 0        # killed, put back
    wait_for_checkpoint(root, "warned")
    assert slurm.run(["scancel", "--signal=USR1", "--batch", tasks["warned"]]).returncode == 0   # the time-limit warning
    deadline, released = time.time() + 300, {}     # 120 s ran out once in a full suite
    while time.time() < deadline and any(results.read_json(os.path.join(run_folder(root, "smoke", n), "meta.json"))
                                         .get("status") != "complete" for n in tasks):
        for task in tasks.values():           # a requeued job waits for its BeginTime (~2 min): start it sooner,
            if requeued_and_released(slurm, task, released):    # once SLURM has done with its last run
                slurm.run(["scontrol", "update", f"JobId={task}", "StartTime=now"])
        time.sleep(0.5)
    slurm.wait_idle(job_ids(root, "long")["analysis"])
    logs = {n: open(os.path.join(slurm_folder(root, "long"), f"runs-smoke-case5_seed1-{array}_{k}.out")).read()
            for k, n in ((1, "requeued"), (2, "warned"))}
    assert "stopping at the next checkpoint" in logs["warned"] and "requeueing job" in logs["warned"]
    straight = outputs(root, "straight")
    for name in tasks:
        meta = results.read_json(os.path.join(run_folder(root, "smoke", name), "meta.json"))
        assert meta["status"] == "complete" and meta["resumed"] >= 1, (name, logs[name])
        mine = outputs(root, name)
        assert mine[0] == straight[0], name
        assert all(np.array_equal(mine[1][k], straight[1][k]) for k in straight[1]), name


def test_a_failing_task_leaves_the_others_and_the_report_names_it(slurm, smoke_study, tmp_path):
    root = str(tmp_path / "results")
    table = with_a_broken_bed(smoke_study.root, root).table
    out = submit(slurm, root, "--wait", table=table)
    assert out.returncode != 0
    assert results.read_json(os.path.join(run_folder(root, "smoke", "good"), "meta.json"))["status"] == "complete"
    folder = slurm_folder(root, "two")
    analysis = open(next(os.path.join(folder, f) for f in os.listdir(folder) if f.startswith("analysis-"))).read()
    assert "not complete: broken" in analysis
    assert "broken (" in open(os.path.join(root, "reports", "two", "report.md")).read()


def test_dry_run_prints_every_job_and_submits_nothing(slurm, tmp_path):
    root = str(tmp_path / "results")
    out = submit(slurm, root, "--dry-run", "--time", "00:20:00", "--threads", "2", "--partition", "debug")
    assert out.returncode == 0, out.stderr
    for expected in ("--job-name=yergey-beds", "--job-name=yergey-runs-smoke-case5_seed1", "--job-name=yergey-analysis",
                     "--dependency=afterok:<beds>_0", "--dependency=afterany:<runs-smoke-case5_seed1>",
                     "--signal=B:USR1@", "--requeue", "--time=00:20:00", "--cpus-per-task=2", "--partition=debug",
                     "tools/yade-job --threads=2", "yade_scripts/flow_run.py"):
        assert expected in out.stdout, expected
    assert not os.path.exists(root) and not slurm.run(["squeue", "-h"]).stdout.strip()


def test_bad_slurm_options_get_one_line_and_exit_2(slurm, tmp_path):
    for extra, message in ((["--time", "soon"], "time: 'soon' not allowed"), (["--threads", "0"], "threads: 0 not allowed"),
                           (["--mem", "lots"], "mem: 'lots' not allowed")):
        out = submit(slurm, str(tmp_path / "r"), "--dry-run", *extra)
        assert out.returncode == 2 and message in out.stderr and len(out.stderr.strip().splitlines()) == 1, out.stderr
