"""`wheelarch sim ...`: render data sets and export the twin's built-in station and recipes."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from sim.catalog import MODELS, default_station, oblique_station
from sim.dataset import read_truth, render_set
from sim.inputs import INPUT_MODES
from sim.scene import SCENARIOS
from wheelarch.console import fail
from wheelarch.files import InputFileError, load_station, load_vehicle_models
from workers.vision.config import VehicleModel

app = typer.Typer(help="Digital twin: render wheel-station frames with exact ground truth.", no_args_is_help=True,
                  add_completion=False)


@app.command()
def render(
    out: Path = typer.Option(..., "--out", help="output folder (images/, truth.jsonl, station.json, models.json)"),
    scenario: str = typer.Option("field", "--scenario", help=f"one of: {', '.join(SCENARIOS)}"),
    count: int = typer.Option(1, "--count", min=1, help="frames per (camera, model)"),
    station: Path | None = typer.Option(None, "--station", help="station.json (default: the built-in station)"),
    camera: list[str] | None = typer.Option(None, "--camera", help="wheel position(s); default: all"),
    model: list[str] | None = typer.Option(None, "--model", help="model code(s); default: all"),
    vehicle_model: Path | None = typer.Option(None, "--vehicle-model", help="recipe file (one or an array)"),
    seed: int = typer.Option(0, "--seed"),
    image_format: str | None = typer.Option(None, "--format", help="png or jpg (default: mixed, per scenario)"),
    workers: int = typer.Option(1, "--workers", min=1, help="parallel processes"),
    out_of_tolerance: float = typer.Option(0.0, "--out-of-tolerance-fraction", min=0.0, max=1.0,
                                           help="share of cars 12-40 mm off nominal (default 0)"),
    inputs: str = typer.Option("exact", "--inputs", help="exact, or perturbed: each (camera, model)'s station and "
                                                         "recipe files off by their stated uncertainties"),
    process_sd_mm: float | None = typer.Option(None, "--process-sd-mm", min=0.0,
                                                  help="true heights from a line's process N(nominal, SD)"),
    progress: bool = typer.Option(False, "--progress/--no-progress"),
) -> None:
    """Render COUNT frames for every selected (camera, model) into OUT."""
    if scenario not in SCENARIOS:
        fail(f"--scenario: unknown scenario '{scenario}' (expected one of {', '.join(SCENARIOS)})")
    if inputs not in INPUT_MODES:
        fail(f"--inputs: expected one of {', '.join(INPUT_MODES)}, got '{inputs}'")
    if image_format is not None and image_format not in ("png", "jpg", "jpeg"):
        fail(f"--format: expected png or jpg, got '{image_format}'")
    try:
        station_obj = load_station(station) if station is not None else default_station()
        models: dict[str, VehicleModel] = load_vehicle_models(vehicle_model) if vehicle_model is not None else dict(MODELS)
    except InputFileError as exc:
        fail(str(exc))
    if model:
        unknown = [m for m in model if m not in models]
        if unknown:
            source = vehicle_model if vehicle_model is not None else "built-in models"
            fail(f"--model: unknown model code(s) {', '.join(unknown)} in {source} (has {', '.join(models)})")
        models = {m: models[m] for m in model}
    cameras = list(camera) if camera else list(station_obj.cameras)
    unknown = [c for c in cameras if c not in station_obj.cameras]
    if unknown:
        fail(f"--camera: {', '.join(unknown)} not in the station (has {', '.join(station_obj.cameras)})")
    for m in models.values():
        missing = [c for c in cameras if c not in m.nominal_mm]
        if missing:
            fail(f"{vehicle_model or 'model'} {m.code}: no nominal height for camera(s) {', '.join(missing)}")
    truth = render_set(scenario, count, seed=seed, station=station_obj, cameras=cameras, models=models,
                       out_dir=out, image_format=image_format, progress=progress, workers=workers,
                       out_of_tolerance_fraction=out_of_tolerance, inputs=inputs, process_sd_mm=process_sd_mm)
    frames = len(read_truth(truth))
    typer.echo(f"wrote {frames} frames to {out} (truth: {truth})")


@app.command("export-station")
def export_station(
    out: Path = typer.Option(..., "--out", help="station.json to write"),
    view_angle: float | None = typer.Option(None, "--view-angle", help="degrees off the axle: an oblique "
                                                                         "station (sim.catalog.oblique_station) "
                                                                         "instead of the built-in one"),
    distance_mm: float = typer.Option(1800.0, "--distance-mm", help="oblique: camera to nominal hub, along the floor"),
    height_mm: float = typer.Option(450.0, "--height-mm", help="oblique: camera height"),
    aim_dx_mm: float = typer.Option(0.0, "--aim-dx-mm", help="oblique: aim this far from the hub towards the camera's end of the car"),
    aim_z_mm: float = typer.Option(340.0, "--aim-z-mm", help="oblique: height aimed at"),
) -> None:
    """Write the built-in station (interfaces.md station.json), or with --view-angle an oblique one
    (three-quarter views of each wheel: training frames for the detector, not a measuring station)."""
    try:
        station = default_station() if view_angle is None else \
            oblique_station(view_angle, distance_mm, height_mm, aim_dx_mm, aim_z_mm)
    except ValueError as exc:
        fail(f"--view-angle/--distance-mm: {exc}")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(station.to_dict(), indent=2) + "\n")
    typer.echo(f"wrote {out}")


@app.command("export-models")
def export_models(out: Path = typer.Option(..., "--out", help="models.json to write (an array of recipes)")) -> None:
    """Write the seven built-in recipes A-G as one JSON array."""
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps([m.to_dict() for m in MODELS.values()], indent=2) + "\n")
    typer.echo(f"wrote {out}")


@app.command("render-series")
def render_series_cmd(
    out: Path | None = typer.Option(None, "--out", help="output folder (images/, heights.csv, station.json, "
                                                            "models.json); default: the cache"),
    camera: str = typer.Option("FL", "--camera", help="wheel position"),
    model: str = typer.Option("A", "--model", help="model code"),
    steps: int = typer.Option(120, "--steps", min=2, help="frames (ride heights): a few over the 100 the fit needs, "
                                                          "as some may be rejected"),
    span_mm: float = typer.Option(40.0, "--span-mm", help="heights run over +-span/2 around the car's own"),
    seed: int = typer.Option(0, "--seed"),
    workers: int = typer.Option(1, "--workers", min=1, help="parallel processes"),
) -> None:
    """A height series for `wheelarch calibrate correction`: one wheel at STEPS known ride heights."""
    from sim.series import HEIGHTS_FILE, render_series

    try:
        folder = render_series(camera, model, steps, span_mm, seed, out_dir=out, workers=workers)
    except ValueError as exc:
        fail(f"render-series: {exc}")
    typer.echo(f"wrote {steps} frames to {folder} (true heights: {folder / HEIGHTS_FILE})")


@app.command("render-boards")
def render_boards_cmd(
    out: Path = typer.Option(..., "--out", help="output folder (views/, fixture.png, board_pose.json, station.json)"),
    camera: str = typer.Option("FL", "--camera", help="wheel position"),
    preset: str = typer.Option("station-12x9", "--preset", help="board preset"),
    distance_mm: float = typer.Option(1000.0, "--distance-mm", help="board distance of the intrinsic views"),
    seed: int = typer.Option(0, "--seed"),
) -> None:
    """Board views of one twin camera for `wheelarch calibrate intrinsics` and its fixture view for `extrinsics`."""
    from sim.board import write_board_views
    from workers.vision.calibration import BOARD_PRESETS

    if preset not in BOARD_PRESETS:
        fail(f"--preset: unknown board '{preset}' (expected one of {', '.join(BOARD_PRESETS)})")
    station = default_station()
    if camera not in station.cameras:
        fail(f"--camera: '{camera}' not in the station (has {', '.join(station.cameras)})")
    count = write_board_views(out, station, camera, BOARD_PRESETS[preset], distance_mm, seed)
    typer.echo(f"wrote {count} views, the fixture view and its pose to {out}")


if __name__ == "__main__":
    app()
