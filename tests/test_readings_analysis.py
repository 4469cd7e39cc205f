"""The readings analysis (analysis/readings.py) on synthetic runs: each reading's name from its run columns,
the combination rule fixed before the runs, and the top layer read from the mean top."""
import types

import numpy as np

from analysis import claims, readings
from store import paths, results, stored
import studies.readings
from tests import synthetic


def test_every_reading_is_named_back_from_its_columns_and_a_mix_no_reading_declares_is_none():
    for name, columns, _ in readings.READINGS:
        assert readings.reading_of(dict(columns, P_plus=3.6, preset="quick")) == name
    assert readings.reading_of({"drag_law": "difelice_stokes", "buoyancy": 0, "preset": "quick"}) is None


def test_a_run_length_is_a_reading_only_where_it_differs_from_the_domains():
    columns = {name: c for name, c, _ in readings.READINGS}
    assert readings.reading_of(dict(columns["lowering60"], preset="study")) == "lowering"   # 60 t+: the study beds' own
    assert readings.reading_of(dict(columns["lowering"], preset="study", duration_t_plus=30.0)) is None
    assert readings.model_of("lowering60") == "lowering" and readings.model_of("eps2") == "eps2"


def groups_at_36(tmp_path, values, bed_depth=30.0):
    """{reading: [StoredRun]}: one synthetic run at P+ = 3.6 per reading, steady at ``values[reading]``."""
    columns = {name: c for name, c, _ in readings.READINGS}
    for name, vt in values.items():
        synthetic.write_run(str(tmp_path), "quick", 5, 3.6, vt, name=f"{name}_run", params=columns[name],
                            bed_depth=bed_depth)
    runs = synthetic.loaded(str(tmp_path), ["quick"])
    return {name: [r for r in runs if r.name == f"{name}_run"] for name in values}


def test_the_rule_calls_for_a_combination_only_below_seven_tenths_of_the_default(tmp_path):
    line = readings.combination_rule(groups_at_36(tmp_path / "a", {"base": 1.0, "eps2": 0.75, "nobuoyancy": 0.9}))
    assert "eps2 0.75" in line and "calls for no combination" in line
    line = readings.combination_rule(groups_at_36(tmp_path / "b", {"base": 1.0, "eps2": 0.5, "cells4": 0.6,
                                                                   "superficial": 2.0}))
    assert "calls for combining cells4, eps2." in line


def test_the_mean_top_window_is_a_row_over_the_runs_that_recorded_it(tmp_path):
    old = synthetic.write_run(str(tmp_path), "quick", 5, 1.4, 0.1, name="old_run")
    series = results.read_csv(f"{old}/timeseries.csv")          # a run from before the column was recorded
    del series["vt_plus_mean_top"]
    results.write_csv(f"{old}/timeseries.csv", tuple(series), np.array(list(series.values())).T)
    synthetic.write_run(str(tmp_path), "quick", 5, 3.6, 1.0, name="new_run")
    groups = {"base": synthetic.loaded(str(tmp_path), ["quick"])}
    table = readings.rows(groups, [])
    assert [readings.label(n, o) for n, o, _ in table] == [
        "base", "base + v/u0", "base + window from the mean top", "base + v/u0 + window from the mean top"]
    exponent = [row[2][1].measured for row in table]       # the fit needs two P+: only the base rows have them
    assert not exponent[0].startswith("fewer") and exponent[2].startswith("fewer than two")


def test_the_cross_case_runs_are_called_for_within_a_factor_two_of_the_papers_value(tmp_path):
    groups = groups_at_36(tmp_path, {"base": 1.3, "eps2": 0.5, "stokes": 0.6, "superficial": 2.8, "lowering60": 0.3})
    line = readings.cross_case_rule(groups)
    assert line.endswith(": base + v/u0, base + v/u0 + window from the mean top, stokes + v/u0, eps2, eps2 + v/u0, "
                         "lowering60; the models run there: base, stokes, eps2, lowering.")


