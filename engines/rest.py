"""When a settled bed is at rest: a criterion that means the same at every bed size.

A bed is at rest when, over the last ``window`` checks (each ``check_t_plus`` apart):
- the mean speed of the free spheres, the fastest ``1 - quantile`` left out (rattlers), is
  below ``mean_speed`` u*;
- the ``quantile`` of their speeds (lower order statistic, so one rattler in any bed is
  ignored) is below ``quantile_speed`` u*: a fixed fraction of the bed, not the largest
  speed, whose expected value grows with the number of spheres;
- what the flow runs depend on is still: the bed surface (the highest sphere top, the
  paper's definition; docs/physics.md) moved less than ``surface_d`` diameters, and no
  slice concentration of the porosity profile changed by more than ``porosity``.
A bed still compacting fails the last two even when its spheres are slow.

A flow run's bed is at rest again (``flow_at_rest``) when, over the last third of the run so far, every sample of
its top layer's velocity and of its fastest grain's speed lies below the run's settling residual (the mean |v_t+|
over t+ <= INITIAL_T_PLUS, what the settled bed still moved before the flow reached it). Pure numpy.
"""
from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class Criterion:
    mean_speed: float = 1e-3       # u*
    quantile: float = 0.99
    quantile_speed: float = 2e-2   # u*: the landed max-speed bound, now for the 99th percentile
    surface_d: float = 0.01        # largest change of the surface over the window, d
    porosity: float = 0.01         # largest change of a slice concentration over the window
    window: int = 3                # checks the bounds must hold over
    check_t_plus: float = 0.5      # time between checks, t+

    def text(self):
        return (f"over the last {self.window} checks ({self.check_t_plus:g} t+ apart): mean |v| < {self.mean_speed:g} u*, "
                f"{100 * self.quantile:g}th percentile of |v| < {self.quantile_speed:g} u*, surface (highest sphere top) "
                f"moved < {self.surface_d:g} d, slice concentrations changed < {self.porosity:g}")

    def record(self):
        return dict(asdict(self), text=self.text())


def sample(speeds_u_star, surface_d, phi, quantile=Criterion.quantile):
    """One check of a bed: mean (below the quantile), quantile and largest speed (u*), surface
    (d), slice concentrations."""
    s = np.asarray(speeds_u_star, dtype=float)
    q = float(np.quantile(s, quantile, method="lower"))
    return dict(mean=float(s[s <= q].mean()), quantile=q, max=float(s.max()),
                surface_d=float(surface_d), phi=np.asarray(phi, dtype=float))


def at_rest(history, criterion=Criterion()):
    """(True, "") if the last ``window`` samples meet every bound, else (False, what fails)."""
    c = criterion
    if len(history) < c.window:
        return False, f"{len(history)} of {c.window} checks so far"
    last = history[-c.window:]
    mean, quant = max(h["mean"] for h in last), max(h["quantile"] for h in last)
    surface = np.ptp([h["surface_d"] for h in last])
    phi = np.array([h["phi"] for h in last])
    porosity = float(np.max(np.ptp(phi, axis=0))) if phi.size else 0.0
    failing = [text for bad, text in (
        (mean >= c.mean_speed, f"mean |v| {mean:.2g} u* >= {c.mean_speed:g}"),
        (quant >= c.quantile_speed, f"{100 * c.quantile:g}th percentile |v| {quant:.2g} u* >= {c.quantile_speed:g}"),
        (surface >= c.surface_d, f"surface moved {surface:.2g} d >= {c.surface_d:g}"),
        (porosity >= c.porosity, f"a slice concentration changed by {porosity:.2g} >= {c.porosity:g}"),
    ) if bad]
    return (not failing), "; ".join(failing)


INITIAL_T_PLUS = 1.0            # the flow's ramp is below 1 % of full strength until then
AT_REST_FRACTION = 1.0 / 3.0    # the last third: analysis/decide.py's window, which then holds only samples at rest


def settling_residual(t, v):
    """The mean |v| over t+ <= INITIAL_T_PLUS: what a settled bed still moves before the flow reaches it."""
    t, v = np.asarray(t, dtype=float), np.asarray(v, dtype=float)
    return float(np.mean(np.abs(v[t <= INITIAL_T_PLUS])))


def flow_at_rest(t, vt, fastest, after_t_plus):
    """Whether a flow run's bed is at rest again at its last sample t[-1] >= ``after_t_plus``: every |v_t+| and
    every fastest grain's speed (u*) over the last AT_REST_FRACTION of the run below its settling residual."""
    t, vt, fastest = (np.asarray(x, dtype=float) for x in (t, vt, fastest))
    if t[-1] < after_t_plus:
        return False
    last = t >= (1.0 - AT_REST_FRACTION) * t[-1]
    floor = settling_residual(t, vt)
    return bool(np.all(np.abs(vt[last]) < floor) and np.all(fastest[last] < floor))
