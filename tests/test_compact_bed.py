"""A bed stored compact (yade_scripts/compact_bed.py) gives, bit for bit, the flow run of its scene with the
contacts remade, on the smoke and quick beds; a run that would not remake its contacts is refused."""
import os
import shutil
import subprocess

import numpy as np
import pytest

from store import paths, results
from store.paths import bed_folder, run_folder
from tests.conftest import REPO

pytestmark = pytest.mark.yade   # starts YADE
PYTHON = "/usr/bin/python3"
COLUMNS = "description case P_plus preset seed duration_t_plus ramp_t_plus checkpoint_t_plus remake_contacts\n"


def script(args, root=None):
    env = paths.script_env(**({"STUDY_RESULTS": root} if root else {}))
    return subprocess.run([PYTHON] + args, cwd=REPO, env=env, capture_output=True, text=True, timeout=600)


def two_roots(tmp_path, source, bedset):
    """A results root with the bed as its scene, another with it as compact state only."""
    roots = [str(tmp_path / "scene"), str(tmp_path / "compact")]
    for root in roots:
        shutil.copytree(source, bed_folder(root, bedset, 5, 1))
    compact = bed_folder(roots[1], bedset, 5, 1)
    done = script(["yade_scripts/compact_bed.py", compact])
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    os.remove(os.path.join(compact, paths.BED_SCENE))
    return roots


def run(root, bedset, remake=1, duration=1.0):
    table = os.path.join(root, "compact.table")
    open(table, "w").write(COLUMNS + f"compact 5 3.6 {bedset!r} 1 {duration} 0.5 0.5 {remake}\n")
    return script(["yade_scripts/flow_run.py", f"{table}:2"], root)


@pytest.fixture(params=["smoke", "quick"])
def bed(request):
    if request.param == "quick":
        return os.path.join(paths.REFERENCE, "quick", "beds", "case5_seed1"), "quick"
    return bed_folder(request.getfixturevalue("smoke_study").root, "smoke", 5, 1), "smoke"


def test_a_run_from_the_compact_bed_is_the_run_from_its_scene_with_the_contacts_remade(tmp_path, bed):
    source, bedset = bed
    roots = two_roots(tmp_path, source, bedset)
    for root in roots:
        done = run(root, bedset)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    runs = [run_folder(root, bedset, "compact") for root in roots]
    scene_state, compact_state = (np.load(os.path.join(r, "final_state.npz")) for r in runs)
    assert all(np.array_equal(scene_state[k], compact_state[k]) for k in scene_state.files)
    series = [open(os.path.join(r, "timeseries.csv")).read() for r in runs]
    assert series[0].count("\n") > 5 and series[0] == series[1]
    compact = os.path.join(bed_folder(roots[1], bedset, 5, 1), paths.BED_COMPACT)
    assert os.path.getsize(compact) < os.path.getsize(os.path.join(source, paths.BED_SCENE))


def test_a_run_that_keeps_its_loaded_contacts_is_refused_on_a_compact_bed_naming_the_field(tmp_path):
    roots = two_roots(tmp_path, os.path.join(paths.REFERENCE, "quick", "beds", "case5_seed1"), "quick")
    done = run(roots[1], "quick", remake=0)
    assert done.returncode != 0
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("remake_contacts:") and "remake_contacts 1" in last
    assert not os.path.exists(os.path.join(run_folder(roots[1], "quick", "compact"), "timeseries.csv"))


def test_the_compact_bed_is_plain_arrays_that_numpy_reads_without_yade(tmp_path):
    roots = two_roots(tmp_path, os.path.join(paths.REFERENCE, "quick", "beds", "case5_seed1"), "quick")
    with np.load(os.path.join(bed_folder(roots[1], "quick", 5, 1), paths.BED_COMPACT), allow_pickle=False) as a:
        n = results.read_json(os.path.join(roots[1], "quick", "beds", "case5_seed1", "bed.json"))["n_spheres"]
        assert a["body.pos"].shape[1] == 3 and a["body.pos"].dtype == np.float64
        assert int((a["body.mask"] == 1).sum()) == n
        ends = a["contact.ends"]
        assert ends.shape[1] == 2 and (ends[:, 0] < ends[:, 1]).all() and ends.max() < len(a["body.radius"])
        assert np.allclose(np.linalg.norm(a["contact.geom.normal"], axis=1), 1.0)
