"""The default measuring pipeline: one frame of one wheel -> arch height H (mm) or a rejection.

Stages: grey conversion and exposure checks -> coarse hub on the reference plane (a
HubLocaliser) -> sub-pixel rim circle, hence hub centre and wheel-plane depth -> lip edge on the
lip plane straight above the hub -> H = k1 * H_raw + b. Each stage rejects with a reason rather
than pass on a doubtful number.
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from workers.vision.config import VehicleModel
from workers.vision.geometry import Camera
from workers.vision.hub import ClassicalHubLocaliser, HubLocaliser, RectifiedView, rectified_view
from workers.vision.lip import find_lip
from workers.vision.result import Measurement, Rejected, rejected
from workers.vision.rim import fit_rim, level_edge_blur, rim_circle_pixels
from workers.vision.uncertainty import (
    MASTER_COMPONENT, PROFILE_CORRELATION_GAIN, FrameEvidence, combined_frames, expanded, wheel_budget,
)

HUB_LATERAL_LIMIT_MM = 15.0  # |wheel plane Y| beyond this: the car is not where the station expects (guided +-5 mm)
HUB_LONGITUDINAL_LIMIT_MM = 150.0
MAX_EDGE_SIGMA_PX = 3.5
MAX_RIM_RESIDUAL_MM = 0.6  # good rims' points scatter 0.03 mm (median), the faintest measured under dust 0.38
MAX_RIM_RADIUS_SIGMA_MM = 0.06
# a lip further from the nominal than the ride-height specification plus this is not reported: a
# wrong edge (a cladding's top lies 30-60 mm above the arch) or a wrong spring; a person should look
PLAUSIBLE_MARGIN_MM = 20.0
DARK_P99_DN = 12.0
SATURATED_DN = 254.0


@dataclass(frozen=True)
class PreparedCamera:
    """What the pipeline precomputes once per calibrated camera; the caller keeps it."""

    camera: Camera
    view: RectifiedView


def prepare_camera(camera: Camera) -> PreparedCamera:
    return PreparedCamera(camera=camera, view=rectified_view(camera))


@dataclass
class Settings:
    localiser: HubLocaliser = field(default_factory=ClassicalHubLocaliser)


def to_grey(image: np.ndarray, max_channel: bool = False) -> np.ndarray:
    """Mono frames as they are; colour as luminance, or as max(R, G, B) (the paper's grey)."""
    if image.ndim == 2:
        return image
    if image.ndim == 3 and image.shape[2] == 1:
        return image[:, :, 0]
    if image.ndim == 3 and image.shape[2] in (3, 4):
        if max_channel:
            b, g, r = cv2.split(image[:, :, :3])
            return cv2.max(cv2.max(b, g), r)
        return cv2.cvtColor(image, cv2.COLOR_BGRA2GRAY if image.shape[2] == 4 else cv2.COLOR_BGR2GRAY)
    raise Rejected("unreadable_image", f"unsupported image layout {image.shape}")


def check_exposure(grey: np.ndarray) -> None:
    """Whole-frame exposure: no signal at all, or most of the frame clipped."""
    sample = grey[::8, ::8]
    p99 = float(np.percentile(sample, 99))
    if p99 < DARK_P99_DN:
        raise Rejected("too_dark", f"99th percentile grey level {p99:.0f} of 255")
    # a clipped white panel is fine while the wheel and the lip are not: only a frame clipped
    # nearly everywhere is rejected here, the stages judge the rest
    p5 = float(np.percentile(sample, 5))
    if p5 >= SATURATED_DN:
        raise Rejected("saturated", f"95 % of the frame is at {p5:.0f} or above")


def measure_frame(
    image: np.ndarray, prepared: PreparedCamera, model: VehicleModel, position: str, settings: Settings | None = None
) -> Measurement:
    settings = settings or Settings()
    camera = prepared.camera
    timings: dict[str, float] = {}
    t0 = time.perf_counter()
    t_stage = t0

    def lap(name: str) -> None:
        nonlocal t_stage
        now = time.perf_counter()
        timings[name] = (now - t_stage) * 1e3
        t_stage = now

    localiser_name = None
    try:
        if image.shape[1] != camera.width or image.shape[0] != camera.height:
            raise Rejected(
                "image_size_mismatch",
                f"frame is {image.shape[1]}x{image.shape[0]}, camera is {camera.width}x{camera.height}",
            )
        if image.dtype != np.uint8:
            raise Rejected("unreadable_image", f"expected 8-bit pixels, got {image.dtype}")
        grey = to_grey(image)
        check_exposure(grey)
        lap("preprocess")
        rim_radius = model.rim_diameter_mm / 2.0
        estimate = settings.localiser.locate(grey, camera, prepared.view, rim_radius)
        localiser_name = estimate.localiser
        lap("hub")
        rim = fit_rim(grey, camera, estimate, rim_radius)
        lap("rim")
        _check_rim(rim, grey, camera, rim_radius)
        hub = rim.centre_world
        nominal = model.nominal_mm.get(position)
        if nominal is None:
            raise Rejected("lip_not_found", f"recipe {model.code} has no nominal height for {position}")
        structure = model.arch_structure
        lip = find_lip(grey, camera, hub, rim.plane_y_mm, rim_radius, model.lip_offset_mm, nominal, rim.edge_width_px,
                       functools.partial(level_edge_blur, grey, camera, rim),
                       cladding_mm=None if structure is None else structure.cladding_mm)
        lap("lip")
        plausible = model.process_tolerance(position) + PLAUSIBLE_MARGIN_MM
        if abs(lip.height_mm - nominal) > plausible:
            raise Rejected("lip_implausible", f"lip found {lip.height_mm - nominal:+.0f} mm from the recipe's nominal "
                                              f"(plausible: +-{plausible:.0f} mm, the specification and {PLAUSIBLE_MARGIN_MM:.0f})")
        if lip.bright_level >= SATURATED_DN and lip.dark_level >= SATURATED_DN - 40:
            raise Rejected("saturated", "the lip and the wheel well are both overexposed")
        hub_px = camera.project(hub)
        rim_px = rim_circle_pixels(camera, rim, rim_radius)
        arch_px = camera.project(lip.point_world)
        lip_px = camera.project(lip.edge_points_world)
        height = camera.correct(lip.height_mm, model.code)
        lap("geometry")
        rim_points = len(rim.edge_points_plane)
        evidence = FrameEvidence(
            rim_radius_se_mm=rim.radius_sigma_mm * PROFILE_CORRELATION_GAIN,
            rim_centre_se_mm=rim.residual_mm * np.sqrt(2.0 / rim_points) * PROFILE_CORRELATION_GAIN,
            lip_height_se_mm=lip.height_se_mm,
            rim_clipped=rim.level_blur_px is not None,
            lip_clipped=lip.clipped,
        )
        # the budget is of the raw height; the station's scale k1 carries it to H (the master
        # offset's u is added after, as the offset is)
        components = {k: camera.correction_k1 * v if k != MASTER_COMPONENT else v for k, v in wheel_budget(
            camera, model, nominal, rim_px[::8], lip_px, hub, lip.edge_points_world, lip.height_mm,
            rim.radius_plane_mm, evidence).items()}
        lap("uncertainty")
    except Rejected as exc:
        timings["total"] = (time.perf_counter() - t0) * 1e3
        return rejected(exc.reason, exc.detail, timings_ms=timings, localiser=localiser_name)
    timings["total"] = (time.perf_counter() - t0) * 1e3
    return Measurement(
        status="ok",
        arch_height_mm=float(height),
        arch_height_raw_mm=float(lip.height_mm),
        hub_center_px=(float(hub_px[0]), float(hub_px[1])),
        rim_radius_px=float(np.mean(np.linalg.norm(rim_px - hub_px, axis=1))),
        arch_point_px=(float(arch_px[0]), float(arch_px[1])),
        hub_center_mm=(float(hub[0]), float(hub[1]), float(hub[2])),
        localiser=localiser_name,
        uncertainty_mm=expanded(components),
        uncertainty_budget=components,
        quality={
            "rim_residual_mm": rim.residual_mm,
            "rim_radius_sigma_mm": rim.radius_sigma_mm,
            "rim_inliers": rim.inlier_fraction,
            "rim_edge_sigma_px": rim.edge_width_px,
            "rim_contrast": rim.contrast,
            "lip_residual_mm": lip.residual_mm,
            "lip_contrast": lip.contrast,
            "wheel_plane_y_mm": rim.plane_y_mm,
            "rim_radius_plane_mm": rim.radius_plane_mm,
            "rim_clipped": float(rim.level_blur_px is not None),
            "lip_clipped": float(lip.clipped),
        },
        timings_ms=timings,
        rim_edge_px=[tuple(p) for p in rim_px[::8].tolist()],
        lip_edge_px=[tuple(p) for p in lip_px.tolist()],
    )


def _check_rim(rim, grey: np.ndarray, camera: Camera, rim_radius: float) -> None:
    out_of_place = abs(rim.plane_y_mm) > HUB_LATERAL_LIMIT_MM or abs(rim.centre_world[0]) > HUB_LONGITUDINAL_LIMIT_MM
    where = f"hub at X {rim.centre_world[0]:.0f} mm, wheel plane at Y {rim.plane_y_mm:.0f} mm from nominal"
    if out_of_place and rim.polarity > 0:
        # a circle darker inside than out: a dark rim whose edge against the tyre is not seen,
        # and the circle found (its flange's inner edge) is the wrong size: the car need not be
        # out of place
        raise Rejected("rim_edge_ambiguous", f"no bright rim edge against the tyre; the dark circle found puts the {where}")
    # the radius sets the wheel plane's depth (1100 mm * 0.06 / 216 ~ 0.3 mm) and so the lip
    # height: it must be pinned down, and the points must follow one edge. Points scattered far
    # beyond a faint edge's noise follow none, and bias the radius beyond what their number
    # promises (a black steel rim under dust: 1.27 mm of scatter, the radius 0.8 px long, the
    # height 1.16 mm low).
    if rim.residual_mm > MAX_RIM_RESIDUAL_MM or rim.radius_sigma_mm > MAX_RIM_RADIUS_SIGMA_MM:
        raise Rejected(
            "rim_edge_incomplete",
            f"rim edge is not a clean circle (residual {rim.residual_mm:.2f} mm, "
            f"radius uncertainty {rim.radius_sigma_mm:.3f} mm)",
        )
    if out_of_place:
        raise Rejected("hub_unexpected_position", where)
    if rim.edge_width_px > MAX_EDGE_SIGMA_PX:
        raise Rejected("blurred", f"rim edge blur sigma {rim.edge_width_px:.1f} px")


def measure_wheel(
    frames: list[np.ndarray], prepared: PreparedCamera, model: VehicleModel, position: str,
    settings: Settings | None = None,
) -> tuple[Measurement, list[Measurement]]:
    """Several frames of one wheel: measure each, then combine the sharp, consistent ones.

    Frames whose height strays from the median by more than 0.3 mm are left out; the
    result is the mean of the rest, its quality records how many frames agreed.
    """
    results = [measure_frame(f, prepared, model, position, settings) for f in frames]
    good = [r for r in results if r.ok]
    if not good:
        reasons = sorted({str(r.reason) for r in results})
        return rejected("no_usable_frame", "frames rejected: " + ", ".join(reasons)), results
    heights = np.array([r.arch_height_mm for r in good], float)
    median = float(np.median(heights))
    agree = [r for r, h in zip(good, heights) if abs(h - median) <= 0.3]
    sharpest = min(agree, key=lambda r: r.quality["rim_edge_sigma_px"])
    combined = Measurement(**sharpest.__dict__)
    combined.arch_height_mm = float(np.mean(np.array([r.arch_height_mm for r in agree], float)))
    combined.arch_height_raw_mm = float(np.mean(np.array([r.arch_height_raw_mm for r in agree], float)))
    combined.uncertainty_budget = combined_frames([r.uncertainty_budget for r in agree])
    combined.uncertainty_mm = expanded(combined.uncertainty_budget)
    combined.quality = {**sharpest.quality, "frames_used": float(len(agree)), "frames_total": float(len(frames))}
    combined.timings_ms = {"total": float(sum(r.timings_ms.get("total", 0.0) for r in results))}
    return combined, results
