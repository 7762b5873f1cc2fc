"""Calibration boards seen by a twin camera, with exact truth (the camera itself, the board's pose).

The board is a plane; each pixel's ray (the renderer's ray map, OpenCV distortion inverted) meets
it at a board point whose pattern is evaluated analytically. Pixels whose 3x3 neighbourhood holds
more than one surface (background, white board, dark feature) are re-rendered with the
renderer's N-rooks sub-pixel samples, and the radiance goes through the twin's sensor model
(optical blur, shot and read noise, 8-bit quantisation). Far cheaper than a wheel frame.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from sim.dataset import DONE_MARKER, SIM_VERSION, cache_folder, cache_key
from sim.render import aa_sample_offsets, encode_image, ray_map, sensor_readout, subpixel_rays
from workers.vision.calibration import BoardSpec, board_pose_to_dict
from workers.vision.config import Station
from workers.vision.geometry import Camera

ID_BACKGROUND, ID_WHITE, ID_DARK = 0, 1, 2
OUTLINE_SAMPLES = 64


@dataclass(frozen=True)
class BoardLook:
    """Photometry of a printed board under the station's light, in DN, and the camera's sensor."""

    white_dn: float = 190.0
    dark_dn: float = 18.0
    background_dn: float = 45.0
    gradient: float = 0.12  # relative illumination change across the board (light from one side)
    blur_sigma_px: float = 0.8
    electrons_per_dn: float = 40.0
    read_noise_dn: float = 1.5


def board_margin_mm(board: BoardSpec) -> float:
    return board.pitch_mm


def board_extent_mm(board: BoardSpec) -> tuple[float, float, float, float]:
    """(x0, y0, x1, y1) of the printed sheet on the board plane, margin included."""
    obj = board.object_points()
    m = board_margin_mm(board) + (board.pitch_mm if board.kind == "chessboard" else 0.0)
    return (float(obj[:, 0].min() - m), float(obj[:, 1].min() - m), float(obj[:, 0].max() + m),
            float(obj[:, 1].max() + m))


def _pattern_ids(board: BoardSpec, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    x0, y0, x1, y1 = board_extent_mm(board)
    on_board = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
    p = board.pitch_mm
    if board.kind == "chessboard":
        # inner corners at (c p, r p): squares alternate with the square [0, p) x [0, p) dark
        inside = (x >= -p) & (x < board.cols * p) & (y >= -p) & (y < board.rows * p)
        dark = inside & ((np.floor(x / p) + np.floor(y / p)) % 2 == 0)
    else:
        radius = (board.dot_diameter_mm or 0.5 * p) / 2.0
        r = np.clip(np.round(y / p), 0, board.rows - 1)
        if board.kind == "acircles":
            c = np.clip(np.round((x / p - r % 2) / 2.0), 0, board.cols - 1)
            cx = (2 * c + r % 2) * p
        else:
            c = np.clip(np.round(x / p), 0, board.cols - 1)
            cx = c * p
        dark = (x - cx) ** 2 + (y - r * p) ** 2 <= radius * radius
    ids = np.where(on_board, ID_WHITE, ID_BACKGROUND).astype(np.uint8)
    ids[on_board & dark] = ID_DARK
    return ids


def _board_hits(camera: Camera, R_wb: np.ndarray, t_wb: np.ndarray, dx, dy, dz):
    """Board-plane coordinates (x, y) where rays from the camera centre meet the board."""
    d = np.stack([dx, dy, dz], axis=-1).astype(np.float64)
    normal = R_wb[:, 2]
    offset = t_wb - camera.centre_world
    s = (offset @ normal) / (d @ normal)
    rel = s[:, None] * d - offset
    x = rel @ R_wb[:, 0]
    y = rel @ R_wb[:, 1]
    x[s <= 0] = np.inf  # behind the camera
    return x, y


def _radiance(board: BoardSpec, look: BoardLook, ids: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    x0, y0, x1, y1 = board_extent_mm(board)
    xn = np.where(np.isfinite(x), (x - 0.5 * (x0 + x1)) / max(x1 - x0, 1e-9), 0.0)
    yn = np.where(np.isfinite(y), (y - 0.5 * (y0 + y1)) / max(y1 - y0, 1e-9), 0.0)
    light = 1.0 + look.gradient * (0.8 * xn + 0.6 * yn)
    value = np.choose(ids, [np.full(ids.shape, look.background_dn), look.white_dn * light, look.dark_dn * light])
    return value.astype(np.float32)


def render_board(camera: Camera, board: BoardSpec, R_wb: np.ndarray, t_wb: np.ndarray,
                 noise_rng: np.random.Generator, look: BoardLook = BoardLook()) -> np.ndarray:
    """uint8 mono image of the board at pose X_world = R_wb @ X_board + t_wb."""
    R_wb = np.asarray(R_wb, float)
    t_wb = np.asarray(t_wb, float)
    rays = ray_map(camera)
    height, width = camera.height, camera.width
    rad = np.full((height, width), look.background_dn, np.float32)
    ids_img = np.zeros((height, width), np.uint8)

    # only the board's projected box is traced (its outline through the lens, a few px of slack)
    x0, y0, x1, y1 = board_extent_mm(board)
    s = np.linspace(0.0, 1.0, OUTLINE_SAMPLES)
    edge = np.concatenate([np.stack([x0 + (x1 - x0) * s, np.full_like(s, y0)], 1),
                           np.stack([x0 + (x1 - x0) * s, np.full_like(s, y1)], 1),
                           np.stack([np.full_like(s, x0), y0 + (y1 - y0) * s], 1),
                           np.stack([np.full_like(s, x1), y0 + (y1 - y0) * s], 1)])
    world = edge[:, :1] * R_wb[:, 0] + edge[:, 1:] * R_wb[:, 1] + t_wb
    if np.any(camera.world_to_camera(world)[:, 2] <= 0):
        raise ValueError("the board reaches behind the camera")
    uv = camera.project(world)
    u_lo, v_lo = (max(math.floor(c) - 3, 0) for c in uv.min(axis=0))
    u_hi, v_hi = (min(math.ceil(c) + 4, lim) for c, lim in zip(uv.max(axis=0), (width, height)))
    if u_lo >= u_hi or v_lo >= v_hi:
        return sensor_readout(rad, look.blur_sigma_px, look.electrons_per_dn, look.read_noise_dn, noise_rng)
    box = rays[v_lo + 1:v_hi + 1, u_lo + 1:u_hi + 1].reshape(-1, 3)
    x, y = _board_hits(camera, R_wb, t_wb, box[:, 0], box[:, 1], box[:, 2])
    ids = _pattern_ids(board, x, y)
    shape = (v_hi - v_lo, u_hi - u_lo)
    rad[v_lo:v_hi, u_lo:u_hi] = _radiance(board, look, ids, x, y).reshape(shape)
    ids_img[v_lo:v_hi, u_lo:u_hi] = ids.reshape(shape)

    kernel = np.ones((3, 3), np.uint8)
    mixed = cv2.dilate(ids_img, kernel) != cv2.erode(ids_img, kernel)
    ev, eu = np.nonzero(mixed)
    offsets = aa_sample_offsets()
    if ev.size:
        dx, dy, dz = subpixel_rays(rays, ev, eu, offsets)
        sx, sy = _board_hits(camera, R_wb, t_wb, dx, dy, dz)
        values = _radiance(board, look, _pattern_ids(board, sx, sy), sx, sy)
        rad[ev, eu] = values.reshape(ev.size, len(offsets)).mean(axis=1)
    return sensor_readout(rad, look.blur_sigma_px, look.electrons_per_dn, look.read_noise_dn, noise_rng)


def pose_in_world(camera: Camera, R_cb: np.ndarray, t_cb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A board pose in the camera frame (X_cam = R_cb X_board + t_cb) -> its pose in the world."""
    R_wb = camera.R.T @ R_cb
    t_wb = camera.R.T @ (np.asarray(t_cb, float) - camera.t)
    return R_wb, t_wb


