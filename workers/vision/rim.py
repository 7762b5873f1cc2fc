"""Sub-pixel rim edge and the 3-D rim circle: hub centre and depth of the wheel plane.

Radial profiles are sampled on the reference plane Y = 0 around the coarse hub, the rim/tyre
edge is located on each to sub-pixel accuracy, and a circle is fitted to those points on the
plane. The known rim diameter then fixes where along the camera rays the real wheel plane lies.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar
from scipy.special import ndtr

from workers.vision.edges import (
    SATURATION_DN, blurred_step, clipped_edge_offsets, derivative, pixels_near_curve, sample_bilinear,
    sample_coarse, strongest_edges,
)
from workers.vision.geometry import Camera
from workers.vision.hub import HubEstimate, plane_radius_range_mm
from workers.vision.result import Rejected

N_ANGLES = 1440  # about one profile per edge pixel on a 17-inch rim at 1.1 m
STEP_MM = 0.2
RIDGE_MIN_MM, RIDGE_MAX_MM = 0.5, 10.0  # a dark rim's lit flange ridge: its outer edge this far outside its inner one
RIDGE_AGREEMENT_MM = 1.0
RIDGE_MIN_SHARE = 0.5  # of the angles whose strongest falling edge agrees (chance: about 0.2)
LEVEL_SECTOR_DEG = 30.0  # the rim's top and bottom, where its edge runs within this of level
LEVEL_BIN_DEG = 6.0  # each bin has its own step height, all share the blur
CLIPPED_RIM_HARMONICS = 8  # of the clipped rim's step height around the circle (the light falls off smoothly)
LEVEL_BLUR_REACH_BLURS = 2.5  # pixels within this many blurs of the edge (and one more pixel)
LEVEL_MIN_BINS = 3  # unclipped bins needed to fit the level blur; fewer: fitted on the clipped rises' feet
LEVEL_FOOT_REACH_BLURS = 4.0  # of the mean profile's blur, which a clipped rise makes look narrower
LEVEL_FOOT_MIN_RISE = 0.2  # of the way from dark to clipped: below it the blur's tail, which no Gaussian describes
LEVEL_FOOT_ITERATIONS = 10  # of each bin's edge, for one blur tried (warm-started: 2-4 suffice)
LEVEL_MIN_DARK_PIXELS = 10  # a bin's dark level is the mean of at least these
# sectors of the circle (middle angle, half width, crossing image rows once rather than columns),
# Z up: all round in four quarters, and the level top and bottom
ROUND_SECTORS = tuple((k * 0.5 * np.pi, 0.25 * np.pi, k % 2 == 0) for k in range(4))
LEVEL_SECTORS = tuple((middle, np.radians(LEVEL_SECTOR_DEG), False) for middle in (0.5 * np.pi, 1.5 * np.pi))
EDGE_SMOOTHING_PX = 0.9  # the edge derivative's Gaussian; wider is less noisy but the flange's ridge pulls it


@dataclass(frozen=True)
class RimCircle:
    centre_world: np.ndarray  # 3-D rim circle centre (mm)
    plane_y_mm: float  # world Y of the wheel plane
    radius_plane_mm: float  # radius of the circle seen on Y = 0
    centre_plane_mm: tuple[float, float]  # (X, Z) on Y = 0
    residual_mm: float  # robust SD of edge points about the circle, on Y = 0
    radius_sigma_mm: float  # standard error of the fitted radius
    inlier_fraction: float
    edge_width_px: float  # blur of the rim edge (Gaussian sigma), px
    level_blur_px: float | None  # blur across its level edges, where the rim clipped and needed it; else None
    contrast: float  # median grey step across the edge
    polarity: float  # -1: rim brighter than tyre
    edge_points_plane: np.ndarray  # (N, 2) inlier edge points (X, Z) on Y = 0


def fit_circle(points: np.ndarray, iterations: int = 5,
               precision: np.ndarray | None = None) -> tuple[np.ndarray, float, np.ndarray]:
    """Robust geometric circle fit: algebraic start, then Gauss-Newton with Tukey weights
    (times each point's `precision`, its inverse variance up to a factor, where given).

    Returns centre (2,), radius and the final Tukey weights (0 for outliers).
    """
    x, y = points[:, 0], points[:, 1]
    A = np.stack([x, y, np.ones_like(x)], axis=1)
    sol, *_ = np.linalg.lstsq(A, x * x + y * y, rcond=None)
    centre = sol[:2] / 2.0
    radius = float(np.sqrt(sol[2] + centre @ centre))
    weights = np.ones(len(points))
    precision = np.ones(len(points)) if precision is None else precision
    J = np.empty((3, len(points)))  # the residuals' Jacobian, transposed: -cos, -sin, -1
    J[2] = -1.0
    for _ in range(iterations):
        dx, dy = x - centre[0], y - centre[1]
        dist = np.sqrt(dx * dx + dy * dy)
        res = dist - radius
        kept = res[weights > 0]
        scale = 1.4826 * np.median(np.abs(kept - np.median(kept))) + 1e-4
        c = 4.685 * max(scale, 0.02)
        weights = np.where(np.abs(res) < c, (1 - (res / c) ** 2) ** 2, 0.0)
        np.divide(-dx, dist, out=J[0])
        np.divide(-dy, dist, out=J[1])
        Jw = J * (weights * precision)
        step = np.linalg.solve(Jw @ J.T + 1e-12 * np.eye(3), -Jw @ res)
        centre = centre + step[:2]
        radius += step[2]
        if np.max(np.abs(step)) < 1e-4:  # mm: 1/2000 px, far below the edge noise
            break
    return centre, float(radius), weights


def _polar_profiles(grey, camera, centre_xz, radius, half_window, n_angles=N_ANGLES, step=STEP_MM,
                    coarse=False):
    """Radial profiles on Y = 0 around centre_xz, radius +- half_window (mm); `coarse` samples
    through cv2.remap (1/32 px), for the wide search only."""
    angles = np.arange(n_angles) * (2 * np.pi / n_angles)
    radii = radius + np.arange(-half_window, half_window + step / 2, step)
    cos, sin = np.cos(angles)[:, None], np.sin(angles)[:, None]
    X = centre_xz[0] + cos * radii[None, :]
    Z = centre_xz[1] + sin * radii[None, :]
    u, v = camera.project_xz_lines(X, Z, 0.0)
    profiles = (sample_coarse if coarse else sample_bilinear)(grey, u, v)
    valid = np.isfinite(profiles)
    mm_per_px = float(np.median(step / np.hypot(np.diff(u[::16], axis=1), np.diff(v[::16], axis=1))))
    return np.where(valid, profiles, 0.0), valid, mm_per_px, angles, radii


def _edge_candidates(d, valid, per_profile=3):
    """Up to `per_profile` local maxima of a signed radial derivative per angle."""
    d = np.where(valid, d, 0.0)
    is_peak = np.zeros_like(d, bool)
    is_peak[:, 1:-1] = (d[:, 1:-1] >= d[:, :-2]) & (d[:, 1:-1] > d[:, 2:]) & (d[:, 1:-1] > 0)
    # the best few by repeated argmax: a few passes over the rows beat sorting them
    work = np.where(is_peak, d, -np.inf)
    lines = np.arange(d.shape[0])
    ranked = np.empty((d.shape[0], per_profile), np.intp)
    for k in range(per_profile):
        ranked[:, k] = np.argmax(work, axis=1)
        work[lines, ranked[:, k]] = -np.inf
    rows = lines[:, None]
    strength = np.where(is_peak[rows, ranked], d[rows, ranked], 0.0)
    return ranked, strength


def _ransac_circle(points, weights, r_range, tolerance, iterations=200):
    """Circle through the most candidate points with a radius in r_range (fixed seed).

    Returns (centre, radius, support) or None.
    """
    rng = np.random.default_rng(12345)
    usable = np.flatnonzero(weights > 0.5)  # sqrt of relative strength: the better candidates
    if usable.size < 10:
        return None
    picks = usable[rng.integers(0, usable.size, size=(iterations, 3))]
    p1, p2, p3 = points[picks[:, 0]], points[picks[:, 1]], points[picks[:, 2]]
    # circumcentre of each triple
    ax, ay = p1[:, 0], p1[:, 1]
    bx, by = p2[:, 0], p2[:, 1]
    cx, cy = p3[:, 0], p3[:, 1]
    d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    ok = np.abs(d) > 1e-6
    d = np.where(ok, d, 1.0)
    ux = ((ax**2 + ay**2) * (by - cy) + (bx**2 + by**2) * (cy - ay) + (cx**2 + cy**2) * (ay - by)) / d
    uy = ((ax**2 + ay**2) * (cx - bx) + (bx**2 + by**2) * (ax - cx) + (cx**2 + cy**2) * (bx - ax)) / d
    rad = np.hypot(ax - ux, ay - uy)
    ok &= (rad >= r_range[0]) & (rad <= r_range[1])
    if not ok.any():
        return None
    ux, uy, rad = ux[ok], uy[ok], rad[ok]
    # |distance - radius| < tolerance, on squared distances (no square roots over the grid)
    sq = (points[None, usable, 0] - ux[:, None]) ** 2 + (points[None, usable, 1] - uy[:, None]) ** 2
    near = (sq > np.maximum(rad - tolerance, 0.0)[:, None] ** 2) & (sq < (rad + tolerance)[:, None] ** 2)
    support = near.astype(np.float64) @ weights[usable]
    best = int(np.argmax(support))
    return np.array([ux[best], uy[best]]), float(rad[best]), float(support[best])


def _locate_circle(grey, camera, centre_xz, radius, rim_radius_mm):
    """Wide search: candidate edges of both polarities per angle, the circle most agree on.

    Returns (centre, radius, polarity) or None. Polarity -1: falling outwards (bright rim).
    """
    step = 0.4
    profiles, valid, mm_per_px, angles, radii = _polar_profiles(
        grey, camera, centre_xz, radius, 20.0, n_angles=360, step=step, coarse=True
    )
    d = derivative(profiles, step, max(0.9 * mm_per_px, step))
    row_ok = valid.all(axis=1)[:, None]
    r_range = plane_radius_range_mm(camera, rim_radius_mm)
    found = {}
    for polarity in (-1.0, 1.0):
        ranked, strength = _edge_candidates(polarity * d, valid)
        r_cand = radii[0] + ranked * step
        pts = np.stack([centre_xz[0] + np.cos(angles)[:, None] * r_cand,
                        centre_xz[1] + np.sin(angles)[:, None] * r_cand], axis=-1).reshape(-1, 2)
        # weights relative to each angle's best edge, so a faint rim counts as much as a bright one
        rel = strength / (strength.max(axis=1, keepdims=True) + 1e-9)
        weights = np.where(row_ok, np.sqrt(rel), 0.0).reshape(-1)
        result = _ransac_circle(pts, weights, r_range, tolerance=1.0)
        if result is not None:
            found[polarity] = result
    if not found:
        return None
    # interfaces.md's rim is brighter than the tyre; the other polarity must be clearly better
    if -1.0 in found and (1.0 not in found or found[-1.0][2] >= 0.8 * found[1.0][2]):
        centre, rad, _ = found[-1.0]
        return centre, rad, -1.0
    centre, rad, _ = found[1.0]
    ridge_radius = _ridge_edge(grey, camera, centre, rad)
    if ridge_radius is not None and ridge_radius <= r_range[1]:
        return centre, ridge_radius, -1.0
    return centre, rad, 1.0


def _ridge_edge(grey, camera, centre, radius):
    """A dark rim's flange ridge: the rising edge found (the dark face to the lit ridge) may have
    a concentric falling edge a few mm outside it (the ridge to the tyre), fainter but on most of
    the circle. The rim ends where the tyre begins, at that falling edge: its radius or None.

    With the centre known this is a one-dimensional search: the radius at which most angles'
    strongest falling edge in the annulus agree.
    """
    step = 0.4
    half = 0.5 * (RIDGE_MAX_MM - RIDGE_MIN_MM)
    profiles, valid, mm_per_px, _, radii = _polar_profiles(grey, camera, centre, radius + RIDGE_MIN_MM + half,
                                                           half + 2.0, n_angles=360, step=step, coarse=True)
    falling = -derivative(profiles, step, max(0.9 * mm_per_px, step))
    inside = (radii >= radius + RIDGE_MIN_MM) & (radii <= radius + RIDGE_MAX_MM)
    rows = valid.all(axis=1)
    edge_r = radii[inside][np.argmax(falling[rows][:, inside], axis=1)]
    edge_r = edge_r[np.max(falling[rows][:, inside], axis=1) > 0]
    if edge_r.size < 90:  # a quarter of the 360 angles
        return None
    grid = np.arange(radius + RIDGE_MIN_MM, radius + RIDGE_MAX_MM + 1e-9, 0.1)
    near = np.abs(edge_r[None, :] - grid[:, None]) <= RIDGE_AGREEMENT_MM
    share = near.sum(axis=1) / rows.sum()
    best = int(np.argmax(share))
    if share[best] < RIDGE_MIN_SHARE:
        return None
    return float(np.median(edge_r[near[best]]))


def _refine_circle(grey, camera, centre, radius, polarity, half_window, n_angles=N_ANGLES, coarse=False):
    """Narrow search about a known circle: the strongest edge per angle, robust fit."""
    profiles, valid, mm_per_px, angles, radii = _polar_profiles(grey, camera, centre, radius, half_window, n_angles,
                                                                coarse=coarse)
    edges = strongest_edges(profiles, STEP_MM, EDGE_SMOOTHING_PX * mm_per_px, polarity, valid)
    r_edge = radii[0] + edges.position
    good = np.isfinite(r_edge) & valid.all(axis=1)
    if good.sum() < n_angles * 0.3:
        return None
    good &= edges.strength > 0.25 * np.median(edges.strength[good])
    pts = np.stack([centre[0] + np.cos(angles) * r_edge, centre[1] + np.sin(angles) * r_edge], axis=1)
    if good.sum() < n_angles * 0.3:
        return None
    # a profile's edge is as noisy as its step is faint (the light falls on part of the rim
    # only): weight each by its squared strength, the inverse of its variance, capped so that a
    # few glinting profiles cannot carry the circle
    strength = edges.strength[good]
    precision = np.minimum((strength / np.median(strength)) ** 2, 4.0)
    fit_centre, fit_radius, weights = fit_circle(pts[good], precision=precision)
    inlier = np.zeros(n_angles, bool)
    inlier[np.flatnonzero(good)[weights > 0.05]] = True
    return fit_centre, fit_radius, inlier, pts, edges, mm_per_px


def _bright_side(offsets, polarity):
    """Where a profile's samples (offsets in mm from the edge, outwards) are on the rim's bright
    side, 0.8-3 mm from the edge, past its blur: polarity -1, a rim brighter than the tyre, inside."""
    return (polarity * offsets > 0.8) & (polarity * offsets < 3.0)


def _edge_blur_and_clipping(grey, camera, centre, radius, polarity) -> tuple[float, float]:
    """Blur of the rim edge (Gaussian sigma, px) from the mean radial profile about the fitted
    circle, and the share of angles whose bright side is clipped at 255.

    Wide enough to see a badly defocused or smeared edge, which the narrow fit windows clip.
    """
    step, smooth = 0.25, 0.25
    profiles, valid, mm_per_px, _, radii = _polar_profiles(grey, camera, centre, radius, 12.0, n_angles=180, step=step,
                                                           coarse=True)
    rows = valid.all(axis=1)
    if not rows.any():
        return float("inf"), 0.0
    offsets = radii - radius
    bright_side = _bright_side(offsets, polarity)
    clipped = float((profiles[rows][:, bright_side].max(axis=1) >= SATURATION_DN).mean())
    mean = profiles[rows].mean(axis=0)
    d = polarity * derivative(mean[None, :], step, smooth)[0]
    peak = int(np.argmax(d))
    level = d[peak] * np.exp(-0.5)
    above = d >= level
    left = peak
    while left > 0 and above[left - 1]:
        left -= 1
    right = peak
    while right < len(d) - 1 and above[right + 1]:
        right += 1
    # where the derivative crosses the level, interpolated between samples: counted in whole
    # samples (0.25 mm) the width of a sharp edge was off by up to 40 %
    x_left = left - (d[left] - level) / (d[left] - d[left - 1]) if left > 0 else float(left)
    x_right = right + (d[right] - level) / (d[right] - d[right + 1]) if right < len(d) - 1 else float(right)
    sigma_mm = 0.5 * (x_right - x_left) * step
    return float(np.sqrt(max(sigma_mm**2 - smooth**2, 0.0))) / mm_per_px, clipped


def level_edge_blur(grey: np.ndarray, camera: Camera, rim: RimCircle) -> float:
    """The blur across a fitted rim's level edges (see _level_edge_blur): what a clipped lip is
    fitted with. Asked for only where an edge clips, it costs nothing on the other frames; a
    clipped rim measured it already, on the circle before its refit."""
    if rim.level_blur_px is not None:
        return rim.level_blur_px
    return _level_edge_blur(grey, camera, np.array(rim.centre_plane_mm), rim.radius_plane_mm, rim.polarity,
                            rim.edge_width_px)


def _level_pixels(grey, camera, centre, radius, reach_px):
    """The pixels near the rim's level top and bottom (see _pixels_about_circle) and the bin of
    angle each falls in: (across, values, angle, sector, bins, n_bins)."""
    across, values, angle, sector = _pixels_about_circle(grey, camera, centre, radius, reach_px, LEVEL_SECTORS)
    middles = np.array([middle for middle, _, _ in LEVEL_SECTORS])
    from_start = (angle - middles[sector] + np.radians(LEVEL_SECTOR_DEG)) % (2.0 * np.pi)
    bins = 2 * np.floor(from_start / np.radians(LEVEL_BIN_DEG)).astype(np.intp) + sector
    return across, values, angle, sector, bins, int(bins.max(initial=-1)) + 1


def _level_edge_blur(grey, camera, centre, radius, polarity, blur_px) -> float:
    """Blur (Gaussian sigma, px) across the rim edge where it runs level in the image, at its top
    and bottom: the blur the lip's level edge has too. Motion smears along the level edges, not
    across them, and the blur is fitted on the pixels themselves, so it is neither widened by
    sampling between pixels nor by a car moving. The step I = dark + A * Phi(+-d / sigma) at
    each pixel's distance d from the imaged circle, with its own height A in each bin of angle
    (in closed form for a given sigma) and one sigma for all. Bins whose bright side clips are
    left out (a clipped step's foot cannot fix its blur as well as its height); where every bin
    clips, the blur is fitted on the rises' feet (_clipped_level_blur)."""
    reach_px = LEVEL_BLUR_REACH_BLURS * blur_px + 1.0
    across, values, _, _, bins, n_bins = _level_pixels(grey, camera, centre, radius, reach_px)
    clipped_bins = np.bincount(bins[values >= SATURATION_DN], minlength=n_bins) > 0
    dark_side = polarity * across < -LEVEL_BLUR_REACH_BLURS * blur_px  # polarity -1: the tyre, outside
    counts, dark = _bin_means(values, bins, dark_side, n_bins)
    good_bins = (counts >= LEVEL_MIN_DARK_PIXELS) & ~clipped_bins
    if good_bins.sum() < LEVEL_MIN_BINS:
        # the mean profile's blur, which a clipped edge narrows, only bounds the search
        return _clipped_level_blur(grey, camera, centre, radius, polarity, blur_px)
    good = good_bins[bins]
    toward_bright, rise, bins = polarity * across[good], values[good] - dark[bins[good]], bins[good]

    def cost(log_sigma):
        step = ndtr(toward_bright / np.exp(log_sigma))
        return float(np.sum((rise - _bin_heights(step, rise, bins, n_bins)[bins] * step) ** 2))

    # between the mean profile's blur (widened by sampling and any motion) and well below it
    bounds = (np.log(0.4 * blur_px), np.log(1.25 * blur_px))
    best = minimize_scalar(cost, bounds=bounds, method="bounded", options={"xatol": 4e-3})
    return float(np.exp(best.x))


def _clipped_level_blur(grey, camera, centre, radius, polarity, blur_px) -> float:
    """The level blur where every bin clips, fitted on each line's rise up to its first clipped
    pixel, with each bin's own height and its own edge.
    - Its own edge: the circle was placed by derivative peaks, which a clipped step pulls towards
      its dark side; a foot fitted at the wrong place wants a narrower blur (1.06 px where
      1.21 is right, on a silver rim at 2550 lux).
    - From a fifth of the way up: below lies the blur's tail, heavier than a Gaussian's (the
      twin's sampled kernel; a lens's flare and the glow about a clipped panel alike). With it,
      sharp edges' feet of one or two pixels read up to 0.1 px wide.
    - Where the bright side stops clipping just past the rise, the foot is the whole rise and
      fixes the blur; where it clips early, a bin's height trades against the blur and the bin
      says little either way.
    Never less than the mean profile's blur, which clipping can only narrow."""
    reach_px = LEVEL_FOOT_REACH_BLURS * blur_px + 1.0
    across, values, angle, sector, bins, n_bins = _level_pixels(grey, camera, centre, radius, reach_px)
    toward_bright = polarity * across
    counts, dark = _bin_means(values, bins, toward_bright < -0.8 * reach_px, n_bins)
    # the pixels of one line (image column) share its angle exactly
    _, line = np.unique(np.stack([sector, angle]), axis=1, return_inverse=True)
    line = line.ravel()
    clipped = values >= SATURATION_DN
    first_clipped = np.full(int(line.max(initial=-1)) + 1, np.inf)
    np.minimum.at(first_clipped, line[clipped], toward_bright[clipped])
    foot = (toward_bright < first_clipped[line]) & (counts[bins] >= LEVEL_MIN_DARK_PIXELS)
    foot &= values - dark[bins] >= LEVEL_FOOT_MIN_RISE * (SATURATION_DN - dark[bins])
    if not foot.any():
        return blur_px
    toward_bright, rise, bins = toward_bright[foot], values[foot] - dark[bins[foot]], bins[foot]

    edge = np.zeros(n_bins)  # warm-started from the previous blur tried

    def cost(log_sigma):
        sigma = np.exp(log_sigma)
        for _ in range(LEVEL_FOOT_ITERATIONS):
            # Gauss-Newton on each bin's height and edge together: a 2 x 2 system per bin
            step, slope = blurred_step(toward_bright - edge[bins], sigma)
            height = _bin_heights(step, rise, bins, n_bins)
            residual = rise - height[bins] * step
            d_edge = -height[bins] * slope
            hh, he, ee = (np.bincount(bins, w, n_bins) for w in (step * step, step * d_edge, d_edge * d_edge))
            gh, ge = np.bincount(bins, step * residual, n_bins), np.bincount(bins, d_edge * residual, n_bins)
            det = hh * ee - he * he
            ok = det > 1e-9 * np.maximum(hh * ee, 1e-30)
            shift = np.where(ok, (hh * ge - he * gh) / np.where(ok, det, 1.0), 0.0)
            edge[:] += np.clip(shift, -0.5 * sigma, 0.5 * sigma)
            if np.max(np.abs(shift), initial=0.0) < 1e-3:
                break
        step, _ = blurred_step(toward_bright - edge[bins], sigma)
        return float(np.sum((rise - _bin_heights(step, rise, bins, n_bins)[bins] * step) ** 2))

    bounds = (np.log(0.5 * blur_px), np.log(2.0 * blur_px))
    best = minimize_scalar(cost, bounds=bounds, method="bounded", options={"xatol": 4e-3})
    return max(float(np.exp(best.x)), blur_px)


def _bin_means(values: np.ndarray, bins: np.ndarray, where: np.ndarray,
               n_bins: int) -> tuple[np.ndarray, np.ndarray]:
    """Per bin, how many pixels `where` holds and their mean value (0 where none)."""
    counts = np.bincount(bins[where], minlength=n_bins)
    return counts, np.bincount(bins[where], values[where], n_bins) / np.maximum(counts, 1)


def _bin_heights(step: np.ndarray, rise: np.ndarray, bins: np.ndarray, n_bins: int) -> np.ndarray:
    """Each bin's step height: the least-squares A of rise = A * step over the bin's pixels."""
    return np.bincount(bins, step * rise, n_bins) / np.maximum(np.bincount(bins, step * step, n_bins), 1e-12)


def _refit_clipped_rim(grey, camera, centre, radius, polarity, blur_px, mm_per_px):
    """Where the rim's bright side clips at 255, those angles' edges from a blurred-step model
    fitted on the pixels themselves (see clipped_edge_offsets); the other angles keep their
    derivative peak. A clipped step's steepest point slides towards the dark side, by up to
    half a pixel (+0.45 px on a machined rim at 2900 lux), and the wheel plane with it.

    Returns (centre, radius, inlier, points), or None if too few edges remain.
    """
    profiles, valid, _, angles, radii = _polar_profiles(grey, camera, centre, radius, 5.0)
    offsets = radii - radius
    rows = valid.all(axis=1)
    clipped = rows & (profiles[:, _bright_side(offsets, polarity)].max(axis=1) >= SATURATION_DN)
    dark_side = polarity * offsets < -2.5
    dark = np.where(rows, np.median(profiles[:, dark_side], axis=1), np.nan)
    across, values, theta, _ = _pixels_about_circle(grey, camera, centre, radius, 2.0 / mm_per_px + 2.5 * blur_px)
    angle_bin = np.rint(theta / (2.0 * np.pi) * N_ANGLES).astype(np.intp) % N_ANGLES
    shape = np.stack([np.ones_like(theta), np.cos(theta), np.sin(theta)], axis=1)  # radius and centre
    harmonics = np.arange(1, CLIPPED_RIM_HARMONICS + 1)[None, :] * theta[:, None]
    amplitude = np.hstack([np.ones((len(theta), 1)), np.cos(harmonics), np.sin(harmonics)])
    fitted = clipped_edge_offsets(across, values, dark[angle_bin], angle_bin, N_ANGLES, blur_px, polarity, shape,
                                  amplitude)
    edges = strongest_edges(profiles, STEP_MM, EDGE_SMOOTHING_PX * mm_per_px, polarity, valid)
    r_edge = radii[0] + edges.position
    r_edge[clipped] = radius + fitted[clipped] * mm_per_px
    good = np.isfinite(r_edge) & rows
    if good.sum() < N_ANGLES * 0.3:
        return None
    pts = np.stack([centre[0] + np.cos(angles) * r_edge, centre[1] + np.sin(angles) * r_edge], axis=1)
    fit_centre, fit_radius, weights = fit_circle(pts[good])
    inlier = np.zeros(N_ANGLES, bool)
    inlier[np.flatnonzero(good)[weights > 0.05]] = True
    return fit_centre, fit_radius, inlier, pts


def _imaged_circle(camera, centre, radius, angles):
    """The circle about centre (X, Z) on Y = 0 at the given angles, in pixels: (u, v)."""
    return camera.project_xz(centre[0] + radius * np.cos(angles), centre[1] + radius * np.sin(angles), 0.0)


def _outward_sign(camera, centre, radius, angle, by_rows):
    """+1 where leaving the circle outwards at `angle` raises v (u, `by_rows`) in the image."""
    inner = _imaged_circle(camera, centre, radius, np.array([angle]))
    outer = _imaged_circle(camera, centre, radius + 1.0, np.array([angle]))
    k = 0 if by_rows else 1
    return 1.0 if outer[k][0] > inner[k][0] else -1.0


def _pixels_about_circle(grey, camera, centre, radius, reach_px, sectors=ROUND_SECTORS):
    """The pixels within reach_px of the imaged circle in sectors (middle angle on the wheel plane,
    half width, whether the sector crosses image rows rather than columns once): (distance
    outwards in px, grey level, angle on the wheel plane, sector index)."""
    parts = []
    for k, (middle, half, by_rows) in enumerate(sectors):
        angles = middle + np.linspace(-half, half, 181)[:-1]  # half-open: sectors that meet share no pixel
        values, distance, angle = pixels_near_curve(grey, *_imaged_circle(camera, centre, radius, angles), angles,
                                                    reach_px, by_rows=by_rows)
        parts.append((distance * _outward_sign(camera, centre, radius, middle, by_rows), values,
                      angle % (2.0 * np.pi), np.full(len(values), k)))
    return tuple(np.concatenate(column) for column in zip(*parts))


def fit_rim(grey: np.ndarray, camera: Camera, estimate: HubEstimate, rim_radius_mm: float) -> RimCircle:
    start = np.array([estimate.centre_x_mm, estimate.centre_z_mm])
    found = _locate_circle(grey, camera, start, estimate.radius_mm, rim_radius_mm)
    if found is None:
        raise Rejected("rim_edge_incomplete", "no rim/tyre edge found around the hub")
    centre, rad, polarity = found
    # two narrowing passes: the second re-centres the window on the refined circle and samples
    # every pixel or so of the edge (its noise sets the wheel plane's depth, hence the lip's height)
    for half_window, n_angles, coarse in ((4.0, N_ANGLES // 2, True), (2.5, N_ANGLES, False)):
        fit = _refine_circle(grey, camera, centre, rad, polarity, half_window, n_angles, coarse)
        if fit is None:
            raise Rejected("rim_edge_incomplete", "rim edge lost on refinement")
        centre, rad, inlier, pts, edges, mm_per_px = fit
    blur_px, clipped_share = _edge_blur_and_clipping(grey, camera, centre, rad, polarity)
    level_blur_px = None
    if clipped_share >= 0.1:
        level_blur_px = _level_edge_blur(grey, camera, centre, rad, polarity, blur_px)
        clipped_fit = _refit_clipped_rim(grey, camera, centre, rad, polarity, level_blur_px, mm_per_px)
        if clipped_fit is not None:
            centre, rad, inlier, pts = clipped_fit
    fraction = inlier.mean()
    if fraction < 0.5:
        raise Rejected("rim_edge_incomplete", f"rim edge found on {fraction:.0%} of the circle")
    # largest run of angles without an inlier
    idx = np.flatnonzero(inlier)
    wrap = np.diff(np.concatenate([idx, idx[:1] + N_ANGLES]))
    if wrap.max() * 360.0 / N_ANGLES > 75.0:
        raise Rejected("rim_edge_incomplete", f"rim edge missing over {wrap.max() * 360.0 / N_ANGLES:.0f} deg")
    res = np.linalg.norm(pts[inlier] - centre, axis=1) - rad
    residual = float(1.4826 * np.median(np.abs(res - np.median(res))))
    radius_sigma = residual / np.sqrt(inlier.sum())
    # the circle on Y = 0 is the real rim scaled about the camera centre by rho / r
    C = camera.centre_world
    scale = rim_radius_mm / rad
    centre_plane = np.array([centre[0], 0.0, centre[1]])
    centre_world = C + scale * (centre_plane - C)
    plane_y = float(C[1] * (1.0 - scale))
    # a blurred step of height C has a peak slope C / (sqrt(2 pi) sigma), sigma the edge's blur
    # combined with the derivative's own smoothing
    smoothed_sigma_mm = mm_per_px * np.hypot(blur_px, EDGE_SMOOTHING_PX)
    contrast = float(np.nanmedian(edges.strength[inlier])) * smoothed_sigma_mm * np.sqrt(2.0 * np.pi)
    return RimCircle(
        centre_world=centre_world,
        plane_y_mm=plane_y,
        radius_plane_mm=rad,
        centre_plane_mm=(float(centre[0]), float(centre[1])),
        residual_mm=residual,
        radius_sigma_mm=float(radius_sigma),
        inlier_fraction=float(fraction),
        edge_width_px=blur_px,
        level_blur_px=level_blur_px,
        contrast=contrast,
        polarity=polarity,
        edge_points_plane=pts[inlier],
    )


def rim_circle_pixels(camera: Camera, rim: RimCircle, rim_radius_mm: float, n: int = 720) -> np.ndarray:
    """The imaged rim edge: the fitted 3-D circle projected through the lens."""
    a = np.arange(n) * (2 * np.pi / n)
    c = rim.centre_world
    pts = np.stack([c[0] + rim_radius_mm * np.cos(a), np.full(n, c[1]), c[2] + rim_radius_mm * np.sin(a)], axis=1)
    return camera.project(pts)
