"""Draw what the pipeline found on the frame: rim circle, lip edge, hub centre C, lip point M, H."""

from __future__ import annotations

import cv2
import numpy as np

from workers.vision.result import Measurement

RIM_COLOUR = (0, 200, 255)
LIP_COLOUR = (255, 120, 0)
POINT_COLOUR = (60, 255, 60)
REJECT_COLOUR = (40, 40, 255)


def annotate(image: np.ndarray, result: Measurement, nominal_mm: float | None = None) -> np.ndarray:
    canvas = cv2.cvtColor(image, cv2.COLOR_GRAY2BGR) if image.ndim == 2 else image.copy()
    scale = max(1, round(canvas.shape[1] / 1000))
    if result.rim_edge_px:
        pts = np.round(np.array(result.rim_edge_px) * 16).astype(np.int32)
        cv2.polylines(canvas, [pts], True, RIM_COLOUR, scale, cv2.LINE_AA, shift=4)
    if result.lip_edge_px:
        for u, v in result.lip_edge_px:
            cv2.circle(canvas, (round(u * 16), round(v * 16)), 2 * scale * 16 // 8, LIP_COLOUR, -1, cv2.LINE_AA, shift=4)
    if result.hub_center_px and result.arch_point_px:
        c = tuple(round(v * 16) for v in result.hub_center_px)
        m = tuple(round(v * 16) for v in result.arch_point_px)
        cv2.line(canvas, c, m, POINT_COLOUR, scale, cv2.LINE_AA, shift=4)
        for p, label in ((c, "C"), (m, "M")):
            cv2.drawMarker(canvas, (p[0] >> 4, p[1] >> 4), POINT_COLOUR, cv2.MARKER_CROSS, 12 * scale, scale)
            cv2.putText(canvas, label, ((p[0] >> 4) + 8 * scale, (p[1] >> 4) - 6 * scale),
                        cv2.FONT_HERSHEY_SIMPLEX, 0.6 * scale, POINT_COLOUR, scale, cv2.LINE_AA)
    if result.ok and result.arch_height_mm is not None:
        u_text = "" if result.uncertainty_mm is None else f" +- {result.uncertainty_mm:.2f}"  # Hershey fonts have no ±
        text = f"H = {result.arch_height_mm:.2f}{u_text} mm"
        if nominal_mm is not None:
            text += f"  ({result.arch_height_mm - nominal_mm:+.2f})"
        colour = POINT_COLOUR
    else:
        text = f"rejected: {result.reason}"
        colour = REJECT_COLOUR
    cv2.putText(canvas, text, (20 * scale, 40 * scale), cv2.FONT_HERSHEY_SIMPLEX, 0.9 * scale, (0, 0, 0), 4 * scale, cv2.LINE_AA)
    cv2.putText(canvas, text, (20 * scale, 40 * scale), cv2.FONT_HERSHEY_SIMPLEX, 0.9 * scale, colour, 2 * scale, cv2.LINE_AA)
    return canvas
