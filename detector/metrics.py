"""Detection metrics on one class: AP at an IoU threshold (COCO's 101-point interpolation),
mAP@0.5:0.95, recall at an operating score, and the box-centre error of the matched boxes."""

from __future__ import annotations

import numpy as np

from workers.vision.detector import box_iou

COCO_IOUS = np.linspace(0.5, 0.95, 10)


def json_safe(values: dict) -> dict:
    """NaN (nothing to measure, e.g. no box found) as null: strict JSON has no NaN."""
    return {k: None if isinstance(v, float) and not np.isfinite(v) else v for k, v in values.items()}


def match(pred: np.ndarray, scores: np.ndarray, truth: np.ndarray, iou: float) -> tuple[np.ndarray, np.ndarray]:
    """Greedy matching of one image's predictions, best score first: (true positive per
    prediction, index of the truth it matched or -1)."""
    order = np.argsort(-scores, kind="stable")
    tp = np.zeros(len(pred), bool)
    matched = np.full(len(pred), -1)
    if len(truth) == 0 or len(pred) == 0:
        return tp, matched
    ious = box_iou(pred, truth)
    taken = np.zeros(len(truth), bool)
    for i in order:
        cand = np.where(taken, -1.0, ious[i])
        j = int(np.argmax(cand))
        if cand[j] >= iou:
            tp[i], matched[i], taken[j] = True, j, True
    return tp, matched


def average_precision(preds: list[tuple[np.ndarray, np.ndarray]], truths: list[np.ndarray], iou: float) -> float:
    """preds: per image (boxes (K, 4), scores (K,)); truths: per image boxes (N, 4)."""
    n_truth = sum(len(t) for t in truths)
    if n_truth == 0:
        return float("nan")
    all_scores, all_tp = [], []
    for (boxes, scores), truth in zip(preds, truths):
        tp, _ = match(boxes, scores, truth, iou)
        all_scores.append(scores)
        all_tp.append(tp)
    scores = np.concatenate(all_scores) if all_scores else np.zeros(0)
    tp = np.concatenate(all_tp) if all_tp else np.zeros(0, bool)
    if len(scores) == 0:
        return 0.0
    order = np.argsort(-scores, kind="stable")
    tp = tp[order]
    cum_tp = np.cumsum(tp)
    recall = cum_tp / n_truth
    precision = cum_tp / np.arange(1, len(tp) + 1)
    # precision envelope, then sampled at 101 recall levels (COCO)
    precision = np.maximum.accumulate(precision[::-1])[::-1]
    levels = np.linspace(0.0, 1.0, 101)
    idx = np.searchsorted(recall, levels, side="left")
    sampled = np.where(idx < len(precision), precision[np.minimum(idx, len(precision) - 1)], 0.0)
    return float(sampled.mean())


def detection_report(preds: list[tuple[np.ndarray, np.ndarray]], truths: list[np.ndarray], min_score: float) -> dict:
    """mAP@0.5, mAP@0.5:0.95, recall and misses at min_score (IoU 0.5), and the mean/max
    distance between matched box centres (in the boxes' pixels) and their mean IoU."""
    n_truth = sum(len(t) for t in truths)
    found, errors, ious, false_pos = 0, [], [], 0
    for (boxes, scores), truth in zip(preds, truths):
        keep = scores >= min_score
        tp, matched = match(boxes[keep], scores[keep], truth, 0.5)
        found += int(tp.sum())
        false_pos += int((~tp).sum())
        for b, j in zip(boxes[keep][tp], matched[tp]):
            t = truth[j]
            errors.append(np.hypot((b[0] + b[2] - t[0] - t[2]) / 2, (b[1] + b[3] - t[1] - t[3]) / 2))
            ious.append(float(box_iou(b, t)[0, 0]))
    aps = [average_precision(preds, truths, t) for t in COCO_IOUS]
    return {
        "map50": aps[0],
        "map50_95": float(np.mean(aps)),
        "recall": found / n_truth if n_truth else float("nan"),
        "misses": n_truth - found,
        "false_positives": false_pos,
        "center_error_px": float(np.mean(errors)) if errors else float("nan"),
        "center_error_max_px": float(np.max(errors)) if errors else float("nan"),
        "mean_iou": float(np.mean(ious)) if ious else float("nan"),  # of the boxes found
        "n_boxes": n_truth,
    }
