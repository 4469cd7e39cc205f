import os
import subprocess
import time
from dataclasses import dataclass

import pytest

from engines import arithmetic  # noqa: F401  (first: pins numpy's kernels before its import)
from store.paths import REPO, script_env
from tests import sockets

pytest_plugins = ["tests.ci_skips"]
os.environ.update(script_env())     # the package's scripts the tests start find the package, as the launchers give it


@dataclass
class Study:
    root: str          # the --results folder
    output: str        # what run_all.sh printed
    sockets: dict      # {(address, port): command} seen listening while it ran


@pytest.fixture(scope="session")
def smoke_study(tmp_path_factory):
    """./run_all.sh smoke into a temporary folder, its processes watched for sockets."""
    root = str(tmp_path_factory.mktemp("results"))
    log = os.path.join(root, "run_all.out")
    seen = {}
    with open(log, "w") as out:
        proc = subprocess.Popen(["./run_all.sh", "smoke", "--results", root], cwd=REPO,
                                stdout=out, stderr=subprocess.STDOUT)
        deadline = time.time() + 900
        while proc.poll() is None and time.time() < deadline:
            seen.update(sockets.listening(proc.pid))
            time.sleep(0.05)
        if proc.poll() is None:
            proc.kill()
    output = open(log).read()
    assert proc.returncode == 0, output[-4000:]
    return Study(root, output, seen)


@pytest.fixture(scope="session")
def slurm(tmp_path_factory):
    """A real one-node SLURM in a network namespace of its own (tests/slurm_cluster.py)."""
    from tests import slurm_cluster
    why = slurm_cluster.unavailable()
    if why:
        pytest.skip(f"SLURM: {why}")
    cluster = slurm_cluster.Cluster(str(tmp_path_factory.mktemp("slurm"))).start()
    yield cluster
    cluster.stop()
