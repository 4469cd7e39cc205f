"""Rerun one reference run and compare it with its committed results.

    /usr/bin/python3 -m bench.rerun [--bedset study] [--run case5_P3.6_seed1] [--rebuild-bed] [--work DIR]

Runs the reference run again from its table parameters (meta.json), on the committed bed
scene when the reference holds it (else, or with ``--rebuild-bed``, on a bed built anew from its
seed, which is then compared with the committed scene bit for bit where there is one), into a
work folder, and says which comparison applies:
- bitwise: every column of timeseries.csv equal, bit for bit, which must hold with the same
  arithmetic (store/results.py same_arithmetic), one thread, and no change under engines/ or
  yade_scripts/ since the reference's commit;
- statistical otherwise: the steady v_t+ must agree within SPREAD_SIGMAS bed-to-bed spreads,
  the relative spread of the reference's runs of the same case and P+ on several beds, or
  DEFAULT_SPREAD where the reference has one bed only.
Exits 0 when the rerun agrees, 1 when not. A benchmark, not a test: a study run takes minutes.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

from analysis import figures  # noqa: E402
from store import archive, paths, results, stored  # noqa: E402
from studies import pipeline  # noqa: E402

PHYSICS = ("engines", "yade_scripts")
SPREAD_SIGMAS = 2.0
DEFAULT_SPREAD = 0.034      # the quick ensemble's bed-to-bed spread at P+ = 3.6 (3 beds)


def physics_unchanged(commit):
    if commit.endswith("+dirty") or results.git_commit().endswith("+dirty"):
        return False
    out = subprocess.run(["git", "-C", paths.REPO, "diff", "--quiet", commit, "HEAD", "--", *PHYSICS])
    return out.returncode == 0


def table_line(name, meta, path):
    """A one-line table that reproduces the run ``name``'s parameters (its results_root left to
    STUDY_RESULTS); the name is the run's folder (the earliest runs recorded the bed's
    default description in meta.json instead of a table's own)."""
    p = {k: v for k, v in meta["params"].items() if k != "results_root"}
    with open(path, "w") as f:
        f.write("description " + " ".join(p) + "\n")
        f.write(name + " " + " ".join(repr(v) for v in p.values()) + "\n")
    return f"{path}:2"


def relative_spread(preset, run):
    """Relative std of the steady v_t+ over the reference's beds at this case and P+, or None."""
    values = []
    for folder in glob.glob(os.path.join(paths.REFERENCE, "*", "runs", "*")):
        other, _ = stored.load_run(folder)
        if other is not None and other.case == run.case and other.p_plus == run.p_plus and \
                other.meta["params"]["preset"] == preset:
            values.append(figures.steady_of(other).value)
    return float(np.std(values, ddof=1) / abs(np.mean(values))) if len(values) > 1 else None


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bedset", default="study")
    ap.add_argument("--run", default="case5_P3.6_seed1")
    ap.add_argument("--rebuild-bed", action="store_true",
                    help="build the bed anew from its seed and compare it with the committed scene bit for bit")
    ap.add_argument("--work", help="work folder (default: a temporary one, removed after)")
    a = ap.parse_args(argv)
    ref_folder = paths.run_folder(paths.REFERENCE, a.bedset, a.run)
    ref, status = stored.load_run(ref_folder)
    if ref is None:
        print(f"error: run: {a.bedset}/{a.run} is not a complete reference run ({status})", file=sys.stderr)
        return 2
    work = a.work or tempfile.mkdtemp(prefix="rerun-")
    try:
        archive.restore(work, a.bedset)                # the committed bed scene, where there is one
        shutil.rmtree(paths.run_folder(work, a.bedset, a.run), ignore_errors=True)
        line = table_line(a.run, ref.meta, os.path.join(work, "rerun.table"))
        bed = pipeline.bed_of(ref.meta["params"])
        env = paths.script_env(STUDY_RESULTS=work, OMP_NUM_THREADS="1")
        bed_dir = paths.bed_folder(work, *bed)
        committed = os.path.join(paths.bed_folder(paths.REFERENCE, *bed), "bed.yade.gz")
        if a.rebuild_bed or not os.path.exists(os.path.join(bed_dir, "bed.yade.gz")):
            shutil.rmtree(bed_dir, ignore_errors=True)
            print(f"rerun: building {bed_dir} from its seed", flush=True)
            subprocess.run(["/usr/bin/python3"] + pipeline.bed_command(bed, work), env=env, check=True)
        bed_status = compare_beds(committed, os.path.join(bed_dir, "bed.yade.gz")) if a.rebuild_bed else 0
        subprocess.run(["/usr/bin/python3", os.path.join(paths.TABLES, "flow_run.py"), line], env=env, check=True)
        mine, _ = stored.load_run(paths.run_folder(work, a.bedset, a.run))
        return compare(ref, mine, a.bedset) or bed_status
    finally:
        if not a.work:
            shutil.rmtree(work, ignore_errors=True)


def fingerprint(path):
    """yade_scripts/scene.py fingerprint of a saved scene, in a process of its own (it imports YADE)."""
    code = f"from yade_scripts import scene; print(scene.fingerprint({path!r}))"
    out = subprocess.run(["/usr/bin/python3", "-c", code], cwd=paths.REPO, capture_output=True, text=True, check=True)
    return out.stdout.split()[-1]


def compare_beds(committed, rebuilt):
    """0 when the rebuilt bed is the committed one bit for bit, 1 when not (or none is committed)."""
    if not os.path.exists(committed):
        print(f"rerun: {committed} is not committed; no bed to compare with")
        return 1
    equal = fingerprint(committed) == fingerprint(rebuilt)
    print(f"rerun: the bed rebuilt from its seed against the committed scene (every body's state): "
          f"{'equal, bit for bit' if equal else 'DIFFERENT'}")
    return 0 if equal else 1


def compare(ref, mine, preset):
    """Bit for bit first (every column the reference has); where the bits differ, the comparison that
    applies: none if the arithmetic, the thread count and the physics are the reference's, else the
    statistical one."""
    equal = all(np.array_equal(ref.series[k], mine.series[k], equal_nan=True) for k in ref.series)
    same = (results.same_arithmetic(ref.meta.get("machine", {}), mine.meta["machine"]) and ref.meta["threads"] == 1
            and physics_unchanged(ref.meta["git_commit"]))
    if equal or same:
        print(f"rerun: bitwise comparison with {ref.meta['git_commit'][:10]}'s run "
              f"({'the same arithmetic' if results.same_arithmetic(ref.meta.get('machine', {}), mine.meta['machine']) else 'another arithmetic'}): "
              f"{'equal, bit for bit' if equal else 'DIFFERENT'}")
        return 0 if equal else 1
    spread = relative_spread(preset, ref)
    tol = SPREAD_SIGMAS * (spread if spread is not None else DEFAULT_SPREAD)
    a, b = figures.steady_of(ref).value, figures.steady_of(mine).value
    ok = abs(b - a) <= tol * abs(a)
    print(f"rerun: statistical comparison (another arithmetic or physics than the reference's): steady v_t+ "
          f"{b:.4g} against {a:.4g} ({100 * (b / a - 1):+.1f} %), allowed +-{100 * tol:.1f} % "
          f"({SPREAD_SIGMAS:g} x the bed-to-bed spread {'measured' if spread is not None else 'of the quick ensemble'}): "
          f"{'agrees' if ok else 'DIFFERS'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
