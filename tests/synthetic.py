"""Synthetic run folders with known answers, in the results format (no YADE)."""
import os

import numpy as np

from store import results


def write_run(root, preset, case, p_plus, vt_steady, status="complete", bed_depth=30.0, noise=0.0,
              decay=(0.05, 0.5), break_fraction=0.2, ramp=20.0, duration=40.0, seed=0, bed_seed=1, name=None,
              params=None, d_plus=2.2, initial=0.0, drift=0.0, flux_per_vt=0.0, case_meta=None):
    """A run whose v_t+ relaxes to ``vt_steady`` from a settling residual ``initial`` (a steady value
    below it falls), growing by the fraction ``drift`` over its last third, and whose in-bed particle velocity is
    ln v = (h - 1)/a above h_b = 1 - break_fraction and decays with length b below
    (h = height/H, (a, b) = ``decay``): the slope change sits ``break_fraction`` down. Its q* is ``flux_per_vt``
    times v_t+; ``case_meta`` adds to its meta's case."""
    name = name or f"case{case}_P{p_plus:g}_seed{bed_seed}"
    folder = os.path.join(root, preset, "runs", name)
    rng = np.random.default_rng(seed)
    t = np.arange(0, duration + 1e-9, 0.1)
    growth = 1 + 3 * drift * np.clip(t / duration - 2 / 3, 0, None)
    vt = vt_steady * (1 - np.exp(-t / 5.0)) * growth + initial * np.exp(-t) + 1e-6 + \
        noise * vt_steady * rng.normal(size=t.size)
    series = [(ti, vi, 0, 0, 1.0, 0, 50, min(ti / ramp, 1), p_plus, p_plus, 0, vi, 0, flux_per_vt * vi)
              for ti, vi in zip(t, vt)]
    y = np.arange(-bed_depth + 0.25, 4.0, 0.5)
    h = (y + bed_depth) / bed_depth
    a, b = decay
    hb = 1 - break_fraction
    ln_v = np.where(h >= hb, (h - 1) / a, (hb - 1) / a + (h - hb) / b)
    v = np.where(y > 0, np.nan, 0.5 * p_plus * np.exp(ln_v))
    u = np.where(y >= 0, y + p_plus, p_plus * np.exp(y / p_plus))
    prof = [(yi, vi, vi, ui, 0.55 if yi < 0 else 0.0) for yi, vi, ui in zip(y, v, u)]
    results.write_csv(os.path.join(folder, "timeseries.csv"), results.TIMESERIES, series)
    results.write_csv(os.path.join(folder, "profiles.csv"), results.PROFILES, prof)
    meta = dict(status=status, params=dict(dict(case=case, P_plus=p_plus, preset=preset, seed=bed_seed, lift=1,
                                                ramp_t_plus=ramp),
                                           **(params or {})),
                case=dict(dict(d_plus=d_plus, length_unit_m=1e-4), **(case_meta or {})), cell_m=[2e-3, 1.2e-3, 1e-2],
                bed=dict(n_spheres=100),
                bed_depth_plus=bed_depth,
                yade_version="test", git_commit="test", threads=1, momentum_budget=dict(ratio=100.0), wall_time_s=1.0)
    results.write_json(os.path.join(folder, "meta.json"), meta)
    return folder


def loaded(root, bedsets):
    """Every complete synthetic run under root/<bed set>/runs/ of ``bedsets``."""
    from store import stored
    return [r for b in bedsets for r in stored.load(os.path.join(root, b), warn=None)[0]]


def declared(root, bedset):
    """store/declare.py Runs of every run folder under root/bedset."""
    import glob
    from store.declare import Run
    return [Run(os.path.basename(f), dict(preset=bedset)) for f in sorted(glob.glob(os.path.join(root, bedset, "runs", "*")))]
