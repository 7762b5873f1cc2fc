"""`wheelarch calibrate`: station commissioning from board photographs and a height series (file
I/O around workers.vision.calibration). Every command can merge its result into a station.json
(`--write`) and draw a report for the engineer (`--report DIR`, PNG plots)."""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from wheelarch.console import fail

app = typer.Typer(no_args_is_help=True, add_completion=False)


class Board(str, Enum):
    circles = "circles"
    acircles = "acircles"
    chessboard = "chessboard"


BoardOpt = Annotated[Board, typer.Option("--board")]
RowsOpt = Annotated[int, typer.Option("--rows")]
ColsOpt = Annotated[int, typer.Option("--cols")]
PitchOpt = Annotated[float, typer.Option("--pitch-mm")]
DotOpt = Annotated[float | None, typer.Option("--dot-diameter-mm", help="circles; default: from the image")]
PresetOpt = Annotated[str | None, typer.Option("--preset", help="a named board (gb400-7x7, station-12x9); "
                                                                 "replaces --board/--rows/--cols/--pitch-mm")]
JsonOpt = Annotated[Path | None, typer.Option("--json", help="write the result here")]
WriteOpt = Annotated[Path | None, typer.Option("--write", help="merge the result into this station.json "
                                                                "(created when missing)")]
ReportOpt = Annotated[Path | None, typer.Option("--report", help="write the report's PNG plots into this folder")]
StationIdOpt = Annotated[str, typer.Option("--station-id", help="station_id of a station.json that --write creates")]


def _board_spec(board: Board, rows: int, cols: int, pitch_mm: float, dot_diameter_mm: float | None,
                preset: str | None):
    from workers.vision.calibration import BOARD_PRESETS, BoardSpec, CalibrationError

    if preset is not None:
        if preset not in BOARD_PRESETS:
            fail(f"--preset: unknown board '{preset}' (expected one of {', '.join(BOARD_PRESETS)})")
        return BOARD_PRESETS[preset]
    try:
        return BoardSpec(board.value, rows, cols, pitch_mm, dot_diameter_mm)
    except CalibrationError as exc:
        fail(str(exc))


def _read_json(path: Path, what: str):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        fail(f"{path}: {what} file not found")
    except (OSError, UnicodeDecodeError) as exc:
        fail(f"{path}: cannot read {what} file ({exc.__class__.__name__})")
    except json.JSONDecodeError as exc:
        fail(f"{path}: not valid JSON ({exc.msg} at line {exc.lineno} column {exc.colno})")


def _write_json(path: Path, doc: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(doc, indent=2) + "\n")


def _merge_station(path: Path, position: str | None, fields: dict, station_id: str) -> None:
    """Merge one camera's fields into station.json at `path`, keeping everything else in it."""
    from workers.vision.calibration import CalibrationError, merge_into_station

    if position is None:
        fail("--write needs --camera (which camera of the station to set)")
    doc = _read_json(path, "station") if path.exists() else None
    try:
        merged = merge_into_station(doc, position, fields, station_id)
    except CalibrationError as exc:
        fail(f"{path}: {exc}")
    _write_json(path, merged)
    typer.echo(f"wrote {', '.join(fields)} of camera {position} into {path}")


def _write_report(folder: Path, plots: dict[str, np.ndarray]) -> None:
    import cv2

    folder.mkdir(parents=True, exist_ok=True)
    for name, image in plots.items():
        ok, buf = cv2.imencode(".png", image)
        if not ok:
            fail(f"{folder / name}: cannot encode the plot")
        (folder / f"{name}.png").write_bytes(buf.tobytes())
    typer.echo(f"report: {', '.join(f'{n}.png' for n in plots)} in {folder}")


def _read_images(paths: list[Path]) -> list[tuple[str, np.ndarray]]:
    from wheelarch.files import read_image

    views = []
    for path in paths:
        try:
            views.append((str(path), read_image(path)))
        except ValueError as exc:
            fail(f"{path}: {exc}")
    return views


