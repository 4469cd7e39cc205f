"""Small YADE scenes for the headless tests (YADE imported through engines.yade_boot)."""
import os

import numpy as np

from yade_scripts import scene
from yade import O, utils

from engines import coupling, units

REPO_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASE = units.case(5)
D = CASE.d
SHEAR = CASE.shear_rate


def hydro_params(**changes):
    """Coupling parameters for a sphere in an open 0.1 m cell (phi ~ 1e-8): isolated sphere."""
    p = dict(surface=0.0, shear_rate=0.0, penetration=D, slice_z0=-0.05, slice_dz=1e-4, n_slices=1000,
             time_unit=CASE.time, ramp_t_plus=0.0, rho_fluid=CASE.rho_fluid, mu=CASE.rho_fluid * CASE.nu,
             gravity=[0.0, 0.0, -CASE.gravity])
    p.update(changes)
    return coupling.HydroParams(**p)


def single_sphere(params, iter_period=50, gravity=CASE.gravity, pos=(0.05, 0.05, 0.0)):
    """One free grain of Case 5 in a periodic cell, with the coupling; returns its id."""
    O.reset()
    scene.contact_setup(CASE)
    scene.periodic_cell(0.1, 0.1, 0.1)
    sid = O.bodies.append(utils.sphere(pos, 0.5 * D, material="grain"))
    O.engines = scene.engines(coupling.runner(params, iter_period), gravity=gravity)
    return sid


def vector(v):
    return np.array([v[0], v[1], v[2]])
