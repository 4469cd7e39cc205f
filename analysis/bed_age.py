"""Bed age (studies/bed_age.py): does a bed held first under a weaker flow carry less flux at a theta, and so
have a higher threshold, than the same bed set moving fresh (Charru et al. 2004 report a threshold rising
under flow)?

- An aged run's flux: its ``q_star`` series once the age has ended (engines/profile.py age_end), read as the
  flux study reads a fresh run (analysis/flux.py run_flux): shifted so that the age's last ramp-length stands
  where a fresh run's ramp is, so that its decision window is the same last third of the 320 t+ at the run's
  own theta (193-300 t+ after the step), and its floor the flux the aged bed carried just before the step.
- Its fresh twin: the flux study's run on the same bed (the same bed folder: same seed and u*).
- Per theta and bed: aged q* over fresh q*. The threshold: theta_c with b fixed at Lobkovsky et al.'s 1.75
  (analysis/flux.py fit), bed by bed, from the aged fluxes and from the fresh ones at the same thetas; the
  rise is their difference, with its range over the beds.
Every criterion here was fixed on 2026-12-23, before the runs of studies/bed_age.py existed.
"""
import dataclasses

import numpy as np

from analysis import flux, reference
from analysis.style import block, finish, styled, subplots
from engines import profile
from store import stored


def after_age(run):
    """The run from its age's end on, as flux.run_flux reads a fresh run: t+ shifted by the age, less a ramp."""
    p = run.meta["params"]
    end = profile.age_end(p["ramp_t_plus"], p["age_theta"] / run.meta["case"]["shields_of_u_star"], p["age_t_plus"])
    shift = end - p["ramp_t_plus"]
    keep = run.series["t_plus"] >= shift
    series = {k: v[keep] for k, v in run.series.items()}
    series["t_plus"] = series["t_plus"] - shift
    return dataclasses.replace(run, series=series)


def pairs(aged, fresh, root):
    """[(theta, seed, aged row, fresh row or None)] of the aged runs stored under root, and the names missing."""
    done, missing = stored.of_declared(aged, root)
    twins = {}
    for r in stored.of_declared(fresh, root)[0]:
        row = flux.run_flux(r)
        if row is not None:
            twins[(row["theta"], row["seed"])] = row
    out = []
    for r in done:
        row = flux.run_flux(after_age(r))
        out.append((row["theta"], row["seed"], row, twins.get((row["theta"], row["seed"]))))
    return sorted(out, key=lambda x: (x[0], x[1])), missing


def _q(row):
    d = row["decision"]
    return "0 (locked)" if d.state == "locked" else f"{d.value:.2g} ± {d.stderr:.1g} ({d.state})"


def theta_c_by_bed(found, which):
    """{seed: theta_c with b = 1.75} of the aged (which = 2) or fresh (3) fluxes of each bed that has both at
    flux.MIN_THETAS_FIXED thetas or more."""
    b = reference.LOBKOVSKY_FLUX_EXPONENT[0]
    out = {}
    for seed in sorted({s for _, s, _, _ in found}):
        both = [x for x in found if x[1] == seed and x[3] is not None and flux.fitted(x[2]) and flux.fitted(x[3])]
        law = flux.fit([(x[0], x[which]["decision"].value) for x in both], b)
        if law is not None:
            out[seed] = law[0]
    return out


def markdown(found, missing, age_theta, age_t_plus):
    lines = [f"| theta | bed | q* fresh (flux study) | q* aged ({age_t_plus:g} t+ at theta = {age_theta:g} first) | "
             "aged / fresh |", "|---|---|---|---|---|"]
    for theta, seed, aged, fresh in found:
        ratio = (f"{aged['decision'].value / fresh['decision'].value:.2f}" if fresh and flux.fitted(fresh)
                 and flux.fitted(aged) else "-")
        lines.append(f"| {theta:.3g} | seed {seed} | {_q(fresh) if fresh else 'not run'} | {_q(aged)} | {ratio} |")
    aged_c, fresh_c = theta_c_by_bed(found, 2), theta_c_by_bed(found, 3)
    beds = sorted(set(aged_c) & set(fresh_c))
    if beds:
        rise = [aged_c[s] - fresh_c[s] for s in beds]
        lines += ["", f"theta_c with b = {reference.LOBKOVSKY_FLUX_EXPONENT[0]:g}, bed by bed, over the same thetas: " +
                  "; ".join(f"seed {s}: fresh {fresh_c[s]:.3f}, aged {aged_c[s]:.3f}" for s in beds) +
                  f". The rise: {np.mean(rise):+.3f} (range {min(rise):+.3f} to {max(rise):+.3f} over {len(beds)} "
                  f"bed{'s' * (len(beds) > 1)})."]
    if missing:
        lines += ["", f"Still to run: {len(missing)} of the study's {len(found) + len(missing)} runs "
                  "(yade_scripts/bed_age.table)."]
    return "\n".join(lines) + "\n"


@styled
def figure(found):
    """q* against theta, each bed fresh (filled) and aged (open), a bed at rest at the axis' floor."""
    fig, ax = subplots(figsize=(4.2, 3.2))
    floor = 1e-6
    for k, (label, which, fill) in enumerate((("fresh", 3, None), ("aged", 2, "none"))):
        rows = [(x[0], x[which]) for x in found if x[which] is not None]
        ax.plot([t for t, _ in rows], [r["decision"].value if flux.fitted(r) else floor for _, r in rows],
                "os"[k], mfc=fill, color="C0", ms=4, ls="none", label=label)
    return finish(fig, ax, "theta", "q* (the floor: a bed at rest)", yscale="log")


def report(aged, fresh, root, out, age_theta, age_t_plus):
    found, missing = pairs(aged, fresh, root)
    return block("bed_age", found, missing, lambda f, m: markdown(f, m, age_theta, age_t_plus), figure, out)
