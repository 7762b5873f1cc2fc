"""Ray-cast renderer of one wheel-station frame, with exact ground truth.

Each pixel's world ray comes from Camera.pixel_rays (OpenCV distortion inverted by Newton) and is
intersected with the scene front to back: body panel in the lip plane -> tyre sidewall / rim flange
/ hubcap / spoke face (surfaces of revolution about the axle, solved by vectorised Newton) -> brake
caliper, disc and rim barrel behind the spoke gaps -> wheel-well liner -> floor. Pixels whose 3x3
neighbourhood holds more than one surface id are re-rendered with 32 N-rooks samples, so straight
horizontal and vertical edges are quantised at 1/32 px.

Photometry is linear in DN at a fixed exposure: a white panel (albedo 0.8) at 1000 lux gives
~190 DN; bright paints saturate around 1350 lux and above.
"""

from __future__ import annotations

import hashlib
import math
import os
from dataclasses import dataclass, replace
from functools import lru_cache, cache
from pathlib import Path

import cv2
import numpy as np

from sim.scene import CarInstance, arch_edge_z, arch_top_z
from workers.vision.config import VehicleModel
from workers.vision.geometry import Camera

RIM_EDGE_POINTS = 1440
AA_SAMPLES = 32
AA_CHUNK_PIXELS = 32768
WHITE_ALBEDO = 0.80
LED_DIFFUSE_LUX = 60.0  # the station's light bar, as seen by a surface facing the camera
DN_PER_ALBEDO_LUX = 190.0 / (WHITE_ALBEDO * (1000.0 + LED_DIFFUSE_LUX))
EXPOSURE_MS = 2.0
LUMINANCE = np.array([0.2126, 0.7152, 0.0722], dtype=np.float32)  # linear RGB -> mono sensor

# surface ids (the anti-aliasing pass refines pixels where these change)
ID_NONE, ID_PANEL, ID_LIP_BAND, ID_CLADDING, ID_DOOR_GAP = 0, 1, 2, 3, 4
ID_LINER, ID_FLOOR, ID_TYRE, ID_FLANGE, ID_SPOKE = 5, 6, 7, 8, 9
ID_HUB_FACE, ID_HUBCAP, ID_HUBCAP_SLOT, ID_DISC, ID_CALIPER = 10, 11, 12, 13, 14
ID_BARREL, ID_CAVITY, ID_CENTRE_CAP, ID_BOLT, ID_DARK = 15, 16, 17, 18, 19
ID_SPOKE_SIDE, ID_MUD_FLAP = 20, 21
RIM_FINISH_RGB_DARK_SIDES = (0.09, 0.09, 0.095)  # machined rims: the spokes' sides stay painted
# Anti-aliasing compares classes, not ids: the dim surfaces deep in the wheel well and under the
# car (liner, floor, underbody, knuckle cavity) meet in soft, low-contrast boundaries only.
AA_CLASS = np.arange(256, dtype=np.uint8)
PANEL_EDGE_REACH_MM = 250.0  # how far above the arch the panel's shading still depends on the edge
AA_CLASS[[ID_FLOOR, ID_DARK, ID_CAVITY]] = ID_LINER


# ------------------------------------------------------------------------------------------------
# per-camera ray map (sim may cache; the pipeline may not)
_RAY_MAPS: dict[tuple, np.ndarray] = {}
RAY_MAP_VERSION = "1"  # bump if the ray map's layout or scaling changes


def _camera_key(camera: Camera) -> tuple:
    return (tuple(camera.image_size), camera.K.tobytes(), camera.dist.tobytes(), camera.R.tobytes(),
            camera.t.tobytes())


def ray_map(camera: Camera) -> np.ndarray:
    """World ray directions for pixels v = -1..H, u = -1..W, shape (H+2, W+2, 3), float32.

    Directions are scaled to unit camera-z (not unit length): then they are exactly linear in the
    ideal image coordinates, which makes sub-pixel interpolation (first order) accurate to ~1e-5 px.
    """
    key = _camera_key(camera)
    cached = _RAY_MAPS.get(key)
    if cached is not None:
        return cached
    disk = _ray_map_file(key)
    if disk is not None and disk.exists():
        try:
            loaded = np.load(disk)
            if loaded.shape == (camera.height + 2, camera.width + 2, 3) and loaded.dtype == np.float32:
                _RAY_MAPS[key] = loaded
                return loaded
        except (OSError, ValueError):
            pass  # a damaged cache file is recomputed below
    out = _compute_ray_map(camera)
    _RAY_MAPS[key] = out
    if disk is not None:
        try:
            disk.parent.mkdir(parents=True, exist_ok=True)
            partial = disk.with_suffix(f".{os.getpid()}.tmp")
            with open(partial, "wb") as fh:
                np.save(fh, out)
            os.replace(partial, disk)  # atomic: concurrent renderers never read half a file
        except OSError:
            pass  # a read-only cache only costs time
    return out


def _ray_map_file(key: tuple) -> Path | None:
    if os.environ.get("WHEELARCH_SIM_RAY_CACHE", "1") == "0":
        return None
    digest = hashlib.sha256(repr(key).encode() + RAY_MAP_VERSION.encode()).hexdigest()[:20]
    root = os.environ.get("WHEELARCH_CACHE_DIR")
    base = Path(root) if root else Path(__file__).resolve().parents[1] / ".cache" / "sim"
    return base / "rays" / f"{digest}.npy"


def _compute_ray_map(camera: Camera) -> np.ndarray:
    width, height = camera.width, camera.height
    us = np.arange(-1, width + 1, dtype=np.float64)
    out = np.empty((height + 2, width + 2, 3), dtype=np.float32)
    axis = camera.R[2]
    rows_per_chunk = 128
    for v_start in range(-1, height + 1, rows_per_chunk):
        vs = np.arange(v_start, min(v_start + rows_per_chunk, height + 1), dtype=np.float64)
        grid = np.stack(np.meshgrid(us, vs), axis=-1)
        rays = camera.pixel_rays(grid)
        rays = rays / (rays @ axis)[..., None]
        out[v_start + 1: v_start + 1 + len(vs)] = rays.astype(np.float32)
    return out


# ------------------------------------------------------------------------------------------------
# ground truth
def rim_edge_points(car: CarInstance, count: int = RIM_EDGE_POINTS) -> np.ndarray:
    """World points on the visible rim flange edge circle (plane Y = hub_y)."""
    angle = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    return np.stack([car.hub_x + car.rim_radius_mm * np.cos(angle),
                     np.full(count, car.hub_y),
                     car.hub_z + car.rim_radius_mm * np.sin(angle)], axis=-1)


def truth_for(camera: Camera, model: VehicleModel, car: CarInstance) -> dict:
    """Geometric ground truth of a frame (interfaces.md), without rendering."""
    hub_px = camera.project(car.hub_centre)
    edge_px = camera.project(rim_edge_points(car))
    rim_radius_px = float(np.mean(np.linalg.norm(edge_px - hub_px, axis=-1)))
    arch_px = camera.project(car.arch_point)
    return {
        "camera": car.position,
        "model": model.code,
        "arch_height_mm": round(float(car.arch_height_mm), 3),
        "hub_center_px": [round(float(hub_px[0]), 3), round(float(hub_px[1]), 3)],
        "rim_radius_px": round(rim_radius_px, 3),
        "arch_point_px": [round(float(arch_px[0]), 3), round(float(arch_px[1]), 3)],
        "lux": round(float(car.lux), 1),
        "dust_mg_m3": round(float(car.dust_mg_m3), 2),
        "speed_m_s": round(float(car.speed_m_s), 3),
        "rim_box_px": [round(float(edge_px[:, 0].min()), 3), round(float(edge_px[:, 1].min()), 3),
                       round(float(edge_px[:, 0].max()), 3), round(float(edge_px[:, 1].max()), 3)],
    }


