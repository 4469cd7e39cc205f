"""v_t+ against the cell's area and the bed's depth (Case 5 at the quick depth): 20 x 12, 40 x 24 and 80 x 48 d
cells (1 595 to 25 522 spheres), beds 12 d and 14.5 d (the paper's 32 wall units) deep, beds pre-settled soft
and settled with real contacts, against the quick cell; fitted by three models of the size effect and taken
to the paper's domain (analysis/convergence.py)."""
from analysis import convergence
from store import stored
from store.declare import Study, run
from studies import ensemble, quick, settling

# (bed set, seeds, P+): the committed ladders first, in the order they were run
LADDERS = (("cell20", (1, 2), (1.4, 3.6, 7.1)), ("cell40", (1,), (1.4, 3.6)), ("depth12", (1,), (1.4, 3.6)),
           ("depth32", (1,), (1.4, 3.6)), ("cell20soft", (1,), (3.6, 1.4)), ("cell40", (2,), (3.6, 1.4)),
           ("cell20soft", (2,), (3.6, 1.4)), ("cell40", (3,), (3.6,)), ("depth32", (2,), (3.6,)))
LOCKED_T_PLUS = 100.0     # P+ = 1.4 on the 80 x 48 d bed: long enough to end steady or locked (the quick bed locks by 66)
# the large cells at speed: contacts remade in memory order, after the bed's load and every checkpoint
LARGE = tuple(run(f"cell80_case5_P{p:g}_seed1", "cell80", 5, p, 1, duration_t_plus=t, remake_contacts=1)
              for p, t in ((3.6, 30.0), (1.4, LOCKED_T_PLUS))) + \
    tuple(run(f"cell40real_case5_P3.6_seed{seed}", "cell40real", 5, 3.6, seed, remake_contacts=1) for seed in (1, 2))
RUNS = tuple(run(f"{b}_case5_P{p:g}_seed{seed}", b, 5, p, seed) for b, seeds, ps in LADDERS
             for seed in seeds for p in ps) + LARGE


def report(root, out):
    declared = RUNS + quick.RUNS + ensemble.RUNS + settling.RUNS
    found, _ = stored.of_declared(declared, root)
    blocks = convergence.report(found, root, out)
    missing = stored.of_declared(RUNS, root)[1]
    if missing:
        blocks["convergence"] += "\n\nNot yet run or not complete: " + ", ".join(missing) + "."
    return blocks


STUDY = Study("convergence", "v_t+ on cells of 60 to 3 840 d^2 and beds 6 to 14.5 d deep, to the paper's domain", RUNS,
              report)
