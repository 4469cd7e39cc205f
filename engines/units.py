"""Wall units (paper Eq. 8) and the six grain/flow cases of Table 1.

Table 1 is not self-consistent (see docs/physics.md): with nu = 1e-6 m^2/s the listed
d and u* give d+ = 1.8 for Case 1, not 2.7, and the listed theta_crit is not the Shields
number of the listed u* for quartz. A run therefore names its ``convention``:

- ``"u_star"`` (default): d and u* as listed, d+ = d u*/nu derived. The flow is set by u*
  (S+ = 1), so this keeps the paper's stated friction velocities.
- ``"d_plus"``: d and d+ as listed, u* = d+ nu/d derived (Case 1: 0.018 m/s).

theta_crit is recorded, never used: the paper sets S+ = 1, i.e. the shear from u*.
"""
from dataclasses import dataclass, asdict

NU = 1.0e-6          # kinematic viscosity of water, m^2/s (paper's wall units)
RHO_FLUID = 1000.0   # water, kg/m^3
RHO_GRAIN = 2650.0   # quartz, kg/m^3 (the paper's grains are sand)
GRAVITY = 9.81       # m/s^2

CONVENTIONS = ("u_star", "d_plus")


@dataclass(frozen=True)
class TableRow:
    """One row of the paper's Table 1, as printed."""
    case: int
    d: float            # grain diameter, m
    u_star: float       # friction velocity, m/s
    d_plus: float       # d u*/nu as printed
    theta_crit: float   # Shields number as printed
    symbol: str         # marker used in the paper's Figs. 4 and 5


TABLE1 = {r.case: r for r in (
    TableRow(1, 0.00015, 0.012, 2.7, 0.048, "+"),
    TableRow(2, 0.00015, 0.0087, 1.3, 0.080, "x"),
    TableRow(3, 0.00015, 0.0092, 1.4, 0.075, "*"),
    TableRow(4, 0.00020, 0.012, 2.5, 0.050, "o"),
    TableRow(5, 0.00020, 0.011, 2.1, 0.060, "^"),
    TableRow(6, 0.00020, 0.010, 2.0, 0.062, "s"),
)}


@dataclass(frozen=True)
class Case:
    """The physical parameters a run actually uses, with their wall units."""
    case: int
    convention: str
    d: float
    u_star: float
    nu: float = NU
    rho_fluid: float = RHO_FLUID
    rho_grain: float = RHO_GRAIN
    gravity: float = GRAVITY

    @property
    def length(self):
        """Wall length unit nu/u*, m."""
        return self.nu / self.u_star

    @property
    def time(self):
        """Wall time unit nu/u*^2, s."""
        return self.nu / self.u_star ** 2

    @property
    def shear_rate(self):
        """S = u*^2/nu, i.e. S+ = 1 (tau_w = mu S), 1/s."""
        return self.u_star ** 2 / self.nu

    @property
    def d_plus(self):
        return self.d / self.length

    @property
    def shields(self):
        """theta = rho_f u*^2 / ((rho_p - rho_f) g d) of the u* actually used."""
        return self.rho_fluid * self.u_star ** 2 / (
            (self.rho_grain - self.rho_fluid) * self.gravity * self.d)

    def record(self):
        """Everything a run's metadata should carry about its case."""
        row = TABLE1[self.case]
        return dict(asdict(self), length_unit_m=self.length, time_unit_s=self.time,
                    shear_rate_1_s=self.shear_rate, d_plus=self.d_plus,
                    shields_of_u_star=self.shields, paper_d_plus=row.d_plus,
                    paper_theta_crit=row.theta_crit, paper_u_star=row.u_star)


def case(number, convention="u_star", u_star=None, d=None, nu=None):
    """The Case of Table 1 row ``number`` under the named convention; ``u_star`` (m/s), if
    given, replaces the row's friction velocity and keeps its grains (the Shields sweep); ``d`` (m),
    if given, replaces the row's grain diameter and keeps its densities and fluid (another sand); ``nu``
    (m^2/s), if given, replaces the water's kinematic viscosity (another fluid)."""
    if number not in TABLE1:
        raise ValueError(f"case: {number!r} is not a case of Table 1 (allowed: 1-6)")
    if convention not in CONVENTIONS:
        raise ValueError(f"convention: {convention!r} not allowed (allowed: {', '.join(CONVENTIONS)})")
    row = TABLE1[number]
    d = row.d if d is None else d
    nu = NU if nu is None else nu
    if u_star is None:
        u_star = row.u_star if convention == "u_star" else row.d_plus * nu / d
    return Case(number, convention, d, u_star, nu)


def u_star_for_shields(d, theta, rho_grain=RHO_GRAIN, rho_fluid=RHO_FLUID, gravity=GRAVITY):
    """The friction velocity whose Shields number is ``theta`` for grains of diameter d, m/s."""
    return (theta * (rho_grain - rho_fluid) * gravity * d / rho_fluid) ** 0.5
