"""What the paper reports and the published fits the package compares with, with sources.

Every number here is quoted, not computed from our runs; the figure or section of the
paper is given per claim (the paper's text is in ../shared/seed/).
"""
import numpy as np

PAPER = "Yergey et al. (2010), Sedimentology 57, 418-428"

# Fig. 3 (Case 5): the top-layer velocity falls from its initial value for P+ <= 1.4 and
# rises for P+ >= 3.6, so the switch lies in (1.4, 3.6).
THRESHOLD_P_PLUS = (1.4, 3.6)
# Fig. 4: v_t+ = C P+^3 for P+ < 10, nearly five decades of v_t+ per case.
EXPONENT = 3.0
FIT_BELOW_P_PLUS = 10.0
DECADES = 5.0
# Computational results: at P+ = 3.6 (Gyr & Schmid 1997's observed slip u0+ ~ 3.6 at
# d+ ~ 2.2) v_t+ ~ 0.25, against u+ ~ 13 at the top of the viscous sublayer (White 2006).
GYR_SCHMID_P_PLUS = 3.6
VT_AT_GYR_SCHMID = 0.25
C_IMPLIED = VT_AT_GYR_SCHMID / GYR_SCHMID_P_PLUS ** 3      # ~5e-3
# Fig. 5 (P+ = 3.6): ln v linear in the upper ~20 % of the bed, then an abrupt slope change.
SLOPE_CHANGE_FRACTION = 0.20
# Fig. 6 (Case 5, P+ = 3.6): particle velocity nearly vanishes below y+ + H+ = 28.
VANISH_HEIGHT_PLUS = 28.0
# Problem set-up: results change little when numerical parameters change "by a factor of two".
INSENSITIVITY_FACTOR = 2.0
# Problem set-up: the domain is 400 x 100 wall units (streamwise x spanwise).
PAPER_AREA_PLUS = 400.0 * 100.0


def paper_area(d_plus):
    """The paper's domain in d^2 for grains of size d+: 40 000 / d+^2 (8 264 d^2 for Case 5)."""
    return PAPER_AREA_PLUS / d_plus ** 2


def d_star(d, s=2.65, nu=1e-6, g=9.81):
    """Dimensionless grain size D* = d ((s - 1) g / nu^2)^(1/3)."""
    return np.asarray(d, dtype=float) * ((s - 1) * g / nu ** 2) ** (1 / 3)


def soulsby_whitehouse(d, s=2.65, nu=1e-6, g=9.81):
    """Critical Shields number, Soulsby & Whitehouse (1997; Soulsby 1997, Eq. 77):
    0.30/(1 + 1.2 D*) + 0.055 (1 - exp(-0.020 D*))."""
    ds = d_star(d, s, nu, g)
    return 0.30 / (1 + 1.2 * ds) + 0.055 * (1 - np.exp(-0.020 * ds))


def guo(r_star):
    """Critical Shields number, Guo (2002) as quoted by Cao et al. (2006); R* = u* d/nu.

    ln theta_c = -ln R* + 0.5003 ln(1 + (0.1359 R*)^2.5795) - 1.7148."""
    return np.exp(-np.log(r_star) + 0.5003 * np.log(1 + (0.1359 * r_star) ** 2.5795) - 1.7148)


# The measured erosion thresholds of grains in laminar flow (the package's flows are laminar): (source, flow,
# threshold definition, theta_c, its stated uncertainty). The turbulent-flow fits above stay, labelled as such.
LAMINAR_THRESHOLDS = (
    ("Ouriemi et al. (2007), Phys. Fluids 19, 061706", "laminar pipe flow",
     "onset of grain motion, reproducible, a constant over a large range of small particle Reynolds numbers",
     0.12, 0.03),
)


# The flux law's exponent in laminar erosion, q* ~ (theta - theta_c)^b with the half-grain offset (Lobkovsky,
# Orpe, Molloy, Kudrolli & Rothman 2008, J. Fluid Mech. 605, 47-58, abstract): b and its stated +-.
LOBKOVSKY_FLUX_EXPONENT = (1.75, 0.25)

# A pipe-flow threshold whose abstract does not say whether its flow was laminar: shown only with that caveat.
REGIME_NOT_STATED = (
    ("Rice et al. (2017), Int. J. Multiphase Flow 93, 1-16", "closed horizontal pipe slurry loop, regime not stated",
     "incipient particle motion, with hysteresis", 0.094, 0.043),
)


def laminar_verdict(low, high, anchors=LAMINAR_THRESHOLDS):
    """Where a computed threshold interval [low, high] lies against each threshold's band of ``anchors``:
    'overlaps' (they share a value; an open-ended interval overlaps too), 'below' or 'above'; one (source,
    verdict) per threshold."""
    out = []
    for source, _, _, theta, plus_minus in anchors:
        lo, hi = theta - plus_minus, theta + plus_minus
        out.append((source, "below" if high < lo else "above" if low > hi else "overlaps"))
    return out
