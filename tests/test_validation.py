"""Bad input: one line naming the field and what is allowed, a non-zero exit, results untouched."""
import hashlib
import os
import shutil
import subprocess

import pytest

from store import results
from engines import units
from engines.contacts import Contacts
from tests.conftest import REPO
from store import params
from store.paths import bed_folder, run_folder
from store.declare import Study, run as declared
from store.setups import BEDSETS as PRESETS
from studies import pipeline

pytestmark = pytest.mark.yade   # starts YADE

HEADER = "description case P_plus preset seed duration_t_plus ramp_t_plus"
GOOD = "ok 5 3.6 'smoke' 1 1.5 0.5"
PYTHON = "/usr/bin/python3"


def tree_digest(root):
    h = hashlib.sha256()
    for folder, _, files in sorted(os.walk(root)):
        for f in sorted(files):
            path = os.path.join(folder, f)
            h.update(path.encode() + open(path, "rb").read())
    return h.hexdigest()


@pytest.fixture
def results_root(smoke_study, tmp_path):
    """A results folder holding the smoke bed and one complete run, and a bed of the wrong case."""
    root = str(tmp_path / "results")
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 4, 1))
    shutil.copytree(run_folder(smoke_study.root, "smoke", "case5_P3.6_seed1"), run_folder(root, "smoke", "ok"))
    return root


BAD = [
    ("unknown case", "x 7 3.6 'smoke' 1 1.5 0.5", "case: 7 not allowed (1 to 6)"),
    ("P+ zero", "x 5 0 'smoke' 1 1.5 0.5", "P_plus: 0 not allowed (0 < P_plus <= 50)"),
    ("P+ negative", "x 5 -1 'smoke' 1 1.5 0.5", "P_plus: -1 not allowed"),
    ("P+ out of range", "x 5 80 'smoke' 1 1.5 0.5", "P_plus: 80 not allowed"),
    ("non-numeric", "x 5 abc 'smoke' 1 1.5 0.5", "P_plus: 'abc'"),
    ("unquoted string", "x 5 3.6 smoke 1 1.5 0.5", "preset: 'smoke'"),
    ("missing value", "x 5 3.6 'smoke' 1 1.5", "6 values for 7 columns"),
    ("yade-batch's default marker", "x 5 * 'smoke' 1 1.5 0.5", "P_plus: '*'"),
    ("unknown preset", "x 5 3.6 'huge' 1 1.5 0.5", f"preset: 'huge' not allowed ({', '.join(PRESETS)})"),
    ("duration zero", "x 5 3.6 'smoke' 1 0 0.5", "duration_t_plus: 0 not allowed (0 < duration_t_plus"),
    ("duration negative", "x 5 3.6 'smoke' 1 -3 0.5", "duration_t_plus: -3 not allowed"),
]


def run(table_text, root, tmp_path, extra_header=""):
    table = tmp_path / "bad.table"
    table.write_text(HEADER + extra_header + "\n" + table_text + "\n")
    return subprocess.run([PYTHON, "yade_scripts/flow_run.py", f"{table}:2"], cwd=REPO, capture_output=True,
                          text=True, env=dict(os.environ, STUDY_RESULTS=root), timeout=120)


@pytest.mark.parametrize("what,line,message", BAD, ids=[b[0] for b in BAD])
def test_bad_table_value(results_root, tmp_path, what, line, message):
    before = tree_digest(results_root)
    out = run(line, results_root, tmp_path)
    assert out.returncode != 0
    err = out.stderr.strip().splitlines()
    assert len(err) == 1 and message in err[0], out.stderr
    assert tree_digest(results_root) == before


def test_refresh_period_beyond_the_drag_stability_limit(results_root, tmp_path):
    limit = params.max_iter_period(units.case(5))
    before = tree_digest(results_root)
    out = run(f"x 5 3.6 'smoke' 1 1.5 0.5 {limit + 1}", results_root, tmp_path, " iter_period")
    assert out.returncode != 0 and f"iter_period: {limit + 1} breaks" in out.stderr and f"1 to {limit}" in out.stderr
    assert len(out.stderr.strip().splitlines()) == 1 and tree_digest(results_root) == before
    assert run(f"x 5 3.6 'smoke' 1 1.5 0.5 {limit}", results_root, tmp_path, " iter_period").returncode == 0


def test_missing_bed(results_root, tmp_path):
    before = tree_digest(results_root)
    out = run("x 5 3.6 'smoke' 9 1.5 0.5", results_root, tmp_path)
    assert out.returncode != 0 and "bed:" in out.stderr and "missing" in out.stderr
    assert tree_digest(results_root) == before


def test_bed_of_another_case(results_root, tmp_path):
    before = tree_digest(results_root)
    out = run("x 4 3.6 'smoke' 1 1.5 0.5", results_root, tmp_path)
    assert out.returncode != 0 and "belongs to case 5" in out.stderr
    assert tree_digest(results_root) == before


