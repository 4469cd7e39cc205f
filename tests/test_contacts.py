"""engines/contacts.py: the modulus the collision step implies, and a bed's contact variants."""
import math

import pytest

from engines import contacts, units
from engines.contacts import Contacts
from store import params
from studies import pipeline
from store.paths import bed_folder


def test_the_step_is_the_same_fraction_of_the_p_wave_step_at_any_stiffness():
    case = units.case(5)
    for factor in (1, 10, 1000):
        c = Contacts(young_factor=factor)
        dt = c.dt_plus() * case.time
        young = contacts.young_for_step(case.rho_grain, case.d, dt)
        assert dt == pytest.approx(contacts.PWAVE_FRACTION * 0.5 * case.d * math.sqrt(case.rho_grain / young), rel=1e-12)
        assert young == pytest.approx(factor * contacts.young_for_step(case.rho_grain, case.d, contacts.DT_PLUS * case.time),
                                      rel=1e-12)


def test_the_papers_collision_time_gives_the_modulus_back():
    """Dtc = d (rho^2 / (E^2 U))^(1/5), inverted: E falls as Dtc^-5/2 and U^-1/2."""
    d, rho, u = 2e-4, 2650.0, 0.0105
    young = contacts.young_for_collision_time(d, rho, 1e-6, u)
    assert d * (rho ** 2 / (young ** 2 * u)) ** 0.2 == pytest.approx(1e-6, rel=1e-12)
    assert contacts.young_for_collision_time(d, rho, 1e-5, u) == pytest.approx(young * 10 ** -2.5, rel=1e-12)
    assert contacts.young_for_collision_time(d, rho, 1e-6, 4 * u) == pytest.approx(young / 2, rel=1e-12)


def test_variants_have_beds_of_their_own_derived_from_the_default_one():
    assert Contacts().label() == "" and Contacts(10, 0.3, 0.65).label() == "_E10_mu0.3"
    assert Contacts(restitution=0.9).label() == "_e0.9"
    row = dict(preset="contacts", case=5, seed=1, young_factor=100, restitution=0.65)
    bed = pipeline.bed_of(row)
    assert bed[4] == Contacts(100.0) and pipeline.base_of(bed) == pipeline.bed_of(dict(row, young_factor=1))
    assert bed_folder("r", *bed).endswith("contacts/beds/case5_E100_seed1")
    command = pipeline.bed_command(bed, "r")
    assert command[command.index("--from") + 1] == bed_folder("r", *pipeline.base_of(bed))
    assert command[command.index("--young-factor") + 1] == "100.0"
    assert "--from" not in pipeline.bed_command(pipeline.base_of(bed), "r")


def test_the_refresh_limit_is_a_time():
    case = units.case(5)
    assert params.max_iter_period(case, Contacts(100)) in range(10 * params.max_iter_period(case),
                                                                 10 * params.max_iter_period(case) + 10)


def test_a_cluster_plan_has_a_run_array_per_contact_bed(tmp_path):
    """Each variant bed's runs are an array of their own, held until that bed's task ends well."""
    from studies import contacts, slurm, study
    folder, files, jobs = slurm.plan(slurm.options(study("contacts"), ["--results", str(tmp_path)]))
    arrays = [j for j in jobs if j[0].startswith("runs-")]
    variants = len(contacts.VARIANTS)
    assert len(arrays) == len({j[0] for j in arrays}) == variants
    beds = files["beds.txt"].splitlines()
    assert len(beds) == variants and sum("--from" in b for b in beds) == variants - 1
    assert all(after == [("beds", k)] for k, (_, _, _, after) in enumerate(
        sorted(arrays, key=lambda j: j[3][0][1])))


def test_contacts_of_a_row_a_run_or_a_bed_record():
    """A field the mapping lacks takes the default: a table row without the columns, an older bed record."""
    assert Contacts.of({}) == Contacts() and Contacts.of(dict(friction=0.5, restitution=0.65)) == Contacts()
    assert Contacts.of(dict(young_factor=10, friction=0.3, restitution=0.9, case=5)) == Contacts(10.0, 0.3, 0.9)
    assert Contacts.of(dict(restitution=1, law="linear", twist=0)) == Contacts(restitution=1.0, law="linear")


def test_a_twisting_bed_is_derived_with_its_law():
    row = dict(preset="contacts", case=5, seed=1, restitution=1, law="linear", twist=0.01)
    bed = pipeline.bed_of(row)
    assert bed_folder("r", *bed).endswith("contacts/beds/case5_linear_tw0.01_seed1")
    command = pipeline.bed_command(bed, "r")
    assert command[command.index("--law") + 1] == "linear" and command[command.index("--twist") + 1] == "0.01"
    with pytest.raises(ValueError, match="^restitution: 0.65 not allowed with law 'linear'"):
        params.check(dict(row, restitution=0.65))
