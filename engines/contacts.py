"""The grain contacts of a bed (the paper's Eqs. 14-17), pure Python: the parameters a bed is
settled with and its flow runs inherit, and the stiffness that the collision step implies.

The paper gives the restitution (0.65) and a collision step Dtc = 2e-6 L/U = 2e-4 t+, not the
stiffness, friction or Poisson ratio. The package sets Young's modulus so that Dtc is half of
YADE's P-wave step (``young_for_step``); a ``young_factor`` F > 1 makes the grains F times
stiffer on a step sqrt(F) shorter, the same fraction of the P-wave step (issue 12).
"""
import math
from dataclasses import dataclass, asdict, fields

RESTITUTION = 0.65          # paper, after Schmeeckle & Nelson (2003)
FRICTION = 0.5              # sliding coefficient mu_f: not given by the paper; quartz on quartz
POISSON = 0.25              # not given by the paper; quartz ~0.1-0.3
DT_PLUS = 2.0e-4            # paper's collision step Dtc = 2e-6 L/U with L = 100 nu/u*
PWAVE_FRACTION = 0.5        # dt = PWAVE_FRACTION * r sqrt(rho/E): sets E from the paper's dt


@dataclass(frozen=True, order=True)
class Contacts:
    young_factor: float = 1.0       # Young's modulus over the one the paper's step implies
    friction: float = FRICTION
    restitution: float = RESTITUTION

    def dt_plus(self):
        """The collision step, t+: DT_PLUS / sqrt(young_factor) (the same P-wave fraction)."""
        return DT_PLUS / math.sqrt(self.young_factor)

    def label(self):
        """The bed-folder tag of contacts other than the default ('' for the default)."""
        base = Contacts()
        return "".join(f"_{tag}{value:g}" for tag, value, default in (
            ("E", self.young_factor, base.young_factor), ("mu", self.friction, base.friction),
            ("e", self.restitution, base.restitution)) if value != default)

    def record(self):
        return asdict(self)

    @classmethod
    def of(cls, values):
        """The contacts named in a mapping (a table row, a run's parameters, a bed record); a
        field it lacks takes the default (older bed records have no young_factor)."""
        return cls(*(float(values.get(f.name, f.default)) for f in fields(cls)))


def young_for_step(rho, d, dt):
    """Young's modulus E (Pa) for which ``dt`` is PWAVE_FRACTION of YADE's P-wave step
    r sqrt(rho/E) of a sphere of diameter d (m) and density rho (kg/m^3)."""
    return rho * (PWAVE_FRACTION * 0.5 * d / dt) ** 2


def young_for_collision_time(d, rho, dtc, speed):
    """E (Pa) whose Hertz collision time at impact speed ``speed`` is ``dtc`` (s), in the paper's
    order-of-magnitude form Dtc = d (rho^2 / (E^2 U))^(1/5) (its Computational method section)."""
    return rho * (d / dtc) ** 2.5 / math.sqrt(speed)
