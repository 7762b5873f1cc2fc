"""The `wheelarch measure` contract of interfaces.md: JSON lines in input order, exit 0/1/2."""

import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
from typer.testing import CliRunner

from wheelarch.cli import app

runner = CliRunner()


def measure(*args):
    return runner.invoke(app, ["measure", *map(str, args)])


@pytest.fixture(scope="module")
def frames(field_set):
    truth, lines = field_set
    folder = truth.parent
    fl = [line for line in lines if line["camera"] == "FL"]
    return folder, fl


def test_json_lines_in_input_order_and_exit_0(frames, tmp_path):
    folder, lines = frames
    first = lines[0]
    image = folder / first["image"]
    # the same frame under names that sort the other way: the lines must come in the order given
    later, earlier = tmp_path / "a_later.png", tmp_path / "z_earlier.png"
    for copy in (later, earlier):
        copy.write_bytes(image.read_bytes())
    given = [earlier, image, later]
    res = measure(*given, "--station", folder / "station.json", "--camera", "FL",
                  "--vehicle-model", folder / "models.json", "--model-code", first["model"], "--json")
    assert res.exit_code == 0, res.output
    out = [json.loads(line) for line in res.stdout.splitlines()]
    assert [o["image"] for o in out] == [str(p) for p in given]
    for o in out:
        assert o["status"] == "ok"
        assert set(o) >= {"arch_height_mm", "hub_center_px", "rim_radius_px", "arch_point_px", "timings_ms"}
        assert "total" in o["timings_ms"]
        assert o["arch_height_mm"] == pytest.approx(first["arch_height_mm"], abs=0.3)
    assert len({o["arch_height_mm"] for o in out}) == 1  # one frame, one height


def test_a_rejected_image_gives_exit_1_and_no_height(frames, tmp_path):
    folder, lines = frames
    black = tmp_path / "black.png"
    cv2.imwrite(str(black), np.zeros((1536, 2048), np.uint8))
    broken = tmp_path / "broken.jpg"
    broken.write_bytes(b"\xff\xd8\xff\xe0 not really a jpeg")
    res = measure(folder / lines[0]["image"], black, broken, "--station", folder / "station.json", "--camera", "FL",
                  "--vehicle-model", folder / "models.json", "--model-code", lines[0]["model"], "--json")
    assert res.exit_code == 1
    out = [json.loads(line) for line in res.stdout.splitlines()]
    assert [o["status"] for o in out] == ["ok", "rejected", "rejected"]
    assert out[1]["reason"] == "too_dark" and "arch_height_mm" not in out[1]
    assert out[2]["reason"] == "unreadable_image" and "arch_height_mm" not in out[2]


@pytest.mark.parametrize("problem", ["missing", "not_json", "bad_field"])
def test_bad_station_file_exit_2_names_the_file(frames, tmp_path, problem):
    folder, lines = frames
    station = tmp_path / "station.json"
    if problem == "not_json":
        station.write_text("{ nope")
    elif problem == "bad_field":
        doc = json.loads((folder / "station.json").read_text())
        doc["cameras"]["FL"]["K"] = [[1, 0], [0, 1]]
        station.write_text(json.dumps(doc))
    res = measure(folder / lines[0]["image"], "--station", station, "--camera", "FL",
                  "--vehicle-model", folder / "models.json", "--model-code", "A")
    assert res.exit_code == 2
    message = res.stderr.strip()
    assert len(message.splitlines()) == 1 and str(station) in message
    assert {"missing": "not found", "not_json": "not valid JSON", "bad_field": "cameras.FL.K"}[problem] in message


def test_bad_recipe_and_unknown_camera_exit_2(frames, tmp_path):
    folder, lines = frames
    recipe = tmp_path / "model.json"
    recipe.write_text(json.dumps({"code": "A", "rim_diameter_mm": "big", "lip_offset_mm": 30, "nominal_mm": {"FL": 765}}))
    res = measure(folder / lines[0]["image"], "--station", folder / "station.json", "--camera", "FL", "--vehicle-model", recipe)
    assert res.exit_code == 2 and str(recipe) in res.stderr and "rim_diameter_mm" in res.stderr
    res = measure(folder / lines[0]["image"], "--station", folder / "station.json", "--camera", "XX",
                  "--vehicle-model", folder / "models.json", "--model-code", "A")
    assert res.exit_code == 2 and "no camera 'XX'" in res.stderr
    res = measure(folder / lines[0]["image"], "--station", folder / "station.json", "--camera", "FL",
                  "--vehicle-model", folder / "models.json")
    assert res.exit_code == 2 and "--model-code" in res.stderr
    res = measure(folder / lines[0]["image"], "--station", folder / "station.json", "--camera", "FL",
                  "--vehicle-model", folder / "models.json", "--model-code", "Z")
    assert res.exit_code == 2 and "no recipe with code 'Z'" in res.stderr


def test_missing_arguments_exit_2():
    res = measure("x.png")
    assert res.exit_code == 2


def test_console_script_runs():
    """The installed entry point, not just the Typer object."""
    exe = Path(sys.executable).with_name("wheelarch")
    res = subprocess.run([str(exe), "measure", "--help"], capture_output=True, text=True, timeout=60, check=False)
    assert res.returncode == 0 and "--vehicle-model" in res.stdout


def test_the_commands_offer_every_method_and_localiser_the_code_has():
    from wheelarch.choices import Localiser, Method
    from workers.localisers import LOCALISERS
    from workers.vision.methods import METHODS

    assert [m.value for m in Method] == list(METHODS)
    assert [loc.value for loc in Localiser] == list(LOCALISERS)


def test_measure_states_u_in_both_forms_and_the_paper_method_none(frames):
    folder, lines = frames
    line = lines[0]
    args = ["measure", str(folder / line["image"]), "--station", str(folder / "station.json"), "--camera", "FL",
            "--vehicle-model", str(folder / "models.json"), "--model-code", line["model"]]
    ours = json.loads(runner.invoke(app, [*args, "--json"]).stdout)
    text = runner.invoke(app, args)
    assert text.exit_code == 0 and f"± {ours['uncertainty_mm']:.2f} (U, k = 2)" in text.stdout
    paper = runner.invoke(app, [*args, "--json", "--method", "paper"])
    assert paper.exit_code == 0, paper.output
    assert json.loads(paper.stdout)["uncertainty_mm"] is None
