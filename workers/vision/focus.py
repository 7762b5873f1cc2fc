"""Which of a burst of frames is the sharpest: a focus score that sensor noise does not drive.

The paper's Laplacian variance (paper.laplacian_variance) on a raw frame is mostly sensor noise, so
a noisy frame would beat a steady one. Here the frame is first reduced 4x (pyrDown averages the
noise away, edges of a few pixels survive), then scored by the mean squared Sobel gradient
(Tenengrad): a smear or defocus lowers it, so does a dark (under-lit) frame.
"""

from __future__ import annotations

import cv2
import numpy as np

from workers.vision.pipeline import to_grey


def focus_score(image: np.ndarray) -> float:
    grey = to_grey(image)
    small = cv2.pyrDown(cv2.pyrDown(grey.astype(np.float32)))
    gx = cv2.Sobel(small, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(small, cv2.CV_32F, 0, 1, ksize=3)
    return float(np.mean(gx * gx + gy * gy))
