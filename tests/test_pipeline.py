"""The default pipeline stage by stage on twin frames with exact ground truth, and its rejections."""

import dataclasses

import cv2
import numpy as np
import pytest

from sim.catalog import MODELS, default_station
from sim.dataset import frame_seeds
from sim.render import render_frame
from sim.scene import PAINTS, sample_car
from wheelarch.files import load_station, read_image
from workers.vision.hub import ClassicalHubLocaliser
from workers.vision.pipeline import measure_frame, measure_wheel, prepare_camera, to_grey
from workers.vision.rim import fit_circle, fit_rim, level_edge_blur


@pytest.fixture(scope="module")
def measured(field_set):
    truth, lines = field_set
    station = load_station(truth.parent / "station.json")
    prepared = {pos: prepare_camera(cam) for pos, cam in station.cameras.items()}
    results = []
    for line in lines:
        image = read_image(truth.parent / line["image"])
        results.append((line, image, measure_frame(image, prepared[line["camera"]], MODELS[line["model"]], line["camera"])))
    return results, prepared


def test_every_field_frame_is_measured(measured):
    results, _ = measured
    rejected = [(line["image"], r.reason, r.detail) for line, _, r in results if not r.ok]
    assert not rejected


def test_hub_centre_rim_radius_and_lip_point_are_sub_pixel(measured):
    results, _ = measured
    for line, _, r in results:
        assert np.hypot(*np.subtract(r.hub_center_px, line["hub_center_px"])) < 0.15, line["image"]
        assert abs(r.rim_radius_px - line["rim_radius_px"]) < 0.1, line["image"]
        assert np.hypot(*np.subtract(r.arch_point_px, line["arch_point_px"])) < 0.3, line["image"]


def test_arch_height_is_well_inside_the_tolerance(measured):
    results, _ = measured
    errors = np.array([r.arch_height_mm - line["arch_height_mm"] for line, _, r in results])
    assert np.abs(errors).max() < 0.25
    assert np.abs(errors).mean() < 0.1


def test_heights_follow_the_car_not_the_recipe(measured):
    """A program that printed the nominal would fail: the true heights scatter around it."""
    results, _ = measured
    true_dev = np.array([line["arch_height_mm"] - MODELS[line["model"]].nominal_mm[line["camera"]] for line, _, _ in results])
    meas_dev = np.array([r.arch_height_mm - MODELS[line["model"]].nominal_mm[line["camera"]] for line, _, r in results])
    assert true_dev.std() > 1.0
    assert np.corrcoef(true_dev, meas_dev)[0, 1] > 0.99


def test_station_correction_is_applied(measured):
    results, prepared = measured
    line, image, r = results[0]
    cam = prepared[line["camera"]].camera
    shifted = type(cam)(cam.image_size, cam.K, cam.dist, cam.R, cam.t, 1.001, -0.5)
    r2 = measure_frame(image, prepare_camera(shifted), MODELS[line["model"]], line["camera"])
    assert r2.arch_height_raw_mm == pytest.approx(r.arch_height_raw_mm, abs=1e-9)
    assert r2.arch_height_mm == pytest.approx(1.001 * r.arch_height_raw_mm - 0.5, abs=1e-9)


def _reject_reason(image, measured):
    results, prepared = measured
    line = results[0][0]
    return measure_frame(image, prepared[line["camera"]], MODELS[line["model"]], line["camera"])


def test_black_frame_is_too_dark(measured):
    r = _reject_reason(np.zeros((1536, 2048), np.uint8), measured)
    assert (r.status, r.reason) == ("rejected", "too_dark")
    assert r.arch_height_mm is None


def test_saturated_frame(measured):
    r = _reject_reason(np.full((1536, 2048), 255, np.uint8), measured)
    assert r.reason == "saturated"


