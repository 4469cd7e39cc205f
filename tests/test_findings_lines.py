"""The findings' generated lines over a readings table: the most claims one reading reproduces, each
model's cross-case scatter, and how far the base reading's moves from one set of beds to the next."""
import pytest

from analysis import claims
from studies import findings
from store import stored
from tests import synthetic

VT, SLIP = claims.Ordinate(), claims.Ordinate(per_slip=True)
N = len(claims.CLAIMS)
K = claims.CLAIMS.index("cross-case scatter at P+ = 3.6")


def row(name, ordinate, agreeing, scatter=claims.Claim("not run", claims.UNDECIDED)):
    """A reading's row agreeing with ``agreeing`` claims besides its cross-case one, which is ``scatter``."""
    others = [k for k in range(N) if k != K]
    cs = [scatter if k == K else claims.Claim("x", claims.AGREES if others.index(k) < agreeing else claims.DIFFERS)
          for k in range(N)]
    return name, ordinate, cs


def test_the_most_line_names_every_reading_at_the_top_score_and_whether_one_reproduces_all():
    table = [row("base", VT, 3), row("base", SLIP, 5), row("grid1", VT, 5)]
    assert findings.most_line(table) == (f"The most claims one reading reproduces at once: 5 of {N} (base + v/u0, "
                                         "grid1); every reading leaves at least one claim unreproduced.")
    assert findings.most_line([row("base", VT, N - 1, claims.Claim("x", claims.AGREES))]).endswith("those readings reproduce them all.")


def test_the_scatter_line_lists_each_models_own_ordinate_where_its_cases_ran():
    measured = claims.Claim("0.301 decades over 6 cases (the data span 3.4)", claims.DIFFERS, 0.3006, "6 cases")
    table = [row("eps2", VT, 0, measured), row("eps2", SLIP, 0, measured), row("cells4", VT, 0)]
    line = findings.scatter_line(table)
    assert line.endswith(": eps2 0.301 over 6 cases (differs).")


def test_the_bed_scatter_line_measures_how_far_the_scatter_moves_between_sets_of_beds(tmp_path):
    """Three sets of six base-reading beds whose cases lie 0.20, 0.26 and 0.23 decades apart: the scatter moves by
    0.06, so a model 0.29 decades apart on the beds of seed 1 (0.01 from the edge) is named, and one 0.576 apart is
    not."""
    def six(name, seed, apart, **params):
        return [stored.load_run(synthetic.write_run(str(tmp_path), "study", c, 3.6, 10 ** (apart * (c - 1) / 5),
                                                    bed_seed=seed, name=f"{name}_case{c}_seed{seed}", params=params))[0]
                for c in range(1, 7)]
    base = [r for seed, apart in ((1, 0.20), (2, 0.26), (3, 0.23)) for r in six("base", seed, apart)]
    assert claims.scatter_by_bed(base, VT) == pytest.approx({1: 0.20, 2: 0.26, 3: 0.23}, abs=1e-6)
    cross = base + six("nobuoyancy", 1, 0.29, buoyancy=0) + six("eps2", 1, 0.576, drag_law="difelice_eps2")
    line = findings.bed_scatter_line(cross)
    assert "base seed 1 0.200, seed 2 0.260, seed 3 0.230 decades" in line
    assert "moves by 0.060 decades" in line and line.endswith(": nobuoyancy (declared on the beds of seeds 2 and 3 too).")
    assert findings.bed_scatter_line(six("base", 1, 0.2)) == ""           # fewer than two sets of beds


def test_a_models_scatter_is_placed_against_the_edge_set_of_beds_by_set():
    assert findings.side({1: 0.31, 2: 0.36}) == "past the edge on every set"
    assert findings.side({1: 0.29, 2: 0.2}) == "inside it on every set"
    assert findings.side({1: 0.29, 2: 0.31, 3: 0.32}) == "past it on 2 of 3 sets"