# ------------------------------------------------------------------------------------------------
# procedural textures, sampled in world millimetres
@cache
def _noise_texture(sigma_texels: float, size: int = 512, seed: int = 7) -> np.ndarray:
    """Tileable Gaussian-filtered noise, zero mean, unit standard deviation."""
    rng = np.random.default_rng(seed + int(sigma_texels * 1000))
    white = rng.standard_normal((size, size))
    freq = np.fft.fftfreq(size)
    fy, fx = np.meshgrid(freq, freq, indexing="ij")
    kernel = np.exp(-2.0 * (np.pi * sigma_texels) ** 2 * (fx * fx + fy * fy))
    smooth = np.real(np.fft.ifft2(np.fft.fft2(white) * kernel))
    smooth = (smooth - smooth.mean()) / smooth.std()
    return smooth.astype(np.float32)


def _sample(texture: np.ndarray, col: np.ndarray, row: np.ndarray, wrap: bool = True) -> np.ndarray:
    """Bilinear lookup of a 2-D texture at float (col, row), any array shape."""
    shape = col.shape
    n = col.size
    if n == 0:
        return np.zeros(shape, np.float32)
    cols = 2048
    rows = -(-n // cols)
    map_c = np.zeros(rows * cols, np.float32)
    map_r = np.zeros(rows * cols, np.float32)
    map_c[:n] = col.ravel()
    map_r[:n] = row.ravel()
    border = cv2.BORDER_WRAP if wrap else cv2.BORDER_CONSTANT
    out = cv2.remap(texture, map_c.reshape(rows, cols), map_r.reshape(rows, cols), cv2.INTER_LINEAR,
                    borderMode=border, borderValue=0)
    return out.reshape(-1)[:n].reshape(shape)


def _noise(x_mm: np.ndarray, z_mm: np.ndarray, mm_per_texel: float, sigma_texels: float,
           offset: tuple[float, float]) -> np.ndarray:
    """Smooth noise at world (x, z) mm. remap keeps coordinates as 16-bit fixed point, so the
    per-car offset is wrapped into one texture tile and scene coordinates (|x| < 3 m at
    >= 0.1 mm/texel) stay inside +-32767 texels, where BORDER_WRAP tiles the texture."""
    tex = _noise_texture(sigma_texels)
    tile = tex.shape[0] * mm_per_texel
    ox, oz = offset[0] % tile, offset[1] % tile
    return _sample(tex, (x_mm + ox) / mm_per_texel, (z_mm + oz) / mm_per_texel)


@lru_cache(maxsize=64)
def _lettering_strip(text: str) -> tuple[np.ndarray, float, float]:
    """Text rendered into a strip; returns (strip 0..1, cap top row, cap height in rows)."""
    font, scale, thickness = cv2.FONT_HERSHEY_DUPLEX, 1.6, 3
    (w, h), _ = cv2.getTextSize(text, font, scale, thickness)
    pad = 8
    strip = np.zeros((h + 2 * pad + 8, w + 2 * pad), np.uint8)
    cv2.putText(strip, text, (pad, pad + h), font, scale, 255, thickness, cv2.LINE_AA)
    return (strip.astype(np.float32) / 255.0, float(pad), float(h))


def _smoothstep(edge0: float, edge1: float, x: np.ndarray) -> np.ndarray:
    u = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


# ------------------------------------------------------------------------------------------------
# surfaces of revolution about the axle: Y = hub_y + s * g(r)
def _sidewall_profile(car: CarInstance):
    r_rim, height = car.rim_radius_mm, car.tyre_radius_mm - car.rim_radius_mm
    bulge, shoulder = car.sidewall_bulge_mm, car.shoulder_drop_mm

    def profile(r):
        u = np.clip((r - r_rim) / height, -0.5, 1.5)  # bounded far outside, for Newton's sake
        g = -3.0 + bulge * 4.0 * u * (1.0 - u) - shoulder * u * u * u
        dg = (bulge * 4.0 * (1.0 - 2.0 * u) - 3.0 * shoulder * u * u) / height
        return g, dg

    return profile


def _flange_profile(car: CarInstance):
    r_rim, slope = car.rim_radius_mm, car.flange_slope

    def profile(r):
        return -slope * (r_rim - r), np.full_like(r, slope)

    return profile


def _face_depth_at_flange(car: CarInstance) -> float:
    return car.flange_slope * car.flange_width_mm


def _face_profile(car: CarInstance):
    """Spoke / disc face: from the flange ring's inner edge down to the recessed hub face."""
    r_inner = car.rim_inner_radius_mm
    r_hub = car.hub_face_radius_mm
    span = r_inner - r_hub
    start = _face_depth_at_flange(car)
    extra = max(car.rim_recess_mm - start, 0.0)
    # dish shape between linear (power 1, a cone) and quadratic (power 2): (2-p) w + (p-1) w^2
    linear, quadratic = 2.0 - car.dish_power, car.dish_power - 1.0

    def profile(r):
        w = np.clip((r_inner - r) / span, 0.0, 1.0)
        g = -(start + extra * w * (linear + quadratic * w))
        inside = (w > 0.0) & (w < 1.0)
        dg = np.where(inside, (extra / span) * (linear + 2.0 * quadratic * w), np.float32(0.0))
        return g, dg

    return profile


def _hubcap_profile(car: CarInstance):
    radius, proud = car.hubcap_radius_mm, car.hubcap_proud_mm

    def profile(r):
        q = np.minimum(r / radius, 1.5)
        g = -2.0 + (proud + 2.0) * (1.0 - q ** 4)
        dg = -(proud + 2.0) * 4.0 * q ** 3 / radius
        return g, dg

    return profile


def _solve_revolution(fr: _Frame, dx, dy, dz, profile, iterations: int = 3):
    """Newton on t for C + t*d lying on Y = hub_y + s*g(r); returns t (inf: no hit), rel x, rel z, r, g'."""
    with np.errstate(all="ignore"):
        return _newton_revolution(fr, dx, dy, dz, profile, iterations)


def _newton_revolution(fr: _Frame, dx, dy, dz, profile, iterations: int):
    y0, s = fr.car.hub_y, fr.s
    t = (y0 - fr.cy) / dy
    x = fr.cx + t * dx - fr.car.hub_x
    z = fr.cz + t * dz - fr.car.hub_z
    r = np.sqrt(x * x + z * z)
    g, dg = profile(r)
    t = (y0 + s * g - fr.cy) / dy
    for _ in range(iterations):
        x = fr.cx + t * dx - fr.car.hub_x
        z = fr.cz + t * dz - fr.car.hub_z
        r = np.sqrt(x * x + z * z) + np.float32(1e-6)
        g, dg = profile(r)
        h = fr.cy + t * dy - (y0 + s * g)
        dr_dt = (x * dx + z * dz) / r
        dh = dy - s * dg * dr_dt
        # far outside a profile's domain its slope can be anything: fall back to a fixed-point step
        dh = np.where(dh * dy > 0.25 * dy * dy, dh, dy)
        t = t - h / dh
    x = fr.cx + t * dx - fr.car.hub_x
    z = fr.cz + t * dz - fr.car.hub_z
    r = np.sqrt(x * x + z * z)
    g, dg = profile(r)
    # rays that did not converge (only possible far outside a surface's domain) hit nothing
    converged = np.abs(fr.cy + t * dy - (y0 + s * g)) < 0.01
    t = np.where(converged, t, np.float32(np.inf))
    return t, x, z, r, dg


# ------------------------------------------------------------------------------------------------
@dataclass
class _Frame:
    """Per-frame constants shared by every ray of one render.

    Shading is scalar: a ray's radiance is `diffuse * palette[id] + white`, because every surface
    has one colour (paint, rim finish, caliper...) that textures only modulate. Colour enters once,
    at the end, through the palette (C = 1 luminance for mono, C = 3 linear RGB for colour).
    """

    car: CarInstance
    cx: float
    cy: float
    cz: float
    s: float
    channels: int
    lux: float
    light_bar_intensity_dn: float
    lettering_strip: np.ndarray
    lettering_top: float
    lettering_cap: float
    palette: np.ndarray  # (PALETTE_SIZE, channels) colour per surface id


PALETTE_SIZE = 32


def _palette(car: CarInstance, channels: int) -> np.ndarray:
    rgb = np.ones((PALETTE_SIZE, 3), np.float32)
    rgb[[ID_PANEL, ID_LIP_BAND]] = car.paint_rgb
    rgb[ID_CLADDING] = car.cladding_rgb
    rgb[ID_MUD_FLAP] = car.mud_flap_rgb
    rgb[ID_FLOOR] = (1.0, 0.98, 0.95)
    rgb[[ID_FLANGE, ID_SPOKE, ID_HUB_FACE, ID_HUBCAP_SLOT]] = car.rim_rgb
    rgb[ID_SPOKE_SIDE] = RIM_FINISH_RGB_DARK_SIDES if car.rim_finish == "machined" else car.rim_rgb
    rgb[ID_HUBCAP] = car.hubcap_rgb
    rgb[ID_DISC] = (1.0, 0.98, 0.96)
    rgb[ID_CALIPER] = car.caliper_rgb
    rgb[ID_BARREL] = car.barrel_rgb
    if channels == 1:
        return (rgb @ LUMINANCE)[:, None].astype(np.float32)
    return rgb


def _env_light(ref_z: np.ndarray) -> np.ndarray:
    """Brightness of the hall seen in a mirror direction: bright ceiling, dim walls, dark floor."""
    return (0.25 + 1.0 * _smoothstep(-0.35, 0.9, ref_z)).astype(np.float32)


def _revolution_normal(fr: _Frame, x, z, r, dg):
    """Unit normal (towards the camera side) of Y = y0 + s*g(r)."""
    inv_r = 1.0 / np.maximum(r, 1e-3)
    nx = -dg * x * inv_r
    nz = -dg * z * inv_r
    ny = np.full_like(nx, fr.s)
    norm = 1.0 / np.sqrt(nx * nx + ny * ny + nz * nz)
    return nx * norm, ny * norm, nz * norm


def _reflect_z(dx, dy, dz, nx, ny, nz):
    inv = 1.0 / np.sqrt(dx * dx + dy * dy + dz * dz)
    ux, uy, uz = dx * inv, dy * inv, dz * inv
    dot = ux * nx + uy * ny + uz * nz
    return uz - 2.0 * dot * nz, uy - 2.0 * dot * ny


def _shade_panel(fr: _Frame, x, z, edge_z, dx, dy, dz):
    """Paint (or cladding) in the lip plane; edge_z: the arch edge at x (-inf far from the arch).

    Returns (diffuse, white, ids)."""
    car = fr.car
    n = x.size
    ids = np.full(n, ID_PANEL, np.uint8)
    irradiance = fr.lux + LED_DIFFUSE_LUX
    dz_edge = z - edge_z
    # the bands only exist near the arch: evaluate the grown edge curves there only
    near = np.flatnonzero(z < arch_top_z(car, max(car.cladding_mm, car.lip_band_mm) + 1.0))
    x_near, z_near = x[near], z[near]
    crease = 1.0 + car.crease_strength * np.tanh((z - car.crease_z) / 6.0)
    # the fender flares out just above the arch and faces slightly down there
    flare = 1.0 - 0.10 * np.exp(-np.clip(dz_edge, 0.0, 1e4) / 45.0)
    if car.paint_metallic > 0:
        flakes = 1.0 + car.paint_metallic * _noise(x, z, 0.25, 0.6, car.texture_offset)
    else:
        flakes = np.ones(n, np.float32)
    diffuse = ((DN_PER_ALBEDO_LUX * irradiance) * crease * flare * flakes).astype(np.float32)

    # clear coat: the hall mirrored in the panel, plus the station's LED bar
    clearcoat = 0.045 * car.paint_gloss
    wave = 0.0025 * _noise(x, z, 6.0, 6.0, (car.texture_offset[1], car.texture_offset[0]))
    bar_y = fr.cy - fr.s * 60.0
    tau = (bar_y - car.lip_plane_y) / (-dy)
    z_ref = z + tau * dz + 2.0 * tau * wave
    x_ref = x + tau * dx
    half = 22.0 + car.light_bar_blur_mm
    band = _smoothstep(half + car.light_bar_blur_mm, half - car.light_bar_blur_mm, np.abs(z_ref - car.light_bar_z))
    band = band * _smoothstep(1300.0, 1000.0, np.abs(x_ref))
    ref_z = dz / np.sqrt(dx * dx + dy * dy + dz * dz)
    env = (DN_PER_ALBEDO_LUX * fr.lux * clearcoat * 0.6) * _env_light(ref_z)
    white = (fr.light_bar_intensity_dn * car.paint_gloss * band + env).astype(np.float32)

    lip_band = np.zeros(n, bool)
    lip_band[near] = z_near < arch_edge_z(car, x_near, car.lip_band_mm)
    if car.cladding_mm > 0:
        cladding = np.zeros(n, bool)
        cladding[near] = z_near < arch_edge_z(car, x_near, car.cladding_mm)
        if np.any(cladding):
            grain = 1.0 + 0.12 * _noise(x[cladding], z[cladding], 0.5, 1.2, car.texture_offset)
            edge_band = lip_band[cladding] & car.cladding_sheen
            gain = np.where(edge_band, np.float32(car.lip_band_gain), np.float32(1.0))
            diffuse[cladding] = (DN_PER_ALBEDO_LUX * irradiance) * grain * gain
            # the moulded lip of the cladding faces down to the light bar: a faint sheen line
            # (a plain-cut band has none: its lower edge shows by its tone against the well alone)
            sheen = max(0.6 * car.lip_band_spec_dn, 8.0)
            white[cladding] = np.where(edge_band, np.float32(sheen), np.float32(0.0))
            ids[cladding] = ID_CLADDING
        lip_band &= cladding & car.cladding_sheen
        ids[lip_band] = ID_LIP_BAND
    elif np.any(lip_band):
        diffuse[lip_band] = (DN_PER_ALBEDO_LUX * irradiance * car.lip_band_gain) * flakes[lip_band]
        white[lip_band] = car.lip_band_spec_dn * car.paint_gloss
        ids[lip_band] = ID_LIP_BAND
    if car.door_gap_x is not None:
        gap = (np.abs(x - car.door_gap_x) < 2.5) & (z > car.sill_z + 25.0)
        if np.any(gap):
            diffuse[gap] = DN_PER_ALBEDO_LUX * 0.012 * irradiance
            white[gap] = 0.0
            ids[gap] = ID_DOOR_GAP
    return diffuse, white, ids


def _tyre_shading(fr: _Frame, x, z, r, dg, dx, dy, dz):
    """Rubber with raised lettering (grey: diffuse only)."""
    car = fr.car
    abs_z = z + car.hub_z
    nx, ny, nz = _revolution_normal(fr, x, z, r, dg)
    grain = 1.0 + 0.08 * _noise(x, z, 0.3, 0.8, car.texture_offset)
    # raised lettering on an arc at mid-sidewall, read clockwise along the top as the viewer sees it
    strip, top_row, cap_rows = fr.lettering_strip, fr.lettering_top, fr.lettering_cap
    mm_per_row = car.lettering_height_mm / cap_rows
    r_text = car.rim_radius_mm + 0.52 * (car.tyre_radius_mm - car.rim_radius_mm)
    r_outer = r_text + 0.5 * car.lettering_height_mm
    letters = np.zeros(x.size, np.float32)
    band = np.flatnonzero((r < r_outer + 1.0) & (r > r_outer - car.lettering_height_mm * 1.4))
    if band.size:
        view_angle = np.arctan2(z[band], -fr.s * x[band])
        along = np.mod(car.lettering_angle_rad - view_angle, np.float32(math.pi))
        col = along * (r_text / mm_per_row)
        row = top_row + (r_outer - r[band]) / mm_per_row
        letters[band] = _sample(strip, col, row, wrap=False)
    if car.lettering_white:
        albedo = car.tyre_albedo * grain * (1.0 - letters) + 0.55 * letters
    else:
        albedo = car.tyre_albedo * grain * (1.0 + (car.lettering_gain - 1.0) * letters)
    # under the fender the sidewall sees less of the hall
    occlusion = 1.0 - 0.55 * _smoothstep(0.25 * car.tyre_radius_mm, car.arch_height_mm - car.hub_z, z)
    occlusion *= 0.55 + 0.45 * _smoothstep(0.0, 90.0, abs_z)
    facing = 0.8 + 0.35 * nz
    irradiance = fr.lux * occlusion * facing + LED_DIFFUSE_LUX * np.maximum(ny * fr.s, 0.0)
    ref_z, _ = _reflect_z(dx, dy, dz, nx, ny, nz)
    sheen = 0.012 * fr.lux * _env_light(ref_z) * occlusion
    return (DN_PER_ALBEDO_LUX * (albedo * irradiance + sheen)).astype(np.float32)


def _metal_shading(fr: _Frame, nx, ny, nz, dx, dy, dz, occlusion, specular=0.65):
    """Painted/polished alloy: diffuse hall light plus a mirror term of the hall and the LED bar.

    Returns (diffuse, white): the glint of the LED bar is partly white (clear coat)."""
    ref_z, ref_y = _reflect_z(dx, dy, dz, nx, ny, nz)
    env = _env_light(ref_z)
    # the light bar stands beside the camera: mirror directions back towards it catch it
    glint = _smoothstep(0.93, 0.995, ref_y * fr.s) * _smoothstep(-0.05, 0.25, ref_z)
    diffuse_share = (1.0 - specular) * (0.75 + 0.35 * nz)
    light = DN_PER_ALBEDO_LUX * (fr.lux * occlusion * (diffuse_share + specular * env)
                                 + LED_DIFFUSE_LUX * np.maximum(ny * fr.s, 0.0))
    glint_dn = (0.35 * fr.light_bar_intensity_dn) * glint * occlusion
    return (light + glint_dn).astype(np.float32), (0.3 * glint_dn).astype(np.float32)


def _rim_albedo_scale(fr: _Frame, x, z, r):
    car = fr.car
    if car.rim_finish == "machined":
        lathe = 1.0 + 0.05 * np.sin(r * (2.0 * np.pi / 0.9)) + 0.04 * _noise(r, r * 0.0, 0.4, 1.0, (0.0, 0.0))
        return lathe.astype(np.float32)
    return (1.0 + 0.03 * _noise(x, z, 0.5, 1.0, car.texture_offset)).astype(np.float32)


def _spoke_mask(car: CarInstance, x, z, r):
    """Solid-face test in the spoke region and the lateral position across the spoke (-1..1)."""
    count = car.spoke_count
    r_inner, r_hub = car.rim_inner_radius_mm, car.hub_face_radius_mm
    w_along = np.clip((r - r_hub) / (r_inner - r_hub), 0.0, 1.0)
    angle = np.arctan2(z, x) - car.rim_rotation_rad - car.spoke_twist_rad * w_along
    period = 2.0 * np.pi / count
    phase = np.mod(angle + 0.5 * period, period) - 0.5 * period
    lateral = r * np.sin(phase)
    width = car.spoke_width_hub_mm + (car.spoke_width_outer_mm - car.spoke_width_hub_mm) * w_along
    if car.rim_style == "twin_spoke":
        # two sub-spokes that split apart towards the flange and merge at the hub
        lateral = np.abs(lateral) - 0.5 * car.twin_gap_mm * w_along
    across = lateral / (0.5 * width)
    return np.abs(across) < 1.0, across


def _shade_rim_face(fr: _Frame, x, z, r, dg, dx, dy, dz):
    """Flange ring, spokes, hub face, centre cap and bolts (a solid hit on the rim)."""
    car = fr.car
    n = x.size
    nx, ny, nz = _revolution_normal(fr, x, z, r, dg)
    ids = np.full(n, ID_SPOKE, np.uint8)
    ids[r >= car.rim_inner_radius_mm] = ID_FLANGE
    ids[r < car.hub_face_radius_mm] = ID_HUB_FACE
    scale = _rim_albedo_scale(fr, x, z, r)
    occlusion = np.full(n, 0.85, np.float32)
    if car.rim_style != "steel_hubcap":
        spoke_zone = (r < car.rim_inner_radius_mm) & (r >= car.hub_face_radius_mm)
        if np.any(spoke_zone):
            _, across = _spoke_mask(car, x[spoke_zone], z[spoke_zone], r[spoke_zone])
            # rounded spoke cross-section: the normal turns sideways towards the spoke's edges
            tilt = 0.55 * across
            inv_r = 1.0 / np.maximum(r[spoke_zone], 1e-3)
            ex, ez = -z[spoke_zone] * inv_r, x[spoke_zone] * inv_r
            sx, sy, sz = nx[spoke_zone] + tilt * ex, ny[spoke_zone], nz[spoke_zone] + tilt * ez
            norm = 1.0 / np.sqrt(sx * sx + sy * sy + sz * sz)
            nx[spoke_zone], ny[spoke_zone], nz[spoke_zone] = sx * norm, sy * norm, sz * norm
            if car.rim_finish == "machined":
                painted_side = np.abs(across) > 0.7
                face_scale = scale[spoke_zone]
                face_scale[painted_side] = 0.16
                scale[spoke_zone] = face_scale
    diffuse, white = _metal_shading(fr, nx, ny, nz, dx, dy, dz, occlusion)
    diffuse *= scale
    white *= scale
    bead = r > car.rim_radius_mm - car.rim_bead_width_mm
    if np.any(bead):
        # highlight across the rounded lip: it rises over the inner part and stays lit out to the
        # edge, where the lip turns down behind the tyre's bead
        u = (car.rim_radius_mm - r[bead]) / car.rim_bead_width_mm
        profile = 1.0 - _smoothstep(0.4, 1.0, u)
        white[bead] += np.float32(car.rim_bead_gloss * fr.light_bar_intensity_dn) * profile.astype(np.float32)
    # centre cap with a logo ring, lug bolts on the bolt circle (grey: palette white)
    cap = r < car.centre_cap_radius_mm
    if np.any(cap):
        ring = np.abs(r[cap] - 0.72 * car.centre_cap_radius_mm) < 2.0
        cap_grey = 0.06 if car.rim_finish in ("silver", "machined") else 0.45
        light = DN_PER_ALBEDO_LUX * (fr.lux * 0.9 + LED_DIFFUSE_LUX) * cap_grey
        diffuse[cap] = light * np.where(ring, np.float32(1.6), np.float32(1.0))
        white[cap] = 0.0
        ids[cap] = ID_CENTRE_CAP
    bolt_angle = 2.0 * np.pi / car.bolt_count
    angle = np.arctan2(z, x) - car.rim_rotation_rad - 0.5 * bolt_angle
    phase = np.mod(angle + 0.5 * bolt_angle, bolt_angle) - 0.5 * bolt_angle
    bx = r * np.cos(phase) - car.bolt_circle_radius_mm
    by = r * np.sin(phase)
    bolt_d = np.sqrt(bx * bx + by * by)
    hole = (bolt_d < 13.0) & (r < car.hub_face_radius_mm) & ~cap
    if np.any(hole):
        nut = bolt_d[hole] < 9.5
        light = DN_PER_ALBEDO_LUX * (fr.lux * 0.8 + LED_DIFFUSE_LUX)
        nut_shade = 0.5 + 0.4 * np.cos(6.0 * np.arctan2(by[hole], bx[hole]))
        diffuse[hole] = np.where(nut, 0.45 * nut_shade, 0.015) * light
        white[hole] = 0.0
        ids[hole] = ID_BOLT
    return diffuse, white, ids


def _shade_hubcap(fr: _Frame, x, z, r, dg, dx, dy, dz):
    car = fr.car
    nx, ny, nz = _revolution_normal(fr, x, z, r, dg)
    ids = np.full(x.size, ID_HUBCAP, np.uint8)
    diffuse, white = _metal_shading(fr, nx, ny, nz, dx, dy, dz, np.full(x.size, 0.9, np.float32), specular=0.45)
    period = 2.0 * np.pi / car.hubcap_slots
    angle = np.arctan2(z, x) - car.rim_rotation_rad
    phase = np.mod(angle + 0.5 * period, period) - 0.5 * period
    slot = (np.abs(r * np.sin(phase)) < 0.11 * r) & (r > 0.45 * car.hubcap_radius_mm) & \
        (r < 0.86 * car.hubcap_radius_mm)
    if np.any(slot):
        diffuse[slot] = DN_PER_ALBEDO_LUX * fr.lux * 0.35  # the steel wheel behind (palette: rim colour)
        white[slot] = 0.0
        ids[slot] = ID_HUBCAP_SLOT
    emblem = r < 0.16 * car.hubcap_radius_mm
    diffuse[emblem] *= 0.35
    white[emblem] *= 0.35
    return diffuse, white, ids


def _trace_spoke_walls(fr: _Frame, dx, dy, dz, x_face, z_face, r_face, t_face):
    """Rays that enter a spoke gap at the face may hit a spoke's side wall further in.

    A wall is the plane through the axle direction (Y) at a fixed lateral distance from the spoke's
    centre line (taper and twist taken at the entry radius), spanning spoke_depth_mm behind the face.
    Returns (hit, t, wall normal x, wall normal z).
    """
    car = fr.car
    r_inner, r_hub = car.rim_inner_radius_mm, car.hub_face_radius_mm
    w_along = np.clip((r_face - r_hub) / (r_inner - r_hub), 0.0, 1.0)
    angle = np.arctan2(z_face, x_face)
    period = 2.0 * np.pi / car.spoke_count
    local = angle - car.rim_rotation_rad - car.spoke_twist_rad * w_along
    phase = np.mod(local + 0.5 * period, period) - 0.5 * period
    side = np.where(phase >= 0, np.float32(1.0), np.float32(-1.0))
    centre = angle - phase
    width = car.spoke_width_hub_mm + (car.spoke_width_outer_mm - car.spoke_width_hub_mm) * w_along
    half = 0.5 * width
    lateral = r_face * np.sin(phase)
    if car.rim_style == "twin_spoke":
        half_gap = 0.5 * car.twin_gap_mm * w_along
        between = np.abs(lateral) < half_gap - half
        # between the twins: both inner walls of the pair; outside: the pair's outer wall and the next pair's
        walls = [(centre, np.where(between, half_gap - half, side * (half_gap + half))),
                 (np.where(between, centre, centre + side * period),
                  np.where(between, -(half_gap - half), -side * (half_gap + half)))]
    else:
        walls = [(centre, side * half), (centre + side * period, -side * half)]

    ox, oz = fr.cx - car.hub_x, fr.cz - car.hub_z
    best_t = np.full(dx.size, np.inf, np.float32)
    best_nx = np.zeros(dx.size, np.float32)
    best_nz = np.zeros(dx.size, np.float32)
    y_face = fr.cy + t_face * dy
    for wall_angle, offset in walls:
        vx, vz = -np.sin(wall_angle), np.cos(wall_angle)
        along_d = dx * vx + dz * vz
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (offset - (ox * vx + oz * vz)) / along_d
        px, pz = ox + t * dx, oz + t * dz
        radial = px * np.cos(wall_angle) + pz * np.sin(wall_angle)
        depth = fr.s * (y_face - (fr.cy + t * dy))
        ok = (t > t_face) & (depth <= car.spoke_depth_mm) & (radial > r_hub) & (radial < r_inner) & (t < best_t)
        facing = -np.sign(along_d)  # the wall's normal points back along the ray
        best_t = np.where(ok, t, best_t)
        best_nx = np.where(ok, facing * vx, best_nx)
        best_nz = np.where(ok, facing * vz, best_nz)
    return np.isfinite(best_t), best_t, best_nx, best_nz


def _shade_spoke_wall(fr: _Frame, dx, dy, dz, nx, nz):
    occlusion = np.full(dx.size, 0.55, np.float32)
    return _metal_shading(fr, nx, np.zeros_like(nx), nz, dx, dy, dz, occlusion)


def _trace_behind_face(fr: _Frame, dx, dy, dz, t_face):
    """Rays through spoke gaps: caliper, brake disc, the rim's inner barrel, or the dark knuckle.

    Returns (diffuse, ids, t)."""
    car = fr.car
    s, y0 = fr.s, car.hub_y
    n = dx.size
    best_t = np.full(n, np.inf, np.float32)
    ids = np.full(n, ID_CAVITY, np.uint8)

    t_cal = (y0 - s * car.caliper_depth_mm - fr.cy) / dy
    cx_, cz_ = fr.cx + t_cal * dx - car.hub_x, fr.cz + t_cal * dz - car.hub_z
    cr = np.sqrt(cx_ * cx_ + cz_ * cz_)
    dangle = np.abs(np.mod(np.arctan2(cz_, cx_) - car.caliper_angle_rad + np.pi, 2.0 * np.pi) - np.pi)
    caliper = (dangle * cr < 75.0) & (cr > car.disc_radius_mm - 55.0) & (cr < car.disc_radius_mm + 14.0)
    caliper &= t_cal > t_face
    best_t = np.where(caliper, t_cal, best_t)
    ids[caliper] = ID_CALIPER

    t_disc = (y0 - s * car.disc_depth_mm - fr.cy) / dy
    dx_, dz_ = fr.cx + t_disc * dx - car.hub_x, fr.cz + t_disc * dz - car.hub_z
    dr = np.sqrt(dx_ * dx_ + dz_ * dz_)
    disc = (dr < car.disc_radius_mm) & (t_disc < best_t) & (t_disc > t_face)
    best_t = np.where(disc, t_disc, best_t)
    ids[disc] = ID_DISC

    # barrel: cylinder r = r_b about the axle; the ray leaves it from inside
    r_barrel = car.rim_inner_radius_mm - 4.0
    ox, oz = fr.cx - car.hub_x, fr.cz - car.hub_z
    a = dx * dx + dz * dz
    b = 2.0 * (ox * dx + oz * dz)
    c = ox * ox + oz * oz - r_barrel * r_barrel
    disc_b = np.maximum(b * b - 4.0 * a * c, 0.0)
    t_bar = (-b + np.sqrt(disc_b)) / (2.0 * a)
    depth = s * (y0 - (fr.cy + t_bar * dy))
    barrel = (t_bar > t_face) & (t_bar < best_t) & (depth < 230.0)
    best_t = np.where(barrel, t_bar, best_t)
    ids[barrel] = ID_BARREL

    diffuse = np.full(n, DN_PER_ALBEDO_LUX * (fr.lux * 0.08 + 0.3 * LED_DIFFUSE_LUX) * 0.03, np.float32)
    sel = ids == ID_CALIPER
    if np.any(sel):
        light = DN_PER_ALBEDO_LUX * (fr.lux * 0.45 + 0.6 * LED_DIFFUSE_LUX)
        diffuse[sel] = light * (1.0 + 0.05 * _noise(cx_[sel], cz_[sel], 0.4, 1.0, car.texture_offset))
    sel = ids == ID_DISC
    if np.any(sel):
        rr = dr[sel]
        hat = rr < 0.42 * car.disc_radius_mm
        grind = 1.0 + 0.10 * _noise(rr, rr * 0.0, 0.35, 1.0, car.texture_offset)
        light = DN_PER_ALBEDO_LUX * (fr.lux * 0.40 + 0.5 * LED_DIFFUSE_LUX)
        diffuse[sel] = light * np.where(hat, np.float32(0.12), 0.33 * grind)
    sel = ids == ID_BARREL
    if np.any(sel):
        deep = np.clip(depth[sel] / 200.0, 0.0, 1.0)
        diffuse[sel] = DN_PER_ALBEDO_LUX * fr.lux * (0.40 - 0.32 * deep)
    best_t = np.where(np.isfinite(best_t), best_t, (y0 - s * 120.0 - fr.cy) / dy)
    return diffuse, ids, best_t


def _trace_background(fr: _Frame, dx, dy, dz):
    """Rays that miss body and wheel: the wheel-well liner, else the floor, else the dark underbody.

    Returns (diffuse, ids, t)."""
    car = fr.car
    n = dx.size
    diffuse = np.full(n, DN_PER_ALBEDO_LUX * fr.lux * 0.004, np.float32)
    ids = np.full(n, ID_DARK, np.uint8)
    t_hit = np.full(n, 2000.0, np.float32)
    t_liner = (car.hub_y - fr.s * car.liner_depth_mm - fr.cy) / dy
    xl = fr.cx + t_liner * dx
    zl = fr.cz + t_liner * dz
    liner = (zl > car.sill_z - 60.0) & (t_liner > 0)
    if np.any(liner):
        coarse = _noise(xl[liner], zl[liner], 2.0, 2.5, car.texture_offset)
        fine = _noise(xl[liner], zl[liner], 0.4, 0.8, car.texture_offset)
        albedo = car.liner_albedo * (1.0 + 0.25 * coarse + 0.15 * fine)
        depth_shadow = 0.45 + 0.55 * _smoothstep(car.hub_z, car.arch_height_mm + 50.0, zl[liner])
        light = DN_PER_ALBEDO_LUX * (fr.lux * 0.45 * depth_shadow + 0.6 * LED_DIFFUSE_LUX)
        diffuse[liner] = light * albedo
        ids[liner] = ID_LINER
        t_hit[liner] = t_liner[liner]
    rest = ~liner & (dz < 0)
    if np.any(rest):
        t_floor = -fr.cz / dz[rest]
        xf = fr.cx + t_floor * dx[rest]
        yf = fr.cy + t_floor * dy[rest]
        concrete = 1.0 + 0.18 * _noise(xf, yf, 3.0, 3.0, car.texture_offset) + \
            0.10 * _noise(xf, yf, 0.5, 0.7, car.texture_offset)
        inboard = fr.s * (yf - car.lip_plane_y)  # < 0: under the car
        shadow = 0.22 + 0.78 * _smoothstep(-120.0, 60.0, inboard)
        contact = 1.0 - 0.7 * np.exp(-((xf - car.hub_x) / 160.0) ** 2) * _smoothstep(80.0, -40.0, inboard)
        light = DN_PER_ALBEDO_LUX * (fr.lux * shadow * contact + 0.4 * LED_DIFFUSE_LUX)
        diffuse[rest] = light * car.floor_albedo * concrete
        ids[rest] = ID_FLOOR
        t_hit[rest] = t_floor
    return diffuse, ids, t_hit


def _trace(fr: _Frame, dx: np.ndarray, dy: np.ndarray, dz: np.ndarray):
    """N rays from the camera centre -> (diffuse, white, ids), dust included.

    Radiance in DN is diffuse * fr.palette[ids] + white (see _Frame)."""
    car = fr.car
    n = dx.size
    diffuse = np.zeros(n, np.float32)
    white = np.zeros(n, np.float32)
    ids = np.zeros(n, np.uint8)
    t_hit = np.zeros(n, np.float32)

    t_lip = (car.lip_plane_y - fr.cy) / dy
    x_lip = fr.cx + t_lip * dx
    z_lip = fr.cz + t_lip * dz
    panel = (z_lip >= car.sill_z) & (t_lip > 0)
    # only rays below the arch top can lie in the opening; the panel shader wants the edge nearby too
    near = np.flatnonzero(panel & (z_lip < arch_top_z(car, PANEL_EDGE_REACH_MM)))
    edge_near = arch_edge_z(car, x_lip[near])
    panel[near[z_lip[near] < edge_near]] = False
    edge_z = np.full(n, -np.inf, np.float32)
    edge_z[near] = edge_near
    p = np.flatnonzero(panel)
    if p.size:
        diffuse[p], white[p], ids[p] = _shade_panel(fr, x_lip[p], z_lip[p], edge_z[p], dx[p], dy[p], dz[p])
        t_hit[p] = t_lip[p]
    if car.mud_flap is not None:
        # rubber hanging in the opening behind the tyre, down from the body
        front, rear, bottom = car.mud_flap
        flap = np.flatnonzero(~panel & (t_lip > 0) & (x_lip <= front) & (x_lip >= rear) & (z_lip >= bottom))
        if flap.size:
            texture = 1.0 + 0.06 * _noise(x_lip[flap], z_lip[flap], 0.5, 1.0, car.texture_offset)
            diffuse[flap] = DN_PER_ALBEDO_LUX * (0.8 * fr.lux + LED_DIFFUSE_LUX) * texture
            ids[flap] = ID_MUD_FLAP
            t_hit[flap] = t_lip[flap]
            panel[flap] = True  # traced: not the wheel's

    rest = np.flatnonzero(~panel)
    if rest.size:
        _trace_wheel(fr, dx[rest], dy[rest], dz[rest], rest, diffuse, white, ids, t_hit)

    if car.dust_mg_m3 > 0:
        range_m = t_hit * np.sqrt(dx * dx + dy * dy + dz * dz) * np.float32(0.001)
        transmittance = np.exp(np.float32(-0.02 * car.dust_mg_m3) * range_m)
        airlight = np.float32(DN_PER_ALBEDO_LUX * fr.lux * 0.55)
        diffuse *= transmittance
        white *= transmittance
        white += airlight * (1.0 - transmittance)
    return diffuse, white, ids


def _trace_wheel(fr: _Frame, dx, dy, dz, index, diffuse, white, ids, t_hit):
    """Rays `index` (directions dx, dy, dz) that miss the panel; results go into the arrays at index."""
    car = fr.car
    n = dx.size

    t0 = (car.hub_y - fr.cy) / dy
    x0 = fr.cx + t0 * dx - car.hub_x
    z0 = fr.cz + t0 * dz - car.hub_z
    r0 = np.sqrt(x0 * x0 + z0 * z0)
    r_rim = car.rim_radius_mm

    INF = np.float32(np.inf)
    # candidates and their nearest valid hit, per surface: 0 tyre, 1 hubcap, 2 flange, 3 face
    hits: list[tuple[np.ndarray, np.ndarray, tuple]] = []

    tyre_c = np.flatnonzero((r0 > r_rim - 25.0) & (r0 < car.tyre_radius_mm + 40.0))
    if tyre_c.size:
        t, x, z, r, dg = _solve_revolution(fr, dx[tyre_c], dy[tyre_c], dz[tyre_c], _sidewall_profile(car))
        ok = (r >= r_rim) & (r <= car.tyre_radius_mm) & (z + car.hub_z >= 0.0) & (t > 0)
        hits.append((tyre_c, np.where(ok, t, INF), (x, z, r, dg)))
    else:
        hits.append((tyre_c, np.zeros(0, np.float32), None))

    rim_c = np.flatnonzero(r0 < r_rim + 25.0)
    if car.hubcap_radius_mm > 0 and rim_c.size:
        hc = rim_c[r0[rim_c] < car.hubcap_radius_mm + 25.0]
        t, x, z, r, dg = _solve_revolution(fr, dx[hc], dy[hc], dz[hc], _hubcap_profile(car))
        ok = (r < car.hubcap_radius_mm) & (t > 0)
        hits.append((hc, np.where(ok, t, INF), (x, z, r, dg)))
    else:
        hits.append((np.zeros(0, np.int64), np.zeros(0, np.float32), None))

    fl = rim_c[r0[rim_c] > car.rim_inner_radius_mm - 25.0] if rim_c.size else rim_c
    if fl.size:
        t, x, z, r, dg = _solve_revolution(fr, dx[fl], dy[fl], dz[fl], _flange_profile(car), iterations=2)
        ok = (r >= car.rim_inner_radius_mm) & (r <= r_rim) & (t > 0)
        hits.append((fl, np.where(ok, t, INF), (x, z, r, dg)))
    else:
        hits.append((fl, np.zeros(0, np.float32), None))

    fc = rim_c[r0[rim_c] < car.rim_inner_radius_mm + 25.0] if rim_c.size else rim_c
    face_gap_idx = np.zeros(0, np.int64)
    face_gap_t = np.zeros(0, np.float32)
    if fc.size:
        t, x, z, r, dg = _solve_revolution(fr, dx[fc], dy[fc], dz[fc], _face_profile(car))
        inside = (r < car.rim_inner_radius_mm) & (t > 0)
        if car.rim_style == "steel_hubcap":
            solid = inside
        else:
            spoke, _ = _spoke_mask(car, x, z, r)
            solid = inside & (spoke | (r < car.hub_face_radius_mm))
        hits.append((fc, np.where(solid, t, INF), (x, z, r, dg)))
        gap = inside & ~solid
        face_gap_idx, face_gap_t = fc[gap], t[gap]
        face_gap_xzr = (x[gap], z[gap], r[gap])
    else:
        hits.append((fc, np.zeros(0, np.float32), None))

    best_t = np.full(n, INF, np.float32)
    best_surface = np.full(n, -1, np.int8)
    for k, (idx, t_valid, _) in enumerate(hits):
        if idx.size == 0:
            continue
        closer = t_valid < best_t[idx]
        best_t[idx[closer]] = t_valid[closer]
        best_surface[idx[closer]] = k

    for k, (idx, t_valid, geo) in enumerate(hits):
        if idx.size == 0:
            continue
        won = best_surface[idx] == k
        if not np.any(won):
            continue
        sel = idx[won]
        x, z, r, dg = (a[won] for a in geo)
        out = index[sel]
        if k == 0:
            diffuse[out] = _tyre_shading(fr, x, z, r, dg, dx[sel], dy[sel], dz[sel])
            ids[out] = ID_TYRE
        elif k == 1:
            diffuse[out], white[out], ids[out] = _shade_hubcap(fr, x, z, r, dg, dx[sel], dy[sel], dz[sel])
        else:
            diffuse[out], white[out], ids[out] = _shade_rim_face(fr, x, z, r, dg, dx[sel], dy[sel], dz[sel])
        t_hit[out] = best_t[sel]

    # spoke gaps not covered by any nearer surface look into the brakes
    if face_gap_idx.size:
        open_gap = best_surface[face_gap_idx] < 0
        g_idx, g_t = face_gap_idx[open_gap], face_gap_t[open_gap]
        if g_idx.size and car.rim_style != "steel_hubcap":
            gx, gz, gr = (a[open_gap] for a in face_gap_xzr)
            wall, t_wall, wall_nx, wall_nz = _trace_spoke_walls(fr, dx[g_idx], dy[g_idx], dz[g_idx], gx, gz, gr, g_t)
            w_idx = g_idx[wall]
            if w_idx.size:
                out = index[w_idx]
                diffuse[out], white[out] = _shade_spoke_wall(fr, dx[w_idx], dy[w_idx], dz[w_idx], wall_nx[wall],
                                                             wall_nz[wall])
                ids[out] = ID_SPOKE_SIDE
                t_hit[out] = t_wall[wall]
            g_idx, g_t = g_idx[~wall], g_t[~wall]
        if g_idx.size:
            out = index[g_idx]
            diffuse[out], ids[out], t_hit[out] = _trace_behind_face(fr, dx[g_idx], dy[g_idx], dz[g_idx], g_t)
            best_surface[g_idx] = 9

    miss = np.flatnonzero(best_surface < 0)
    if miss.size:
        out = index[miss]
        diffuse[out], ids[out], t_hit[out] = _trace_background(fr, dx[miss], dy[miss], dz[miss])


# ------------------------------------------------------------------------------------------------
RIM_IDS = (ID_FLANGE, ID_SPOKE, ID_SPOKE_SIDE, ID_HUB_FACE, ID_HUBCAP, ID_HUBCAP_SLOT, ID_DISC, ID_CALIPER, ID_BARREL,
           ID_CAVITY, ID_CENTRE_CAP, ID_BOLT)
SURFACE_NAMES = {ID_NONE: "none", ID_PANEL: "panel", ID_LIP_BAND: "lip_band", ID_CLADDING: "cladding",
                 ID_DOOR_GAP: "door_gap", ID_LINER: "liner", ID_FLOOR: "floor", ID_TYRE: "tyre",
                 ID_FLANGE: "rim_flange", ID_SPOKE: "spoke", ID_HUB_FACE: "hub_face", ID_HUBCAP: "hubcap",
                 ID_HUBCAP_SLOT: "hubcap_slot", ID_DISC: "brake_disc", ID_CALIPER: "caliper",
                 ID_BARREL: "rim_barrel", ID_CAVITY: "cavity", ID_CENTRE_CAP: "centre_cap", ID_BOLT: "bolt",
                 ID_DARK: "underbody", ID_SPOKE_SIDE: "spoke_side"}


def _frame_for(camera: Camera, car: CarInstance, lux: float | None = None,
               light_bar_intensity_dn: float | None = None) -> _Frame:
    centre = camera.centre_world
    strip, top, cap = _lettering_strip(car.lettering_text)
    channels = 3 if car.colour else 1
    return _Frame(car=car, cx=float(centre[0]), cy=float(centre[1]), cz=float(centre[2]),
                  s=float(camera.outboard_sign), channels=channels, palette=_palette(car, channels),
                  lux=float(car.lux if lux is None else lux),
                  light_bar_intensity_dn=float(car.light_bar_intensity_dn if light_bar_intensity_dn is None
                                               else light_bar_intensity_dn),
                  lettering_strip=strip, lettering_top=top, lettering_cap=cap)


def surface_ids(camera: Camera, car: CarInstance, pixels: np.ndarray) -> np.ndarray:
    """Surface id (see SURFACE_NAMES) seen through arbitrary (sub-)pixel positions (..., 2), exact rays.

    Useful as a segmentation mask, e.g. np.isin(ids, RIM_IDS) is the rim disc inside the flange edge.
    """
    pixels = np.asarray(pixels, dtype=np.float64)
    rays = camera.pixel_rays(pixels.reshape(-1, 2))
    rays = (rays / (rays @ camera.R[2])[:, None]).astype(np.float32)
    fr = _frame_for(camera, car)
    _, _, ids = _trace(fr, np.ascontiguousarray(rays[:, 0]), np.ascontiguousarray(rays[:, 1]),
                       np.ascontiguousarray(rays[:, 2]))
    return ids.reshape(pixels.shape[:-1])


def aa_sample_offsets(count: int = AA_SAMPLES) -> np.ndarray:
    """N-rooks offsets in [-0.5, 0.5): every x distinct and every y distinct (1/N quantisation)."""
    k = np.arange(count)
    stride = 13 if count == 32 else max(1, round(count * 0.4) | 1)
    while math.gcd(stride, count) != 1:
        stride += 2
    ox = ((k * stride) % count + 0.5) / count - 0.5
    oy = (k + 0.5) / count - 0.5
    return np.stack([ox, oy], axis=-1).astype(np.float32)


def subpixel_rays(rays: np.ndarray, ev: np.ndarray, eu: np.ndarray, offsets: np.ndarray) -> list[np.ndarray]:
    """Ray components (dx, dy, dz), each (len(ev) * len(offsets),), at sub-pixel offsets around
    pixels (eu, ev), interpolated to first order in the ray map (exact to ~1e-5 px)."""
    base = rays[ev + 1, eu + 1]
    d_du = 0.5 * (rays[ev + 1, eu + 2] - rays[ev + 1, eu])
    d_dv = 0.5 * (rays[ev + 2, eu + 1] - rays[ev, eu + 1])
    return [np.ascontiguousarray((base[:, None, k] + offsets[None, :, 0] * d_du[:, None, k]
                                  + offsets[None, :, 1] * d_dv[:, None, k]).ravel()) for k in range(3)]


def render_radiance(camera: Camera, car: CarInstance, lux: float | None = None,
                    light_bar_intensity_dn: float | None = None) -> np.ndarray:
    """Noise-free, blur-free scene radiance in DN, (H, W, C) float32 with C = 1 or 3 (RGB)."""
    rays = ray_map(camera)
    fr = _frame_for(camera, car, lux, light_bar_intensity_dn)
    height, width = camera.height, camera.width
    centre_rays = rays[1:-1, 1:-1]
    dx = np.ascontiguousarray(centre_rays[..., 0]).ravel()
    dy = np.ascontiguousarray(centre_rays[..., 1]).ravel()
    dz = np.ascontiguousarray(centre_rays[..., 2]).ravel()
    diffuse, white, ids = _trace(fr, dx, dy, dz)
    rad = np.empty((height, width, fr.channels), np.float32)
    for c in range(fr.channels):
        rad[..., c] = (diffuse * np.take(fr.palette[:, c], ids) + white).reshape(height, width)
    ids = ids.reshape(height, width)

    aa_class = AA_CLASS[ids]
    kernel = np.ones((3, 3), np.uint8)
    mixed = cv2.dilate(aa_class, kernel) != cv2.erode(aa_class, kernel)
    edge_v, edge_u = np.nonzero(mixed)
    offsets = aa_sample_offsets()
    samples = offsets.shape[0]
    for start in range(0, edge_v.size, AA_CHUNK_PIXELS):
        ev = edge_v[start:start + AA_CHUNK_PIXELS]
        eu = edge_u[start:start + AA_CHUNK_PIXELS]
        s_diffuse, s_white, s_ids = _trace(fr, *subpixel_rays(rays, ev, eu, offsets))
        for c in range(fr.channels):
            value = s_diffuse * np.take(fr.palette[:, c], s_ids) + s_white
            rad[ev, eu, c] = value.reshape(ev.size, samples).mean(axis=1)
    return rad


def _motion_kernel(camera: Camera, car: CarInstance, exposure_ms: float = EXPOSURE_MS) -> np.ndarray | None:
    """Box kernel along the image direction of world X, length = travel during the exposure."""
    travel_mm = car.speed_m_s * exposure_ms  # m/s * ms = mm
    if travel_mm <= 0:
        return None
    ends = camera.project(np.array([[car.hub_x - travel_mm / 2, car.lip_plane_y, car.hub_z],
                                    [car.hub_x + travel_mm / 2, car.lip_plane_y, car.hub_z]]))
    vec = ends[1] - ends[0]
    length = float(np.hypot(*vec))
    if length < 0.05:
        return None
    half = math.ceil(length / 2) + 1
    size = 2 * half + 1
    kernel = np.zeros((size, size), np.float64)
    steps = max(64, int(length * 32))
    for f in (np.arange(steps) + 0.5) / steps - 0.5:
        px, py = half + f * vec[0], half + f * vec[1]
        x0, y0 = math.floor(px), math.floor(py)
        ax, ay = px - x0, py - y0
        kernel[y0, x0] += (1 - ax) * (1 - ay)
        kernel[y0, x0 + 1] += ax * (1 - ay)
        kernel[y0 + 1, x0] += (1 - ax) * ay
        kernel[y0 + 1, x0 + 1] += ax * ay
    return (kernel / kernel.sum()).astype(np.float32)


def render_frame(camera: Camera, model: VehicleModel, car: CarInstance,
                 noise_rng: np.random.Generator) -> tuple[np.ndarray, dict]:
    """Render one frame: uint8 image (H, W) mono or (H, W, 3) BGR, and its ground-truth dict."""
    return _render(camera, model, car, noise_rng, lux=None, light_bar_intensity_dn=None)


def sensor_readout(img: np.ndarray, blur_sigma_px: float, electrons_per_dn: float, read_noise_dn: float,
                   noise_rng: np.random.Generator, motion_kernel: np.ndarray | None = None) -> np.ndarray:
    """Radiance in DN (float32) -> the camera's uint8 image: optical blur, motion blur, shot noise
    (variance proportional to the signal) + read noise, 8-bit quantisation."""
    if blur_sigma_px > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur_sigma_px, borderType=cv2.BORDER_REPLICATE)
    if motion_kernel is not None:
        img = cv2.filter2D(img, -1, motion_kernel, borderType=cv2.BORDER_REPLICATE)
    signal = np.maximum(img, np.float32(0.0))
    sigma = signal * np.float32(1.0 / electrons_per_dn)
    sigma += np.float32(read_noise_dn ** 2)
    np.sqrt(sigma, out=sigma)
    noisy = noise_rng.standard_normal(signal.shape, dtype=np.float32)
    noisy *= sigma
    noisy += signal
    np.rint(noisy, out=noisy)
    np.clip(noisy, 0, 255, out=noisy)
    return noisy.astype(np.uint8)


