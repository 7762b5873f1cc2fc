"""Master car (reference vehicle): a per-(camera, model) offset from frames of a car whose arch
heights are known (CMM or fixture values), with the offset's own standard uncertainty.

The frames are measured with the station as it is, less any offset it already has for this
model; the offset is the mean of reference - measured. Its uncertainty combines the reference
values' own, the frames' repeatability (their scatter, or the frames' own random budget where too
few frames agree to show one) and the transfer to other cars of the model (uncertainty.py). Pure:
the caller measures and writes files.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from workers.vision.config import ArchStructure, VehicleModel
from workers.vision.geometry import Camera, ModelCorrection
from workers.vision.lip import band_width
from workers.vision.pipeline import Settings, measure_frame, prepare_camera, to_grey
from workers.vision.result import Measurement
from workers.vision.uncertainty import RANDOM_COMPONENTS, measurement_transfer_u_mm

FAR_FROM_NOMINAL_MM = 60.0  # a reference height further from the recipe's nominal is a typo, not a car
MIN_FRAMES_FOR_SCATTER = 3  # fewer frames say nothing of their own scatter
MAX_OFFSET_MM = 10.0  # a station off by more than this is broken, not calibrated: the frame found another edge


class MasterError(ValueError):
    """The frames or reference values cannot give an offset; the message says why."""


@dataclass(frozen=True)
class MasterCalibration:
    correction: ModelCorrection
    frames_used: int
    frames_total: int
    offsets_mm: list[float | None]  # reference - measured per frame, None where rejected
    repeatability_mm: float  # standard uncertainty of the frames' mean
    reference_u_mm: float
    transfer_u_mm: float
    reasons: list[str | None]  # per frame: the rejection reason, None where measured
    band_widths_mm: list[float | None] = dataclasses.field(default_factory=list)  # per measured frame, None: no band
    structure: ArchStructure | None = None  # learned from the frames (learned_structure), None: they disagree

    def to_json(self) -> dict:
        return {"b": round(self.correction.b, 4), "u_mm": round(self.correction.u_mm, 4),
                "frames_used": self.frames_used, "frames_total": self.frames_total,
                "offsets_mm": [None if v is None else round(v, 4) for v in self.offsets_mm],
                "repeatability_mm": round(self.repeatability_mm, 4), "reference_u_mm": self.reference_u_mm,
                "transfer_u_mm": round(self.transfer_u_mm, 4), "reasons": self.reasons,
                "band_widths_mm": [None if w is None else round(w, 2) for w in self.band_widths_mm],
                "arch_structure": None if self.structure is None else self.structure.to_dict()}


def reference_heights(reference_mm: list[float], frames: int, nominal_mm: float) -> list[float]:
    """One reference value for all frames or one per frame, each finite and near the nominal."""
    if len(reference_mm) not in (1, frames):
        raise MasterError(f"--reference-mm: expected 1 value or one per image ({frames}), got {len(reference_mm)}")
    for value in reference_mm:
        if not math.isfinite(value):
            raise MasterError(f"--reference-mm: {value} is not a finite height")
        if abs(value - nominal_mm) > FAR_FROM_NOMINAL_MM:
            raise MasterError(f"--reference-mm: {value} mm is {value - nominal_mm:+.1f} mm from the recipe's nominal "
                              f"{nominal_mm} mm (more than {FAR_FROM_NOMINAL_MM:.0f} mm)")
    return list(reference_mm) * frames if len(reference_mm) == 1 else list(reference_mm)


def without_correction(camera: Camera, model_code: str) -> Camera:
    """The camera as it measures before any master offset for this model."""
    return dataclasses.replace(camera, model_corrections={
        code: c for code, c in camera.model_corrections.items() if code != model_code})


def calibrate_master(frames: list[np.ndarray], camera: Camera, model: VehicleModel, position: str,
                     reference_mm: list[float], reference_u_mm: float = 0.0,
                     settings: Settings | None = None) -> MasterCalibration:
    """Measure the master car's frames with the camera less this model's offset, and derive the
    new offset from them and the reference heights."""
    nominal = model.nominal_mm.get(position)
    if nominal is None:
        raise MasterError(f"recipe {model.code} has no nominal height for {position}")
    if not frames:
        raise MasterError("no image of the master car given")
    references = reference_heights(reference_mm, len(frames), nominal)
    if not math.isfinite(reference_u_mm) or reference_u_mm < 0:
        raise MasterError(f"--reference-u-mm: must be a finite number >= 0, got {reference_u_mm}")
    bare = without_correction(camera, model.code)
    prepared = prepare_camera(bare)
    measurements = [measure_frame(frame, prepared, model, position, settings) for frame in frames]
    calibration = _master_calibration(measurements, references, bare, model, nominal, reference_u_mm)
    widths = [_band_width(frame, bare, model, m) for frame, m, d in zip(frames, measurements, calibration.offsets_mm)
              if d is not None]
    return dataclasses.replace(calibration, band_widths_mm=widths, structure=learned_structure(widths, model))


BAND_AGREEMENT_MM = 3.0  # the master frames' band widths agree within this, or nothing is learned


def _band_width(frame: np.ndarray, camera: Camera, model: VehicleModel, m: Measurement) -> float | None:
    assert m.hub_center_mm is not None and m.arch_height_raw_mm is not None  # a measured frame's
    lip_y = m.quality["wheel_plane_y_mm"] + camera.outboard_sign * model.lip_offset_mm
    return band_width(to_grey(frame), camera, m.hub_center_mm[0], lip_y, m.arch_height_raw_mm,
                      m.quality["rim_edge_sigma_px"])


def learned_structure(widths: list[float | None], model: VehicleModel) -> ArchStructure | None:
    """The arch structure the master car's frames show: a band where every frame sees one and
    their widths agree, none where no frame sees one; None where they disagree (the recipe keeps
    its own). A new revision of the recipe's structure."""
    if not widths:
        return None
    version = (model.arch_structure.version + 1) if model.arch_structure is not None else 1
    seen = [w for w in widths if w is not None]
    if not seen:
        return ArchStructure(cladding_mm=0.0, version=version, source=f"master car, {len(widths)} frames: no band")
    if len(seen) < len(widths) or max(seen) - min(seen) > BAND_AGREEMENT_MM:
        return None
    return ArchStructure(cladding_mm=round(float(np.median(seen)), 1), version=version,
                         source=f"master car, {len(widths)} frames")


