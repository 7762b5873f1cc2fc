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
from scipy.special import ndtr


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
JOINT_FIT_PIXELS = 4000  # at most, for a clipped edge's smooth height (see clipped_edge_offsets)


def blurred_step(u: np.ndarray, sigma: float) -> tuple[np.ndarray, np.ndarray]:
    """A unit step blurred by a Gaussian of sigma, at distances u from it: (response, its
    derivative in u)."""
    z = u / sigma
    return ndtr(z), np.exp(-0.5 * z * z) / (np.sqrt(2.0 * np.pi) * sigma)


def _fit_clipped_step(across: np.ndarray, values: np.ndarray, dark: np.ndarray, sigma: float, polarity: float,
                     edge_basis: np.ndarray, amp_basis: np.ndarray, iterations: int = 12
                     ) -> tuple[np.ndarray, np.ndarray]:
    """A blurred step whose bright side clips, fitted on scattered pixels.

    Each pixel k lies at `across` (its coordinate across the expected edge) and reads
        I_k = dark_k + A_k * Phi(polarity * (across_k - edge_k) / sigma),
        edge_k = edge_basis[k] @ c,   log A_k = amp_basis[k] @ a,
    c starting at zero. Only samples below SATURATION_DN count. Fitted on pixel centres, not on
    samples interpolated between them: between two pixels a straight line lies above the convex
    foot of the rise, which moves a fitted step by up to half a pixel into the dark side. One
    pixel's foot does not pin both a step's height and its place, so the height is shared by many
    pixels through `amp_basis` (smooth along the edge). Levenberg-Marquardt with Huber weights (a
    speck, a glint). Returns (c, a).
    """
    usable = np.isfinite(values) & np.isfinite(dark) & (values < SATURATION_DN)
    across, values, dark = across[usable], values[usable], dark[usable]
    edge_basis, amp_basis = edge_basis[usable], amp_basis[usable]
    n_edge = edge_basis.shape[1]
    start = np.log(max(2.0 * (SATURATION_DN - float(np.median(dark))), 1.0))
    a = np.linalg.lstsq(amp_basis, np.full(len(values), start), rcond=None)[0]
    c = np.zeros(n_edge)

    def model(c_, a_):
        log_A = amp_basis @ a_
        response, slope = blurred_step(polarity * (across - edge_basis @ c_), sigma)
        return log_A, slope, np.exp(log_A) * response

    log_A, slope, step = model(c, a)
    r = values - dark - step
    damping = 1e-3
    ridge = 1e-9 * (1.0 + float(np.max(np.abs(values), initial=0.0))) ** 2
    for _ in range(iterations):
        scale = 1.4826 * np.median(np.abs(r)) + 0.5
        w = np.minimum(1.0, 2.0 * scale / np.maximum(np.abs(r), 1e-9))  # Huber at 2 scales
        j_edge = (-np.exp(log_A) * slope * polarity)[:, None] * edge_basis
        J = np.hstack([j_edge, step[:, None] * amp_basis])
        JW = J * w[:, None]
        normal = JW.T @ J
        grad = JW.T @ r
        cost = float(np.sum(w * r * r))
        for _ in range(8):
            # the ridge keeps a parameter that no usable pixel informs at its start
            delta = np.linalg.solve(normal + np.diag(damping * np.diag(normal) + ridge), grad)
            c_try, a_try = c + delta[:n_edge], a + delta[n_edge:]
            log_try, slope_try, step_try = model(c_try, a_try)
            r_try = values - dark - step_try
            cost_try = float(np.sum(w * r_try * r_try))
            if cost_try <= cost:
                c, a, log_A, slope, step, r = c_try, a_try, log_try, slope_try, step_try, r_try
                damping = max(damping * 0.3, 1e-7)
                break
            damping *= 10.0
        else:
            break  # no step lowers the cost: converged
        if cost - cost_try <= 1e-6 * cost:
            break
    return c, a