def test_frame_without_a_wheel(measured):
    rng = np.random.default_rng(3)
    frame = np.clip(rng.normal(120, 6, (1536, 2048)), 0, 255).astype(np.uint8)
    frame = cv2.GaussianBlur(frame, (0, 0), 1.0)
    r = _reject_reason(frame, measured)
    # the detector is not sure of anything, the classical search fits a circle to noise
    assert r.reason == "rim_edge_incomplete" and "not a clean circle" in r.detail


def test_blurred_frame(measured):
    results, _ = measured
    blurred = cv2.GaussianBlur(results[0][1], (0, 0), 9.0)
    r = _reject_reason(blurred, measured)
    assert r.reason == "blurred" and r.arch_height_mm is None
    sigma = float(r.detail.rsplit("sigma ", 1)[1].split(" px")[0])
    assert sigma > 3.5  # MAX_EDGE_SIGMA_PX: the rim edge's own blur, measured (7.1 px here)


def test_wrong_frame_size(measured):
    r = _reject_reason(np.zeros((480, 640), np.uint8), measured)
    assert r.reason == "image_size_mismatch"


def test_several_frames_of_one_wheel_combine(measured):
    results, prepared = measured
    line, image, _single = results[1]
    noisy = np.clip(image.astype(np.int16) + np.random.default_rng(0).integers(-2, 3, image.shape), 0, 255).astype(np.uint8)
    combined, per_frame = measure_wheel(
        [image, noisy, np.zeros_like(image)], prepared[line["camera"]], MODELS[line["model"]], line["camera"]
    )
    assert combined.ok and [r.ok for r in per_frame] == [True, True, False]
    assert combined.quality["frames_used"] == 2
    assert abs(combined.arch_height_mm - line["arch_height_mm"]) < 0.25


def test_circle_fit_ignores_outliers():
    rng = np.random.default_rng(1)
    a = rng.uniform(0, 2 * np.pi, 400)
    pts = np.stack([12.0 + 215.9 * np.cos(a), 330.0 + 215.9 * np.sin(a)], axis=1) + rng.normal(0, 0.05, (400, 2))
    pts[:60] += rng.normal(0, 15, (60, 2))  # spokes, lettering
    centre, radius, weights = fit_circle(pts)
    assert np.allclose(centre, [12.0, 330.0], atol=0.02)
    assert radius == pytest.approx(215.9, abs=0.02)
    assert (weights[:60] == 0).mean() > 0.8


def test_prepared_camera_is_reusable_across_models(measured):
    """Preparation depends on the camera only, so one prepared camera serves every recipe: the
    fixture measured the three models' frames with one object per camera, and measuring them
    again, in the other order, gives the same heights."""
    results, prepared = measured
    fl = [(line, image, r) for line, image, r in results if line["camera"] == "FL"]
    assert len({line["model"] for line, _, _ in fl}) == 3
    for line, _, r in fl:
        assert r.ok and r.arch_height_mm == pytest.approx(line["arch_height_mm"], abs=0.3)
    again = [measure_frame(image, prepared["FL"], MODELS[line["model"]], "FL") for line, image, _ in reversed(fl)]
    assert [r.arch_height_mm for r in reversed(again)] == [r.arch_height_mm for _, _, r in fl]


def test_a_wrong_recipe_is_rejected_not_mismeasured(measured):
    """The MES sends a model whose nominal is 90 mm off: the frame's lip is implausible for it."""
    import dataclasses

    results, prepared = measured
    line, image, _ = results[0]
    model = MODELS[line["model"]]
    wrong = dataclasses.replace(model, nominal_mm={p: v + 90.0 for p, v in model.nominal_mm.items()})
    r = measure_frame(image, prepared[line["camera"]], wrong, line["camera"])
    assert r.reason == "lip_implausible" and r.arch_height_mm is None


