"""Station commissioning calibration on arrays (no file I/O): intrinsics from board views,
extrinsics from one board held by a fixture at a known world pose, and the linear scale
correction H = k1 * H_raw + b from a series of reference heights.

Circle centres. The paper takes the grey-level centroid of each dot. That centroid is exactly
the centroid of the dot's *image* (a blur kernel moves no centroid), but under perspective and
lens distortion the image of a circle's centre is not the centroid of the circle's image: the
difference grows with the dot's size and tilt (~0.1 px for a 25 mm dot at 1 m tilted 30 deg).
`refine="corrected"` removes it: with the current model each dot's outline is projected, the
centroid of that projected outline is compared with the projection of the dot's centre, and the
difference is subtracted from the measured centroid; calibration and correction are iterated.
Every long step reports through `progress(fraction, message)` so a worker task can show it.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from collections.abc import Callable, Iterable

import cv2
import numpy as np

from workers.vision.config import STATION_FORMAT, ConfigError, VehicleModel, parse_station
from workers.vision.geometry import Camera, rotation_angles_deg
from workers.vision.pipeline import Settings, measure_frame, prepare_camera, to_grey

Progress = Callable[[float, str], None] | None
BOARD_KINDS = ("circles", "acircles", "chessboard")
DEFAULT_MAX_RMS_PX = 0.3
MIN_COVERAGE = 0.70
MIN_TILT_SPREAD_DEG = 15.0  # board normals must differ by at least this much (pose variety)
OUTLIER_VIEW_FACTOR = 3.0  # a view whose rms exceeds this many times the median view is rejected
MIN_VIEWS = 3
BIAS_ITERATIONS = 3
OUTLINE_POINTS = 96
COVERAGE_GRID = (32, 24)


class CalibrationError(ValueError):
    """Calibration cannot be done from what was given; the message says why."""


@dataclass(frozen=True)
class BoardSpec:
    """A planar target: `rows` x `cols` features at `pitch_mm` (chessboard: inner corners).

    Object points follow OpenCV: feature (r, c) at (c * pitch, r * pitch, 0) on the board, and
    for acircles (the asymmetric grid) at ((2c + r % 2) * pitch, r * pitch, 0).
    """

    kind: str
    rows: int
    cols: int
    pitch_mm: float
    dot_diameter_mm: float | None = None  # circles: None = estimated from each dot's image

    def __post_init__(self) -> None:
        if self.kind not in BOARD_KINDS:
            raise CalibrationError(f"unknown board '{self.kind}' (expected one of {', '.join(BOARD_KINDS)})")
        if self.rows < 2 or self.cols < 2:
            raise CalibrationError("a board needs at least 2 rows and 2 columns")
        if not self.pitch_mm > 0:
            raise CalibrationError("pitch must be > 0 mm")
        if self.dot_diameter_mm is not None and not 0 < self.dot_diameter_mm < self.pitch_mm * (
                2.0 if self.kind == "acircles" else 1.0):
            raise CalibrationError("dot diameter must be > 0 and smaller than the dot spacing")

    @property
    def pattern_size(self) -> tuple[int, int]:
        return (self.cols, self.rows)

    def object_points(self) -> np.ndarray:
        r, c = np.mgrid[0:self.rows, 0:self.cols]
        x = (2 * c + r % 2) if self.kind == "acircles" else c
        return np.stack([x.ravel() * self.pitch_mm, r.ravel() * self.pitch_mm,
                         np.zeros(r.size)], axis=1).astype(np.float64)

    def to_dict(self) -> dict:
        return {"kind": self.kind, "rows": self.rows, "cols": self.cols, "pitch_mm": self.pitch_mm,
                "dot_diameter_mm": self.dot_diameter_mm}


# The paper's board (GB400-20-7x7: 7 x 7 dots at 4 mm, 2 mm dots) and a station-size board that
# fills a good part of the twin station's view at its 1.1 m working distance (12 x 9 dots, 50 mm).
BOARD_PRESETS: dict[str, BoardSpec] = {
    "gb400-7x7": BoardSpec("circles", 7, 7, 4.0, 2.0),
    "station-12x9": BoardSpec("circles", 9, 12, 50.0, 25.0),
}


# ------------------------------------------------------------------------------------------------
# detection
@dataclass
class Detection:
    """One view's features in object-point order, with what the circle refinement needs."""

    points: np.ndarray  # (N, 2) measured image points (circles: grey-level centroids)
    radius_mm: np.ndarray | None = None  # circles: each dot's radius on the board

    def radii(self) -> np.ndarray:
        """The dots' radii on the board, which a circle board's detection has."""
        if self.radius_mm is None:
            raise CalibrationError("a chessboard's corners have no radius: no circle-centre bias to correct")
        return self.radius_mm


