"""Loading stored runs (a bed set's folder, a table's or a study's runs); incomplete or failed runs are left out, by name."""
import glob
import os
import sys
from dataclasses import dataclass

from store import paths, results, tables


@dataclass
class StoredRun:
    """A complete run as stored: its meta.json, its time series and its profiles (a declared run is
    store/declare.py Run)."""
    name: str
    meta: dict
    series: dict      # timeseries.csv columns
    profiles: dict    # profiles.csv columns
    continued: object = None   # the same run held longer (a StoredRun: studies/decided.py), where one is stored

    @property
    def case(self):
        return self.meta["params"]["case"]

    @property
    def p_plus(self):
        return self.meta["params"]["P_plus"]

    @property
    def bed_depth_plus(self):
        return self.meta["bed_depth_plus"]


def load_run(folder):
    """(StoredRun, None) for a complete run folder, else (None, its status)."""
    meta_path = os.path.join(folder, "meta.json")
    meta = results.read_json(meta_path) if os.path.exists(meta_path) else {"status": "no results"}
    if meta.get("status") != "complete":
        return None, meta.get("status", "unknown")
    return StoredRun(os.path.basename(folder), meta, results.read_csv(os.path.join(folder, "timeseries.csv")),
               results.read_csv(os.path.join(folder, "profiles.csv"))), "complete"


def load(preset_dir, expected=(), warn=sys.stderr):
    """Complete runs under preset_dir/runs, sorted by (case, P+); warns about the rest,
    including the ``expected`` run names (e.g. a table's descriptions) that left no results."""
    runs, skipped = [], []
    found = {os.path.basename(f) for f in glob.glob(os.path.join(preset_dir, "runs", "*"))}
    for name in sorted(found | set(expected)):
        run, status = load_run(os.path.join(preset_dir, "runs", name))
        if run is None:
            skipped.append(f"{name} ({status})")
        else:
            runs.append(run)
    if skipped and warn is not None:
        print(f"warning: left out of every figure, not complete: {', '.join(skipped)}", file=warn)
    return sorted(runs, key=lambda r: (r.case, r.p_plus)), skipped


def lines_of(declared):
    """store/declare.py Runs as table rows: a dict of every column they set, with the description."""
    return [dict(r.params, description=r.description) for r in declared]


def of_declared(declared, root):
    """(the complete runs of store/declare.py Runs under ``root``, "name (status)" of the others)."""
    done, missing = [], []
    for r in declared:
        run, status = load_run(paths.run_folder(root, r.bedset, r.description))
        if run is None:
            missing.append(f"{r.description} ({status})")
        else:
            done.append(run)
    return done, missing


def of_table(table, root):
    """(the complete runs of a table's lines under ``root``, "name (status)" of the others)."""
    done, missing = [], []
    for r in tables.read(table):
        run, status = load_run(paths.run_folder(root, r["preset"], r["description"]))
        if run is None:
            missing.append(f"{r['description']} ({status})")
        else:
            done.append(run)
    return done, missing


def left_out(missing):
    """The markdown lines naming the runs a study's table lacks (none if it lacks none)."""
    return ["", f"Not available (left out): {', '.join(missing)}."] if missing else []
