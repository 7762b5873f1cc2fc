"""Accuracy against the twin's exact ground truth, as in the paper's Table 4, and a type-1 gauge study."""

from __future__ import annotations

import math
import os
import zlib
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from sim.catalog import MODELS
from sim.dataset import read_truth
from sim.inputs import perturbed_model, perturbed_station
from wheelarch.files import load_station, load_vehicle_models, read_image
from workers.vision.calibration import fit_linear_correction
from workers.vision.methods import measure_wheel_with, measure_with, prepare

POSITIONS_PER_MODEL = 4  # both sides, both axles
RENDER_WORKERS = os.cpu_count() or 1  # rendering is not what is measured: use every core
MEASURE_WORKERS = os.cpu_count() or 1  # nor is a bench's wall time: frames measured side by side


@dataclass
class FrameOutcome:
    model: str
    camera: str
    true_mm: float
    measured_mm: float | None  # None: rejected
    raw_mm: float | None
    reason: str | None
    localiser: str | None = None  # which hub localiser answered
    uncertainty_mm: float | None = None  # the stated U (k = 2)
    image: str = ""  # the frame's path in its truth file
    requirement_mm: float = 1.0  # the recipe's measurement requirement (tolerance_mm)


def error_stats(outcomes: list[FrameOutcome]) -> dict:
    errors = np.array([o.measured_mm - o.true_mm for o in outcomes if o.measured_mm is not None])
    n = len(outcomes)
    # a gross error: a height reported ok that misses the truth by more than the measurement requirement
    gross = [o for o in outcomes if o.measured_mm is not None and abs(o.measured_mm - o.true_mm) > o.requirement_mm]
    stats = {"n": n, "rejected": n - len(errors), "gross_errors": len(gross)}
    if len(errors):
        stats.update(
            mae_mm=float(np.mean(np.abs(errors))),
            max_abs_mm=float(np.max(np.abs(errors))),
            sd_mm=float(np.std(errors, ddof=1)) if len(errors) > 1 else 0.0,
            bias_mm=float(np.mean(errors)),
        )
        stated = [(abs(o.measured_mm - o.true_mm), o.uncertainty_mm) for o in outcomes
                  if o.measured_mm is not None and o.uncertainty_mm is not None]
        if stated:
            err, u = np.array(stated).T
            # GUM coverage: the share of frames whose true height lies in H +- U (aim: ~95 %)
            stats.update(coverage=float(np.mean(err <= u)), median_u_mm=float(np.median(u)),
                         max_u_mm=float(np.max(u)), max_error_over_u=float(np.max(err / u)))
    else:
        stats.update(mae_mm=math.nan, max_abs_mm=math.nan, sd_mm=math.nan, bias_mm=math.nan)
    return stats


def measure_truth_file(truth_path: Path, method: str, progress: bool = False, desc: str = "measuring",
                       localiser=None, draws: int = 0, seed: int = 0,
                       share: tuple[int, int] = (0, 1)) -> list[FrameOutcome]:
    """Measure every frame listed in a ground-truth file with one method (and hub localiser);
    draws > 0: each frame `draws` times with its files off by their stated uncertainties.
    share (k, n): only every n-th frame from the k-th (one worker's part)."""
    folder = truth_path.parent
    lines = read_truth(truth_path)[share[0]::share[1]]
    stations, models, prepared = {}, {}, {}
    outcomes = []
    for line in tqdm(lines, desc=desc, disable=not progress, unit="frame"):
        station_file = folder / line["station"]
        if station_file not in stations:
            stations[station_file] = load_station(station_file)
        models_file = folder / line.get("models", "models.json")
        if models_file not in models:
            # a renderer that ships no recipes renders the built-in models A-G
            models[models_file] = load_vehicle_models(models_file) if models_file.exists() else dict(MODELS)
        camera = stations[station_file].cameras[line["camera"]]
        key = (station_file, line["camera"])
        if key not in prepared:
            prepared[key] = prepare(camera, method)
        model = models[models_file][line["model"]]
        image = read_image(folder / line["image"])
        if not draws:
            result = measure_with(method, image, prepared[key], model, line["camera"], localiser)
            outcomes.append(_outcome(line["model"], line["camera"], float(line["arch_height_mm"]), result,
                                     line["image"], model.tolerance_mm))
        for k in range(draws):
            rng = np.random.default_rng([seed, zlib.crc32(line["image"].encode()), k])
            wrong = perturbed_station(stations[station_file], line["camera"], rng).cameras[line["camera"]]
            result = measure_with(method, image, prepare(wrong, method), perturbed_model(model, rng), line["camera"],
                                  localiser)
            outcomes.append(_outcome(line["model"], line["camera"], float(line["arch_height_mm"]), result,
                                     line["image"], model.tolerance_mm))
    return outcomes


def _measure_share(job: tuple) -> list[FrameOutcome]:
    """One worker's share of a truth file's frames (every n-th), with its own hub localiser."""
    from workers.localisers import make_localiser

    truth, method, localiser, share, shares = job
    return measure_truth_file(truth, method, localiser=make_localiser(localiser), share=(share, shares))


