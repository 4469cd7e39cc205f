"""One run of a study fails: the others complete, the check names it, the exit is non-zero, the report
is written all the same."""
import os
import shutil

import pytest

from store import results
from store.declare import Study, run
from store.paths import bed_folder, run_folder
from studies import pipeline

pytestmark = pytest.mark.yade   # starts YADE


def with_a_broken_bed(smoke_root, root):
    """A results folder with the smoke bed (seed 1) and a bed whose scene is damaged (seed 2), and a study
    of a run on each ('good', 'broken') whose table lives in ``root``."""
    shutil.copytree(bed_folder(smoke_root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    broken = bed_folder(root, "smoke", 5, 2)
    shutil.copytree(bed_folder(smoke_root, "smoke", 5, 1), broken)
    with open(os.path.join(broken, "bed.yade.gz"), "r+b") as f:
        f.truncate(200)
    study = Study("two", "a good run and one on a damaged bed", (run("good", "smoke"), run("broken", "smoke", seed=2)),
                  folder=root)
    results.atomic_write(study.table, study.table_text())
    return study


def test_one_failing_run_leaves_the_others_and_fails_the_study(smoke_study, tmp_path, capsys):
    root = str(tmp_path / "results")
    study = with_a_broken_bed(smoke_study.root, root)
    assert pipeline.run(study, 2, root) == 1
    assert results.read_json(os.path.join(run_folder(root, "smoke", "good"), "meta.json"))["status"] == "complete"
    assert "runs: 1 of 2 complete; not complete: broken" in capsys.readouterr().out
    assert pipeline.run_status(root, "smoke", "broken") != "complete"
