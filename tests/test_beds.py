"""analysis.beds on a synthetic bed.json with known answers."""
import os

import numpy as np
import pytest

from analysis import beds
from store import results


def test_bed_table_reads_bulk_concentration_surfaces_and_the_landed_criterion(tmp_path):
    d = 1e-3
    z = np.arange(0.25, 12, 0.5) * d
    phi = np.where(z < 7 * d, 0.55, 0.0)
    bed = dict(case=dict(d=d), n_spheres=400, cloud="rsa", cloud_fraction=0.3, threads=1, status="settled",
               settle=dict(t_plus=30.0, history=dict(t_plus=[1, 2, 3], mean=[1e-2, 5e-4, 4e-4], max=[0.5, 0.3, 0.01])),
               wall_time_s=90.0, porosity_profile=dict(z_m=z.tolist(), phi=phi.tolist()), bottom_m=d,
               surface_m=dict(max=8 * d), bed_depth_d=dict(max=7.0, mean_top=6.4), coordination=4.5)
    folder = tmp_path / "bed"
    results.write_json(os.path.join(folder, "bed.json"), bed)
    r = beds.row(str(folder))
    assert r["bulk_phi"] == pytest.approx(0.55) and r["landed"] == 3 and r["top"] - r["mean_top"] == pytest.approx(0.6)
    assert "| bed | 400 | rsa 0.3 | real |" in beds.markdown([r])
    assert beds.method(dict(presettle=10, settle_step=3.0)) == "soft K = 10, step x 3"
    assert beds.method(dict(presettle=1, settle_step=2.0)) == "real, step x 2"
    assert beds.main([str(tmp_path / "nothing")]) == 2