def _master_calibration(measurements: list[Measurement], references: list[float], camera: Camera,
                        model: VehicleModel, nominal: float, reference_u_mm: float) -> MasterCalibration:
    """The offset b and its u from the master car's measured frames (made by `camera`, which has
    no offset for this model) and one checked reference height per frame."""
    offsets = [ref - m.arch_height_mm if m.arch_height_mm is not None else None
               for m, ref in zip(measurements, references)]
    # a frame this far from its reference measured another edge (a cladding's top), not the arch
    # a little off: it must not become the model's offset
    far = [d is not None and abs(d) > MAX_OFFSET_MM for d in offsets]
    offsets = [None if f else d for d, f in zip(offsets, far)]
    good = [(d, m) for d, m in zip(offsets, measurements) if d is not None]
    if not good:
        reasons = sorted({"far_from_reference" if f else str(m.reason) for m, f in zip(measurements, far)})
        raise MasterError("no image of the master car could be measured: " + ", ".join(reasons))
    values = np.array([d for d, _ in good])
    n = len(values)
    # the frames' random budget says how much one frame scatters; with enough frames their
    # observed scatter says it too, and the larger of the two is kept
    frame_sd = float(np.median([math.sqrt(sum(m.uncertainty_budget.get(k, 0.0) ** 2 for k in RANDOM_COMPONENTS))
                                for _, m in good]))
    observed_sd = float(np.std(values, ddof=1)) if n >= MIN_FRAMES_FOR_SCATTER else 0.0
    repeatability = max(frame_sd, observed_sd) / math.sqrt(n)
    # the offset cancels the files' systematic errors where the master car stood, not elsewhere
    transfer = float(np.median([_transfer(camera, model, nominal, m) for _, m in good]))
    u = math.sqrt(reference_u_mm**2 + repeatability**2 + transfer**2)
    return MasterCalibration(
        correction=ModelCorrection(b=float(values.mean()), u_mm=u), frames_used=n, frames_total=len(measurements),
        offsets_mm=offsets, repeatability_mm=repeatability, reference_u_mm=reference_u_mm, transfer_u_mm=transfer,
        reasons=["far_from_reference" if f else None if m.ok else m.reason for m, f in zip(measurements, far)],
    )


def _transfer(camera: Camera, model: VehicleModel, nominal_mm: float, m: Measurement) -> float:
    assert m.arch_height_raw_mm is not None  # a measured frame's
    lip_px = np.array(m.lip_edge_px)
    lip_y = m.quality["wheel_plane_y_mm"] + camera.outboard_sign * model.lip_offset_mm
    lip_points = camera.intersect_plane_y(lip_px, lip_y)
    return measurement_transfer_u_mm(camera, model, nominal_mm, np.array(m.rim_edge_px), lip_px,
                                     np.array(m.hub_center_mm), lip_points, m.arch_height_raw_mm,
                                     m.quality["rim_radius_plane_mm"])