def test_bed_of_another_friction_velocity(results_root, tmp_path):
    """A Shields-sweep run finds its bed by its u*; a bed settled at another u* is refused."""
    shutil.copytree(bed_folder(results_root, "smoke", 5, 1), bed_folder(results_root, "smoke", 5, 1, 0.008))
    before = tree_digest(results_root)
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 0.008", results_root, tmp_path, " u_star")
    assert out.returncode != 0 and "u* = 0.011 m/s), not case 5 (u_star, u* = 0.008 m/s)" in out.stderr
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 0.009", results_root, tmp_path, " u_star")
    assert out.returncode != 0 and "build it with yade_scripts/build_bed.py --case 5 --u-star 0.009 --out" in out.stderr
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 0.5", results_root, tmp_path, " u_star")
    assert out.returncode != 0 and out.stderr.strip() == "error: u_star: 0.5 not allowed (0, or 0.001 <= u_star <= 0.1)"
    assert tree_digest(results_root) == before


def test_unknown_column(results_root, tmp_path):
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 3", results_root, tmp_path, " speed")
    assert out.returncode != 0 and "speed: not a parameter" in out.stderr


def test_a_study_with_a_bad_run_is_refused_before_any_simulation(results_root, tmp_path):
    study = Study("bad", "a good run and a bad one", (declared("good", "smoke"), declared("x", "smoke", duration_t_plus=-3)),
                  folder=str(tmp_path))
    results.atomic_write(study.table, study.table_text())
    before = tree_digest(results_root)
    with pytest.raises(ValueError, match="duration_t_plus: -3 not allowed"):
        pipeline.run(study, 1, results_root)
    assert tree_digest(results_root) == before


def test_a_stale_table_is_refused(tmp_path):
    study = Study("stale", "one run", (declared("good", "smoke"),), folder=str(tmp_path))
    results.atomic_write(study.table, study.table_text().replace("1.5", "2.5"))
    with pytest.raises(ValueError, match="is not the table studies/stale.py declares"):
        pipeline.validate(study)


@pytest.mark.parametrize("args,message", [(["huge"], "study: 'huge' is not a study (allowed: smoke, quick"),
                                          (["smoke", "--jobs", "0"], "jobs: 0 not allowed"),
                                          (["smoke", "--frobnicate"], "--frobnicate: not an option of run"),
                                          (["smoke", "--scheduler", "pbs"], "scheduler 'pbs' not allowed")])
def test_run_all_bad_options(args, message):
    out = subprocess.run(["./run_all.sh"] + args, cwd=REPO, capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and message in out.stderr and len(out.stderr.strip().splitlines()) == 1


def test_a_run_another_process_holds_is_not_started_twice(results_root, tmp_path):
    folder = run_folder(results_root, "smoke", "x")
    held = results.hold_lock(folder)
    before = tree_digest(results_root)
    out = run("x 5 3.6 'smoke' 1 1.5 0.5", results_root, tmp_path)
    assert out.returncode != 0 and "another process is running it" in out.stderr
    assert tree_digest(results_root) == before
    held.close()
    assert results.hold_lock(folder) is not None            # released with its holder, never stale


def test_bed_of_other_contacts(results_root, tmp_path):
    """A contact-variant run finds its bed by its contacts; a bed of other contacts is refused."""
    variant = bed_folder(results_root, "smoke", 5, 1, 0.0, Contacts(10.0, 0.3, 0.65))
    shutil.copytree(bed_folder(results_root, "smoke", 5, 1), variant)
    assert variant.endswith("case5_E10_mu0.3_seed1")
    columns = " young_factor friction iter_period"
    before = tree_digest(results_root)
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 10 0.3 158", results_root, tmp_path, columns)
    assert out.returncode != 0 and "has the contacts Contacts(young_factor=1.0, friction=0.5" in out.stderr
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 10 0.7 158", results_root, tmp_path, columns)
    assert out.returncode != 0 and "--young-factor 10 --friction 0.7 --restitution 0.65 --law hertz --twist 0 --from" in out.stderr
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 1 0.5 300", results_root, tmp_path, columns)     # the limit is in time:
    assert out.returncode != 0 and "(allowed: 1 to 235," in out.stderr                      # sqrt(10) more steps
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 10 0.3 300", results_root, tmp_path, columns)    # on the 10x stiffer bed
    assert out.returncode != 0 and "has the contacts" in out.stderr
    out = run("x 5 3.6 'smoke' 1 1.5 0.5 0.5 0.5 50", results_root, tmp_path, columns)
    assert out.returncode != 0 and out.stderr.strip() == "error: young_factor: 0.5 not allowed (1 <= young_factor <= 10^4)"
    assert tree_digest(results_root) == before
