"""`--method paper` (Ding et al., Sensors 2026) on twin frames with exact ground truth.

Two hub detectors are used: the product's default (the classical localiser standing in for the
paper's YOLOv5s), and a perfect detector box built from the ground truth, i.e. what a trained
YOLOv5s gives at best. The second isolates the paper's own stages (MSER disc, Canny lip, the
H1 + H2 geometry) from the stand-in's localisation error.
"""

from dataclasses import replace

import cv2
import numpy as np
import pytest

from sim.catalog import MODELS
from wheelarch.files import load_station, read_image
from workers.vision.calibration import fit_linear_correction
from workers.vision.hub import HubEstimate
from workers.vision.methods import measure_with, prepare
from workers.vision.paper import (
    LAPLACIAN_MIN_VARIANCE,
    laplacian_variance,
    measure_frame_paper,
    measure_preprocessed,
    measure_wheel_paper,
    prepare_paper,
    preprocess_frame,
)
from workers.vision.result import REASONS

FIT_CAMERAS = ("FR", "RL")  # the linear correction is fitted on these, checked on FL and RR


class TruthBoxDetector:
    """A perfect hub detector: the true hub centre, seen on the reference plane Y = 0."""

    name = "truth_box"

    def __init__(self, line, camera):
        self.centre = camera.intersect_plane_y(np.array(line["hub_center_px"], float), 0.0)

    def locate(self, grey, camera, view, rim_radius_mm):
        return HubEstimate(float(self.centre[0]), float(self.centre[2]), rim_radius_mm, 1.0, self.name)


@pytest.fixture(scope="module")
def paper_measured(field_set):
    truth, lines = field_set
    station = load_station(truth.parent / "station.json")
    prepared = {pos: prepare_paper(cam) for pos, cam in station.cameras.items()}
    results = []
    for line in lines:
        image = read_image(truth.parent / line["image"])
        pos, model = line["camera"], MODELS[line["model"]]
        detector = TruthBoxDetector(line, station.cameras[pos])
        frame = preprocess_frame(image, prepared[pos])  # stages 1-2 once, for both detectors
        results.append({
            "line": line,
            "image": image,
            "sharpness": laplacian_variance(frame.pre),
            "default": measure_preprocessed(frame, prepared[pos], model, pos),
            "truth_box": measure_preprocessed(frame, prepared[pos], model, pos, localiser=detector),
            "detector": detector,
        })
    return results, prepared, station


def _assert_honest(result):
    """Every frame gives a height or a known reason, never both."""
    assert result.method == "paper"
    if result.ok:
        assert np.isfinite(result.arch_height_mm) and result.reason is None
    else:
        assert result.reason in REASONS
        assert result.arch_height_mm is None and result.arch_height_raw_mm is None


def test_paper_stages_measure_the_field_frames(paper_measured):
    results, _, _ = paper_measured
    for r in results:
        _assert_honest(r["truth_box"])
    rejected = [(r["line"]["image"], r["truth_box"].reason) for r in results if not r["truth_box"].ok]
    # 11 of 12 on this set: the MSER disc of one dark mesh rim is too small and is rejected
    assert len(rejected) <= 2, rejected


def test_default_localiser_measures_or_rejects_with_a_reason(paper_measured):
    results, _, _ = paper_measured
    for r in results:
        _assert_honest(r["default"])
        assert r["default"].localiser in (None, "classical")
    measured = sum(r["default"].ok for r in results)
    # the box is the localiser's circle + 10 %: a coarse centre (tens of px) cuts the rim off
    assert measured >= len(results) // 2, [(r["line"]["image"], r["default"].reason) for r in results]


def test_evidence_agrees_with_the_truth(paper_measured):
    results, _, _ = paper_measured
    for r in results:
        m, line = r["truth_box"], r["line"]
        if not m.ok:
            continue
        # M is a Canny edge pixel on the column through C: its row within a couple of px of the true
        # point's, its column off by C's horizontal error
        du, dv = np.subtract(m.arch_point_px, line["arch_point_px"])
        assert abs(dv) < 3.0 and abs(du) < 10.0
        # C is the centre of the imaged rim ellipse, ~10 px from the image of the 3-D hub centre
        assert np.hypot(*np.subtract(m.hub_center_px, line["hub_center_px"])) < 16.0
        # minEnclosingCircle gives the ellipse's semi-major axis, a little over the mean radius
        assert 0.99 < m.rim_radius_px / line["rim_radius_px"] < 1.05
        assert set(m.timings_ms) >= {"undistort", "preprocess", "hub", "mser", "lip", "total"}


