"""Each claim's robustness to the analysis choices (analysis/choices.py): every reading's claims judged under the
package's choices and again under each of VARIANTS, one choice changed at a time. A verdict that a choice
reverses (agrees <-> differs) is fragile, and the choices that reverse it are named; a verdict that a choice only
leaves undecided (its runs too short for that choice's window or test) keeps its mark, and by_choice counts
those. Symbols: AGREES_MARK, DIFFERS_MARK, FRAGILE_MARK, UNDECIDED_MARK, and NOT_TESTABLE_MARK where a claim
cannot be judged on the reading's beds.
"""
from dataclasses import dataclass, replace

import numpy as np
from matplotlib.colors import ListedColormap

from analysis import choices, claims
from analysis.style import styled, subplots

AGREES_MARK, DIFFERS_MARK, FRAGILE_MARK, UNDECIDED_MARK, NOT_TESTABLE_MARK = "✓", "✗", "~", "?", "–"
MARKS = {claims.AGREES: AGREES_MARK, claims.DIFFERS: DIFFERS_MARK, claims.UNDECIDED: UNDECIDED_MARK,
         claims.NOT_TESTABLE: NOT_TESTABLE_MARK}
LEGEND = (f"{AGREES_MARK} agrees, {DIFFERS_MARK} differs, under the package's choices and under every other that "
          f"decides it; {FRAGILE_MARK} fragile: a choice turns the agreement into a difference or the reverse; "
          f"{UNDECIDED_MARK} undecided under the package's choices (its runs not steady, or not there); "
          f"{NOT_TESTABLE_MARK} not testable on these beds")


@dataclass(frozen=True)
class Robust:
    """One claim of one reading: its verdict under the package's choices and under each variant."""
    verdict: str
    under: tuple           # ((variant label, verdict), ...)

    @property
    def flips(self):
        return tuple(label for label, v in self.under if v != self.verdict)

    @property
    def reversals(self):
        """The variants under which an agreement becomes a difference or the reverse."""
        decided = (claims.AGREES, claims.DIFFERS)
        return tuple(label for label, v in self.under if v != self.verdict and {v, self.verdict} <= set(decided))

    @property
    def holds(self):
        """(choices under which the verdict is the default's, choices in all), the default's own included."""
        return 1 + len(self.under) - len(self.flips), 1 + len(self.under)

    @property
    def mark(self):
        return FRAGILE_MARK if self.reversals else MARKS[self.verdict]


def judged(judge, ordinate, variants=choices.VARIANTS):
    """[Robust] of the claims ``judge(ordinate)`` returns, under the ordinate's choices and each variant's."""
    default = judge(ordinate)
    others = [(label, judge(replace(ordinate, chosen=c))) for label, c in variants]
    return [Robust(c.verdict, tuple((label, cs[i].verdict) for label, cs in others)) for i, c in enumerate(default)]


def matrix(rows, names=claims.CLAIMS):
    """The claims x readings matrix of marks: [(row label, [Robust])] -> markdown, readings in rows."""
    lines = ["| reading | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    lines += [f"| {label} | " + " | ".join(r.mark for r in robust) + " |" for label, robust in rows]
    return "\n".join(lines + ["", LEGEND + "."])


def by_choice(rows, variants=choices.VARIANTS):
    """The markdown table of what each choice does to the verdicts: how many it changes, how many of those
    become undecided, and how many turn an agreement into a difference or the reverse."""
    every = [r for _, robust in rows for r in robust]
    lines = [f"| choice | verdicts changed (of {len(every)}) | to undecided | agrees <-> differs |", "|---|---|---|---|"]
    for label, _ in variants:
        changed = [r for r in every if label in r.flips]
        to_undecided = sum(dict(r.under)[label] == claims.UNDECIDED for r in changed)
        lines.append(f"| {label} | {len(changed)} | {to_undecided} | {sum(label in r.reversals for r in changed)} |")
    return "\n".join(lines)


def reversals(rows, names=claims.CLAIMS):
    """One line a verdict that an analysis choice reverses (agrees <-> differs): the reading, the claim, how many
    choices it holds under and the choices that reverse it."""
    lines = []
    for label, robust in rows:
        for name, r in zip(names, robust):
            if r.reversals:
                k, n = r.holds
                lines.append(f"- {label}, {name}: {r.verdict} under {k} of {n} choices; "
                             f"{'; '.join(r.reversals)}: {dict(r.under)[r.reversals[0]]}")
    return "\n".join(lines) if lines else "No choice turns an agreement into a difference or the reverse."


def variants_text(variants=choices.VARIANTS):
    return "The choices, one changed at a time from the package's: " + "; ".join(label for label, _ in variants) + "."


COLOURS = {AGREES_MARK: "#4daf4a", DIFFERS_MARK: "#e41a1c", FRAGILE_MARK: "#ff7f00", UNDECIDED_MARK: "#bbbbbb",
           NOT_TESTABLE_MARK: "#ffffff"}
WORDS = {AGREES_MARK: "agrees", DIFFERS_MARK: "differs", FRAGILE_MARK: "fragile", UNDECIDED_MARK: "undecided",
         NOT_TESTABLE_MARK: "not testable"}
CELL_TEXT = {AGREES_MARK: "yes", DIFFERS_MARK: "no", FRAGILE_MARK: "~", UNDECIDED_MARK: "?", NOT_TESTABLE_MARK: "-"}


@styled
def figure(rows, names=claims.CLAIMS):
    """The matrix of marks as coloured cells, readings in rows, claims in columns."""
    marks = [[r.mark for r in robust] for _, robust in rows]
    fig, ax = subplots(figsize=(7.2, 0.8 + 0.19 * len(rows)))
    keys = list(COLOURS)
    ax.imshow(np.array([[keys.index(m) for m in row] for row in marks]), cmap=ListedColormap(list(COLOURS.values())),
              vmin=0, vmax=len(keys) - 1, aspect="auto")
    for i, row in enumerate(marks):
        for j, m in enumerate(row):
            ax.text(j, i, CELL_TEXT[m], ha="center", va="center", fontsize=5)
    ax.set_xticks(range(len(names)), [n.split(" (")[0] for n in names], rotation=30, ha="left", fontsize=6)
    ax.xaxis.tick_top()
    ax.set_yticks(range(len(rows)), [label for label, _ in rows], fontsize=6)
    ax.grid(False)
    for k in keys:
        ax.plot([], [], "s", color=COLOURS[k], mec="0.5", label=f"{CELL_TEXT[k]}: {WORDS[k]}")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.01), ncol=len(keys), fontsize=6, frameon=False)
    fig.tight_layout()
    return fig
