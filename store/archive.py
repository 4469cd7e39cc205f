"""The reference results: compact outputs of the studies' runs, committed under reference/.

    /usr/bin/python3 -m store.archive harvest [--results results] [--preset BEDSET ...]
    /usr/bin/python3 -m store.archive restore --preset BEDSET [--results results]

``harvest`` copies, for every complete run made from a clean commit, its timeseries.csv (gzipped: a
200 t+ run's is 0.37 MB plain), profiles.csv and meta.json, and each bed's bed.json, from
results/<bed set>/ into reference/<bed set>/ in the same layout (no checkpoints, final states or VTK
files); a bed's scene too when it is smaller than SCENE_LIMIT and its bed set keeps scenes, so that the
runs a study still lacks start from the same bed, and its column tops (surface.csv). It never
overwrites: a run already in reference/ with other contents is named and left alone, but by itself
rerun with more columns (``extends``). ``restore`` copies the reference runs and beds of a bed set into
results/<bed set>/ where results/ has no complete run of that name, so that a report
(``run_all.sh STUDY --figures-only``) and a resumed study (``--from-reference``) see them; it never
touches a run results/ already has.
"""
import argparse
import glob
import gzip
import os
import shutil
import sys

import numpy as np

from store import paths, results, setups

RUN_FILES = ("timeseries.csv", "profiles.csv", "meta.json")     # meta.json, the status, last
GZIPPED = ("timeseries.csv",)     # kept in reference/ as NAME.gz (store/results.py reads either)
BED_FILES = ("bed.json",)
SCENE_LIMIT = 1_000_000    # bytes: the study's 851-sphere beds (0.86 MB) are kept, a 1 600-sphere bed is not
COMPACT_LIMIT = 8_000_000  # bytes: a compact bed (yade_scripts/compact_bed.py) up to the 80 x 48 d cell's
SURFACE = "surface.csv"    # the bed's column tops (yade_scripts/bed_surface.py), small at every size
BED_EXTRAS = ((paths.BED_SCENE, SCENE_LIMIT), (paths.BED_COMPACT, COMPACT_LIMIT), (SURFACE, float("inf")))
# copied where present, below the size


def clean(meta):
    """Complete, and made from a commit with no uncommitted change."""
    commit = meta.get("git_commit", "unknown")
    return meta.get("status") == "complete" and commit not in ("unknown", "") and not commit.endswith("+dirty")


def _items(preset_dir):
    """(kind, folder) of every run and bed folder of a bed set's folder."""
    for kind, files in (("runs", RUN_FILES), ("beds", BED_FILES)):
        for folder in sorted(glob.glob(os.path.join(preset_dir, kind, "*"))):
            if os.path.exists(os.path.join(folder, files[-1])):
                yield kind, files, folder


def stored(name):
    """The name of a run's file ``name`` in reference/."""
    return name + ".gz" if name in GZIPPED else name


def _present(folder, name):
    """The file ``name`` of a folder as it is there: plain, or gzipped (stored(name))."""
    return name if os.path.exists(os.path.join(folder, name)) else stored(name)


def _contents(folder, name):
    path = os.path.join(folder, _present(folder, name))
    with (gzip.open(path) if path.endswith(".gz") else open(path, "rb")) as f:
        return f.read()


def _copy(files, source, target, pack=False):
    """Copy ``files`` from source to target, each atomically (meta.json, the status, last), as
    they are there; with ``pack``, the GZIPPED ones gzipped (no time stamp: the same contents
    give the same bytes)."""
    os.makedirs(target, exist_ok=True)
    for name in files:
        here = _present(source, name)
        out = stored(name) if pack else here
        tmp = os.path.join(target, f".tmp-{out}")
        if out != here:
            with open(tmp, "wb") as raw, gzip.GzipFile(filename="", mode="wb", fileobj=raw, mtime=0) as f:
                f.write(_contents(source, name))
        else:
            shutil.copyfile(os.path.join(source, here), tmp)
        os.replace(tmp, os.path.join(target, out))


def _same(files, a, b):
    return all(os.path.exists(os.path.join(b, _present(b, f))) and _contents(a, f) == _contents(b, f) for f in files)


def extends(folder, target):
    """Whether the run in ``folder`` is the reference run in ``target`` again with more columns: every time
    series column the reference has equal bit for bit, and the same profiles (a rerun by newer code, on the
    same arithmetic, that records more)."""
    if not os.path.exists(os.path.join(target, "meta.json")):
        return False
    old, new = (results.read_csv(os.path.join(f, "timeseries.csv")) for f in (target, folder))
    return (set(old) < set(new) and all(np.array_equal(old[k], new[k], equal_nan=True) for k in old)
            and _contents(folder, "profiles.csv") == _contents(target, "profiles.csv"))


