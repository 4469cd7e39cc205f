"""Table 1: the paper's columns, the values the runs used, and published Shields fits."""
import io

from analysis import reference
from engines import units

COLUMNS = ("case", "d_m", "paper_u_star", "paper_d_plus", "paper_theta_crit", "used_u_star", "used_d_plus",
           "shields_of_used_u_star", "theta_cr_soulsby_whitehouse", "theta_cr_guo", "runs", "bed_spheres")


def rows(runs, convention="u_star"):
    out = []
    for n, row in units.TABLE1.items():
        c = units.case(n, convention)
        mine = [r for r in runs if r.case == n]
        out.append((n, row.d, row.u_star, row.d_plus, row.theta_crit, c.u_star, round(c.d_plus, 3),
                    round(c.shields, 4), round(float(reference.soulsby_whitehouse(c.d)), 4),
                    round(float(reference.guo(c.d_plus)), 4), len(mine),
                    mine[0].meta["bed"]["n_spheres"] if mine else 0))
    return out


def markdown(table):
    head = "| " + " | ".join(COLUMNS) + " |\n|" + "---|" * len(COLUMNS) + "\n"
    return head + "".join("| " + " | ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in r) + " |\n"
                          for r in table)


def csv_text(table):
    out = io.StringIO()
    out.write(",".join(COLUMNS) + "\n")
    for r in table:
        out.write(",".join(repr(v) if isinstance(v, float) else str(v) for v in r) + "\n")
    return out.getvalue()
