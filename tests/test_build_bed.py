"""yade_scripts/build_bed.py on the smoke preset, headless: a bed stopped "not settled" goes on
to the bed built in one go, bit for bit; damped settling ends undamped; the column tops agree
with bed.json's surfaces."""
import os
import subprocess

import numpy as np
import pytest

from store import results
from tests.conftest import REPO

pytestmark = pytest.mark.yade   # starts YADE

PYTHON = "/usr/bin/python3"


def build(out, *extra):
    return subprocess.run([PYTHON, "yade_scripts/build_bed.py", "--preset", "smoke", "--case", "5", "--seed", "3",
                           "--out", str(out), *extra], cwd=REPO, capture_output=True, text=True, timeout=600,
                          env=dict(os.environ, OMP_NUM_THREADS="1"))


def record(folder):
    bed = results.read_json(os.path.join(folder, "bed.json"))
    return {k: v for k, v in bed.items() if k not in ("wall_time_s", "git_commit")}


@pytest.fixture(scope="module")
def one_go(tmp_path_factory):
    out = tmp_path_factory.mktemp("bed") / "one_go"
    done = build(out, "--checkpoint-t-plus", "2")
    assert done.returncode == 0, done.stderr[-2000:]
    return out


def test_a_bed_stopped_not_settled_goes_on_to_the_same_bed(one_go, tmp_path):
    out = tmp_path / "parts"
    first = build(out, "--checkpoint-t-plus", "2", "--max-t-plus", "4")
    assert first.returncode != 0 and "not settled" in first.stderr.strip().splitlines()[-1]
    kept = results.read_json(str(out / "bed.json"))
    assert kept["status"] == "not settled" and kept["settle"]["why_not"] and (out / "settling").is_dir()
    assert not (out / "bed.yade.gz").exists()
    second = build(out, "--checkpoint-t-plus", "2")
    assert second.returncode == 0 and "continuing from its settling state" in second.stdout
    assert record(out) == record(one_go)
    assert (out / "surface.csv").read_text() == (one_go / "surface.csv").read_text()
    assert not (out / "settling").exists()


def test_what_follows_each_reload_keeps_a_resumed_build_the_build_in_one_go(one_go, tmp_path):
    """--remake-contacts and --keep-fluid-forces act after each checkpoint's reload, in one go and resumed alike."""
    one, parts, reload = tmp_path / "one", tmp_path / "parts", ("--checkpoint-t-plus", "2", "--remake-contacts",
                                                                  "--keep-fluid-forces")
    done = build(one, *reload)
    assert done.returncode == 0, done.stderr[-2000:]
    first = build(parts, *reload, "--max-t-plus", "4")
    assert first.returncode != 0 and (parts / "settling").is_dir()
    assert build(parts, *reload).returncode == 0
    assert record(parts) == record(one) and record(one)["remake_contacts"] is True and record(one)["keep_fluid_forces"]
    assert record(one)["settle"]["history"] != record(one_go)["settle"]["history"]


def test_a_build_stopped_while_stiffening_goes_on_to_the_same_bed(tmp_path):
    """Stopped at a checkpoint in the middle of the stiffening stages, a soft-started build leaves
    that checkpoint for its resumed build, which applies the next stage once, as the build in one
    go did (it saved its state again after applying it, and the resumed build applied it twice)."""
    soft = ("--presettle", "5", "--checkpoint-t-plus", "0.5")
    done = build(tmp_path / "one", *soft)
    assert done.returncode == 0, done.stderr[-2000:]
    stiffened = record(tmp_path / "one")["soft_until_t_plus"]
    stop = round(2 * (stiffened - 2.0)) / 2                 # four stages of eight before the real contacts
    first = build(tmp_path / "parts", *soft, "--max-t-plus", f"{stop:g}")
    assert first.returncode != 0 and "stiffening" in record(tmp_path / "parts")["settle"]["why_not"]
    assert build(tmp_path / "parts", *soft).returncode == 0
    assert record(tmp_path / "parts") == record(tmp_path / "one")


