"""`line simulate`: stations TWIN-1..N, each an agent with the twin as its cameras, cars at JPH."""

from __future__ import annotations

import httpx
from sqlalchemy import func, select

from backend.line import ensure_stations, simulate
from backend.models import Inspection
from bench.stack import ServiceStack


def test_two_stations_post_twin_cars_through_their_agents(tmp_path):
    stack = ServiceStack()  # its own database and queues; no worker: the cars stay queued
    try:
        stack.prepare()
        stack.start_api()
        with httpx.Client(base_url=stack.url, timeout=30) as client:
            token = client.post("/api/v1/auth/login", json=stack.creds["admin"]).json()["token"]
            client.headers["Authorization"] = f"Bearer {token}"
            keys = ensure_stations(client, 2, stack.creds["line_key"])
        assert set(keys) == {"TWIN-1", "TWIN-2"}
        report = simulate(stack.url, keys, jph=1800, duration_s=5.0, spool_root=tmp_path, bad_fraction=0.5,
                          drain_s=60, echo=lambda m: None)
        # cars due at 0, 2, 4 s (TWIN-1) and 1, 3 s (TWIN-2) within 5 s, however slow the machine
        assert {s: st["triggered"] for s, st in report["stations"].items()} == {"TWIN-1": 3, "TWIN-2": 2}
        assert report["sent"] == report["triggered"] == 5 and report["spooled"] == 0
        with stack.sessions() as db:
            per_station = {s: n for s, n in db.execute(select(Inspection.station_id, func.count()).group_by(Inspection.station_id))}
            models = set(db.scalars(select(Inspection.model_code)))
        assert per_station == {s: report["stations"][s]["sent"] for s in keys}
        assert models <= set("ABCDEFG")
    finally:
        stack.close()