@app.command()
def intrinsics(
    images: Annotated[list[Path], typer.Argument(help="Board views (PNG, JPEG, BMP, TIFF).")],
    board: BoardOpt = Board.circles,
    rows: RowsOpt = 9,
    cols: ColsOpt = 12,
    pitch_mm: PitchOpt = 50.0,
    dot_diameter_mm: DotOpt = None,
    preset: PresetOpt = None,
    refine: Annotated[str, typer.Option("--refine", help="corrected | centroid (the paper's)")] = "corrected",
    max_rms_px: Annotated[float, typer.Option("--max-rms-px")] = 0.3,
    json_out: JsonOpt = None,
    write: WriteOpt = None,
    camera: Annotated[str | None, typer.Option("--camera", help="with --write: the camera to set (FL, FR, RL, RR)")] = None,
    station_id: StationIdOpt = "EOL-1",
    report: ReportOpt = None,
) -> None:
    """K, dist, rms and the rejected views (exit 0 accepted, 1 over the rms gate, 2 bad input)."""
    from workers.vision.calibration import CalibrationError, calibrate_intrinsics
    from workers.vision.calibration_report import intrinsics_plots

    spec = _board_spec(board, rows, cols, pitch_mm, dot_diameter_mm, preset)
    views = _read_images(images)
    try:
        res = calibrate_intrinsics(views, spec, refine=refine, max_rms_px=max_rms_px)
    except CalibrationError as exc:
        fail(f"{images[0].parent}: {exc}")
    if json_out:
        _write_json(json_out, res.to_dict())
    K = res.K
    typer.echo(f"rms {res.rms_px:.4f} px from {len(res.views)} views"
               + (f" (plain centroids: {res.rms_px_centroid:.4f} px)" if res.rms_px_centroid is not None else ""))
    typer.echo(f"fx {K[0, 0]:.3f} fy {K[1, 1]:.3f} cx {K[0, 2]:.3f} cy {K[1, 2]:.3f}  dist {[round(float(d), 6) for d in res.dist]}")
    typer.echo(f"coverage {res.coverage:.0%}, tilt spread {res.tilt_spread_deg:.1f} deg")
    for name, reason in res.rejected:
        typer.echo(f"rejected {name}: {reason}")
    for warning in res.warnings:
        typer.echo(f"warning: {warning}")
    if report:
        _write_report(report, intrinsics_plots(res))
    if write and res.accepted:
        _merge_station(write, camera, res.station_fields(), station_id)
    elif write:
        typer.echo(f"not written to {write}: the calibration is not accepted")
    raise typer.Exit(0 if res.accepted else 1)


def _load_intrinsics(path: Path) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """K, dist, image_size from `calibrate intrinsics --json` output."""
    doc = _read_json(path, "intrinsics")
    if not isinstance(doc, dict):
        fail(f"{path}: expected a JSON object with K, dist and image_size")
    for key in ("K", "dist", "image_size"):
        if key not in doc:
            fail(f"{path}: missing field '{key}'")
    try:
        K = np.asarray(doc["K"], dtype=np.float64)
        dist = np.asarray(doc["dist"], dtype=np.float64)
        size = tuple(int(v) for v in doc["image_size"])
    except (TypeError, ValueError):
        fail(f"{path}: K, dist and image_size must be numeric arrays")
    if K.shape != (3, 3) or dist.shape != (5,) or len(size) != 2 or not np.all(np.isfinite(K)) \
            or not np.all(np.isfinite(dist)) or K[0, 0] <= 0 or K[1, 1] <= 0:
        fail(f"{path}: expected K 3x3 with fx, fy > 0, dist [k1, k2, p1, p2, k3] and image_size [w, h]")
    return K, dist, size