def pixels_near_curve(grey: np.ndarray, curve_u: np.ndarray, curve_v: np.ndarray, curve_t: np.ndarray,
                      reach_px: float, by_rows: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pixels within reach_px of an image curve that crosses each column once (each row,
    `by_rows`), given as points (curve_u, curve_v) with a parameter curve_t along it: each pixel's
    grey level, its signed distance from the curve (px; positive towards larger v, or larger u
    `by_rows`) and the curve's parameter at its column (row). Pixels, not samples between them:
    see _fit_clipped_step."""
    along, across = (curve_v, curve_u) if by_rows else (curve_u, curve_v)
    order = np.argsort(along)
    along, across, t = along[order], across[order], curve_t[order]
    lines = np.arange(int(np.ceil(along[0])), int(np.floor(along[-1])) + 1)
    edge = np.interp(lines, along, across)
    slope = np.interp(lines, along, np.gradient(across, along))
    offsets = np.arange(-int(reach_px) - 1, int(reach_px) + 2)
    cross = np.floor(edge)[:, None] + offsets[None, :]
    distance = (cross - edge[:, None]) / np.sqrt(1.0 + slope[:, None] ** 2)
    line = np.broadcast_to(lines[:, None], cross.shape)
    u, v = (cross, line) if by_rows else (line, cross)
    h, w = grey.shape
    ok = (np.abs(distance) <= reach_px) & (u >= 0) & (u < w) & (v >= 0) & (v < h)
    values = grey[v[ok].astype(np.intp), u[ok].astype(np.intp)].astype(np.float64)
    return values, distance[ok], np.broadcast_to(np.interp(lines, along, t)[:, None], cross.shape)[ok]


def _clipped_bin_offsets(across: np.ndarray, values: np.ndarray, dark: np.ndarray, log_amp: np.ndarray, sigma: float,
                        polarity: float, bins: np.ndarray, n_bins: int, iterations: int = 10) -> np.ndarray:
    """Per bin, the place of a clipped step whose height is known (log_amp per pixel): the model of
    _fit_clipped_step with one edge per bin, each its own one-parameter Gauss-Newton. NaN where a
    bin has fewer than two usable pixels."""
    usable = np.isfinite(values) & np.isfinite(dark) & np.isfinite(log_amp) & (values < SATURATION_DN)
    across, values, dark, amp, bins = across[usable], values[usable], dark[usable], np.exp(log_amp[usable]), bins[usable]
    offset = np.zeros(n_bins)
    for _ in range(iterations):
        response, slope = blurred_step(polarity * (across - offset[bins]), sigma)
        r = values - dark - amp * response
        j = -amp * slope * polarity
        jj = np.bincount(bins, j * j, n_bins)
        step = np.divide(np.bincount(bins, j * r, n_bins), jj, out=np.zeros(n_bins), where=jj > 0)
        offset += np.clip(step, -sigma, sigma)
        if np.max(np.abs(step), initial=0.0) < 1e-4:
            break
    counts = np.bincount(bins, minlength=n_bins)
    return np.where(counts >= 2, offset, np.nan)


def clipped_edge_offsets(across: np.ndarray, values: np.ndarray, dark: np.ndarray, bins: np.ndarray, n_bins: int,
                         sigma: float, polarity: float, shape_basis: np.ndarray, amp_basis: np.ndarray) -> np.ndarray:
    """Where an edge whose bright side clips lies, per bin along it, from its pixels.

    across: each pixel's coordinate across the expected edge (px, rising towards the bright side
    for polarity +1); bins: the bin along the edge each pixel falls in; dark: the dark side's
    level at each pixel. The step's height is fitted smoothly along the edge (amp_basis, for log
    height) together with a smooth correction to the edge (shape_basis), on all bins' pixels at
    once; then each bin's edge with that height (see _fit_clipped_step). Only the rise's foot is
    used: beyond a bin's first clipped pixel lies whatever the bright side holds (a band's top,
    the flange's inner edge), whose own fall would pass for a lower step. Returns offsets (px)
    from the expected edge, NaN where a bin has too little to go on.
    """
    toward_bright = polarity * across
    clipped = values >= SATURATION_DN
    first_clipped = np.full(n_bins, np.inf)
    np.minimum.at(first_clipped, bins[clipped], toward_bright[clipped])
    foot = toward_bright <= first_clipped[bins] + 1e-9
    across, values, dark, bins = across[foot], values[foot], dark[foot], bins[foot]
    shape_basis, amp_basis = shape_basis[foot], amp_basis[foot]
    # the smooth height needs a few thousand pixels, not every one of a rim's tens of thousands
    joint = slice(None, None, max(1, -(-len(values) // JOINT_FIT_PIXELS)))
    _, a = _fit_clipped_step(across[joint], values[joint], dark[joint], sigma, polarity, shape_basis[joint],
                            amp_basis[joint])
    return _clipped_bin_offsets(across, values, dark, amp_basis @ a, sigma, polarity, bins, n_bins)