def test_a_readings_cross_case_claim_is_judged_on_its_models_runs_across_the_cases(tmp_path):
    groups = groups_at_36(tmp_path / "quick", {"base": 1.3, "lowering60": 0.3})
    columns = {name: c for name, c, _ in readings.READINGS}
    for case, vt in zip(range(1, 7), (0.2, 0.25, 0.3, 0.3, 0.3, 0.35)):       # lowering: 0.24 decades apart
        synthetic.write_run(str(tmp_path / "study"), "study", case, 3.6, vt, name=f"lowering_case{case}",
                            params=columns["lowering"], duration=60.0)
    for case, vt in zip(range(1, 7), (0.1, 1.0, 1.3, 1.3, 1.3, 1.3)):         # the base reading: 1.1 decades apart
        synthetic.write_run(str(tmp_path / "study"), "study", case, 3.6, vt, name=f"base_case{case}", duration=60.0)
    cross = synthetic.loaded(str(tmp_path / "study"), ["study"])
    collapse = claims.CLAIMS.index("cross-case scatter at P+ = 3.6")
    verdict = {readings.label(n, o): cs[collapse] for n, o, cs in readings.rows(groups, cross)}
    assert verdict["lowering60"].verdict == claims.AGREES and verdict["lowering60"].measured.startswith("0.243 decades")
    assert verdict["base"].verdict == claims.DIFFERS and verdict["base"].measured.startswith("1.114 decades")
    assert verdict["lowering60"].measured.endswith("(the data span not measured)")   # one P+: no span of its own
    table = readings.across_cases(cross).splitlines()
    assert table[2] == "| reading | case 1 | case 2 | case 3 | case 4 | case 5 | case 6 |"
    assert "| lowering | 0.2 | 0.25 | 0.3 | 0.3 | 0.3 | 0.35 |" in table and "| base | 0.1 | 1 | 1.3 | 1.3 | 1.3 | 1.3 |" in table
    assert "| lowering / base | 2.00 | 0.25 | 0.23 | 0.23 | 0.23 | 0.27 |" in table


def test_a_readings_fig6_claim_is_judged_on_its_models_run_on_the_deep_bed_and_else_not_testable(tmp_path):
    groups = groups_at_36(tmp_path, {"base": 1.0, "stokes": 1.0, "eps2": 1.0}, bed_depth=15.0)   # the quick beds' 15
    columns = {name: c for name, c, _ in readings.READINGS}
    # grains stop 0.8 of the way up a 34-unit bed (27 wall units: agrees), or 0.2 of the way (7: differs)
    synthetic.write_run(str(tmp_path), "depth32", 5, 3.6, 1.0, name="base_deep", bed_depth=34.4)
    synthetic.write_run(str(tmp_path), "depth32", 5, 3.6, 1.0, name="stokes_deep", params=columns["stokes"],
                        bed_depth=34.4, decay=(0.5, 0.5))
    deep = synthetic.loaded(str(tmp_path), ["depth32"])
    fig6 = claims.CLAIMS.index("Fig. 6: grains stop below 28 wall units")
    verdict = {readings.label(n, o): cs[fig6] for n, o, cs in readings.rows(groups, [], deep)}
    assert verdict["base"].verdict == verdict["base + v/u0"].verdict == claims.AGREES
    assert verdict["base"].measured.endswith("wall units, 1 bed")
    assert verdict["stokes"].verdict == claims.DIFFERS
    assert verdict["eps2"].verdict == claims.NOT_TESTABLE and verdict["eps2"].measured == "beds 15 wall units deep"


def test_every_model_is_declared_on_the_deep_bed_once_the_base_reading_first():
    names = [readings.reading_of(r.params) for r in studies.readings.DEEP]
    assert names == list(studies.readings.DEEP_MODELS) and names[0] == "base" and len(set(names)) == len(names)
    assert {readings.model_of(n) for n, _, _ in readings.READINGS} == set(names)
    assert all(r.params["preset"] == "depth32" and r.params["P_plus"] == 3.6 for r in studies.readings.DEEP)


def test_the_declared_cross_case_runs_are_the_models_the_rule_calls_for_on_the_committed_runs():
    groups, _ = readings.grouped(studies.readings.ON_QUICK_BEDS, paths.REFERENCE)
    called = set(readings.called_across_cases(groups)) - {"base"}     # the base reading's: table1's own runs
    assert called == set(studies.readings.ACROSS_CASES)


def test_the_models_declared_on_more_beds_are_those_one_bed_a_case_cannot_decide_on_the_committed_runs():
    cross, _ = stored.of_declared(studies.readings.ACROSS_DECLARED, paths.REFERENCE)
    moves, near = readings.near_the_edge(readings.scatter_by_model(cross))
    assert moves > 0 and set(near) == set(studies.readings.MORE_BEDS_ACROSS)


def test_a_combination_is_set_beside_the_product_of_its_parts_alone(tmp_path):
    groups = groups_at_36(tmp_path, {"base": 1.0, "eps2": 0.8, "nobuoyancy": 0.9, "cells4": 0.8, "lowering": 0.3})
    line = readings.combination_rule(groups)
    assert line.endswith(" lowering (eps2 + nobuoyancy + cells4): 0.30, against 0.58 for the product of its parts alone; "
                         "0 of 1 bed drifting.")


def test_the_window_from_the_mean_top_says_how_many_base_runs_recorded_it():
    def run(preset, recorded):
        series = {"vt_plus": np.zeros(3), **({"vt_plus_mean_top": np.zeros(3)} if recorded else {})}
        return types.SimpleNamespace(series=series, meta={"params": {"preset": preset}})
    groups = {"base": [run("quick", True), run("quick", True), run("quick", False)]}
    cross = [run("study", False)] * 5 + [run("study", True)]
    line = readings.mean_top_reach(groups, cross)
    assert "2 of the base reading's 3 quick-bed runs and 1 of its 6 runs across the six cases" in line