def _blob_detector(grey: np.ndarray | None = None) -> cv2.SimpleBlobDetector:
    """Dark round blobs. With an image, the thresholds stay below Otsu's level between the dots and
    the sheet: at levels near the sheet's white its noise joins the dots into blobs whose
    centres, averaged in, pull a dot's centre off by tens of pixels."""
    params = cv2.SimpleBlobDetector_Params()  # type: ignore[attr-defined]  # OpenCV's stubs lack it
    if grey is not None:
        otsu, _ = cv2.threshold(grey, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
        params.minThreshold = float(max(5.0, 0.4 * otsu))
        params.maxThreshold = float(max(params.minThreshold + 10.0, 1.1 * otsu))
        params.thresholdStep = max(2.0, (params.maxThreshold - params.minThreshold) / 10.0)
    params.minArea = 10.0
    params.maxArea = 1e6  # station boards close to the lens make big dots
    params.minDistBetweenBlobs = 5.0
    return cv2.SimpleBlobDetector_create(params)  # type: ignore[attr-defined]  # as above


def _orient_symmetric(points: np.ndarray, board: BoardSpec) -> np.ndarray:
    """A symmetric grid or chessboard looks the same turned by 180 deg, so finders may list it
    from either end; list it from the end nearer the image's top-left corner, which makes the
    order (and hence a fixture board's pose) definite for a board seen roughly upright."""
    if board.kind == "acircles":
        return points
    if points[0].sum() > points[-1].sum():
        return points[::-1].copy()
    return points


def detect_board(image: np.ndarray, board: BoardSpec) -> Detection | None:
    """Find the board; None when it is not fully visible. Chessboard corners go through
    cornerSubPix, circle centres through the grey-level centroid (see module doc)."""
    grey = to_grey(image)
    if board.kind == "chessboard":
        found, corners = cv2.findChessboardCorners(
            grey, board.pattern_size, flags=cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE)
        if not found:
            return None
        criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.001)
        corners = cv2.cornerSubPix(grey, corners, (11, 11), (-1, -1), criteria)
        return Detection(_orient_symmetric(corners.reshape(-1, 2).astype(np.float64), board))
    flags = cv2.CALIB_CB_SYMMETRIC_GRID if board.kind == "circles" else cv2.CALIB_CB_ASYMMETRIC_GRID
    found, centres = cv2.findCirclesGrid(grey, board.pattern_size, flags=flags)
    if found:
        centres = centres.reshape(-1, 2).astype(np.float64)
    else:
        centres = _find_large_grid(grey, board, flags)
        if centres is None:
            return None
    return _refine_centroids(grey, _orient_symmetric(centres, board), board)


def _find_large_grid(grey: np.ndarray, board: BoardSpec, flags: int) -> np.ndarray | None:
    """OpenCV's default blob finder misses the big dots of a station board close to the lens.
    Blobs of a size unlike the dots (the sheet's corners, dirt) confuse the grid finder, and it
    fills a grid hole by interpolation: keep the blobs within a factor of two of the median
    dot, let the finder order them on a clean drawing of just those, and take each grid
    point's own blob."""
    blobs = _blob_detector(grey).detect(grey)
    if len(blobs) < board.rows * board.cols:
        return None
    sizes = np.array([b.size for b in blobs])
    median = float(np.median(sizes))
    blob_xy = np.array([b.pt for b, size in zip(blobs, sizes) if 0.5 * median <= size <= 2.0 * median])
    drawing = np.full(grey.shape, 255, np.uint8)
    for x, y in blob_xy:
        cv2.circle(drawing, (round(x * 16), round(y * 16)), round(median * 0.35 * 16), 0, -1,
                   cv2.LINE_AA, shift=4)
    found, centres = cv2.findCirclesGrid(drawing, board.pattern_size, flags=flags, blobDetector=_blob_detector())
    if not found:
        return None
    centres = centres.reshape(-1, 2).astype(np.float64)
    nearest = np.argmin(np.linalg.norm(centres[:, None] - blob_xy[None], axis=-1), axis=1)
    if len(set(nearest.tolist())) != len(centres) or np.max(
            np.linalg.norm(blob_xy[nearest] - centres, axis=-1)) > 0.25 * median:
        return None
    return blob_xy[nearest]


def _neighbour_spacing(points: np.ndarray, board: BoardSpec) -> np.ndarray:
    """Per point, the smallest image distance to a grid neighbour (the dot spacing there)."""
    grid = points.reshape(board.rows, board.cols, 2)
    big = np.full((board.rows, board.cols), np.inf)
    step_c = np.linalg.norm(np.diff(grid, axis=1), axis=-1)
    step_r = np.linalg.norm(np.diff(grid, axis=0), axis=-1)
    if board.kind == "acircles":
        step_r = step_r / math.sqrt(2.0)  # row neighbours are diagonal, at pitch * sqrt(2)
        step_c = step_c / 2.0  # same-row neighbours are 2 pitches apart
    spacing = big.copy()
    spacing[:, :-1] = np.minimum(spacing[:, :-1], step_c)
    spacing[:, 1:] = np.minimum(spacing[:, 1:], step_c)
    spacing[:-1] = np.minimum(spacing[:-1], step_r)
    spacing[1:] = np.minimum(spacing[1:], step_r)
    return spacing.ravel()


