"""Verdicts and the JSON shape of a stored inspection (what the API answers and the webhooks carry)."""

from __future__ import annotations

from datetime import datetime

from backend.models import Event, Inspection, WheelResult


def wheel_verdict(height_mm: float | None, nominal_mm: float, tolerance_mm: float) -> str | None:
    if height_mm is None:
        return None
    return "OK" if abs(height_mm - nominal_mm) <= tolerance_mm else "NOK"


def car_verdict(verdicts: list[str | None]) -> str:
    """NOK as soon as one wheel is out; INCOMPLETE when a wheel has no height and none is out."""
    if "NOK" in verdicts:
        return "NOK"
    if None in verdicts:
        return "INCOMPLETE"
    return "OK"


def car_differences(heights: dict[str, float | None]) -> dict:
    def diff(a: str, b: str) -> float | None:
        ha, hb = heights.get(a), heights.get(b)
        return None if ha is None or hb is None else round(ha - hb, 3)

    return {"left_right_mm": {"front": diff("FL", "FR"), "rear": diff("RL", "RR")},
            "front_rear_mm": {"left": diff("FL", "RL"), "right": diff("FR", "RR")}}


def iso(value: datetime | None) -> str | None:
    return None if value is None else value.isoformat(timespec="milliseconds") + "Z"


def _seconds_between(start: datetime | None, end: datetime | None) -> float | None:
    return None if start is None or end is None else round((end - start).total_seconds(), 3)


def _round(v: float | None, digits: int = 3) -> float | None:
    return None if v is None else round(v, digits)


def wheel_json(w: WheelResult) -> dict:
    return {
        "position": w.position,
        "status": w.status,
        "verdict": w.verdict,
        "arch_height_mm": _round(w.arch_height_mm),
        "arch_height_raw_mm": _round(w.arch_height_raw_mm),
        "nominal_mm": w.nominal_mm,
        "tolerance_mm": w.tolerance_mm,
        "deviation_mm": _round(w.deviation_mm),
        "hub_center_px": w.hub_center_px,
        "rim_radius_px": _round(w.rim_radius_px),
        "arch_point_px": w.arch_point_px,
        "reason": w.reason,
        "detail": w.detail,
        "timings_ms": w.timings_ms,
        "quality": w.quality,
        "frame_index": w.frame_index,
        "recipe_version": w.inspection.recipe.version if w.inspection else None,
        "calibration_version": w.calibration.version,
        "measured_at": iso(w.measured_at),
    }


def inspection_json(insp: Inspection, *, frames: bool = True) -> dict:
    base = f"/api/v1/inspections/{insp.id}"
    doc = {
        "id": insp.id,
        "vin": insp.vin,
        "model": insp.model_code,
        "recipe_version": insp.recipe.version,
        "station": insp.station_id,
        "captured_at": iso(insp.captured_at),
        "operator": insp.operator,
        "shift": insp.shift,
        "status": insp.status,
        "verdict": insp.verdict,
        "submitted_at": iso(insp.submitted_at),
        "completed_at": iso(insp.completed_at),
        # cycle: capture at the station to the stored verdict; measuring: the worker's share of it
        "cycle_time_s": _seconds_between(insp.captured_at, insp.completed_at),
        "measuring_time_s": _round(insp.duration_s),
        "error": insp.error,
        "summary": insp.summary,
        "wheels": [wheel_json(w) for w in insp.wheels],
        "links": {"self": base,
                  "annotated": {w.position: f"{base}/frames/{w.position}/annotated" for w in insp.wheels}},
    }
    if frames:
        doc["frames"] = [{"position": f.position, "index": f.index, "sha256": f.sha256, "size_bytes": f.size_bytes,
                          "media_type": f.media_type, "purged": f.purged_at is not None} for f in insp.frames]
    return doc


def event_json(e: Event) -> dict:
    return {"id": e.id, "kind": e.kind, "inspection_id": e.inspection_id, "payload": e.payload,
            "at": iso(e.created_at)}
