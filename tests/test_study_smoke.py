"""The smoke study end to end (./run_all.sh smoke, headless), its bed, and a regression run."""
import json
import os

import numpy as np
import pytest

from store import results
from engines import coupling, measures, rest, units
from tests import yade_env  # noqa: F401  (YADE importable)
from yade import O
from yade_scripts import flow, scene
from store.paths import bed_folder, run_folder

pytestmark = pytest.mark.yade   # starts YADE

REFERENCE = os.path.join(os.path.dirname(__file__), "reference", "smoke.json")
REST = rest.Criterion()      # a settled bed: the mean speed below the 99th percentile under REST.mean_speed u*
CASE = units.case(5)


@pytest.fixture(scope="module")
def smoke(smoke_study):
    return smoke_study.root, smoke_study.output


def test_smoke_leaves_every_file(smoke):
    root, out = smoke
    bed = os.path.join(bed_folder(root, "smoke", 5, 1))
    assert os.path.exists(os.path.join(bed, "bed.yade.gz"))
    for name in ("case5_P3.6_seed1", "case5_P0.71_seed1"):
        run = run_folder(root, "smoke", name)
        for f in ("timeseries.csv", "profiles.csv", "meta.json"):
            assert os.path.getsize(os.path.join(run, f)) > 100
        assert any(f.endswith(".vtk") for f in os.listdir(run))
        meta = results.read_json(os.path.join(run, "meta.json"))
        assert meta["status"] == "complete" and meta["threads"] == 1 and meta["yade_version"] == "2023.02a"
        assert {"seed", "case", "P_plus"} <= set(meta["params"]) and meta["git_commit"]
        series = results.read_csv(os.path.join(run, "timeseries.csv"))
        assert series["t_plus"][-1] == pytest.approx(1.5) and np.isfinite(series["vt_plus"]).all()
    for f in ("fig3.png", "fig4.png", "fig5.png", "fig6.png", "fig7.png", "table1.csv", "report.md"):
        assert os.path.exists(os.path.join(root, "reports", "smoke", f))
    log = open(os.path.join(root, "logs", "smoke", "case5_P3.6_seed1.log")).read()
    assert "t+ =" in log and "%" in log and "ETA" in log        # progress of each run, in its log
    assert "runs: 2 of 2 complete" in out


def test_bed_metadata_carries_porosity_depth_overlap_and_criterion(smoke):
    bed = results.read_json(os.path.join(bed_folder(smoke[0], "smoke", 5, 1), "bed.json"))
    assert bed["status"] == "settled" and bed["settle"]["mean_speed_u_star"] < REST.mean_speed
    assert "mean |v|" in bed["settle"]["criterion"]["text"] and bed["settle"]["why_not"] == ""
    assert len(bed["settle"]["history"]["t_plus"]) >= REST.window and 3 < bed["coordination"] < 7
    assert 0 < bed["max_relative_overlap"] < 0.01
    assert set(bed["surface_m"]) == set(measures.SURFACE_METHODS)
    assert bed["surface_m"]["mean_top"] < bed["surface_m"]["max"]
    phi = np.array(bed["porosity_profile"]["phi"])
    assert 0.45 < phi.max() < 0.75 and phi[-1] == 0
    assert bed["bed_depth_d"]["max"] > 2.5 and bed["medium"] == "fluid"


def load_smoke_bed(root):
    bed = flow.load_bed(bed_folder(root, "smoke", 5, 1), CASE)
    return bed


def bed_speeds():
    return np.array([b.state.vel.norm() for b in O.bodies if b.dynamic and b.mask == coupling.MASK_BED])


def test_settled_bed_is_at_rest(smoke):
    load_smoke_bed(smoke[0])
    assert rest.sample(bed_speeds() / CASE.u_star, 0, [])["mean"] < REST.mean_speed


def test_with_the_flow_off_the_top_layer_stays_at_rest(smoke):
    bed = load_smoke_bed(smoke[0])
    flow.fix_bottom_row(bed, CASE.d)
    surface = bed["surface_m"]["max"]
    hydro = flow.install(CASE, bed, surface, 3.6, 50, ramp_t_plus=0.0)
    coupling.set_params(shear_rate=0.0)                 # quiescent fluid: no flow at all
    top = [b for b in O.bodies if b.dynamic and b.state.pos[2] > surface - 2 * CASE.d]
    assert top and hydro.shear_rate > 0
    for _ in range(5):
        scene.advance(int(0.4 * CASE.time / O.dt))
        speeds = np.array([abs(b.state.vel[0]) for b in top]) / CASE.u_star
        assert rest.sample(speeds, 0, [])["mean"] < REST.mean_speed     # a rattler aside, as the bed was accepted


OTHER_MACHINE_RTOL = 0.10    # another arithmetic settles another bed: the quick beds' spread is 3.4 %, and
                             # a 66-sphere bed's is larger (~sqrt(6) x, by sphere count)
LOCKED_U_STAR = 1e-2         # P+ = 0.71 is locked on every bed: only settling creep remains


def test_smoke_run_reproduces_stored_reference_numbers(smoke):
    """Bit for bit on a machine of a stored arithmetic (every CPU with AVX2 and FMA computes what the
    AMD EPYC that stored it computed: engines/arithmetic.py); elsewhere the same physics: P+ = 3.6
    within the bed-to-bed spread of every stored bed, P+ = 0.71 locked."""
    refs = json.load(open(REFERENCE))["references"]
    root = smoke[0]
    bed = results.read_json(os.path.join(bed_folder(root, "smoke", 5, 1), "bed.json"))
    final = {name: results.read_json(os.path.join(run_folder(root, "smoke", name), "meta.json"))["final_vt_plus"]
             for name in refs[0]["final_vt_plus"]}
    assert all(bed["n_spheres"] == r["n_spheres"] for r in refs)
    same = [r for r in refs if results.same_arithmetic(r["machine"], results.machine())]
    if same:
        for name, expected in same[0]["final_vt_plus"].items():
            assert final[name] == expected, name
        return
    print(f"this machine's arithmetic is not in {REFERENCE}: checked within the bed-to-bed spread; {final}")
    for r in refs:
        assert final["case5_P3.6_seed1"] == pytest.approx(r["final_vt_plus"]["case5_P3.6_seed1"], rel=OTHER_MACHINE_RTOL)
    assert abs(final["case5_P0.71_seed1"]) < LOCKED_U_STAR
