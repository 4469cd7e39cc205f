"""The penetration depth each settled bed implies by Brinkman's equation on its own porosity, against the
paper's P+ = 0.2 to 25 and Gyr & Schmid's 3.6 (beds only)."""
from analysis import penetration
from store.declare import Study

STUDY = Study("penetration", "the P+ each bed's own porosity implies (Brinkman; beds only)",
              report=lambda root, out: penetration.report(root, out))
