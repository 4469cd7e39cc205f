"""The penetration depth the bed itself implies, from each settled bed's porosity.

For each bed set's first bed under a results root's */beds/, Brinkman's equation (engines.brinkman) with the bed's
measured slice concentration, u = 0 at the floor and u' = S above the bed, for both
permeabilities (the package's drag law in a fixed bed, the consistent choice; and
Carman-Kozeny), read at both surface definitions: slip velocity u0+ and effective
P+ = u0+ (Eq. 7 with S+ = 1), and one bed's in-bed profiles against the paper's exponential.
"""
import glob
import os

import numpy as np

from analysis.style import save, styled, subplots
from analysis import reference
from store import results
from engines import brinkman, profile


def solve_bed(bed, law):
    """(z+, u+) above the floor, and {surface method: P+ effective} for one bed.json."""
    case = bed["case"]
    length, s = case["length_unit_m"], case["shear_rate_1_s"]
    z_phi, phi = np.array(bed["porosity_profile"]["z_m"]), np.array(bed["porosity_profile"]["phi"])
    surfaces = bed["surface_m"]
    heights = np.unique(np.concatenate([np.linspace(bed["bottom_m"], z_phi[-1], 3001), list(surfaces.values())]))
    z, u, _ = brinkman.solve(z_phi, phi, case["d"], s, heights[0], heights[-1], law, points=heights)
    p_eff = {m: brinkman.effective_penetration(z, u, zs, s)[1] / length for m, zs in surfaces.items()}
    return (z - bed["bottom_m"]) / length, u / (s * length), p_eff


def beds(root):
    """The bed.json of each bed set's first settled bed of its own grains (lowest seed; a bed derived from
    another with other contacts, or of another friction velocity, is the same packing or another case)."""
    first = {}
    for path in sorted(glob.glob(os.path.join(root, "*", "beds", "*", "bed.json"))):
        bed = results.read_json(path)
        bedset = path.split(os.sep)[-4]
        if "derived_from" in bed or "_ustar" in path or bed.get("status", "settled") != "settled":
            continue
        key = (bedset, bed["case"]["case"])
        if key not in first or bed["seed"] < first[key][0]:
            first[key] = (bed["seed"], path)
    return sorted(path for _, path in first.values())


def table(root):
    lines = ["| bed | H+ | P+ (drag law, max surface) | P+ (drag law, mean top) | P+ (Carman-Kozeny, max) |"
             " P+ (Carman-Kozeny, mean top) |", "|---|---|---|---|---|---|"]
    for path in beds(root):
        bed = results.read_json(path)
        name = os.path.relpath(os.path.dirname(path), root)
        drag, ck = solve_bed(bed, "drag")[2], solve_bed(bed, "carman_kozeny")[2]
        lines.append(f"| {name} | {bed['bed_depth_plus']['max']:.1f} | {drag['max']:.3g} | {drag['mean_top']:.3g} |"
                     f" {ck['max']:.3g} | {ck['mean_top']:.3g} |")
    return "\n".join(lines) + "\n"


@styled
def figure(path):
    bed = results.read_json(path)
    fig, ax = subplots(figsize=(4.2, 3.2))
    h_max = bed["bed_depth_plus"]["max"]
    for law, style in (("drag", "-"), ("carman_kozeny", "--")):
        z, u, p_eff = solve_bed(bed, law)
        keep = z <= h_max + 3
        ax.semilogx(np.where(u[keep] > 0, u[keep], np.nan), z[keep], style, lw=1,
                    label=f"Brinkman, {law.replace('_', '-')}: $P_+$ = {p_eff['max']:.2g}")
    zz = np.linspace(0, h_max + 3, 400)
    for p_plus in (reference.GYR_SCHMID_P_PLUS, 0.36):
        u = profile.fluid_velocity(zz, h_max, 1.0, p_plus)
        ax.semilogx(u, zz, ":", lw=1, label=f"paper's Eq. 9, $P_+$ = {p_plus:g}")
    ax.axhline(h_max, color="0.5", lw=0.6)
    ax.set_xlim(1e-4, 20)
    ax.set_xlabel("$u_+$ (fluid)")
    ax.set_ylabel("height above the floor $y_+ + H_+$ (grey: surface)")
    ax.set_title(os.path.relpath(os.path.dirname(path)), fontsize=7)
    ax.legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    return fig


def report(root, out):
    """The penetration study's block over every bed under ``root``, fig_penetration (a quick bed) in ``out``."""
    found = beds(root)
    if not found:
        return {"penetration": "No bed yet."}
    quick = [b for b in found if os.sep + "quick" + os.sep in b] or found
    save(figure(quick[0]), out, "fig_penetration")
    return {"penetration": table(root)}
