"""The contact parameters: Case 5 on the quick bed of seed 1 and beds derived from it (the same grains,
re-settled) with Young's modulus 10-1000 times the step's, friction 0.3 and 0.7, restitution 0.3 and 0.9, and
YADE's linear law without and with a slip-limited twist, each against the default bed's run."""
from analysis import contacts
from store.declare import Study, run

P_PLUS = (3.6, 1.4)
# (name, young_factor, friction, restitution, law, twist)
VARIANTS = (("base", 1, 0.5, 0.65, "hertz", 0), ("E10", 10, 0.5, 0.65, "hertz", 0),
            ("E100", 100, 0.5, 0.65, "hertz", 0), ("E1000", 1000, 0.5, 0.65, "hertz", 0),
            ("mu0.3", 1, 0.3, 0.65, "hertz", 0), ("mu0.7", 1, 0.7, 0.65, "hertz", 0),
            ("e0.3", 1, 0.5, 0.3, "hertz", 0), ("e0.9", 1, 0.5, 0.9, "hertz", 0),
            ("linear", 1, 0.5, 1, "linear", 0), ("tw0.01", 1, 0.5, 1, "linear", 0.01),
            ("tw0.1", 1, 0.5, 1, "linear", 0.1))
REFRESH = 50      # the default contacts' refresh; a stiffer bed keeps it in time: 50 sqrt(young_factor) steps
RUNS = tuple(run(f"contacts_{name}_case5_P{p:g}_seed1", "contacts", 5, p, young_factor=factor, friction=mu,
                 restitution=e, law=law, twist=twist, iter_period=round(REFRESH * factor ** 0.5))
             for name, factor, mu, e, law, twist in VARIANTS for p in P_PLUS)
STUDY = Study("contacts", "stiffness over three decades, friction, restitution and twisting, on one bed's grains",
              RUNS, lambda root, out: contacts.report(RUNS, root, out))
