"""Sweep events in a flow run: off (amplitude 0) is bitwise the run without the option; on,
the fluid at the spheres carries the event's excess and inrush."""
import os
import shutil
import subprocess

import numpy as np
import pytest

from store import results
from store.paths import bed_folder, run_folder
from engines import coupling, sweeps, units
from tests import yade_env  # noqa: F401  (YADE importable)
from tests.conftest import REPO
from yade_scripts import flow

pytestmark = pytest.mark.yade   # starts YADE

CASE = units.case(5)


def test_a_run_with_sweeps_off_is_bitwise_the_run_without_the_option(smoke_study, tmp_path):
    root = str(tmp_path / "results")
    shutil.copytree(bed_folder(smoke_study.root, "smoke", 5, 1), bed_folder(root, "smoke", 5, 1))
    table = tmp_path / "off.table"
    table.write_text("description case P_plus preset seed duration_t_plus ramp_t_plus sweep_amplitude sweep_seed\n"
                     "off 5 3.6 'smoke' 1 1.5 0.5 0.0 5\n")
    out = subprocess.run(["/usr/bin/python3", "yade_scripts/flow_run.py", f"{table}:2"], cwd=REPO, capture_output=True,
                         text=True, env=dict(os.environ, STUDY_RESULTS=root), timeout=300)
    assert out.returncode == 0, out.stderr
    mine, plain = run_folder(root, "smoke", "off"), run_folder(smoke_study.root, "smoke", "case5_P3.6_seed1")
    assert open(os.path.join(mine, "timeseries.csv")).read() == open(os.path.join(plain, "timeseries.csv")).read()
    a, b = np.load(os.path.join(mine, "final_state.npz")), np.load(os.path.join(plain, "final_state.npz"))
    assert all(np.array_equal(a[k], b[k]) for k in b.files)
    meta = results.read_json(os.path.join(mine, "meta.json"))
    assert meta["params"]["sweep_amplitude"] == 0.0 and meta["description"] == "off"    # the table's, not the bed's


def test_during_an_event_the_fluid_at_the_spheres_carries_its_excess_and_inrush(smoke_study):
    bed = flow.load_bed(bed_folder(smoke_study.root, "smoke", 5, 1), CASE)
    events = sweeps.Sweeps(amplitude_plus=3.0, interval_plus=1.0, duration_plus=0.5, seed=2)
    hydro = flow.install(CASE, bed, bed["surface_m"]["max"], 3.6, 50, ramp_t_plus=0.0, sweeps=events)
    now = coupling.current()
    starts, centres = sweeps.events(events)
    from yade import O
    from yade_scripts import scene
    scene.advance(int(round((starts[0] + 0.25) * CASE.time / O.dt)))       # the first event at its peak
    top = hydro.surface + 10 * CASE.length
    y = np.array([centres[0] * events.spacing_plus * CASE.length])
    u, _ = now.fluid_at(np.array([top]), y)
    plain, _ = now.fluid_at(np.array([top]))
    strength = sweeps.strength(events, starts, centres, (O.time - hydro.flow_start) / CASE.time, y / CASE.length)[0]
    assert strength > 0.9                                                  # at the peak (events may overlap)
    assert u[0, 0] - plain[0, 0] == pytest.approx(3.0 * CASE.u_star * strength, rel=1e-12)
    assert u[0, 2] == pytest.approx(-0.4 * 3.0 * CASE.u_star * strength, rel=1e-12)
    deep = np.array([hydro.surface - 3 * CASE.d])
    inside, plain_inside = now.fluid_at(deep, y)[0], now.fluid_at(deep)[0]
    assert 0 < inside[0, 0] - plain_inside[0, 0] < 3.0 * CASE.u_star * strength and inside[0, 2] == 0.0


def test_on_the_coupled_flow_an_event_brings_momentum_from_outside_and_the_fluid_budget_still_closes(smoke_study):
    from yade import O
    from yade_scripts import scene
    bed = flow.load_bed(bed_folder(smoke_study.root, "smoke", 5, 1), CASE)
    flow.fix_bottom_row(bed, CASE.d)
    events = sweeps.Sweeps(amplitude_plus=3.0, interval_plus=1.0, duration_plus=0.5, seed=8)
    starts, _ = sweeps.events(events)
    assert 0.3 < starts[0] < 1.0                                                   # after the ramp
    flow.install(CASE, bed, bed["surface_m"]["max"], 3.6, 50, profile_kind="coupled", ramp_t_plus=0.1,
                 fluid_dz_d=0.25, sweeps=events)
    now = coupling.current()
    scene.advance(int(round((starts[0] - 0.05) * CASE.time / O.dt)))              # before the first event
    before = now.budget()
    assert before["sweep_impulse"] == 0.0 and abs(before["residual"]) < 1e-9
    scene.advance(int(round(0.3 * CASE.time / O.dt)))                              # into it
    during = now.budget()
    assert during["sweep_impulse"] > 0 and abs(during["residual"]) < 1e-9 and during["refreshes"] > before["refreshes"]
