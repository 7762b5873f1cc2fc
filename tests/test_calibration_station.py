"""Commissioning a twin station end to end through `wheelarch calibrate`: intrinsics and fixture
extrinsics per camera from its own board images, the scale correction from a rendered height
series, station.json written by merging, and the field frames measured with the result."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from sim.board import BOARD_POSE_FILE, FIXTURE_IMAGE, cached_board_views
from sim.catalog import MODELS, default_station
from sim.scene import arch_edge_z
from sim.series import HEIGHTS_FILE, read_heights, render_series, series_car, shift_body
from wheelarch.cli import app
from wheelarch.files import load_station, read_image
from workers.vision.calibration import BOARD_PRESETS, CalibrationError, merge_into_station, parse_board_pose
from workers.vision.config import POSITIONS, camera_to_dict
from workers.vision.pipeline import measure_frame, prepare_camera

PRESET = "station-12x9"
SERIES_STEPS = 12  # the test's series; the CLI's default is 120


def invoke(*args: str):
    return CliRunner().invoke(app, [str(a) for a in args])


@pytest.fixture(scope="session")
def self_calibrated_station(tmp_path_factory) -> Path:
    """station.json written only by `calibrate intrinsics` + `calibrate extrinsics --write`."""
    folder = tmp_path_factory.mktemp("commissioning")
    station_path = folder / "station.json"
    for position in POSITIONS:
        boards = cached_board_views(default_station(), position, BOARD_PRESETS[PRESET])
        intrinsics = folder / f"intrinsics_{position}.json"
        views = sorted((boards / "views").glob("*.png"))
        res = invoke("calibrate", "intrinsics", "--preset", PRESET, *views, "--json", intrinsics)
        assert res.exit_code == 0, res.output
        res = invoke("calibrate", "extrinsics", boards / FIXTURE_IMAGE, "--preset", PRESET,
                     "--pose", boards / BOARD_POSE_FILE, "--intrinsics", intrinsics, "--camera", position,
                     "--write", station_path, "--station-id", "TWIN-1", "--json", folder / f"extrinsics_{position}.json")
        assert res.exit_code == 0, res.output
    return station_path


@pytest.mark.slow
def test_self_calibrated_station_is_close_to_the_truth(self_calibrated_station):
    truth, calibrated = default_station(), load_station(self_calibrated_station)
    assert set(calibrated.cameras) == set(POSITIONS)
    for position in POSITIONS:
        t, c = truth.cameras[position], calibrated.cameras[position]
        assert abs(c.K[0, 0] / t.K[0, 0] - 1) <= 1e-3, position
        assert np.abs(c.centre_world - t.centre_world).max() <= 0.5, position


@pytest.mark.slow
def test_self_calibrated_station_keeps_the_field_accuracy(self_calibrated_station, field_set):
    truth_path, lines = field_set
    station = load_station(self_calibrated_station)
    prepared = {pos: prepare_camera(cam) for pos, cam in station.cameras.items()}
    errors = []
    for line in lines:
        result = measure_frame(read_image(truth_path.parent / line["image"]), prepared[line["camera"]],
                               MODELS[line["model"]], line["camera"])
        assert result.ok, (line["image"], result.reason)
        errors.append(result.arch_height_mm - line["arch_height_mm"])
    assert len(errors) == 12
    assert float(np.mean(np.abs(errors))) <= 0.10


def test_series_body_shift_keeps_the_truth_exact():
    camera = default_station().cameras["FL"]
    shapes = set()
    for model in MODELS.values():
        car = series_car(model, "FL", camera, seed=0)
        shapes.add(car.arch_shape)
        for delta in (-20.0, 7.5, 20.0):
            moved = shift_body(car, delta)
            assert float(arch_edge_z(moved, moved.hub_x)) == pytest.approx(car.arch_height_mm + delta, abs=1e-9)
            assert moved.sill_z - car.sill_z == pytest.approx(delta)
            assert moved.crease_z - moved.arch_height_mm == pytest.approx(car.crease_z - car.arch_height_mm)
            assert moved.hub_z == car.hub_z
    assert shapes == {"round", "flat", "squared", "asymmetric"}


@pytest.fixture(scope="session")
def height_series() -> Path:
    return render_series("FL", "A", steps=SERIES_STEPS, span_mm=40.0, seed=0, workers=2)


def test_correction_recovers_a_height_offset(height_series, tmp_path):
    # a station whose FL camera is believed 2 mm lower than it is: every raw height reads 2 mm low
    rows = read_heights(height_series / HEIGHTS_FILE)
    assert len(rows) == SERIES_STEPS and rows[-1][1] - rows[0][1] == pytest.approx(40.0, abs=0.01)
    doc = json.loads((height_series / "station.json").read_text())
    cam = load_station(height_series / "station.json").cameras["FL"]
    doc["cameras"]["FL"]["t"] = (cam.t + cam.R @ np.array([0.0, 0.0, 2.0])).tolist()
    station = tmp_path / "station.json"
    station.write_text(json.dumps(doc))
    out, report = tmp_path / "correction.json", tmp_path / "report"
    res = invoke("calibrate", "correction", "--series", height_series, "--station", station, "--camera", "FL",
                 "--vehicle-model", height_series / "models.json", "--min-samples", SERIES_STEPS - 2,
                 "--json", out, "--write", station, "--report", report)
    assert res.exit_code == 0, res.output
    fit = json.loads(out.read_text())
    # b alone trades off against k1 over a 40 mm span 765 mm from zero: judge the line at the series' heights
    mean_true = float(np.mean([true for _, true in rows]))
    assert fit["k1"] * mean_true + fit["b"] - mean_true == pytest.approx(2.0, abs=0.1)
    assert fit["k1"] == pytest.approx(1.0, abs=0.005)
    assert fit["before"]["max_mm"] > 1.8 and fit["after"]["max_mm"] < 0.4
    assert (report / "correction_fit.png").stat().st_size > 0
    # the merged station measures the series' frames within a tenth of a mm on average
    written = load_station(station)
    original = load_station(height_series / "station.json")
    assert camera_to_dict(written.cameras["FR"]) == camera_to_dict(original.cameras["FR"]) and written.cameras["FL"].t.tolist() == doc["cameras"]["FL"]["t"]
    prepared = prepare_camera(written.cameras["FL"])
    errors = [measure_frame(read_image(height_series / name), prepared, MODELS["A"], "FL").arch_height_mm - true
              for name, true in rows[::3]]
    assert float(np.mean(np.abs(errors))) <= 0.10


def test_correction_needs_enough_samples(height_series, tmp_path):
    res = invoke("calibrate", "correction", "--series", height_series, "--station", height_series / "station.json",
                 "--camera", "FL", "--vehicle-model", height_series / "models.json")
    assert res.exit_code == 2 and "needs at least 100" in res.output
    (tmp_path / HEIGHTS_FILE).write_text("frame,height\n")
    res = invoke("calibrate", "correction", "--series", tmp_path, "--station", height_series / "station.json",
                 "--camera", "FL", "--vehicle-model", height_series / "models.json")
    assert res.exit_code == 2 and str(tmp_path / HEIGHTS_FILE) in res.output and "header" in res.output


def test_merge_sets_one_camera_and_keeps_the_rest():
    doc = default_station().to_dict()
    doc["line"] = "assembly 2"  # fields the tool does not know survive a merge
    merged = merge_into_station(doc, "RL", {"correction": {"k1": 1.001, "b": -0.4}})
    assert merged["cameras"]["RL"]["correction"] == {"k1": 1.001, "b": -0.4}
    assert merged["line"] == "assembly 2"
    for position in ("FL", "FR", "RR"):
        assert merged["cameras"][position] == doc["cameras"][position]
    assert merged["cameras"]["RL"]["K"] == doc["cameras"]["RL"]["K"]
    assert doc["cameras"]["RL"]["correction"] == {"k1": 1.0, "b": 0.0}  # the input is not modified
    with pytest.raises(CalibrationError, match="needs image_size, K, dist"):
        merge_into_station(None, "FL", {"R": np.eye(3).tolist(), "t": [0, 0, 1]})


def test_board_pose_format():
    R, t = parse_board_pose({"format": "wheelarch.board_pose/1", "rvec": [0.0, 0.0, np.pi / 2], "t_mm": [1, 2, 3]})
    assert R @ np.array([1.0, 0.0, 0.0]) == pytest.approx([0.0, 1.0, 0.0]) and t.tolist() == [1, 2, 3]
    for bad, message in (({"R": np.eye(3).tolist()}, "t_mm"), ({"R": [[1, 0, 0], [0, 1, 0], [0, 0, 2]], "t_mm": [0, 0, 0]},
                                                               "not a rotation"),
                         ({"format": "other/1", "R": np.eye(3).tolist(), "t_mm": [0, 0, 0]}, "format")):
        with pytest.raises(CalibrationError, match=message):
            parse_board_pose(bad)


def test_extrinsics_cli_bad_input(tmp_path):
    boards = cached_board_views(default_station(), "FL", BOARD_PRESETS[PRESET])
    station = tmp_path / "station.json"
    station.write_text(json.dumps(default_station().to_dict()))
    pose = tmp_path / "pose.json"
    pose.write_text('{"R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}')
    res = invoke("calibrate", "extrinsics", boards / FIXTURE_IMAGE, "--preset", PRESET, "--pose", pose,
                 "--station", station, "--camera", "FL")
    assert res.exit_code == 2 and str(pose) in res.output and "t_mm" in res.output
    res = invoke("calibrate", "extrinsics", boards / FIXTURE_IMAGE, "--preset", PRESET,
                 "--pose", boards / BOARD_POSE_FILE, "--station", station, "--camera", "FL", "--report", tmp_path / "r")
    assert res.exit_code == 0, res.output
    assert "camera height 380.0" in res.output  # the twin's FL camera stands 380 mm up
    assert (tmp_path / "r" / "extrinsic_residuals.png").stat().st_size > 0