LARGE_DOT_RATIO = 0.3  # a dot whose radius exceeds this many spacings overfills the standard window


def _dot_extent(patch: np.ndarray, uu: np.ndarray, vv: np.ndarray, centre: np.ndarray) -> tuple[float, np.ndarray]:
    """The dark component at `centre` in `patch`, thresholded halfway between the sheet and the
    darkest pixel near the centre -> (its equivalent radius in px, mask of the *other* dark
    components, grown by 2 px)."""
    r = np.hypot(uu - centre[0], vv - centre[1])
    white = float(np.percentile(patch, 90))
    dark = float(np.min(patch[r <= max(2.0, r.min() + 1.0)]))
    if white - dark <= 0:
        return 0.0, np.zeros(patch.shape, bool)
    binary = (patch < 0.5 * (white + dark)).astype(np.uint8)
    _count, labels = cv2.connectedComponents(binary, connectivity=8)
    seeds = np.where(binary > 0, r, np.inf)
    own = labels.flat[int(np.argmin(seeds))] if np.isfinite(seeds.min()) else 0
    if own == 0:
        return 0.0, np.zeros(patch.shape, bool)
    others = ((labels > 0) & (labels != own)).astype(np.uint8)
    others = cv2.dilate(others, np.ones((3, 3), np.uint8), iterations=2) > 0
    return math.sqrt(float((labels == own).sum()) / math.pi), others


def _refine_centroids(grey: np.ndarray, centres: np.ndarray, board: BoardSpec, iterations: int = 12) -> Detection:
    """Grey-level centroid of each dark dot against a planar fit of the white around it (so an
    illumination gradient adds no bias), the window re-centred until it settles. Unclipped
    weights keep the white's noise zero-mean. Each dot's radius comes from its dark area.

    The window is a disc of 0.42 spacings with a background ring out to 0.5 spacings, its edge
    weighted by each pixel's share of the disc (a hard edge makes the re-centring jump between
    two positions a tenth of a pixel apart instead of settling). A dot too large for that window
    (the big origin dot of a "modified" circle grid is about one spacing across) gets a window
    fitted to its own size, with its neighbours masked out of both the disc and the ring."""
    img = grey.astype(np.float64)
    h, w = img.shape
    spacing = _neighbour_spacing(centres, board)
    points = centres.copy()
    radius_ratio = np.empty(len(points))
    for i, (centre, space) in enumerate(zip(centres, spacing)):
        half = math.ceil(0.9 * space) + 1
        u0, v0 = round(centre[0]), round(centre[1])
        if u0 - half < 0 or v0 - half < 0 or u0 + half >= w or v0 + half >= h:
            half = math.ceil(0.5 * space) + 1  # an ordinary dot near the image edge still fits
            if u0 - half < 0 or v0 - half < 0 or u0 + half >= w or v0 + half >= h:
                points[i] = np.nan
                radius_ratio[i] = np.nan
                continue
        patch = img[v0 - half:v0 + half + 1, u0 - half:u0 + half + 1]
        vv, uu = np.mgrid[v0 - half:v0 + half + 1, u0 - half:u0 + half + 1].astype(np.float64)
        r_in, r_out, usable = 0.42 * space, 0.5 * space, np.ones(patch.shape, bool)
        extent, others = _dot_extent(patch, uu, vv, centre)
        if extent > LARGE_DOT_RATIO * space:
            r_in = extent + max(1.5, 0.1 * space)
            r_out = r_in + max(2.0, 0.15 * space)
            usable = ~others
            if r_out + 1 > half:
                points[i] = np.nan  # a large dot too near the image edge
                radius_ratio[i] = np.nan
                continue
        c = centre.copy()
        total, step = 0.0, np.inf
        for _ in range(iterations):
            r = np.hypot(uu - c[0], vv - c[1])
            inside = np.clip(r_in + 0.5 - r, 0.0, 1.0) * usable
            ring = (1.0 - inside) * np.clip(r_out + 0.5 - r, 0.0, 1.0) * usable
            sel = ring > 0
            sw = np.sqrt(ring[sel])
            A = np.stack([np.ones(sel.sum()), uu[sel] - c[0], vv[sel] - c[1]], axis=1)
            coef, *_ = np.linalg.lstsq(A * sw[:, None], patch[sel] * sw, rcond=None)
            background = coef[0] + coef[1] * (uu - c[0]) + coef[2] * (vv - c[1])
            weight = inside * (background - patch)
            total = weight.sum()
            if total <= 0:
                break
            new = np.array([(weight * uu).sum() / total, (weight * vv).sum() / total])
            step = float(np.hypot(*(new - c)))
            c = new
            if step < 1e-3:
                break
        # blob-detector centres can be off by a third of the spacing; the re-centred window
        # still finds its dot, but must have settled on it
        if total <= 0 or step >= 1e-2 or np.hypot(*(c - centre)) > 0.45 * space:
            points[i] = np.nan  # no dark dot where the finder put one
            radius_ratio[i] = np.nan
            continue
        points[i] = c
        dark = np.percentile(patch[np.hypot(uu - c[0], vv - c[1]) <= max(0.1 * space, 1.5)], 50)
        contrast = coef[0] - dark
        area = total / contrast if contrast > 0 else np.nan
        radius_ratio[i] = math.sqrt(max(area, 0.0) / math.pi) / space
    if board.dot_diameter_mm is not None:
        radius_mm = np.full(len(points), board.dot_diameter_mm / 2.0)
    else:
        # unit of `spacing` is the grid step (pitch), so the ratio is the radius in pitches
        fallback = np.nanmedian(radius_ratio) if np.any(np.isfinite(radius_ratio)) else 0.25
        radius_mm = np.where(np.isfinite(radius_ratio), radius_ratio, fallback) * board.pitch_mm
    return Detection(points, radius_mm)


