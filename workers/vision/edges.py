"""Sub-pixel step edges along sampled 1-D profiles.

Profiles are sampled in world coordinates (on the wheel plane or on the lip plane) and mapped
through the lens into the image, so an edge found at profile position s is directly a world
point: no back-projection of pixel edges is needed afterwards.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from scipy.ndimage import gaussian_filter1d


def sample_bilinear(image: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Bilinear samples of a 2-D image at pixel coordinates (u, v); NaN outside.

    Written out in float64 instead of cv2.remap, whose fixed-point weights quantise
    positions to 1/32 px.
    """
    h, w = image.shape
    inside = (u >= 0) & (v >= 0) & (u <= w - 1) & (v <= h - 1)
    u = np.clip(u, 0, w - 1.000001)
    v = np.clip(v, 0, h - 1.000001)
    u0 = u.astype(np.intp)
    v0 = v.astype(np.intp)
    fu = u - u0
    fv = v - v0
    flat = image.ravel()
    i00 = v0 * w + u0
    top = flat[i00] + fu * (flat[i00 + 1] - flat[i00].astype(np.float64))
    bottom = flat[i00 + w] + fu * (flat[i00 + w + 1] - flat[i00 + w].astype(np.float64))
    values = top + fv * (bottom - top)
    return np.where(inside, values, np.nan)


def sample_coarse(image: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """As sample_bilinear, through cv2.remap: five times faster, positions quantised to 1/32 px,
    for searches that a precise pass follows."""
    h, w = image.shape
    inside = (u >= 0) & (v >= 0) & (u <= w - 1) & (v <= h - 1)
    values = cv2.remap(image, u.astype(np.float32), v.astype(np.float32), cv2.INTER_LINEAR,
                       borderMode=cv2.BORDER_REPLICATE)
    return np.where(inside, values.astype(np.float64), np.nan)


@dataclass
class ProfileEdges:
    """The chosen edge on each profile: position (profile units), strength (peak slope); NaN = none."""

    position: np.ndarray
    strength: np.ndarray


def derivative(profiles: np.ndarray, step: float, sigma: float) -> np.ndarray:
    """Gaussian-smoothed derivative along the last axis, in intensity per profile unit."""
    return gaussian_filter1d(profiles, sigma / step, axis=-1, order=1, mode="nearest") / step


def peak_subsample(values: np.ndarray, index: np.ndarray) -> np.ndarray:
    """Sub-sample peak offset from a 3-point parabola through values[..., index-1 : index+2]."""
    n = values.shape[-1]
    i = np.clip(index, 1, n - 2)
    rows = np.arange(values.shape[0])
    a = values[rows, i - 1]
    b = values[rows, i]
    c = values[rows, i + 1]
    denom = a - 2 * b + c
    offset = np.divide(0.5 * (a - c), denom, out=np.zeros_like(denom, dtype=np.float64), where=np.abs(denom) > 1e-12)
    return i + np.clip(offset, -1.0, 1.0)


def strongest_edges(
    profiles: np.ndarray, step: float, sigma: float, polarity: float, valid: np.ndarray | None = None
) -> ProfileEdges:
    """Per profile (rows), the strongest edge of the given polarity (+1: rising along s).

    Position is at the derivative maximum (not the 50 % crossing), which stays put when the
    bright side clips: a symmetric blur keeps its steepest point on the edge.
    """
    d = polarity * derivative(profiles, step, sigma)
    usable = np.isfinite(d) if valid is None else np.isfinite(d) & valid
    d = np.where(usable, d, 0.0)  # never a peak: only a positive slope counts
    idx = np.argmax(d, axis=-1)
    peak = d[np.arange(d.shape[0]), idx]
    position = peak_subsample(d, idx) * step
    ok = peak > 0
    return ProfileEdges(
        position=np.where(ok, position, np.nan),
        strength=np.where(ok, peak, np.nan),
    )


SATURATION_DN = 250.0  # a sample at or above this may be clipped by the sensor


def _fit_clipped_rows(s, profiles, s0, polarity, dark, sigma, usable, iterations=8):
    """Gauss-Newton for I = dark + A * Phi(p (s - s0) / sigma) per row, on usable samples only."""
    from scipy.special import ndtr

    A = np.maximum(2.0 * (np.nanmax(np.where(usable, profiles, np.nan), axis=1) - dark), 1.0)
    s0 = s0.copy()
    sq2pi = np.sqrt(2.0 * np.pi)
    for _ in range(iterations):
        u = polarity * (s[None, :] - s0[:, None]) / sigma
        Phi = ndtr(u)
        phi = np.exp(-0.5 * u * u) / sq2pi
        r = np.where(usable, profiles - dark[:, None] - A[:, None] * Phi, 0.0)
        jA = np.where(usable, Phi, 0.0)
        js = np.where(usable, -A[:, None] * phi * polarity / sigma, 0.0)
        a11, a12, a22 = (jA * jA).sum(1), (jA * js).sum(1), (js * js).sum(1)
        b1, b2 = (jA * r).sum(1), (js * r).sum(1)
        det = a11 * a22 - a12 * a12
        ok = det > 1e-9
        dA = np.where(ok, (a22 * b1 - a12 * b2) / np.where(ok, det, 1.0), 0.0)
        ds = np.where(ok, (a11 * b2 - a12 * b1) / np.where(ok, det, 1.0), 0.0)
        A = np.clip(A + dA, 1.0, 20.0 * 255.0)
        s0 = s0 + np.clip(ds, -sigma, sigma)
    u = polarity * (s[None, :] - s0[:, None]) / sigma
    resid = np.where(usable, profiles - dark[:, None] - A[:, None] * ndtr(u), 0.0)
    return s0, (resid**2).sum(1)


def refine_clipped_edges(s: np.ndarray, profiles: np.ndarray, positions: np.ndarray, polarity: float,
                         dark: np.ndarray, sigma_candidates: np.ndarray) -> tuple[np.ndarray, float]:
    """Edge positions on rows whose bright side is clipped, from a blurred-step model.

    A clipped step's steepest point slides towards the dark side, so the derivative peak is
    biased there; the unclipped samples of the rise still pin the step once the blur is known.
    The blur is shared by all rows and chosen by least total residual. Returns (positions, sigma).
    """
    usable = np.isfinite(profiles) & (profiles < SATURATION_DN)
    # one window for every candidate blur, so their residuals compare
    window = np.abs(s[None, :] - positions[:, None]) <= 3.5 * float(np.max(sigma_candidates)) + 0.5
    best = None
    for sigma in sigma_candidates:
        fit_s0, cost = _fit_clipped_rows(s, np.where(np.isfinite(profiles), profiles, 0.0), positions, polarity,
                                         dark, sigma, usable & window)
        total = float(np.median(cost))
        if best is None or total < best[0]:
            best = (total, fit_s0, float(sigma))
    return best[1], best[2]
