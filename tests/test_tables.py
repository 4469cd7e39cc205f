"""Every study's committed yade-batch table is the one its declaration generates, parses, and checks;
every table in yade_scripts/ belongs to a study; every run names a bed set and lives in one folder."""
import glob
import os

import pytest

from store import params, paths, tables
from studies import NAMES, all_studies, study

RUN_STUDIES = [s.name for s in all_studies() if s.runs]


@pytest.mark.parametrize("name", RUN_STUDIES)
def test_committed_table_is_current_parses_and_checks(name):
    s = study(name)
    with open(s.table) as f:
        assert f.read() == s.table_text(), f"{s.table} is stale: run /usr/bin/python3 -m studies tables"
    rows = tables.read(s.table)
    assert [r["description"] for r in rows] == [r.description for r in s.runs]
    for row in rows:
        params.check(row)


def test_no_table_without_a_study():
    found = {os.path.basename(p)[:-len(".table")] for p in glob.glob(os.path.join(paths.TABLES, "*.table"))}
    assert found == set(RUN_STUDIES)


def test_runs_shared_between_studies_are_the_same_runs():
    """A run two studies declare (the readings' base reading is the quick and ensemble runs) has one folder and
    one set of parameters."""
    seen = {}
    for s in all_studies():
        for r in s.runs:
            key = (r.bedset, r.description)
            assert seen.setdefault(key, r.params) == r.params, key
    assert ("quick", "case5_P3.6_seed1") in seen and len(NAMES) == len(set(NAMES))


def test_a_study_declaring_one_description_twice_is_refused():
    """yade-batch names a job and its log by the description: a study's table needs each once, even where two
    runs lie in different bed sets."""
    from store.declare import Study, run
    with pytest.raises(ValueError, match="description a declared twice"):
        Study("twice", "one name on two bed sets", (run("a", "smoke"), run("b", "smoke"), run("a", "quick")))


def test_a_table_writes_numbers_in_their_shortest_exact_form():
    text = tables.text("t", "about", ("description", "a", "b", "c"), [dict(description="x", a=30.0, b=0.004927, c="max")])
    assert text.splitlines()[-1] == "x 30 0.004927 'max'"
    assert tables.text("t", "", ("description", "a"), [dict(description="y", a=1.2345678901)]).endswith("1.2345678901\n")


def test_table1s_further_beds_are_where_the_committed_seed_1_runs_resolve_the_motion_below_p_plus_10():
    from analysis import claims
    from store import stored
    from studies import table1
    seed1, _ = stored.of_declared(table1.SEED1, paths.REFERENCE)
    assert list(table1.RESOLVED_BELOW_10) == claims.resolved_for_fit(seed1, claims.Ordinate())
    assert {(r.params["case"], r.params["P_plus"], r.params["seed"]) for r in table1.MORE_BEDS} == \
        {(c, p, seed) for c, p in table1.RESOLVED_BELOW_10 for seed in (2, 3)}