# ------------------------------------------------------------------------------------------------
# circle bias through the current model
def _outline_offsets(count: int = OUTLINE_POINTS) -> np.ndarray:
    a = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    return np.stack([np.cos(a), np.sin(a)], axis=1)


def _polygon_centroids(poly: np.ndarray) -> np.ndarray:
    """Area centroids of polygons (N, M, 2) (shoelace)."""
    x, y = poly[..., 0], poly[..., 1]
    xn, yn = np.roll(x, -1, axis=1), np.roll(y, -1, axis=1)
    cross = x * yn - xn * y
    area = cross.sum(axis=1) / 2.0
    cx = ((x + xn) * cross).sum(axis=1) / (6.0 * area)
    cy = ((y + yn) * cross).sum(axis=1) / (6.0 * area)
    return np.stack([cx, cy], axis=1)


def circle_centre_bias(object_points: np.ndarray, radius_mm: np.ndarray, rvec, tvec, K, dist) -> np.ndarray:
    """Centroid of each dot's projected outline minus the projection of its centre (N, 2) px."""
    ring = _outline_offsets()
    outline = np.concatenate([object_points[:, None, :2] + radius_mm[:, None, None] * ring[None],
                              np.zeros(ring.shape[:1])[None, :, None].repeat(len(object_points), 0)], axis=2)
    proj, _ = cv2.projectPoints(outline.reshape(-1, 3), rvec, tvec, K, dist)
    centroids = _polygon_centroids(proj.reshape(len(object_points), -1, 2))
    centre, _ = cv2.projectPoints(object_points, rvec, tvec, K, dist)
    return centroids - centre.reshape(-1, 2)


# ------------------------------------------------------------------------------------------------
# intrinsics
@dataclass
class ViewResult:
    name: str
    rms_px: float
    residuals: np.ndarray  # (N, 2) observed - projected
    points: np.ndarray  # (N, 2) the observations used
    rvec: np.ndarray
    tvec: np.ndarray


@dataclass
class IntrinsicsResult:
    image_size: tuple[int, int]
    board: BoardSpec
    refine: str
    K: np.ndarray
    dist: np.ndarray
    rms_px: float
    views: list[ViewResult]
    rejected: list[tuple[str, str]]  # (view name, reason)
    coverage: float
    tilt_spread_deg: float
    max_rms_px: float
    accepted: bool
    warnings: list[str] = field(default_factory=list)
    rms_px_centroid: float | None = None  # circles: the same views with plain grey-level centroids
    K_centroid: np.ndarray | None = None
    std_dev: dict[str, float] = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {
            "image_size": list(self.image_size),
            "board": self.board.to_dict(),
            "refine": self.refine,
            "K": self.K.tolist(),
            "dist": self.dist.tolist(),
            "rms_px": self.rms_px,
            "rms_px_centroid": self.rms_px_centroid,
            "K_centroid": None if self.K_centroid is None else self.K_centroid.tolist(),
            "std_dev": self.std_dev,
            "per_view": [{"view": v.name, "rms_px": v.rms_px} for v in self.views],
            "rejected": [{"view": n, "reason": r} for n, r in self.rejected],
            "coverage": self.coverage,
            "tilt_spread_deg": self.tilt_spread_deg,
            "max_rms_px": self.max_rms_px,
            "accepted": self.accepted,
            "warnings": list(self.warnings),
        }

    def station_fields(self) -> dict:
        """What this result sets in a station.json camera."""
        return {"image_size": list(self.image_size), "K": self.K.tolist(), "dist": self.dist.tolist()}


