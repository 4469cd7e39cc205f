"""A settled bed as plain arrays (bed.npz, docs/results.md) instead of a YADE scene, and the scene rebuilt from it.

The arrays hold every sphere's state (position, orientation, velocities, mass, inertia, fixed degrees of
freedom, radius, mask), every real contact's ends and the attributes of its geometry and physics that
Python can set and that a later force reads (RECOMPUTED lists what is left out), the periodic cell, the
step, the clock, the scene's tags and its material. Rebuilt, the spheres are appended in id order and the
contacts made in the collider's sweep order with their state (scene.make_contacts): the scene a loaded bed
becomes once its contacts are remade (scene.remake_contacts), in everything a force reads, so a flow run
that remakes its contacts (remake_contacts 1) goes on from either bit for bit. The Hertz law's contacts
only (scene.remake_contacts).

The collider's bounds decide which touching pairs (two fixed lid spheres in contact, with no force) a remake
makes, so the spheres' bounds are stored too (their last update's step, position and sweep length; their
extents are recomputed). YADE lets Python set neither them nor the clock: the rebuilt scene goes once
through YADE's XML form, the bed's clock and bounds written there (Python's repr: the same doubles).

usage: compact_bed.py BED_FOLDER [BED_FOLDER ...]   writes bed.npz beside each bed.yade.gz
"""
import json
import os
import re
import sys
import tempfile

import numpy as np

from store import paths
from yade_scripts import scene
from yade import O, utils, FrictMat, Vector3

STATE_FIELDS = ("pos", "ori", "vel", "angVel", "angMom", "mass", "inertia", "refPos")   # b.state's, float64 each
DOF_NAMES = "xyzXYZ"
# Left out of a contact's stored state: the outputs each step computes afresh before any force reads them (Ig2:
# the contact point; the Hertz law: the stiffnesses from the overlap, the normal force, the viscous parts, the
# shear force from its elastic part, the slip bound and flag), and the totals no force reads (the energy
# tracker's shear displacements, the adhesion law's first gap). A rebuilt contact holds the frozen step's values
# of them: the same motion to the bit (tests/test_compact_bed.py), the file 57 % smaller.
RECOMPUTED = {"geom": ("contactPoint",),
              "phys": ("kn", "ks", "normalForce", "normalViscous", "shearViscous", "shearForce", "Fs", "isSliding",
                       "usElastic", "usTotal", "initD")}


def _columns(value):
    """A YADE attribute's value as floats: a number or bool one, a vector its components, a quaternion w, x, y, z."""
    if isinstance(value, (bool, int, float)):
        return [float(value)]
    if hasattr(value, "toAxisAngle"):
        return [value[3], value[0], value[1], value[2]]
    return [float(x) for x in value]


def _value(kind, row):
    """The YADE value of ``kind`` (the attribute's value now, for its type) from its columns ``row``."""
    if isinstance(kind, bool):
        return bool(row[0])
    if isinstance(kind, (int, float)):
        return type(kind)(row[0])
    return type(kind)(*row)


def _table(records):
    """{name: (n, k) float64 array} of a list of {name: value} dicts with the same names."""
    names = list(records[0]) if records else []
    return {name: np.array([_columns(r[name]) for r in records], dtype=float) for name in names}


def arrays():
    """The bed now in O as {name: array}."""
    bodies = list(O.bodies)
    if any(type(b.shape).__name__ != "Sphere" or b.clumpId >= 0 for b in bodies) or any(
            b.id != k for k, b in enumerate(bodies)):
        raise ValueError("compact bed: only a scene of unclumped spheres with ids 0..n-1 is stored")
    if len(O.materials) != 1 or type(O.materials[0]).__name__ != "FrictMat":
        raise ValueError("compact bed: only a scene of one FrictMat material (the Hertz law's) is stored")
    hsize = np.array([[O.cell.hSize[r][c] for c in range(3)] for r in range(3)])
    if O.periodic and np.count_nonzero(hsize - np.diag(np.diag(hsize))):
        raise ValueError("compact bed: only a box-shaped periodic cell (scene.periodic_cell) is stored")
    out = {f"body.{k}": np.array([_columns(getattr(b.state, k)) for b in bodies], dtype=float) for k in STATE_FIELDS}
    out.update({"body.radius": np.array([b.shape.radius for b in bodies], dtype=float),
                "body.mask": np.array([b.mask for b in bodies], dtype=np.int64),
                "body.dynamic": np.array([b.dynamic for b in bodies], dtype=bool),
                "body.blocked": np.array([[c in b.state.blockedDOFs for c in DOF_NAMES] for b in bodies], dtype=bool)})
    if any(b.bound is None for b in bodies):
        raise ValueError("compact bed: a sphere without its bound (a scene never stepped) is not stored")
    out.update({"body.bound_iter": np.array([b.bound.lastUpdateIter for b in bodies], dtype=np.int64),
                "body.bound_ref_pos": np.array([_columns(b.bound.refPos) for b in bodies], dtype=float),
                "body.bound_sweep": np.array([b.bound.sweepLength for b in bodies], dtype=float)})
    states = scene.contact_states()
    ends = np.array(sorted(states), dtype=np.int64).reshape(-1, 2)
    cell_dist = {(i.id1, i.id2): tuple(i.cellDist) for i in O.interactions if i.isReal}
    out["contact.ends"] = ends
    out["contact.cell_dist"] = np.array([cell_dist[tuple(e)] for e in ends], dtype=np.int64).reshape(-1, 3)
    for part, k in (("geom", 0), ("phys", 1)):
        for name, column in _table([states[tuple(e)][k] for e in ends]).items():
            if name not in RECOMPUTED[part]:
                out[f"contact.{part}.{name}"] = column
    out.update({"scene.hsize": hsize,
                "scene.periodic": np.array(O.periodic), "scene.dt": np.array(O.dt),
                "scene.time": np.array(O.time), "scene.iter": np.array(O.iter, dtype=np.int64),
                "scene.tags": np.array(json.dumps({k: O.tags[k] for k in O.tags.keys()})),
                "scene.material": np.array(json.dumps(O.materials[0].dict()))})
    return out


