"""Every parameter of a flow run: default, unit, allowed values, checked before any simulation.

yade_scripts/flow_run.py reads them with readParamsFromTable; a table line is checked here
first, so a bad value stops the run with one line naming the field and what is allowed,
before anything in results/ is touched. Pure Python: run_all.sh checks whole tables with it.
"""
import os
from dataclasses import dataclass, fields

from engines import brinkman, concentration, forces, measures, profile, units
from engines.contacts import Contacts, LAWS
from store.setups import BEDSETS

PHI_MAX = 0.64                 # random close packing: the densest bed the drag sees
STABILITY_MARGIN = 0.5         # refresh period at most half the explicit limit 2 tau, i.e. h <= tau


@dataclass(frozen=True)
class Param:
    default: object
    meaning: str               # with unit
    allowed: str               # shown in the error message
    ok: object                 # value -> bool


def _number(lo, hi, lo_open=False):
    def ok(v):
        return isinstance(v, (int, float)) and not isinstance(v, bool) and (v > lo if lo_open else v >= lo) and v <= hi
    return ok


def _integer(lo, hi):
    return lambda v: isinstance(v, int) and not isinstance(v, bool) and lo <= v <= hi


def _one_of(choices):
    return lambda v: v in choices


SPEC = {
    "case": Param(5, "Table 1 case", "1 to 6", _integer(1, 6)),
    "P_plus": Param(3.6, "penetration depth P+ = P u*/nu (u0+ = P+), wall units", "0 < P_plus <= 50", _number(0, 50, True)),
    "preset": Param("quick", "the bed set: its domain and bed method, and the folder of its beds and runs "
                    "(store/setups.py)", ", ".join(BEDSETS), _one_of(BEDSETS)),
    "seed": Param(1, "bed seed: which bed of the case", "whole number 0 to 10^9", _integer(0, 10 ** 9)),
    "duration_t_plus": Param(30.0, "flow time after the ramp starts, t+", "0 < duration_t_plus <= 10000", _number(0, 1e4, True)),
    "iter_period": Param(50, "collision steps per fluid-force refresh (paper: 50)", "1 to the drag stability limit", _integer(1, 10 ** 6)),
    "lift": Param(1, "Saffman + Magnus lift: 1 (paper) or 0", "0 or 1", _one_of((0, 1))),
    "drag_law": Param("difelice", "drag law of Eq. 10: Di Felice's correlation read three ways, or HydroForceEngine's "
                      "(engines/forces.py)", ", ".join(forces.DRAG_LAWS), _one_of(forces.DRAG_LAWS)),
    "fluid_velocity": Param("interstitial", "what Eq. 9 gives: the interstitial velocity a grain sees, or the superficial "
                            "(Darcy) velocity U, a grain then seeing U / eps", "interstitial, superficial",
                            _one_of(("interstitial", "superficial"))),
    "buoyancy": Param(1, "the fluid's hydrostatic push on the grains: 1 or 0 (the paper never names it)", "0 or 1",
                      _one_of((0, 1))),
    "conc_cell_d": Param(0.0, "height of the cells whose solid fraction the drag sees, d (0: slices of d/2, "
                         "interpolated)", "0, or 0.5 <= conc_cell_d <= 10", lambda v: v == 0 or _number(0.5, 10)(v)),
    "fluid_grid_d": Param(0.0, "spacing of a fluid grid from which Eq. 9 is interpolated to the centroids, d (0: Eq. 9 "
                          "at the centroid)", "0, or 0.1 <= fluid_grid_d <= 10", lambda v: v == 0 or _number(0.1, 10)(v)),
    "surface": Param("max", "bed surface definition", ", ".join(measures.SURFACE_METHODS), _one_of(measures.SURFACE_METHODS)),
    "sampling": Param("point", "fluid fields at centres or slice values", ", ".join(concentration.SAMPLING), _one_of(concentration.SAMPLING)),
    "ramp_shape": Param("cosine", "start-up ramp shape", ", ".join(profile.RAMP_SHAPES), _one_of(profile.RAMP_SHAPES)),
    "ramp_t_plus": Param(20.0, "ramp duration, t+ (paper: 20)", "0 <= ramp_t_plus <= 1000", _number(0, 1000)),
    "profile": Param("exponential", "in-bed profile: Eq. 9, the bed's own Brinkman solution, or the flow coupled both "
                     "ways (engines/fluid1d.py); P_plus unused but by Eq. 9",
                     ", ".join(profile.KINDS), _one_of(profile.KINDS)),
    "stop_step_theta": Param(0.0, "Shields number by which the coupled flow's lid stress drops at the start of every step "
                             "after the first, the first lasting the ramp and one step (a cessation run, "
                             "engines/profile.py step_ends; 0: held)", "0 <= stop_step_theta <= 1, with profile coupled",
                             _number(0, 1)),
    "stop_step_t_plus": Param(50.0, "length of a cessation run's step in the wall units of its own u*, t+",
                              "1 <= stop_step_t_plus <= 10000", _number(1, 1e4)),
    "age_theta": Param(0.0, "Shields number of a weaker coupled flow the bed ages under first, through the ramp and "
                       "age_t_plus, before the run's own (a bed-age run, engines/profile.py aged_level; 0: none)",
                       "0 <= age_theta < the case's theta, with profile coupled and no stop_step_theta", _number(0, 1)),
    "age_t_plus": Param(100.0, "how long the bed ages after the ramp, in the wall units of the weaker flow's own u*, t+",
                        "1 <= age_t_plus <= 10000", _number(1, 1e4)),
    "permeability": Param("drag", "permeability of the Brinkman profile", ", ".join(brinkman.LAWS), _one_of(brinkman.LAWS)),
    "fluid_dz_d": Param(0.1, "cell height of the coupled flow's grid, d", "0.01 <= fluid_dz_d <= 1", _number(0.01, 1.0)),
    "sweep_amplitude": Param(0.0, "sweep events' streamwise excess at the top of the viscous layer, u* (0: none)",
                             "0 <= sweep_amplitude <= 20", _number(0, 20)),
    "sweep_interval": Param(100.0, "mean time between sweep events, t+", "1 <= sweep_interval <= 10^5", _number(1, 1e5)),
    "sweep_duration": Param(20.0, "length of a sweep event, t+", "0.1 <= sweep_duration <= 1000", _number(0.1, 1e3)),
    "sweep_spacing": Param(100.0, "spanwise streak spacing, wall units", "1 <= sweep_spacing <= 10^4", _number(1, 1e4)),
    "sweep_inrush": Param(0.4, "wall-normal over streamwise velocity of a sweep", "0 <= sweep_inrush <= 2", _number(0, 2)),
    "sweep_seed": Param(1, "seed of the sweep events", "whole number 0 to 10^9", _integer(0, 10 ** 9)),
    "nu_mm2_s": Param(0.0, "the fluid's kinematic viscosity in place of the case's (water: 1), mm^2/s; with d_mm and "
                      "u_star it sets a run at another run's theta and R* (0: the case's own)",
                      "0, or 0.1 <= nu_mm2_s <= 1000", lambda v: v == 0 or _number(0.1, 1000)(v)),
    "d_mm": Param(0.0, "grain diameter in place of the case's, mm; the case keeps its densities and fluid (0: the case's "
                  "own)", "0, or 0.05 <= d_mm <= 1", lambda v: v == 0 or _number(0.05, 1)(v)),
    "u_star": Param(0.0, "friction velocity in place of the case's, m/s; the case keeps its grains (0: the case's own)",
                    "0, or 0.001 <= u_star <= 0.1", lambda v: v == 0 or _number(1e-3, 0.1)(v)),
    "young_factor": Param(1.0, "Young's modulus over the paper's step's, on a step sqrt(factor) shorter (engines/contacts.py); "
                          "the bed is the default one stiffened", "1 <= young_factor <= 10^4", _number(1, 1e4)),
    "friction": Param(Contacts().friction, "sliding friction coefficient of the bed and its run", "0 <= friction <= 2",
                      _number(0, 2)),
    "restitution": Param(Contacts().restitution, "normal restitution coefficient of the bed and its run",
                         "0.05 <= restitution <= 1", _number(0.05, 1)),
    "law": Param(Contacts().law, "contact law of the bed and its run: Hertz with a dashpot, or YADE's linear law with a "
                 "slip-limited twist and no dashpot (restitution 1; engines/contacts.py)", ", ".join(LAWS), _one_of(LAWS)),
    "twist": Param(Contacts().twist, "twisting slip limit over r |F_n|, law linear only (0: no twisting moment)",
                   "0 <= twist <= 1", _number(0, 1)),
    "remake_contacts": Param(0, "1: remake every contact in memory order, with its state, after loading the bed and every "
                             "checkpoint (the same physics summed in another order; the contact loop up to 1.6 times "
                             "faster, and a second thread that pays: yade_scripts/scene.py remake_contacts); law hertz only",
                             "0 or 1", _one_of((0, 1))),
    "convention": Param("u_star", "how Table 1 is read (engines/units.py)", ", ".join(units.CONVENTIONS), _one_of(units.CONVENTIONS)),
    "checkpoint_t_plus": Param(5.0, "checkpoint interval, t+", "0.1 <= checkpoint_t_plus <= 10000", _number(0.1, 1e4)),
    "stop_at_rest_t_plus": Param(0.0, "from this t+ on, the run ends at the first checkpoint at which its bed is at rest "
                                 "again (engines/rest.py flow_at_rest: the last third of the run below its settling "
                                 "residual), short of its duration; 0: never", "0, or ramp_t_plus < stop_at_rest_t_plus "
                                 "<= 10000, the flow held (no stop_step_theta, age_theta or sweep_amplitude)",
                                 lambda v: v == 0 or _number(0, 1e4, True)(v)),
    "results_root": Param("results", "folder holding <preset>/beds and <preset>/runs", "a folder path", lambda v: isinstance(v, str) and v != ""),
}