def test_the_plausible_window_is_the_specification_and_a_margin(measured):
    """A car 35 mm above its nominal is beyond +-10 mm and 20 more, and is not reported; with a
    +-20 mm specification it is a height like any other (and NOK)."""
    import dataclasses

    results, prepared = measured
    line, image, _ = results[0]
    model = MODELS[line["model"]]
    low = dataclasses.replace(model, nominal_mm={p: line["arch_height_mm"] - 35.0 for p in model.nominal_mm})
    r = measure_frame(image, prepared[line["camera"]], low, line["camera"])
    assert r.reason == "lip_implausible" and "plausible: +-30 mm" in r.detail
    wide = dataclasses.replace(low, process_tolerance_mm=20.0)
    r = measure_frame(image, prepared[line["camera"]], wide, line["camera"])
    assert r.ok and r.arch_height_mm == pytest.approx(line["arch_height_mm"], abs=0.2)


@pytest.mark.parametrize("seed,code", [(1, "A"), (2, "D")])
def test_rim_edge_blur_follows_the_optics(seed, code):
    """The rim's blur is what the lip's step models start from: for a sharp edge, a width counted
    in whole samples was 30 % short, and a clipped or banded lip then landed up to 0.9 mm off."""
    camera = default_station().cameras["FL"]
    prepared = prepare_camera(camera)
    car = sample_car(MODELS[code], "FL", camera, "field", np.random.default_rng(seed))
    radius = MODELS[code].rim_diameter_mm / 2
    for blur_px in (0.5, 1.5):
        image, _ = render_frame(camera, MODELS[code], dataclasses.replace(car, blur_sigma_px=blur_px),
                                np.random.default_rng(1))
        grey = to_grey(image)
        rim = fit_rim(grey, camera, ClassicalHubLocaliser().locate(grey, camera, prepared.view, radius), radius)
        # the optics' Gaussian widened by the pixel's own width (a box, variance 1/12 px^2)
        assert rim.edge_width_px == pytest.approx(np.hypot(blur_px, np.sqrt(1 / 12)), abs=0.12)


@pytest.mark.slow
@pytest.mark.parametrize("seed, code", [(3, "C"), (11, "E")])
def test_level_blur_is_the_optics_even_on_a_moving_car(seed, code):
    """A clipped lip is placed from the blur across level edges: the car's motion smears along
    them, so it must leave that blur alone, while it widens the rim's mean profile."""
    camera = default_station().cameras["FL"]
    prepared = prepare_camera(camera)
    car = sample_car(MODELS[code], "FL", camera, "field", np.random.default_rng(seed))
    radius = MODELS[code].rim_diameter_mm / 2
    for blur_px in (0.6, 1.2):
        mean_blur, level_blur = [], []
        for speed in (0.0, 1.0):
            frame_car = dataclasses.replace(car, blur_sigma_px=blur_px, speed_m_s=speed, dust_mg_m3=0.0, lux=1000.0)
            image, _ = render_frame(camera, MODELS[code], frame_car, np.random.default_rng(2))
            grey = to_grey(image)
            rim = fit_rim(grey, camera, ClassicalHubLocaliser().locate(grey, camera, prepared.view, radius), radius)
            mean_blur.append(rim.edge_width_px)
            level_blur.append(level_edge_blur(grey, camera, rim))
        assert level_blur[1] == pytest.approx(level_blur[0], abs=0.07)
        assert mean_blur[1] > mean_blur[0] + 0.15  # the mean profile sees the smear
        # the optics' Gaussian widened by the pixel's own width (a box, variance 1/12 px^2)
        assert level_blur[0] == pytest.approx(np.hypot(blur_px, np.sqrt(1 / 12)), abs=0.12)


