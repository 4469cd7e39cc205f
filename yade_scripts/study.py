"""Orchestration of a preset's study, for run_all.sh: check a table, build beds, check runs.

    /usr/bin/python3 -m yade_scripts.study validate --preset quick [--table FILE]
    /usr/bin/python3 -m yade_scripts.study beds     --preset quick --jobs 2
    /usr/bin/python3 -m yade_scripts.study check    --preset quick
    /usr/bin/python3 -m yade_scripts.study restore  --preset quick

``validate`` checks every line of the table (yade_scripts/params.py) and exits 2 with a
one-line message naming the first bad field. ``beds`` builds each (case, seed) bed that
the table's runs not yet complete need (each line's own preset), once: a bed with a
bed.json and its scene is reused. ``check`` prints each run's status from
its meta.json and exits 1 if any run is missing, failed or incomplete (yade-batch itself
exits 0 when jobs fail). ``restore`` copies the committed reference results of the preset
and of the table's presets into the results folder where it lacks them (analysis/archive.py). The table defaults to the preset's own.
"""
import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from analysis import archive, layout, results
from yade_scripts import params
from analysis.layout import bed_folder, preset, run_folder
from engines.contacts import Contacts

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = "/usr/bin/python3"


def table_path(preset_name, table=None):
    pre = preset(preset_name)                  # refuses an unknown preset, naming the allowed ones
    return table or os.path.join(HERE, pre.table)


def validate(path):
    for row in layout.read(path):
        params.check(row)
    return 0


def row_preset(row):
    return row.get("preset", params.SPEC["preset"].default)


def bed_of(row):
    """(preset, case, seed, u_star, contacts) of the bed a table row runs on."""
    return row_preset(row), row.get("case", 5), row.get("seed", 1), row.get("u_star", 0.0), Contacts.of(row)


def base_of(bed):
    """The bed with the default contacts that a bed of other contacts is derived from."""
    return bed[:4] + (Contacts(),)


def pending(path, root="results"):
    """{table line: row} of the table's runs not complete."""
    return {n: r for n, r in layout.read_lines(path).items()
            if run_status(root, row_preset(r), r["description"]) != "complete"}


def beds_to_build(rows, root="results"):
    """The beds ``rows`` need that have no saved scene yet, sorted."""
    return sorted(b for b in {bed_of(r) for r in rows}
                  if not os.path.exists(os.path.join(bed_folder(root, *b), "bed.yade.gz")))


def bed_command(bed, root="results"):
    """The build_bed.py command line of a bed (also what a SLURM bed task runs); a bed of other
    contacts is derived from its base bed, which the same command builds first if missing."""
    contacts = bed[4]
    variant = ["--from", bed_folder(root, *base_of(bed))] + params.contact_options(contacts)
    return [os.path.join(HERE, "build_bed.py"), "--preset", bed[0], "--case", str(bed[1]), "--seed", str(bed[2]),
            "--out", bed_folder(root, *bed), "--extra-t-plus", f"{preset(bed[0]).extra_settle_t_plus:g}"] + (
            ["--u-star", repr(bed[3])] if bed[3] else []) + (variant if contacts != Contacts() else [])


def build_beds(path, jobs, root="results"):
    rows = list(pending(path, root).values())
    todo = beds_to_build(rows, root)
    needed = len({bed_of(r) for r in rows})
    print(f"beds: {needed} needed, {needed - len(todo)} already built, {len(todo)} to build", flush=True)

    def build(bed):
        folder = bed_folder(root, *bed)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "build.log"), "a") as log:
            code = subprocess.call([PYTHON] + bed_command(bed, root), stdout=log, stderr=subprocess.STDOUT)
        print(f"bed {os.path.relpath(folder, root)}: {'built' if code == 0 else 'FAILED'} (log {folder}/build.log)",
              flush=True)
        return code

    with ThreadPoolExecutor(max(1, jobs)) as pool:
        codes = list(pool.map(build, todo))
    return 1 if any(codes) else 0


def run_status(root, preset_name, description):
    path = os.path.join(run_folder(root, preset_name, description), "meta.json")
    return results.read_json(path).get("status", "unknown") if os.path.exists(path) else "missing"


def check(path, root="results"):
    rows = layout.read(path)
    bad = []
    for r in rows:
        status = run_status(root, row_preset(r), r["description"])
        if status != "complete":
            bad.append(r["description"])
        print(f"  {r['description']:28s} {status}")
    print(f"runs: {len(rows) - len(bad)} of {len(rows)} complete" + (f"; not complete: {', '.join(bad)}" if bad else ""))
    return 1 if bad else 0


def restore(path, preset_name, root="results"):
    for name in sorted({preset_name} | {row_preset(r) for r in layout.read(path)}):
        copied = archive.restore(root, name)
        print(f"reference: {len(copied)} runs and beds of {name} restored into {root}/{name}", flush=True)
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("command", choices=("validate", "beds", "check", "restore"))
    p.add_argument("--table", help="a table other than the preset's own")
    p.add_argument("--preset", default="quick")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--results", default="results")
    a = p.parse_args(argv)
    try:
        path = table_path(a.preset, a.table)
        if a.jobs < 1:
            raise ValueError(f"jobs: {a.jobs} not allowed (allowed: 1 or more)")
        if a.command == "validate":
            return validate(path)
    except (ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if a.command == "restore":
        return restore(path, a.preset, a.results)
    return build_beds(path, a.jobs, a.results) if a.command == "beds" else check(path, a.results)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