def defaults():
    d = {k: p.default for k, p in SPEC.items()}
    d["results_root"] = os.environ.get("STUDY_RESULTS", d["results_root"])
    return d


def run_case(values):
    """The engines.units.Case of a checked parameter set."""
    return units.case(values["case"], values["convention"], values["u_star"] or None, diameter(values["d_mm"]),
                      viscosity(values["nu_mm2_s"]))


def diameter(d_mm):
    """The grain diameter (m) a d_mm column sets, None for the case's own (0)."""
    return d_mm / 1e3 if d_mm else None


def viscosity(nu_mm2_s):
    """The kinematic viscosity (m^2/s) a nu_mm2_s column sets, None for the case's own (0)."""
    return nu_mm2_s / 1e6 if nu_mm2_s else None


def max_iter_period(c, contacts=Contacts()):
    """Largest refresh period (steps) with h <= tau_drag in the densest bed (STABILITY_MARGIN of 2 tau)."""
    tau = forces.drag_response_time(c.d, c.rho_grain, 1 - PHI_MAX, forces.Fluid(c.rho_fluid, c.rho_fluid * c.nu))
    return int(STABILITY_MARGIN * 2 * tau / (contacts.dt_plus() * c.time))


def check(row):
    """The full parameter set of a table row (defaults filled in); ValueError names the field."""
    unknown = sorted(set(row) - set(SPEC) - {"description"})
    if unknown:
        raise ValueError(f"{unknown[0]}: not a parameter (allowed: {', '.join(SPEC)})")
    values = dict(defaults(), **{k: v for k, v in row.items() if k != "description"})
    for name, p in SPEC.items():
        if not p.ok(values[name]):
            raise ValueError(f"{name}: {values[name]!r} not allowed ({p.allowed})")
    for name, on in (("fluid_grid_d", values["fluid_grid_d"] > 0), ("fluid_velocity", values["fluid_velocity"] != "interstitial")):
        if on and values["profile"] != "exponential":
            raise ValueError(f"{name}: {values[name]!r} not allowed with profile {values['profile']!r} (allowed: its "
                             f"default; Eq. 9's readings apply to profile 'exponential' only)")
    if values["stop_step_theta"]:
        check_steps(values)
    if values["age_theta"]:
        check_age(values)
    if values["stop_at_rest_t_plus"]:
        check_rest_stop(values)
    if values["remake_contacts"] and values["law"] != "hertz":
        raise ValueError(f"remake_contacts: 1 not allowed with law {values['law']!r} (allowed: 0; the linear law's "
                         f"contact history cannot be set from Python)")
    limit = max_iter_period(run_case(values), Contacts.of(values))   # ValueError names a field the law rules out
    if values["iter_period"] > limit:
        raise ValueError(f"iter_period: {values['iter_period']} breaks the drag's explicit-stability limit for case "
                         f"{values['case']} (allowed: 1 to {limit}, i.e. refresh <= drag response time in a packed bed)")
    return values