def _calibrate(object_points, image_points, image_size):
    rms, K, dist, rvecs, tvecs, std_int, _, per_view = cv2.calibrateCameraExtended(
        [object_points.astype(np.float32)] * len(image_points),
        [p.astype(np.float32).reshape(-1, 1, 2) for p in image_points], image_size, None, None,
        criteria=(cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-12))
    return float(rms), K, dist.ravel()[:5], rvecs, tvecs, std_int.ravel(), per_view.ravel()


def _coverage(image_size: tuple[int, int], views: list[np.ndarray], board: BoardSpec) -> float:
    """Fraction of a 32 x 24 grid of cells of the image inside at least one view's board outline."""
    w, h = image_size
    gx, gy = COVERAGE_GRID
    mask = np.zeros((gy, gx), np.uint8)
    for pts in views:
        hull = cv2.convexHull((pts * [gx / w, gy / h]).astype(np.float32))
        cv2.fillConvexPoly(mask, np.round(hull).astype(np.int32), 1)
    return float(mask.mean())


def _tilt_spread(rvecs) -> float:
    """Largest angle between two views' board normals, degrees."""
    normals = [cv2.Rodrigues(np.asarray(r))[0][:, 2] for r in rvecs]
    best = 0.0
    for i in range(len(normals)):
        for j in range(i + 1, len(normals)):
            best = max(best, math.degrees(math.acos(float(np.clip(abs(normals[i] @ normals[j]), -1, 1)))))
    return best


def calibrate_intrinsics(views: list[tuple[str, np.ndarray]], board: BoardSpec, *, refine: str = "corrected",
                         max_rms_px: float = DEFAULT_MAX_RMS_PX, progress: Progress = None) -> IntrinsicsResult:
    """Views (name, image) -> K, dist (interfaces.md order) and the gate's verdict.

    refine: "centroid" (the paper's grey-level centroid) or "corrected" (centroid minus the
    perspective/distortion bias through the model, iterated); chessboards use cornerSubPix only.
    """
    if refine not in ("centroid", "corrected"):
        raise CalibrationError(f"unknown refinement '{refine}' (expected centroid or corrected)")
    if not views:
        raise CalibrationError("no views given")
    report = progress or (lambda fraction, message: None)
    obj = board.object_points()
    image_size = (views[0][1].shape[1], views[0][1].shape[0])
    detections: list[tuple[str, Detection]] = []
    rejected: list[tuple[str, str]] = []
    for k, (name, image) in enumerate(views):
        report(0.6 * k / len(views), f"detecting the board in {name}")
        if (image.shape[1], image.shape[0]) != image_size:
            rejected.append((name, (f"image_size_mismatch: {image.shape[1]}x{image.shape[0]}, "
                                   f"the first view is {image_size[0]}x{image_size[1]}")))
            continue
        det = detect_board(image, board)
        if det is None:
            rejected.append((name, "board_not_found: the full pattern is not visible or not recognised"))
        elif not np.all(np.isfinite(det.points)):
            rejected.append((name, "dot_not_measurable: a dot lies at the image edge or its centroid strayed"))
        else:
            detections.append((name, det))

    while True:
        if len(detections) < MIN_VIEWS:
            raise CalibrationError(f"only {len(detections)} usable views (need {MIN_VIEWS}); rejected: "
                                   + "; ".join(f"{n}: {r}" for n, r in rejected))
        report(0.65, f"calibrating from {len(detections)} views")
        measured = [d.points for _, d in detections]
        rms, K, dist, rvecs, tvecs, std, per_view = _calibrate(obj, measured, image_size)
        median = float(np.median(per_view))
        worst = int(np.argmax(per_view))
        limit = max(OUTLIER_VIEW_FACTOR * median, max_rms_px)
        if per_view[worst] > limit and len(detections) > MIN_VIEWS:
            rejected.append((detections[worst][0], (f"view_rms_outlier: {per_view[worst]:.3f} px, over "
                                                   f"{OUTLIER_VIEW_FACTOR:g} x the median view ({median:.3f} px)")))
            del detections[worst]
            continue
        break

    rms_centroid, K_centroid = None, None
    observed = measured
    is_circles = board.kind != "chessboard"
    if is_circles:
        rms_centroid, K_centroid = rms, K.copy()
    if is_circles and refine == "corrected":
        for it in range(BIAS_ITERATIONS):
            report(0.7 + 0.25 * it / BIAS_ITERATIONS, f"perspective bias correction, pass {it + 1}")
            observed = [d.points - circle_centre_bias(obj, d.radii(), r, t, K, dist)
                        for (_, d), r, t in zip(detections, rvecs, tvecs)]
            rms, K, dist, rvecs, tvecs, std, per_view = _calibrate(obj, observed, image_size)

    view_results = []
    for (name, _), pts, r, t, v_rms in zip(detections, observed, rvecs, tvecs, per_view):
        proj, _ = cv2.projectPoints(obj, r, t, K, dist)
        view_results.append(ViewResult(name, float(v_rms), pts - proj.reshape(-1, 2), pts,
                                       np.asarray(r).ravel(), np.asarray(t).ravel()))
    coverage = _coverage(image_size, [v.points for v in view_results], board)
    spread = _tilt_spread(rvecs)
    warnings = []
    if coverage < MIN_COVERAGE:
        warnings.append(f"the views cover {coverage:.0%} of the image (want >= {MIN_COVERAGE:.0%}): "
                        "add views with the board near the edges and corners")
    if spread < MIN_TILT_SPREAD_DEG:
        warnings.append(f"the board's poses differ by at most {spread:.1f} deg (want >= {MIN_TILT_SPREAD_DEG:g}): "
                        "tilt the board more between views")
    accepted = rms <= max_rms_px
    if not accepted:
        warnings.append(f"rms {rms:.3f} px is over the gate of {max_rms_px:g} px: calibration not accepted")
    names = ("fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3")
    report(1.0, "done")
    return IntrinsicsResult(
        image_size=image_size, board=board, refine=refine if is_circles else "cornersubpix",
        K=K, dist=np.asarray(dist, float), rms_px=rms, views=view_results, rejected=rejected,
        coverage=coverage, tilt_spread_deg=spread, max_rms_px=max_rms_px, accepted=accepted,
        warnings=warnings, rms_px_centroid=rms_centroid, K_centroid=K_centroid,
        std_dev={n: float(s) for n, s in zip(names, std[:9])})


