"""The bed surface's own size effect, from the settled beds alone: the highest sphere top above the mean top
against cell area, extrapolated to the paper's domain (an extreme-value tail fit)."""
from analysis import surface
from store.declare import Study

STUDY = Study("surface", "the highest sphere against cell area, to the paper's domain (beds only)",
              report=lambda root, out: surface.report(root, out))