def _axis_rotation(axis: int, angle_deg: float) -> np.ndarray:
    return cv2.Rodrigues(np.eye(3)[axis] * math.radians(angle_deg))[0]


def intrinsic_poses(camera: Camera, board: BoardSpec, distance_mm: float, seed: int = 0,
                    grid: tuple[int, int] = (3, 3), tilt_deg: float = 25.0) -> list[tuple[np.ndarray, np.ndarray]]:
    """Board poses in the camera frame for an intrinsic calibration: the board centred on a grid
    of image positions (reaching the corners), tilted towards the image centre and alternately
    about the other axis, at distances scattered around `distance_mm`, plus a near, a far and a
    steep view in the middle. Poses where the board would leave the image are pulled inwards."""
    rng = np.random.default_rng([seed, 0xB0A2D])
    obj = board.object_points()
    centre_board = 0.5 * (obj.min(axis=0) + obj.max(axis=0))
    x0, y0, x1, y1 = board_extent_mm(board)
    corners = np.array([[x0, y0, 0], [x1, y0, 0], [x0, y1, 0], [x1, y1, 0]]) - centre_board
    w, h = camera.width, camera.height
    nx, ny = grid
    plan = []
    for j in range(ny):
        for i in range(nx):
            a = (i / (nx - 1) - 0.5) * 2 if nx > 1 else 0.0
            b = (j / (ny - 1) - 0.5) * 2 if ny > 1 else 0.0
            plan.append((a, b, -b * tilt_deg + rng.normal(0, 5), a * tilt_deg + rng.normal(0, 5),
                         distance_mm * rng.uniform(0.9, 1.1)))
    plan += [(0.0, 0.0, 0.0, 0.0, distance_mm * 0.8), (0.0, 0.0, 35.0, -10.0, distance_mm),
             (0.0, 0.0, -10.0, 35.0, distance_mm * 1.15)]
    poses = []
    for a, b, tilt_x, tilt_y, dist in plan:
        R_cb = _axis_rotation(0, tilt_x) @ _axis_rotation(1, tilt_y) @ _axis_rotation(2, rng.normal(0, 4))
        for reach in np.linspace(1.0, 0.0, 21):
            u = 0.5 * w + a * reach * 0.5 * w
            v = 0.5 * h + b * reach * 0.5 * h
            ray = np.array([(u - camera.K[0, 2]) / camera.K[0, 0], (v - camera.K[1, 2]) / camera.K[1, 1], 1.0])
            t_cb = ray * dist - R_cb @ centre_board
            cam_pts = (corners + centre_board) @ R_cb.T + t_cb
            if np.any(cam_pts[:, 2] <= 0):
                continue
            uv = cam_pts[:, :2] / cam_pts[:, 2:] * [camera.K[0, 0], camera.K[1, 1]] + camera.K[:2, 2]
            if np.all((uv[:, 0] > 4) & (uv[:, 0] < w - 5) & (uv[:, 1] > 4) & (uv[:, 1] < h - 5)):
                poses.append((R_cb, t_cb))
                break
    return poses


