"""The Brinkman profile as the prescribed flow of a run."""
import dataclasses
import os
import shutil
import subprocess

import numpy as np
import pytest

from analysis import penetration
from store import results
from engines import coupling, units
from tests import yade_env  # noqa: F401
from tests.conftest import REPO
from yade_scripts import flow, scene
from store.paths import bed_folder, run_folder

pytestmark = pytest.mark.yade   # starts YADE

CASE = units.case(5)


def test_a_tabulated_eq9_gives_the_forces_of_eq9(smoke_study):
    bed = flow.load_bed(bed_folder(smoke_study.root, "smoke", 5, 1), CASE)
    flow.fix_bottom_row(bed, CASE.d)
    hydro = flow.install(CASE, bed, bed["surface_m"]["max"], 3.6, 50, ramp_t_plus=0.0)
    scene.advance(60)
    exact, _ = coupling.current().compute()
    z = np.linspace(bed["bottom_m"], hydro.surface, 20001)
    u, du = coupling.prescribed(hydro, z)
    table = dataclasses.replace(hydro, profile_table=[z.tolist(), u.tolist(), du.tolist()])
    coupling.set_params(**dataclasses.asdict(table))
    tabulated, _ = coupling.current().compute()
    assert coupling.current().params.profile_table is not None
    np.testing.assert_allclose(tabulated, exact, rtol=1e-4, atol=1e-12)


def test_flow_run_with_the_beds_own_brinkman_profile(smoke_study, tmp_path):
    root = str(tmp_path)
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    table = tmp_path / "b.table"
    table.write_text("description case P_plus preset seed duration_t_plus ramp_t_plus profile\n"
                     "brink 5 3.6 'smoke' 1 1.0 0.5 'brinkman'\n")
    subprocess.run(["/usr/bin/python3", "yade_scripts/flow_run.py", f"{table}:2"], cwd=REPO, check=True,
                   capture_output=True, env=dict(os.environ, STUDY_RESULTS=root), timeout=300)
    meta = results.read_json(os.path.join(run_folder(root, "smoke", "brink"), "meta.json"))
    bed = results.read_json(os.path.join(bed_folder(root, "smoke", 5, 1), "bed.json"))
    assert meta["status"] == "complete" and meta["params"]["profile"] == "brinkman"
    assert meta["effective_p_plus"] == pytest.approx(penetration.solve_bed(bed, "drag")[2]["max"], rel=1e-3)
    profile = results.read_csv(os.path.join(run_folder(root, "smoke", "brink"), "profiles.csv"))
    inside = profile["y_plus"] < -2
    assert np.all(profile["u_plus"][inside] < 3.6 * np.exp(profile["y_plus"][inside] / 3.6))


def test_penetration_report_of_the_smoke_bed(smoke_study):
    text = penetration.report(smoke_study.root, os.path.join(smoke_study.root, "reports", "penetration"))["penetration"]
    assert "| smoke/beds/case5_seed1 |" in text
    bed = results.read_json(os.path.join(bed_folder(smoke_study.root, "smoke", 5, 1), "bed.json"))
    p_eff = penetration.solve_bed(bed, "drag")[2]
    assert 0 < p_eff["mean_top"] < p_eff["max"] < 3.6          # the bed implies less than Gyr & Schmid's slip
