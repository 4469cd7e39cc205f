"""Study presets: domain, bed depth and run length. Pure Python (the analysis reads it too).

Lengths with unit ``d`` are in grain diameters (the same sphere count for every case);
unit ``wall`` means wall units nu/u* as in the paper (the sphere count then varies with d+,
60 000 to 144 000 in the paper's domain). The lid (the paper's top wall, moving with the
fluid) sits ``lid_plus`` wall units above the bottom in every preset, as in the paper.
"""
import os
from dataclasses import dataclass, asdict


@dataclass(frozen=True)
class Preset:
    name: str
    unit: str                 # "d" or "wall"
    length: float             # streamwise, x
    width: float              # spanwise, y
    depth: float              # target bed depth H
    duration_t_plus: float    # default flow-run length after the ramp starts
    table: str                # yade-batch table in yade_scripts/
    ramp_t_plus: float = 20.0 # flow start-up ramp (paper: 20); only the smoke test shortens it
    lid_plus: float = 100.0   # paper: domain 100 wall units tall

    def metres(self, case):
        """(length, width, depth) in m for a engines.units.Case."""
        scale = case.d if self.unit == "d" else case.length
        return self.length * scale, self.width * scale, self.depth * scale

    def record(self):
        return asdict(self)


PRESETS = {p.name: p for p in (
    Preset("smoke", "d", 5.0, 4.0, 3.0, 1.5, "smoke.table", ramp_t_plus=0.5),
    Preset("quick", "d", 10.0, 6.0, 6.0, 30.0, "quick.table"),
    Preset("study", "d", 12.0, 8.0, 8.0, 60.0, "study.table"),
    Preset("paper", "wall", 400.0, 100.0, 32.0, 100.0, "paper.table"),
    # the sensitivity study (issue 7): the quick cell (its own folder, the same bed for the same seed),
    # twice as long and wide, or with a bed twice as deep
    Preset("sens", "d", 10.0, 6.0, 6.0, 30.0, "sensitivity.table"),
    Preset("wide", "d", 20.0, 12.0, 6.0, 30.0, "sensitivity.table"),
    Preset("deep", "d", 10.0, 6.0, 12.0, 30.0, "sensitivity.table"),
)}


def preset(name):
    if name not in PRESETS:
        raise ValueError(f"preset: {name!r} is not a preset (allowed: {', '.join(PRESETS)})")
    return PRESETS[name]


def bed_folder(root, preset_name, case, seed):
    """Where the bed of (case, seed) of a preset is kept, built once and reused."""
    return os.path.join(root, preset_name, "beds", f"case{case}_seed{seed}")


def run_folder(root, preset_name, description):
    return os.path.join(root, preset_name, "runs", description)
