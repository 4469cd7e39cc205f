"""Regenerate every figure, Table 1 and report.md of a preset from its stored results.

    /usr/bin/python3 -m analysis.make_all --preset quick [--results results] [--table FILE] [--out DIR]

Writes results/<preset>/analysis/ (or --out): fig3-fig6 and fig7 (the cross-case collapse; .png and .pdf), table1.csv, table1.md,
report.md. ``--results reference`` reads the committed reference results (analysis/archive.py). Needs no YADE and runs nothing. Runs whose meta.json does not say complete are
left out of everything, with a warning naming them; with --table, so are the table's runs
that left no results at all.
"""
import argparse
import os
import sys

from analysis import (contacts, figures, layout, report, results, runs as stored, sensitivity, shields, style, sweeps,
                      table1)

# presets with a study of their own: its table and figure go into the preset's report too
# (heading, rows(table, root) -> (out, missing), markdown(out, missing), figure(out), figure name)
STUDIES = {"shields": ("The Shields threshold the model predicts (analysis/shields.py)", shields.rows, shields.markdown,
                       shields.figure, "fig_shields"),
           "contacts": ("", sensitivity.rows, contacts.markdown,          # its markdown has its own heading
                        contacts.figure, "fig_contacts"),
           "sweeps": ("Sweep events against the mean flow (analysis/sweeps.py)", sweeps.rows, sweeps.markdown,
                      sweeps.figure, "fig_sweeps")}


def study_section(preset_name, root, table, out):
    """The preset's own study as a report section (its figure saved in ``out``), or ""."""
    if preset_name not in STUDIES:
        return ""
    title, rows, markdown, figure, name = STUDIES[preset_name]
    found, missing = rows(table or os.path.join(layout.TABLES, layout.PRESETS[preset_name].table), root)
    if not found:
        return ""
    style.save(figure(found), out, name)
    return (f"\n## {title}\n\n" if title else "\n") + markdown(found, missing)


def make_all(preset_dir, preset_name, table=None, out=None):
    rows = layout.read(table) if table else []
    expected = [r["description"] for r in rows if r.get("preset", preset_name) == preset_name]
    runs, skipped = stored.load(preset_dir, expected)
    if not runs:
        print(f"error: no complete runs under {preset_dir}/runs", file=sys.stderr)
        return 1
    out = out or os.path.join(preset_dir, "analysis")
    os.makedirs(out, exist_ok=True)
    for name, make in figures.FIGURES.items():
        style.save(make(runs), out, name)
    cases = table1.rows(runs)
    results.atomic_write(os.path.join(out, "table1.csv"), table1.csv_text(cases))
    results.atomic_write(os.path.join(out, "table1.md"), table1.markdown(cases))
    extra = study_section(preset_name, os.path.dirname(os.path.abspath(preset_dir)), table, out)
    results.atomic_write(os.path.join(out, "report.md"), report.report(preset_name, runs, skipped) + extra)
    print(f"analysis: {len(runs)} runs -> {out} (fig3-fig7, table1, report.md)")
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--preset", default="quick")
    p.add_argument("--results", default="results")
    p.add_argument("--table", help="the table whose runs are expected (missing ones are named)")
    p.add_argument("--out", help="folder for the figures, tables and report (default <results>/<preset>/analysis)")
    a = p.parse_args(argv)
    return make_all(os.path.join(a.results, a.preset), a.preset, a.table, a.out)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