def test_linear_correction_fitted_on_some_frames_holds_on_others(paper_measured):
    results, _, _ = paper_measured
    ok = [r for r in results if r["truth_box"].ok]
    fit = [r for r in ok if r["line"]["camera"] in FIT_CAMERAS]
    check = [r for r in ok if r["line"]["camera"] not in FIT_CAMERAS]
    assert len(fit) >= 5 and len(check) >= 4
    k1, b = fit_linear_correction([r["truth_box"].arch_height_raw_mm for r in fit],
                                  [r["line"]["arch_height_mm"] for r in fit])
    errors = np.array([k1 * r["truth_box"].arch_height_raw_mm + b - r["line"]["arch_height_mm"]
                       for r in check])
    print(f"paper method, correction k1 {k1:.4f} b {b:.1f}: MAE {np.abs(errors).mean():.2f} mm, "
          f"max {np.abs(errors).max():.2f} mm on {len(errors)} frames")
    # the paper's level-axis model leaves a few mm that one linear correction cannot take out
    assert np.abs(errors).mean() < 4.0
    assert np.abs(errors).max() < 6.0


def test_station_correction_is_applied(paper_measured):
    results, _, station = paper_measured
    r = next(r for r in results if r["truth_box"].ok)
    line = r["line"]
    cam = station.cameras[line["camera"]]
    shifted = replace(cam, correction_k1=1.002, correction_b=-3.0)
    m = measure_frame_paper(r["image"], prepare_paper(shifted), MODELS[line["model"]], line["camera"],
                            localiser=r["detector"])
    assert m.arch_height_raw_mm == pytest.approx(r["truth_box"].arch_height_raw_mm, abs=1e-9)
    assert m.arch_height_mm == pytest.approx(1.002 * m.arch_height_raw_mm - 3.0, abs=1e-9)
    # a correction of the paper method's own replaces the station's
    own = measure_frame_paper(r["image"], prepare_paper(shifted, correction=(0.99, 150.0)),
                              MODELS[line["model"]], line["camera"], localiser=r["detector"])
    assert own.arch_height_mm == pytest.approx(0.99 * m.arch_height_raw_mm + 150.0, abs=1e-9)


def test_fit_linear_correction_recovers_k1_and_b():
    rng = np.random.default_rng(5)
    raw = rng.uniform(550.0, 750.0, 40)
    true = 1.0213 * raw + 142.7 + rng.normal(0.0, 0.05, raw.size)
    k1, b = fit_linear_correction(raw, true)
    assert k1 == pytest.approx(1.0213, abs=2e-4)
    assert b == pytest.approx(142.7, abs=0.15)
    assert fit_linear_correction([600.0, 700.0], [760.0, 860.0]) == pytest.approx((1.0, 160.0))
    with pytest.raises(ValueError):
        fit_linear_correction([600.0], [760.0])
    with pytest.raises(ValueError):
        fit_linear_correction([600.0, 600.0], [760.0, 761.0])


def _first(paper_measured):
    results, prepared, _ = paper_measured
    line = results[0]["line"]
    return prepared[line["camera"]], MODELS[line["model"]], line["camera"]


def test_black_frame_is_rejected(paper_measured):
    prep, model, pos = _first(paper_measured)
    r = measure_frame_paper(np.zeros((1536, 2048), np.uint8), prep, model, pos)
    assert (r.status, r.reason, r.method) == ("rejected", "too_dark", "paper")
    assert r.arch_height_mm is None and r.detail


def test_frame_without_a_wheel_is_rejected(paper_measured):
    prep, model, pos = _first(paper_measured)
    rng = np.random.default_rng(3)
    frame = cv2.GaussianBlur(np.clip(rng.normal(120, 6, (1536, 2048)), 0, 255).astype(np.uint8), (0, 0), 1.0)
    r = measure_frame_paper(frame, prep, model, pos)
    assert not r.ok and r.reason in REASONS and r.arch_height_mm is None


def test_wrong_frame_size_and_type(paper_measured):
    prep, model, pos = _first(paper_measured)
    small = measure_frame_paper(np.zeros((480, 640), np.uint8), prep, model, pos)
    deep = measure_frame_paper(np.zeros((1536, 2048), np.uint16), prep, model, pos)
    assert (small.reason, deep.reason) == ("image_size_mismatch", "unreadable_image")


