"""What a settled bed is, from its bed.json alone: a table to compare building methods and sizes.

    /usr/bin/python3 -m analysis.beds BED_FOLDER [BED_FOLDER ...] [--out FILE.md]

Per bed: spheres, cloud method and fraction, how it settled (real contacts throughout, or soft
first, K of --presettle, the settling step's factor of --settle-step, and whether its contacts were
remade at every settling checkpoint), threads, the
settling time in t+ and wall seconds (and per t+), when the landed criterion (mean and
largest speed) would first have held, the bulk concentration (mean slice concentration
between 1 d above the floor and 2 d below the surface), the surface statistics (highest sphere top and the mean-top surface
above the floor, in d, and their difference), and the mean coordination number.
"""
import argparse
import os
import sys

import numpy as np

from store import results

LANDED = (1e-3, 2e-2)      # the earliest beds' rest bounds: mean speed and largest speed, u*


def method(bed):
    """How a bed settled, in a few words: its --presettle K, --settle-step F, --remake-contacts and
    --keep-fluid-forces."""
    soft, step = bed.get("presettle", 1), bed.get("settle_step", 1)
    return ((f"soft K = {soft:g}" if soft > 1 else "real") + (f", step x {step:g}" if step > 1 else "")
            + (", contacts remade" if bed.get("remake_contacts") else "")
            + (", fluid forces kept" if bed.get("keep_fluid_forces") else ""))


def row(folder):
    bed = results.read_json(os.path.join(folder, "bed.json"))
    d = bed["case"]["d"]
    settle, hist = bed["settle"], bed["settle"].get("history", {})
    landed = [t for t, m, x in zip(hist.get("t_plus", []), hist.get("mean", []), hist.get("max", []))
              if m < LANDED[0] and x < LANDED[1]]
    z, phi = np.array(bed["porosity_profile"]["z_m"]), np.array(bed["porosity_profile"]["phi"])
    bulk = (z > bed["bottom_m"] + d) & (z < bed["surface_m"]["max"] - 2 * d)
    return dict(name=os.path.basename(os.path.normpath(folder)), n=bed["n_spheres"], cloud=bed.get("cloud", "makecloud"),
                fraction=bed.get("cloud_fraction", 0.2), method=method(bed), threads=bed.get("threads", 1),
                status=bed.get("status", "settled"),
                t_plus=settle["t_plus"], wall=bed["wall_time_s"], landed=landed[0] if landed else None,
                bulk_phi=float(phi[bulk].mean()) if bulk.any() else float("nan"),
                top=bed["bed_depth_d"]["max"], mean_top=bed["bed_depth_d"]["mean_top"],
                coordination=bed.get("coordination", float("nan")))


def markdown(rows):
    lines = ["| bed | spheres | cloud | settled | threads | status | settled at t+ | wall s | s per t+ |"
             " landed criterion at t+ | bulk phi | highest top, d | mean top, d | difference, d | coordination |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        landed = f"{r['landed']:.1f}" if r["landed"] is not None else "not met"
        lines.append(f"| {r['name']} | {r['n']} | {r['cloud']} {r['fraction']:g} | {r['method']} | {r['threads']} |"
                     f" {r['status']} |"
                     f" {r['t_plus']:.1f} | {r['wall']:.0f} | {r['wall'] / r['t_plus']:.1f} | {landed} |"
                     f" {r['bulk_phi']:.3f} | {r['top']:.2f} | {r['mean_top']:.2f} | {r['top'] - r['mean_top']:.2f} |"
                     f" {r['coordination']:.2f} |")
    return "\n".join(lines) + "\n"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("beds", nargs="+")
    p.add_argument("--out")
    a = p.parse_args(argv)
    missing = [b for b in a.beds if not os.path.exists(os.path.join(b, "bed.json"))]
    if missing:
        print(f"error: beds: no bed.json in {', '.join(missing)}", file=sys.stderr)
        return 2
    text = markdown([row(b) for b in a.beds])
    if a.out:
        results.atomic_write(a.out, text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