# ------------------------------------------------------------------------------------------------
# extrinsics
@dataclass
class ExtrinsicsResult:
    R: np.ndarray
    t: np.ndarray
    rms_px: float
    camera_height_mm: float
    wheel_plane_distance_mm: float
    angles_deg: dict[str, float]
    residuals: np.ndarray
    points: np.ndarray

    def to_dict(self) -> dict:
        return {"R": self.R.tolist(), "t": self.t.tolist(), "rms_px": self.rms_px,
                "camera_height_mm": self.camera_height_mm,
                "wheel_plane_distance_mm": self.wheel_plane_distance_mm, **self.angles_deg}

    def station_fields(self) -> dict:
        return {"R": self.R.tolist(), "t": self.t.tolist()}


def calibrate_extrinsics(image: np.ndarray, board: BoardSpec, K: np.ndarray, dist: np.ndarray,
                         board_R: np.ndarray, board_t: np.ndarray, *, refine: str = "corrected") -> ExtrinsicsResult:
    """One image of a board at a known pose X_world = board_R @ X_board + board_t -> the camera's
    R, t (X_cam = R X_world + t): solvePnP, then Levenberg-Marquardt refinement; circle centres
    get the same bias correction as in calibrate_intrinsics."""
    det = detect_board(image, board)
    if det is None:
        raise CalibrationError("board_not_found: the full pattern is not visible or not recognised")
    obj = board.object_points()
    K = np.asarray(K, float)
    dist = np.asarray(dist, float)
    ok, rvec, tvec = cv2.solvePnP(obj, det.points, K, dist, flags=cv2.SOLVEPNP_ITERATIVE)
    if not ok:
        raise CalibrationError("solvePnP found no pose")
    points = det.points
    passes = BIAS_ITERATIONS if (det.radius_mm is not None and refine == "corrected") else 0
    for _ in range(passes + 1):
        rvec, tvec = cv2.solvePnPRefineLM(obj, points, K, dist, rvec, tvec)
        if passes:
            points = det.points - circle_centre_bias(obj, det.radii(), rvec, tvec, K, dist)
    rvec, tvec = cv2.solvePnPRefineLM(obj, points, K, dist, rvec, tvec)
    R_board = cv2.Rodrigues(rvec)[0]
    # X_cam = R_board X_board + tvec and X_board = board_R^T (X_world - board_t)
    R = R_board @ np.asarray(board_R, float).T
    t = tvec.ravel() - R @ np.asarray(board_t, float)
    proj, _ = cv2.projectPoints(obj, rvec, tvec, K, dist)
    residuals = points - proj.reshape(-1, 2)
    centre = -R.T @ t
    return ExtrinsicsResult(R=R, t=t, rms_px=float(np.sqrt(np.mean(np.sum(residuals ** 2, axis=1)))),
                            camera_height_mm=float(centre[2]), wheel_plane_distance_mm=float(abs(centre[1])),
                            angles_deg=rotation_angles_deg(R), residuals=residuals, points=points)


BOARD_POSE_FORMAT = "wheelarch.board_pose/1"