@app.command()
def extrinsics(
    image: Annotated[Path, typer.Argument(help="One view of the board held by the fixture.")],
    pose: Annotated[Path, typer.Option("--pose", help="board_pose.json: the fixture's board pose in the world")],
    station: Annotated[Path | None, typer.Option("--station", help="station.json with the camera's intrinsics")] = None,
    camera: Annotated[str | None, typer.Option("--camera", help="wheel position (FL, FR, RL, RR)")] = None,
    intrinsics_file: Annotated[Path | None, typer.Option("--intrinsics", help="`calibrate intrinsics --json` output")] = None,
    board: BoardOpt = Board.circles,
    rows: RowsOpt = 9,
    cols: ColsOpt = 12,
    pitch_mm: PitchOpt = 50.0,
    dot_diameter_mm: DotOpt = None,
    preset: PresetOpt = None,
    max_rms_px: Annotated[float, typer.Option("--max-rms-px")] = 0.3,
    json_out: JsonOpt = None,
    write: WriteOpt = None,
    station_id: StationIdOpt = "EOL-1",
    report: ReportOpt = None,
) -> None:
    """R, t, camera height, pitch/roll/yaw, distance to the wheel plane (exit 0, 1 over the rms gate, 2 bad input)."""
    from wheelarch.files import InputFileError, load_station
    from workers.vision.calibration import CalibrationError, calibrate_extrinsics, parse_board_pose
    from workers.vision.calibration_report import extrinsics_plots

    spec = _board_spec(board, rows, cols, pitch_mm, dot_diameter_mm, preset)
    if (station is None) == (intrinsics_file is None):
        fail("give the intrinsics either as --station S --camera POS or as --intrinsics intrinsics.json")
    if station is not None:
        if camera is None:
            fail("--station needs --camera")
        try:
            st = load_station(station)
        except InputFileError as exc:
            fail(str(exc))
        if camera not in st.cameras:
            fail(f"{station}: no camera '{camera}' (has {', '.join(st.cameras)})")
        cam = st.cameras[camera]
        K, dist, size, source = cam.K, cam.dist, (cam.width, cam.height), station
    else:
        K, dist, size = _load_intrinsics(intrinsics_file)
        source = intrinsics_file
    try:
        board_R, board_t = parse_board_pose(_read_json(pose, "board pose"))
    except CalibrationError as exc:
        fail(f"{pose}: {exc}")
    (_, img), = _read_images([image])
    if (img.shape[1], img.shape[0]) != tuple(size):
        fail(f"{image}: image is {img.shape[1]}x{img.shape[0]}, the intrinsics in {source} are for {size[0]}x{size[1]}")
    try:
        res = calibrate_extrinsics(img, spec, K, dist, board_R, board_t)
    except CalibrationError as exc:
        fail(f"{image}: {exc}")
    doc = res.to_dict()
    if json_out:
        _write_json(json_out, doc)
    accepted = res.rms_px <= max_rms_px
    a = res.angles_deg
    typer.echo(f"reprojection rms {res.rms_px:.4f} px over {len(res.points)} points")
    typer.echo(f"camera height {res.camera_height_mm:.2f} mm above the floor, "
               f"{res.wheel_plane_distance_mm:.2f} mm from the wheel plane")
    typer.echo(f"pitch {a['pitch']:.3f} deg, roll {a['roll']:.3f} deg, yaw {a['yaw']:.3f} deg")
    typer.echo(f"R {np.round(res.R, 6).tolist()}  t {np.round(res.t, 3).tolist()} mm")
    if report:
        _write_report(report, extrinsics_plots(res, size))
    if not accepted:
        typer.echo(f"warning: rms {res.rms_px:.3f} px is over the gate of {max_rms_px:g} px: not accepted")
    if write and accepted:
        fields = res.station_fields()
        if intrinsics_file is not None:  # R, t belong with the K, dist they were solved with
            fields = {"image_size": list(size), "K": K.tolist(), "dist": dist.tolist(), **fields}
        _merge_station(write, camera, fields, station_id)
    elif write:
        typer.echo(f"not written to {write}: the calibration is not accepted")
    raise typer.Exit(0 if accepted else 1)


