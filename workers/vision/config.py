"""station.json and vehicle_model.json (interfaces.md) parsed from already-loaded JSON values.

No file I/O here: callers read the file and pass the decoded object; errors name the field.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from workers.vision.geometry import Camera, ModelCorrection

POSITIONS = ("FL", "FR", "RL", "RR")
STATION_FORMAT = "wheelarch.station/1"
MODEL_FORMAT = "wheelarch.vehicle_model/1"
# A recipe without `process_tolerance_mm` (every v1 file) is judged against +-10 mm around its
# nominal: the ride-height specifications service manuals give (VW Tiguan 430 +- 10 mm, BMW
# +-10 mm laden). It is a default, documented in docs/metrology.md; a plant sets its own.
DEFAULT_PROCESS_TOLERANCE_MM = 10.0


class ConfigError(ValueError):
    """A station or recipe document that cannot be used; the message names the field."""


MAX_CLADDING_MM = 200.0


@dataclass(frozen=True)
class ArchStructure:
    """What the plant knows of the arch above the tyre (a drawing, or learned from the master car):
    the steps a profile up the lip plane meets, well -> panel without cladding, well -> band ->
    panel with a cladding band `cladding_mm` wide. The lip guard (workers.vision.lip) holds a
    candidate edge to it. `version` counts the structure's own revisions (a re-learned width is a
    new one), `source` says where it came from."""

    cladding_mm: float  # width of the band round the opening at the arch's top; 0: no cladding
    version: int = 1
    source: str = ""

    @property
    def steps(self) -> tuple[str, ...]:
        return ("well", "band", "panel") if self.cladding_mm > 0 else ("well", "panel")

    def to_dict(self) -> dict:
        return {"version": self.version, "cladding_mm": self.cladding_mm, "steps": list(self.steps),
                "source": self.source}


@dataclass(frozen=True)
class VehicleModel:
    code: str
    name: str
    body: str
    rim_diameter_mm: float
    lip_offset_mm: float
    nominal_mm: dict[str, float]
    tolerance_mm: float  # the measurement requirement (GB/T 39263): the largest permissible error
    process_tolerance_mm: float = DEFAULT_PROCESS_TOLERANCE_MM  # the car's ride-height spec, +- nominal
    # per-position overrides of the process tolerance, and the largest |left - right| of one axle
    process_tolerance_by_position_mm: dict[str, float] = dataclasses.field(default_factory=dict)
    left_right_limit_mm: float | None = None
    rim_diameter_u_mm: float = 0.0  # standard uncertainties (1 sigma) of the two recipe values
    lip_offset_u_mm: float = 0.0
    arch_structure: ArchStructure | None = None  # None: not known (every v1.1 file)

    def process_tolerance(self, position: str) -> float:
        """The ride-height specification's half width at one wheel position."""
        return self.process_tolerance_by_position_mm.get(position, self.process_tolerance_mm)

    def to_dict(self) -> dict:
        doc = {
            "format": MODEL_FORMAT,
            "code": self.code,
            "name": self.name,
            "body": self.body,
            "rim_diameter_mm": self.rim_diameter_mm,
            "lip_offset_mm": self.lip_offset_mm,
            "nominal_mm": dict(self.nominal_mm),
            "tolerance_mm": self.tolerance_mm,
            "process_tolerance_mm": self.process_tolerance_mm,
            "rim_diameter_u_mm": self.rim_diameter_u_mm,
            "lip_offset_u_mm": self.lip_offset_u_mm,
        }
        if self.process_tolerance_by_position_mm:
            doc["process_tolerance_by_position_mm"] = dict(self.process_tolerance_by_position_mm)
        if self.left_right_limit_mm is not None:
            doc["left_right_limit_mm"] = self.left_right_limit_mm
        if self.arch_structure is not None:
            doc["arch_structure"] = self.arch_structure.to_dict()
        return doc


@dataclass(frozen=True)
class Station:
    station_id: str
    cameras: dict[str, Camera]

    def to_dict(self) -> dict:
        return {
            "format": STATION_FORMAT,
            "station_id": self.station_id,
            "cameras": {pos: camera_to_dict(cam) for pos, cam in self.cameras.items()},
        }


