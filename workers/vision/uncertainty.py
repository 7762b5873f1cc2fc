"""The uncertainty budget of one measured height (GUM, first order), U = 2 u_c.

H is a function of what the frame shows (the imaged rim edge and the imaged lip edge, in pixels)
and of what the station and the recipe say (the camera pose, the rim diameter, the lip offset):

    rim pixels --(pose)--> circle on Y = 0 --(rim diameter)--> wheel plane depth and hub X
    lip pixels --(pose)--> points on the lip plane (wheel plane + lip offset) --> curve at hub X

`height_from` is that chain written out, without any image processing; every sensitivity is its
numerical derivative (central differences) at the frame's own observations, so the sensitivity
of H to a rotation of the camera, to the recipe's rim diameter or to the rim radius found is
computed for this camera and this car, never assumed. docs/metrology.md has the equations.

Components (standard uncertainties in mm, before k = 2):
- random, from the frame: `rim_edge` (the rim edge points' scatter about the circle: radius and
  centre, hence wheel-plane depth and hub X), `lip_edge` (the lip line edges' scatter about
  their curve, hence its value at the hub's X);
- the edges' location, from the frame's geometry: `rim_edge_location`, `lip_edge_location` (how
  far a located edge may lie from the true one, common to all its points: shading across the
  edge, the pixel grid, and far more where the bright side clipped), each through the height's
  computed sensitivity to that edge moving by one pixel;
- systematic, from the files: `rim_diameter`, `lip_offset` (the recipe's stated u), `pose_rotation`,
  `pose_translation` (the station's `pose_u`);
- with a master-car offset for the model: `model_correction` (its u) and `transfer` (how much the
  systematic terms differ between this car and one at the nominal position: the offset cancels
  them only where the master car stood) replace the systematic terms, which it absorbed.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from workers.vision.geometry import Camera
from workers.vision.config import VehicleModel

COVERAGE_FACTOR = 2.0
RANDOM_COMPONENTS = ("rim_edge", "lip_edge")  # fall with the number of frames averaged
SYSTEMATIC_COMPONENTS = ("rim_diameter", "lip_offset", "pose_rotation", "pose_translation")
MASTER_COMPONENT, TRANSFER_COMPONENT = "model_correction", "transfer"
# Where a located edge lies from the true one, 1 sigma in pixels, common to all of its points:
# type B values from validation against the twin's exact truth (docs/metrology.md gives the
# command: RMS located-edge error over 280 field and extreme frames, rim 0.017 px, lip 0.040 px;
# on clipped edges rim 0.06, lip 0.2-0.3 px)
RIM_EDGE_LOCATION_PX, LIP_EDGE_LOCATION_PX = 0.02, 0.04
CLIPPED_RIM_LOCATION_PX, CLIPPED_LIP_LOCATION_PX = 0.06, 0.2  # added in quadrature where the bright side clips
# neighbouring profiles share pixels (bilinear taps, about one profile per edge pixel): their
# errors correlate, lag-one ~0.2, so n profiles hold n / (1 + 2 * 0.2) independent ones
PROFILE_CORRELATION_GAIN = math.sqrt(1.4)
CURVE_DEGREE = 2  # the lip's curve through its line edges, as lip.py fits it
RIM_POINTS = 90  # of the fitted circle: enough to define it, cheap to re-intersect
STEP_DEG, STEP_MM = 1e-3, 0.05  # finite-difference steps (H is linear in them far beyond)


@dataclass(frozen=True)
class Observations:
    """What the frame shows, as rays in the camera frame (undistorted, normalised: x, y, 1)."""

    rim_rays: np.ndarray  # (N, 3) the imaged rim edge
    lip_rays: np.ndarray  # (M, 3) the imaged lip edge points the curve was fitted on


def camera_rays(camera: Camera, px) -> np.ndarray:
    xy = camera.undistort_pixels(np.asarray(px, dtype=np.float64))
    return np.concatenate([xy, np.ones((len(xy), 1))], axis=1)


def observations(camera: Camera, rim_px: np.ndarray, lip_px: np.ndarray) -> Observations:
    return Observations(rim_rays=camera_rays(camera, rim_px), lip_rays=camera_rays(camera, lip_px))


@dataclass(frozen=True)
class Inputs:
    """What the files say: pose (R, t) and the two recipe values. Perturbed copies of it give
    the sensitivities."""

    R: np.ndarray
    t: np.ndarray
    rim_radius_mm: float
    lip_offset_mm: float
    outboard_sign: float
    rim_radius_scale: float = 1.0  # the imaged rim's radius, relative to what the frame showed
    hub_shift_mm: float = 0.0  # the hub's X, moved along the lip by this much


def _least_squares(A: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Normal equations: a well-conditioned 3 x 3 system here, a tenth of lstsq's SVD time."""
    return np.linalg.solve(A.T @ A, A.T @ y)


