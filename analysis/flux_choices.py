"""theta_c of the flux study under the analysis choices a careful reader could make, beside the package's.

Declared on 2026-12-24, after the 0.2 mm sweep's fluxes were committed and before any other size's: the
decision window of each flux (analysis/steady.py WINDOWS: the last third, the package's; the last half; after
t+ = 40), and the runs held to the second cap read in place of their first (the package's) or the first caps
alone. Each reading fits theta_c with b free and with b fixed at Lobkovsky et al.'s, each with its bootstrap
interval over beds (analysis/flux.py threshold), and judges it against the laminar experiments; a verdict that
differs between readings is fragile, and the line under the table names the readings it hinges on.
"""
from analysis import flux, reference, shields
from analysis.steady import DEFAULT_WINDOW, WINDOWS

PACKAGE = ("the package's (last third, held runs read)", dict())
READINGS = (PACKAGE,) + tuple((f"window: {w}", dict(window=w)) for w in WINDOWS if w != DEFAULT_WINDOW) + \
    (("the first caps only (no run read held longer)", dict(continued=False)),)


def verdict(law):
    """The laminar experiments' verdict on a fitted threshold's interval ('-' unfitted or from one bed)."""
    return shields.laminar_text(*law.interval) if law is not None and law.beds > 1 else "-"


def law_text(law):
    return "-" if law is None else f"{law.theta_c:.3f} ({flux.interval_text(law)}; {verdict(law)})"


def fitted_readings(done):
    """{d_mm: [(reading, theta_c b free, theta_c b fixed)]} of the stored runs ``done`` (analysis/flux.py loaded),
    the package's reading first; a fit is None where too few thetas enter it."""
    b = reference.LOBKOVSKY_FLUX_EXPONENT[0]
    out = {}
    for name, options in READINGS:
        for d_mm, sized in flux.by_size(flux.flux_rows(done, **options)).items():
            out.setdefault(d_mm, []).append((name, flux.threshold(sized), flux.threshold(sized, b)))
    return dict(sorted(out.items()))


def table(readings):
    """The markdown of ``readings`` (fitted_readings): a row a size and reading, then robustness()."""
    b = reference.LOBKOVSKY_FLUX_EXPONENT[0]
    lines = [f"| d, mm | reading | theta_c, b free (95 %; laminar) | b | theta_c, b = {b:g} (95 %; laminar) |",
             "|---|---|---|---|---|"]
    lines += [f"| {d_mm:g} | {name} | {law_text(free)} | {'-' if free is None else f'{free.b:.2f}'} | {law_text(fixed)} |"
              for d_mm, found in readings.items() for name, free, fixed in found]
    return "\n".join(lines + ["", robustness(readings)]) + "\n"


def robustness(readings):
    """A sentence a size: under how many readings each fit gives the package's verdict."""
    b = reference.LOBKOVSKY_FLUX_EXPONENT[0]
    return " ".join(f"d = {d_mm:g} mm: {holds(found, 1, 'b free')}; {holds(found, 2, f'b = {b:g}')}."
                    for d_mm, found in readings.items())


def holds(found, k, label):
    """'label, theta_c from .. to .. over the readings; <the package's verdict> under n of the N readings that
    judge it', naming the readings that give another verdict (fragile) and those that cannot judge (a fit over
    fewer than two beds)."""
    laws = [(name, laws[k - 1]) for name, *laws in found]
    said = [(name, verdict(law)) for name, law in laws]
    ours = said[0][1]
    if ours == "-":
        return f"{label}, not judged under the package's reading"
    values = [law.theta_c for _, law in laws if law is not None]
    judged = [(name, v) for name, v in said if v != "-"]
    other = [name for name, v in judged if v != ours]
    unjudged = [name for name, v in said if v == "-"]
    return (f"{label}, theta_c {min(values):.3f} to {max(values):.3f} over the readings; {ours} under "
            f"{len(judged) - len(other)} of the {len(judged)} readings that judge it"
            + (f" (fragile: {', '.join(other)} give another verdict)" if other else "")
            + (f", not judged (fewer than two beds fitted) under {', '.join(unjudged)}" if unjudged else ""))