REMADE_PROBE = """
import sys, numpy as np
from yade_scripts import scene
from yade import O
def moved(prepare):
    O.load(sys.argv[1]); shear = {(i.id1, i.id2): tuple(i.phys.shearForce) for i in O.interactions if i.isReal}
    dropped = [k for k in prepare() or () if any(O.bodies[j].dynamic for j in k)]
    kept = sum(tuple(i.phys.shearForce) == shear.get((i.id1, i.id2)) for i in O.interactions if i.isReal)
    scene.advance(30)
    return np.array([list(b.state.pos) + list(b.state.vel) for b in O.bodies]), kept, len(shear), dropped
a, _, n, _ = moved(lambda: 0)
b, kept, _, dropped = moved(scene.remake_contacts)
c, _, _, _ = moved(lambda: O.interactions.clear())   # the container of the scene loaded in moved()
v = np.abs(a[:, 3:]).max()
print(n, kept, len(dropped), np.abs(a - b)[:, 3:].max() / v, np.abs(a - c)[:, 3:].max() / v)
"""


def test_contacts_remade_with_their_state_move_the_bed_as_the_loaded_ones(one_go):
    """scene.remake_contacts: every contact of a free sphere remade with its state (its shear force
    the same), and 30 steps later the same velocities to round-off; remade without it (cleared), not."""
    done = subprocess.run([PYTHON, "-c", REMADE_PROBE, str(one_go / "bed.yade.gz")], cwd=REPO, capture_output=True,
                          text=True, timeout=300, env=dict(os.environ, OMP_NUM_THREADS="1"))
    n, kept, dropped, same, cleared = done.stdout.split()[-5:]
    assert int(kept) >= 0.95 * int(n) and int(dropped) == 0      # only fixed lid spheres that touch are left out
    assert float(same) < 1e-9 and float(cleared) > 1e-4, (same, cleared)


def test_the_column_tops_give_the_recorded_surfaces(one_go):
    tops = results.read_csv(str(one_go / "surface.csv"))["top_m"]
    surface = results.read_json(str(one_go / "bed.json"))["surface_m"]
    assert tops.max() == surface["max"] and np.isclose(tops.mean(), surface["mean_top"], rtol=1e-14, atol=0)


