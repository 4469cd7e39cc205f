"""Benchmark: a scene's contact loop just loaded from its file, and with its contacts remade.

    /usr/bin/python3 -m bench.reload SCENE.yade.gz [SCENE ...] [--steps 150] [--threads 1]

For each saved scene (a bed, or a settling checkpoint), in a fresh process of ``--threads``
OpenMP threads (one by default), three
times in turn: load it, step 10 times (past the collider's first full sort), then time
``--steps`` steps with YADE's engine timers; load it again and remake every contact with its
state (scene.remake_contacts), and time the same steps; load it again and clear every
interaction, so that the collider remakes them in its own sweep order with their history lost,
and time them. Prints the milliseconds a step and the InteractionLoop's cost per interaction,
side by side in one process: a loaded scene's InteractionLoop costs more than a remade one's,
contacts remade with their state cost what cleared ones do, and a scene never reloaded but settled
for long costs what a reloaded one does: the contacts' order in memory, not the loading, is what
costs (docs/benchmarks.md).
"""
import argparse
import os
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WARM = 10


def timed(steps):
    """(ms a step, InteractionLoop ms a step, interactions) over ``steps`` steps after WARM."""
    from yade import O
    for _ in range(WARM):
        O.step()
    O.timingEnabled = True
    for e in O.engines:
        e.execTime = 0
    start = time.time()
    for _ in range(steps):
        O.step()
    wall = (time.time() - start) / steps * 1e3
    loop = next(e for e in O.engines if e.__class__.__name__ == "InteractionLoop")
    return wall, loop.execTime / 1e6 / steps, len(O.interactions)


ROUNDS = 3


def measure(scene_file, steps):
    from yade_scripts import scene  # boots YADE
    from yade import O
    ways = (("loaded", lambda: None), ("remade with their state", scene.remake_contacts),
            ("remade, history lost", lambda: O.interactions.clear()))
    rows = []
    for _ in range(ROUNDS):
        for name, prepare in ways:
            O.load(scene_file)
            prepare()
            rows.append((name,) + timed(steps))
    print(f"{scene_file}: {len(O.bodies)} bodies")
    for name, wall, loop, n in rows:
        print(f"  {name}: {wall:8.2f} ms a step, InteractionLoop {loop:8.2f} ms ({n} interactions, "
              f"{loop / n * 1e6:.0f} ns each)", flush=True)
    for name, _ in ways:
        ns = sorted(loop / n * 1e6 for w, _, loop, n in rows if w == name)
        print(f"  median of {ROUNDS}, {name}: {ns[len(ns) // 2]:.0f} ns an interaction")


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("scenes", nargs="+")
    p.add_argument("--steps", type=int, default=150)
    p.add_argument("--threads", type=int, default=1, help="OpenMP threads of the measuring process")
    p.add_argument("--one", action="store_true", help=argparse.SUPPRESS)    # the child process
    a = p.parse_args(argv)
    if a.threads < 1:
        p.exit(2, f"error: threads: {a.threads} not allowed (>= 1)\n")
    if a.one:
        measure(a.scenes[0], a.steps)
        return 0
    from store.paths import script_env
    env = script_env(OMP_NUM_THREADS=str(a.threads))
    return max(subprocess.call([sys.executable, __file__, s, "--steps", str(a.steps), "--one"], env=env)
               for s in a.scenes)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
