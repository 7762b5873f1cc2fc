"""`--method paper`: the pipeline of Ding et al., Sensors 2026, 26(1), 234, as published.

One frame of one wheel -> arch height H, by the paper's steps:

1. undistort (k1, k2, k3, p1, p2) through a remap table computed once per camera;
   grey = max(R, G, B);
2. preprocessing: multi-scale Retinex (Gaussian surrounds of 15, 80, 250 px) and CLAHE;
3. hub box: the paper runs YOLOv5s here. This project has no trained detector yet, so a
   HubLocaliser (default: the classical Hough localiser on the reference plane) STANDS IN FOR
   YOLO: its rim circle is projected into the undistorted image and that circle's bounding box,
   enlarged by 10 %, plays the YOLO box. Any localiser can be passed in (a trained detector later);
4. hub disc: MSER in the box, regions merged, holes filled (floodFill), largest component,
   minEnclosingCircle -> hub centre C and radius r (px);
5. lip: Canny (60/180, aperture 3) in an ROI above the hub, segments < 50 px dropped, the
   vertical line through C meets the lip edge at M;
6. H1 = (v_C - v_M) k with k = rim diameter / (2 r) mm/px; H2 = h0 - d with h0 the camera
   height and d = (v_C - c_y) k the hub's offset below the optical axis; H = k1 (H1 + H2) + b.

The paper's geometry is a fronto-parallel pinhole with a level optical axis, so H1 + H2 reduces
to h0 + (c_y - v_M) k: camera pitch, the lip standing proud of the rim and the hub's depth are
not modelled, and the station's linear correction (k1, b), fitted on reference cars with
`calibration.fit_linear_correction`, has to absorb them (on the twin's station, pitched ~7 deg, H_raw comes
out ~150 mm low and k1 ~ 1.0, b ~ 150 mm). That is the method's published design, kept here so
that it can be compared with the default pipeline.

Of a wheel's frames, those with a Laplacian variance above 300 are kept and their heights
averaged (`measure_wheel_paper`).

Where the paper leaves a choice open, this implementation takes these (each marked below):
- the localiser gets the undistorted grey frame (not the Retinex image, whose amplified noise in
  the dark tyre and well it is not built for), through the distortion-free camera;
- MSER regions of both polarities are merged (bright rims, and dark rims with bright gaps); a
  region is "inside the box" if it does not reach the box edge; the merged, filled mask gets a
  5 px opening before minEnclosingCircle (noise spurs of 1-2 px would otherwise set the circle);
- the disc is rejected (`rim_edge_incomplete`) unless its radius is within 2 % of the recipe's
  rim as imaged at the detected hub: a hubcap, a dark rim's inner face or a box that cuts the rim
  would otherwise give a wrong k, hence a wrong height, without any sign of failure;
- Canny gets Canny's own Gaussian smoothing (sigma 1.4) first; cv2.Canny leaves it to the caller;
- the lip rule on the column through C: see `canny_lip`;
- the Laplacian variance is taken on the preprocessed image: see `laplacian_variance`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import cv2
import numpy as np

from workers.vision.config import VehicleModel
from workers.vision.geometry import Camera
from workers.vision.hub import ClassicalHubLocaliser, HubEstimate, HubLocaliser, RectifiedView, rectified_view
from workers.vision.result import Measurement, Rejected, rejected
from workers.vision.pipeline import to_grey

# --- the paper's parameters ---------------------------------------------------------------
RETINEX_SIGMAS_PX = (15.0, 80.0, 250.0)
RETINEX_DOWNSCALE = 4  # surrounds are blurred on a 1/4-size copy: they are smooth anyway
CLAHE_CLIP = 2.0
CLAHE_TILES = (8, 8)
YOLO_BOX_ENLARGE = 1.10
CANNY_LOW, CANNY_HIGH, CANNY_APERTURE = 60, 180, 3
CANNY_SMOOTH_SIGMA_PX = 1.4  # Canny's own first step (cv2.Canny leaves it to the caller)
MIN_SEGMENT_PX = 50
LAPLACIAN_MIN_VARIANCE = 300.0

# --- this implementation's choices where the paper gives no number -------------------------
MSER_DELTA = 5
MSER_MIN_AREA_FRACTION = 0.002  # of the box area: drops specks
MSER_MAX_AREA_FRACTION = 0.95  # of the box area: the disc may fill most of the box
MSER_OPEN_PX = 5  # opening of the merged mask: the 1-2 px noise spurs would set the enclosing circle
RIM_RADIUS_TOLERANCE = 0.02  # MSER circle vs the recipe rim as imaged at the detected hub: 2 % (~7 px)
LIP_HALF_WIDTH_PX = 250  # Canny ROI: columns C.u +- this
LIP_SEARCH_ABOVE_NOMINAL_MM = 150.0
LIP_MIN_SPAN_FRACTION = 0.25  # of the ROI width: the arch contour runs across the ROI
LIP_COLUMN_SLACK_PX = 6  # a lip segment broken at the column still counts if it ends this close
LIP_LINK_PX = 1  # edge pieces this close are one segment
POLARITY_OFFSET_PX = (2, 7)  # rows above/below a crossing compared for its polarity
DARK_P99_DN = 25.0


@dataclass(frozen=True)
class PaperPrepared:
    """What the paper method precomputes once per camera; the caller keeps it."""

    camera: Camera
    map1: np.ndarray  # cv2.initUndistortRectifyMap, newCameraMatrix = K (fixed-point maps)
    map2: np.ndarray
    ideal_camera: Camera  # the undistorted image's camera: same K, R, t, no distortion
    view: RectifiedView  # rectified_view(ideal_camera): the hub localiser's lookup into the undistorted image
    correction: tuple[float, float] | None = None  # (k1, b) for this method; None: the station's

    def correct(self, raw_height_mm: float) -> float:
        if self.correction is None:
            return self.camera.correct(raw_height_mm)
        k1, b = self.correction
        return k1 * raw_height_mm + b


def prepare_paper(camera: Camera, correction: tuple[float, float] | None = None) -> PaperPrepared:
    """Remap tables and the localiser's view for one camera.

    `correction` (k1, b), from `calibration.fit_linear_correction` on reference cars, replaces the station's
    for this method: the paper's raw height is ~150 mm off on a pitched camera, the default
    pipeline's is not, so one station correction cannot serve both.
    """
    size = (camera.width, camera.height)
    # CV_16SC2 maps: OpenCV's fast fixed-point remap (1/32 px), what a production remap uses.
    map1, map2 = cv2.initUndistortRectifyMap(camera.K, camera.dist, None, camera.K, size, cv2.CV_16SC2)
    ideal = Camera(image_size=camera.image_size, K=camera.K, dist=np.zeros(5), R=camera.R, t=camera.t,
                   correction_k1=camera.correction_k1, correction_b=camera.correction_b)
    own = None if correction is None else (float(correction[0]), float(correction[1]))
    return PaperPrepared(camera=camera, map1=map1, map2=map2, ideal_camera=ideal, view=rectified_view(ideal),
                         correction=own)


# --- stage 1 and 2: grey, undistortion, preprocessing ---------------------------------------
def undistort(grey: np.ndarray, prepared: PaperPrepared) -> np.ndarray:
    # Grey first, then one remap: max(B, G, R) is per pixel, so the order changes nothing that
    # matters and saves two remaps.
    return cv2.remap(grey, prepared.map1, prepared.map2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)


def retinex_clahe(grey: np.ndarray) -> np.ndarray:
    """Multi-scale Retinex (mean of log I - log(G_sigma * I)), normalised to 0..255, then CLAHE."""
    h, w = grey.shape
    image = grey.astype(np.float32) + 1.0
    log_image = cv2.log(image)
    small = cv2.resize(image, (w // RETINEX_DOWNSCALE, h // RETINEX_DOWNSCALE), interpolation=cv2.INTER_AREA)
    msr = np.zeros_like(log_image)
    for sigma in RETINEX_SIGMAS_PX:
        surround = cv2.GaussianBlur(small, (0, 0), sigma / RETINEX_DOWNSCALE, borderType=cv2.BORDER_REFLECT)
        surround = cv2.resize(surround, (w, h), interpolation=cv2.INTER_LINEAR)
        msr += log_image - cv2.log(surround)
    msr /= len(RETINEX_SIGMAS_PX)
    normalised = cv2.normalize(msr, None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    clahe = cv2.createCLAHE(clipLimit=CLAHE_CLIP, tileGridSize=CLAHE_TILES)
    return clahe.apply(normalised)


# --- stage 3: the hub box (YOLOv5s stand-in) ------------------------------------------------
def projected_rim(estimate: HubEstimate, ideal: Camera) -> np.ndarray:
    """The localiser's rim circle (on Y = 0) as points (180, 2) of the undistorted image."""
    theta = np.linspace(0.0, 2.0 * np.pi, 180, endpoint=False)
    pts = np.stack([
        estimate.centre_x_mm + estimate.radius_mm * np.cos(theta),
        np.zeros_like(theta),
        estimate.centre_z_mm + estimate.radius_mm * np.sin(theta),
    ], axis=1)
    return ideal.project(pts)