def test_methods_dispatch_to_the_paper_method(paper_measured):
    _, _, station = paper_measured
    prep = prepare(station.cameras["FL"], "paper")
    r = measure_with("paper", np.zeros((1536, 2048, 3), np.uint8), prep, MODELS["A"], "FL")
    assert (r.method, r.reason) == ("paper", "too_dark")


def test_laplacian_selection_keeps_sharp_and_drops_blurred_frames(paper_measured):
    results, prepared, _ = paper_measured
    # the score is noise-dominated on the twin (JPEG frames score lower): take the sharpest frame
    scored = [(r["sharpness"], i) for i, r in enumerate(results) if r["truth_box"].ok]
    sharpness, index = max(scored)
    sharp = results[index]
    line, image = sharp["line"], sharp["image"]
    prep = prepared[line["camera"]]
    blurred = cv2.GaussianBlur(image, (0, 0), 2.5)  # defocus
    assert sharpness > LAPLACIAN_MIN_VARIANCE
    assert laplacian_variance(preprocess_frame(blurred, prep).pre) <= LAPLACIAN_MIN_VARIANCE
    # three frames of one wheel, the middle one out of focus
    model, pos = MODELS[line["model"]], line["camera"]
    detector = sharp["detector"]
    combined, per_frame = measure_wheel_paper([image, blurred, image], prep, model, pos, localiser=detector)
    assert [m.ok for m in per_frame] == [True, False, True]
    assert per_frame[1].reason == "blurred" and per_frame[1].arch_height_mm is None
    assert combined.ok and combined.quality["frames_used"] == 2.0 and combined.quality["frames_total"] == 3.0
    assert combined.arch_height_mm == pytest.approx(sharp["truth_box"].arch_height_mm, abs=1e-9)
    # all blurred: the wheel has no usable frame, and no height
    none, per_frame = measure_wheel_paper([blurred, blurred], prep, model, pos, localiser=detector)
    assert none.reason == "no_usable_frame" and none.arch_height_mm is None
    assert all(m.reason == "blurred" for m in per_frame)


def test_mser_disc_keeps_no_region_smaller_than_its_share_of_the_box():
    """MSER's min_area is 0.2 % of the box (MSER_MIN_AREA_FRACTION): four 15 x 15 px specks beside a
    synthetic hub disc add no region, and the disc is found where it is drawn. (When the call lost
    its arguments, OpenCV's default min_area of 60 px let the specks in: 34 regions, not 10.)"""
    from workers.vision.paper import mser_hub_disc

    def scene(specks: bool) -> np.ndarray:
        image = np.full((700, 700), 50, np.uint8)
        cv2.circle(image, (350, 350), 150, 200, -1)
        if specks:
            for x, y in ((120, 120), (560, 130), (130, 560), (570, 570)):
                image[y:y + 15, x:x + 15] = 200
        return cv2.GaussianBlur(image, (5, 5), 1.0)

    box = (50, 50, 650, 650)
    plain, speckled = mser_hub_disc(scene(False), box, 150.0), mser_hub_disc(scene(True), box, 150.0)
    assert speckled.regions == plain.regions
    assert speckled.centre == pytest.approx((350.0, 350.0), abs=0.5)
    assert speckled.radius_px == pytest.approx(150.0, abs=2.0)


def test_mser_disc_without_a_region_inside_the_box_is_rejected_with_its_reason():
    """A flat box has no MSER region; one whose only region is cut by the box edge (the tyre, the
    well) has none inside it: both are mser_no_region, with what was found."""
    from workers.vision.paper import mser_hub_disc
    from workers.vision.result import Rejected

    flat = np.full((400, 400), 90, np.uint8)
    with pytest.raises(Rejected) as none:
        mser_hub_disc(flat, (50, 50, 350, 350), 100.0)
    edge = flat.copy()
    cv2.circle(edge, (60, 200), 80, 220, -1)  # cut by the box's left edge
    with pytest.raises(Rejected) as cut:
        mser_hub_disc(cv2.GaussianBlur(edge, (5, 5), 1.0), (50, 50, 350, 350), 100.0)
    assert none.value.reason == cut.value.reason == "mser_no_region"
    assert "none inside the hub box" in cut.value.detail
