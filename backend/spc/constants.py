"""Control-chart constants for subgroups of n normal values: d2 = E[R]/sigma, d3 = SD[R]/sigma, c4 = E[s]/sigma.

d2 and d3 are the mean and standard deviation of the range of n standard normals, integrated
numerically (Gauss-Legendre over the range, trapezoid over the location, which converges
spectrally for Gaussian integrands; d3(2) agrees with sqrt(2 - 4/pi) to 1e-12). c4 is closed form.
"""

from __future__ import annotations

from functools import cache

import numpy as np
from numpy.polynomial.legendre import leggauss
from scipy import special

_X = np.linspace(-10.0, 10.0, 801)
_DX = _X[1] - _X[0]
_PDF = np.exp(-0.5 * _X**2) / np.sqrt(2 * np.pi)
_CDF = special.ndtr(_X)
_W_NODES, _W_WEIGHTS = leggauss(96)
_W_MAX = 16.0  # P(range of 50 normals > 16 sigma) is far below double precision


@cache
def _range_moments(n: int) -> tuple[float, float]:
    if n < 2:
        raise ValueError(f"a range needs at least 2 values, got subgroup size {n}")
    w = 0.5 * _W_MAX * (_W_NODES + 1.0)
    weights = 0.5 * _W_MAX * _W_WEIGHTS
    # P(R <= w) = n * integral of pdf(x) * (cdf(x + w) - cdf(x))^(n-1) dx
    cdf_r = n * _DX * (_PDF * (special.ndtr(_X[None, :] + w[:, None]) - _CDF) ** (n - 1)).sum(axis=1)
    survival = 1.0 - cdf_r
    mean = float((weights * survival).sum())
    second = float((weights * 2.0 * w * survival).sum())
    return mean, float(np.sqrt(second - mean * mean))


def d2(n: int) -> float:
    """E[R]/sigma to three decimals: the published tables (ASTM, Montgomery, R's qcc) round it so, and
    reference figures computed with them (Rbar/d2) agree only with the rounded value."""
    return round(_range_moments(n)[0], 3)


def d3(n: int) -> float:
    """SD[R]/sigma (unrounded; the tables carry it to 7 digits)."""
    return _range_moments(n)[1]


def c4(n) -> np.ndarray | float:
    """E[s]/sigma for s with n - 1 degrees of freedom."""
    n = np.asarray(n, dtype=float)
    out = np.sqrt(2.0 / (n - 1.0)) * np.exp(special.gammaln(n / 2.0) - special.gammaln((n - 1.0) / 2.0))
    return float(out) if out.ndim == 0 else out


def d2_array(sizes: np.ndarray) -> np.ndarray:
    return np.array([d2(int(n)) for n in sizes])


def d3_array(sizes: np.ndarray) -> np.ndarray:
    return np.array([d3(int(n)) for n in sizes])
