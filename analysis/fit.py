"""Power-law fit v = C P^n in log-log space, with 95 % confidence intervals (paper Fig. 4)."""
from dataclasses import dataclass

import numpy as np
from scipy import stats


@dataclass(frozen=True)
class PowerLaw:
    n: float
    n_interval: tuple
    c: float
    c_interval: tuple
    points: int

    def __call__(self, p):
        return self.c * np.asarray(p, dtype=float) ** self.n


def power_law(p, v, below=np.inf, level=0.95):
    """Least squares of ln v on ln P over points with P < below and v > 0."""
    p, v = np.asarray(p, dtype=float), np.asarray(v, dtype=float)
    keep = (p < below) & (v > 0)
    x, y = np.log(p[keep]), np.log(v[keep])
    if x.size < 3:
        raise ValueError(f"fit: {x.size} usable points (P < {below:g}, v > 0); need at least 3")
    res = stats.linregress(x, y)
    t = stats.t.ppf(0.5 + level / 2, x.size - 2)
    se_b = res.intercept_stderr
    return PowerLaw(res.slope, (res.slope - t * res.stderr, res.slope + t * res.stderr), float(np.exp(res.intercept)),
                    (float(np.exp(res.intercept - t * se_b)), float(np.exp(res.intercept + t * se_b))), int(x.size))
