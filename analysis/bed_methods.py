"""Does how a bed settled change its runs? The quick beds settled 20 t+ longer once at rest (bed set
quicklong), pre-settled soft (quicksoft), and built as the largest beds are, soft on a longer step with
their contacts remade at every settling checkpoint (quickremade), against the quick beds as the rest
criterion accepts them, seed by seed: the same cloud settled otherwise, so a ratio is the method's
effect on that bed, and the spread of the ratios over the seeds says how much of it is the method and
how much chance. Per method and P+: the mean of the seeds' ratios with its standard error over the
seeds. The beds themselves are tabled by analysis/beds.py.
"""
import os

import numpy as np

from analysis import beds, figures, steady
from store import stored
from store.paths import bed_folder, run_folder

BASE = "quick"


def base_description(row):
    return f"case{row['case']}_P{row['P_plus']:g}_seed{row['seed']}"


def rows(declared, root):
    """([one dict per run with its quick run], [runs left out, why])."""
    out, missing = [], []
    for r in stored.lines_of(declared):
        run, status = stored.load_run(run_folder(root, r["preset"], r["description"]))
        base, base_status = stored.load_run(run_folder(root, BASE, base_description(r)))
        if run is None or base is None:
            missing.append(f"{r['description']} ({status if run is None else 'quick ' + base_status})")
            continue
        s, b = figures.steady_of(run), figures.steady_of(base)
        out.append(dict(method=r["preset"], p_plus=r["P_plus"], seed=r["seed"], value=s.value, stderr=s.stderr,
                        base=b.value, base_stderr=b.stderr, ratio=s.value / b.value,
                        half_width=steady.ratio_half_width(s.value, s.stderr, b.value, b.stderr),
                        resolved=s.resolved and b.resolved, flag=steady.flag(s, b)))
    return out, missing


def summary(out):
    """{(method, P+): (mean ratio over the seeds, its standard error, seeds)}."""
    groups = {}
    for r in out:
        groups.setdefault((r["method"], r["p_plus"]), []).append(r["ratio"])
    return {k: (float(np.mean(v)), float(np.std(v, ddof=1) / np.sqrt(len(v))) if len(v) > 1 else float("nan"), len(v))
            for k, v in groups.items()}


def markdown(out, missing):
    lines = ["| method | P+ | seed | steady v_t+ | quick bed | ratio (95 %) |", "|---|---|---|---|---|---|"]
    for r in out:
        flag = r["flag"]
        lines.append(f"| {r['method']} | {r['p_plus']:g} | {r['seed']} | {r['value']:.3g} +- {r['stderr']:.2g} | "
                     f"{r['base']:.3g} +- {r['base_stderr']:.2g} | {r['ratio']:.3g} +- {r['half_width']:.2g}{flag} |")
    lines += ["", "| method | P+ | mean ratio over the seeds | its standard error | seeds |", "|---|---|---|---|---|"]
    for (method, p), (mean, se, n) in summary(out).items():
        lines.append(f"| {method} | {p:g} | {mean:.3g} | {se:.2g} | {n} |" if n > 1 else f"| {method} | {p:g} | {mean:.3g} | - | 1 |")
    return "\n".join(lines + stored.left_out(missing)) + "\n"


def bed_rows(declared, root):
    """analysis/beds.py's row of each bed of the runs and of the quick runs they are compared
    with, where built, named bed set/bed."""
    lines = stored.lines_of(declared)
    wanted = sorted({(r["preset"], r["case"], r["seed"]) for r in lines} | {(BASE, r["case"], r["seed"]) for r in lines})
    folders = [(w[0], bed_folder(root, *w)) for w in wanted]
    return [dict(beds.row(f), name=f"{name}/{os.path.basename(f)}") for name, f in folders
            if os.path.exists(os.path.join(f, "bed.json"))]


def report(declared, root):
    """The settling study's blocks: its beds, and its runs against the quick runs."""
    found, missing = rows(declared, root)
    return {"beds": beds.markdown(bed_rows(declared, root)),
            "runs": markdown(found, missing) if found else "No complete pair of runs yet."}