def _measure_in_parallel(truth: Path, method: str, localiser: str, progress: bool, desc: str) -> list[FrameOutcome]:
    """measure_truth_file on MEASURE_WORKERS forked processes, each single-threaded (as a station's
    worker is), outcomes in the file's order: a 2000-frame bench in half the time on two cores."""
    import multiprocessing as mp

    shares = MEASURE_WORKERS
    with mp.get_context("fork").Pool(shares) as pool:
        parts = list(tqdm(pool.imap(_measure_share, [(truth, method, localiser, k, shares) for k in range(shares)]),
                          total=shares, desc=desc, disable=not progress, unit="share"))
    outcomes = [None] * sum(len(p) for p in parts)
    for k, part in enumerate(parts):
        outcomes[k::shares] = part
    return outcomes


def _outcome(model: str, camera: str, true_mm: float, result, image: str = "", requirement_mm: float = 1.0
             ) -> FrameOutcome:
    return FrameOutcome(model=model, camera=camera, true_mm=true_mm,
                        measured_mm=result.arch_height_mm if result.ok else None,
                        raw_mm=result.arch_height_raw_mm if result.ok else None,
                        reason=result.reason, localiser=result.localiser,
                        uncertainty_mm=result.uncertainty_mm if result.ok else None,
                        image=image, requirement_mm=requirement_mm)


def measure_bursts(truth_path: Path, method: str, burst: int, progress: bool = False,
                   desc: str = "measuring", localiser=None) -> list[FrameOutcome]:
    """Consecutive groups of `burst` frames of one wheel (one station, camera and model), each
    combined into one measurement."""
    folder = truth_path.parent
    lines = read_truth(truth_path)
    first = lines[0]
    camera = load_station(folder / first["station"]).cameras[first["camera"]]
    model = load_vehicle_models(folder / first.get("models", "models.json"))[first["model"]]
    prepared = prepare(camera, method)
    outcomes = []
    for start in tqdm(range(0, len(lines) - burst + 1, burst), desc=desc, disable=not progress, unit="measurement"):
        group = lines[start:start + burst]
        frames = [read_image(folder / line["image"]) for line in group]
        result, _ = measure_wheel_with(method, frames, prepared, model, first["camera"], localiser)
        true_mm = float(np.mean([line["arch_height_mm"] for line in group]))
        outcomes.append(_outcome(first["model"], first["camera"], true_mm, result))
    return outcomes


def apply_paper_correction(outcomes: list[FrameOutcome], calibration: list[FrameOutcome]) -> dict[str, tuple[float, float]]:
    """The paper calibrates H = k1 * H_raw + b per camera on reference frames; do the same."""
    corrections = {}
    for cam in sorted({o.camera for o in outcomes}):
        pairs = [(o.raw_mm, o.true_mm) for o in calibration if o.camera == cam and o.raw_mm is not None]
        if len(pairs) < 3:
            corrections[cam] = (1.0, 0.0)
            continue
        raw, true = np.array(pairs).T
        corrections[cam] = fit_linear_correction(raw, true)
    for o in outcomes:
        if o.raw_mm is not None:
            k1, b = corrections[o.camera]
            o.measured_mm = k1 * o.raw_mm + b
    return corrections


def run_accuracy(scenario: str, per_model: int, method: str = "default", seed: int = 0, progress: bool = True,
                 localiser: str = "detector", inputs: str = "exact", draws: int = 5) -> dict:
    """inputs "perturbed": each frame is measured `draws` times, each with station and recipe
    files drawn afresh about the truth by their stated uncertainties (sim/inputs.py), so the
    coverage of U is checked against the errors such files cause, over draws x frames draws."""
    from sim.dataset import render_set

    per_camera = max(1, math.ceil(per_model / POSITIONS_PER_MODEL))
    truth = render_set(scenario, per_camera, seed=seed, progress=progress, workers=RENDER_WORKERS)
    report = evaluate_truth_file(truth, method, scenario=scenario, seed=seed, progress=progress, localiser=localiser,
                                 draws=draws if inputs == "perturbed" else 0)
    report["inputs"] = inputs if inputs == "exact" else f"perturbed, {draws} draws a frame"
    return report


