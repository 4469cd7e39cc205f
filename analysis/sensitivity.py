"""Sensitivity of the steady top-layer velocity: each variant against its base run.

Each run is the base run of its P+ (Case 5, seed 1, on the quick bed) with one thing changed; each is
compared with the base run of the same P+. Variants on beds of their own (a wider cell, a deeper bed)
carry bed-to-bed variation in their ratio too (see the ensemble's spread). The paper says a factor-two
change of its numerical parameters changes little; "within 2x" tests that claim for each variant.
"""
from analysis.style import block, styled, subplots
from analysis import figures, reference, steady
from store import stored
from store.paths import run_folder

FACTOR = reference.INSENSITIVITY_FACTOR     # the paper: "a factor of two" changes little


def variant(description):
    return description.split("_")[1]          # sens_<variant>_case5_P<p>_seed1


BASE = "base"


def rows(declared, root, bases=None):
    """Each variant's run against its base's at the same P+: the variant named in ``bases``
    ({variant: its base variant}), else the base run."""
    lines, bases = stored.lines_of(declared), bases or {}
    by_name = {(variant(r["description"]), r["P_plus"]): r for r in lines}
    out, missing = [], []
    for r in lines:
        p, name = r["P_plus"], variant(r["description"])
        base_row = by_name.get((bases.get(name, BASE), p))
        if name == BASE or base_row is None:
            continue
        run, status = stored.load_run(run_folder(root, r["preset"], r["description"]))
        base, base_status = stored.load_run(run_folder(root, base_row["preset"], base_row["description"]))
        if run is None or base is None:
            missing.append(f"{r['description']} ({status if run is None else 'base ' + base_status})")
            continue
        s, b = figures.steady_of(run), figures.steady_of(base)
        out.append(dict(variant=name, base_variant=bases.get(name, BASE), p_plus=p, value=s.value, stderr=s.stderr,
                        base=b.value, base_stderr=b.stderr, ratio=s.value / b.value if b.value > 0 else float("nan"),
                        resolved=s.resolved and b.resolved, flag=steady.flag(s, b), wall_s=run.meta["wall_time_s"]))
    return out, missing


def markdown(out, missing):
    lines = ["| variant | P+ | steady v_t+ | base | ratio | within 2x | wall time (s) |", "|---|---|---|---|---|---|---|"]
    for r in out:
        within = "yes" if 1 / FACTOR <= r["ratio"] <= FACTOR else "no"
        lines.append(f"| {r['variant']} | {r['p_plus']:g} | {r['value']:.3g} +- {r['stderr']:.2g} | {r['base']:.3g} +- "
                     f"{r['base_stderr']:.2g} | {r['ratio']:.3g} | {within + r['flag']} |"
                     f" {r['wall_s']:.0f} |")
    lines += ["", factor_of_two(out)]
    lines += stored.left_out(missing)
    return "\n".join(lines) + "\n"


def factor_of_two(out, where=""):
    """The paper's claim judged on the rows ``out``: how many ratios lie within a factor FACTOR of the base run
    (``where``: said after the count, where they were measured)."""
    inside = [1 / FACTOR <= r["ratio"] <= FACTOR for r in out]
    outside = [f"{r['variant']} at P+ = {r['p_plus']:g} ({r['ratio']:.3g}{r['flag']})" for r, ok in zip(out, inside) if not ok]
    return (f"The paper's claim, results that change little under a factor of two: {sum(inside)} of {len(out)} "
            f"ratios{where} lie within a factor {FACTOR:g} of the base run"
            + (f"; outside it: {', '.join(outside)}." if outside else "."))


@styled
def figure(out, title="Case 5 sensitivity (grey: within a factor 2)"):
    fig, ax = subplots(figsize=(4.8, 3.0))
    names = list(dict.fromkeys(r["variant"] for r in out))
    for k, p in enumerate(sorted({r["p_plus"] for r in out})):
        mine = [r for r in out if r["p_plus"] == p]
        ax.semilogy([names.index(r["variant"]) + 0.12 * (k - 1) for r in mine], [r["ratio"] for r in mine], "o^s"[k % 3],
                    ls="none", label=f"$P_+$ = {p:g}")
    ax.axhspan(1 / FACTOR, FACTOR, color="0.9", zorder=0, lw=0)
    ax.axhline(1, color="0.5", lw=0.6)
    ax.set_xticks(range(len(names)), names, rotation=30)
    ax.set_ylabel(r"steady $v_{t,+}$ / base run's")
    ax.set_title(title, fontsize=8)
    ax.legend(fontsize=6)
    fig.tight_layout()
    return fig


def report(declared, root, out):
    """The sensitivity study's block, and fig_sensitivity in ``out``."""
    return block("sensitivity", *rows(declared, root), markdown, figure, out, "No complete pair of runs yet.")
