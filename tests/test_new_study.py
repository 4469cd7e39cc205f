"""A new study is one new file: in a scratch copy of the package, a file that defines STUDY is listed, runs end to
end (its table written from the declaration), and gets its page on its first report --docs."""
import os
import shutil
import subprocess

import pytest

from store.paths import REPO, bed_folder

pytestmark = pytest.mark.yade   # runs a flow run

MINE = '''"""One smoke run at P+ = 3.6: a study added as one file."""
from store.declare import Study, run
from studies import figures_of_the_paper

RUNS = (run("case5_P3.6_seed1", "smoke", 5, 3.6),)
STUDY = Study("mine", "one smoke run at P+ = 3.6", RUNS, figures_of_the_paper.report("mine", "mine"))
'''


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    """A copy of the package without its results and reference runs, with studies/mine.py added."""
    root = tmp_path_factory.mktemp("package")
    copy = root / "package"
    shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns("reference", "results", ".git", "__pycache__"))
    (copy / "studies" / "mine.py").write_text(MINE)
    return copy


def studies(copy, *args, **kw):
    env = dict(os.environ, PYTHONPATH=str(copy))
    return subprocess.run(["/usr/bin/python3", "-m", "studies", *args], cwd=copy, env=env, capture_output=True,
                          text=True, timeout=900, **kw)


def test_a_file_that_defines_study_is_listed(scratch):
    listed = studies(scratch, "list")
    assert listed.returncode == 0 and "| [mine](docs/studies/mine.md) | 1 | one smoke run at P+ = 3.6 |" in listed.stdout


def test_the_new_study_runs_end_to_end_and_gets_its_table_and_page(scratch, smoke_study):
    results = scratch / "results"
    bed = bed_folder(smoke_study.root, "smoke", 5, 1)
    shutil.copytree(bed, bed_folder(str(results), "smoke", 5, 1))         # the smoke study's bed: no rebuild
    ran = studies(scratch, "run", "mine", "--results", str(results), "--jobs", "1")
    assert ran.returncode == 0, ran.stdout[-3000:] + ran.stderr[-3000:]
    assert "table: yade_scripts/mine.table written from studies/mine.py" in ran.stdout
    assert (scratch / "yade_scripts" / "mine.table").read_text().splitlines()[2].startswith("case5_P3.6_seed1 ")
    assert (results / "reports" / "mine" / "report.md").exists()
    assert not (scratch / "docs" / "studies" / "mine.md").exists()
    documented = studies(scratch, "report", "mine", "--results", str(results), "--docs")
    assert documented.returncode == 0, documented.stderr
    page = (scratch / "docs" / "studies" / "mine.md").read_text()
    assert page.startswith("# mine: one smoke run at P+ = 3.6") and "case5_P3.6_seed1" in page