def _number(value, where: str, positive: bool = False, non_negative: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{where}: expected a number, got {type(value).__name__}")
    if not math.isfinite(value):
        raise ConfigError(f"{where}: must be finite, got {value}")
    if positive and value <= 0:
        raise ConfigError(f"{where}: must be > 0, got {value}")
    if non_negative and value < 0:
        raise ConfigError(f"{where}: must be >= 0, got {value}")
    return float(value)


def _object(doc: dict, key: str, where: str) -> dict:
    value = doc.get(key, {})
    if not isinstance(value, dict):
        raise ConfigError(f"{where}.{key}: expected an object")
    return value


def _matrix(value, shape: tuple[int, ...], where: str) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ConfigError(f"{where}: expected a numeric array of shape {list(shape)}") from None
    if arr.shape != shape:
        raise ConfigError(f"{where}: expected shape {list(shape)}, got {list(arr.shape)}")
    if not np.all(np.isfinite(arr)):
        raise ConfigError(f"{where}: must be finite")
    return arr


def _require(doc: dict, key: str, where: str):
    if key not in doc:
        raise ConfigError(f"{where}: missing field '{key}'")
    return doc[key]


def parse_camera(doc, where: str) -> Camera:
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: expected an object")
    size = _require(doc, "image_size", where)
    if (
        not isinstance(size, list)
        or len(size) != 2
        or not all(isinstance(v, int) and not isinstance(v, bool) and 16 <= v <= 20000 for v in size)
    ):
        raise ConfigError(f"{where}.image_size: expected [width, height] as integers in 16..20000")
    K = _matrix(_require(doc, "K", where), (3, 3), f"{where}.K")
    if K[0, 0] <= 0 or K[1, 1] <= 0 or K[2, 2] != 1 or K[1, 0] != 0 or K[2, 0] != 0 or K[2, 1] != 0:
        raise ConfigError(f"{where}.K: expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0")
    dist = _matrix(_require(doc, "dist", where), (5,), f"{where}.dist")
    R = _matrix(_require(doc, "R", where), (3, 3), f"{where}.R")
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise ConfigError(f"{where}.R: not a rotation matrix")
    t = _matrix(_require(doc, "t", where), (3,), f"{where}.t")
    corr = doc.get("correction", {"k1": 1.0, "b": 0.0})
    if not isinstance(corr, dict):
        raise ConfigError(f"{where}.correction: expected an object with k1 and b")
    k1 = _number(corr.get("k1", 1.0), f"{where}.correction.k1", positive=True)
    b = _number(corr.get("b", 0.0), f"{where}.correction.b")
    pose_u = _object(doc, "pose_u", where)
    corrections = {}
    for code, item in _object(doc, "model_corrections", where).items():
        at = f"{where}.model_corrections.{code}"
        if not isinstance(item, dict):
            raise ConfigError(f"{at}: expected an object with b and u_mm")
        corrections[code] = ModelCorrection(b=_number(_require(item, "b", at), f"{at}.b"),
                                            u_mm=_number(item.get("u_mm", 0.0), f"{at}.u_mm", non_negative=True))
    return Camera(
        image_size=(size[0], size[1]), K=K, dist=dist, R=R, t=t, correction_k1=k1, correction_b=b,
        pose_u_rotation_deg=_number(pose_u.get("rotation_deg", 0.0), f"{where}.pose_u.rotation_deg", non_negative=True),
        pose_u_translation_mm=_number(pose_u.get("translation_mm", 0.0), f"{where}.pose_u.translation_mm",
                                      non_negative=True),
        model_corrections=corrections,
    )


def camera_to_dict(cam: Camera) -> dict:
    doc = {
        "image_size": [cam.width, cam.height],
        "K": cam.K.tolist(),
        "dist": cam.dist.tolist(),
        "R": cam.R.tolist(),
        "t": cam.t.tolist(),
        "correction": {"k1": cam.correction_k1, "b": cam.correction_b},
    }
    if cam.pose_u_rotation_deg or cam.pose_u_translation_mm:
        doc["pose_u"] = {"rotation_deg": cam.pose_u_rotation_deg, "translation_mm": cam.pose_u_translation_mm}
    if cam.model_corrections:
        doc["model_corrections"] = {code: {"b": c.b, "u_mm": c.u_mm} for code, c in cam.model_corrections.items()}
    return doc


def parse_station(doc) -> Station:
    if not isinstance(doc, dict):
        raise ConfigError("station: expected a JSON object")
    fmt = doc.get("format", STATION_FORMAT)
    if fmt != STATION_FORMAT:
        raise ConfigError(f"format: expected '{STATION_FORMAT}', got '{fmt}'")
    station_id = _require(doc, "station_id", "station")
    if not isinstance(station_id, str) or not station_id:
        raise ConfigError("station_id: expected a non-empty string")
    cams = _require(doc, "cameras", "station")
    if not isinstance(cams, dict) or not cams:
        raise ConfigError("cameras: expected an object keyed by wheel position")
    cameras = {}
    for pos, cam_doc in cams.items():
        if pos not in POSITIONS:
            raise ConfigError(f"cameras.{pos}: unknown wheel position (expected one of {', '.join(POSITIONS)})")
        cameras[pos] = parse_camera(cam_doc, f"cameras.{pos}")
    return Station(station_id=station_id, cameras=cameras)


def parse_vehicle_model(doc, where: str = "vehicle_model") -> VehicleModel:
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: expected a JSON object")
    fmt = doc.get("format", MODEL_FORMAT)
    if fmt != MODEL_FORMAT:
        raise ConfigError(f"{where}.format: expected '{MODEL_FORMAT}', got '{fmt}'")
    code = _require(doc, "code", where)
    if not isinstance(code, str) or not code.strip():
        raise ConfigError(f"{where}.code: expected a non-empty string")
    nominal = _require(doc, "nominal_mm", where)
    if not isinstance(nominal, dict) or not nominal:
        raise ConfigError(f"{where}.nominal_mm: expected an object keyed by wheel position")
    for pos in nominal:
        if pos not in POSITIONS:
            raise ConfigError(f"{where}.nominal_mm.{pos}: unknown wheel position")
    requirement = _number(doc.get("tolerance_mm", 1.0), f"{where}.tolerance_mm", positive=True)

    def process_tolerance(value, at: str) -> float:
        # a specification narrower than the gauge's permissible error cannot be decided by it
        tolerance = _number(value, at, positive=True)
        if tolerance < requirement:
            raise ConfigError(f"{at}: {tolerance} mm is smaller than the measurement requirement "
                              f"tolerance_mm ({requirement} mm)")
        return tolerance

    by_position = _object(doc, "process_tolerance_by_position_mm", where)
    for pos in by_position:
        if pos not in POSITIONS:
            raise ConfigError(f"{where}.process_tolerance_by_position_mm.{pos}: unknown wheel position")
    left_right = doc.get("left_right_limit_mm")
    return VehicleModel(
        code=code,
        name=str(doc.get("name", code)),
        body=str(doc.get("body", "")),
        rim_diameter_mm=_number(_require(doc, "rim_diameter_mm", where), f"{where}.rim_diameter_mm", positive=True),
        lip_offset_mm=_number(_require(doc, "lip_offset_mm", where), f"{where}.lip_offset_mm"),
        nominal_mm={p: _number(v, f"{where}.nominal_mm.{p}", positive=True) for p, v in nominal.items()},
        tolerance_mm=requirement,
        process_tolerance_mm=process_tolerance(doc.get("process_tolerance_mm", max(DEFAULT_PROCESS_TOLERANCE_MM,
                                                                                    requirement)),
                                               f"{where}.process_tolerance_mm"),
        process_tolerance_by_position_mm={
            p: process_tolerance(v, f"{where}.process_tolerance_by_position_mm.{p}") for p, v in by_position.items()},
        left_right_limit_mm=None if left_right is None else _number(left_right, f"{where}.left_right_limit_mm",
                                                                    positive=True),
        rim_diameter_u_mm=_number(doc.get("rim_diameter_u_mm", 0.0), f"{where}.rim_diameter_u_mm", non_negative=True),
        lip_offset_u_mm=_number(doc.get("lip_offset_u_mm", 0.0), f"{where}.lip_offset_u_mm", non_negative=True),
        arch_structure=None if doc.get("arch_structure") is None else parse_arch_structure(
            doc["arch_structure"], f"{where}.arch_structure"),
    )


def parse_arch_structure(doc, where: str) -> ArchStructure:
    if not isinstance(doc, dict):
        raise ConfigError(f"{where}: expected an object with cladding_mm")
    cladding = _number(_require(doc, "cladding_mm", where), f"{where}.cladding_mm", non_negative=True)
    if cladding > MAX_CLADDING_MM:
        raise ConfigError(f"{where}.cladding_mm: {cladding} mm is wider than any cladding band (at most "
                          f"{MAX_CLADDING_MM:.0f} mm)")
    version = doc.get("version", 1)
    if isinstance(version, bool) or not isinstance(version, int) or version < 1:
        raise ConfigError(f"{where}.version: expected a positive integer")
    source = doc.get("source", "")
    if not isinstance(source, str) or len(source) > 200:
        raise ConfigError(f"{where}.source: expected a string of at most 200 characters")
    structure = ArchStructure(cladding_mm=cladding, version=version, source=source)
    steps = doc.get("steps")
    if steps is not None and steps != list(structure.steps):
        raise ConfigError(f"{where}.steps: {steps} does not follow from cladding_mm {cladding} "
                          f"(expected {list(structure.steps)})")
    return structure


def parse_vehicle_models(doc) -> dict[str, VehicleModel]:
    """One recipe object or a JSON array of them -> {code: model}."""
    docs = doc if isinstance(doc, list) else [doc]
    if not docs:
        raise ConfigError("vehicle_model: the array is empty")
    models: dict[str, VehicleModel] = {}
    for i, item in enumerate(docs):
        model = parse_vehicle_model(item, f"vehicle_model[{i}]" if isinstance(doc, list) else "vehicle_model")
        if model.code in models:
            raise ConfigError(f"vehicle_model[{i}].code: duplicate code '{model.code}'")
        models[model.code] = model
    return models
