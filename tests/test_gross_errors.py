"""No gross error leaves the station (issue 23): the twin's cladding case, the recipe's arch
structure that guards the choice of the lip's edge, and the cross-checks across the car.

The frames in tests/data/gross_errors are rendered ones kept with their truth (SOURCE.md says how):
each is a frame the pipeline once reported ok with an error beyond the measurement requirement."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from sim.catalog import CLADDING_MM, MODELS, cladding_recipes, default_station
from sim.render import ID_CLADDING, ID_MUD_FLAP, surface_ids
from sim.scene import CLADDING_ARCH_SHAPES, CLADDING_PAINTS, arch_edge_z, sample_car
from wheelarch.files import load_station, load_vehicle_models, read_image
from workers.vision.config import ArchStructure, ConfigError, parse_vehicle_model
from workers.vision.conformance import CROSS_AXLE_MM, CROSS_HISTORY_MIN_CARS, cross_checks
from workers.vision.methods import measure_with, prepare

FRAMES = Path(__file__).parent / "data" / "gross_errors"
STATION = default_station()


# ---------------------------------------------------------------------------------------------
# the recipe's arch structure
def test_arch_structure_round_trips_and_says_its_steps():
    model = cladding_recipes()["C"]
    doc = model.to_dict()
    assert doc["arch_structure"] == {"version": 1, "cladding_mm": 60.0, "steps": ["well", "band", "panel"],
                                     "source": "twin cladding scenario"}
    assert parse_vehicle_model(doc) == model
    bare = {k: v for k, v in doc.items() if k != "arch_structure"}  # a v1.1 file: structure unknown
    assert parse_vehicle_model(bare).arch_structure is None
    plain = parse_vehicle_model({**bare, "arch_structure": {"cladding_mm": 0}})
    assert plain.arch_structure == ArchStructure(cladding_mm=0.0) and plain.arch_structure.steps == ("well", "panel")


@pytest.mark.parametrize("structure, message", [
    ({}, "arch_structure: missing field 'cladding_mm'"),
    ({"cladding_mm": -1}, "arch_structure.cladding_mm: must be >= 0"),
    ({"cladding_mm": 450}, "wider than any cladding band"),
    ({"cladding_mm": 40, "version": 0}, "arch_structure.version: expected a positive integer"),
    ({"cladding_mm": 40, "steps": ["well", "panel"]}, "does not follow from cladding_mm"),
    ("45", "arch_structure: expected an object"),
])
def test_a_bad_arch_structure_is_named(structure, message):
    with pytest.raises(ConfigError, match=message):
        parse_vehicle_model({**MODELS["A"].to_dict(), "arch_structure": structure})


# ---------------------------------------------------------------------------------------------
# the twin makes the case
def test_the_cladding_scenario_puts_dark_bands_on_light_cars_in_dim_dusty_light():
    cars = [sample_car(model, pos, STATION.cameras[pos], "cladding", np.random.default_rng(seed))
            for seed in range(8) for model in MODELS.values() for pos in ("FL", "RR")]
    assert {c.paint_name for c in cars} == set(CLADDING_PAINTS)
    assert {c.arch_shape for c in cars} == set(CLADDING_ARCH_SHAPES)
    assert all(abs(c.cladding_mm - CLADDING_MM[c.model_code]) <= 0.5 for c in cars)
    assert min(CLADDING_MM.values()) == 20.0 and max(CLADDING_MM.values()) == 80.0
    assert all(max(c.cladding_rgb) <= 0.11 for c in cars) and all(50.0 <= c.lux <= 200.0 for c in cars)
    assert {c.mud_flap is None for c in cars} == {True, False} and {c.cladding_sheen for c in cars} == {True, False}
    for car in cars:  # every arch, trapezoids too, passes through the point H is defined at
        assert float(arch_edge_z(car, car.hub_x)) == pytest.approx(car.arch_height_mm, abs=1e-9)
        xs = np.linspace(car.hub_x - 120, car.hub_x + 120, 25)
        assert np.all(arch_edge_z(car, xs, car.cladding_mm) >= arch_edge_z(car, xs) + car.cladding_mm - 1e-6)


def test_the_band_and_the_mud_flap_are_drawn_where_the_car_has_them():
    model = cladding_recipes()["G"]
    camera = STATION.cameras["FL"]
    car = next(c for c in (sample_car(model, "FL", camera, "cladding", np.random.default_rng(s)) for s in range(40))
               if c.mud_flap is not None)
    front, _rear, bottom = car.mud_flap
    points = np.array([[car.hub_x, car.lip_plane_y, car.arch_height_mm + 0.5 * car.cladding_mm],
                       [front - 2.0, car.lip_plane_y, bottom + 20.0]])  # in the opening, behind the tyre
    ids = surface_ids(camera, car, camera.project(points))
    assert ids.tolist() == [ID_CLADDING, ID_MUD_FLAP]


# ---------------------------------------------------------------------------------------------
# the frames that were gross errors
def _frames():
    return [json.loads(line) for line in (FRAMES / "truth.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("line", _frames(), ids=lambda line: line["image"])
def test_a_kept_cladding_frame_is_measured_right_or_rejected_never_reported_wrong(line):
    station = load_station(FRAMES / line["station"])
    model = load_vehicle_models(FRAMES / line["models"])[line["model"]]
    assert model.arch_structure.cladding_mm == CLADDING_MM[line["model"]]
    prepared = prepare(station.cameras[line["camera"]], "default")
    result = measure_with("default", read_image(FRAMES / line["image"]), prepared, model, line["camera"], None)
    # both plain frames had the band's top taken for the lip (+19.6 and +27.8 mm, inside the
    # plausible window); the structure says the arch lies a band's width below it
    if line["image"] == "FL_A_cladding_plain.png":
        # band and well of one tone (0.1 grey levels apart on the mean of all lines): lost
        assert not result.ok and result.reason == "lip_not_found"
        assert "no band top 20 mm above it and no arch below it" in result.detail
    else:
        # FR_B: 0.55 grey levels under 9 mg/m3, found on the mean of the profiles down the normals
        # of the band's top, followed round the arch; RR_A: the moulded edge's sheen shows the arch
        error = abs(result.arch_height_mm - line["arch_height_mm"])
        assert result.ok and error <= result.uncertainty_mm < model.tolerance_mm


# ---------------------------------------------------------------------------------------------
# cross-checks across the car
def test_an_axle_whose_wheels_differ_beyond_any_car_is_not_decided():
    heights = {"FL": 765.2, "FR": 765.2 + CROSS_AXLE_MM + 3.0, "RL": 770.1, "RR": 769.0}
    assert cross_checks(heights, {}) == {"FL": "left_right_implausible", "FR": "left_right_implausible"}
    assert cross_checks({**heights, "FR": 768.0}, {}) == {}
    assert cross_checks({**heights, "FR": None}, {}) == {}  # a rejected wheel is not compared


def test_a_wheel_unlike_the_previous_cars_of_its_model_is_not_decided():
    rng = np.random.default_rng(3)
    previous = {"FL": list(765.0 + rng.normal(0.0, 2.0, 30))}
    heights = {"FL": 765.0 + 28.0, "RL": 770.0}  # a cladding's top, 28 mm up: inside the plausible window
    assert cross_checks(heights, previous) == {"FL": "unlike_previous_cars"}
    assert cross_checks({"FL": 769.0}, previous) == {}
    # too few cars to know the line's process: no judgement
    assert cross_checks(heights, {"FL": previous["FL"][:CROSS_HISTORY_MIN_CARS - 1]}) == {}
    # the heights themselves are never touched
    assert heights == {"FL": 793.0, "RL": 770.0}


def test_without_the_structure_a_high_lip_with_an_edge_along_it_below_is_doubted():
    """A recipe silent on cladding (every v1.1 file): FR_B's band top, 28 mm above the arch, was
    reported ok. The faint arch runs along it below: two edges fit, a person should look."""
    line = next(ln for ln in _frames() if ln["image"] == "FR_B_cladding_plain.png")
    station = load_station(FRAMES / line["station"])
    model = dataclasses.replace(load_vehicle_models(FRAMES / line["models"])[line["model"]], arch_structure=None)
    prepared = prepare(station.cameras[line["camera"]], "default")
    result = measure_with("default", read_image(FRAMES / line["image"]), prepared, model, line["camera"], None)
    assert result.reason == "lip_ambiguous" and "a cladding's lower edge?" in result.detail


def _bench_frames():
    return [json.loads(line) for line in (FRAMES / "bench_truth.jsonl").read_text().splitlines()]


@pytest.mark.parametrize("line", _bench_frames(), ids=lambda line: line["image"])
def test_the_cladding_benchs_gross_errors_are_rejected_or_measured_within_their_u(line):
    """The frames `bench accuracy --scenario cladding --per-model 288` (seed 0) reported ok beyond
    1 mm (error_before_mm). With the first guard: a band top taken where a steepening ramp of the
    panel's shading passed for a step above it (+28.2), faint steps of the well's texture taken for
    the arch below (+7.3, -4.8, +1.2 to -1.3), a trapezoid's corner bending the lines' curve
    (+1.4). With the second, which looked for the top along the edge only: the same ramp on all
    lines (+20 to +35, ten frames), and a ripple beside a smeared edge fitted as the step against
    a smooth background (+4.8, +5.7). With the faint arch looked for round the whole arch: a band
    placed as if as wide all round where the twin's narrows away from the apex (+1.02), and a step
    of 0.27 grey levels under a haze, placed high (+1.02); with it placed by a quadratic through 8
    stretches of the arch, three more (-1.04, -1.05, +1.21)."""
    station = load_station(FRAMES / line["station"])
    model = load_vehicle_models(FRAMES / line["models"])[line["model"]]
    prepared = prepare(station.cameras[line["camera"]], "default")
    result = measure_with("default", read_image(FRAMES / line["image"]), prepared, model, line["camera"], None)
    if result.ok:  # within the requirement, and stated no worse than it
        assert abs(result.arch_height_mm - line["arch_height_mm"]) < model.tolerance_mm
        assert result.uncertainty_mm < model.tolerance_mm
    else:
        assert result.reason == "lip_not_found"
