"""The analysis choices a careful reader could make differently, and a run's top layer read under them.

The package's choice is each field's default; VARIANTS changes one choice at a time (the robustness table of
analysis/robustness.py judges every claim under each). Declared on 2026-12-23, before the table was computed:
- rule: which test calls a window steady. "10 % rule" (default): analysis/steady.py's halves within 10 % or two
  standard errors; "test": analysis/decide.py's trend test on batch means of several autocorrelation times, its
  states steady and locked kept, locking, accelerating and undecided read as drifting. The 10 % rule stays the
  default while the runs it judges are 30 t+ on the quick beds: their 10 t+ after the ramp hold two batches of
  5 t+, fewer than the test's four, so under the test every such run still moving is undecided
  (docs/studies/decided.md measures the rule's power: none below drifts of 50 %).
- keep_drifting: drifting runs enter the fits and the decades as if steady (default: left out).
- window: the averaging window (analysis/steady.py WINDOWS): the last third (default), the last half, or after
  t+ = 40; a run that ends before its window holds four samples is undecided under it.
- floor: what the decades count. "resolved" (default): steady resolved runs only; "settling residual": every
  run, its value floored at its settling residual (what a log axis can show of a bed at rest).
- switch_decided: Fig. 3's trend switch counts only runs whose state is decided, steady or locked (default);
  False counts every run's trend.
- profile_floor: Fig. 5's two-segment fit uses the slices whose v/u0 exceeds it: 0 (every slice, default),
  1e-4 or 1e-3 (above the noise floor at the bottom of the bed).
- continued: a run held longer (studies/decided.py: to 300 t+, from its own start, its first window bit for bit
  the committed run's) is read in its place where it is stored (default); False reads every run as first cut.
- paper_measure: the paper's measure, as its Fig. 4 appears to plot it: every run counts, resolved or not, with
  the mean over the window at the end of its declared length (the last third of its 30 or 60 t+) floored at
  its settling residual; its trend is falling where that value is the residual. n, the decades and the switch
  are then judged on every run.
"""
from dataclasses import dataclass, replace

import numpy as np

from analysis import decide, steady

RULES = ("10 % rule", "test")
FLOORS = ("resolved", "settling residual")


@dataclass(frozen=True)
class Choices:
    rule: str = "10 % rule"
    keep_drifting: bool = False
    window: str = steady.DEFAULT_WINDOW
    floor: str = "resolved"
    switch_decided: bool = True
    profile_floor: float = 0.0
    paper_measure: bool = False
    continued: bool = True

    def __post_init__(self):
        for field, value, allowed in (("rule", self.rule, RULES), ("floor", self.floor, FLOORS),
                                      ("window", self.window, tuple(steady.WINDOWS))):
            if value not in allowed:
                raise ValueError(f"{field}: {value!r} not allowed (allowed: {', '.join(allowed)})")


DEFAULT = Choices()
VARIANTS = (("the trend test", Choices(rule="test")),
            ("drifting runs kept", Choices(keep_drifting=True)),
            ("window: last half", Choices(window="last half")),
            ("window: after t+ = 40", Choices(window="after t+ = 40")),
            ("decades floored at the settling residual", Choices(floor="settling residual")),
            ("switch over every run", Choices(switch_decided=False)),
            ("Fig. 5 above 1e-4 u0", Choices(profile_floor=1e-4)),
            ("Fig. 5 above 1e-3 u0", Choices(profile_floor=1e-3)),
            ("the paper's measure (every run, floored at its settling residual)", Choices(paper_measure=True)),
            ("the first windows only (no run read held longer)", Choices(continued=False)))
TESTED_AS = {"steady": "steady", "locked": "locked", "locking": "drifting", "accelerating": "drifting",
             "undecided": "drifting"}


def read(t, v, ramp_t_plus, choices=DEFAULT):
    """The Steady of the series v(t) under ``choices``: the window's mean, and its state by the chosen rule
    (drifting read as steady where drifting runs are kept)."""
    try:
        s = steady.steady(t, v, ramp_t_plus, window=choices.window)
    except ValueError:                       # the run ends before its window holds enough samples
        return steady.Steady(np.nan, np.nan, np.nan, np.nan, steady.settling_residual(t, v), tested="drifting")
    if choices.paper_measure:
        return replace(s, value=max(s.value, s.initial), tested="steady")
    if choices.rule == "test":
        d = decide.decide(t, v, ramp_t_plus, choices.window)
        s = replace(s, tested=TESTED_AS[d.state])
    if choices.keep_drifting and s.state == "drifting":
        s = replace(s, tested="steady")
    return s
