"""The two measuring methods behind one call, so CLI, benchmarks and workers treat them alike."""

from __future__ import annotations

from typing import Any

import numpy as np

from workers.vision import paper, pipeline
from workers.vision.config import VehicleModel
from workers.vision.geometry import Camera
from workers.vision.hub import HubLocaliser
from workers.vision.result import Measurement

METHODS = ("default", "paper")


def prepare(camera: Camera, method: str = "default") -> Any:
    """Per-camera precomputation (rectification or undistortion maps); keep and reuse it."""
    if method == "paper":
        return paper.prepare_paper(camera)
    return pipeline.prepare_camera(camera)


def measure_with(method: str, image: np.ndarray, prepared: Any, model: VehicleModel, position: str,
                 localiser: HubLocaliser | None = None) -> Measurement:
    """localiser None: the classical one (callers that measure for real pass the detector)."""
    if method == "paper":
        return paper.measure_frame_paper(image, prepared, model, position, localiser=localiser)
    return pipeline.measure_frame(image, prepared, model, position, _settings(localiser))


def measure_wheel_with(
    method: str, frames: list[np.ndarray], prepared: Any, model: VehicleModel, position: str,
    localiser: HubLocaliser | None = None,
) -> tuple[Measurement, list[Measurement]]:
    """Several frames of one wheel, combined by each method's own rule: (combined, per frame)."""
    if method == "paper":
        return paper.measure_wheel_paper(frames, prepared, model, position, localiser=localiser)
    return pipeline.measure_wheel(frames, prepared, model, position, _settings(localiser))


def _settings(localiser: HubLocaliser | None) -> pipeline.Settings | None:
    return pipeline.Settings(localiser=localiser) if localiser is not None else None