def _circle(x: np.ndarray, z: np.ndarray) -> tuple[float, float, float]:
    """Algebraic (Kasa) circle fit: exact on the noise-free points of a fitted circle."""
    A = np.stack([x, z, np.ones_like(x)], axis=1)
    sol = _least_squares(A, x * x + z * z)
    cx, cz = sol[0] / 2.0, sol[1] / 2.0
    return float(cx), float(cz), float(math.sqrt(sol[2] + cx * cx + cz * cz))


def height_from(obs: Observations, inputs: Inputs) -> float:
    """H_raw from the frame's rays and the given pose and recipe: the pipeline's geometry alone."""
    centre = -inputs.R.T @ inputs.t  # the camera centre in the world
    rim = obs.rim_rays @ inputs.R  # world directions (R^T applied to row vectors)
    s = -centre[1] / rim[:, 1]  # rays meet the reference plane Y = 0
    cx, _cz, rho = _circle(centre[0] + s * rim[:, 0], centre[2] + s * rim[:, 2])
    rho *= inputs.rim_radius_scale
    scale = inputs.rim_radius_mm / rho  # the real rim is its image on Y = 0 scaled about the camera centre
    plane_y = centre[1] * (1.0 - scale)
    hub_x = centre[0] + scale * (cx - centre[0]) + inputs.hub_shift_mm
    lip_y = plane_y + inputs.outboard_sign * inputs.lip_offset_mm
    lip = obs.lip_rays @ inputs.R
    s = (lip_y - centre[1]) / lip[:, 1]
    dx = centre[0] + s * lip[:, 0] - hub_x
    z = centre[2] + s * lip[:, 2]
    # about the points' own middle: the normal equations stay well conditioned
    mid = float(np.mean(dx))
    coef = _least_squares(np.polynomial.polynomial.polyvander(dx - mid, CURVE_DEGREE), z)
    return float(np.polynomial.polynomial.polyval(-mid, coef))


def _rotation(axis: int, deg: float) -> np.ndarray:
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    i, j = [k for k in range(3) if k != axis]
    rot = np.eye(3)
    rot[i, i], rot[i, j], rot[j, i], rot[j, j] = c, -s, s, c
    return rot


def _derivative(obs: Observations, base_height: float, perturbed, step: float) -> float:
    """Forward difference: over these steps H is linear enough (a central difference agrees to
    1e-4 of the value on twin frames) at half the cost."""
    return (height_from(obs, perturbed(step)) - base_height) / step


@dataclass(frozen=True)
class Sensitivities:
    """dH/d(input) at one frame's observations, in mm per unit of each input."""

    rim_radius_plane_mm: float  # per mm of the imaged rim's radius on Y = 0
    hub_x_mm: float  # per mm of the hub's X (the lip's slope at the hub)
    rim_diameter_mm: float
    lip_offset_mm: float
    rotation_deg: tuple[float, ...]  # three: about the camera's x, y, z axes (R' = dR R)
    translation_mm: tuple[float, ...]  # three: per component of t


def sensitivities(obs: Observations, base: Inputs, rim_radius_plane_mm: float, of_files: bool = True) -> Sensitivities:
    """of_files False: the files' eight derivatives are left at 0 (files that state no
    uncertainty make them weigh nothing; they are most of the cost)."""
    replace = dataclasses.replace
    h = height_from(obs, base)

    def rotated(axis):
        return lambda d: replace(base, R=_rotation(axis, d) @ base.R)

    def translated(axis):
        return lambda d: replace(base, t=base.t + np.eye(3)[axis] * d)

    return Sensitivities(
        rim_radius_plane_mm=_derivative(
            obs, h, lambda d: replace(base, rim_radius_scale=1.0 + d / rim_radius_plane_mm), STEP_MM),
        hub_x_mm=_derivative(obs, h, lambda d: replace(base, hub_shift_mm=d), STEP_MM),
        # the diameter's u moves the radius by half of it
        rim_diameter_mm=0.5 * _derivative(
            obs, h, lambda d: replace(base, rim_radius_mm=base.rim_radius_mm + d), STEP_MM) if of_files else 0.0,
        lip_offset_mm=_derivative(obs, h, lambda d: replace(base, lip_offset_mm=base.lip_offset_mm + d), STEP_MM)
        if of_files else 0.0,
        rotation_deg=tuple(_derivative(obs, h, rotated(k), STEP_DEG) if of_files else 0.0 for k in range(3)),
        translation_mm=tuple(_derivative(obs, h, translated(k), STEP_MM) if of_files else 0.0 for k in range(3)),
    )