@pytest.mark.parametrize("seed, code, position", [(4, "D", "FL"), (8, "B", "RR"), (21, "G", "RL")])
def test_an_overexposed_white_lip_is_placed_from_its_foot(seed, code, position):
    """A white panel at 2800 lux clips: only the foot of the lip's rise is seen. Fitted on
    samples interpolated between pixels, that foot put these lips 0.32-0.51 mm into the wheel
    well; fitted on the pixels, with the step's height shared along the lip, 0.18-0.22 mm."""
    camera = default_station().cameras[position]
    prepared = prepare_camera(camera)
    car = sample_car(MODELS[code], position, camera, "field", np.random.default_rng(seed))
    white = dataclasses.replace(car, paint_name="white", paint_rgb=PAINTS["white"][0], paint_metallic=0.0,
                                lux=2800.0, dust_mg_m3=0.0, speed_m_s=0.0)
    image, _ = render_frame(camera, MODELS[code], white, np.random.default_rng(3))
    result = measure_frame(image, prepared, MODELS[code], position)
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - white.arch_height_mm) <= 0.25


def test_a_black_steel_wheel_ends_at_its_lit_ridge():
    """A black steel rim's flange is dark but for a lit ridge at its edge: the strongest circular
    edge is the ridge's inner side, 5 mm inside the rim, and a wheel plane fitted to it lies 25 mm
    off (the frame was rejected as hub_unexpected_position). The rim ends at the ridge's outer,
    falling side, where the tyre begins."""
    camera = default_station().cameras["RR"]
    car = sample_car(MODELS["D"], "RR", camera, "field", np.random.default_rng(0))
    assert (car.rim_style, car.rim_finish) == ("steel_hubcap", "black")
    car = dataclasses.replace(car, lux=2500.0, dust_mg_m3=0.0, speed_m_s=0.0)
    image, truth = render_frame(camera, MODELS["D"], car, np.random.default_rng(5))
    result = measure_frame(image, prepare_camera(camera), MODELS["D"], "RR")
    assert result.ok, result.reason
    assert result.rim_radius_px == pytest.approx(truth["rim_radius_px"], abs=0.05)
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.25


def _set_frame(seed, scenario, position, code, index):
    """Frame `index` of a rendered set's (position, recipe) as render_set makes it: (image, car)."""
    camera = default_station().cameras[position]
    car_seed, noise_seed = frame_seeds(seed, scenario, position, code, index)
    car = sample_car(MODELS[code], position, camera, scenario, np.random.default_rng(car_seed))
    image, _ = render_frame(camera, MODELS[code], car, np.random.default_rng(noise_seed))
    return image, car


def _measured_set_frame(seed, scenario, position, code, index, model=None):
    image, car = _set_frame(seed, scenario, position, code, index)
    result = measure_frame(image, prepare_camera(default_station().cameras[position]), model or MODELS[code], position)
    return result, car


def test_a_faint_lip_under_a_bright_band_is_not_taken_for_the_band():
    """A black car at 150 lux (extreme set, seed 9): a faint lip (33 grey levels) with its band's
    much brighter top 3 mm above. The steepest point near the lip's step lay on the band top's
    flank, and the curve followed the band's top: +3.06 mm. The lip's own derivative peak is kept
    now; where the band's flank swallows it on most lines, the rise's two-step model is followed."""
    result, car = _measured_set_frame(9, "extreme", "FR", "A", 1)
    assert car.paint_name == "black" and car.lux < 200
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.1


def test_a_black_cars_lit_lip_band_is_contrast_enough():
    """A black car in the lab set (seed 8, 655 lux): the lip is a narrow lit band on a panel as
    dark as the well. Its step was read 2-5 mm above the edge, on the dark panel, and the frame
    rejected as too faint (6.0 grey levels); read where the lip was chosen, it is measured."""
    result, car = _measured_set_frame(8, "lab", "FL", "A", 0)
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.1
    assert result.quality["lip_contrast"] >= 6.0


def test_a_black_rim_lost_in_the_tyre_is_named_as_such():
    """A black five-spoke rim under dust at 2800 lux (extreme set, seed 5): rim and tyre are equally
    bright, and only a dark circle inside the rim is seen, whose depth puts the wheel plane 26 mm
    out. The frame is rejected for what it is, not as a car out of place."""
    result, car = _measured_set_frame(5, "extreme", "RR", "E", 1)
    assert car.rim_finish == "black" and abs(car.hub_y) < 5.0
    assert result.reason == "rim_edge_ambiguous"


