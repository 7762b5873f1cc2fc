"""A twin height series for the scale correction: one wheel of one car at many known ride heights.

On a station the series comes from a reference target moved by a rail in steps; here one car
instance (model, wheel, seed) is drawn once and its body is moved up and down over the wheel:
the arch (its base, hence the whole edge curve), the sill and the crease shift together, so the
lip edge straight above the hub is at the base car's height plus the step, exactly
(`sim.scene.arch_edge_z` is the arch base plus a profile that does not depend on the base).
The wheel, the station's light and everything else stay; each frame gets its own sensor noise.

Written to a folder: images/, heights.csv (frame, true_height_mm), station.json, models.json;
without an output folder the series is cached under .cache/sim/ by its parameters.
"""

from __future__ import annotations

import csv
from dataclasses import replace
from pathlib import Path

import numpy as np

from sim.catalog import MODELS, default_station
from sim.dataset import DONE_MARKER, SIM_VERSION, cache_key, frame_seeds, open_set, run_jobs
from sim.render import encode_image, render_frame
from sim.scene import CarInstance, sample_car
from workers.vision.config import Station, VehicleModel

HEIGHTS_FILE = "heights.csv"
HEIGHTS_COLUMNS = ("frame", "true_height_mm")
SERIES_SCENARIO = "field"  # the plant's light: a commissioning series is taken under it
DEFAULT_SPAN_MM = 40.0


def shift_body(car: CarInstance, delta_mm: float) -> CarInstance:
    """The same car with its body `delta_mm` higher over the wheel (negative: lower)."""
    return replace(car, arch_height_mm=car.arch_height_mm + delta_mm, arch_base_z=car.arch_base_z + delta_mm,
                   sill_z=car.sill_z + delta_mm, crease_z=car.crease_z + delta_mm)


def series_offsets(steps: int, span_mm: float) -> np.ndarray:
    """Body offsets of the series' frames: `steps` even steps over +-span/2 around the base car."""
    if steps < 2:
        raise ValueError("a series needs at least 2 steps")
    if not 0 < span_mm <= 100.0:
        raise ValueError("span must be in (0, 100] mm (the pipeline rejects lips 60 mm off nominal)")
    return np.linspace(-span_mm / 2.0, span_mm / 2.0, steps)


def series_car(model: VehicleModel, position: str, camera, seed: int) -> CarInstance:
    """The series' base car: drawn as the field set's frame 0 of that (camera, model) at `seed`."""
    car_seed, _ = frame_seeds(seed, SERIES_SCENARIO, position, model.code, 0)
    return sample_car(model, position, camera, SERIES_SCENARIO, np.random.default_rng(car_seed))


def _noise_seed(seed: int, position: str, model_code: str, index: int) -> int:
    # a stream apart from any twin set's (the scenario name differs)
    return frame_seeds(seed, "series", position, model_code, index)[1]


def _render_step(job: dict) -> tuple[str, float]:
    camera = job["station"].cameras[job["position"]]
    car = shift_body(job["car"], job["offset"])
    image, truth = render_frame(camera, job["model"], car, np.random.default_rng(job["noise_seed"]))
    rel = Path("images") / f"{job['position']}_{job['model'].code}_series_{job['index']:05d}.png"
    (job["out_dir"] / rel).write_bytes(encode_image(image, "png"))
    return rel.as_posix(), float(truth["arch_height_mm"])


def _series_key(station: Station, position: str, model: VehicleModel, steps: int, span_mm: float, seed: int) -> str:
    doc = {"version": SIM_VERSION, "kind": "height-series", "station": station.to_dict(), "position": position,
           "model": model.to_dict(), "steps": steps, "span_mm": span_mm, "seed": seed}
    return cache_key(doc)


def render_series(position: str = "FL", model_code: str = "A", steps: int = 120, span_mm: float = DEFAULT_SPAN_MM,
                  seed: int = 0, *, station: Station | None = None, models: dict[str, VehicleModel] | None = None,
                  out_dir: Path | None = None, workers: int = 1) -> Path:
    """Render the series; return the folder (heights.csv, images/, station.json, models.json)."""
    station = station or default_station()
    models = dict(MODELS) if models is None else dict(models)
    if position not in station.cameras:
        raise ValueError(f"camera '{position}' is not in the station (has {', '.join(station.cameras)})")
    if model_code not in models:
        raise ValueError(f"unknown model code '{model_code}' (has {', '.join(models)})")
    model = models[model_code]
    if position not in model.nominal_mm:
        raise ValueError(f"model {model_code} has no nominal height for camera {position}")
    offsets = series_offsets(steps, span_mm)
    key = _series_key(station, position, model, steps, span_mm, seed)
    out_dir, complete = open_set(f"series-{key}", out_dir, station, [model])
    if complete:
        return out_dir

    camera = station.cameras[position]
    car = series_car(model, position, camera, seed)
    jobs = [{"station": station, "position": position, "model": model, "car": car, "offset": float(offset),
             "index": k, "noise_seed": _noise_seed(seed, position, model_code, k), "out_dir": out_dir}
            for k, offset in enumerate(offsets)]
    rows = run_jobs(_render_step, jobs, [camera], workers)
    with open(out_dir / HEIGHTS_FILE, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(HEIGHTS_COLUMNS)
        writer.writerows((frame, f"{height:.3f}") for frame, height in rows)
    (out_dir / DONE_MARKER).write_text("ok\n")
    return out_dir


def read_heights(path: Path) -> list[tuple[str, float]]:
    """heights.csv -> [(frame path relative to its folder, true height mm)]; ValueError names the problem."""
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except FileNotFoundError:
        raise ValueError("file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ValueError(f"cannot read ({exc.__class__.__name__})") from None
    if not rows or tuple(c.strip() for c in rows[0]) != HEIGHTS_COLUMNS:
        raise ValueError(f"expected the header {','.join(HEIGHTS_COLUMNS)}")
    out = []
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != 2:
            raise ValueError(f"line {line}: expected 2 columns, got {len(row)}")
        try:
            height = float(row[1])
        except ValueError:
            raise ValueError(f"line {line}: true_height_mm '{row[1]}' is not a number") from None
        if not np.isfinite(height):
            raise ValueError(f"line {line}: true_height_mm must be finite")
        out.append((row[0].strip(), height))
    if not out:
        raise ValueError("no frames listed")
    return out