def _systematic(c: Sensitivities, camera: Camera, model: VehicleModel) -> dict[str, float]:
    return {
        "rim_diameter": abs(c.rim_diameter_mm) * model.rim_diameter_u_mm,
        "lip_offset": abs(c.lip_offset_mm) * model.lip_offset_u_mm,
        "pose_rotation": math.hypot(*c.rotation_deg) * camera.pose_u_rotation_deg,
        "pose_translation": math.hypot(*c.translation_mm) * camera.pose_u_translation_mm,
    }


def base_inputs(camera: Camera, model: VehicleModel) -> Inputs:
    return Inputs(R=camera.R, t=camera.t, rim_radius_mm=model.rim_diameter_mm / 2.0,
                  lip_offset_mm=model.lip_offset_mm, outboard_sign=camera.outboard_sign)


def nominal_observations(camera: Camera, model: VehicleModel, rim_centre_world: np.ndarray,
                         lip_points_world: np.ndarray, height_mm: float, nominal_mm: float) -> Observations:
    """The same wheel as the camera would see it at the nominal position: hub at X = 0, the
    wheel plane at Y = 0, the lip at the nominal height (the rim moved with it)."""
    shift = np.array([-rim_centre_world[0], -rim_centre_world[1], nominal_mm - height_mm])
    a = np.arange(RIM_POINTS) * (2.0 * np.pi / RIM_POINTS)
    r = model.rim_diameter_mm / 2.0
    rim = rim_centre_world + shift + np.stack([r * np.cos(a), np.zeros_like(a), r * np.sin(a)], axis=1)
    return observations(camera, camera.project(rim), camera.project(lip_points_world + shift))


def transfer_u_mm(c_here: Sensitivities, c_nominal: Sensitivities, camera: Camera, model: VehicleModel) -> float:
    """What a master-car offset leaves of the systematic terms: their sensitivities' change
    between this wheel and one at the nominal position, times the inputs' stated u."""
    diff = Sensitivities(
        rim_radius_plane_mm=0.0, hub_x_mm=0.0,
        rim_diameter_mm=c_here.rim_diameter_mm - c_nominal.rim_diameter_mm,
        lip_offset_mm=c_here.lip_offset_mm - c_nominal.lip_offset_mm,
        rotation_deg=tuple(a - b for a, b in zip(c_here.rotation_deg, c_nominal.rotation_deg)),
        translation_mm=tuple(a - b for a, b in zip(c_here.translation_mm, c_nominal.translation_mm)),
    )
    return math.sqrt(sum(v * v for v in _systematic(diff, camera, model).values()))


@dataclass(frozen=True)
class FrameEvidence:
    """What the frame's fits say of their own noise (standard errors, mm)."""

    rim_radius_se_mm: float  # of the circle's radius on Y = 0
    rim_centre_se_mm: float  # of its centre's X on Y = 0
    lip_height_se_mm: float  # of the lip curve's value at the hub
    rim_clipped: bool = False  # the rim's bright side clipped (its edge from the clipped step model)
    lip_clipped: bool = False
    rim_mm_per_px: float = 0.0  # on Y = 0 at the rim: an imaged rim edge moved out 1 px grows its radius this much
    lip_dz_per_px: float = 0.0  # the height per pixel the imaged lip edge moves up

    @property
    def rim_location_px(self) -> float:
        return math.hypot(RIM_EDGE_LOCATION_PX, CLIPPED_RIM_LOCATION_PX * self.rim_clipped)

    @property
    def lip_location_px(self) -> float:
        return math.hypot(LIP_EDGE_LOCATION_PX, CLIPPED_LIP_LOCATION_PX * self.lip_clipped)


