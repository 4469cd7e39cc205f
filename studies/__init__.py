"""The studies, one file each: the runs it declares (its yade-batch table), their bed sets, and its report.

    /usr/bin/python3 -m studies list
    ./run_all.sh STUDY [--from-reference] [--figures-only] [--scheduler slurm]   (studies/__main__.py)

A file of this folder that defines STUDY (a store/declare.py Study) is a study: nothing else registers it. Its
table yade_scripts/NAME.table is written from the declaration when it first runs, and its page
docs/studies/NAME.md on its first ``report --docs`` (studies/pipeline.py). A table file of one's own
(FILE.table) is a study too: its lines run as they are, reported run by run.
"""
import importlib
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
# the order the README and `studies list` give the studies in; a study not named here follows, by name
ORDER = ("smoke", "quick", "ensemble", "table1", "paper", "readings", "sensitivity", "convergence", "contacts",
         "settling", "shields", "onset", "flux", "bed_age", "cessation", "decided", "sweeps", "coupled", "surface", "penetration",
         "findings", "benchmarks")
DECLARES = re.compile(r"^STUDY\s*=", re.M)


def discovered(folder=HERE):
    """The names of the files in ``folder`` that define STUDY, in ORDER and then by name."""
    found = {f[:-3] for f in os.listdir(folder) if f.endswith(".py") and not f.startswith("_")
             and DECLARES.search(open(os.path.join(folder, f)).read())}
    return tuple(n for n in ORDER if n in found) + tuple(sorted(found - set(ORDER)))


NAMES = discovered()


def from_table(path):
    """An ad-hoc study of a table file's lines, named after the file, its report the runs' steady values."""
    from analysis import runs_table
    from store import declare, tables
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
