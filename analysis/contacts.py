"""Steady v_t+ on beds of other contacts against the default bed's.

The contacts study's runs: Case 5's quick bed of seed 1 and beds derived from
it (yade_scripts/build_bed.py --from) with Young's modulus 10, 100 and 1000 times the step's,
friction 0.3 and 0.7, restitution 0.3 and 0.9, and YADE's linear law (no dashpot), each
against the default bed's run at the same P+; the linear law with a twisting slip limit
against the linear law without one, so that ratio is twisting's alone. The same grains in
every bed, so a ratio is the contacts' effect, not the bed-to-bed spread; its 95 % interval
combines the two runs' standard errors.
"""
from analysis import sensitivity, steady
from store import stored
from analysis.style import block

TITLE = "Case 5 contacts: ratio to the base run (twisting: to the linear law's)"
BASES = {"tw0.01": "linear", "tw0.1": "linear"}     # twisting against the same law without it


def ratio_interval(r):
    """The 95 % half-width of a row's ratio, from the two runs' standard errors."""
    return steady.ratio_half_width(r["value"], r["stderr"], r["base"], r["base_stderr"])


def markdown(out, missing):
    lines = ["| variant | P+ | steady v_t+ | against | its v_t+ | ratio (95 %) | wall time (s) |",
             "|---|---|---|---|---|---|---|"]
    for r in out:
        flag = r["flag"]
        lines.append(f"| {r['variant']} | {r['p_plus']:g} | {r['value']:.3g} +- {r['stderr']:.2g} | {r['base_variant']} | "
                     f"{r['base']:.3g} +- {r['base_stderr']:.2g} | {r['ratio']:.3g} +- {ratio_interval(r):.2g}{flag} | "
                     f"{r['wall_s']:.0f} |")
    return "\n".join(lines + stored.left_out(missing)) + "\n"


def figure(out):
    return sensitivity.figure(out, TITLE)


def report(declared, root, out):
    """The contacts study's block, and fig_contacts in ``out``."""
    return block("contacts", *sensitivity.rows(declared, root, BASES), markdown, figure, out,
                 "No complete pair of runs yet.")
