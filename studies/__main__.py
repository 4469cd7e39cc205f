"""The studies' command line (./run_all.sh calls it after installing what is missing).

    /usr/bin/python3 -m studies list                          the studies, their runs and what each is
    /usr/bin/python3 -m studies run STUDY [--jobs N] [--results DIR] [--from-reference] [--figures-only]
    /usr/bin/python3 -m studies slurm STUDY [--results DIR] [--partition P] [--account A] [--time T]
                                      [--threads N] [--mem M] [--signal-lead S] [--dry-run] [--wait]
    /usr/bin/python3 -m studies report STUDY [--results DIR] [--docs]
    /usr/bin/python3 -m studies validate|beds|check STUDY [--jobs N] [--results DIR]
    /usr/bin/python3 -m studies tables                        write yade_scripts/STUDY.table of every study
    /usr/bin/python3 -m studies docs                          every page's generated blocks from reference/

``run`` is the whole study: check its runs, restore the committed reference results (with
--from-reference: only what they lack is run), build the beds, run the table with yade-batch, check
the runs, write the report to <results>/reports/STUDY/; with --figures-only nothing is run or copied:
the report reads reference/ where it lies. ``report --results reference --docs`` regenerates the study's page
docs/studies/STUDY.md from the committed results. Bad input: one line naming the field, exit 2.
"""
import argparse
import os
import sys

from store import declare, paths, results
from studies import NAMES, all_studies, pipeline, slurm, study


def table_of_studies():
    """The README's table of the studies (its generated block "studies")."""
    lines = ["| study | runs | what |", "|---|---|---|"]
    lines += [f"| [{s.name}]({os.path.relpath(s.page, paths.REPO)}) | {len(s.runs)} | {s.about} |" for s in all_studies()]
    return "\n".join(lines)


def write_docs():
    """Every page's generated blocks from reference/, and the README's table of the studies."""
    status = max(pipeline.report(s, paths.REFERENCE, docs=True) for s in all_studies())
    readme = os.path.join(paths.REPO, "README.md")
    results.atomic_write(readme, declare.fill(open(readme).read(), "__main__", {"studies": table_of_studies()}))
    return status


def write_tables():
    for s in all_studies():
        if s.runs:
            results.atomic_write(s.table, s.table_text())
    print(f"tables: {sum(bool(s.runs) for s in all_studies())} written to {os.path.relpath(paths.TABLES, paths.REPO)}/")
    return 0


class DefaultsShown(argparse.HelpFormatter):
    """Help that gives an option's default where it has one (not for flags, nor where the help says it)."""
    def _get_help_string(self, action):
        text = action.help or ""
        if action.default not in (None, False, argparse.SUPPRESS) and "default" not in text:
            text += " (default: %(default)s)"
        return text


class OneLineParser(argparse.ArgumentParser):
    """Bad input is one line naming what is wrong, and exit status 2 (argparse's own errors included)."""
    def error(self, message):
        print(f"error: {message}", file=sys.stderr)
        sys.exit(2)


OPTIONS = {
    "jobs": (("--jobs",), dict(type=int, default=2, metavar="N", help="beds and runs at a time, one thread each")),
    "results": (("--results",), dict(default="results", metavar="DIR",
                                     help="the results folder (report: reference reads the committed results)")),
    "from_reference": (("--from-reference",), dict(action="store_true",
                                                   help="restore the committed results first; run only what they lack")),
    "figures_only": (("--figures-only",), dict(action="store_true",
                                               help="run nothing: the report and figures into <results>/reports/STUDY/ "
                                                    "from reference/, read where it lies")),
    "docs": (("--docs",), dict(action="store_true", help="also write the study's page's generated blocks and figures")),
}
# (help, example, its options) of each subcommand; "slurm" adds studies/slurm.py's options
COMMANDS = {
    "list": ("the studies, their runs and what each is", "list", ()),
    "run": ("the whole study: validate, restore, build the beds, run the table, check, report", "run quick --jobs 2",
            ("jobs", "results", "from_reference", "figures_only")),
    "slurm": ("the whole study on a SLURM cluster: beds, runs and report as array jobs",
              "slurm table1 --partition short --time 04:00:00 --dry-run", ("results",)),
    "report": ("the study's report from stored results into <results>/reports/STUDY/",
               "report table1 --results reference --docs", ("results", "docs")),
    "validate": ("check every run's parameters and that the table on disk is the declared one", "validate table1", ()),
    "beds": ("build the beds the study's incomplete runs need", "beds table1 --jobs 2", ("jobs", "results")),
    "check": ("each run's status; exit 1 if one is missing, failed or incomplete", "check quick --results results",
              ("results",)),
    "tables": ("write yade_scripts/STUDY.table of every study from its declaration", "tables", ()),
    "docs": ("every page's generated blocks and figures, and the README's table, from reference/", "docs", ()),
}
NEEDS_STUDY = ("run", "slurm", "report", "validate", "beds", "check")


def parser():
    p = OneLineParser(prog="python3 -m studies", description=__doc__.split("\n")[0],
                      epilog="Each subcommand's options: python3 -m studies SUBCOMMAND --help.")
    sub = p.add_subparsers(dest="command", required=True, metavar="SUBCOMMAND", parser_class=OneLineParser)
    for name, (what, example, options) in COMMANDS.items():
        c = sub.add_parser(name, help=what, description=what, epilog=f"example: python3 -m studies {example}",
                           formatter_class=DefaultsShown)
        if name in NEEDS_STUDY:
            c.add_argument("study", help=f"one of {', '.join(NAMES)}")
        for option in options:
            flags, kwargs = OPTIONS[option]
            c.add_argument(*flags, **kwargs)
        if name == "slurm":
            slurm.add_options(c)
    return p


def main(argv):
    args, rest = parser().parse_known_args(argv)
    try:
        if rest:
            raise ValueError(f"{rest[0]}: not an option of {args.command}")
        if args.command == "list":
            print(table_of_studies())
            return 0
        if args.command == "tables":
            return write_tables()
        if args.command == "docs":
            return write_docs()
        s = study(args.study)
        if args.command == "slurm":
            return slurm.main(s, args)
        if getattr(args, "jobs", 1) < 1:
            raise ValueError(f"jobs: {args.jobs} not allowed (allowed: 1 or more)")
        root = os.path.abspath(args.results) if hasattr(args, "results") else None
        if args.command == "run":
            return pipeline.run(s, args.jobs, root, args.from_reference, args.figures_only)
        pipeline.validate(s)
        if args.command == "validate":
            return 0
        if args.command == "beds":
            return pipeline.build_beds(s, args.jobs, root)
        if args.command == "check":
            return pipeline.check(s, root)
        return pipeline.report(s, root, docs=args.docs)
    except (ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