def check_steps(values):
    """A cessation run's steps lower the coupled flow's lid stress only."""
    if values["profile"] != "coupled":
        raise ValueError(f"stop_step_theta: {values['stop_step_theta']!r} not allowed with profile {values['profile']!r} "
                         f"(allowed: 0; the lid's stress is the coupled flow's)")


def check_rest_stop(values):
    """A run may end at rest once its flow is at full strength and held: not while it ramps, ages, steps or sweeps."""
    changing = [k for k in ("stop_step_theta", "age_theta", "sweep_amplitude") if values[k]]
    if values["stop_at_rest_t_plus"] <= values["ramp_t_plus"] or changing:
        raise ValueError(f"stop_at_rest_t_plus: {values['stop_at_rest_t_plus']!r} not allowed "
                         f"(allowed: 0, or above ramp_t_plus {values['ramp_t_plus']:g}"
                         + (f"; not with {', '.join(changing)}" if changing else "") + ")")


def check_age(values):
    """A bed-age run's weaker flow is the coupled flow's, below the run's own theta, and no cessation run's."""
    theta = run_case(values).shields
    if values["profile"] != "coupled" or values["stop_step_theta"] or not values["age_theta"] < theta:
        raise ValueError(f"age_theta: {values['age_theta']!r} not allowed (allowed: 0, or below the case's theta "
                         f"{theta:.4g} with profile coupled and no stop_step_theta)")


CONTACT_FIELDS = tuple(f.name for f in fields(Contacts))     # each has its SPEC entry above


def contact_options(contacts, number=repr):
    """yade_scripts/build_bed.py's options naming ``contacts``, numbers written by ``number``
    (repr: exact; "{:g}".format: for a person to read)."""
    return [x for name in CONTACT_FIELDS for value in [getattr(contacts, name)]
            for x in ("--" + name.replace("_", "-"), value if isinstance(value, str) else number(value))]