def write(folder):
    """bed.npz of the bed now in O, in ``folder``, written atomically; returns its path."""
    path = os.path.join(folder, paths.BED_COMPACT)
    tmp = os.path.join(folder, ".tmp-" + paths.BED_COMPACT)
    try:
        np.savez_compressed(tmp, **arrays())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path


def rebuild(path):
    """Replace the scene in O by the bed stored at ``path`` (bed.npz); returns the contacts it could not
    make again (scene.make_contacts)."""
    with np.load(path) as saved:
        a = {k: saved[k] for k in saved.files}
    O.reset()
    O.dt = float(a["scene.dt"])
    O.materials.append(FrictMat(**json.loads(str(a["scene.material"]))))
    if bool(a["scene.periodic"]):
        scene.periodic_cell(*np.diag(a["scene.hsize"]))
    for k, radius in enumerate(a["body.radius"]):
        b = utils.sphere(Vector3(*a["body.pos"][k]), float(radius), material=0, mask=int(a["body.mask"][k]))
        b.dynamic = bool(a["body.dynamic"][k])
        b.state.blockedDOFs = "".join(c for c, on in zip(DOF_NAMES, a["body.blocked"][k]) if on)
        for name in STATE_FIELDS:
            setattr(b.state, name, _value(getattr(b.state, name), a[f"body.{name}"][k]))
        O.bodies.append(b)
    for key, value in json.loads(str(a["scene.tags"])).items():
        O.tags[key] = value
    O.engines = scene.engines(None)
    missing = scene.make_contacts(_contact_states(a))
    _through_xml(a)
    return missing


def _contact_states(a):
    """{(id1, id2): (geometry, physics)} as scene.contact_states gives them, from the arrays ``a``."""
    from yade import ScGeom, MindlinPhys
    kinds = [obj.dict() for obj in (ScGeom(), MindlinPhys())]      # a fresh contact's values, for their types
    parts = [{name[len(prefix):]: a[name] for name in a if name.startswith(prefix)}
             for prefix in ("contact.geom.", "contact.phys.")]
    return {(int(id1), int(id2)): tuple({name: _value(kind[name], column[row]) for name, column in part.items()}
                                        for kind, part in zip(kinds, parts))
            for row, (id1, id2) in enumerate(a["contact.ends"])}


_FLOAT = r"[-+0-9.eEnaif]+"
_BOUND = re.compile(rf"<lastUpdateIter>-?[0-9]+</lastUpdateIter>\s*<refPos>\s*<x>{_FLOAT}</x>\s*<y>{_FLOAT}</y>\s*"
                    rf"<z>{_FLOAT}</z>\s*</refPos>\s*<sweepLength>{_FLOAT}</sweepLength>")


def _through_xml(a):
    """Give the scene in O the bed's clock (time, step count) and its spheres' bounds (the collider's last update
    of each: step, position, sweep length), through the scene's XML form: YADE lets Python set neither."""
    n = len(a["body.radius"])
    bounds = iter(f"<lastUpdateIter>{a['body.bound_iter'][k]}</lastUpdateIter><refPos>"
                  + "".join(f"<{c}>{x!r}</{c}>" for c, x in zip("xyz", map(float, a["body.bound_ref_pos"][k])))
                  + f"</refPos><sweepLength>{float(a['body.bound_sweep'][k])!r}</sweepLength>" for k in range(n))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "scene.xml")
        O.save(path)
        text = open(path).read()
        text, n_time = re.subn(r"<time>[^<]*</time>", f"<time>{float(a['scene.time'])!r}</time>", text, count=1)
        text, n_iter = re.subn(r"<iter>[^<]*</iter>", f"<iter>{int(a['scene.iter'])}</iter>", text, count=1)
        text, n_bounds = _BOUND.subn(lambda _: next(bounds), text)
        if (n_time, n_iter, n_bounds) != (1, 1, n):
            raise RuntimeError(f"compact bed: the scene's XML form has {n_time} clock, {n_iter} step count and "
                               f"{n_bounds} bounds to set, not 1, 1 and {n}")
        open(path, "w").write(text)
        O.load(path)
    if (O.time, O.iter) != (float(a["scene.time"]), int(a["scene.iter"])):
        raise RuntimeError(f"compact bed: the clock reads ({O.time!r}, {O.iter}), not the bed's")


def main(folders):
    for folder in folders:
        O.load(os.path.join(folder, paths.BED_SCENE))
        path = write(folder)
        print(f"compact bed: {path} ({os.path.getsize(path) / 1e3:.0f} KB; scene "
              f"{os.path.getsize(paths.bed_state(folder)) / 1e3:.0f} KB)", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
