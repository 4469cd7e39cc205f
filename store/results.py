"""The results format, shared by the scripts that write it and the analysis that reads it.

A run folder holds ``meta.json`` (how it was made, and ``status``), ``timeseries.csv`` and
``profiles.csv`` (CSV with a header of column names; units in docs/results.md). Every
file is written atomically: to a temporary file in the same folder, then renamed.
"""
import csv
import fcntl
import gzip
import io
import json
import os
import platform
import subprocess
import tempfile

import numpy as np

from engines import arithmetic
from store.paths import REPO
# Columns of a run's CSV files (units: wall units; see docs/results.md).
TIMESERIES = ("t_plus", "vt_plus", "vt_plus_layer2", "vz_top_plus", "max_speed_plus",
              "kinetic_energy_plus", "n_top", "ramp", "u0_plus", "decay_plus", "n_displaced", "vt_plus_mean_top", "n_crossed",
              "q_star")
PROFILES = ("y_plus", "v_plus", "v_plus_mean", "u_plus", "phi")


def atomic_write(path, text):
    """Write ``text`` to ``path`` so that readers see the old file or the new, never half."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=os.path.basename(path))
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def hold_lock(folder, wait=False):
    """An exclusive lock on folder/.lock for as long as the returned file stays open (the
    process's life), or None if another process holds it (with ``wait``: once it lets go).
    Released by the kernel however the holder ends, so a killed run never leaves a stale lock."""
    os.makedirs(folder, exist_ok=True)
    f = open(os.path.join(folder, ".lock"), "a")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
    except BlockingIOError:
        f.close()
        return None
    return f


def write_json(path, data):
    atomic_write(path, json.dumps(data, indent=2, sort_keys=True, default=float) + "\n")


def read_json(path):
    with open(path) as f:
        return json.load(f)


def write_csv(path, columns, rows):
    """Rows of numbers under a header of column names, full double precision."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(columns)
    w.writerows([[repr(float(v)) for v in row] for row in rows])
    atomic_write(path, out.getvalue())


def read_csv(path):
    """A dict of column name -> float array; from PATH.gz where PATH is absent (reference/)."""
    gzipped = not os.path.exists(path) and os.path.exists(path + ".gz")
    with (gzip.open(path + ".gz", "rt") if gzipped else open(path)) as f:
        r = csv.reader(f)
        header = next(r)
        data = np.array([[float(v) for v in row] for row in r], dtype=float).reshape(-1, len(header))
    return {name: data[:, i] for i, name in enumerate(header)}


def git_commit():
    """The package's git commit, with '+dirty' when the tree has uncommitted changes."""
    try:
        rev = subprocess.run(["git", "-C", REPO, "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return rev + ("+dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine():
    """What the numbers of a run depend on beyond the code: the CPU, the SIMD kernels numpy may
    dispatch to, and the arithmetic in use (engines/arithmetic.py: numpy's dispatch targets,
    libm's variants, OpenBLAS's kernels, numpy's and glibc's versions). Runs are bitwise
    reproducible between machines whose ``arithmetic`` agrees: every CPU with AVX2 and FMA."""
    try:
        from numpy.core._multiarray_umath import __cpu_features__ as features
        simd = sorted(k for k, v in features.items() if v)
    except ImportError:
        simd = []
    model = "?"
    if os.path.exists("/proc/cpuinfo"):
        with open("/proc/cpuinfo") as f:
            model = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "?")
    return dict(cpu=model, cores=os.cpu_count(), instruction_set=simd, numpy=np.__version__,
                libc=" ".join(platform.libc_ver()), python=platform.python_version(), arithmetic=arithmetic.signature())


def same_arithmetic(a, b):
    """Whether two machine() records give bit-identical floating point for the same code."""
    return arithmetic.same(arithmetic.of_record(a), arithmetic.of_record(b))