def harvest(results_root, presets=None, reference=paths.REFERENCE):
    """Copy the compact outputs of clean complete runs and of beds into reference/; returns
    {"added": [...], "extended": [...], "kept": [...], "refused": [...]} (names as bed set/kind/name). A
    run is never overwritten, but by itself with more columns (``extends``)."""
    report = {"added": [], "extended": [], "kept": [], "refused": []}
    for preset_dir in sorted(glob.glob(os.path.join(results_root, "*"))):
        preset = os.path.basename(preset_dir)
        if preset not in setups.BEDSETS or (presets and preset not in presets):
            continue
        for kind, files, folder in _items(preset_dir):
            name = f"{preset}/{kind}/{os.path.basename(folder)}"
            meta = results.read_json(os.path.join(folder, files[-1]))
            target = os.path.join(reference, preset, kind, os.path.basename(folder))
            if kind == "runs" and not clean(meta):
                report["refused"].append(f"{name} (status {meta.get('status')}, commit {meta.get('git_commit')})")
            elif _same(files, folder, target):
                report["kept"].append(name)
            elif kind == "runs" and extends(folder, target):
                _copy(files, folder, target, pack=True)
                report["extended"].append(name)
            elif os.path.exists(os.path.join(target, files[-1])):
                report["refused"].append(f"{name} (reference/ holds other results under this name; not overwritten)")
            else:
                _copy(files, folder, target, pack=True)
                report["added"].append(name)
            if kind == "beds":
                _copy_extras(folder, target, scene="derived_from" not in meta and setups.BEDSETS[preset].keep_scenes)
    return report


def _copy_extras(folder, target, limit=True, scene=True):
    """A bed's optional files (BED_EXTRAS) that ``target`` lacks, below their size limits; the
    bed's state (scene or compact) only with ``scene`` (not for a bed derived from another, which build_bed.py --from
    remakes from its base's, nor for a bed set that keeps none)."""
    for name, size in BED_EXTRAS:
        path = os.path.join(folder, name)
        if not scene and name in (paths.BED_SCENE, paths.BED_COMPACT):
            continue
        if os.path.exists(path) and (not limit or os.path.getsize(path) < size) and \
                not os.path.exists(os.path.join(target, name)):
            _copy((name,), folder, target)


def restore(results_root, preset, reference=paths.REFERENCE):
    """Copy reference runs (and bed records) of ``preset`` into results/ where results/ has
    no run of that name; returns the names copied. A run folder results/ already holds, complete or
    not, is left as it is (an incomplete one resumes from its own checkpoints to the reference's numbers):
    nothing of it is overwritten or mixed with the reference's files."""
    copied = []
    for kind, files, folder in _items(os.path.join(reference, preset)):
        target = os.path.join(results_root, preset, kind, os.path.basename(folder))
        meta_path = os.path.join(target, files[-1])
        have = os.path.exists(meta_path) if kind == "beds" else os.path.isdir(target)
        if not have:
            _copy(files, folder, target)
            copied.append(f"{kind}/{os.path.basename(folder)}")
        if kind == "beds":
            _copy_extras(folder, target, limit=False)
    return copied


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("command", choices=("harvest", "restore"))
    p.add_argument("--results", default="results")
    p.add_argument("--preset", action="append", help="a bed set (harvest: repeatable, default all)")
    a = p.parse_args(argv)
    for name in a.preset or ():
        if name not in setups.BEDSETS:
            print(f"error: preset: {name!r} is not a bed set (allowed: {', '.join(setups.BEDSETS)})", file=sys.stderr)
            return 2
    if a.command == "restore":
        if not a.preset or len(a.preset) != 1:
            print("error: preset: restore needs exactly one --preset", file=sys.stderr)
            return 2
        copied = restore(a.results, a.preset[0])
        print(f"reference: {len(copied)} runs and beds of {a.preset[0]} restored into {a.results}/{a.preset[0]}")
        return 0
    report = harvest(a.results, a.preset)
    for name in report["refused"]:
        print(f"  not harvested: {name}")
    print(f"reference: {len(report['added'])} added, {len(report['extended'])} extended (more columns, the same "
          f"run), {len(report['kept'])} already there, "
          f"{len(report['refused'])} not harvested -> {paths.REFERENCE}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