def parse_board_pose(doc, where: str = "board_pose") -> tuple[np.ndarray, np.ndarray]:
    """A board-to-world pose document -> (R, t_mm) with X_world = R @ X_board + t_mm.

    {"format": "wheelarch.board_pose/1", "R": 3x3 (or "rvec": [3], Rodrigues), "t_mm": [3]}.
    Board coordinates are those of BoardSpec.object_points (feature (0, 0) at the origin, x along
    the columns, y along the rows, z out of the back of the board), in mm.
    """
    if not isinstance(doc, dict):
        raise CalibrationError(f"{where}: expected an object with R (or rvec) and t_mm")
    fmt = doc.get("format", BOARD_POSE_FORMAT)
    if fmt != BOARD_POSE_FORMAT:
        raise CalibrationError(f"{where}.format: expected '{BOARD_POSE_FORMAT}', got '{fmt}'")
    try:
        if "R" in doc:
            R = np.asarray(doc["R"], dtype=np.float64)
        elif "rvec" in doc:
            R = cv2.Rodrigues(np.asarray(doc["rvec"], dtype=np.float64).reshape(3))[0]
        else:
            raise CalibrationError(f"{where}: missing field 'R' (or 'rvec')")
        t = np.asarray(doc["t_mm"], dtype=np.float64) if "t_mm" in doc else None
    except (TypeError, ValueError):
        raise CalibrationError(f"{where}: R, rvec and t_mm must be numeric arrays") from None
    if t is None:
        raise CalibrationError(f"{where}: missing field 't_mm'")
    if R.shape != (3, 3) or t.shape != (3,) or not (np.all(np.isfinite(R)) and np.all(np.isfinite(t))):
        raise CalibrationError(f"{where}: expected R 3x3 (or rvec [3]) and t_mm [3], finite")
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise CalibrationError(f"{where}.R: not a rotation matrix")
    return R, t


def board_pose_to_dict(R: np.ndarray, t_mm: np.ndarray) -> dict:
    return {"format": BOARD_POSE_FORMAT, "R": np.asarray(R, float).tolist(), "t_mm": np.asarray(t_mm, float).tolist()}


# ------------------------------------------------------------------------------------------------
# scale correction
def fit_linear_correction(raw_heights, true_heights) -> tuple[float, float]:
    """Least squares H_true = k1 * H_raw + b over reference measurements -> (k1, b)."""
    raw = np.asarray(raw_heights, dtype=np.float64).ravel()
    true = np.asarray(true_heights, dtype=np.float64).ravel()
    if raw.shape != true.shape or raw.size < 2:
        raise ValueError("need at least two (raw, true) pairs of equal length")
    if np.ptp(raw) <= 0:
        raise ValueError("the raw heights are all equal: k1 is undetermined")
    A = np.stack([raw, np.ones_like(raw)], axis=1)
    (k1, b), *_ = np.linalg.lstsq(A, true, rcond=None)
    return float(k1), float(b)


@dataclass
class CorrectionResult:
    k1: float
    b: float
    samples: int
    outliers: list[int]  # indices left out of the fit
    before_max_mm: float  # |H_raw - H_true|
    before_sd_mm: float
    after_max_mm: float  # |k1 H_raw + b - H_true| over the inliers
    after_sd_mm: float
    raw: np.ndarray
    true: np.ndarray

    def to_dict(self) -> dict:
        return {"k1": self.k1, "b": self.b, "samples": self.samples, "outliers": self.outliers,
                "before": {"max_mm": self.before_max_mm, "sd_mm": self.before_sd_mm},
                "after": {"max_mm": self.after_max_mm, "sd_mm": self.after_sd_mm}}

    def station_fields(self) -> dict:
        return {"correction": {"k1": self.k1, "b": self.b}}


def fit_correction(raw_heights, true_heights, *, outlier_sigma: float = 4.0, min_samples: int = 100,
                   floor_mm: float = 0.02) -> CorrectionResult:
    """H_true = k1 H_raw + b by least squares, refitted without the samples off the line by more
    than `outlier_sigma` robust SDs (1.4826 MAD, at least `floor_mm`) until none is left out anew."""
    raw = np.asarray(raw_heights, dtype=np.float64).ravel()
    true = np.asarray(true_heights, dtype=np.float64).ravel()
    if raw.shape != true.shape:
        raise CalibrationError("raw and true heights differ in number")
    if raw.size < min_samples:
        raise CalibrationError(f"{raw.size} samples; the correction needs at least {min_samples}")
    keep = np.ones(raw.size, bool)
    while True:
        k1, b = fit_linear_correction(raw[keep], true[keep])
        resid = k1 * raw + b - true
        scale = max(1.4826 * float(np.median(np.abs(resid[keep] - np.median(resid[keep])))), floor_mm)
        new_keep = np.abs(resid) <= outlier_sigma * scale
        if np.array_equal(new_keep, keep) or new_keep.sum() < 2:
            break
        keep = new_keep
    before = raw - true
    after = resid[keep]
    return CorrectionResult(k1=k1, b=b, samples=int(raw.size), outliers=[int(i) for i in np.nonzero(~keep)[0]],
                            before_max_mm=float(np.max(np.abs(before))), before_sd_mm=float(np.std(before, ddof=1)),
                            after_max_mm=float(np.max(np.abs(after))), after_sd_mm=float(np.std(after, ddof=1)),
                            raw=raw, true=true)


