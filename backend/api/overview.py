"""Management overview: Cpk and NOK rate per vehicle model x wheel position, and the line's jobs per
hour and cycle times, over a time window (default the last 24 hours)."""

from __future__ import annotations

from datetime import datetime, timedelta
from typing import Annotated

import numpy as np
from fastapi import APIRouter, Depends, Query
from sqlalchemy import func, select
from sqlalchemy.orm import Session

from backend.api.deps import ISO_TIME, allow, get_db, time_window
from backend.catalog import current_recipes
from backend.db import utcnow
from backend.errors import APIError
from backend.models import Inspection, WheelResult
from backend.principal import Principal
from backend.results import iso
from backend.security import READ
from backend.spc_store import epoch_us, individuals_capability, load_series, series_selection
from workers.vision.config import POSITIONS
from workers.vision.conformance import CAR_VERDICTS, WHEEL_VERDICTS

router = APIRouter(prefix="/api/v1", tags=["spc"])

HOUR_US = 3_600_000_000


def _cell(db: Session, model: str, position: str, station: str | None, from_, to) -> dict:
    """One heatmap cell: wheel counts by verdict (one index range scan) and the I-MR capability."""
    q = select(WheelResult.status, WheelResult.verdict, func.count()).where(
        WheelResult.model_code == model, WheelResult.position == position)
    if station:
        q = q.join(Inspection, Inspection.id == WheelResult.inspection_id)
    counts = {(status, verdict): n for status, verdict, n in
              db.execute(series_selection(q, station, from_, to).order_by(None).group_by(WheelResult.status,
                                                                                  WheelResult.verdict))}
    ok, nok, not_decidable = (counts.get(("ok", verdict), 0) for verdict in WHEEL_VERDICTS)
    measured = ok + nok + not_decidable
    rejected = sum(n for (status, _), n in counts.items() if status != "ok")
    cell = {"model": model, "position": position, "wheels": measured + rejected, "ok": ok, "nok": nok,
            "not_decidable": not_decidable, "rejected": rejected, "nok_rate": nok / measured if measured else None,
            "cpk": None, "ppk": None, "mean": None}
    series = load_series(db, model, position, station, from_, to)
    cap = individuals_capability(db, model, position, station, series) if len(series.values) >= 2 else None
    if cap is not None:
        cell.update(cpk=cap["cpk"]["value"], ppk=cap["ppk"]["value"], mean=cap["center"])
    return cell


def _median(values: np.ndarray) -> float | None:
    """Median of the known values (NaN: not measured yet, or the first car's gap)."""
    known = values[~np.isnan(values)]
    return float(np.median(known)) if len(known) else None


def _line(db: Session, station: str | None, from_, to) -> tuple[dict, list[dict]]:
    """Cars by outcome, and per clock hour of capture: cars (= JPH), median cycle time (capture to
    stored verdict), median measuring time and median gap between consecutive cars."""
    window = [Inspection.captured_at >= from_, Inspection.captured_at < to]
    if station:
        window.append(Inspection.station_id == station)
    outcome = {"cars": 0, **{verdict: 0 for verdict in CAR_VERDICTS}, "failed": 0, "queued": 0}
    for status, verdict, n in db.execute(select(Inspection.status, Inspection.verdict, func.count())
                                         .where(*window).group_by(Inspection.status, Inspection.verdict)):
        outcome[verdict if status == "done" and verdict else status] += n
        outcome["cars"] += n
    done = sum(outcome[verdict] for verdict in CAR_VERDICTS)
    outcome["nok_rate"] = outcome["NOK"] / done if done else None
    # per car three numbers in capture order, -1 where not measured yet; the driver's tuples into
    # numpy (Row objects and Python loops cost half a second for 10^5 cars)
    q = select(epoch_us(Inspection.captured_at), func.coalesce(epoch_us(Inspection.completed_at), -1),
               func.coalesce(Inspection.duration_s, -1.0)).where(*window).order_by(Inspection.captured_at,
                                                                                   Inspection.id)
    rows = db.connection().execute(q).cursor.fetchall()
    if not rows:
        return {**outcome, "jph": None, "cycle_s_median": None}, []
    captured, completed, measuring = np.array(rows, dtype=np.float64).T  # microseconds: exact below 2^53
    cycle = np.where(completed >= 0, (completed - captured) / 1e6, np.nan)
    measuring = np.where(measuring >= 0, measuring, np.nan)
    gaps = np.concatenate([[np.nan], np.diff(captured) / 1e6])
    hours, starts = np.unique(captured // HOUR_US, return_index=True)  # capture order: each hour is one run
    ends = np.append(starts[1:], len(captured))
    trend = [{"hour": iso(_hour_start(int(hour))), "cars": int(b - a), "cycle_s_median": _median(cycle[a:b]),
              "measuring_s_median": _median(measuring[a:b]), "gap_s_median": _median(gaps[a:b])}
             for hour, a, b in zip(hours, starts, ends)]
    span_h = (captured[-1] - captured[0]) / HOUR_US
    # the rate while the line ran: cars between the first and the last capture
    outcome["jph"] = (len(rows) - 1) / span_h if span_h > 0 else None
    outcome["cycle_s_median"] = _median(cycle)
    return outcome, trend


def _hour_start(hour: int) -> datetime:
    return datetime(1970, 1, 1) + timedelta(hours=hour)


@router.get("/overview", summary="Cpk and NOK rate per model x position; JPH and cycle-time trend")
def overview(_: Annotated[Principal, Depends(allow(READ))], db: Annotated[Session, Depends(get_db)],
             from_: Annotated[str | None, Query(alias="from", description="default: 24 h before `to`", json_schema_extra=ISO_TIME)] = None,
             to: Annotated[str | None, Query(description="default: now (ISO 8601)", json_schema_extra=ISO_TIME)] = None,
             station: str | None = None):
    """Cells are computed as the SPC page computes its I-MR capability for the same selection
    (measured in the window; the frozen baseline's limits where there is one), so a cell's Cpk
    equals the SPC page's, against the process specification. Wheels count by verdict (OK, NOK,
    NotDecidable); NOK rate = NOK wheels / measured wheels; rejected wheels are counted apart.
    Cars count by verdict (OK, NOK, NotDecidable, INCOMPLETE), failed and queued. Hours are UTC
    clock hours of capture; `cars` of an hour is its JPH."""
    start, end = time_window(from_, to)
    end = end or utcnow()
    start = start or end - timedelta(hours=24)
    if start >= end:
        raise APIError(422, "invalid_field", "from must be before to", "from")
    # the recipes, and models of cars captured in the window whose recipe has gone since
    candidates = {r.code for r in current_recipes(db)} | set(db.scalars(select(Inspection.model_code).distinct().where(
        Inspection.captured_at >= start, Inspection.captured_at < end)))
    by_model = {m: [_cell(db, m, p, station, start, end) for p in POSITIONS] for m in sorted(candidates)}
    models = [m for m, cells in by_model.items() if any(c["wheels"] for c in cells)]
    cells = [c for m in models for c in by_model[m]]
    cars, trend = _line(db, station, start, end)
    return {"from": iso(start), "to": iso(end), "station": station, "models": models, "positions": list(POSITIONS),
            "cells": cells, "cars": cars, "trend": trend}
