"""Table 1 and wall units: the choices the table forces."""
import pytest

from engines import units


def test_wall_units_of_case5():
    c = units.case(5)
    assert c.length == pytest.approx(1e-6 / 0.011)
    assert c.time == pytest.approx(1e-6 / 0.011 ** 2)
    assert c.shear_rate == pytest.approx(1.0 / c.time)          # S+ = 1
    assert c.shear_rate == pytest.approx(121.0)                 # not 1.2e5
    assert c.d_plus == pytest.approx(2.2)


def test_table_is_inconsistent_and_conventions_say_how():
    # Case 1: the listed d and u* give d+ = 1.8, the listed d+ is 2.7
    assert units.case(1, "u_star").d_plus == pytest.approx(1.8)
    by_d_plus = units.case(1, "d_plus")
    assert by_d_plus.d_plus == pytest.approx(2.7) and by_d_plus.u_star == pytest.approx(0.018)
    # the listed u* is not the Shields critical value for quartz
    shields = [units.case(n).shields for n in range(1, 7)]
    assert shields == pytest.approx([0.059, 0.031, 0.035, 0.044, 0.037, 0.031], abs=1e-3)
    rec = units.case(2).record()
    assert rec["paper_theta_crit"] == 0.080 and rec["paper_d_plus"] == 1.3


@pytest.mark.parametrize("bad,field", [((7,), "case"), ((0,), "case"), ((5, "theta"), "convention")])
def test_bad_case_or_convention_is_refused_by_name(bad, field):
    with pytest.raises(ValueError, match=field):
        units.case(*bad)
