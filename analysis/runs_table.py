"""The steady top-layer velocity of each run of a study, with its state (analysis/steady.py)."""
from analysis import figures
from store import stored


def markdown(found, missing):
    lines = ["| run | P+ | seed | steady v_t+ | stderr | state | drift of the window |", "|---|---|---|---|---|---|---|"]
    for r in found:
        s = figures.steady_of(r)
        lines.append(f"| {r.name} | {r.p_plus:g} | {r.meta['params']['seed']} | {s.value:.3g} | {s.stderr:.2g} | "
                     f"{s.state} | {100 * s.drift:+.0f} % |")
    return "\n".join(lines + stored.left_out(missing))


def report(declared, root):
    found, missing = stored.of_declared(declared, root)
    return {"runs": markdown(found, missing) if found else "No complete run yet."}
