"""Station calibration against twin-rendered boards (exact truth) and real photographs."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from sim.board import fixture_pose, intrinsic_poses, pose_in_world, render_board
from sim.catalog import default_station
from tests.conftest import SHARED
from workers.vision.calibration import (
    BOARD_PRESETS,
    BoardSpec,
    CalibrationError,
    calibrate_extrinsics,
    calibrate_intrinsics,
    fit_correction,
)
from workers.vision.geometry import rotation_angles_deg

BOARD = BOARD_PRESETS["station-12x9"]
CHESSBOARD_DIR = SHARED / "data" / "calibration" / "opencv_chessboard"
CHESSBOARD_REFERENCE_RMS = 0.40869477  # SOURCE.md there: all 13 views, plain calibrateCamera
CIRCLES_DIR = SHARED / "data" / "calibration" / "circles"
CIRCLES_REFERENCE_RMS = 0.1823  # SOURCE.md there: 10 views, plain calibrateCamera on findCirclesGrid centres


@pytest.fixture(scope="session")
def twin_camera():
    return default_station().cameras["FL"]


@pytest.fixture(scope="session")
def twin_views(twin_camera):
    views = []
    for k, (R_cb, t_cb) in enumerate(intrinsic_poses(twin_camera, BOARD, 1000.0, seed=0)):
        R_wb, t_wb = pose_in_world(twin_camera, R_cb, t_cb)
        views.append((f"view{k:02d}", render_board(twin_camera, BOARD, R_wb, t_wb, np.random.default_rng(k))))
    return views


@pytest.fixture(scope="session")
def twin_intrinsics(twin_views):
    return calibrate_intrinsics(twin_views, BOARD, refine="corrected")


@pytest.mark.slow
def test_twin_intrinsics_recover_the_camera(twin_intrinsics, twin_camera):
    res, K = twin_intrinsics, twin_camera.K
    assert res.accepted and res.rms_px <= 0.2
    assert abs(res.K[0, 0] / K[0, 0] - 1) <= 1e-3 and abs(res.K[1, 1] / K[1, 1] - 1) <= 1e-3
    assert abs(res.K[0, 2] - K[0, 2]) <= 1.0 and abs(res.K[1, 2] - K[1, 2]) <= 1.0
    assert len(res.views) >= 8
    assert all(reason for _, reason in res.rejected)


@pytest.mark.slow
def test_bias_correction_beats_the_plain_centroid(twin_views, twin_intrinsics, twin_camera):
    plain = calibrate_intrinsics(twin_views, BOARD, refine="centroid")
    fx = twin_camera.K[0, 0]
    assert abs(twin_intrinsics.K[0, 0] - fx) < abs(plain.K[0, 0] - fx)


@pytest.mark.slow
def test_unusable_views_are_rejected_with_a_reason(twin_views):
    blank = np.full_like(twin_views[0][1], 128)
    small = cv2.resize(twin_views[0][1], (1024, 768))
    res = calibrate_intrinsics(twin_views[:4] + [("blank", blank), ("small", small)], BOARD)
    reasons = dict(res.rejected)
    assert reasons["blank"].startswith("board_not_found")
    assert reasons["small"].startswith("image_size_mismatch")


@pytest.mark.slow
def test_too_few_views_is_an_error(twin_views):
    with pytest.raises(CalibrationError, match="usable views"):
        calibrate_intrinsics(twin_views[:2], BOARD)


@pytest.mark.slow
def test_extrinsics_from_a_fixture_board(twin_camera, twin_intrinsics):
    R_wb, t_wb = fixture_pose(twin_camera, BOARD)  # upright in the wheel plane, centred 520 mm up
    image = render_board(twin_camera, BOARD, R_wb, t_wb, np.random.default_rng(99))
    res = calibrate_extrinsics(image, BOARD, twin_intrinsics.K, twin_intrinsics.dist, R_wb, t_wb)
    assert abs(res.camera_height_mm - twin_camera.centre_world[2]) <= 0.5
    truth = rotation_angles_deg(twin_camera.R)
    for name in ("pitch", "roll", "yaw"):
        assert abs(res.angles_deg[name] - truth[name]) <= 0.05, name
    assert abs(res.wheel_plane_distance_mm - abs(twin_camera.centre_world[1])) <= 2.0
    assert res.rms_px <= 0.2


def shared_photos(folder: Path, pattern: str) -> list[Path]:
    """The shared photographs, which every checkout has beside it: missing, the test fails, never skips."""
    photos = sorted(folder.glob(pattern))
    assert photos, f"{folder}: no {pattern} (the repository must sit beside ../shared, as on CI)"
    return photos


def test_real_chessboard_photographs():
    views = [(p.name, cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)) for p in shared_photos(CHESSBOARD_DIR, "left*.jpg")]
    res = calibrate_intrinsics(views, BoardSpec("chessboard", 6, 9, 1.0))
    assert res.accepted
    assert res.rms_px <= CHESSBOARD_REFERENCE_RMS
    assert [name for name, _ in res.rejected] == ["left02.jpg"]  # SOURCE.md: per-view rms 1.22 px
    assert dict(res.rejected)["left02.jpg"].startswith("view_rms_outlier")
    assert abs(res.K[0, 0] - 536.07) < 5.0  # within a few SDs of the reference (sd 0.93 px)



def test_real_circle_grid_photographs():
    # 10 x 10 "modified" grid whose origin dot is about one spacing across: it must be measured,
    # not cost the view (it did in 8 of 10 views with a window sized for the small dots)
    views = [(p.name, cv2.imread(str(p))) for p in shared_photos(CIRCLES_DIR, "*.png")]
    res = calibrate_intrinsics(views, BoardSpec("circles", 10, 10, 25.4))
    assert res.accepted and res.rms_px <= CIRCLES_REFERENCE_RMS
    assert len(res.views) >= 9
    assert all(reason for _, reason in res.rejected)
    assert abs(res.K[0, 0] - 539.377) < 10.0 and abs(res.K[1, 1] - 540.691) < 10.0

def test_correction_fit_rejects_outliers():
    rng = np.random.default_rng(3)
    raw = np.linspace(700.0, 900.0, 120)
    true = 1.002 * raw - 1.5 + rng.normal(0, 0.02, raw.size)
    raw_measured = raw.copy()
    raw_measured[[10, 50]] += [3.0, -4.0]
    res = fit_correction(raw_measured, true)
    assert sorted(res.outliers) == [10, 50]
    assert res.k1 == pytest.approx(1.002, abs=2e-4) and res.b == pytest.approx(-1.5, abs=0.2)
    assert res.after_sd_mm < 0.03 < res.before_sd_mm
    with pytest.raises(CalibrationError, match="at least 100"):
        fit_correction(raw[:50], true[:50])


def test_cli_intrinsics(tmp_path):
    from typer.testing import CliRunner

    from wheelarch.cli import app

    out = tmp_path / "intrinsics.json"
    images = [str(p) for p in shared_photos(CHESSBOARD_DIR, "left*.jpg")]
    result = CliRunner().invoke(app, ["calibrate", "intrinsics", "--board", "chessboard", "--rows", "6", "--cols", "9",
                                      "--pitch-mm", "1", *images, "--json", str(out)])
    assert result.exit_code == 0, result.output
    doc = __import__("json").loads(out.read_text())
    assert doc["accepted"] and doc["rms_px"] <= CHESSBOARD_REFERENCE_RMS and len(doc["dist"]) == 5
    bad = CliRunner().invoke(app, ["calibrate", "intrinsics", "--board", "chessboard", str(tmp_path / "none.png")])
    assert bad.exit_code == 2
