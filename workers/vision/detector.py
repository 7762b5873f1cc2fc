"""The learned hub detector at inference: an ONNX model run by onnxruntime, no torch.

The network (trained by `wheelarch detector train`, detector/) sees the frame letterboxed to a
small grey input and answers, per cell of a stride-8 grid, a rim-centre score and a box. Here
those maps become boxes in full-resolution pixels (peaks, a score-weighted box around each
peak, NMS), and the best plausible box becomes a circle on the reference plane Y = 0: the
HubEstimate the rim stage refines. When the detector is unsure (low score, a box that is no
rim of the recipe's size where a hub can be), the fallback localiser answers instead, and the
estimate says which one did.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import cv2
import numpy as np

from workers.vision.geometry import Camera
from workers.vision.hub import (HUB_X_RANGE_MM, HUB_Z_RANGE_MM, HubEstimate, HubLocaliser, RectifiedView,
                                plane_radius_range_mm)

INPUT_WIDTH, INPUT_HEIGHT = 320, 240  # the network's grey input (a 2048 x 1536 frame scaled by 1/6.4)
STRIDE = 8
MIN_SCORE = 0.5  # below this the detector is "unsure" and the fallback answers
PEAK_SCORE = 0.05  # lowest peak reported (evaluation ranks these for mAP)
NMS_IOU = 0.5
BOX_OFFSETS_KEY = "box_offsets_px"  # ONNX metadata: the model's mean box-side error, x0 y0 x1 y1 input px
# plausibility of a box as the recipe's rim: fitted radius on Y = 0 within the plane-offset
# range of the recipe's radius, +-6 %; the box a circle's to a few % of its size
RADIUS_TOLERANCE = 0.06
MAX_BOX_MISFIT = 0.04


@dataclass(frozen=True)
class Letterbox:
    """How a frame was scaled into the network input: input = scale * (full + 0.5) - 0.5 per axis
    (the two differ by the rounding of the scaled size)."""

    scale_x: float
    scale_y: float

    def _scales(self, n: int) -> np.ndarray:
        return np.resize([self.scale_x, self.scale_y], n)

    def to_full(self, points: np.ndarray) -> np.ndarray:
        """x, y, (x, y ...) along the last axis, input px -> full-resolution px."""
        points = np.asarray(points, np.float64)
        return (points + 0.5) / self._scales(points.shape[-1]) - 0.5

    def to_input(self, points: np.ndarray) -> np.ndarray:
        points = np.asarray(points, np.float64)
        return (points + 0.5) * self._scales(points.shape[-1]) - 0.5


def letterbox_for(shape: tuple[int, ...], width: int = INPUT_WIDTH,
                  height: int = INPUT_HEIGHT) -> tuple[tuple[int, int], Letterbox]:
    """The scaled size (w, h) of a frame of this shape inside the input, and its scaling."""
    h, w = shape[:2]
    scale = min(width / w, height / h)
    size = (max(1, round(w * scale)), max(1, round(h * scale)))
    return size, Letterbox(size[0] / w, size[1] / h)


def letterbox(grey: np.ndarray, width: int = INPUT_WIDTH, height: int = INPUT_HEIGHT) -> tuple[np.ndarray, Letterbox]:
    """Grey frame -> (height, width) uint8 input, scaled to fit, padded with black right/below."""
    size, lb = letterbox_for(grey.shape, width, height)
    small = grey
    # halvings first: OpenCV's area resize by exactly 2 is ~20x faster than one by 6.4, and
    # the composite keeps the pixel-area mapping input = scale * (full + 0.5) - 0.5
    while small.shape[1] >= 2 * size[0] and small.shape[0] >= 2 * size[1] and small.shape[1] % 2 == 0 \
            and small.shape[0] % 2 == 0:
        small = cv2.resize(small, (small.shape[1] // 2, small.shape[0] // 2), interpolation=cv2.INTER_AREA)
    small = cv2.resize(small, size, interpolation=cv2.INTER_AREA)
    out = np.zeros((height, width), np.uint8)
    out[: size[1], : size[0]] = small
    return out, lb


def box_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of boxes a (N, 4) against b (M, 4), corners x0 y0 x1 y1 -> (N, M)."""
    a = np.asarray(a, np.float64).reshape(-1, 4)
    b = np.asarray(b, np.float64).reshape(-1, 4)
    x0 = np.maximum(a[:, None, 0], b[None, :, 0])
    y0 = np.maximum(a[:, None, 1], b[None, :, 1])
    x1 = np.minimum(a[:, None, 2], b[None, :, 2])
    y1 = np.minimum(a[:, None, 3], b[None, :, 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return inter / np.maximum(area_a[:, None] + area_b[None, :] - inter, 1e-12)


def nms(boxes: np.ndarray, scores: np.ndarray, iou: float = NMS_IOU) -> np.ndarray:
    """Indices of the boxes kept, best score first; a box overlapping a kept one by > iou goes."""
    order = np.argsort(-np.asarray(scores), kind="stable")
    keep: list[int] = []
    for i in order:
        if not keep or box_iou(boxes[i], boxes[keep]).max() <= iou:
            keep.append(int(i))
    return np.array(keep, dtype=np.intp)


def unmirror(heatmap: np.ndarray, boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Maps of the mirrored input -> the same maps on the frame's grid: the mirror's cell column
    c is the frame's column W - 1 - c exactly (the input width is a multiple of the stride),
    and each box's x0 and x1 swap and mirror."""
    heatmap, boxes = heatmap[:, ::-1], boxes[:, :, ::-1]
    return heatmap, np.stack([INPUT_WIDTH - 1 - boxes[2], boxes[1], INPUT_WIDTH - 1 - boxes[0], boxes[3]])


def decode(heatmap: np.ndarray, boxes: np.ndarray, min_peak: float = PEAK_SCORE) -> tuple[np.ndarray, np.ndarray]:
    """Network maps -> (boxes (K, 4) in input pixels, scores (K,)), best first.

    heatmap (H, W): rim-centre score per cell; boxes (4, H, W): each cell's box, x0 y0 x1 y1.
    Several views of the same input on one grid (the frame and its mirror, unmirrored) may be
    given stacked: heatmap (V, H, W), boxes (V, 4, H, W).
    Each local maximum of the views' mean score is one candidate. Its box is the score-weighted mean
    of every view's boxes of the 3 x 3 cells around it that agree with the peak cell's (IoU > 0.6):
    the box loss trains the cells within ~1.8 cells of the rim's centre, and the boxes of cells
    two or more out are biased by 4 input px and more. Its score is the mean of each view's
    best score in those cells, as a view's own peak may lie one cell over (an oblique rim).
    """
    heatmap = np.asarray(heatmap, np.float64).reshape(-1, *np.shape(heatmap)[-2:])
    boxes = np.asarray(boxes, np.float64).reshape(-1, 4, *heatmap.shape[-2:])
    score = heatmap.mean(axis=0).astype(np.float32)  # float32 as cv2.dilate's, so a peak equals its dilation
    h, w = score.shape
    dilated = cv2.dilate(score, np.ones((3, 3), np.uint8))
    # a candidate's score (below) is at most V times its mean score: none above min_peak is missed
    peaks = np.argwhere((score >= dilated) & (score >= min_peak / len(heatmap)))
    out_boxes, out_scores = [], []
    for r, c in peaks:
        r0, r1, c0, c1 = max(r - 1, 0), min(r + 2, h), max(c - 1, 0), min(c + 2, w)
        cand = boxes[:, :, r0:r1, c0:c1].transpose(0, 2, 3, 1).reshape(-1, 4)
        weight = heatmap[:, r0:r1, c0:c1].reshape(-1)
        # agreement with the peak cell's box of the view that scores it highest: that cell is
        # always in (its score is > 0), so the mean is defined
        peak_box = boxes[np.argmax(heatmap[:, r, c]), :, r, c]
        weight = weight * (box_iou(peak_box, cand)[0] > 0.6)
        out_boxes.append((cand * weight[:, None]).sum(axis=0) / weight.sum())
        out_scores.append(float(heatmap[:, r0:r1, c0:c1].max(axis=(1, 2)).mean()))
    box_array, score_array = np.array(out_boxes).reshape(-1, 4), np.array(out_scores)
    found = score_array >= min_peak
    box_array, score_array = box_array[found], score_array[found]
    if not len(box_array):
        return np.zeros((0, 4)), np.zeros(0)
    keep = nms(box_array, score_array)
    return box_array[keep], score_array[keep]


class HubDetector:
    """An onnxruntime session of the hub detector: frame -> boxes in full-resolution pixels.

    box_offsets: the model's mean signed error of each box side (x0 y0 x1 y1, input px), fitted
    on its training frames (`wheelarch detector calibrate`) and subtracted from every box.
    """

    def __init__(self, session, box_offsets=(0.0, 0.0, 0.0, 0.0)) -> None:
        self.session = session
        self.input_name = session.get_inputs()[0].name
        self.box_offsets = np.asarray(box_offsets, np.float64).reshape(4)

    @classmethod
    def from_bytes(cls, model: bytes) -> HubDetector:
        import onnxruntime as ort

        options = ort.SessionOptions()
        # one worker core per frame: the station's throughput comes from parallel workers
        options.intra_op_num_threads = 1
        options.inter_op_num_threads = 1
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        session = ort.InferenceSession(model, options, providers=["CPUExecutionProvider"])
        offsets = session.get_modelmeta().custom_metadata_map.get(BOX_OFFSETS_KEY)
        return cls(session, json.loads(offsets) if offsets else (0.0, 0.0, 0.0, 0.0))

    def detect(self, grey: np.ndarray, min_peak: float = PEAK_SCORE, mirror: bool = True,
               one_rim: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Boxes (K, 4) in full-resolution pixels and their scores, best first.

        The frame and its mirror image go through the network together; the mirror's maps,
        flipped back onto the frame's grid, are decoded with the frame's as a second view,
        which halves the network's left/right bias for one more pass (mirror=False: the frame alone).
        one_rim (the frame holds one wheel) changes nothing for one model; a CascadeDetector
        skips its second model then.
        """
        return self.detect_input(*letterbox(grey), min_peak, mirror)

    def detect_input(self, small: np.ndarray, lb: Letterbox, min_peak: float = PEAK_SCORE,
                     mirror: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """detect() of a frame already letterboxed (small, lb = letterbox(grey))."""
        batch = np.stack([small, small[:, ::-1]] if mirror else [small])[:, None].astype(np.float32) / 255.0
        heatmap, boxes = self.session.run(None, {self.input_name: batch})
        if mirror:
            mirror_heatmap, mirror_boxes = unmirror(heatmap[1, 0], boxes[1])
            views = np.stack([heatmap[0, 0], mirror_heatmap]), np.stack([boxes[0], mirror_boxes])
        else:
            views = heatmap[0, 0], boxes[0]
        found, scores = decode(*views, min_peak)
        return lb.to_full(found - self.box_offsets), scores


class CascadeDetector:
    """Two models on every frame: `first` (the twin-accurate one, frame and mirror image) and
    `second` (a model tuned on real photographs, the frame alone: one network pass more).

    The first model's boxes that score `switch` or more come first, as it alone gives them; then
    the other boxes of both, best first, without those overlapping one of the first model's sure
    boxes (IoU > OVERLAP_IOU: the same rim) and non-maximum-suppressed among themselves. A frame
    the first model is sure of keeps its answer (the localiser takes the first plausible box); a
    rim it is unsure of, or misses, is the second model's to find.
    """

    OVERLAP_IOU = 0.3

    def __init__(self, first: HubDetector, second: HubDetector, switch: float = MIN_SCORE,
                 second_mirror: bool = False) -> None:
        self.first, self.second, self.switch, self.second_mirror = first, second, switch, second_mirror

    def detect(self, grey: np.ndarray, min_peak: float = PEAK_SCORE,
               one_rim: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Boxes (K, 4) in full-resolution pixels and their scores: the first model's sure boxes
        first (best first), then the rest, best first. one_rim (a station frame, one wheel: the
        localiser's call): where the first model has a sure box, its boxes alone, and the second
        model does not run."""
        peak = min(min_peak, PEAK_SCORE)
        small, lb = letterbox(grey)  # once for both models
        boxes1, scores1 = self.first.detect_input(small, lb, peak)
        if one_rim and len(scores1) and scores1[0] >= self.switch:
            keep = scores1 >= min_peak
            return boxes1[keep], scores1[keep]
        boxes2, scores2 = self.second.detect_input(small, lb, peak, mirror=self.second_mirror)
        sure = scores1 >= self.switch
        rest_boxes = np.concatenate([boxes1[~sure], boxes2]).reshape(-1, 4)
        rest_scores = np.concatenate([scores1[~sure], scores2])
        if sure.any() and len(rest_boxes):
            apart = box_iou(boxes1[sure], rest_boxes).reshape(int(sure.sum()), -1).max(axis=0) <= self.OVERLAP_IOU
            rest_boxes, rest_scores = rest_boxes[apart], rest_scores[apart]
        if len(rest_boxes):
            keep = nms(rest_boxes, rest_scores)
            rest_boxes, rest_scores = rest_boxes[keep], rest_scores[keep]
        boxes = np.concatenate([boxes1[sure], rest_boxes]).reshape(-1, 4)
        scores = np.concatenate([scores1[sure], rest_scores])
        keep = scores >= min_peak
        return boxes[keep], scores[keep]


def circle_box(camera: Camera, x_mm: float, z_mm: float, radius_mm: float, plane_y: float = 0.0) -> np.ndarray:
    """Pixel box x0 y0 x1 y1 of the circle (x, plane_y, z), radius r, parallel to the wheel plane."""
    return circle_boxes(camera, np.array([[x_mm, z_mm, radius_mm]]), plane_y)[0]


def circle_boxes(camera: Camera, circles: np.ndarray, plane_y: float = 0.0) -> np.ndarray:
    """circle_box for circles (K, 3) of (x, z, r) in one projection -> boxes (K, 4).

    64 points per circle, each extreme placed by a parabola through its sample and the two
    beside it: within 0.002 px on a 350 px rim (360 plain samples are within 0.015 px)."""
    angle = np.arange(64) * (2.0 * np.pi / 64)
    x, z, r = (circles[:, k, None] for k in range(3))
    u, v = camera.project_xz(x + r * np.cos(angle), z + r * np.sin(angle), plane_y)
    rows = np.stack([u, v, -u, -v], axis=1)  # (K, 4, 64), minima: u min, v min, -(u max), -(v max)
    i = np.argmin(rows, axis=2)[..., None]
    at = np.take_along_axis(rows, i, axis=2)[..., 0]
    before = np.take_along_axis(rows, i - 1, axis=2)[..., 0]  # index -1 wraps round the circle
    after = np.take_along_axis(rows, (i + 1) % len(angle), axis=2)[..., 0]
    curvature = before - 2.0 * at + after
    offset = np.divide(0.5 * (before - after), curvature, out=np.zeros_like(at), where=curvature > 1e-12)
    low = at - 0.25 * (before - after) * offset
    return low * np.array([1.0, 1.0, -1.0, -1.0])


def box_to_plane(camera: Camera, box: np.ndarray, iterations: int = 8) -> tuple[float, float, float, float]:
    """A rim disc's pixel box -> the circle on Y = 0 whose image has that box: (x, z, r) mm and
    the largest misfit of a box edge in px.

    The box centre is not the image of the hub centre (perspective, a pitched camera, the lens),
    so the circle is solved for: Gauss-Newton on (x, z, r), four box edges, starting from the
    ray through the box centre; each step projects the circle and its three nudged copies at once.
    """
    box = np.asarray(box, np.float64)
    centre = camera.intersect_plane_y(np.array([(box[0] + box[2]) / 2, (box[1] + box[3]) / 2]), 0.0)
    probe = camera.project(np.array([[centre[0] - 50.0, 0.0, centre[2]], [centre[0] + 50.0, 0.0, centre[2]]]))
    px_per_mm = np.linalg.norm(probe[1] - probe[0]) / 100.0
    params = np.array([centre[0], centre[2], (box[2] - box[0] + box[3] - box[1]) / 4.0 / px_per_mm])
    step = 0.5
    nudges = np.vstack([np.zeros(3), step * np.eye(3)])
    for _ in range(iterations):
        boxes = circle_boxes(camera, params + nudges)
        residual = boxes[0] - box
        jac = ((boxes[1:] - boxes[0]) / step).T
        delta = np.linalg.lstsq(jac, -residual, rcond=None)[0]
        params = params + delta
        if np.abs(delta).max() < 0.01:  # mm: 1/300 px
            break
    misfit = float(np.abs(circle_box(camera, *params) - box).max())
    return float(params[0]), float(params[1]), float(params[2]), misfit


class DetectorHubLocaliser:
    """The learned detector as the pipeline's HubLocaliser, with a fallback when it is unsure."""

    name = "detector"

    def __init__(self, detector: HubDetector, fallback: HubLocaliser, min_score: float = MIN_SCORE) -> None:
        self.detector = detector
        self.fallback = fallback
        self.min_score = min_score

    def locate(self, grey: np.ndarray, camera: Camera, view: RectifiedView, rim_radius_mm: float) -> HubEstimate:
        boxes, scores = self.detector.detect(grey, min_peak=self.min_score, one_rim=True)  # one wheel a frame
        for box, score in zip(boxes, scores):
            circle = plausible_rim(camera, box, rim_radius_mm)
            if circle is not None:
                # the recipe's radius, as the classical localiser gives: the rim stage searches
                # around it over the whole wheel-plane range
                return HubEstimate(centre_x_mm=circle[0], centre_z_mm=circle[1], radius_mm=rim_radius_mm,
                                   score=float(score), localiser=self.name)
        return self.fallback.locate(grey, camera, view, rim_radius_mm)


def plausible_rim(camera: Camera, box: np.ndarray, rim_radius_mm: float) -> tuple[float, float, float] | None:
    """(x, z, r) on Y = 0 when the box is the recipe's rim where a hub can be, else None."""
    x, z, r, misfit = box_to_plane(camera, box)
    r_min, r_max = plane_radius_range_mm(camera, rim_radius_mm)
    if not r_min * (1 - RADIUS_TOLERANCE) <= r <= r_max * (1 + RADIUS_TOLERANCE):
        return None
    if misfit > MAX_BOX_MISFIT * (box[2] - box[0]):
        return None
    if not (HUB_X_RANGE_MM[0] <= x <= HUB_X_RANGE_MM[1] and HUB_Z_RANGE_MM[0] <= z <= HUB_Z_RANGE_MM[1]):
        return None
    return x, z, r
