"""The fender lip's lower edge straight above the hub centre, on the lip plane.

Profiles run up vertical lines of the lip plane (Y = wheel plane + lip offset towards the
camera) at and beside the hub's X, so an edge found at height Z on a profile is the world point
itself. The lip is the first clear dark-to-bright step above the dark wheel well (its ratio
taken above the frame's black, which a haze lifts; the next clear step where one cannot be
followed along the lip); a smooth curve through the edge points of neighbouring lines gives the
height at the hub's X with the noise of one line divided down. Each line's edge is finally
placed by least squares on a blurred-step model of the rise (two steps where a lip band's top
lies within reach), which is less noisy than a derivative peak and is not pulled by the band.
The curve is measured on +-55 mm and, where the lines further out (to +-85 mm) agree with it, on
the wider span: a parabola through more lines is less noisy, but only where the arch is still a
parabola that far out.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.special import ndtr

from workers.vision.edges import (
    SATURATION_DN,
    clipped_edge_offsets,
    derivative,
    peak_subsample,
    pixels_near_curve,
    sample_bilinear,
    sample_coarse,
)
from workers.vision.geometry import Camera
from workers.vision.result import Rejected

STEP_MM = 0.2
SELECTION_SPACING_MM = 2.0
SELECTION_HALF_LINES = 3  # the lip is chosen on lines at hub X +- 6 mm
TRACK_SPACING_MM = 0.75
TRACK_HALF_SPAN_MM = 55.0  # and measured on lines at hub X +- 55 mm
TRACK_PASSES = ((12.0, 2.5), (25.0, 1.5), (TRACK_HALF_SPAN_MM, 1.2), (TRACK_HALF_SPAN_MM, 0.8))  # half span, window (mm)
WIDE_HALF_SPAN_MM = 85.0  # or on lines out to +- 85 mm where they agree with the +- 55 mm curve
SPAN_AGREEMENT_SE = 3.0  # the two heights agree within this many standard errors of their difference,
SPAN_DISAGREEMENT_SE = 7.0  # disagree beyond this; in between the wide height fades out (see _wider_curve)
LINE_CORRELATION_GAIN = 1.2  # neighbouring lines share pixels (lag-one correlation ~0.2): sqrt(1 + 2 * 0.2)
# of a line edge's variance, the share common to all lines (a haze's gradient, the lip's own
# shading): no number of lines divides it down. 0.1 from the twin's dusty frames (docs/metrology.md)
LINE_COMMON_SHARE = 0.1
CURVE_DEGREE = 2  # of the polynomial through the line edges
CLIPPED_AMP_DEGREE = 2  # of the polynomial for a clipped rise's height along the lip (its light varies smoothly)
SEARCH_ABOVE_NOMINAL_MM = 150.0
SEARCH_START_ABOVE_RIM_MM = 15.0
TYRE_TOP_MARGIN_MM = 5.0
LIP_BELOW_NOMINAL_MM = 50.0  # lower than this below the nominal is searched only above the tyre
MIN_STEP_DN = 6.0  # smallest grey step accepted as a lip
LEVEL_BELOW_MM = (2.0, 6.0)  # the well's level is read this far below an edge,
LEVEL_ABOVE_MM = (1.2, 3.0)  # the lip's this far above it
LOG_FLOOR_DN = 4.0  # keeps the noise of near-black pixels from dominating contrast ratios
MIN_STEP_RATIO = 1.2  # the lip is at least this much brighter than the well below it (above black)
FAINT_STEP_DN, FAINT_STEP_RATIO = 4.0, 1.3  # or a fainter step, brighter in ratio,
FAINT_STEP_SHARPNESS = 0.95  # and as sharp as a blurred step (the lips found so: 1.05-1.17)
MAX_LIP_CANDIDATES = 3  # clear steps tried as the lip, lowest first
# a cladding's band edges are looked for this far (or this share of its width) about where the
# recipe's width puts them: a moulded band's width holds to a mm or two, the arch's growth
# outward is not quite vertical at the hub's X, and a recipe's width may be a drawing's
CLADDING_TOLERANCE_MM, CLADDING_TOLERANCE_SHARE = 6.0, 0.15
# an edge along another (_step_along) must drop the residual of a smooth background alone by this
# many noise variances (a t of ~12) on the lines' mean, and be this many grey levels (a band's
# lower edge under a dim haze: 0.3-0.9 on the mean of a few hundred mm of arch; 0.27 under 8 mg/m3
# sat 1.02 mm high, where the true arch's own lines put it 0.65 mm high); its place's standard
# error is from this many bootstrap resamples of the lines
GUIDED_EVIDENCE, GUIDED_MIN_STEP_DN, GUIDED_BOOTSTRAP = 150.0, 0.3, 24
# lines over the hub for whether an edge runs along another (_edge_along); a guided lip's place
# less sure than this is no lip
GUIDED_LINES, GUIDED_MAX_SE_MM = 160, 0.45
# the blurs such an edge is fitted with, in multiples of the frame's (a far edge may be softer)
STEP_ALONG_BLURS = np.array([1.0, 1.5, 2.2])
# a band's top followed round the arch (_follow_edge): FOLLOW_CHUNK steps of FOLLOW_STEP_MM at a
# time, each edge found within FOLLOW_WINDOW_MM of the line ahead and at least FOLLOW_MIN_SHARE as
# strong as over the hub; the line ahead is the chord of the last FOLLOW_TANGENT_MM; a chunk that
# turns more than FOLLOW_MAX_TURN_RAD is a corner the band's lower edge does not follow alike; no
# further than FOLLOW_MAX_ARC_MM either way
FOLLOW_STEP_MM, FOLLOW_CHUNK, FOLLOW_WINDOW_MM, FOLLOW_MIN_SHARE = 1.0, 10, 2.5, 0.3
FOLLOW_TANGENT_MM, FOLLOW_MAX_TURN_RAD, FOLLOW_MAX_ARC_MM = 15.0, 0.35, 400.0
BAND_TYRE_CLEARANCE_MM = 15.0  # the lower edge's profiles stay this far outside the tyre's outline
# the two ways a band's width may run round the arch (_band_lower_edge), where both fit alike, put
# its lower edge at most this far apart, or the arch is not known well enough to be the lip
GUIDED_MODEL_DISAGREEMENT_MM = 1.2
GUIDED_MODEL_EVIDENCE_RATIO = 2.0  # one way's step this many times as evident as the other's stands alone
DOUBT_MIN_STEP_DN = 0.3  # such an edge below a suspiciously high lip doubts it (the recipe silent on cladding)
LINE_FOOT_MM = 10.0  # a moulded edge's bright line is at most this high
FOOT_EVIDENCE_SHARE = 0.25  # and its foot at least this share as clear as its top
RAW_STEP_SHARE = 0.5  # of a fitted step, the levels 1-3 mm either side must show this much
GUIDED_HALVES_MM = 1.5  # the two halves of the lines place the edge this close, each clear, or it is no edge along the arch
# what the lines' scatter does not show of a guided edge's place: the band's width is not quite
# constant along the arch, and its faint step not quite a blurred step (set where guided errors on
# the twin scattered 0.16 mm about a bias of 0.03 and the bootstrap alone said 0.12; the cladding
# bench's H +- U holds 98.3 % with the arch looked for round the whole arch)
GUIDED_MODEL_U_MM = 0.12
# a band learned from a master car: its top 12-200 mm above the arch (a lip band's top lies lower,
# within 8 mm), the tones of band and panel (read over BAND_TONE_MM) this far apart in ratio
MIN_BAND_MM, MAX_BAND_MM, BAND_TONE_MM, BAND_MIN_RATIO = 12.0, 200.0, 20.0, 1.5
FAR_FROM_NOMINAL_MM = 20.0  # a lip further from the nominal than any build scatter (a wrong spring, a wrong edge)
NEAR_NOMINAL_MM, SHARP_RISE_DN = 15.0, 3.0  # is doubted where a sharp rise of this many grey levels lies this near it
SUSPECT_HIGH_MM = 12.0  # a lip this far above the nominal, the recipe silent on cladding, is checked for a band's lower edge
STRONG_STEP_SHARE = 0.5  # of the strongest step's slope: a step this steep may be the lip, the well lies below it
MIN_LINE_SHARE = 0.4  # of the lines over the full span, the final curve must hold on this share
MODEL_AGREEMENT_MM = 0.15  # step-model and derivative lip heights further apart: keep the derivative's
TWO_STEP_EVIDENCE = 50.0  # residual drop, in noise variances, for a two-step rise to count
BAND_MIN_GAP_BLURS = 3.0  # two steps closer than this are one edge whose profile is not quite Gaussian
# a band hiding the arch edge rises from the well by at least this share of the step above it: a
# lower "step" of a few per cent is the foot of one edge (a lens's, a sensor's tail is heavier than
# a Gaussian's): 10 of a 200-level rise put a silver car's arch 1.55 mm low (field seed 1, FL C 4)
HIDDEN_BAND_MIN_SHARE = 0.15


@dataclass(frozen=True)
class LipEdge:
    height_mm: float  # world Z at the hub's X (before the station's correction)
    point_world: np.ndarray
    residual_mm: float  # robust SD of the line edges about the fitted curve
    contrast: float  # grey step across the lip edge
    dark_level: float  # grey level just below the lip (the wheel well)
    bright_level: float  # grey level just above the lip
    edge_points_world: np.ndarray  # (N, 3) used edge points
    height_se_mm: float  # standard error of height_mm from the line edges' scatter about the curve
    clipped: bool  # the lip's bright side clipped: its edges come from the clipped step model


def _sample_lines(grey, camera, xs, lip_y, z_grid, coarse=False):
    """Grey profiles up vertical lines of the lip plane: xs (L,), z_grid (L, N) -> (L, N), pixels.
    `coarse` samples through cv2.remap (1/32 px), for the searches that a precise pass follows."""
    u, v = camera.project_xz_lines(np.broadcast_to(xs[:, None], z_grid.shape), z_grid, lip_y)
    return (sample_coarse if coarse else sample_bilinear)(grey, u, v), (u, v)


def black_level(grey: np.ndarray) -> float:
    """The frame's black: the mean of its darkest 16-px block (every 4th pixel). Under dust it
    holds the haze's veil, which lifts the well and the lip alike."""
    sample = grey[::4, ::4]
    blocks = cv2.resize(sample, (sample.shape[1] // 4, sample.shape[0] // 4), interpolation=cv2.INTER_AREA)
    return float(blocks.min())


def _ratio_above_black(dark, bright, black):
    return (bright - black + LOG_FLOOR_DN) / (np.maximum(dark - black, 0.0) + LOG_FLOOR_DN)


def _clear_step(dark, bright, black, sharp_edge=False):
    """Is a rise from `dark` to `bright` clear enough for a lip? Its ratio is taken above the
    frame's black: a haze's veil adds to both sides and would flatten it (13 grey levels at a
    ratio of 1.18 on a black car under 10 mg/m3, 1.9 without the veil). A step of at least
    MIN_STEP_DN counts; a fainter one only where it is as sharp as the optics make an edge and
    clearly brighter (steps in the well's texture are softer, or fainter in ratio): `sharp_edge`
    says it is (per step, or for all)."""
    step, ratio = bright - dark, _ratio_above_black(dark, bright, black)
    clear = (step >= MIN_STEP_DN) & (ratio >= MIN_STEP_RATIO)
    faint = (step >= FAINT_STEP_DN) & (ratio >= FAINT_STEP_RATIO) & sharp_edge
    return clear | faint


def find_lip(
    grey: np.ndarray, camera: Camera, hub_world: np.ndarray, plane_y_mm: float, rim_radius_mm: float,
    lip_offset_mm: float, nominal_mm: float, blur_px: float = 1.0, level_blur: Callable[[], float] | None = None,
    cladding_mm: float | None = None,
) -> LipEdge:
    """The lip straight above the hub. blur_px is the rim edge's blur; level_blur, if given,
    measures the blur across level edges, which a clipped lip is fitted with (asked for only
    then: it costs a few ms). cladding_mm: the recipe's arch structure (the band's width, 0 for
    none; None where the recipe does not say), which the chosen edge must fit (_fit_cladding)."""
    lip_y = plane_y_mm + camera.outboard_sign * lip_offset_mm
    x_hub = float(hub_world[0])
    # Start above the tyre: it stands on the floor, so its top is about twice the hub height
    # (plus a little for the load's flattening). Its lettering must not pass for a lip.
    hub_z = float(hub_world[2])
    tyre_top = 2.0 * hub_z + TYRE_TOP_MARGIN_MM
    z_lo = max(hub_z + rim_radius_mm + SEARCH_START_ABOVE_RIM_MM, min(tyre_top, nominal_mm - LIP_BELOW_NOMINAL_MM))
    z_hi = max(nominal_mm + SEARCH_ABOVE_NOMINAL_MM, z_lo + 100.0)

    # 1. Choose the lip on the mean of a few central lines, over the whole search range.
    sel_xs = x_hub + SELECTION_SPACING_MM * np.arange(-SELECTION_HALF_LINES, SELECTION_HALF_LINES + 1)
    zs = np.arange(z_lo, z_hi, STEP_MM)
    profiles, pixels = _sample_lines(grey, camera, sel_xs, lip_y, np.broadcast_to(zs, (len(sel_xs), len(zs))),
                                     coarse=True)
    inside = np.isfinite(profiles).all(axis=0)
    if not inside.any():
        raise Rejected("lip_out_of_view", "the vertical line above the hub leaves the image")
    top = int(np.flatnonzero(inside).max())
    if zs[top] < nominal_mm - 60.0:
        raise Rejected("lip_out_of_view", f"the image ends {zs[top]:.0f} mm above the floor")
    zs, profiles = zs[: top + 1], np.where(inside, profiles, 0.0)[:, : top + 1]
    u, v = pixels[0][SELECTION_HALF_LINES, : top + 1], pixels[1][SELECTION_HALF_LINES, : top + 1]
    mm_per_px = float(np.median(STEP_MM / np.hypot(np.diff(u), np.diff(v))))
    sigma_mm = 0.9 * mm_per_px
    central = profiles.mean(axis=0)
    d_central = derivative(central[None, :], STEP_MM, sigma_mm)[0]
    smooth = gaussian_filter1d(central, 3.0 / STEP_MM, mode="nearest")
    blur_mm = max(blur_px * mm_per_px, STEP_MM)
    black = black_level(grey)
    candidates, sharp_rises = _lip_candidates(zs, central, d_central, smooth, blur_mm, sigma_mm, black)
    if not candidates:
        raise Rejected("lip_not_found", "no dark-to-bright step above the wheel well")
    # a step in the well's texture may pass for the lip on the central lines and then not be
    # followed along the lip: the next clear step up is tried, the lowest one's reason kept
    first_rejection: Rejected | None = None
    for z_edge in candidates[:MAX_LIP_CANDIDATES]:
        try:
            lip = _lip_from(grey, camera, x_hub, lip_y, zs, central, z_edge, blur_mm, sigma_mm, mm_per_px, blur_px,
                            level_blur, black)
            break
        except Rejected as exc:
            first_rejection = first_rejection or exc
    else:
        assert first_rejection is not None  # there was a candidate, and each was rejected
        raise first_rejection
    if cladding_mm:
        def lip_at(z_edge: float) -> LipEdge:
            return _lip_from(grey, camera, x_hub, lip_y, zs, central, z_edge, blur_mm, sigma_mm, mm_per_px, blur_px,
                             level_blur, black)

        def guided(top: LipEdge, width_mm: float, tol_mm: float) -> LipEdge | None:
            return _band_lower_edge(grey, camera, top, lip_y, width_mm, tol_mm, blur_mm, sigma_mm, hub_z)

        def band_top(edge: LipEdge, width_mm: float, tol_mm: float) -> bool:
            return _edge_along(grey, camera, edge, lip_y, width_mm, tol_mm, blur_mm, MIN_STEP_DN) is not None

        lip = _fit_cladding(lip, cladding_mm, nominal_mm, zs, central, d_central, blur_mm, sigma_mm, lip_at, guided,
                            band_top, above_mm=tyre_top + TYRE_TOP_MARGIN_MM)
    # far from the nominal, beyond any build scatter, the lip is a wrong spring or a wrong edge:
    # a cladding's top, where its lower edge, the arch, is lost in a haze (+35 mm on an SUV). A
    # sharp rise near the nominal, too faint to be chosen, says which it may be: a person should look
    off_nominal = lip.height_mm - nominal_mm
    if abs(off_nominal) > FAR_FROM_NOMINAL_MM:
        others = sharp_rises[np.abs(sharp_rises - lip.height_mm) > 3.0]  # not the lip's own rise
        near = others[np.abs(others - nominal_mm) <= NEAR_NOMINAL_MM]
        if near.size:
            raise Rejected("lip_ambiguous", f"lip found {off_nominal:+.0f} mm from the recipe's nominal, with a faint "
                                            f"sharp step {near[0] - nominal_mm:+.0f} mm from it")
    # where the recipe does not say whether the arch has a band, a lip well above the nominal with
    # a second edge running along it 12-200 mm lower (above the tyre), too faint to be chosen, may
    # be a band's top: two edges fit, a person should look
    lowest_band = min(MAX_BAND_MM, lip.height_mm - tyre_top - TYRE_TOP_MARGIN_MM)
    if cladding_mm is None and off_nominal > SUSPECT_HIGH_MM and lowest_band > MIN_BAND_MM + 2.0:
        half = 0.5 * (lowest_band - MIN_BAND_MM)
        # a doubt, not a height: a fainter edge than a guided lip's is enough
        lower = _edge_along(grey, camera, lip, lip_y, -(MIN_BAND_MM + half), half, blur_mm, DOUBT_MIN_STEP_DN)
        if lower is not None:
            raise Rejected("lip_ambiguous", f"lip found {off_nominal:+.0f} mm above the recipe's nominal, with a "
                                            f"second edge {-lower[0]:.0f} mm below it along the arch (a cladding's "
                                            f"lower edge?)")
    return lip


def _fit_cladding(lip: LipEdge, cladding_mm: float, nominal_mm: float, zs, central, d_central, blur_mm, sigma_mm,
                  lip_at: Callable[[float], LipEdge], guided: Callable[[LipEdge, float, float], LipEdge | None],
                  band_top: Callable[[LipEdge, float, float], bool], above_mm: float) -> LipEdge:
    """The lip held to the recipe's structure well -> band -> panel: the arch is the band's lower
    edge, and its top lies cladding_mm above it.

    Under a haze and dim light a black band's lower edge fades into the dark well while its top
    (light paint on black) stays bright: that top passes every test of a lip on its own, 20-80 mm
    too high (+51 mm reported ok on another renderer's frames). So:
    - a step cladding_mm above the edge found, sharp on the central lines and along the edge on
      all (the band's top, paint lighter or darker than the band, MIN_STEP_DN or more), makes it
      the lower edge: it stands;
    - else, nearer the nominal as the arch than as a band's top (h - nominal < cladding_mm / 2), it
      stands too (a panel of the band's tone hides the top), unless a second edge that can be
      followed lies cladding_mm below it: two edges fit, lip_ambiguous;
    - else it is taken for the band's top, and the arch is looked for cladding_mm below it (above
      the tyre): a clear edge there is measured as the lip; a faint one is found on the mean of
      all the top's lines shifted down (guided); none seen: lip_not_found, never the top.
    """
    tol = max(CLADDING_TOLERANCE_MM, CLADDING_TOLERANCE_SHARE * cladding_mm)
    h = lip.height_mm
    # the band's top: a sharp step on the central lines, and one along the edge on all of them (a
    # steepening ramp of the panel's shading passes for either alone: +28 mm, +20 to +35 mm)
    top = _sharp_steps(zs, central, d_central, h + cladding_mm - tol, h + cladding_mm + tol, blur_mm, sigma_mm,
                       rising=False)
    if top.size and band_top(lip, cladding_mm, tol):
        return lip
    # (not on the tyre: its top's outline is a smooth curve too)
    lower = _sharp_steps(zs, central, d_central, max(h - cladding_mm - tol, above_mm), h - cladding_mm + tol, blur_mm,
                         sigma_mm, rising=True)
    arch = None
    for z in lower[:MAX_LIP_CANDIDATES]:
        try:
            arch = lip_at(float(z))
        except Rejected:
            continue
        if abs(h - arch.height_mm - cladding_mm) <= tol:
            break
        arch = None
    if h - nominal_mm < 0.5 * cladding_mm:
        if arch is not None:
            raise Rejected("lip_ambiguous", f"two edges {h - arch.height_mm:.0f} mm apart fit the recipe's "
                                            f"{cladding_mm:.0f} mm cladding, and its top is not seen")
        return lip
    if arch is not None:
        return arch
    if h - cladding_mm - tol >= above_mm:
        faint = guided(lip, cladding_mm, tol)
        if faint is not None:
            return faint
    raise Rejected("lip_not_found", f"the edge found {h - nominal_mm:+.0f} mm from the nominal shows no band top "
                                    f"{cladding_mm:.0f} mm above it and no arch below it: it may be the cladding's top")


def _band_lower_edge(grey, camera, top: LipEdge, lip_y: float, cladding_mm: float, tol: float, blur_mm: float,
                     sigma_mm: float, hub_z: float) -> LipEdge | None:
    """The band's lower edge `cladding_mm` below its top, as the lip; None where it is not seen.

    The top (light paint on black, the clear edge) is followed round the arch as far as it runs
    above the hub (_follow_edge), and the lower edge is looked for on the mean of the profiles
    from every point of it (_step_along): a step of a few tenths of a grey level under a dim haze,
    lost on the ~150 lines over the hub, is clear on a few hundred mm of arch. A band as wide all
    round its edge lies the same distance down every normal; one grown straight up from the arch
    (a top curved over the hub is then narrower across it away from the apex: 1.0 mm too high on
    a 28 mm band) the same distance down every vertical. Both are tried: where both line the
    edge up about as clearly, the arch lies between their two places (their spread in its
    uncertainty), unless they lie more than GUIDED_MODEL_DISAGREEMENT_MM apart."""
    contour = _follow_edge(grey, camera, top, lip_y, sigma_mm, hub_z)
    if contour is None:
        return None
    points, normals = contour
    reach = 4.0 * blur_mm
    blurs = blur_mm * STEP_ALONG_BLURS
    offsets = np.arange(-cladding_mm - tol - reach, -cladding_mm + tol + reach, STEP_MM)
    top_offsets = np.arange(-FOLLOW_WINDOW_MM - reach, FOLLOW_WINDOW_MM + reach, STEP_MM)
    x_hub = float(top.point_world[0])
    hub_stretch = float(np.hypot(1.0, _edge_curve(top)[1]))
    models = []
    # down the normals either by the same distance (at the hub, the vertical is longer by the
    # stretch), or by the distance that makes the same drop (a locally straight edge W below along
    # the vertical lies W cos(tilt) away along the normal: each line's offset is then the drop)
    for directions, stretch in ((normals, hub_stretch), (normals * normals[:, 1:], 1.0)):
        profiles, lines_x, lines_z = _profiles_across(grey, camera, points, directions, offsets, lip_y)
        # not on the tyre (its outline about the hub, as tall as the hub is high) nor below the hub
        clear_of_tyre = ((np.hypot(lines_x - x_hub, lines_z - hub_z).min(axis=1) > hub_z + BAND_TYRE_CLEARANCE_MM)
                         & (lines_z.min(axis=1) > hub_z))
        # the band's width is measured from its top as found on the same lines by the same model:
        # the followed points' own bias (a derivative's peak, not the top's step model) cancels
        top_profiles, _, _ = _profiles_across(grey, camera, points, directions, top_offsets, lip_y)
        seen = np.isfinite(profiles).all(axis=1) & np.isfinite(top_profiles).all(axis=1) & clear_of_tyre
        if seen.sum() < 20:
            continue
        top_fit = _step_fit(top_offsets, top_profiles[seen].mean(axis=0),
                            np.arange(-FOLLOW_WINDOW_MM, FOLLOW_WINDOW_MM, 0.05), blurs)
        if top_fit is None or top_fit[2] < MIN_STEP_DN or top_fit[3] < GUIDED_EVIDENCE:
            continue
        sides = points[seen, 0] >= x_hub
        found = _step_along(offsets, profiles[seen], sides, -cladding_mm + top_fit[0], tol, blur_mm,
                            GUIDED_MIN_STEP_DN, place=True)
        if found is None:
            continue
        position, well, step, position_se, evidence = found
        assert position_se is not None  # placed
        models.append((evidence, (position - top_fit[0]) * stretch, position_se * stretch, well, step,
                       points[seen] + position * directions[seen]))
    if not models:
        return None
    models.sort(key=lambda m: m[0], reverse=True)
    _, offset, offset_se, well, step, on_edge = models[0]
    model_u = GUIDED_MODEL_U_MM
    if len(models) == 2 and models[1][0] * GUIDED_MODEL_EVIDENCE_RATIO >= models[0][0]:
        # both fit about as well: the arch lies between them, anywhere alike (GUM 4.3.7), unless
        # too far apart (where one lines the edges up into a far clearer step, it stands alone)
        spread = abs(models[0][1] - models[1][1])
        if spread > GUIDED_MODEL_DISAGREEMENT_MM:
            return None
        offset = 0.5 * (models[0][1] + models[1][1])
        offset_se = float(np.hypot(models[0][2], models[1][2])) / 2.0
        model_u = float(np.hypot(GUIDED_MODEL_U_MM, spread / (2.0 * np.sqrt(3.0))))
    height = top.height_mm + offset
    edge_points = np.stack([on_edge[:, 0], np.full(len(on_edge), lip_y), on_edge[:, 1]], axis=1)
    return dataclasses.replace(
        top, height_mm=height, point_world=np.array([x_hub, lip_y, height]),
        contrast=abs(step), dark_level=min(well, well + step), bright_level=max(well, well + step),
        edge_points_world=edge_points,
        height_se_mm=float(np.sqrt(top.height_se_mm**2 + offset_se**2 + model_u**2)), clipped=False)


def _edge_curve(edge: LipEdge) -> np.ndarray:
    """The polynomial Z(X - X_hub) through the edge's points (coefficients in rising powers)."""
    points = edge.edge_points_world
    return np.polynomial.polynomial.polyfit(points[:, 0] - float(edge.point_world[0]), points[:, 2], CURVE_DEGREE)


def _profiles_across(grey, camera, points, directions, offsets, lip_y: float):
    """Grey profiles of the lip plane along straight lines points[i] + offsets * directions[i]
    ((X, Z) each, (L, 2)): (profiles (L, N), the lines' X, their Z)."""
    lines_x = points[:, :1] + offsets[None, :] * directions[:, :1]
    lines_z = points[:, 1:] + offsets[None, :] * directions[:, 1:]
    u, v = camera.project_xz_lines(lines_x, lines_z, lip_y)
    return sample_bilinear(grey, u, v), lines_x, lines_z


def _follow_edge(grey, camera, edge: LipEdge, lip_y: float, sigma_mm: float, hub_z: float
                 ) -> tuple[np.ndarray, np.ndarray] | None:
    """The edge (a band's top: brighter above) followed outward from its tracked span along its own
    normal, FOLLOW_STEP_MM at a time, both ways, until it fades (its derivative peak weaker than
    FOLLOW_MIN_SHARE of the tracked span's), turns tighter than a band could follow, reaches the
    hub's height or FOLLOW_MAX_ARC_MM. Returns points (N, 2) of (X, Z) on the lip plane and their
    unit normals (N, 2), pointing out of the opening, or None."""
    tracked = edge.edge_points_world[np.argsort(edge.edge_points_world[:, 0])][:, [0, 2]]
    if len(tracked) < 20:
        return None
    window = FOLLOW_WINDOW_MM
    offsets = np.arange(-window - 3.0 * sigma_mm, window + 3.0 * sigma_mm + STEP_MM / 2, STEP_MM)

    def peaks_across(points, normals):
        profiles, _, _ = _profiles_across(grey, camera, points, normals, offsets, lip_y)
        inside = np.isfinite(profiles).all(axis=1)
        d = derivative(np.where(inside[:, None], profiles, 0.0), STEP_MM, sigma_mm)
        shift, strength = _nearest_peaks(offsets, d, np.zeros(len(points)), window)
        return np.where(inside, shift, np.nan), np.where(inside, strength, np.nan)

    def normals_of(tangents):
        # the tangent turned a quarter towards the panel (up at the apex, where it points +X)
        return np.stack([-tangents[:, 1], tangents[:, 0]], axis=1)

    centre_tangents = np.gradient(tracked, axis=0)
    centre_tangents /= np.linalg.norm(centre_tangents, axis=1, keepdims=True)
    _, strength = peaks_across(tracked, normals_of(centre_tangents))
    reference = float(np.nanmedian(strength))
    if not np.isfinite(reference) or reference <= 0:
        return None
    sides = []
    for direction in (-1.0, 1.0):
        side = list(tracked[::-1] if direction < 0 else tracked)
        arc = 0.0
        while arc < FOLLOW_MAX_ARC_MM:
            recent = np.array(side[-int(FOLLOW_TANGENT_MM / TRACK_SPACING_MM):])
            chord = recent[-1] - recent[0]
            length = float(np.linalg.norm(chord))
            if length < 1.0:
                break
            tangent = chord / length
            steps = np.arange(1, FOLLOW_CHUNK + 1)[:, None] * FOLLOW_STEP_MM
            guess = recent[-1] + steps * tangent
            normal = normals_of(np.broadcast_to(direction * tangent, guess.shape))
            shift, strength = peaks_across(guess, normal)
            good = np.isfinite(shift) & (strength >= FOLLOW_MIN_SHARE * reference)
            if good.sum() < FOLLOW_CHUNK // 2:
                break
            found = guess[good] + shift[good, None] * normal[good]
            if found[:, 1].min() < hub_z:
                break
            # a turn tighter than the band could follow: its lower edge is no offset of the top there
            turn = np.arccos(np.clip(np.dot(found[-1] - found[0], tangent) / (np.linalg.norm(found[-1] - found[0]) + 1e-9),
                                     -1.0, 1.0))
            if turn > FOLLOW_MAX_TURN_RAD:
                break
            side.extend(found)
            arc += FOLLOW_CHUNK * FOLLOW_STEP_MM
        sides.append(np.array(side))
    contour = np.concatenate([sides[0][::-1], sides[1][len(tracked):]])
    # normals from the followed contour itself, its tangent over FOLLOW_TANGENT_MM
    k = max(1, int(FOLLOW_TANGENT_MM / (2.0 * TRACK_SPACING_MM)))
    ahead = contour[np.minimum(np.arange(len(contour)) + k, len(contour) - 1)]
    behind = contour[np.maximum(np.arange(len(contour)) - k, 0)]
    tangents = ahead - behind
    tangents /= np.linalg.norm(tangents, axis=1, keepdims=True) + 1e-12
    return contour, normals_of(tangents)


def _edge_along(grey, camera, edge: LipEdge, lip_y: float, shift_mm: float, tol: float, blur_mm: float,
                min_step_dn: float) -> tuple[float, float, float] | None:
    """Whether an edge runs along `edge` about shift_mm from it (a band's other edge: below,
    negative), on the mean of GUIDED_LINES lines along the edge's curve (+-55 mm about the hub):
    (offset at the hub, level below, step) or None. See _step_along."""
    points = edge.edge_points_world
    if len(points) < 20:
        return None
    # a band of constant width is the arch offset along its normal: beside the apex, where the
    # curve slopes, its edges lie further apart up a vertical line, by sqrt(1 + slope^2)
    x_hub = float(edge.point_world[0])
    dx = points[:, 0] - x_hub
    coef = _edge_curve(edge)
    # on the narrow span only: further out a trapezoid's corner bends the curve away from a parabola
    xs = np.linspace(max(dx.min(), -TRACK_HALF_SPAN_MM), min(dx.max(), TRACK_HALF_SPAN_MM), GUIDED_LINES)
    z_edge = _curve(coef, xs)
    stretch = np.hypot(1.0, np.polynomial.polynomial.polyval(xs, np.polynomial.polynomial.polyder(coef)))
    reach = 4.0 * blur_mm
    offsets = np.arange(shift_mm - tol - reach, shift_mm + tol + reach, STEP_MM)
    profiles, _ = _sample_lines(grey, camera, xs + x_hub, lip_y, z_edge[:, None] + offsets[None, :] * stretch[:, None])
    seen = np.isfinite(profiles).all(axis=1)
    if seen.sum() < 20:
        return None
    found = _step_along(offsets, profiles[seen], xs[seen] >= 0.0, shift_mm, tol, blur_mm, min_step_dn, place=False)
    if found is None:
        return None
    return found[0] * float(np.hypot(1.0, coef[1])), found[1], found[2]


def _step_along(offsets, profiles, sides, shift_mm: float, tol: float, blur_mm: float, min_step_dn: float,
                place: bool) -> tuple[float, float, float, float | None, float] | None:
    """An edge at one offset on every line (L, N) of `profiles`, about shift_mm: a step too faint
    for one line (0.3-3 grey levels under a dim haze) is clear on their mean. Either way up. It
    must drop the residual of a smooth background by GUIDED_EVIDENCE noise variances (the panel's
    or the well's shading is no step), be min_step_dn or more, and stand in both halves of the
    lines (`sides`) alike (a texture's chance alignment does not). Returns (offset, level below,
    step, the offset's standard error from a bootstrap over the lines, the evidence) or None. place False:
    whether there is one is all that is asked, and the bootstrap (most of the cost) is skipped
    (the standard error then None)."""
    mean = profiles.mean(axis=0)
    blurs = blur_mm * STEP_ALONG_BLURS
    starts = np.arange(shift_mm - tol, shift_mm + tol, 0.05)
    fit = _step_fit(offsets, mean, starts, blurs)
    if fit is None:
        return None
    position, well, step, evidence = fit
    if abs(step) < min_step_dn or evidence < GUIDED_EVIDENCE:
        return None
    if shift_mm < 0 and step < 0:
        # a band's moulded lower edge is a bright line a few mm high: its top (a drop going up) may
        # be the stronger step, and the arch is the line's foot, the rise just below it and about
        # as clear (+4.8 and +5.7 mm). A rise is no line's top, and the well's texture under a
        # drop no foot (the well's shading fitted as one put a plain band's edge 3 mm low)
        below = offsets < position - 1.0
        foot_starts = starts[(starts >= position - LINE_FOOT_MM) & (starts <= position - 1.5)]
        if below.sum() > 10 and foot_starts.size:
            foot = _step_fit(offsets[below], mean[below], foot_starts, blurs)
            if (foot is not None and foot[2] >= min_step_dn and foot[3] >= GUIDED_EVIDENCE
                    and foot[3] >= FOOT_EVIDENCE_SHARE * evidence):
                position, well, step, evidence = foot
    # the step must show in the levels themselves, not only against the fitted background: a
    # smooth background swallows a smeared edge, and a ripple beside it is fitted as the step
    # (+5.7 mm: 0.2 grey levels measured as 2.4)
    raw_below = mean[(offsets >= position - 3.0) & (offsets <= position - 1.0)]
    raw_above = mean[(offsets >= position + 1.0) & (offsets <= position + 3.0)]
    if raw_below.size == 0 or raw_above.size == 0:
        return None
    raw_step = float(raw_above.mean() - raw_below.mean())
    if raw_step * step <= 0 or abs(raw_step) < RAW_STEP_SHARE * abs(step):
        return None
    near = starts[np.abs(starts - position) <= 3.0]
    for side in (sides, ~sides):
        if side.sum() < 10:
            return None
        half = _step_fit(offsets, profiles[side].mean(axis=0), near, blurs)
        if (half is None or half[2] * step <= 0 or abs(half[0] - position) > GUIDED_HALVES_MM
                or half[3] < 0.5 * GUIDED_EVIDENCE):
            return None
    if not place:
        return position, well, step, None, evidence
    rng = np.random.default_rng(0)  # fixed: the same frame gives the same height
    resampled = [_step_fit(offsets, profiles[rng.integers(0, len(profiles), len(profiles))].mean(axis=0), near, blurs)
                 for _ in range(GUIDED_BOOTSTRAP)]
    spread = np.array([f[0] for f in resampled if f is not None])
    if len(spread) < GUIDED_BOOTSTRAP // 2:
        return None
    position_se = float(np.std(spread, ddof=1))
    if position_se > GUIDED_MAX_SE_MM:
        return None
    return position, well, step, position_se, evidence


def _step_fit(z, y, starts, blurs):
    """The best blurred step on a smooth background, y = a + c z + e z^2 + A Phi((z - s) / blur),
    over starts and blurs by least squares: (s, a, A, evidence), the evidence being the residual
    drop from the background alone in noise variances (the panel's or the well's shading, a ramp
    that steepens, is no step: a line and a step fitted one at +51 mm), or None. `a` is the
    background's level at the window's middle."""
    grid_s, grid_b = np.meshgrid(starts, blurs, indexing="ij")
    zc = z - z.mean()
    steps = ndtr((z[None, :] - grid_s.reshape(-1, 1)) / grid_b.reshape(-1, 1))  # (C, N)
    X = np.stack([np.ones_like(steps), np.broadcast_to(zc, steps.shape), np.broadcast_to(zc * zc, steps.shape), steps],
                 axis=2)
    beta, rss = _least_squares(X, y[:, None])
    best = int(np.argmin(rss[:, 0]))
    background = np.polynomial.polynomial.polyfit(zc, y, 2)
    rss_background = float(((y - np.polynomial.polynomial.polyval(zc, background)) ** 2).sum())
    rss_step = float(rss[best, 0])
    if not np.isfinite(rss_step):
        return None
    evidence = (rss_background - rss_step) / max(rss_step / (len(z) - 5), 1e-6)
    return float(grid_s.reshape(-1)[best]), float(beta[best, 0, 0]), float(beta[best, 3, 0]), evidence


def band_width(grey: np.ndarray, camera: Camera, x_hub: float, lip_y: float, lip_height_mm: float,
               blur_px: float) -> float | None:
    """The width of a cladding band above a lip found at lip_height_mm (a master car's frame, where
    the lip is known to be the arch): the lowest sharp step 12-200 mm above it whose sides differ
    in tone by BAND_MIN_RATIO or more (above the frame's black). None: no band seen (the panel
    meets the well, or a band of the panel's tone)."""
    xs = x_hub + SELECTION_SPACING_MM * np.arange(-SELECTION_HALF_LINES, SELECTION_HALF_LINES + 1)
    zs = np.arange(lip_height_mm + 2.0, lip_height_mm + MAX_BAND_MM + 25.0, STEP_MM)
    profiles, pixels = _sample_lines(grey, camera, xs, lip_y, np.broadcast_to(zs, (len(xs), len(zs))))
    inside = np.isfinite(profiles).all(axis=0)
    if not inside.all():
        zs, profiles = zs[inside], profiles[:, inside]
    if len(zs) < 2 * BAND_TONE_MM / STEP_MM:
        return None
    central = profiles.mean(axis=0)
    u, v = pixels[0][SELECTION_HALF_LINES][inside], pixels[1][SELECTION_HALF_LINES][inside]
    mm_per_px = float(np.median(STEP_MM / np.hypot(np.diff(u), np.diff(v))))
    sigma_mm, blur_mm = 0.9 * mm_per_px, max(blur_px * mm_per_px, STEP_MM)  # as find_lip has them
    d = derivative(central[None, :], STEP_MM, sigma_mm)[0]
    black = black_level(grey)
    steps = np.sort(_sharp_steps(zs, central, d, lip_height_mm + MIN_BAND_MM, lip_height_mm + MAX_BAND_MM,
                                 blur_mm, sigma_mm, rising=False))
    for z in steps:
        band = central[(zs > lip_height_mm + 3.0) & (zs < z - 3.0)]
        panel = central[(zs > z + 3.0) & (zs < z + BAND_TONE_MM)]
        if band.size == 0 or panel.size == 0:
            continue
        tones = sorted([float(np.median(band)), float(np.median(panel))])
        if _ratio_above_black(tones[0], tones[1], black) >= BAND_MIN_RATIO:
            return float(z - lip_height_mm)
    return None


def _sharp_steps(zs, profile, d, lo, hi, blur_mm, sigma_mm, rising: bool) -> np.ndarray:
    """Heights in [lo, hi] of steps of at least SHARP_RISE_DN as sharp as the optics blur an edge,
    strongest first; rising True: dark below only, False: either way."""
    sel = np.flatnonzero((zs >= lo) & (zs <= hi))
    below_lo, below_hi = int(LEVEL_BELOW_MM[1] / STEP_MM), int(LEVEL_BELOW_MM[0] / STEP_MM)
    above_lo, above_hi = int(LEVEL_ABOVE_MM[0] / STEP_MM), int(LEVEL_ABOVE_MM[1] / STEP_MM)
    sel = sel[(sel >= below_lo) & (sel + above_hi < len(zs)) & (sel > 0) & (sel < len(zs) - 1)]
    if sel.size == 0:
        return np.empty(0)
    found = []
    for sign in ((1.0,) if rising else (1.0, -1.0)):
        g = sign * d
        peaks = sel[(g[sel] >= g[sel - 1]) & (g[sel] > g[sel + 1]) & (g[sel] > 0)]
        if peaks.size == 0:
            continue
        dark = np.array([profile[i - below_lo:i - below_hi].mean() for i in peaks])
        bright = np.array([profile[i + above_lo:i + above_hi].mean() for i in peaks])
        step = sign * (bright - dark)
        steepest_possible = step / (np.sqrt(blur_mm**2 + sigma_mm**2) * np.sqrt(2.0 * np.pi))
        sharp = (step >= SHARP_RISE_DN) & (g[peaks] >= FAINT_STEP_SHARPNESS * steepest_possible)
        found += [(float(g[i]), float(zs[i])) for i in peaks[sharp]]
    return np.array([z for _, z in sorted(found, reverse=True)])


def _lip_from(grey, camera, x_hub, lip_y, zs, central, z_edge, blur_mm, sigma_mm, mm_per_px, blur_px, level_blur,
              black) -> LipEdge:
    """Steps 2 and 3 of find_lip from the step chosen at z_edge on the central profile."""
    rise = _rise_model(zs, central, z_edge, blur_mm, hidden=True, black=black)  # a band above is modelled on all lines, later

    # 2. Follow the edge along many lines, near and then far, each line searched only in a
    # short window about the curve fitted so far; per line the derivative peak nearest the
    # expected edge wins (not the strongest: a lit roll or the light bar's glare may step up
    # again a few mm above the lip). Where the edge has no derivative peak of its own (the
    # foot of a band's larger rise), every pass fits the rise's step model per line instead.
    try:
        xs, expected, track = _follow(grey, camera, x_hub, lip_y, rise, sigma_mm)
    except Rejected:
        # a band's top close above a faint edge swallows the edge's own derivative peak on most
        # lines: the two-step model of the rise, if the mean profile has one, is followed instead
        band = _rise_model(zs, central, z_edge, blur_mm, hidden=False)
        if rise.edge_hidden or band.band_gap_mm is None:
            raise
        rise = dataclasses.replace(band, edge_hidden=False)
        xs, expected, track = _follow(grey, camera, x_hub, lip_y, rise, sigma_mm, by_model=True)
    height, residual, used, coef, ok, z_lines = track
    # 3. The last pass once more by least squares on the samples (less noisy than a derivative
    # peak, a band's top modelled rather than left to pull the edge), with the rise's model
    # fitted again on all lines aligned on the curve so that its blur and band gap do not move
    # with the noise. Where it disagrees with the derivative, the model does not describe this
    # rise: the derivative stands.
    rise = _aligned_rise_model(grey, camera, xs, lip_y, expected, rise, blur_mm, black)
    try:
        by_model = _track_by_model(grey, camera, xs, x_hub, lip_y, expected, rise, TRACK_PASSES[-1][1])
    except Rejected:
        by_model = None
    model_stands = by_model is not None and (rise.edge_hidden or abs(by_model[0] - height) <= MODEL_AGREEMENT_MM)
    if model_stands:
        height, residual, used, coef, ok, z_lines = by_model
    if used.sum() < MIN_LINE_SHARE * len(xs):
        # the curve holds on a few lines only: it may have slid to another edge (a band's top)
        raise Rejected("lip_ambiguous", f"lip edge followed on {used.sum()} of {len(xs)} lines")
    wide = None
    clipped = _bright_side_clipped(zs, central, height)
    if clipped:
        height, residual, used, coef, ok, z_lines = _refit_clipped(
            grey, camera, xs, x_hub, lip_y, coef, blur_px if level_blur is None else level_blur(), mm_per_px
        )
    elif model_stands:
        wide = _wider_span(grey, camera, xs, x_hub, lip_y, rise, TRACK_PASSES[-1][1], by_model)
    if wide is not None:
        height, curve_points = wide
    else:
        curve_points = np.stack([xs[ok][used] - x_hub, z_lines[ok][used]], axis=1)  # (dx, z) the curve holds on
    if residual > 0.5:
        raise Rejected("lip_ambiguous", f"lip edge is ragged (residual {residual:.2f} mm)")
    # the step just above and below the edge, in the windows the lip was chosen by: further up,
    # a black car's panel above a narrow lit band is as dark as the well, and a lip found clearly
    # (0.01-0.16 mm off on nine such frames) was rejected as too faint
    below = (zs > height - LEVEL_BELOW_MM[1]) & (zs < height - LEVEL_BELOW_MM[0])
    above = (zs > height + LEVEL_ABOVE_MM[0]) & (zs < height + LEVEL_ABOVE_MM[1])
    dark = float(np.median(central[below])) if below.any() else float("nan")
    bright = float(np.median(central[above])) if above.any() else float("nan")
    contrast = bright - dark
    # the edge was chosen clear (a faint step only if sharp): here a faint step's rule is enough
    if not np.isfinite(contrast) or not _clear_step(dark, bright, black, sharp_edge=True):
        raise Rejected("lip_not_found", f"lip step of {contrast:.1f} grey levels is too faint")
    point = np.array([x_hub, lip_y, height])
    edge_points = np.stack([x_hub + curve_points[:, 0], np.full(len(curve_points), lip_y), curve_points[:, 1]], axis=1)
    return LipEdge(
        height_mm=height,
        point_world=point,
        residual_mm=residual,
        contrast=contrast,
        dark_level=dark,
        bright_level=bright,
        edge_points_world=edge_points,
        height_se_mm=residual * float(np.sqrt(LINE_CORRELATION_GAIN**2 * _height_variance(curve_points[:, 0])
                                              + LINE_COMMON_SHARE)),
        clipped=clipped,
    )


def _follow(grey, camera, x_hub, lip_y, rise: RiseModel, sigma_mm, by_model=False):
    """Step 2 of find_lip: the edge along more and more lines, each searched in a window about
    the curve so far. Returns the last pass's lines, their expected heights and its track."""
    coef = np.array([rise.z_edge])
    # the span grows step by step: a curve fitted on a short span extrapolates its curvature badly
    for k, (half_span, window_mm) in enumerate(TRACK_PASSES):
        xs = x_hub + np.arange(-half_span, half_span + 0.5 * TRACK_SPACING_MM, TRACK_SPACING_MM)
        expected = _curve(coef, xs - x_hub)
        coarse = k < len(TRACK_PASSES) - 1  # the last pass gives a height, the others a window
        if rise.edge_hidden or by_model:
            track = _track_by_model(grey, camera, xs, x_hub, lip_y, expected, rise, window_mm, coarse)
        else:
            track = _track_by_derivative(grey, camera, xs, x_hub, lip_y, expected, sigma_mm, window_mm, coarse)
        coef = track[3]
    return xs, expected, track


def _bright_side_clipped(zs, profile, height) -> bool:
    above = (zs > height + 0.8) & (zs < height + 4.0)
    return bool(above.any() and np.max(profile[above]) >= SATURATION_DN)


def _track_by_derivative(grey, camera, xs, x_hub, lip_y, expected, sigma_mm, window_mm, coarse=False):
    offsets = np.arange(-window_mm - 3 * sigma_mm, window_mm + 3 * sigma_mm + STEP_MM / 2, STEP_MM)
    profiles, seen = _aligned_profiles(grey, camera, xs, lip_y, expected, offsets, coarse)
    z_lines, strength = _nearest_peaks(offsets, derivative(profiles, STEP_MM, sigma_mm), np.zeros(len(xs)), window_mm)
    return _fit_lines(xs - x_hub, z_lines + expected, strength, seen)


def _track_by_model(grey, camera, xs, x_hub, lip_y, expected, rise: RiseModel, window_mm, coarse=False):
    if rise.edge_hidden:
        assert rise.band_gap_mm is not None  # a hidden edge is the foot of a band's rise
        window_mm = min(window_mm, 0.4 * rise.band_gap_mm)  # one gap further up fits the model too
    reach = 3.0 * rise.blur_mm + window_mm
    offsets = np.arange(-reach - 1.0, (rise.band_gap_mm or 0.0) + reach + STEP_MM / 2, STEP_MM)
    profiles, seen = _aligned_profiles(grey, camera, xs, lip_y, expected, offsets, coarse)
    z_lines, strength = _step_edges(offsets, profiles, rise.band_gap_mm, rise.blur_mm, window_mm)
    return _fit_lines(xs - x_hub, z_lines + expected, strength, seen)


def _aligned_profiles(grey, camera, xs, lip_y, expected, offsets, coarse=False):
    """Profiles up each line at `offsets` about the expected curve; lines leaving the image zeroed."""
    profiles, _ = _sample_lines(grey, camera, xs, lip_y, expected[:, None] + offsets[None, :], coarse)
    seen = np.isfinite(profiles).all(axis=1)
    return np.where(seen[:, None], profiles, 0.0), seen


def _fit_lines(dx, z_lines, strength, seen):
    ok = seen & np.isfinite(z_lines) & (strength > 0.3 * np.nanmax(np.where(seen, strength, np.nan), initial=0.0))
    if ok.sum() < 5:
        raise Rejected("lip_ambiguous", "lip edge found on too few lines")
    height, residual, used, coef = _fit_height(dx[ok], z_lines[ok])
    return height, residual, used, coef, ok, z_lines


def _wider_span(grey, camera, xs, x_hub, lip_y, rise: RiseModel, window_mm, narrow):
    """The curve on lines out to WIDE_HALF_SPAN_MM where it agrees with the narrow one (see
    _wider_curve): (height, the (dx, z) it holds on) or None. The outer lines' windows sit on
    the narrow curve extended."""
    height, residual, used, coef, ok, z_lines = narrow
    step = xs[1] - xs[0]
    left = np.arange(xs[0] - step, x_hub - WIDE_HALF_SPAN_MM - 1e-9, -step)[::-1]
    right = np.arange(xs[-1] + step, x_hub + WIDE_HALF_SPAN_MM + 1e-9, step)
    outer = np.concatenate([left, right])
    if outer.size == 0:
        return None
    try:
        outer_track = _track_by_model(grey, camera, outer, x_hub, lip_y, _curve(coef, outer - x_hub), rise, window_mm)
    except Rejected:
        return None  # the outer lines leave the image or find no edge: the narrow curve it is
    outer_ok, outer_z = outer_track[4], outer_track[5]
    return _wider_curve((xs - x_hub)[ok][used], z_lines[ok][used], height, residual,
                        (outer - x_hub)[outer_ok], outer_z[outer_ok])


def _wider_curve(dx_narrow, z_narrow, narrow_height, residual, dx_outer, z_outer):
    """The curve through the narrow and the outer line edges, if its height agrees with the
    narrow curve's: (height, the (dx, z) it holds on), else None.

    A test of two nested fits (Lepski's rule): under the lines' noise alone the two heights
    differ with variance var(narrow) - var(wide); a larger difference means the arch bends away
    from the parabola further out, and the narrow curve stands. The noise is the narrow
    curve's residual, which also holds the lip's own small waviness: the test is conservative.
    Between agreement and disagreement the height moves smoothly from the wide to the narrow
    one: a hard switch made a car near the threshold flip between the two from frame to frame,
    which added more scatter than the wider span took away (gauge SD 0.0108 -> 0.0159 mm on one car).
    """
    dx = np.concatenate([dx_narrow, dx_outer])
    z = np.concatenate([z_narrow, z_outer])
    height, _, used, _ = _fit_height(dx, z)
    var_gap = _height_variance(dx_narrow) - _height_variance(dx[used])
    se = residual * LINE_CORRELATION_GAIN * np.sqrt(max(var_gap, 1e-12))
    t = abs(height - narrow_height) / se
    weight = float(np.clip((SPAN_DISAGREEMENT_SE - t) / (SPAN_DISAGREEMENT_SE - SPAN_AGREEMENT_SE), 0.0, 1.0))
    if weight == 0.0:
        return None
    return narrow_height + weight * (height - narrow_height), np.stack([dx[used], z[used]], axis=1)


def _height_variance(dx: np.ndarray) -> float:
    """Variance of the fitted curve's value at dx = 0, per unit variance of one line's edge."""
    A = np.polynomial.polynomial.polyvander(dx, CURVE_DEGREE)
    return float(np.linalg.inv(A.T @ A)[0, 0])


def _refit_clipped(grey, camera, xs, x_hub, lip_y, coef, blur_px, mm_per_px):
    """Per-line lip edges where the panel clips, from a blurred-step model fitted on the pixels
    themselves (see clipped_edge_offsets), then the curve.

    Only the foot of a clipped rise is seen, a pixel or two per line, which cannot fix both the
    rise's height and its place: the height is fitted smoothly along the lip on every line's
    pixels at once (with a curve for the edge), then each line's edge with that height.
    """
    sigma_mm = blur_px * mm_per_px
    dx = xs - x_hub
    expected = _curve(coef, dx)
    # the well's level just below the rise, per line (it may brighten towards the lip)
    below = np.arange(-2.0 - 4.0 * sigma_mm, -2.0, STEP_MM)
    well, _ = _sample_lines(grey, camera, xs, lip_y, expected[:, None] + below[None, :])
    dark_lines = np.nanmedian(well, axis=1)
    reach_px = (2.0 + 2.5 * sigma_mm) / mm_per_px
    curve_u, curve_v = camera.project_xz(xs, expected, lip_y)
    above_v = camera.project_xz(xs[:1], expected[:1] + 1.0, lip_y)[1][0]
    values, distance, pixel_x = pixels_near_curve(grey, curve_u, curve_v, xs, reach_px)
    up = -1.0 if above_v < curve_v[0] else 1.0  # the panel, the bright side, is up the lip plane
    line = np.clip(np.rint((pixel_x - xs[0]) / (xs[1] - xs[0])).astype(np.intp), 0, len(xs) - 1)
    pixel_dx = pixel_x - x_hub
    offsets = clipped_edge_offsets(up * distance, values, dark_lines[line], line, len(xs), blur_px, 1.0,
                                   np.polynomial.polynomial.polyvander(pixel_dx, CURVE_DEGREE),
                                   np.polynomial.polynomial.polyvander(pixel_dx / TRACK_HALF_SPAN_MM, CLIPPED_AMP_DEGREE))
    # offsets are across the imaged curve; up the line they are longer where the curve slopes
    z_lines = expected + offsets * mm_per_px * np.hypot(1.0, np.gradient(curve_v, curve_u))
    ok = np.isfinite(z_lines)
    if ok.sum() < 5:
        raise Rejected("saturated", "the lip is clipped on too many lines to locate")
    height, residual, used, coef_fit = _fit_height(dx[ok], z_lines[ok])
    return height, residual, used, coef_fit, ok, z_lines


def _lip_candidates(
    zs: np.ndarray, profile: np.ndarray, d: np.ndarray, smooth: np.ndarray, blur_mm: float, smooth_mm: float, black: float
) -> tuple[list[float], np.ndarray]:
    """The clear dark-to-bright steps above the darkest part of the wheel well, lowest first:
    the lowest is most likely the lip; and where the sharp rises too faint to be chosen are.

    Above the lip there may be stronger steps (cladding to paint, the light bar's reflection),
    below it the tyre's lettering; the lip is where the dark well ends. A step counts when the
    grey level just above is clearly higher than just below, in difference and in ratio.
    """
    n = len(d)
    is_peak = np.zeros(n, bool)
    is_peak[1:-1] = (d[1:-1] >= d[:-2]) & (d[1:-1] > d[2:]) & (d[1:-1] > 0)
    peaks = np.flatnonzero(is_peak)
    if peaks.size == 0:
        return [], np.empty(0)
    strongest = peaks[np.argmax(d[peaks])]
    # the well's darkest part lies below the lowest strong step, not the strongest: under a haze's
    # veil a black cladding above the lip can be darker than the well, and the strongest step
    # (the cladding's top to the paint) had the lip below its darkest part, out of the search
    # (+45 mm, accepted)
    lowest_strong = peaks[d[peaks] >= STRONG_STEP_SHARE * d[strongest]][0]
    well = int(np.argmin(smooth[: lowest_strong + 1]))
    below_lo, below_hi = int(LEVEL_BELOW_MM[1] / STEP_MM), int(LEVEL_BELOW_MM[0] / STEP_MM)
    above_lo, above_hi = int(LEVEL_ABOVE_MM[0] / STEP_MM), int(LEVEL_ABOVE_MM[1] / STEP_MM)
    candidates = peaks[(peaks > well) & (peaks <= strongest) & (peaks >= below_lo) & (peaks + above_hi < n)]
    if candidates.size == 0:
        return [], np.empty(0)
    # mean grey level just below and just above each candidate (running sums: many candidates)
    csum = np.concatenate([[0.0], np.cumsum(profile)])
    dark = (csum[candidates - below_hi] - csum[candidates - below_lo]) / (below_lo - below_hi)
    bright = (csum[candidates + above_hi] - csum[candidates + above_lo]) / (above_hi - above_lo)
    # and the candidate must be about as steep as a blurred step of that height: a noise ripple
    # in the well a few mm below the lip sees the lip's rise in its upper window, not under itself
    steepest_possible = (bright - dark) / (np.sqrt(blur_mm**2 + smooth_mm**2) * np.sqrt(2.0 * np.pi))
    sharpness = d[candidates] / np.maximum(steepest_possible, 1e-9)
    sharp = sharpness >= FAINT_STEP_SHARPNESS
    clear = _clear_step(dark, bright, black, sharp) & (sharpness >= 0.5)
    too_faint = ~clear & (bright - dark >= SHARP_RISE_DN) & (_ratio_above_black(dark, bright, black) >= MIN_STEP_RATIO)
    sharp_rises = zs[candidates[sharp & too_faint]]
    # each at the steepest peak of its rise, not a shoulder at its foot (haze, a clipped top);
    # only within the blur's reach, a separate step further up (a narrow lip band's top) stays
    # apart. A peak, not any sample: the flank of a band's top a few mm up is steeper than a
    # faint lip and would carry the edge up to the band's top (+3 mm on a black car at 150 lux).
    reach = int(max(1.2 * blur_mm, 0.6) / STEP_MM)
    steepest = []
    for i in candidates[clear]:
        near = peaks[np.abs(peaks - i) <= reach]
        z = float(zs[near[np.argmax(d[near])]])
        if z not in steepest:
            steepest.append(z)
    return steepest, sharp_rises


def _step_design(z: np.ndarray, starts: np.ndarray, sigma: float) -> np.ndarray:
    """Columns [1, Phi((z - s_k) / sigma) ...] for each row of `starts` (C, K) -> (C, N, K + 1)."""
    steps = ndtr((z[None, :, None] - starts[:, None, :]) / sigma)
    return np.concatenate([np.ones((len(starts), len(z), 1)), steps], axis=2)


def _least_squares(X: np.ndarray, Y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per design X (C, N, P) and data Y (N, L): coefficients (C, P, L) and residual sums (C, L)."""
    Xt = X.transpose(0, 2, 1)  # matmul, not einsum: BLAS, several times faster here
    XtX = Xt @ X + 1e-9 * np.eye(X.shape[2])
    XtY = Xt @ Y
    beta = np.linalg.solve(XtX, XtY)
    rss = (Y * Y).sum(axis=0)[None, :] - (beta * XtY).sum(axis=1)
    return beta, rss


@dataclass(frozen=True)
class RiseModel:
    """The lip's rise on the mean profile: where it is, how soft, and a band edge beside it."""

    z_edge: float
    blur_mm: float
    band_gap_mm: float | None  # a second step this far above the edge (the lip band's top), if any
    edge_hidden: bool  # the edge has no derivative peak of its own: it is the foot of a larger rise


def _rise_model(zs, profile, z_steep, blur_mm, hidden: bool, black: float = 0.0) -> RiseModel:
    """Blurred-step models of the rise at the steepest point `z_steep`, blur free (a rolled lip is
    softer than the rim's edge): one step, or two steps of one common blur.

    - a narrow lip band darker than the panel: two steps whose derivative peaks merge, the
      steepest point is the band's top and the arch edge the lower step (edge_hidden);
    - a band brighter or darker than the panel a few mm above a clear edge: the per-line fits
      model its top too, so that it does not pull the edge;
    - otherwise one step.
    A second step counts only where it explains the rise far better than one step does.
    `hidden` True looks for a darker band hiding the edge (else one step), False for a band's
    top above a clear edge. The grids are coarse (0.2 mm): the lines' fits and `_polish_rise`
    place the edge finely. `black` is the frame's (see _clear_step; 0 where none is known).
    """
    blurs = blur_mm * np.array([1.0, 1.3, 1.7, 2.2, 3.0])
    near_steep = np.arange(z_steep - 0.6, z_steep + 0.61, 0.2)
    if hidden:
        return _hidden_edge(zs, profile, z_steep, blurs, near_steep, black) or RiseModel(z_steep, blur_mm, None, False)
    return _band_above(zs, profile, z_steep, blurs, near_steep)


def _hidden_edge(zs, profile, z_steep, blurs, near_steep, black) -> RiseModel | None:
    """A lower step below the steepest point (a darker band), if it alone is a clear lip step."""
    _, best, evidence = _one_or_two_steps(
        zs, profile, z_steep, (-7.0, 4.0), blurs,
        lambda b: np.arange(z_steep - 6.0, z_steep - BAND_MIN_GAP_BLURS * b, 0.2), lambda b: near_steep,
    )
    if best is None or evidence <= TWO_STEP_EVIDENCE:
        return None
    z_low, z_high, (well, step_low, step_high), b = best
    clear = _clear_step(well, well + step_low, black) and step_low >= HIDDEN_BAND_MIN_SHARE * step_high
    return RiseModel(z_low, b, z_high - z_low, edge_hidden=True) if clear and step_high >= MIN_STEP_DN else None


def _band_above(zs, profile, z_steep, blurs, near_steep) -> RiseModel:
    """A band's top above the lip's own edge, brighter or darker; else one step."""
    one_blur, best, evidence = _one_or_two_steps(
        zs, profile, z_steep, (-5.0, 9.0), blurs, lambda b: near_steep,
        lambda b: np.arange(z_steep + BAND_MIN_GAP_BLURS * b - 0.6, z_steep + 8.0, 0.2),
    )
    # the band's top must itself be a visible step, not a residual's fine tuning of a strong edge
    if best is not None and abs(best[2][2]) >= MIN_STEP_DN and evidence > TWO_STEP_EVIDENCE:
        z_low, z_high, _, b = best
        return RiseModel(z_low, b, z_high - z_low, edge_hidden=False)
    return RiseModel(z_steep, one_blur, None, edge_hidden=False)


def _aligned_rise_model(grey, camera, xs, lip_y, expected, rise: RiseModel, blur_mm: float, black: float) -> RiseModel:
    """The rise's model on the mean of all lines aligned on the tracked curve (z_edge relative
    to it); the central lines' model where the two disagree on what the rise is."""
    offsets = np.arange(-7.0, 10.0, STEP_MM)
    profiles, seen = _aligned_profiles(grey, camera, xs, lip_y, expected, offsets)
    if seen.sum() < 5:
        return rise
    mean = profiles[seen].mean(axis=0)
    steep = rise.band_gap_mm if rise.edge_hidden else 0.0
    refined = _rise_model(offsets, mean, steep, blur_mm, hidden=rise.edge_hidden, black=black)
    if refined.edge_hidden != rise.edge_hidden:
        return rise  # the central lines and all lines disagree on what the rise is: keep the first
    return _polish_rise(offsets, mean, refined)


def _polish_rise(z: np.ndarray, y: np.ndarray, rise: RiseModel) -> RiseModel:
    """The grid's blur and gap made continuous by nonlinear least squares: a grid step of either
    would move every line's edge by the same amount from frame to frame.

    Parameters (well, height_1, edge, blur[, height_2, gap]), analytic Jacobian.
    """
    two = rise.band_gap_mm is not None
    window = (z >= rise.z_edge - 5.0) & (z <= rise.z_edge + (rise.band_gap_mm or 0.0) + 4.0)
    z, y = z[window], y[window]

    def parts(p):
        u1 = (z - p[2]) / p[3]
        u2 = (z - p[2] - p[5]) / p[3] if two else None
        return u1, u2

    def residual(p):
        u1, u2 = parts(p)
        f = p[0] + p[1] * ndtr(u1)
        if two:
            f = f + p[4] * ndtr(u2)
        return f - y

    def jacobian(p):
        u1, u2 = parts(p)
        g1 = np.exp(-0.5 * u1 * u1) / np.sqrt(2 * np.pi)
        cols = [np.ones_like(z), ndtr(u1), -p[1] * g1 / p[3], -p[1] * g1 * u1 / p[3]]
        if two:
            g2 = np.exp(-0.5 * u2 * u2) / np.sqrt(2 * np.pi)
            cols[2] = cols[2] - p[4] * g2 / p[3]
            cols[3] = cols[3] - p[4] * g2 * u2 / p[3]
            cols += [ndtr(u2), -p[4] * g2 / p[3]]
        return np.stack(cols, axis=1)

    start = [float(np.min(y)), float(np.ptp(y)), rise.z_edge, rise.blur_mm]
    lower = [-np.inf, -np.inf, rise.z_edge - 1.0, 0.5 * rise.blur_mm]
    upper = [np.inf, np.inf, rise.z_edge + 1.0, 2.0 * rise.blur_mm]
    if rise.band_gap_mm is not None:
        start += [0.0, rise.band_gap_mm]
        lower += [-np.inf, BAND_MIN_GAP_BLURS * 0.5 * rise.blur_mm]
        upper += [np.inf, 12.0]
    x = _levenberg_marquardt(residual, jacobian, np.array(start), np.array(lower), np.array(upper))
    if x is None:
        return rise
    blur = float(x[3])
    gap = float(x[5]) if two and x[5] >= BAND_MIN_GAP_BLURS * blur else rise.band_gap_mm
    return RiseModel(float(x[2]), blur, gap, rise.edge_hidden)


def _levenberg_marquardt(residual, jacobian, x, lower, upper, iterations=20):
    """A few damped Gauss-Newton steps kept inside the bounds (scipy's least_squares costs ten
    times more on a problem this small). None if it does not settle."""
    x = np.clip(x, lower, upper)
    r = residual(x)
    cost = float(r @ r)
    damping = 1e-3
    for _ in range(iterations):
        J = jacobian(x)
        JtJ = J.T @ J
        g = J.T @ r
        scale = np.diag(JtJ).copy() + 1e-12
        while damping < 1e8:
            step = np.linalg.solve(JtJ + damping * np.diag(scale), -g)
            trial = np.clip(x + step, lower, upper)
            r_trial = residual(trial)
            trial_cost = float(r_trial @ r_trial)
            if trial_cost < cost:
                break
            damping *= 10.0
        else:
            return x  # no step lowers the cost: at the minimum
        settled = cost - trial_cost <= 1e-9 * max(cost, 1e-12)
        x, r, cost = trial, r_trial, trial_cost
        damping = max(damping / 10.0, 1e-9)
        if settled:
            return x
    return x if np.all(np.isfinite(x)) else None


def _one_or_two_steps(zs, profile, z_steep, window, blurs, lower_grid, upper_grid):
    """Both models on the profile within `window` (mm about z_steep), each blur tried; the step
    grids depend on the blur. Returns (one step's blur, best two steps (low, high, heights,
    blur) or None, the evidence for two steps)."""
    sel = (zs >= z_steep + window[0]) & (zs <= z_steep + window[1])
    z, y = zs[sel], profile[sel]
    one_rss, one_blur, _ = _best_one_step(z, y, z_steep, blurs)
    best = _best_two_steps(z, y, [lower_grid(b) for b in blurs], [upper_grid(b) for b in blurs], blurs)
    if best is None:
        return one_blur, None, -np.inf
    return one_blur, best[1:], _evidence(one_rss, best[0], len(z))


def _evidence(rss_one: float, rss_two: float, n: int) -> float:
    """Residual drop from one step to two, in noise variances (floored: 8-bit quantisation)."""
    return (rss_one - rss_two) / max(rss_two / (n - 5), 0.25)


def _best_one_step(z, y, z_near, blurs):
    """Least squares of y = a + A Phi((z - s) / blur) over starts s near z_near and the blurs:
    (rss, blur, s), from the 2 x 2 normal equations of every (s, blur) at once."""
    starts = np.arange(z_near - 1.0, z_near + 1.0, 0.05)
    steps = ndtr((z[None, None, :] - starts[None, :, None]) / blurs[:, None, None])  # (B, S, N)
    n, sum_y = len(z), float(y.sum())
    sum_s, sum_ss, sum_sy = steps.sum(-1), (steps * steps).sum(-1), steps @ y
    det = n * sum_ss - sum_s * sum_s
    det = np.where(np.abs(det) > 1e-12, det, np.inf)
    well = (sum_ss * sum_y - sum_s * sum_sy) / det
    height = (n * sum_sy - sum_s * sum_y) / det
    rss = float(y @ y) - well * sum_y - height * sum_sy
    b, k = np.unravel_index(int(np.argmin(rss)), rss.shape)
    return float(rss[b, k]), float(blurs[b]), float(starts[k])


def _padded(grids: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Grids of different lengths -> (B, longest) array, zero-padded, and the mask of real entries."""
    longest = max(max(len(g) for g in grids), 1)
    values = np.zeros((len(grids), longest))
    real = np.zeros((len(grids), longest), bool)
    for k, g in enumerate(grids):
        values[k, : len(g)], real[k, : len(g)] = g, True
    return values, real


def _best_two_steps(z, y, lowers, uppers, blurs):
    """Least squares of y = a + A1 Phi((z - l) / blur) + A2 Phi((z - h) / blur) over each blur's
    grids of l and h (h - l >= BAND_MIN_GAP_BLURS blurs: closer steps are one step of another
    shape), all blurs in one batch. (rss, l, h, (a, A1, A2), blur) or None."""
    lower, lower_real = _padded(lowers)
    upper, upper_real = _padded(uppers)
    b = np.asarray(blurs, np.float64)[:, None, None]
    low = ndtr((z[None, None, :] - lower[:, :, None]) / b)  # (B, L, N)
    high = ndtr((z[None, None, :] - upper[:, :, None]) / b)  # (B, U, N)
    # the intercept taken out by centring: per (blur, l, h) a 2 x 2 system in closed form,
    # from sums over each step alone
    n = len(z)
    y_mean = float(y.mean())
    yc = y - y_mean
    low_sum, high_sum = low.sum(-1), high.sum(-1)
    s_ll = ((low * low).sum(-1) - low_sum**2 / n)[:, :, None]
    s_hh = ((high * high).sum(-1) - high_sum**2 / n)[:, None, :]
    s_lh = low @ high.transpose(0, 2, 1) - low_sum[:, :, None] * high_sum[:, None, :] / n
    s_ly = (low @ yc)[:, :, None]
    s_hy = (high @ yc)[:, None, :]
    det = s_ll * s_hh - s_lh * s_lh
    separable = (upper[:, None, :] - lower[:, :, None] >= BAND_MIN_GAP_BLURS * b) & (det > 1e-9)
    separable &= lower_real[:, :, None] & upper_real[:, None, :]
    if not separable.any():
        return None
    det = np.where(separable, det, 1.0)
    step_low = (s_hh * s_ly - s_lh * s_hy) / det
    step_high = (s_ll * s_hy - s_lh * s_ly) / det
    rss = np.where(separable, float(yc @ yc) - step_low * s_ly - step_high * s_hy, np.inf)
    k, i, j = np.unravel_index(int(np.argmin(rss)), rss.shape)
    a1, a2 = float(step_low[k, i, j]), float(step_high[k, i, j])
    well = y_mean - (a1 * low_sum[k, i] + a2 * high_sum[k, j]) / n
    return float(rss[k, i, j]), float(lower[k, i]), float(upper[k, j]), np.array([well, a1, a2]), float(blurs[k])


def _step_edges(offsets, profiles, gap_mm, blur_mm, window_mm):
    """Per line, least-squares position of a blurred step (and of a second one `gap_mm` above
    it, amplitudes free) searched within +-window_mm: (positions, step heights)."""
    starts = np.arange(-window_mm, window_mm + 1e-9, 0.05)[:, None]
    if gap_mm is not None:
        starts = np.concatenate([starts, starts + gap_mm], axis=1)
    beta, rss = _least_squares(_step_design(offsets, starts, blur_mm), profiles.T)
    idx = np.argmin(rss, axis=0)
    lines = np.arange(profiles.shape[0])
    inner = (idx > 0) & (idx < len(starts) - 1)
    sub = peak_subsample(-rss.T, idx)
    z = np.where(inner, np.interp(sub, np.arange(len(starts)), starts[:, 0]), np.nan)
    strength = np.where(inner, beta[idx, 1, lines], np.nan)
    return z, strength


def _nearest_peaks(zs, d, expected, window_mm):
    """Per line, the sub-sample position and height of the derivative maximum nearest `expected`."""
    n = d.shape[1]
    is_peak = np.zeros_like(d, bool)
    is_peak[:, 1:-1] = (d[:, 1:-1] >= d[:, :-2]) & (d[:, 1:-1] > d[:, 2:]) & (d[:, 1:-1] > 0)
    distance = np.abs(zs[None, :] - expected[:, None])
    # peaks compete by distance, weakly by strength, so noise ripples beside the edge lose
    score = np.where(is_peak & (distance <= window_mm), distance - 0.5 * d / (d.max(axis=1, keepdims=True) + 1e-9), np.inf)
    idx = np.argmin(score, axis=1)
    found = np.isfinite(score[np.arange(len(idx)), idx]) & (idx > 0) & (idx < n - 1)
    sub = peak_subsample(d, idx)
    z = np.where(found, zs[0] + sub * STEP_MM, np.nan)
    strength = np.where(found, d[np.arange(len(idx)), idx], np.nan)
    return z, strength


def _curve(coef: np.ndarray, dx: np.ndarray) -> np.ndarray:
    """The fitted curve's height at offsets dx from the hub (coef in rising powers)."""
    return np.polynomial.polynomial.polyval(dx, coef)


def _fit_height(dx: np.ndarray, z: np.ndarray) -> tuple[float, float, np.ndarray, np.ndarray]:
    """Robust polynomial z(dx) through the line edges; the value at dx = 0."""
    used = np.ones(len(dx), bool)
    A = np.polynomial.polynomial.polyvander(dx, CURVE_DEGREE)
    for _ in range(3):
        coef, *_ = np.linalg.lstsq(A[used], z[used], rcond=None)
        res = z - A @ coef
        scale = 1.4826 * np.median(np.abs(res[used])) + 1e-3
        new_used = np.abs(res) <= max(3.0 * scale, 0.05)
        if new_used.sum() < 5 or bool((new_used == used).all()):
            break
        used = new_used
    res = z[used] - A[used] @ coef
    dof = max(int(used.sum()) - CURVE_DEGREE - 1, 1)
    residual = float(np.sqrt(np.sum(res**2) / dof))
    return float(coef[0]), residual, used, coef