@app.command()
def correction(
    series: Annotated[Path, typer.Option("--series", help="folder with heights.csv (frame, true_height_mm) and the frames")],
    station: Annotated[Path, typer.Option("--station", help="station.json")],
    camera: Annotated[str, typer.Option("--camera", help="wheel position (FL, FR, RL, RR)")],
    vehicle_model: Annotated[Path, typer.Option("--vehicle-model", help="the reference target's recipe")],
    model_code: Annotated[str | None, typer.Option("--model-code")] = None,
    min_samples: Annotated[int, typer.Option("--min-samples", min=2, help="measured frames the fit needs")] = 100,
    json_out: JsonOpt = None,
    write: WriteOpt = None,
    report: ReportOpt = None,
) -> None:
    """Measure each frame of the series and fit H = k1 H_raw + b (exit 0, 2 bad input or too few samples)."""
    from sim.series import HEIGHTS_FILE, read_heights
    from wheelarch.files import InputFileError, load_station, load_vehicle_models, pick_vehicle_model, read_image
    from workers.localisers import station_settings
    from workers.vision.calibration import CalibrationError, correction_from_series
    from workers.vision.calibration_report import correction_plots

    try:
        st = load_station(station)
        model = pick_vehicle_model(load_vehicle_models(vehicle_model), model_code, vehicle_model)
    except InputFileError as exc:
        fail(str(exc))
    if camera not in st.cameras:
        fail(f"{station}: no camera '{camera}' (has {', '.join(st.cameras)})")
    heights_path = series / HEIGHTS_FILE
    try:
        rows = read_heights(heights_path)
    except ValueError as exc:
        fail(f"{heights_path}: {exc}")
    frames = ((name, lambda name=name: read_image(series / name), true) for name, true in rows)
    try:
        res = correction_from_series(frames, st.cameras[camera], model, camera, min_samples=min_samples,
                                     count=len(rows), settings=station_settings())
    except CalibrationError as exc:
        fail(f"{series}: {exc}")
    fit = res.fit
    if json_out:
        _write_json(json_out, res.to_dict())
    typer.echo(f"k1 {fit.k1:.6f}  b {fit.b:+.4f} mm from {fit.samples - len(fit.outliers)} of {len(rows)} frames "
               f"({len(res.rejected)} rejected, {len(fit.outliers)} outliers)")
    typer.echo(f"residual before: max {fit.before_max_mm:.4f} mm, SD {fit.before_sd_mm:.4f} mm; "
               f"after: max {fit.after_max_mm:.4f} mm, SD {fit.after_sd_mm:.4f} mm")
    for name, reason in res.rejected:
        typer.echo(f"rejected {name}: {reason}")
    after = res.residuals_after_mm
    for i in fit.outliers:
        typer.echo(f"outlier {res.frames[i]}: {after[i]:+.3f} mm off the fit")
    if report:
        _write_report(report, correction_plots(res))
    if write:
        _merge_station(write, camera, fit.station_fields(), st.station_id)
    raise typer.Exit(0)


MASTER_USAGE = ("wheelarch calibrate master IMAGE [IMAGE ...] --station station.json --camera FL "
                "--vehicle-model model.json [--model-code A] --reference-mm H [H ...] [--reference-u-mm U] "
                "--out station2.json [--recipe-out model2.json] [--json]")


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True,
                               "help_option_names": []}, add_help_option=False)
