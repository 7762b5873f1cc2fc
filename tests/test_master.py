"""`wheelarch calibrate master` (interfaces.md v1.1): a reference car's frames and known heights
give a per-(camera, model) offset with its uncertainty, which `measure` then applies."""

import json
from unittest.mock import ANY

import cv2
import numpy as np
import pytest
from typer.testing import CliRunner

from wheelarch.cli import app

runner = CliRunner()


@pytest.fixture(scope="module")
def master_frame(field_set):
    truth, lines = field_set
    line = next(line for line in lines if (line["camera"], line["model"]) == ("FL", "A"))
    return truth.parent, line


def _measure_json(folder, station, image, code="A", camera="FL"):
    res = runner.invoke(app, ["measure", str(image), "--station", str(station), "--camera", camera,
                              "--vehicle-model", str(folder / "models.json"), "--model-code", code, "--json"])
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


def _master(folder, *args):
    return runner.invoke(app, ["calibrate", "master", *map(str, args), "--station", str(folder / "station.json"),
                               "--vehicle-model", str(folder / "models.json")])


def test_the_offset_carries_measure_to_the_reference_and_keeps_every_other_field(master_frame, tmp_path):
    folder, line = master_frame
    image = folder / line["image"]
    before = _measure_json(folder, folder / "station.json", image)
    reference = line["arch_height_mm"] + 0.5  # the fixture says the car is half a mm higher than drawn
    out = tmp_path / "station2.json"
    res = _master(folder, image, image, "--camera", "FL", "--model-code", "A", "--reference-mm", reference,
                  "--reference-u-mm", 0.01, "--out", out, "--json")
    assert res.exit_code == 0, res.output
    report = json.loads(res.stdout)
    assert report["frames_used"] == 2 and report["b"] == pytest.approx(reference - before["arch_height_mm"], abs=1e-3)
    written, original = json.loads(out.read_text()), json.loads((folder / "station.json").read_text())
    correction = written["cameras"]["FL"].pop("model_corrections")
    assert correction["A"]["b"] == pytest.approx(report["b"], abs=1e-4)
    # its u holds the reference's 0.01 mm and the frames' repeatability, and is not more than U of a frame
    assert 0.01 < correction["A"]["u_mm"] < before["uncertainty_mm"]
    assert written == original  # nothing else moved
    after = _measure_json(folder, out, image)
    assert after["arch_height_mm"] == pytest.approx(reference, abs=1e-3)
    assert after["uncertainty_budget"]["model_correction"] == pytest.approx(correction["A"]["u_mm"], abs=1e-4)
    # another model on the same camera is not touched by A's offset
    other = folder / next(ln["image"] for ln in lines_of(folder) if (ln["camera"], ln["model"]) == ("FL", "D"))
    assert _measure_json(folder, out, other, "D") == _measure_json(folder, folder / "station.json", other, "D") | {
        "timings_ms": ANY}


def lines_of(folder):
    return [json.loads(line) for line in (folder / "truth.jsonl").read_text().splitlines()]


def test_one_reference_per_image_and_the_station_file_itself_as_out(master_frame, tmp_path):
    folder, line = master_frame
    image = folder / line["image"]
    station = tmp_path / "station.json"
    station.write_text((folder / "station.json").read_text())
    h = line["arch_height_mm"]
    res = runner.invoke(app, ["calibrate", "master", str(image), str(image), "--station", str(station), "--camera",
                              "FL", "--vehicle-model", str(folder / "models.json"), "--model-code", "A",
                              "--reference-mm", str(h - 0.2), str(h - 0.4), "--out", str(station), "--json"])
    assert res.exit_code == 0, res.output
    b = json.loads(station.read_text())["cameras"]["FL"]["model_corrections"]["A"]["b"]
    measured = _measure_json(folder, folder / "station.json", image)["arch_height_mm"]
    assert b == pytest.approx(h - 0.3 - measured, abs=1e-3)
    # calibrating again measures without the offset it already has: the same b, not twice it
    res = runner.invoke(app, ["calibrate", "master", str(image), "--station", str(station), "--camera", "FL",
                              "--vehicle-model", str(folder / "models.json"), "--model-code", "A",
                              "--reference-mm", str(h - 0.3), "--out", str(station)])
    assert res.exit_code == 0, res.output
    assert json.loads(station.read_text())["cameras"]["FL"]["model_corrections"]["A"]["b"] == pytest.approx(b, abs=1e-4)


@pytest.mark.parametrize("args, message", [
    (["--reference-mm", "900"], "--reference-mm: 900.0 mm is +135.0 mm from the recipe's nominal 765.0 mm"),
    (["--reference-mm", "nan"], "--reference-mm: nan is not a finite height"),
    (["--reference-mm", "765", "766", "767"], "expected 1 value or one per image (1), got 3"),
    (["--reference-mm", "765", "--reference-u-mm", "-1"], "--reference-u-mm: must be a finite number >= 0"),
    (["--reference-mm", "765", "--camera", "XX"], "no camera 'XX'"),
    (["--reference-mm", "abc"], "argument --reference-mm: invalid float value: 'abc'"),
])
def test_bad_arguments_exit_2_with_the_field_named_and_nothing_written(master_frame, tmp_path, args, message):
    folder, line = master_frame
    out = tmp_path / "station2.json"
    camera = [] if "--camera" in args else ["--camera", "FL"]
    res = _master(folder, folder / line["image"], *camera, "--model-code", "A", *args, "--out", out)
    assert res.exit_code == 2
    assert message in res.output
    assert not out.exists()


def test_no_measurable_image_exits_2(master_frame, tmp_path):
    folder, _line = master_frame
    black = tmp_path / "black.png"
    cv2.imwrite(str(black), np.zeros((1536, 2048), np.uint8))
    out = tmp_path / "station2.json"
    res = _master(folder, black, "--camera", "FL", "--model-code", "A", "--reference-mm", 765, "--out", out)
    assert res.exit_code == 2
    assert "no image of the master car could be measured: too_dark" in res.output
    assert not out.exists()



@pytest.mark.parametrize("code, cladding_mm", [("D", 45.0), ("A", 0.0)])
def test_the_master_car_shows_the_arch_structure_and_it_is_written_into_the_recipe(field_set, tmp_path, code,
                                                                                   cladding_mm):
    truth, lines = field_set
    folder = truth.parent
    line = next(ln for ln in lines if (ln["camera"], ln["model"]) == ("FL", code))
    out, recipe_out = tmp_path / "station2.json", tmp_path / "models2.json"
    res = _master(folder, folder / line["image"], "--camera", "FL", "--model-code", code, "--reference-mm",
                  line["arch_height_mm"], "--out", out, "--recipe-out", recipe_out, "--json")
    assert res.exit_code == 0, res.output
    report = json.loads(res.stdout)
    learned = report["arch_structure"]
    # the twin's band is 45 mm wide where the arch is grown outward, at the arch's top
    assert learned["cladding_mm"] == pytest.approx(cladding_mm, abs=1.0)
    assert learned["version"] == 2 and learned["source"].startswith("master car")
    written = {r["code"]: r for r in json.loads(recipe_out.read_text())}
    original = {r["code"]: r for r in json.loads((folder / "models.json").read_text())}
    assert written[code]["arch_structure"] == learned
    assert {c: r for c, r in written.items() if c != code} == {c: r for c, r in original.items() if c != code}
