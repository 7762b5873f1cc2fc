"""The twin's built-in station and the seven vehicle models A-G (the paper's reference heights).

The recipes hold only what interfaces.md defines (what a plant knows of a model); `WheelDesign`
adds what the renderer needs to draw the car (tyre size, arch shape, body type).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from workers.vision.config import POSITIONS, ArchStructure, Station, VehicleModel
from workers.vision.geometry import Camera, look_at_rotation

INCH_MM = 25.4


@dataclass(frozen=True)
class WheelDesign:
    """Per-model facts the recipe does not carry: the renderer's view of the car."""

    tyre_width_mm: float
    tyre_aspect: float  # sidewall height / width
    arch_shape: str  # round | flat | squared | asymmetric
    cladding_mm: float  # width of black plastic arch cladding (0 = none)


def _model(code, name, body, rim_in, lip, front, rear, cladding_mm=0.0) -> VehicleModel:
    return VehicleModel(
        code=code,
        name=name,
        body=body,
        rim_diameter_mm=round(rim_in * INCH_MM, 1),
        lip_offset_mm=lip,
        nominal_mm={"FL": front, "FR": front, "RL": rear, "RR": rear},
        tolerance_mm=1.0,
        arch_structure=ArchStructure(cladding_mm=cladding_mm, source="design"),
    )


# Reference heights A 765, B 795, C 845, D 875, E 825, F 710, G 805 mm (front axle); A, B, C, F
# sedans; D, E, G SUVs. Rear axles sit a few mm higher, as on most unladen cars.
MODELS: dict[str, VehicleModel] = {
    m.code: m
    for m in (
        _model("A", "Sedan A", "sedan", 17, 30.0, 765.0, 770.0),
        _model("B", "Sedan B", "sedan", 18, 32.0, 795.0, 801.0),
        _model("C", "Sedan C", "sedan", 18, 28.0, 845.0, 849.0),
        _model("D", "SUV D", "suv", 19, 45.0, 875.0, 882.0, cladding_mm=45.0),
        _model("E", "SUV E", "suv", 18, 40.0, 825.0, 831.0, cladding_mm=35.0),
        _model("F", "Sedan F", "sedan", 16, 25.0, 710.0, 714.0),
        _model("G", "SUV G", "suv", 17, 38.0, 805.0, 812.0),
    )
}

DESIGNS: dict[str, WheelDesign] = {
    "A": WheelDesign(225, 0.50, "round", 0.0),
    "B": WheelDesign(235, 0.45, "asymmetric", 0.0),
    "C": WheelDesign(245, 0.50, "flat", 0.0),
    "D": WheelDesign(255, 0.55, "squared", 45.0),
    "E": WheelDesign(235, 0.60, "asymmetric", 35.0),
    "F": WheelDesign(205, 0.55, "round", 0.0),
    "G": WheelDesign(225, 0.65, "squared", 0.0),
}

# The cladding scenario's band widths per model (sim.scene SCENARIOS["cladding"]): D and E as
# designed, the others given bands that span the 20-80 mm of real SUVs and crossovers. Its
# recipes state them (cladding_recipes), as a plant's drawings would.
CLADDING_MM = {"A": 20.0, "B": 28.0, "C": 60.0, "D": 45.0, "E": 35.0, "F": 70.0, "G": 80.0}


def cladding_recipes() -> dict[str, VehicleModel]:
    """The built-in recipes with the cladding scenario's arch structure."""
    return {code: dataclasses.replace(model, arch_structure=ArchStructure(cladding_mm=CLADDING_MM[code],
                                                                          source="twin cladding scenario"))
            for code, model in MODELS.items()}


# The built-in station: a 2048x1536 mono camera with a ~5.7 mm lens (3.45 um pixels) per wheel,
# 1.1 m out from the wheel plane, 380 mm above the floor, pitched up ~7 deg so that one frame
# holds the whole rim and the lip of the tallest SUV. Mounting differs a little per camera, as
# it does on a real station.
_CAMERA_MOUNTS = {
    # position: (dx, distance, height, aim height, yaw offset mm, roll deg, fx, cx, cy, dist)
    "FL": (0.0, 1100.0, 380.0, 520.0, 0.0, 0.0, 1650.0, 1024.0, 768.0, (-0.085, 0.062, 0.0004, -0.0003, -0.011)),
    "FR": (6.0, 1092.0, 384.0, 525.0, 9.0, 0.35, 1655.0, 1021.5, 770.5, (-0.080, 0.055, -0.0002, 0.0005, -0.008)),
    "RL": (-5.0, 1105.0, 377.0, 515.0, -7.0, -0.25, 1646.0, 1026.0, 766.0, (-0.090, 0.070, 0.0003, 0.0002, -0.015)),
    "RR": (3.0, 1098.0, 382.0, 522.0, 4.0, 0.15, 1652.0, 1023.0, 769.0, (-0.083, 0.060, -0.0004, -0.0001, -0.010)),
}