def test_damped_settling_ends_undamped_across_checkpoint_reloads(tmp_path):
    """The damping is switched off in the scene that runs, not in one a checkpoint replaced."""
    out = tmp_path / "damped"
    done = build(out, "--damping", "0.3", "--checkpoint-t-plus", "0.5")
    assert done.returncode == 0, done.stderr[-2000:]
    bed = results.read_json(str(out / "bed.json"))
    assert bed["damped_until_t_plus"] is not None and bed["damped_until_t_plus"] < bed["settle"]["t_plus"]
    probe = ("import sys; from yade_scripts import scene; from yade import O; "
             f"O.load({str(out / 'bed.yade.gz')!r}); "
             "print([e.damping for e in O.engines if e.label == 'newton'][0])")
    damping = subprocess.run([PYTHON, "-c", probe], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert float(damping.stdout.strip().splitlines()[-1]) == 0.0, damping.stderr[-2000:]


def test_a_derived_bed_is_its_base_with_other_contacts(one_go, tmp_path):
    """--from builds the missing base first (the same bed as one built alone), then stiffens it
    in place: 8 times the modulus on a step sqrt(8) shorter; under the same weights Hertz
    overlaps shrink as E^(-2/3); the same grains keep their surface to a fraction of a grain."""
    base, out = tmp_path / "base", tmp_path / "E8_mu0.3"
    done = build(out, "--checkpoint-t-plus", "2", "--young-factor", "8", "--friction", "0.3", "--from", str(base))
    assert done.returncode == 0, done.stderr[-2000:]
    assert record(base) == record(one_go)
    old, new = results.read_json(str(base / "bed.json")), results.read_json(str(out / "bed.json"))
    assert (new["young_factor"], new["friction"], new["restitution"]) == (8.0, 0.3, 0.65)
    assert new["dt_plus"] == pytest.approx(old["dt_plus"] / 8 ** 0.5, rel=1e-12)
    assert new["young_pa"] == pytest.approx(8 * old["young_pa"], rel=1e-12)
    assert new["derived_from"]["folder"] == str(base) and new["status"] == "settled"
    assert new["max_relative_overlap"] / old["max_relative_overlap"] == pytest.approx(8 ** (-2 / 3), rel=0.25)
    # re-settled, not rebuilt: lower friction lets the bed compact (the quick bed's mean top fell 0.17 d at
    # mu = 0.3, docs/studies/contacts.md), but by a fraction of a grain (seed 3's smoke bed: within 0.06 d)
    assert abs(new["surface_m"]["max"] - old["surface_m"]["max"]) < 0.25 * new["case"]["d"]
    probe = ("import sys, math; from yade_scripts import scene; from yade import O; "
             f"O.load({str(out / 'bed.yade.gz')!r}); g = [m for m in O.materials if m.label == 'grain'][0]; "
             "print(math.tan(g.frictionAngle), g.young, O.dt)")
    shown = subprocess.run([PYTHON, "-c", probe], cwd=REPO, capture_output=True, text=True, timeout=120)
    mu, young, dt = map(float, shown.stdout.strip().splitlines()[-1].split())
    assert mu == pytest.approx(0.3, rel=1e-12) and young == pytest.approx(new["young_pa"], rel=1e-12)
    assert dt == pytest.approx(new["dt_s"], rel=1e-12)


def test_a_derived_bed_needs_other_contacts_and_its_own_base(one_go, tmp_path):
    same = build(tmp_path / "x", "--from", str(one_go))
    assert same.returncode == 2 and same.stderr.strip().splitlines()[-1].startswith("error: from: a bed derived")
    other = subprocess.run([PYTHON, "yade_scripts/build_bed.py", "--preset", "smoke", "--case", "5", "--seed", "4",
                            "--out", str(tmp_path / "y"), "--friction", "0.3", "--from", str(one_go)],
                           cwd=REPO, capture_output=True, text=True, timeout=600)
    assert other.returncode != 0 and "from: " in other.stderr and "not of (preset, case, u*, seed" in other.stderr
    assert not (tmp_path / "y" / "bed.json").exists()


def quick_start(out, preset, *extra):
    """The first 0.5 t+ of a quick-cell bed of ``preset``: its record, stopped "not settled"."""
    done = subprocess.run([PYTHON, "yade_scripts/build_bed.py", "--preset", preset, "--case", "5", "--seed", "1",
                           "--max-t-plus", "0.5", "--out", str(out), *extra], cwd=REPO, capture_output=True,
                          text=True, timeout=600, env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert done.returncode != 0 and "not settled" in done.stderr
    return results.read_json(os.path.join(out, "bed.json"))


def test_a_preset_chooses_its_pre_settling_and_bad_input_is_refused(tmp_path):
    bed = quick_start(tmp_path / "soft", "quickremade")
    assert bed["status"] == "not settled" and bed["presettle"] == 10 and bed["soft_until_t_plus"] is None
    assert bed["settle"]["steps"] == round(0.5 / bed["dt_plus"] / 10)       # a 10 times longer step
    assert bed["settle_step"] == 3.0 and bed["remake_contacts"] is True and bed["keep_fluid_forces"] is False
    assert quick_start(tmp_path / "kept", "quickremade", "--no-remake-contacts")["remake_contacts"] is False
    for extra, message in ((["--preset", "huge"], "error: preset: 'huge' not allowed (smoke, quick"),
                           (["--presettle", "0"], "error: presettle: 0 not allowed (1 to 20)"),
                           (["--settle-step", "5"], "error: settle-step: 5.0 not allowed (1 to 4)")):
        bad = build(tmp_path / "bad", *extra)
        assert bad.returncode == 2 and bad.stderr.strip().splitlines()[-1].startswith(message), bad.stderr[-500:]
    assert not (tmp_path / "bad").exists()


def test_a_longer_settling_step_is_recorded_and_the_saved_bed_steps_as_the_runs_do(one_go, tmp_path):
    out = tmp_path / "step2"
    done = build(out, "--settle-step", "2")
    assert done.returncode == 0, done.stderr[-2000:]
    bed, base = record(out), record(one_go)
    assert bed["settle_step"] == 2.0 and base["settle_step"] == 1.0
    assert bed["settle"]["steps"] == pytest.approx(bed["settle"]["t_plus"] / bed["dt_plus"] / 2, abs=2)
    dt = subprocess.run([PYTHON, "-c", "import sys; from yade_scripts import scene; from yade import O; "
                         "O.load(sys.argv[1]); print(repr(O.dt))", str(out / "bed.yade.gz")], cwd=REPO,
                        capture_output=True, text=True, timeout=120, env=dict(os.environ, PYTHONPATH=str(REPO)))
    assert float(dt.stdout.strip().splitlines()[-1]) == bed["dt_s"]