@pytest.mark.parametrize("seed, position, code, index", [(11, "RR", "B", 1), (23, "FL", "D", 1)])
def test_a_rim_clipped_all_round_has_its_blur_fitted_on_the_feet(seed, position, code, index):
    """Silver rims at 2550 and 3000 lux (extreme sets): every bin of the level edges clips, so no
    unclipped step gives the blur the clipped fits need. The mean profile's blur, which clipping
    narrows, was 0.19-0.23 px short and the heights 0.66-0.79 mm low. Fitted on the rises'
    feet, each bin with its own height and edge, the blur is within 0.05 px."""
    image, car = _set_frame(seed, "extreme", position, code, index)
    camera = default_station().cameras[position]
    radius = MODELS[code].rim_diameter_mm / 2
    grey = to_grey(image)
    rim = fit_rim(grey, camera, ClassicalHubLocaliser().locate(grey, camera, prepare_camera(camera).view, radius),
                  radius)
    assert car.lux > 2500
    assert rim.level_blur_px == pytest.approx(np.hypot(car.blur_sigma_px, np.sqrt(1 / 12)), abs=0.05)
    assert rim.level_blur_px > rim.edge_width_px + 0.1  # the mean profile's blur, narrowed
    result = measure_frame(image, prepare_camera(camera), MODELS[code], position)
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.25


def test_a_rim_edge_whose_points_scatter_is_rejected_not_measured():
    """A black steel wheel with a hubcap under dust at 2500 lux (extreme set, seed 9): the rim is
    barely seen against the tyre (4 grey levels), its edge points scatter by 1.27 mm about the
    circle and the radius came out 0.8 px long, the height 1.16 mm low, yet the frame was
    accepted: the radius's own uncertainty (0.03 mm) does not see a bias."""
    result, car = _measured_set_frame(9, "extreme", "RL", "D", 0)
    assert (car.rim_style, car.rim_finish) == ("steel_hubcap", "black")
    assert result.reason == "rim_edge_incomplete"
    assert "not a clean circle" in result.detail


def test_a_hazy_black_cars_lip_is_seen_above_the_veil():
    """A black car under 9.9 mg/m3 of dust (extreme set, seed 8): the veil lifts the well and the
    lip alike, and the lip's 13-level step had a ratio of 1.18, below the 1.2 a lip needs, so
    the frame was rejected (lip_not_found). Above the frame's black it is 1.9."""
    result, car = _measured_set_frame(8, "extreme", "RR", "A", 0)
    assert car.paint_name == "black" and car.dust_mg_m3 > 9.0
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.1


@pytest.mark.parametrize("position, code, index", [("FR", "F", 1), ("RL", "B", 0)])
def test_a_faint_but_sharp_lip_counts(position, code, index):
    """A black car at 530 lux and a red one at 52 lux, both under 8-9 mg/m3 of dust (extreme set,
    seed 9): the lip's step is 5 grey levels, below the 6 a lip needs in general, but as sharp as
    the optics and 1.6-2 times the well above the frame's black. Both were rejected as
    lip_not_found."""
    result, car = _measured_set_frame(9, "extreme", position, code, index)
    assert car.dust_mg_m3 > 7.0
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.1


def test_a_step_in_the_well_that_is_not_followed_gives_way_to_the_lip():
    """A black car at 2700 lux (extreme set, seed 9): two steps of the wheel well's texture 10-13 mm
    below the lip pass for a lip on the central lines, but are not followed along it; the frame
    was rejected as lip_ambiguous. The next clear step up, the lip, is tried and measured."""
    result, car = _measured_set_frame(9, "extreme", "FL", "G", 0)
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.2


