"""The studies, one file each: the runs it declares (its yade-batch table), their bed sets, and its report.

    /usr/bin/python3 -m studies list
    ./run_all.sh STUDY [--from-reference] [--figures-only] [--scheduler slurm]   (studies/__main__.py)

A study's page docs/studies/NAME.md holds its report's generated blocks (study/declare.py). A table
file of one's own (FILE.table) is a study too: its lines run as they are, reported run by run.
"""
import importlib
import os

NAMES = ("smoke", "quick", "ensemble", "table1", "paper", "readings", "sensitivity", "convergence", "contacts",
         "settling", "shields", "onset", "flux", "cessation", "decided", "sweeps", "coupled", "surface", "penetration", "findings", "benchmarks")


def from_table(path):
    """An ad-hoc study of a table file's lines, named after the file, its report the runs' steady values."""
    from analysis import runs_table
    from study import declare, tables
    runs = tuple(declare.Run(r["description"], {k: v for k, v in r.items() if k != "description"})
                 for r in tables.read(path))
    return declare.Study(os.path.basename(path)[:-len(".table")], f"the runs of {path}", runs,
                         lambda root, out: runs_table.report(runs, root), folder=os.path.dirname(os.path.abspath(path)),
                         generated=False)


def study(name):
    """The Study of that name, or of a table file; ValueError naming the allowed ones."""
    if name.endswith(".table"):
        return from_table(name)
    if name not in NAMES:
        raise ValueError(f"study: {name!r} is not a study (allowed: {', '.join(NAMES)})")
    return importlib.import_module(f"studies.{name}").STUDY


def all_studies():
    return [study(n) for n in NAMES]
