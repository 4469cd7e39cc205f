"""Peer cross-check of engines/fluid1d.py against YADE's own 1-D fluid solver,
HydroForceEngine.fluidResolution (Maurin et al.), on problems both can state.

HydroForceEngine drives its fluid by a slope or a pressure gradient and a lid of given
velocity (iusl=0, uTop), ours by the lid's stress: each is given the lid velocity the other
has. Its viscous term is eps d/dz(nu d/dz(eps u)) and its drag sink tau_fsi (u - v), per unit
fluid volume (HydroForceEngine.cpp, fluidResolution): in a fixed bed of uniform eps its
steady state is eps mu U'' = D, ours mu U'' = D (U = eps u, D the drag per unit volume).
So: without particles the two agree; with a bed, ours with the drag divided by eps agrees
with it, and with the same drag they differ by that factor (docs/physics.md)."""
import numpy as np
import pytest

from engines import brinkman, fluid1d
from tests import yade_env  # noqa: F401  (YADE importable)
from yade import O, HydroForceEngine

pytestmark = pytest.mark.yade   # starts YADE

D, MU, RHO, S = 2e-4, 1e-3, 1000.0, 121.0
TAU = MU * S
CELLS = 101                                   # HydroForceEngine's nCell: CELLS - 1 interior velocity nodes
GRID = fluid1d.Grid(0.0, 4 * D / (CELLS - 1), CELLS - 1)


def bed(phi_bed):
    z = GRID.centres
    phi = np.where((z > GRID.dz) & (z < 2 * D), phi_bed, 0.0)       # HFE gives its first cell no drag
    beta = np.where(phi > 0, MU / brinkman.permeability(np.where(phi > 0, phi, 0.5), D), 0.0)
    return phi, beta                                                 # D = beta U in the fixed bed


def ours(phi, beta, per_fluid_volume=False):
    eps = 1 - phi
    c = beta * eps * GRID.dz / (eps if per_fluid_volume else 1.0)   # a pseudo-grain at each centre
    out = fluid1d.step(GRID, np.zeros(GRID.n), eps, 1e30, RHO, MU, TAU, 1.0, GRID.centres, c, np.zeros(GRID.n))
    return out.U, out.U[-1] + TAU * GRID.dz / (2 * MU)             # U, and the lid's velocity


def hydro_force_engine(phi, beta, u_top):
    eps = 1 - phi
    hfe = HydroForceEngine(densFluid=RHO, viscoDyn=MU, nCell=CELLS, deltaZ=GRID.dz, iturbu=0, irheolf=0, iusl=0,
                           uTop=u_top, gravity=(0, 0, -9.81), dpdx=0.0, radiusPart=D / 2, fluidWallFriction=False)
    O.engines = [hfe]
    hfe.initialization()
    taufsi = beta * eps / RHO                                       # D = rho tau_fsi u
    volume = np.pi * D ** 3 / 6
    hfe.phiPart = list(phi) + [0.0]
    hfe.vxPart = [0.0] * CELLS
    hfe.averageDrag = list(np.where(phi > 0, taufsi * RHO * volume / np.where(phi > 0, phi, 1), 0.0)) + [0.0]
    hfe.vxFluid = [0.0] + [1.0] * (CELLS - 1) + [u_top]             # |u - v| = 1 where tau_fsi is taken
    dt = min(0.5 / (10 * max(taufsi.max(), 1e-9)), 1e-3)              # under its clip of tau_fsi at 1/(10 dt)
    hfe.fluidResolution(4.0 * (4 * D) ** 2 * RHO / MU, dt)           # four viscous times of the gap: steady
    return eps * np.array(hfe.vxFluid)[1:CELLS]


def test_without_particles_both_give_the_same_couette_profile():
    phi, beta = bed(0.0)
    U, u_top = ours(phi, beta)
    assert np.max(np.abs(hydro_force_engine(phi, beta, u_top) - U)) < 1e-9 * U.max()


def test_with_a_fixed_bed_they_differ_by_exactly_the_drag_per_fluid_volume():
    phi, beta = bed(0.5)
    U, u_top = ours(phi, beta)
    U_fluid_volume, u_top_fv = ours(phi, beta, per_fluid_volume=True)
    theirs = hydro_force_engine(phi, beta, u_top_fv)
    assert np.max(np.abs(theirs - U_fluid_volume)) < 1e-9 * U.max()
    difference = np.max(np.abs(hydro_force_engine(phi, beta, u_top) - U)) / U.max()
    assert difference > 1e-3 and difference == pytest.approx(np.max(np.abs(U_fluid_volume - U)) / U.max(), rel=0.5)
