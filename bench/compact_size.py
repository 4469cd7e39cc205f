"""Benchmark: the committed beds' scenes against their compact state (yade_scripts/compact_bed.py).

    /usr/bin/python3 -m bench.compact_size [--out reference/bench/compact_size.json]

For every bed scene committed in reference/ (bed.yade.gz), in one YADE process: load it, write its compact
state into a temporary folder, and record both sizes with the bed's bodies and real contacts, and the time
the scene takes to load against the time its compact state takes to rebuild (the second includes its frozen
step and the pass through YADE's XML form). Written atomically with the machine and the commit.
"""
import argparse
import glob
import os
import sys
import tempfile
import time

from store import paths, results


def measure(scene_path):
    from yade import O
    from yade_scripts import compact_bed
    began = time.time()
    O.load(scene_path)
    loaded = time.time() - began
    bodies, contacts = len(O.bodies), sum(i.isReal for i in O.interactions)
    with tempfile.TemporaryDirectory() as tmp:
        compact = compact_bed.write(tmp)
        size = os.path.getsize(compact)
        began = time.time()
        compact_bed.rebuild(compact)
        rebuilt = time.time() - began
    return dict(bed=os.path.relpath(os.path.dirname(scene_path), paths.REFERENCE), bodies=bodies, contacts=contacts,
                scene_bytes=os.path.getsize(scene_path), compact_bytes=size, load_s=loaded, rebuild_s=rebuilt)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", default=os.path.join(paths.REFERENCE, "bench", "compact_size.json"))
    a = p.parse_args(argv)
    from yade_scripts import scene  # noqa: F401  (boots YADE)
    beds = []
    for path in sorted(glob.glob(os.path.join(paths.REFERENCE, "*", "beds", "*", paths.BED_SCENE))):
        beds.append(measure(path))
        b = beds[-1]
        print(f"{b['bed']}: {b['bodies']} bodies, {b['contacts']} contacts: scene {b['scene_bytes'] / 1e3:.0f} KB, "
              f"compact {b['compact_bytes'] / 1e3:.0f} KB; load {b['load_s']:.2f} s, rebuild {b['rebuild_s']:.2f} s",
              flush=True)
    results.write_json(a.out, dict(beds=beds, machine=results.machine(), git_commit=results.git_commit()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
