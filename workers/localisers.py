"""The hub localisers a worker, the CLI or a benchmark can measure with, built from their files.

The learned detector (the default) reads its ONNX model here, once per process, and falls back
to the classical Hough localiser when unsure; the vision code gets the built object.
"""

from __future__ import annotations

from pathlib import Path

from wheelarch.files import InputFileError
from workers.vision.hub import ClassicalHubLocaliser, HubLocaliser

LOCALISERS = ("detector", "classical")
DEFAULT_DETECTOR_MODEL = Path(__file__).resolve().parent / "vision" / "models" / "hub_detector.onnx"
# a second stage for the shipped detector: a model tuned on real photographs, run beside it
# (workers/vision/detector.py CascadeDetector); opt-in, the pipeline runs the first model alone
PHOTO_SECOND_STAGE_MODEL = DEFAULT_DETECTOR_MODEL.with_name("hub_detector_photos.onnx")


def make_localiser(name: str = "detector", model_path: str | Path | None = None,
                   second_stage: str | Path | None = None) -> HubLocaliser:
    """'detector' (the shipped or given ONNX model, with second_stage: a CascadeDetector; classical
    fallback) or 'classical'."""
    if name == "classical":
        return ClassicalHubLocaliser()
    if name != "detector":
        raise ValueError(f"unknown localiser '{name}' (expected one of {', '.join(LOCALISERS)})")
    from workers.vision.detector import DetectorHubLocaliser

    return DetectorHubLocaliser(load_hub_detector(model_path or DEFAULT_DETECTOR_MODEL, second_stage),
                                ClassicalHubLocaliser())


def load_hub_detector(path: str | Path, second_stage: str | Path | None = None):
    """The ONNX detector; with second_stage (an ONNX file) a CascadeDetector of the two."""
    from workers.vision.detector import CascadeDetector

    first = _load_one(path)
    return first if second_stage is None else CascadeDetector(first, _load_one(second_stage))


def _load_one(path: str | Path):
    from workers.vision.detector import HubDetector

    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputFileError(f"{path}: detector model file not found") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read the detector model ({exc})") from None
    try:
        return HubDetector.from_bytes(data)
    except Exception as exc:  # onnxruntime raises its own exception types for a broken model
        raise InputFileError(f"{path}: not a usable ONNX detector model ({exc.__class__.__name__})") from None