def master(ctx: typer.Context) -> None:
    """A master (reference) car's frames and known heights -> this camera's offset for its model
    (interfaces.md v1.1); written into --out with every other field kept. Exit 0, 2 bad input or
    no image measured. Arguments: IMAGE... --station --camera --vehicle-model [--model-code]
    --reference-mm H [H ...] (one for all images or one per image) [--reference-u-mm U] --out [--json]."""
    import argparse

    from wheelarch.files import InputFileError, load_station, load_vehicle_models, pick_vehicle_model
    from workers.localisers import station_settings
    from workers.vision.master import MasterError, calibrate_master

    # click's options take one value each; the contract's --reference-mm takes several
    parser = argparse.ArgumentParser(prog="wheelarch calibrate master", usage=MASTER_USAGE, exit_on_error=False)
    parser.add_argument("images", nargs="+", type=Path)
    parser.add_argument("--station", type=Path, required=True)
    parser.add_argument("--camera", required=True)
    parser.add_argument("--vehicle-model", type=Path, required=True)
    parser.add_argument("--model-code")
    parser.add_argument("--reference-mm", type=float, nargs="+", required=True)
    parser.add_argument("--reference-u-mm", type=float, default=0.0,
                        help="standard uncertainty of the reference heights (CMM or fixture), mm")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--recipe-out", type=Path,
                        help="write the recipe file with this model's arch structure as the master car shows it")
    parser.add_argument("--json", action="store_true", help="print the calibration as one JSON object")
    if "--help" in ctx.args or "-h" in ctx.args:
        typer.echo(parser.format_help())
        raise typer.Exit(0)
    try:
        args = parser.parse_args(ctx.args)
    except argparse.ArgumentError as exc:
        fail(f"calibrate master: {exc}")
    except SystemExit:  # argparse's own exit on a missing required argument: its message went to stderr
        raise typer.Exit(2) from None
    try:
        st = load_station(args.station)
        model = pick_vehicle_model(load_vehicle_models(args.vehicle_model), args.model_code, args.vehicle_model)
    except InputFileError as exc:
        fail(str(exc))
    if args.camera not in st.cameras:
        fail(f"{args.station}: no camera '{args.camera}' (has {', '.join(st.cameras)})")
    frames = [image for _, image in _read_images(args.images)]
    try:
        result = calibrate_master(frames, st.cameras[args.camera], model, args.camera, args.reference_mm,
                                  args.reference_u_mm, station_settings())
    except MasterError as exc:
        fail(str(exc))
    doc = _read_json(args.station, "station")  # every field kept as the file has it, this one set
    doc["cameras"][args.camera].setdefault("model_corrections", {})[model.code] = {
        "b": result.correction.b, "u_mm": result.correction.u_mm}
    if args.recipe_out is not None and result.structure is None:
        fail(f"calibrate master: the master car's frames disagree on the arch's cladding band (widths "
             f"{result.band_widths_mm} mm): nothing written, the recipe keeps its structure")
    _write_json(args.out, doc)
    if args.recipe_out is not None:
        _write_recipe_structure(args.vehicle_model, args.recipe_out, model.code, result.structure.to_dict())
    for path, reason in zip(args.images, result.reasons):
        if reason is not None:
            typer.echo(f"rejected {path}: {reason}", err=True)
    if args.json:
        typer.echo(json.dumps({"camera": args.camera, "model": model.code, **result.to_json()}))
    else:
        typer.echo(f"camera {args.camera} model {model.code}: offset b {result.correction.b:+.4f} mm, "
                   f"u {result.correction.u_mm:.4f} mm from {result.frames_used} of {result.frames_total} images; "
                   f"wrote {args.out}")
        if result.structure is not None:
            typer.echo(f"arch structure: cladding {result.structure.cladding_mm:g} mm (v{result.structure.version}, "
                       f"{result.structure.source})" + (f"; wrote {args.recipe_out}" if args.recipe_out else ""))
    raise typer.Exit(0)


def _write_recipe_structure(source: Path, out: Path, code: str, structure: dict) -> None:
    """The recipe file as it is, with one recipe's arch_structure set (one object or an array)."""
    doc = _read_json(source, "vehicle model")
    recipes = doc if isinstance(doc, list) else [doc]
    for recipe in recipes:
        if recipe.get("code") == code:
            recipe["arch_structure"] = structure
    _write_json(out, doc)
