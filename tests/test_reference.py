"""The committed reference results: harvested safely, restored without loss, complete, clean and compact
(tests/test_docs.py checks that they regenerate the documentation's generated blocks exactly)."""
import glob
import gzip
import os

import numpy as np

from store import archive, paths, results, setups
from tests import synthetic


def make_runs(root):
    clean = synthetic.write_run(root, "quick", 5, 3.6, 1.0)
    dirty = synthetic.write_run(root, "quick", 5, 1.4, 0.1)
    meta = results.read_json(os.path.join(dirty, "meta.json"))
    results.write_json(os.path.join(dirty, "meta.json"), dict(meta, git_commit="abc+dirty"))
    running = synthetic.write_run(root, "quick", 5, 7.1, 2.0, status="running")
    for folder in (clean, dirty, running):                 # what the reference must not take
        open(os.path.join(folder, "final_state.npz"), "w").close()
    return clean, dirty, running


def test_harvest_takes_clean_complete_runs_only_and_only_their_compact_files(tmp_path):
    clean, _, _ = make_runs(str(tmp_path / "results"))
    ref = str(tmp_path / "reference")
    report = archive.harvest(str(tmp_path / "results"), reference=ref)
    assert report["added"] == ["quick/runs/case5_P3.6_seed1"]
    assert sorted(r.split(" ")[0] for r in report["refused"]) == ["quick/runs/case5_P1.4_seed1", "quick/runs/case5_P7.1_seed1"]
    target = os.path.join(ref, "quick", "runs", "case5_P3.6_seed1")
    assert sorted(os.listdir(target)) == sorted(["timeseries.csv.gz", "profiles.csv", "meta.json"])
    for f in archive.RUN_FILES:                           # the same contents, the time series gzipped
        with (gzip.open if f == "timeseries.csv" else open)(os.path.join(target, archive.stored(f)), "rb") as packed:
            assert packed.read() == open(os.path.join(clean, f), "rb").read()
    packed, plain = (results.read_csv(os.path.join(f, "timeseries.csv")) for f in (target, clean))   # read from .gz
    assert packed.keys() == plain.keys() and all(np.array_equal(packed[k], plain[k], equal_nan=True) for k in plain)
    assert archive.harvest(str(tmp_path / "results"), reference=ref)["kept"] == ["quick/runs/case5_P3.6_seed1"]


def test_harvest_never_overwrites_other_results_of_the_same_name(tmp_path):
    make_runs(str(tmp_path / "results"))
    ref = str(tmp_path / "reference")
    archive.harvest(str(tmp_path / "results"), reference=ref)
    kept = open(os.path.join(ref, "quick", "runs", "case5_P3.6_seed1", "timeseries.csv.gz"), "rb").read()
    synthetic.write_run(str(tmp_path / "results"), "quick", 5, 3.6, 9.0)         # another run, same name
    report = archive.harvest(str(tmp_path / "results"), reference=ref)
    assert report["added"] == [] and any("case5_P3.6_seed1 (reference/ holds other" in r for r in report["refused"])
    assert open(os.path.join(ref, "quick", "runs", "case5_P3.6_seed1", "timeseries.csv.gz"), "rb").read() == kept


def test_harvest_extends_a_run_by_the_same_run_with_more_columns_only(tmp_path):
    """A rerun that records a column more, the reference's columns bit for bit, replaces it; one that differs
    in a single bit of a column the reference has is refused."""
    ref = str(tmp_path / "reference")
    first = synthetic.write_run(str(tmp_path / "old"), "quick", 5, 3.6, 1.0)
    series = results.read_csv(os.path.join(first, "timeseries.csv"))
    columns = [k for k in results.TIMESERIES if k != "vt_plus_mean_top"]
    results.write_csv(os.path.join(first, "timeseries.csv"), columns, np.column_stack([series[k] for k in columns]))
    meta = results.read_json(os.path.join(first, "meta.json"))
    results.write_json(os.path.join(first, "meta.json"), dict(meta, git_commit="abc"))
    archive.harvest(str(tmp_path / "old"), reference=ref)
    rerun = synthetic.write_run(str(tmp_path / "new"), "quick", 5, 3.6, 1.0)
    assert archive.harvest(str(tmp_path / "new"), reference=ref)["extended"] == ["quick/runs/case5_P3.6_seed1"]
    assert "vt_plus_mean_top" in results.read_csv(os.path.join(ref, "quick", "runs", "case5_P3.6_seed1", "timeseries.csv"))
    other = synthetic.write_run(str(tmp_path / "other"), "quick", 5, 3.6, 1.0 + 1e-15)
    report = archive.harvest(str(tmp_path / "other"), reference=ref)
    assert report["extended"] == [] and report["refused"] and rerun != other


def test_restore_fills_in_missing_runs_and_keeps_what_results_has(tmp_path):
    ref = str(tmp_path / "reference")
    synthetic.write_run(ref, "quick", 5, 3.6, 1.0)
    synthetic.write_run(ref, "quick", 5, 7.1, 2.0)
    mine = synthetic.write_run(str(tmp_path / "results"), "quick", 5, 7.1, 5.0)
    before = open(os.path.join(mine, "timeseries.csv")).read()
    assert archive.restore(str(tmp_path / "results"), "quick", reference=ref) == ["runs/case5_P3.6_seed1"]
    assert open(os.path.join(mine, "timeseries.csv")).read() == before
    assert archive.restore(str(tmp_path / "results"), "quick", reference=ref) == []


