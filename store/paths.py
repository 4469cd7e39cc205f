"""Where everything is: the repository and its folders, and the folders of a results root.

A results root (results/, or the committed reference/) holds a folder per bed set
(store/setups.py): ``<bedset>/beds/<bed>/`` (a settled bed, built once and reused) and
``<bedset>/runs/<run>/`` (a flow run, named by its description); a study's report and figures go
to ``reports/<study>/``.
"""
import os

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(REPO, "reference")        # committed compact results, in the results layout
TABLES = os.path.join(REPO, "yade_scripts")        # the yade-batch tables, generated from studies/
DOCS = os.path.join(REPO, "docs")
DOC_FIGURES = os.path.join(DOCS, "figures")         # the figures the docs show, generated from reference/
TOOLS = os.path.join(REPO, "tools")


def script_env(**extra):
    """The environment for the package's scripts (yade_scripts/*.py, under /usr/bin/python3): the
    repository first on PYTHONPATH, so that they find the package, and ``extra`` variables."""
    path = [REPO] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p and p != REPO]
    return dict(os.environ, PYTHONPATH=os.pathsep.join(path), **extra)


def bed_folder(root, bedset, case, seed, u_star=0.0, contacts=None, d_mm=0.0, nu_mm2_s=0.0):
    """Where the bed of (case, seed) of a bed set is kept; a friction velocity other than the case's
    (m/s, the Shields sweep), contacts other than the default (an engines.contacts.Contacts), a grain
    diameter other than the case's (mm) and a fluid's viscosity other than water's (mm^2/s) have beds of their
    own."""
    tag = (f"_d{d_mm:g}mm" if d_mm else "") + (f"_nu{nu_mm2_s:g}" if nu_mm2_s else "") + \
        (f"_ustar{u_star:g}" if u_star else "") + (contacts.label() if contacts is not None else "")
    return os.path.join(root, bedset, "beds", f"case{case}{tag}_seed{seed}")


BED_SCENE, BED_COMPACT = "bed.yade.gz", "bed.npz"  # a bed's state: its YADE scene, or its arrays (yade_scripts/compact_bed.py)


def bed_state(folder):
    """The file of ``folder`` that holds its bed's state: the scene where there is one, else the compact
    state; None if neither is there."""
    for name in (BED_SCENE, BED_COMPACT):
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    return None


def run_folder(root, bedset, description):
    return os.path.join(root, bedset, "runs", description)


def report_folder(root, study):
    return os.path.join(root, "reports", study)