def calibrated_camera(intrinsics: IntrinsicsResult, extrinsics: ExtrinsicsResult | None = None,
                      base: Camera | None = None, correction: CorrectionResult | None = None) -> Camera:
    """A station camera from the results; what is not given is kept from `base`."""
    if extrinsics is None and base is None:
        raise CalibrationError("a camera needs extrinsics, or an existing camera to keep them from")
    pose = extrinsics if extrinsics is not None else base
    assert pose is not None  # refused above
    return Camera(image_size=intrinsics.image_size, K=intrinsics.K, dist=intrinsics.dist, R=pose.R, t=pose.t,
                  correction_k1=correction.k1 if correction else (base.correction_k1 if base else 1.0),
                  correction_b=correction.b if correction else (base.correction_b if base else 0.0))


@dataclass
class SeriesCorrection:
    """The correction fitted on a measured series; fit.raw[i] is the frame frames[i]."""

    fit: CorrectionResult
    frames: list[str]
    rejected: list[tuple[str, str]]  # frames the pipeline did not measure: (frame, "reason: detail")

    @property
    def residuals_before_mm(self) -> np.ndarray:
        return self.fit.raw - self.fit.true

    @property
    def residuals_after_mm(self) -> np.ndarray:
        return self.fit.k1 * self.fit.raw + self.fit.b - self.fit.true

    def to_dict(self) -> dict:
        after = self.residuals_after_mm
        return {**self.fit.to_dict(),
                "outliers": [{"frame": self.frames[i], "residual_mm": float(after[i])} for i in self.fit.outliers],
                "rejected": [{"frame": f, "reason": r} for f, r in self.rejected],
                "frames": [{"frame": f, "raw_mm": float(raw), "true_mm": float(true)}
                           for f, raw, true in zip(self.frames, self.fit.raw, self.fit.true)]}


def correction_from_series(frames: Iterable[tuple[str, Callable[[], np.ndarray], float]], camera: Camera,
                           model: VehicleModel,
                           position: str, *, min_samples: int = 100, count: int | None = None,
                           progress: Progress = None, settings: Settings | None = None) -> SeriesCorrection:
    """Measure each (name, load, true height) with the default pipeline (`settings`: the hub
    localiser the workers measure with) and fit H = k1 H_raw + b.

    `load()` returns the frame (ValueError: unreadable, the frame is rejected), so a caller can
    read frames one at a time. The fit uses the raw heights: whatever correction `camera`
    carries is replaced, not compounded."""
    report = progress or (lambda fraction, message: None)
    prepared = prepare_camera(camera)
    names, raw, true, rejected = [], [], [], []
    for k, (name, load, true_mm) in enumerate(frames):
        report(k / count if count else 0.0, f"measuring {name}")
        try:
            image = load()
        except ValueError as exc:
            rejected.append((name, f"unreadable_image: {exc}"))
            continue
        result = measure_frame(image, prepared, model, position, settings)
        if result.ok:
            names.append(name)
            raw.append(result.arch_height_raw_mm)
            true.append(true_mm)
        else:
            rejected.append((name, f"{result.reason}: {result.detail}"))
    report(1.0, f"fitting {len(raw)} samples")
    return SeriesCorrection(fit_correction(raw, true, min_samples=min_samples), names, rejected)


# ------------------------------------------------------------------------------------------------
# station.json
def merge_into_station(doc: dict | None, position: str, fields: dict, station_id: str = "EOL-1") -> dict:
    """A station.json document with one camera's `fields` (station_fields() of a result) set and
    everything else kept; None starts a new station. The result is validated as a whole."""
    merged = copy.deepcopy(doc) if doc is not None else {
        "format": STATION_FORMAT, "station_id": station_id, "cameras": {}}
    if not isinstance(merged, dict) or not isinstance(merged.get("cameras", {}), dict):
        raise CalibrationError("station: expected an object with 'cameras'")
    cameras = merged.setdefault("cameras", {})
    camera = cameras.setdefault(position, {})
    if not isinstance(camera, dict):
        raise CalibrationError(f"cameras.{position}: expected an object")
    camera.update(copy.deepcopy(fields))
    missing = [key for key in ("image_size", "K", "dist", "R", "t") if key not in camera]
    if missing:
        raise CalibrationError(f"cameras.{position}: a new camera needs {', '.join(missing)} too "
                               "(calibrate intrinsics and extrinsics first)")
    try:
        parse_station(merged)
    except ConfigError as exc:
        raise CalibrationError(str(exc)) from None
    return merged