def fixture_pose(camera: Camera, board: BoardSpec, centre_height_mm: float = 520.0) -> tuple[np.ndarray, np.ndarray]:
    """The extrinsic fixture's board pose in the world (X_world = R X_board + t): upright in the
    wheel plane (Y = 0) above the nominal hub, centred `centre_height_mm` up, its columns running
    to the camera's right and its rows downwards, so it reads upright in the image."""
    s = float(camera.outboard_sign)
    x_axis, y_axis = np.array([-s, 0.0, 0.0]), np.array([0.0, 0.0, -1.0])
    R_wb = np.stack([x_axis, y_axis, np.cross(x_axis, y_axis)], axis=1)
    obj = board.object_points()
    t_wb = np.array([0.0, 0.0, centre_height_mm]) - R_wb @ (0.5 * (obj.min(axis=0) + obj.max(axis=0)))
    return R_wb, t_wb


FIXTURE_IMAGE = "fixture.png"
BOARD_POSE_FILE = "board_pose.json"


def write_board_views(out_dir: Path, station: Station, position: str, board: BoardSpec, distance_mm: float,
                      seed: int = 0) -> int:
    """views/*.png (intrinsic poses), fixture.png with board_pose.json, and station.json (the truth)."""
    camera = station.cameras[position]
    out_dir = Path(out_dir)
    (out_dir / "views").mkdir(parents=True, exist_ok=True)
    poses = intrinsic_poses(camera, board, distance_mm, seed=seed)
    for k, (R_cb, t_cb) in enumerate(poses):
        R_wb, t_wb = pose_in_world(camera, R_cb, t_cb)
        image = render_board(camera, board, R_wb, t_wb, np.random.default_rng([seed, k]))
        (out_dir / "views" / f"{position}_view{k:02d}.png").write_bytes(encode_image(image, "png"))
    R_wb, t_wb = fixture_pose(camera, board)
    image = render_board(camera, board, R_wb, t_wb, np.random.default_rng([seed, 0xF1]))
    (out_dir / FIXTURE_IMAGE).write_bytes(encode_image(image, "png"))
    (out_dir / BOARD_POSE_FILE).write_text(json.dumps(board_pose_to_dict(R_wb, t_wb), indent=2) + "\n")
    (out_dir / "station.json").write_text(json.dumps(station.to_dict(), indent=2) + "\n")
    return len(poses)


def cached_board_views(station: Station, position: str, board: BoardSpec, distance_mm: float = 1000.0,
                       seed: int = 0) -> Path:
    """write_board_views into a folder under .cache/sim/ keyed by every parameter, reused when complete."""
    doc = {"version": SIM_VERSION, "kind": "boards", "camera": station.to_dict()["cameras"][position],
           "position": position, "board": board.to_dict(), "distance_mm": distance_mm, "seed": seed,
           "look": BoardLook().__dict__}
    out_dir, complete = cache_folder(f"boards-{cache_key(doc)}")
    if complete:
        return out_dir
    write_board_views(out_dir, Station(station.station_id, {position: station.cameras[position]}), position, board,
                      distance_mm, seed)
    (out_dir / DONE_MARKER).write_text("ok\n")
    return out_dir
