"""`wheelarch bench service`: the whole service under load, submit -> stored latency and throughput.

It starts what it needs: a fresh PostgreSQL database and Redis queues of its own (or, embedded,
SQLite and the filesystem broker in a temporary folder), one API process and W worker processes;
then posts N twin cars keeping K in flight (a car is submitted when one of the K is stored) and
reads back when each result is stored. Nothing is asserted: it prints and writes figures.
"""

from __future__ import annotations

import os
import statistics
import time
from datetime import UTC, datetime

import httpx
import numpy as np
from sqlalchemy import func, select

from backend.line import post_car, render_line_set, twin_cars
from backend.models import Inspection, WheelResult
from bench.stack import ServiceStack

POLL_S = 0.01


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, 100.0 * q))


def run_service_bench(workers: int = 1, cars: int = 30, embedded: bool = False, in_flight: int | None = None,
                      echo=print) -> dict:
    in_flight = in_flight or workers
    line_cars = twin_cars(render_line_set())
    stack = ServiceStack(embedded=embedded)
    try:
        stack.start(workers)
        url, key, sessions = stack.url, stack.creds["line_key"], stack.sessions
        warm_up(url, key, line_cars, sessions, workers)
        latencies, stored_at, submitted, t_first = _drive(url, key, line_cars, cars, in_flight, sessions)
        counts = stored_counts(sessions, "WBENCH")
        with sessions() as db:
            worker_s = [d for (d,) in db.execute(select(Inspection.duration_s).where(
                Inspection.vin.like("WBENCH%"), Inspection.duration_s.is_not(None)))]
    finally:
        stack.close()
    span = max(stored_at) - t_first if stored_at else float("nan")
    return {
        "stack": "embedded (SQLite + filesystem broker)" if embedded else "Redis + PostgreSQL",
        "workers": workers, "in_flight": in_flight, "cars": cars,
        "submitted": submitted, "stored": counts["stored"], "duplicated": counts["duplicated"],
        "p50_s": statistics.median(latencies) if latencies else None,
        "p95_s": percentile(latencies, 0.95) if latencies else None,
        "max_s": max(latencies) if latencies else None,
        "throughput_cars_per_s": len(stored_at) / span if stored_at else None,
        "worker_median_s": statistics.median(worker_s) if worker_s else None,
        "cpu_count": os.cpu_count(),
    }


def stored_counts(sessions, vin_prefix: str) -> dict[str, int]:
    """Cars (VINs) with a stored result, measured or rejected; and records beyond one per car: a
    second inspection of a VIN, a second result for a wheel of an inspection."""
    mine = Inspection.vin.like(f"{vin_prefix}%")
    with sessions() as db:
        stored = db.scalar(select(func.count(func.distinct(Inspection.vin))).where(mine, Inspection.status != "queued"))
        rows = db.scalar(select(func.count()).select_from(Inspection).where(mine))
        vins = db.scalar(select(func.count(func.distinct(Inspection.vin))).where(mine))
        per_wheel = (select(func.count().label("n")).select_from(WheelResult)
                     .join(Inspection, Inspection.id == WheelResult.inspection_id).where(mine)
                     .group_by(WheelResult.inspection_id, WheelResult.position).subquery())
        extra_wheels = int(db.scalar(select(func.coalesce(func.sum(per_wheel.c.n - 1), 0))))
    return {"stored": stored, "duplicated": (rows - vins) + extra_wheels}


def warm_up(url: str, key: str, line_cars, sessions, workers: int) -> None:
    """One car per worker first, so that per-process caches (prepared cameras) do not count."""
    with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=60) as client:
        ids = [post_car(client, line_cars[i % len(line_cars)], "TWIN-1", f"WARMUP{i:011d}")["id"]
               for i in range(2 * workers)]
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        with sessions() as db:
            if db.scalar(select(func.count()).select_from(Inspection).where(
                    Inspection.id.in_(ids), Inspection.status != "queued")) == len(ids):
                return
        time.sleep(0.1)
    raise RuntimeError("warm-up cars were not measured")


def _drive(url: str, key: str, line_cars, cars: int, in_flight: int, sessions):
    """Closed loop: keep `in_flight` cars outstanding; a car's latency runs from the start of its POST
    to the moment a reader of the database sees its result stored."""
    latencies, stored_at = [], []
    outstanding: dict[str, float] = {}
    submitted = 0
    t_first = None
    with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {key}"}, timeout=60) as client:
        while submitted < cars or outstanding:
            while submitted < cars and len(outstanding) < in_flight:
                t0 = time.monotonic()
                t_first = t_first if t_first is not None else t0
                car = line_cars[submitted % len(line_cars)]
                vin = f"WBENCH{submitted:011d}"
                answer = post_car(client, car, "TWIN-1", vin, f"bench-{vin}", datetime.now(UTC))
                outstanding[answer["id"]] = t0
                submitted += 1
            with sessions() as db:
                done = [i for (i,) in db.execute(select(Inspection.id).where(
                    Inspection.id.in_(list(outstanding)), Inspection.status != "queued"))]
            now = time.monotonic()
            for inspection_id in done:
                latencies.append(now - outstanding.pop(inspection_id))
                stored_at.append(now)
            if not done:
                time.sleep(POLL_S)
    return latencies, stored_at, submitted, t_first


def format_service(report: dict) -> str:
    return (f"{report['stack']}, {report['workers']} worker(s), {report['in_flight']} car(s) in flight, "
            f"{report['cars']} cars on {report['cpu_count']} cores\n"
            f"  submit -> stored: p50 {report['p50_s']:.3f} s, p95 {report['p95_s']:.3f} s, max {report['max_s']:.3f} s\n"
            f"  throughput {report['throughput_cars_per_s']:.2f} cars/s; submitted {report['submitted']}, "
            f"stored {report['stored']}, duplicated {report['duplicated']}; "
            f"worker time per car (median) {report['worker_median_s']:.3f} s")
