"""What a bed is built on and how: domains, bed methods and cluster resources, and the bed sets
that pair them (each bed set a folder of beds and the runs on them, store/paths.py).

Lengths with unit ``d`` are in grain diameters (the same sphere count for every case); unit
``wall`` means wall units nu/u* as in the paper (the sphere count then varies with d+, 60 000
to 144 000 in the paper's domain). The lid (the paper's top wall, moving with the fluid) sits
``lid_plus`` wall units above the bottom in every domain, as in the paper.
"""
from dataclasses import dataclass, asdict


@dataclass(frozen=True)
class Domain:
    """The cell: streamwise length, spanwise width, bed depth H, and a run's default length."""
    name: str
    unit: str                 # "d" or "wall"
    length: float             # streamwise, x
    width: float              # spanwise, y
    depth: float              # target bed depth H
    duration_t_plus: float    # a flow run's default length after the ramp starts
    ramp_t_plus: float = 20.0  # flow start-up ramp (paper: 20); only the smoke domain shortens it
    lid_plus: float = 100.0   # paper: domain 100 wall units tall

    def metres(self, case):
        """(length, width, depth) in m for an engines.units.Case."""
        scale = case.d if self.unit == "d" else case.length
        return self.length * scale, self.width * scale, self.depth * scale


@dataclass(frozen=True)
class BedMethod:
    """How a bed settles (yade_scripts/build_bed.py's options; docs/physics.md)."""
    name: str
    presettle: int = 1                # first with grains K^2 softer on a K times longer step (1: off)
    settle_step: float = 1.0          # on a step at least this many times the runs'
    remake_contacts: bool = False     # contacts remade in memory order after each settling checkpoint
    keep_fluid_forces: bool = False   # fluid forces kept across each settling reload
    extra_settle_t_plus: float = 0.0  # settled this much longer once at rest


@dataclass(frozen=True)
class Resources:
    """A SLURM task's defaults (a task stopped by its time limit resumes when requeued)."""
    time: str = "01:00:00"
    threads: int = 1                  # 1: bitwise reproducible
    signal_lead_s: int = 300          # warning before the time limit: longer than a run's checkpoint interval
    mem: str = "4G"                   # a 6 380-sphere bed's process: 0.29 GB; ~45 kB a sphere


@dataclass(frozen=True)
class BedSet:
    """A folder of beds of one domain and method, and of the runs on them."""
    name: str
    domain: Domain
    method: BedMethod
    resources: Resources = Resources()
    keep_scenes: bool = True          # reference/ keeps its beds' scenes under 1 MB (store/archive.py)

    def record(self):
        return dict(name=self.name, domain=asdict(self.domain), method=asdict(self.method),
                    resources=asdict(self.resources), keep_scenes=self.keep_scenes)


DOMAINS = {d.name: d for d in (
    Domain("smoke", "d", 5.0, 4.0, 3.0, 1.5, ramp_t_plus=0.5),
    Domain("quick", "d", 10.0, 6.0, 6.0, 30.0),
    Domain("quickdeep", "d", 10.0, 6.0, 12.0, 30.0),
    Domain("study", "d", 12.0, 8.0, 8.0, 60.0),
    Domain("cell20", "d", 20.0, 12.0, 6.0, 30.0),
    Domain("cell40", "d", 40.0, 24.0, 6.0, 30.0),
    Domain("cell80", "d", 80.0, 48.0, 6.0, 30.0),
    Domain("depth12", "d", 20.0, 12.0, 12.0, 30.0),
    Domain("depth32", "d", 20.0, 12.0, 14.5, 30.0),    # the paper's 32 wall units for Case 5
    Domain("paper", "wall", 400.0, 100.0, 32.0, 100.0),
)}
SOFT = 10          # pre-settling: 100 times softer grains on a 10 times longer step
LONG_STEP = 3.0    # the large beds' settling step, in the runs' steps
METHODS = {m.name: m for m in (
    BedMethod("settled"),                                                   # real contacts throughout
    BedMethod("longer", extra_settle_t_plus=20.0),
    BedMethod("soft", presettle=SOFT),
    BedMethod("soft_long_step", presettle=SOFT, settle_step=LONG_STEP),
    BedMethod("soft_remade", presettle=SOFT, settle_step=LONG_STEP, remake_contacts=True),
    BedMethod("large", presettle=SOFT, settle_step=LONG_STEP, remake_contacts=True, keep_fluid_forces=True),
    BedMethod("real_large", settle_step=LONG_STEP, remake_contacts=True, keep_fluid_forces=True),
)}
SHORT, CLUSTER = Resources(time="00:30:00"), Resources("12:00:00", 8, 1800, "16G")


def _set(name, domain, method="settled", resources=Resources(), keep_scenes=True):
    return BedSet(name, DOMAINS[domain], METHODS[method], resources, keep_scenes)


# the bed sets: "sweeps" holds the quick bed of seed 1 again (rebuilt bit for bit from its seed) for the
# sweep study's committed runs; "shields" and "contacts" the quick domain's beds of other friction
# velocities and contacts
BEDSETS = {b.name: b for b in (
    _set("smoke", "smoke", resources=Resources(time="00:10:00")),
    _set("quick", "quick", resources=SHORT), _set("quickdeep", "quickdeep", resources=SHORT),
    _set("study", "study"),
    _set("paper", "paper", "large", CLUSTER),
    _set("sweeps", "quick"), _set("shields", "quick", keep_scenes=False), _set("contacts", "quick"),
    _set("quicklong", "quick", "longer", keep_scenes=False),
    _set("quicksoft", "quick", "soft", keep_scenes=False),
    _set("quickremade", "quick", "soft_remade", keep_scenes=False),
    _set("cell20", "cell20"), _set("cell20soft", "cell20", "soft"),
    _set("cell40", "cell40", "soft_long_step"), _set("cell40real", "cell40", "real_large"),
    _set("cell80", "cell80", "large", Resources(time="04:00:00", threads=2, mem="8G")),
    _set("depth12", "depth12", "soft"), _set("depth32", "depth32", "soft"),
)}


def bedset(name):
    """The bed set of that name; ValueError naming the allowed ones."""
    if name not in BEDSETS:
        raise ValueError(f"preset: {name!r} is not a bed set (allowed: {', '.join(BEDSETS)})")
    return BEDSETS[name]