def test_restore_leaves_an_incomplete_run_whole_so_that_it_resumes_from_its_own_checkpoints(tmp_path):
    ref = str(tmp_path / "reference")
    synthetic.write_run(ref, "quick", 5, 1.4, 1.0)
    partial = synthetic.write_run(str(tmp_path / "results"), "quick", 5, 1.4, 0.5, status="running")
    os.makedirs(os.path.join(partial, "checkpoints", "00000050"))
    before = {f: open(os.path.join(partial, f)).read() for f in ("meta.json", "timeseries.csv")}
    assert archive.restore(str(tmp_path / "results"), "quick", reference=ref) == []
    assert sorted(os.listdir(partial)) == ["checkpoints", "meta.json", "profiles.csv", "timeseries.csv"]
    assert {f: open(os.path.join(partial, f)).read() for f in before} == before


def test_reference_runs_are_complete_clean_and_compact():
    for meta_path in glob.glob(os.path.join(paths.REFERENCE, "*", "runs", "*", "meta.json")):
        folder = os.path.dirname(meta_path)
        assert archive.clean(results.read_json(meta_path)), folder
        assert sorted(os.listdir(folder)) == sorted(map(archive.stored, archive.RUN_FILES)), folder
    files = [p for p in glob.glob(os.path.join(paths.REFERENCE, "**", "*"), recursive=True)
             if os.path.isfile(p) and not p.endswith((".png", ".pdf"))]      # figures are regenerated, never committed
    sizes = [os.path.getsize(p) for p in files]
    # a guard against scenes, checkpoints or uncompressed series, with room for every declared run complete
    # (about 80 MB as runs and the study's 0.85 MB bed scenes are stored on 2026-12-23: 50 MB then, with the flux
    # study's 72 runs to come at 0.28 MB each and the decided study's 43 at about 0.18 MB), and for the compact
    # state of the large beds (the 80 x 48 d bed's about 7.6 MB, below archive.COMPACT_LIMIT)
    assert max(s for p, s in zip(files, sizes) if os.path.basename(p) != paths.BED_COMPACT) < 5e6
    assert max([s for p, s in zip(files, sizes) if os.path.basename(p) == paths.BED_COMPACT], default=0) < \
        archive.COMPACT_LIMIT
    assert sum(sizes) < 95e6


def test_a_bed_scene_is_kept_only_below_the_size_limit_not_for_a_derived_bed_nor_where_the_preset_says(tmp_path):
    root, ref = tmp_path / "results", str(tmp_path / "reference")
    for preset, name, size, extra in (("quick", "case5_seed1", 1000, {}), ("quick", "case5_seed2", archive.SCENE_LIMIT + 1, {}),
                                      ("quick", "case5_E10_seed1", 1000, {"derived_from": {"folder": "case5_seed1"}}),
                                      ("quicklong", "case5_seed1", 1000, {})):      # a bed set that keeps no scenes
        folder = root / preset / "beds" / name
        folder.mkdir(parents=True)
        results.write_json(str(folder / "bed.json"), dict(extra, status="settled"))
        (folder / paths.BED_SCENE).write_bytes(b"x" * size)
    archive.harvest(str(root), reference=ref)
    beds = os.path.join(ref, "quick", "beds")
    assert sorted(os.listdir(os.path.join(beds, "case5_seed1"))) == ["bed.json", paths.BED_SCENE]
    assert os.listdir(os.path.join(beds, "case5_seed2")) == ["bed.json"]
    assert os.listdir(os.path.join(beds, "case5_E10_seed1")) == ["bed.json"]
    assert os.listdir(os.path.join(ref, "quicklong", "beds", "case5_seed1")) == ["bed.json"]
    restored = tmp_path / "fresh"
    archive.restore(str(restored), "quick", reference=ref)
    assert (restored / "quick" / "beds" / "case5_seed1" / paths.BED_SCENE).read_bytes() == b"x" * 1000


def test_reference_keeps_no_scene_of_a_preset_that_keeps_none():
    kept = glob.glob(os.path.join(paths.REFERENCE, "*", "beds", "*", paths.BED_SCENE))
    refused = [k for k in kept if not setups.BEDSETS[k.split(os.sep)[-4]].keep_scenes]
    assert not refused, f"scenes of a bed set that keeps none: {refused}"


def test_a_committed_bed_stays_a_scene_only_where_a_committed_run_keeps_its_loaded_contacts():
    """A bed's compact state reproduces only runs that remake their contacts (yade_scripts/compact_bed.py): a
    committed scene is kept for the runs that do not; a bed whose every run remakes them is stored compact."""
    uses = {}
    for meta_path in glob.glob(os.path.join(paths.REFERENCE, "*", "runs", "*", "meta.json")):
        meta = results.read_json(meta_path)
        bed = os.sep.join(meta["bed"]["folder"].rstrip(os.sep).split(os.sep)[-3:])
        uses.setdefault(bed, []).append(bool(meta["params"].get("remake_contacts", 0)))
    scenes = [os.sep.join(p.split(os.sep)[-4:-1])
              for p in glob.glob(os.path.join(paths.REFERENCE, "*", "beds", "*", paths.BED_SCENE))]
    movable = [s for s in scenes if s in uses and all(uses[s])]
    assert not movable, f"beds whose every committed run remakes its contacts, kept as scenes: {movable}"
    compact = [os.sep.join(p.split(os.sep)[-4:-1])
               for p in glob.glob(os.path.join(paths.REFERENCE, "*", "beds", "*", paths.BED_COMPACT))]
    unreproduced = [c for c in compact if c not in scenes and not all(uses.get(c, [True]))]
    assert not unreproduced, f"compact beds with committed runs that keep their loaded contacts: {unreproduced}"