def budget(camera: Camera, model: VehicleModel, obs: Observations, rim_radius_plane_mm: float,
           evidence: FrameEvidence, model_code: str | None = None,
           nominal_obs: Observations | None = None) -> dict[str, float]:
    """The frame's components (standard uncertainties, mm). With a master-car offset for
    `model_code` on this camera, `nominal_obs` (the wheel at the nominal position) is needed for
    the transfer term."""
    base = base_inputs(camera, model)
    master = camera.model_corrections.get(model_code) if model_code is not None else None
    stated = (model.rim_diameter_u_mm, model.lip_offset_u_mm, camera.pose_u_rotation_deg, camera.pose_u_translation_mm)
    c = sensitivities(obs, base, rim_radius_plane_mm, of_files=master is not None or any(stated))
    # the centre's X moves the hub along the lip (its slope) and, through the rays' fan, the
    # plane's depth a little; both are in hub_x_mm's derivative only to first order: enough
    hub_scale = (model.rim_diameter_mm / 2.0) / rim_radius_plane_mm
    components = {
        "rim_edge": math.hypot(c.rim_radius_plane_mm * evidence.rim_radius_se_mm,
                               c.hub_x_mm * hub_scale * evidence.rim_centre_se_mm),
        "lip_edge": evidence.lip_height_se_mm,
        # where a located edge lies from the true one is common to all its points, so no number
        # of them divides it down
        "rim_edge_location": abs(c.rim_radius_plane_mm) * evidence.rim_mm_per_px * evidence.rim_location_px,
        "lip_edge_location": abs(evidence.lip_dz_per_px) * evidence.lip_location_px,
    }
    if master is None:
        components.update(_systematic(c, camera, model))
    else:
        if nominal_obs is None:
            raise ValueError("a master-car offset's transfer term needs the wheel at its nominal position")
        components[MASTER_COMPONENT] = master.u_mm
        components[TRANSFER_COMPONENT] = transfer_u_mm(c, sensitivities(nominal_obs, base, rim_radius_plane_mm),
                                                       camera, model)
    return components


def wheel_budget(camera: Camera, model: VehicleModel, nominal_mm: float, rim_px: np.ndarray, lip_px: np.ndarray,
                 rim_centre_world: np.ndarray, lip_points_world: np.ndarray, height_raw_mm: float,
                 rim_radius_plane_mm: float, evidence: FrameEvidence) -> dict[str, float]:
    """budget() for a measured wheel, from its imaged rim circle and lip edge points."""
    obs = observations(camera, rim_px, lip_px)
    # the imaged lip runs along image rows, so its located edge errs in v: the whole curve, and
    # with it H, moves by the lip plane's mm per px there (first order, as every term here)
    arch = np.array([[rim_centre_world[0], lip_points_world[0, 1], height_raw_mm + dz] for dz in (-0.5, 0.5)])
    lip_dz_per_px = 1.0 / abs(float(np.diff(camera.project(arch)[:, 1])[0]))
    rim_mm_per_px = rim_radius_plane_mm / float(np.mean(np.linalg.norm(rim_px - rim_px.mean(axis=0), axis=1)))
    evidence = dataclasses.replace(evidence, lip_dz_per_px=lip_dz_per_px, rim_mm_per_px=rim_mm_per_px)
    nominal_obs = None
    if model.code in camera.model_corrections:
        nominal_obs = nominal_observations(camera, model, rim_centre_world, lip_points_world, height_raw_mm, nominal_mm)
    return budget(camera, model, obs, rim_radius_plane_mm, evidence, model.code, nominal_obs)


def measurement_transfer_u_mm(camera: Camera, model: VehicleModel, nominal_mm: float, rim_px, lip_px,
                              rim_centre_world, lip_points_world, height_raw_mm: float, rim_radius_plane_mm) -> float:
    """The transfer term a master-car offset measured on this wheel carries to other cars."""
    base = base_inputs(camera, model)
    here = sensitivities(observations(camera, rim_px, lip_px), base, rim_radius_plane_mm)
    nominal = nominal_observations(camera, model, rim_centre_world, lip_points_world, height_raw_mm, nominal_mm)
    return transfer_u_mm(here, sensitivities(nominal, base, rim_radius_plane_mm), camera, model)


def expanded(components: dict[str, float]) -> float:
    """U = k u_c, u_c the root sum of squares of the components."""
    return COVERAGE_FACTOR * math.sqrt(sum(v * v for v in components.values()))


def combined_frames(budgets: list[dict[str, float]]) -> dict[str, float]:
    """The budget of the mean of n frames of one wheel: the random components (their RMS) fall
    by sqrt(n), the systematic ones are the same in every frame and stay."""
    n = len(budgets)
    keys = dict.fromkeys(k for b in budgets for k in b)
    return {k: (math.sqrt(sum(b.get(k, 0.0) ** 2 for b in budgets) / n) / math.sqrt(n) if k in RANDOM_COMPONENTS
                else max(b.get(k, 0.0) for b in budgets)) for k in keys}
