"""Per-frame time of the pipeline on decoded full frames in one thread, default beside paper."""

from __future__ import annotations

import json
import os
import time

import cv2
import numpy as np
from tqdm import tqdm

from wheelarch.files import load_station, load_vehicle_models, read_image
from workers.vision.methods import measure_with, prepare


def _percentiles(values: list[float]) -> dict:
    arr = np.array(values)
    return {"median_ms": float(np.median(arr)), "p95_ms": float(np.percentile(arr, 95)),
            "p99_ms": float(np.percentile(arr, 99)), "max_ms": float(arr.max())}


def run_speed(frames: int, seed: int = 0, progress: bool = True) -> dict:
    from sim.dataset import render_set

    cv2.setNumThreads(1)
    # frames from every camera and model, decoded up front: only the pipeline is timed
    # the accuracy benchmark's field set (10 frames per camera and model), spread evenly
    per_combo = max(10, -(-frames // 28))
    truth = render_set("field", per_combo, seed=seed, progress=progress, workers=os.cpu_count() or 1)
    folder = truth.parent
    all_lines = [json.loads(line) for line in truth.read_text().splitlines() if line.strip()]
    lines = [all_lines[i] for i in np.linspace(0, len(all_lines) - 1, min(frames, len(all_lines))).astype(int)]
    station = load_station(folder / lines[0]["station"])
    models = load_vehicle_models(folder / "models.json")
    images = [read_image(folder / line["image"]) for line in lines]
    from workers.localisers import make_localiser

    hub = make_localiser("detector")  # what workers measure with
    report: dict = {"frames": len(lines), "threads": 1, "localiser": "detector"}
    methods = ("default", "paper")
    prepared = {m: {pos: prepare(cam, m) for pos, cam in station.cameras.items()} for m in methods}
    for method in methods:  # one untimed warm-up frame per method (imports, allocator)
        measure_with(method, images[0], prepared[method][lines[0]["camera"]], models[lines[0]["model"]], lines[0]["camera"],
                     hub)
    # both methods on each frame in turn, first one then the other, so that a slower stretch of
    # the machine (a busy neighbour, a clock change) falls on both and the ratio stays fair
    totals = {m: [] for m in methods}
    stages = {m: {} for m in methods}
    for k, (line, image) in enumerate(tqdm(list(zip(lines, images)), desc="speed", disable=not progress, unit="frame")):
        for method in (methods if k % 2 == 0 else methods[::-1]):
            t0 = time.perf_counter()
            result = measure_with(method, image, prepared[method][line["camera"]], models[line["model"]], line["camera"],
                                  hub)
            totals[method].append((time.perf_counter() - t0) * 1e3)
            for stage, ms in result.timings_ms.items():
                if stage != "total":
                    stages[method].setdefault(stage, []).append(ms)
    report.update(_percentiles(totals["default"]))
    report["stages"] = {k: float(np.median(v)) for k, v in stages["default"].items()}
    report.update({f"paper_{k}": v for k, v in _percentiles(totals["paper"]).items()})
    report["paper_stages"] = {k: float(np.median(v)) for k, v in stages["paper"].items()}
    report["speedup"] = report["paper_median_ms"] / report["median_ms"]
    return report


def format_speed(report: dict) -> str:
    rows = [f"{report['frames']} frames, 1 thread",
            f"{'method':<10}{'median ms':>12}{'p95 ms':>10}{'p99 ms':>10}{'max ms':>10}"]
    rows.append(f"{'default':<10}{report['median_ms']:>12.1f}{report['p95_ms']:>10.1f}{report['p99_ms']:>10.1f}{report['max_ms']:>10.1f}")
    rows.append(f"{'paper':<10}{report['paper_median_ms']:>12.1f}{report['paper_p95_ms']:>10.1f}"
                f"{report['paper_p99_ms']:>10.1f}{report['paper_max_ms']:>10.1f}")
    rows.append("default stages (median ms): " + ", ".join(f"{k} {v:.1f}" for k, v in report["stages"].items()))
    rows.append("paper stages (median ms): " + ", ".join(f"{k} {v:.1f}" for k, v in report["paper_stages"].items()))
    rows.append(f"speed-up default vs paper: {report['speedup']:.1f}x")
    return "\n".join(rows)