def _camera_side(position: str) -> float:
    """+1 for the left wheels (the camera on +Y, world Y = Z x X with X forward), -1 for the right."""
    return 1.0 if position in ("FL", "RL") else -1.0


def station_camera(position: str) -> Camera:
    dx, distance, height, aim, yaw_mm, roll, fx, cx, cy, dist = _CAMERA_MOUNTS[position]
    centre = np.array([dx, _camera_side(position) * distance, height])
    target = np.array([dx + yaw_mm, 0.0, aim])
    R = look_at_rotation(centre, target, roll_deg=roll)
    K = np.array([[fx, 0.0, cx], [0.0, fx * 1.0004, cy], [0.0, 0.0, 1.0]])
    return Camera(image_size=(2048, 1536), K=K, dist=np.array(dist), R=R, t=-R @ centre)


def default_station() -> Station:
    return Station(station_id="TWIN-1", cameras={pos: station_camera(pos) for pos in POSITIONS})


def oblique_station(view_deg: float, distance_mm: float, height_mm: float = 450.0, aim_dx_mm: float = 0.0,
                    aim_z_mm: float = 340.0) -> Station:
    """Cameras that see each wheel `view_deg` off its axle from `distance_mm` away: the front wheels
    from ahead, the rear ones from behind, as a roadside camera or a photographer sees a car (a
    three-quarter view). Not a measuring station: the detector trains on such frames so that it
    knows the twin's wheels small and seen at a slant, as real photographs show them.

    Each camera (the FL mount's focal length and radial distortion, no decentring) is at
    `height_mm` and aims at a point `aim_dx_mm` along the car from the nominal hub (towards the
    camera's end of the car for positive values) and `aim_z_mm` above the floor.
    """
    if not 0.0 <= view_deg < 90.0:
        raise ValueError(f"view angle {view_deg} deg: expected 0 to below 90 (0 = along the axle)")
    if distance_mm <= 0.0:
        raise ValueError(f"distance {distance_mm} mm: expected a positive distance")
    _, _, _, _, _, _, fx, cx, cy, (k1, k2, _, _, k3) = _CAMERA_MOUNTS["FL"]
    K = np.array([[fx, 0.0, cx], [0.0, fx, cy], [0.0, 0.0, 1.0]])
    dist = np.array([k1, k2, 0.0, 0.0, k3])
    angle = np.deg2rad(view_deg)
    cameras = {}
    for pos in POSITIONS:
        ahead = 1.0 if pos in ("FL", "FR") else -1.0  # front wheels seen from ahead (+X), rear from behind
        centre = np.array([ahead * distance_mm * np.sin(angle), _camera_side(pos) * distance_mm * np.cos(angle),
                           height_mm])
        R = look_at_rotation(centre, np.array([ahead * aim_dx_mm, 0.0, aim_z_mm]))
        cameras[pos] = Camera(image_size=(2048, 1536), K=K, dist=dist, R=R, t=-R @ centre)
    return Station(station_id=f"OBLIQUE-{view_deg:g}-{distance_mm:g}", cameras=cameras)


def design_for(model: VehicleModel) -> WheelDesign:
    """The built-in design of a model, or one derived from the recipe for models the twin does not know.

    A recipe read from a plant file carries no tyre size, so a plausible tyre is chosen for its rim
    (sidewall ~110-140 mm) and the arch shape follows the body type.
    """
    if model.code in DESIGNS and abs(MODELS[model.code].rim_diameter_mm - model.rim_diameter_mm) < 1e-6:
        return DESIGNS[model.code]
    suv = model.body.lower() in ("suv", "crossover", "van", "pickup")
    width = 235.0 if suv else 215.0
    aspect = 0.60 if suv else 0.55
    return WheelDesign(width, aspect, "squared" if suv else "round", 0.0)