def hub_box(rim_px: np.ndarray, width: int, height: int) -> tuple[int, int, int, int]:
    """The box (x0, y0, x1, y1) a YOLO detector would give: the rim's extent enlarged by 10 %."""
    lo, hi = rim_px.min(axis=0), rim_px.max(axis=0)
    centre, half = (lo + hi) / 2.0, (hi - lo) / 2.0 * YOLO_BOX_ENLARGE
    x0, y0 = np.floor(centre - half).astype(int)
    x1, y1 = np.ceil(centre + half).astype(int) + 1
    x0, y0 = max(int(x0), 0), max(int(y0), 0)
    x1, y1 = min(int(x1), width), min(int(y1), height)
    if x1 - x0 < 32 or y1 - y0 < 32:
        raise Rejected("no_hub_found", "the hub box falls outside the image")
    return x0, y0, x1, y1


# --- stage 4: hub disc by MSER ------------------------------------------------------------
@dataclass(frozen=True)
class HubDisc:
    centre: tuple[float, float]  # (u, v) in the undistorted image
    radius_px: float
    regions: int  # MSER regions merged into the disc
    mask_area_px: int


def mser_hub_disc(pre: np.ndarray, box: tuple[int, int, int, int], expected_radius_px: float) -> HubDisc:
    x0, y0, x1, y1 = box
    roi = np.ascontiguousarray(pre[y0:y1, x0:x1])
    area = roi.shape[0] * roi.shape[1]
    create_mser = cv2.MSER_create  # type: ignore[attr-defined]  # OpenCV's stubs lack it
    mser = create_mser(delta=MSER_DELTA, min_area=max(int(MSER_MIN_AREA_FRACTION * area), 30),
                       max_area=int(MSER_MAX_AREA_FRACTION * area))
    regions, boxes = mser.detectRegions(roi)
    mask = np.zeros(roi.shape, np.uint8)
    kept = 0
    h, w = roi.shape
    for pts, (bx, by, bw, bh) in zip(regions, boxes):
        # "inside the box": regions cut by the box edge are the tyre, the wheel well or the body
        # (MSER leaves the outermost pixel row out, so a region reaching the edge starts at 1)
        if bx <= 1 or by <= 1 or bx + bw >= w - 1 or by + bh >= h - 1:
            continue
        mask[pts[:, 1], pts[:, 0]] = 255
        kept += 1
    if kept == 0:
        raise Rejected("mser_no_region", f"MSER found {len(regions)} regions, none inside the hub box")
    # fill holes: flood the background from the border of a padded copy; what it cannot reach is hole
    padded = cv2.copyMakeBorder(mask, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=0)
    flooded = padded.copy()
    cv2.floodFill(flooded, None, (0, 0), 255)
    filled = padded | cv2.bitwise_not(flooded)
    filled = filled[1:-1, 1:-1]
    if MSER_OPEN_PX > 1:
        kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (MSER_OPEN_PX, MSER_OPEN_PX))
        filled = cv2.morphologyEx(filled, cv2.MORPH_OPEN, kernel)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(filled, connectivity=8)
    if n < 2:
        raise Rejected("mser_no_region", "the merged MSER mask is empty")
    largest = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    component = (labels == largest).astype(np.uint8)
    contours, _ = cv2.findContours(component, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    (cu, cv), radius = cv2.minEnclosingCircle(np.vstack(contours))
    if abs(radius - expected_radius_px) > RIM_RADIUS_TOLERANCE * expected_radius_px:
        raise Rejected(
            "rim_edge_incomplete",
            f"MSER hub disc radius {radius:.0f} px, the detector's rim is {expected_radius_px:.0f} px",
        )
    return HubDisc(centre=(cu + x0, cv + y0), radius_px=float(radius), regions=kept,
                   mask_area_px=int(stats[largest, cv2.CC_STAT_AREA]))


# --- stage 5: the lip point M -------------------------------------------------------------
@dataclass(frozen=True)
class LipPoint:
    v: float  # row of M in the undistorted image (column: round(C.u))
    u: int
    segments: int  # Canny segments that survived the length filter
    contrast: float  # grey step across M (above minus below), preprocessed image
    edge_px: np.ndarray  # (N, 2) undistorted pixels of the chosen segment


def canny_lip(pre: np.ndarray, disc: HubDisc, top_row: int) -> LipPoint:
    """Walk up the column through C from the rim top; M is where it first meets the lip edge.

    The paper says only that the vertical through C meets the lip edge. The rule here:
    - segments are Canny's edge pixels linked across 1 px gaps (noise splits a faint lip's
      contour where it steps by 2 px); those < 50 px are dropped, as in the paper;
    - a candidate crosses the column above the rim top (or ends within 6 px of it) and runs
      across at least a quarter of the ROI's width as a line, one pixel per column (the arch
      contour crosses the whole ROI; tyre lettering, tread marks and noise in the dark well do
      not, even when linked into one segment);
    - lowest first, the first candidate that is a dark-to-bright step going up (the wheel well
      below, the body above) is the lip: that skips the tyre's outer edge (bright below).
    M's row is the mean of the segment's pixel rows in that column (interpolated across a gap,
    or extrapolated along the segment's last 20 px).
    """
    h_img, w_img = pre.shape
    uc = round(disc.centre[0])
    rim_top = int(np.floor(disc.centre[1] - disc.radius_px))
    x0, x1 = max(uc - LIP_HALF_WIDTH_PX, 0), min(uc + LIP_HALF_WIDTH_PX + 1, w_img)
    y0, y1 = max(top_row, 0), min(rim_top, h_img)
    if not (x0 <= uc < x1) or y1 - y0 < 20:
        raise Rejected("lip_out_of_view", "no room above the hub for the lip search")
    roi = cv2.GaussianBlur(pre[y0:y1, x0:x1], (0, 0), CANNY_SMOOTH_SIGMA_PX)
    edges = cv2.Canny(roi, CANNY_LOW, CANNY_HIGH, apertureSize=CANNY_APERTURE)
    if LIP_LINK_PX > 0:
        # link contour pieces that 8-connectivity splits where the edge steps by 2 px (noise does
        # that on a faint lip); lengths and rows are then counted on the edge pixels themselves
        kernel = np.ones((2 * LIP_LINK_PX + 1, 2 * LIP_LINK_PX + 1), np.uint8)
        n, labels, _, _ = cv2.connectedComponentsWithStats(cv2.dilate(edges, kernel), connectivity=8)
        labels = np.where(edges > 0, labels, 0)
        stats = _label_stats(labels, n)
    else:
        n, labels, stats, _ = cv2.connectedComponentsWithStats(edges, connectivity=8)
    long_enough = np.zeros(n, bool)
    long_enough[1:] = stats[1:, cv2.CC_STAT_AREA] >= MIN_SEGMENT_PX
    spans = long_enough & (stats[:, cv2.CC_STAT_WIDTH] >= LIP_MIN_SPAN_FRACTION * roi.shape[1])
    # the segments met by the vertical through C; Canny's hysteresis can break the lip contour
    # right at that column, so a segment ending within a few px of it still counts
    c = uc - x0
    w0, w1 = max(c - LIP_COLUMN_SLACK_PX, 0), min(c + LIP_COLUMN_SLACK_PX + 1, roi.shape[1])
    window = labels[:, w0:w1]
    candidates = [int(label) for label in np.unique(window) if spans[label] and _is_line(labels == label)]
    if not candidates:
        raise Rejected("lip_not_found", "no Canny edge of >= 50 px crosses the vertical through the hub")
    crossings = [(_row_at_column(window == label, c - w0), label) for label in candidates]
    a, b = POLARITY_OFFSET_PX
    col = roi[:, c].astype(np.float32)
    for v, label in sorted(crossings, reverse=True):  # lowest (largest row) first
        r = round(v)
        above, below = col[max(r - b, 0): max(r - a + 1, 0)], col[r + a: r + b + 1]
        if above.size == 0 or below.size == 0:
            continue
        contrast = float(np.mean(above) - np.mean(below))
        if contrast > 0:
            ys, xs = np.nonzero(labels == label)
            return LipPoint(v=v + y0, u=uc, segments=int(long_enough.sum()), contrast=contrast,
                            edge_px=np.stack([xs + x0, ys + y0], axis=1).astype(np.float64))
    raise Rejected("lip_not_found", "no dark-to-bright edge above the tyre on the vertical through the hub")


def _label_stats(labels: np.ndarray, n: int) -> np.ndarray:
    """Pixel count and horizontal extent per label, laid out like connectedComponentsWithStats."""
    stats = np.zeros((n, 5), np.int64)
    ys, xs = np.nonzero(labels)
    lab = labels[ys, xs]
    stats[:, cv2.CC_STAT_AREA] = np.bincount(lab, minlength=n)
    left = np.full(n, np.iinfo(np.int64).max)
    right = np.full(n, -1)
    np.minimum.at(left, lab, xs)
    np.maximum.at(right, lab, xs)
    present = stats[:, cv2.CC_STAT_AREA] > 0
    stats[present, cv2.CC_STAT_LEFT] = left[present]
    stats[present, cv2.CC_STAT_WIDTH] = right[present] - left[present] + 1
    return stats


def _is_line(mask: np.ndarray) -> bool:
    """A contour line has one edge pixel in most of its columns; a word of tyre lettering or a
    tangle of noise, linked into one segment, has several."""
    xs = np.nonzero(mask)[1]
    per_column = np.bincount(xs)
    return float(np.median(per_column[per_column > 0])) <= 1.5


def _row_at_column(mask: np.ndarray, c: int) -> float:
    """Row where a segment (mask of a narrow window of columns) meets column c.

    The mean of its pixel rows in that column; across a gap, interpolated between the nearest
    columns it has on either side; past its end, extrapolated along its last 20 px.
    """
    ys, xs = np.nonzero(mask)
    if np.any(xs == c):
        return float(ys[xs == c].mean())
    left, right = xs[xs < c], xs[xs > c]
    if left.size and right.size:
        xl, xr = left.max(), right.min()
        vl, vr = float(ys[xs == xl].mean()), float(ys[xs == xr].mean())
        return vl + (vr - vl) * (c - xl) / (xr - xl)
    end = left.max() if left.size else right.min()
    near = np.abs(xs - end) <= 20
    if np.ptp(xs[near]) < 3:
        return float(ys[near].mean())
    slope, intercept = np.polyfit(xs[near].astype(float), ys[near].astype(float), 1)
    return float(slope * c + intercept)


# --- the frame ------------------------------------------------------------------------------
def _to_distorted(camera: Camera, u: float, v: float) -> tuple[float, float]:
    """A pixel of the undistorted image (camera matrix K) -> the same ray's pixel in the frame."""
    K = camera.K
    y = (v - K[1, 2]) / K[1, 1]
    x = (u - K[0, 2] - K[0, 1] * y) / K[0, 0]
    px = camera.normalized_to_pixels(np.array(x), np.array(y))
    return float(px[0]), float(px[1])


class _Clock:
    """Per-stage wall times in ms, like the default pipeline's timings_ms."""

    def __init__(self, timings: dict[str, float] | None = None):
        self.timings = dict(timings or {})
        self.t0 = self.t_stage = time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.timings[name] = (now - self.t_stage) * 1e3
        self.t_stage = now

    def total(self, already_ms: float = 0.0) -> dict[str, float]:
        self.timings["total"] = already_ms + (time.perf_counter() - self.t0) * 1e3
        return self.timings


@dataclass(frozen=True)
class PaperFrame:
    """A frame after stages 1-2: undistorted max-channel grey and its Retinex-CLAHE image."""

    grey: np.ndarray
    pre: np.ndarray
    timings_ms: dict[str, float]


def preprocess_frame(image: np.ndarray, prepared: PaperPrepared) -> PaperFrame:
    """Stages 1-2 (raises Rejected for a frame of the wrong size or type, or an almost black one)."""
    camera = prepared.camera
    clock = _Clock()
    if image.shape[1] != camera.width or image.shape[0] != camera.height:
        raise Rejected(
            "image_size_mismatch",
            f"frame is {image.shape[1]}x{image.shape[0]}, camera is {camera.width}x{camera.height}",
        )
    if image.dtype != np.uint8:
        raise Rejected("unreadable_image", f"expected 8-bit pixels, got {image.dtype}")
    grey = undistort(to_grey(image, max_channel=True), prepared)  # the paper's max(R, G, B)
    clock.lap("undistort")
    # Retinex stretches any frame to 0..255, so darkness has to be judged before it
    if float(np.percentile(grey[::8, ::8], 99)) < DARK_P99_DN:
        raise Rejected("too_dark", "the frame is almost black")
    pre = retinex_clahe(grey)
    clock.lap("preprocess")
    return PaperFrame(grey=grey, pre=pre, timings_ms=clock.timings)


def measure_frame_paper(
    image: np.ndarray, prepared: PaperPrepared, model: VehicleModel, position: str,
    localiser: HubLocaliser | None = None,
) -> Measurement:
    t0 = time.perf_counter()
    try:
        frame = preprocess_frame(image, prepared)
    except Rejected as exc:
        return rejected(exc.reason, exc.detail, method="paper",
                        timings_ms={"total": (time.perf_counter() - t0) * 1e3})
    return measure_preprocessed(frame, prepared, model, position, localiser)


def measure_preprocessed(
    frame: PaperFrame, prepared: PaperPrepared, model: VehicleModel, position: str,
    localiser: HubLocaliser | None = None,
) -> Measurement:
    """Stages 3-6 on a preprocessed frame."""
    localiser = localiser or ClassicalHubLocaliser()
    camera, ideal = prepared.camera, prepared.ideal_camera
    pre = frame.pre
    clock = _Clock(frame.timings_ms)
    localiser_name = None
    try:
        nominal = model.nominal_mm.get(position)
        if nominal is None:
            raise Rejected("lip_not_found", f"recipe {model.code} has no nominal height for {position}")
        rim_radius_mm = model.rim_diameter_mm / 2.0
        # YOLOv5s stand-in: the localiser sees the undistorted grey frame through the ideal camera
        # (the image it is built for; the Retinex image's amplified noise is not what it expects)
        estimate = localiser.locate(frame.grey, ideal, prepared.view, rim_radius_mm)
        localiser_name = estimate.localiser
        rim_px = projected_rim(estimate, ideal)
        box = hub_box(rim_px, camera.width, camera.height)
        clock.lap("hub")
        # the recipe's rim as imaged there: its enclosing circle is what MSER's should match
        expected_r = float(np.max(rim_px.max(axis=0) - rim_px.min(axis=0))) / 2.0
        disc = mser_hub_disc(pre, box, expected_r)
        clock.lap("mser")
        k = model.rim_diameter_mm / (2.0 * disc.radius_px)  # mm per px at the hub
        # ROI top: the row where the camera sees nominal + 150 mm above the hub's X
        top_world = np.array([estimate.centre_x_mm, 0.0, nominal + LIP_SEARCH_ABOVE_NOMINAL_MM])
        top_row = int(np.floor(ideal.project(top_world)[1]))
        if top_row < 0 and ideal.project(np.array([estimate.centre_x_mm, 0.0, nominal]))[1] < 0:
            raise Rejected("lip_out_of_view", "the nominal lip height lies above the image")
        lip = canny_lip(pre, disc, top_row)
        clock.lap("lip")
        v_c, c_y = disc.centre[1], float(camera.K[1, 2])
        h1 = (v_c - lip.v) * k  # lip above the hub
        h0 = float(camera.centre_world[2])  # camera height above the floor
        d = (v_c - c_y) * k  # hub below the optical axis: positive
        h2 = h0 - d  # hub height
        raw = h1 + h2
        height = prepared.correct(raw)
        hub_px = _to_distorted(camera, *disc.centre)
        arch_px = _to_distorted(camera, float(lip.u), lip.v)
    except Rejected as exc:
        return rejected(exc.reason, exc.detail, timings_ms=_total(clock, frame), localiser=localiser_name,
                        method="paper")
    timings = _total(clock, frame)
    theta = np.linspace(0.0, 2.0 * np.pi, 90, endpoint=False)
    rim_edge = [_to_distorted(camera, disc.centre[0] + disc.radius_px * np.cos(a),
                              disc.centre[1] + disc.radius_px * np.sin(a)) for a in theta]
    step = max(len(lip.edge_px) // 60, 1)
    lip_edge = [_to_distorted(camera, u, v) for u, v in lip.edge_px[::step]]
    return Measurement(
        status="ok",
        arch_height_mm=float(height),
        arch_height_raw_mm=float(raw),
        hub_center_px=hub_px,
        rim_radius_px=disc.radius_px,
        arch_point_px=arch_px,
        hub_center_mm=None,  # the paper's model gives the hub's height (quality h2_mm), not a 3-D point
        localiser=localiser_name,
        method="paper",
        quality={
            "k_mm_per_px": k,
            "h1_mm": h1,
            "h2_mm": h2,
            "d_mm": d,
            "mser_regions": float(disc.regions),
            "lip_segments": float(lip.segments),
            "lip_contrast": lip.contrast,
            "hub_score": estimate.score,
            "rim_radius_expected_px": expected_r,
        },
        timings_ms=timings,
        rim_edge_px=rim_edge,
        lip_edge_px=lip_edge,
    )


def _total(clock: _Clock, frame: PaperFrame) -> dict[str, float]:
    """Stage times of this call plus the preprocessing's, and their sum as total."""
    return clock.total(already_ms=sum(frame.timings_ms.values()))


# --- the wheel: frame selection by sharpness ------------------------------------------------
def laplacian_variance(pre: np.ndarray) -> float:
    """The paper's sharpness score: variance of the Laplacian, here of the preprocessed image.

    On the twin's raw frames even perfectly sharp ones score 10-250 (most of it sensor noise),
    so with the paper's threshold of 300 nothing would pass; on the Retinex-CLAHE image, the one
    the paper's pipeline measures on, sharp PNG frames score ~400-3800 and a defocus of sigma 2 px
    brings any frame below 300. The score stays noise-driven, though: sharp JPEG frames (whose
    compression removes noise) score 150-2100, so some are dropped as "blurred", and a blur of
    sigma 1 px leaves many frames above 300.
    """
    return float(cv2.Laplacian(pre, cv2.CV_64F).var())


def measure_wheel_paper(
    frames: list[np.ndarray], prepared: PaperPrepared, model: VehicleModel, position: str,
    localiser: HubLocaliser | None = None,
) -> tuple[Measurement, list[Measurement]]:
    """The paper's 3-frame rule: keep frames with Laplacian variance > 300, average their heights."""
    results: list[Measurement] = []
    for image in frames:
        t0 = time.perf_counter()
        try:
            frame = preprocess_frame(image, prepared)
        except Rejected as exc:
            results.append(rejected(exc.reason, exc.detail, method="paper",
                                    timings_ms={"total": (time.perf_counter() - t0) * 1e3}))
            continue
        t_sharp = time.perf_counter()
        sharpness = laplacian_variance(frame.pre)
        timings = {**frame.timings_ms, "sharpness": (time.perf_counter() - t_sharp) * 1e3}
        frame = PaperFrame(grey=frame.grey, pre=frame.pre, timings_ms=timings)
        if sharpness <= LAPLACIAN_MIN_VARIANCE:
            results.append(rejected(
                "blurred", f"Laplacian variance {sharpness:.0f} <= {LAPLACIAN_MIN_VARIANCE:.0f}",
                method="paper",
                quality={"laplacian_variance": sharpness},
                timings_ms={**timings, "total": (time.perf_counter() - t0) * 1e3},
            ))
            continue
        result = measure_preprocessed(frame, prepared, model, position, localiser)
        result.quality["laplacian_variance"] = sharpness
        results.append(result)
    good = [r for r in results if r.ok]
    if not good:
        reasons = sorted({str(r.reason) for r in results}) or ["no frames"]
        return rejected("no_usable_frame", "frames rejected: " + ", ".join(reasons), method="paper"), results
    sharpest = max(good, key=lambda r: r.quality["laplacian_variance"])
    combined = Measurement(**sharpest.__dict__)
    combined.arch_height_mm = float(np.mean(np.array([r.arch_height_mm for r in good], float)))
    combined.arch_height_raw_mm = float(np.mean(np.array([r.arch_height_raw_mm for r in good], float)))
    combined.quality = {**sharpest.quality, "frames_used": float(len(good)),
                        "frames_total": float(len(frames))}
    combined.timings_ms = {"total": float(sum(r.timings_ms.get("total", 0.0) for r in results))}
    return combined, results