def evaluate_truth_file(truth: Path, method: str = "default", scenario: str | None = None, seed: int = 0,
                        progress: bool = True, localiser: str = "detector", draws: int = 0) -> dict:
    """Measure the frames of any ground-truth file (the twin's or another renderer's) and score
    them; draws > 0: each frame that many times with files off by their stated uncertainties."""
    from workers.localisers import make_localiser

    desc = f"{scenario or truth.parent.name}/{method}"
    hub = make_localiser(localiser)
    if draws or MEASURE_WORKERS < 2 or method == "paper":
        outcomes = measure_truth_file(truth, method, progress=progress, desc=desc, localiser=hub, draws=draws, seed=seed)
    else:
        outcomes = _measure_in_parallel(truth, method, localiser, progress, desc)
    report = {"scenario": scenario or str(truth), "method": method, "localiser": localiser}
    report["hub_answered_by"] = dict(Counter(o.localiser or "none" for o in outcomes))
    if method == "paper":
        corr = apply_paper_correction(outcomes, _paper_calibration(seed, progress, hub))
        report["paper_correction"] = {cam: {"k1": k1, "b": b} for cam, (k1, b) in corr.items()}
    report["overall"] = error_stats(outcomes)
    report["per_model"] = {m: error_stats([o for o in outcomes if o.model == m]) for m in sorted({o.model for o in outcomes})}
    reasons: dict[str, int] = {}
    for o in outcomes:
        if o.reason:
            reasons[o.reason] = reasons.get(o.reason, 0) + 1
    report["rejections"] = reasons
    # each one is a frame for the test suite (issue 23): where it is, and how far off
    report["gross_errors"] = [{"image": o.image, "model": o.model, "camera": o.camera, "true_mm": o.true_mm,
                               "measured_mm": o.measured_mm, "error_mm": o.measured_mm - o.true_mm}
                              for o in outcomes if o.measured_mm is not None
                              and abs(o.measured_mm - o.true_mm) > o.requirement_mm]
    return report


def _paper_calibration(seed: int, progress: bool, localiser) -> list[FrameOutcome]:
    """Reference frames for the paper's linear correction: a separate field set."""
    from sim.dataset import render_set

    calib_truth = render_set("field", 3, seed=seed + 7919, progress=progress, workers=RENDER_WORKERS)
    return measure_truth_file(calib_truth, "paper", progress=progress, desc="paper calibration", localiser=localiser)


def run_repeatability(repeat: int, method: str = "default", seed: int = 0, tolerance_mm: float = 1.0,
                      model_code: str = "A", position: str = "FL", burst: int = 1, progress: bool = True,
                      localiser: str = "detector") -> dict:
    """Type-1 gauge study (VDA 5 / MSA): one car measured `repeat` times, differing only in noise and light.

    Each measurement is made from `burst` frames of the wheel, combined as the method combines a
    station's burst (burst 1: single frames). Cg = 0.2 T / (6 s), Cgk = (0.1 T - |mean - true|) / (3 s),
    T = 2 * tolerance.
    """
    from sim.dataset import render_repeat_set
    from workers.localisers import make_localiser

    hub = make_localiser(localiser)
    truth = render_repeat_set(repeat * burst, seed=seed, model_code=model_code, position=position, progress=progress)
    outcomes = measure_bursts(truth, method, burst, progress=progress, desc=f"repeat/{method}", localiser=hub)
    if method == "paper":
        apply_paper_correction(outcomes, _paper_calibration(seed, progress, hub))
    from backend.spc import type1_study

    heights = np.array([o.measured_mm for o in outcomes if o.measured_mm is not None])
    true_mm = outcomes[0].true_mm
    study = type1_study(heights, true_mm, 2 * tolerance_mm)  # K = 20 % of T, as VDA 5 / MSA
    report = {
        "method": method,
        "localiser": localiser,
        "n": len(outcomes),
        "rejected": len(outcomes) - len(heights),
        "true_mm": true_mm,
        "mean_mm": study["mean"],
        "sd_mm": study["sd"],
        "bias_mm": study["bias"],
        "tolerance_mm": tolerance_mm,
        "frames_per_measurement": burst,
        "cg": study["cg"],
        "cgk": study["cgk"],
    }
    if method == "paper":
        report["note"] = "paper heights after its linear correction fitted per camera on a separate field set"
    return report


def format_table(report: dict) -> str:
    rows = [f"scenario {report['scenario']}  method {report['method']}  localiser {report['localiser']}",
            (f"{'model':<8}{'N':>6}{'rej':>6}{'MAE mm':>10}{'max mm':>10}{'SD mm':>10}{'bias mm':>10}"
            f"{'|e|<=U':>8}{'med U':>8}")]
    for name, s in [*report["per_model"].items(), ("overall", report["overall"])]:
        rows.append(
            f"{name:<8}{s['n']:>6}{s['rejected']:>6}{s['mae_mm']:>10.4f}{s['max_abs_mm']:>10.4f}"
            f"{s['sd_mm']:>10.4f}{s['bias_mm']:>+10.4f}"
            + (f"{s['coverage']:>8.1%}{s['median_u_mm']:>8.3f}" if "coverage" in s else "")
        )
    overall = report["overall"]
    rows.append(f"gross errors (|e| > the measurement requirement, reported ok): {overall['gross_errors']} of "
                f"{overall['n'] - overall['rejected']} measured")
    for g in report.get("gross_errors", [])[:20]:
        rows.append(f"  {g['image']}: {g['error_mm']:+.2f} mm")
    if "inputs" in report:
        rows.append(f"inputs: {report['inputs']}")
    if report.get("rejections"):
        rows.append("rejections: " + ", ".join(f"{k} {v}" for k, v in sorted(report["rejections"].items())))
    if report.get("hub_answered_by"):
        rows.append("hub found by: " + ", ".join(f"{k} {v}" for k, v in sorted(report["hub_answered_by"].items())))
    return "\n".join(rows)