def render_exposed(camera: Camera, model: VehicleModel, car: CarInstance, noise_rng: np.random.Generator,
                   exposure_ms: float = EXPOSURE_MS, gain: float = 1.0, light_power: float = 1.0
                   ) -> tuple[np.ndarray, dict]:
    """A frame taken with a station's settings. Light power scales the illuminance at the car (the
    station's lights dominate the hall's), exposure the collected signal and motion blur; gain
    scales the signal and, per DN, the read and shot noise. The defaults are render_frame."""
    return _render(camera, model, car, noise_rng, lux=car.lux * light_power,
                   light_bar_intensity_dn=car.light_bar_intensity_dn * light_power,
                   exposure_ms=exposure_ms, gain=gain)


def _render(camera, model, car, noise_rng, lux, light_bar_intensity_dn, exposure_ms=EXPOSURE_MS, gain=1.0):
    rad = render_radiance(camera, car, lux=lux, light_bar_intensity_dn=light_bar_intensity_dn)
    frame_lux = float(car.lux if lux is None else lux)
    height, width, channels = rad.shape
    img = rad if channels > 1 else rad[..., 0]
    signal_scale = exposure_ms / EXPOSURE_MS * gain
    if signal_scale != 1.0:
        img = img * np.float32(signal_scale)
    if car.dust_mg_m3 > 0:
        small = cv2.resize(img, (width // 8, height // 8), interpolation=cv2.INTER_AREA)
        glow = cv2.GaussianBlur(small, (0, 0), 8.0)
        glow = cv2.resize(glow, (width, height), interpolation=cv2.INTER_LINEAR)
        img = img + (0.004 * car.dust_mg_m3) * glow
    out = sensor_readout(img, car.blur_sigma_px, car.electrons_per_dn / gain, car.read_noise_dn * gain, noise_rng,
                         motion_kernel=_motion_kernel(camera, car, exposure_ms))
    if channels > 1:
        out = cv2.cvtColor(out, cv2.COLOR_RGB2BGR)  # OpenCV's channel order
    truth = truth_for(camera, model, car)
    truth["lux"] = round(frame_lux, 1)
    return out, truth


def render_repeat(camera: Camera, model: VehicleModel, car: CarInstance, count: int,
                  seed: int) -> list[tuple[np.ndarray, dict]]:
    """Type-1 gauge study: the same car `count` times; only sensor noise and +-1 % light jitter change."""
    rng = np.random.default_rng([int(seed), 0x7E9EA7])
    frames = []
    for _ in range(count):
        lux = car.lux * float(1.0 + rng.normal(0.0, 0.01))
        bar = car.light_bar_intensity_dn * float(1.0 + rng.normal(0.0, 0.01))
        noise_rng = np.random.default_rng(rng.integers(0, 2 ** 63))
        frames.append(_render(camera, model, car, noise_rng, lux=lux, light_bar_intensity_dn=bar))
    return frames


def encode_image(image: np.ndarray, image_format: str, jpeg_quality: int = 92) -> bytes:
    """PNG or JPEG bytes of a rendered frame."""
    if image_format == "png":
        ok, buf = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 3])
    elif image_format in ("jpg", "jpeg"):
        ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, int(jpeg_quality)])
    else:
        raise ValueError(f"unknown image format '{image_format}' (expected png or jpg)")
    if not ok:
        raise RuntimeError(f"cv2.imencode failed for format {image_format}")
    return buf.tobytes()


def noiseless(car: CarInstance) -> CarInstance:
    """The same car without optical blur, motion and dust (for tests of the geometry)."""
    return replace(car, blur_sigma_px=0.0, speed_m_s=0.0, dust_mg_m3=0.0)