def test_a_lip_under_a_cladding_darker_than_the_well_is_found():
    """An SUV with 45 mm of black cladding above the arch under 9.7 mg/m3 of dust (extreme set,
    seed 14): the veil makes the cladding darker than the well. The well's darkest part was looked
    for below the strongest step, the cladding's top to the paint; it lay in the cladding, the lip
    below was never a candidate, and the cladding's top was measured: +45 mm, accepted."""
    result, car = _measured_set_frame(14, "extreme", "FL", "D", 1)
    assert car.cladding_mm >= 40.0 and car.dust_mg_m3 > 9.0
    assert result.ok, result.reason
    assert abs(result.arch_height_raw_mm - car.arch_height_mm) <= 0.1


def test_a_claddings_top_far_above_the_nominal_gives_way_to_the_arch_below_it():
    """An SUV with 35 mm of black cladding under 5.8 mg/m3 of dust (extreme set, seed 16): the arch
    edge below the cladding is a 3-level rise, too faint to be the lip, and the cladding's top was
    measured instead: +35 mm, accepted. The recipe's structure puts the arch 35 mm below the edge
    found: too faint for one line, it is found on the mean of the top's lines shifted down (-0.39
    mm). Without the structure, the distance from the nominal with a sharp rise near it doubts
    the frame."""
    result, car = _measured_set_frame(16, "extreme", "RL", "E", 0)
    assert car.cladding_mm >= 30.0 and car.dust_mg_m3 > 5.0
    assert result.ok and abs(result.arch_height_raw_mm - car.arch_height_mm) < 0.5
    unknown = dataclasses.replace(MODELS["E"], arch_structure=None)
    result, _ = _measured_set_frame(16, "extreme", "RL", "E", 0, model=unknown)
    assert result.reason == "lip_ambiguous"
    assert "from the recipe's nominal" in result.detail


def test_the_foot_of_a_sharp_lip_is_not_taken_for_a_band_hiding_it():
    """Field set, seed 1, FL C: a silver car's bright lip band over a black well. A 10-level
    "step" at the foot of its 200-level rise (the edge's own tail) passed for a darker band hiding
    the arch edge, and the lip was placed 1.6 mm below it: -1.55 mm reported with U 0.085 mm."""
    result, car = _measured_set_frame(1, "field", "FL", "C", 4)
    assert car.paint_name == "silver" and car.lip_band_gain > 1.0
    assert result.ok and abs(result.arch_height_mm - car.arch_height_mm) <= min(0.1, result.uncertainty_mm)


@pytest.mark.parametrize("off_mm", [25.0, -25.0])
def test_a_car_standing_off_its_place_is_refused_not_measured(measured, off_mm):
    """The camera's pose 25 mm off along Y (as if the car stood that far from its place): the rim is
    fitted cleanly, but its wheel plane lies beyond HUB_LATERAL_LIMIT_MM (15) from nominal."""
    results, prepared = measured
    line, image, _ = results[0]
    cam = prepared[line["camera"]].camera
    shifted = dataclasses.replace(cam, t=cam.t + cam.R @ np.array([0.0, off_mm, 0.0]))
    r = measure_frame(image, prepare_camera(shifted), MODELS[line["model"]], line["camera"])
    assert (r.status, r.reason) == ("rejected", "hub_unexpected_position") and r.arch_height_mm is None
    plane_y = float(r.detail.split("wheel plane at Y ")[1].split(" mm")[0])
    assert plane_y == pytest.approx(-off_mm, abs=3.0)


def test_a_lip_above_the_top_of_the_image_is_out_of_view(measured):
    """A recipe whose nominal height lies 600 mm above the car's: the search line leaves the image
    before it reaches the nominal, which is said, not searched for below it."""
    results, prepared = measured
    line, image, _ = results[0]
    model = MODELS[line["model"]]
    high = dataclasses.replace(model, nominal_mm={pos: h + 600.0 for pos, h in model.nominal_mm.items()})
    r = measure_frame(image, prepared[line["camera"]], high, line["camera"])
    assert (r.status, r.reason) == ("rejected", "lip_out_of_view") and "the image ends" in r.detail
