"""The paper's Figs. 3-7, Table 1 and the report of its claims over the runs of one or more studies
(analysis/figures.py, analysis/report.py): the report of smoke, quick, ensemble, table1 and paper."""
import os

import analysis.report
from analysis import figures, style, table1
from store import results, stored


def make(name, declared, root, out):
    """The blocks ("report", "table1") of the declared runs complete under ``root``; figures and table1.csv in
    ``out`` (None: none)."""
    found, missing = stored.of_declared(declared, root)
    runs = sorted(found, key=lambda r: (r.case, r.p_plus, r.meta["params"]["seed"]))
    if not runs:
        return {"report": "No complete run yet.", "table1": ""}
    for fig, draw in figures.FIGURES.items():
        style.save(draw(runs), out, fig)
    cases = table1.rows(runs)
    if out is not None:
        results.atomic_write(os.path.join(out, "table1.csv"), table1.csv_text(cases))
    return {"report": analysis.report.report(name, runs, missing), "table1": table1.markdown(cases)}


def report(name, *studies):
    """A study's report function (root, out) -> blocks over the runs of the named ``studies``."""
    def of(root, out):
        from studies import study
        return make(name, [r for s in studies for r in study(s).runs], root, out)
    return of
