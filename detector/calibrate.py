"""The box calibration of an exported hub detector: the mean signed error of each box side on
labelled frames, written into the ONNX file's metadata, where HubDetector reads it and
subtracts it from every box it finds.

Fit it on the model's own training and validation frames, never on frames it is tested on.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from detector.data import LabelledImage, read_grey
from detector.metrics import match
from workers.vision.detector import BOX_OFFSETS_KEY, MIN_SCORE, HubDetector, letterbox_for


def fit_box_offsets(detector: HubDetector, items: list[LabelledImage], min_score: float = MIN_SCORE,
                    progress: bool = False) -> tuple[np.ndarray, int]:
    """Mean signed error (found - labelled) of each box side, x0 y0 x1 y1 in input px, over the
    boxes found (score >= min_score, IoU >= 0.5) without any offsets; and how many there were."""
    from tqdm import tqdm

    raw = HubDetector(detector.session)
    errors = []
    for item in tqdm(items, desc="calibrating", unit="image", disable=not progress):
        grey = read_grey(item.image)
        boxes, scores = raw.detect(grey)
        keep = scores >= min_score
        tp, matched = match(boxes[keep], scores[keep], item.boxes, 0.5)
        _, lb = letterbox_for(grey.shape)  # the scaling detect() used, without resizing again
        for found, j in zip(boxes[keep][tp], matched[tp]):
            errors.append(lb.to_input(found) - lb.to_input(item.boxes[j]))
    if not errors:
        raise ValueError("no box found to calibrate on")
    return np.mean(errors, axis=0), len(errors)


def write_box_offsets(model: Path, out: Path, offsets: np.ndarray) -> Path:
    """A copy of the ONNX model (out may be model itself) with the offsets in its metadata."""
    import onnx

    proto = onnx.load(str(model))
    kept = [p for p in proto.metadata_props if p.key != BOX_OFFSETS_KEY]
    del proto.metadata_props[:]
    proto.metadata_props.extend(kept)
    proto.metadata_props.add(key=BOX_OFFSETS_KEY, value=json.dumps([round(float(v), 4) for v in offsets]))
    out.parent.mkdir(parents=True, exist_ok=True)
    onnx.save(proto, str(out))
    return out
