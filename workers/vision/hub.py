"""Hub localisation: where the rim circle roughly is, before the sub-pixel rim fit.

Everything is done on the reference wheel plane Y = 0 of the camera's world frame. Seen through
the camera centre, a circle in any plane parallel to it (the real wheel plane, a few mm off)
lands on Y = 0 as an exact circle, so on a rectified view of that plane the rim is a circle of
almost known radius, whatever the camera's pitch and lens distortion.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import cv2
import numpy as np

from workers.vision.geometry import Camera
from workers.vision.result import Rejected

# Where a hub may be on the reference plane (world mm); larger offsets are a station fault.
HUB_X_RANGE_MM = (-200.0, 200.0)
HUB_Z_RANGE_MM = (150.0, 560.0)
# Lateral range of the real wheel plane relative to Y = 0 that the coarse search allows.
PLANE_OFFSET_RANGE_MM = (-40.0, 40.0)
RECTIFIED_MM_PER_PX = 3.0


@dataclass(frozen=True)
class RectifiedView:
    """A lookup from a grid on the plane Y = 0 into the half-resolution image."""

    x0_mm: float
    z_top_mm: float
    mm_per_px: float
    map_u: np.ndarray  # float32, half-resolution image coordinates
    map_v: np.ndarray

    def grid_to_plane(self, col: np.ndarray, row: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.x0_mm + col * self.mm_per_px, self.z_top_mm - row * self.mm_per_px


@dataclass(frozen=True)
class HubEstimate:
    """A rim circle on the reference plane Y = 0 (mm), good to a few mm."""

    centre_x_mm: float
    centre_z_mm: float
    radius_mm: float
    score: float
    localiser: str


class HubLocaliser(Protocol):
    name: str

    def locate(self, grey: np.ndarray, camera: Camera, view: RectifiedView, rim_radius_mm: float) -> HubEstimate: ...


def rectified_view(camera: Camera, max_rim_radius_mm: float = 280.0) -> RectifiedView:
    """Build the reference-plane lookup once per camera (the caller keeps it)."""
    margin = max_rim_radius_mm + 30.0
    x0, x1 = HUB_X_RANGE_MM[0] - margin, HUB_X_RANGE_MM[1] + margin
    z0, z1 = max(0.0, HUB_Z_RANGE_MM[0] - margin), HUB_Z_RANGE_MM[1] + margin
    cols = int(np.ceil((x1 - x0) / RECTIFIED_MM_PER_PX)) + 1
    rows = int(np.ceil((z1 - z0) / RECTIFIED_MM_PER_PX)) + 1
    xs = x0 + np.arange(cols) * RECTIFIED_MM_PER_PX
    zs = z1 - np.arange(rows) * RECTIFIED_MM_PER_PX
    gx, gz = np.meshgrid(xs, zs)
    pts = np.stack([gx, np.zeros_like(gx), gz], axis=-1)
    px = camera.project(pts)
    # half-resolution image: pixel centres map as u_half = (u + 0.5) / 2 - 0.5
    map_u = ((px[..., 0] + 0.5) / 2.0 - 0.5).astype(np.float32)
    map_v = ((px[..., 1] + 0.5) / 2.0 - 0.5).astype(np.float32)
    return RectifiedView(x0_mm=x0, z_top_mm=z1, mm_per_px=RECTIFIED_MM_PER_PX, map_u=map_u, map_v=map_v)


def rectify(grey: np.ndarray, view: RectifiedView) -> np.ndarray:
    half = cv2.resize(grey, (grey.shape[1] // 2, grey.shape[0] // 2), interpolation=cv2.INTER_AREA)
    return cv2.remap(half, view.map_u, view.map_v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)


def plane_radius_range_mm(camera: Camera, rim_radius_mm: float) -> tuple[float, float]:
    """The radius on Y = 0 of the recipe's rim over the wheel plane's offsets: a rim whose plane
    is at offset y looks like one of radius r * D / (D - y) on Y = 0 (D the camera's distance)."""
    d_cam = abs(camera.centre_world[1])
    radii = [rim_radius_mm * d_cam / (d_cam - off) for off in PLANE_OFFSET_RANGE_MM]
    return min(radii), max(radii)


class ClassicalHubLocaliser:
    """Circular Hough transform of known radius on the rectified reference plane.

    Each strong edge votes at the points one rim radius along and against its gradient
    (the rim is usually brighter than the tyre, but dark rims exist), for the few radii that
    the wheel plane's lateral range allows.
    """

    name = "classical"

    def locate(self, grey: np.ndarray, camera: Camera, view: RectifiedView, rim_radius_mm: float) -> HubEstimate:
        plane = rectify(grey, view).astype(np.float32)
        gx = cv2.Sobel(plane, cv2.CV_32F, 1, 0, ksize=3)
        gy = cv2.Sobel(plane, cv2.CV_32F, 0, 1, ksize=3)
        mag = cv2.magnitude(gx, gy)
        # every edge clearly above the noise votes once: a dark rim's faint edge counts as much
        # as the arch's bright one, so the circle with the most consistent edge wins
        threshold = max(2.0 * float(np.median(mag[::3, ::3])), 2.0)
        rows, cols = np.nonzero(mag > threshold)
        if rows.size < 50:
            raise Rejected("no_hub_found", "almost no edges on the wheel plane")
        weight = mag[rows, cols]
        ux = gx[rows, cols] / weight
        uy = gy[rows, cols] / weight
        rows, cols = rows.astype(np.float32), cols.astype(np.float32)
        r_lo, r_hi = (r / view.mm_per_px for r in plane_radius_range_mm(camera, rim_radius_mm))
        h, w = plane.shape
        xs, zs = view.grid_to_plane(np.arange(w), np.arange(h))
        allowed = ((zs >= HUB_Z_RANGE_MM[0]) & (zs <= HUB_Z_RANGE_MM[1]))[:, None] & (
            (xs >= HUB_X_RANGE_MM[0]) & (xs <= HUB_X_RANGE_MM[1])
        )[None, :]
        # The rim is brighter than the tyre (interfaces.md: where the bright rim meets the dark
        # tyre), so its edge gradients point at the centre; the other polarity only as a fallback.
        best = None
        for sign in (1.0, -1.0):
            radii = np.arange(np.floor(r_lo), np.ceil(r_hi) + 0.5, 1.0, dtype=np.float32)[:, None]
            vc = np.rint(cols + sign * radii * ux).astype(np.intp).ravel()
            vr = np.rint(rows + sign * radii * uy).astype(np.intp).ravel()
            inside = (vc >= 0) & (vc < w) & (vr >= 0) & (vr < h)
            acc: np.ndarray = np.bincount(vr[inside] * w + vc[inside], minlength=h * w).astype(np.float32)
            acc = cv2.GaussianBlur(acc.reshape(h, w), (0, 0), 2.0)
            acc = np.where(allowed, acc, 0)
            peak = int(np.argmax(acc))
            score = float(acc.flat[peak]) / (float(np.median(acc[allowed][::7])) + 1e-6)
            if best is None or score > best[0]:
                best = (score, acc, peak)
            if score >= 8.0:
                break
        assert best is not None  # both polarities were voted
        score, acc, peak = best
        pr, pc = divmod(peak, w)
        if score < 4.0:
            raise Rejected("no_hub_found", f"rim circle vote {score:.1f}x background")
        # sub-cell peak by centroid of the 3x3 neighbourhood
        r0, r1, c0, c1 = max(pr - 1, 0), min(pr + 2, h), max(pc - 1, 0), min(pc + 2, w)
        patch = acc[r0:r1, c0:c1]
        rr, cc = np.mgrid[r0:r1, c0:c1]
        pr_f = float((patch * rr).sum() / patch.sum())
        pc_f = float((patch * cc).sum() / patch.sum())
        cx, cz = view.grid_to_plane(np.array(pc_f), np.array(pr_f))
        return HubEstimate(
            centre_x_mm=float(cx),
            centre_z_mm=float(cz),
            radius_mm=rim_radius_mm,
            score=score,
            localiser=self.name,
        )
