"""`wheelarch bench faults`: the service hit by the failures of three shifts, and what it kept.

One stack of its own on loopback: a private PostgreSQL cluster and a private Redis (restarted
here without touching the machine's shared ones), the API and a worker as processes, a capture
agent with the twin as its cameras and a spool, and a webhook receiver standing in for the MES.
Per fault a burst of cars goes through the agent while the fault strikes:

- kill9_worker: SIGKILL to the worker and its pool while it measures (a message is unacknowledged
  in Redis), a new worker started;
- restart_redis: Redis killed and started again empty (no persistence: every queued message lost);
- restart_postgres: fast shutdown (every connection dropped) and start;
- restart_api: the API killed (SIGKILL) while the agent posts, and started again;
- stop_api: the API stopped for api_stop_s while cars keep coming (the agent spools them), then
  started; the agent replays in capture order.

Then it waits for every car and counts: submitted (cars the agent captured), stored (cars with a
stored result), duplicated (a second inspection of a car, a second result of a wheel, a second
webhook message of an inspection), webhooks (inspections the receiver got), resent (the same
webhook message posted again: a worker killed after its POST and before it recorded the answer
leaves the delivery pending, so it is sent again with the same webhook-id, which Standard Webhooks
receivers drop; at-least-once is all HTTP allows there) and requeued (cars whose message the
sweeper sent again: lost with the worker or the broker, or waiting behind others longer than
lost_after_s; a repeat must not count twice). Nothing is asserted here.
"""

from __future__ import annotations

import random
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import httpx
from sqlalchemy import select

from backend.capture.agent import Agent
from backend.capture.sources import Trigger, TwinSource
from backend.capture.spool import Spool
from backend.models import Inspection
from bench.service import stored_counts
from bench.stack import PrivatePostgres, PrivateRedis, ServiceStack, wait_for
from bench.webhook_receiver import Receiver
from sim.camera import TwinCamera
from sim.catalog import MODELS
from workers.vision.config import POSITIONS

FAULTS = ("kill9_worker", "restart_redis", "restart_postgres", "restart_api", "stop_api")


@dataclass
class FaultConfig:
    cars: int = 20  # per fault
    api_stop_s: float = 60.0
    lost_after_s: float = 10.0  # the sweeper's threshold (WHEELARCH_LOST_AFTER_S) on this stack
    sweep_interval_s: float = 2.0
    settle_timeout_s: float = 300.0


def run_faults(config: FaultConfig | None = None, faults: tuple[str, ...] = FAULTS, echo=print) -> list[dict]:
    for fault in faults:
        if fault not in FAULTS:
            raise ValueError(f"unknown fault '{fault}' (one of {', '.join(FAULTS)})")
    config = config or FaultConfig()
    folder = Path(tempfile.mkdtemp(prefix="wheelarch-faults-"))
    camera = TwinCamera()
    camera.truth_path()
    redis, pg = PrivateRedis(folder / "redis"), PrivatePostgres(folder / "pg")
    stack = None
    results = []
    try:
        redis.start()
        pg.start()
        stack = ServiceStack(database_url=pg.url, broker_url=redis.url, folder=folder / "service", env={
            "WHEELARCH_LOST_AFTER_S": str(config.lost_after_s), "WHEELARCH_SWEEP_INTERVAL_S": str(config.sweep_interval_s),
            "WHEELARCH_WEBHOOK_BACKOFF_S": "0.5",
            # the receiver standing in for the MES listens on this machine's loopback
            "WHEELARCH_WEBHOOK_ALLOWED_CIDRS": '["127.0.0.0/8"]'})
        stack.start(workers=1)
        with Receiver() as receiver:
            _subscribe(stack, receiver.url)
            for n, fault in enumerate(faults):
                echo(f"fault {fault}: {config.cars} cars ...")
                result = _run_fault(fault, f"WFAULT{n}", stack, redis, pg, receiver, camera, config, folder, echo)
                echo(f"  {result}")
                results.append(result)
    finally:
        if stack is not None:
            stack.close()
        redis.stop()
        pg.stop()
        shutil.rmtree(folder, ignore_errors=True)
    return results


def _subscribe(stack: ServiceStack, url: str) -> None:
    with httpx.Client(base_url=stack.url, timeout=30) as client:
        token = client.post("/api/v1/auth/login", json=stack.creds["admin"]).raise_for_status().json()["token"]
        client.post("/api/v1/webhooks", json={"url": url}, headers={"Authorization": f"Bearer {token}"}
                    ).raise_for_status()


def _run_fault(fault, prefix, stack, redis, pg, receiver, camera, config, folder, echo) -> dict:
    rng = random.Random(prefix)
    spool = Spool(folder / f"spool-{fault}")
    agent = Agent("TWIN-1", TwinSource(camera, list(POSITIONS), seed=len(prefix)), spool, stack.url,
                  stack.creds["line_key"], echo=lambda m: None)
    agent.start()
    vins = [f"{prefix}{k:08d}" for k in range(config.cars)]
    captured: list[str] = []

    def capture(count: int, every_s: float = 0.0) -> None:
        for vin in vins[len(captured):len(captured) + count]:
            agent.capture(Trigger(vin, rng.choice(list(MODELS)), twin={"index": 0}))
            captured.append(vin)
            if every_s:
                time.sleep(every_s)

    t0 = time.monotonic()
    half = config.cars // 2
    try:
        if fault == "kill9_worker":
            capture(config.cars)
            wait_for(lambda: stored_counts(stack.sessions, prefix)["stored"] >= 1 and redis.unacked() >= 1, 120,
                     "a worker busy with a car", every_s=0.25, retry_on=(Exception,))
            stack.kill_worker(stack.workers[0])
            time.sleep(1.0)
            stack.start_worker()
        elif fault == "restart_redis":
            capture(half)
            redis.stop()
            capture(config.cars - half)  # the API cannot queue these: 503, the agent keeps them
            time.sleep(2.0)
            redis.start()
        elif fault == "restart_postgres":
            capture(half)
            pg.restart()
            capture(config.cars - half)
        elif fault == "restart_api":
            capture(half)
            wait_for(lambda: agent.stats.sent >= 1, 60, "the agent posting", every_s=0.25)
            stack.stop_api(kill=True)
            capture(config.cars - half)
            stack.start_api()
        elif fault == "stop_api":
            stack.stop_api()
            capture(config.cars, every_s=config.api_stop_s / config.cars)
            spooled_during_outage = len(spool)
            stack.start_api()
        # the database may be restarting under the check: look again
        settle = wait_for(lambda: len(spool) == 0 and stored_counts(stack.sessions, prefix)["stored"] == len(captured)
                          and len(_webhooks(receiver, prefix)[0]) == len(captured), config.settle_timeout_s, None,
                          every_s=0.25, retry_on=(Exception,))
        time.sleep(2 * config.sweep_interval_s)  # a late repeat would show now
    finally:
        agent.stop()
    counts = stored_counts(stack.sessions, prefix)
    hooks, posts = _webhooks(receiver, prefix)
    messages = sum(len(ids) for ids in hooks.values())
    result = {"fault": fault, "submitted": len(captured), "stored": counts["stored"],
              "duplicated": counts["duplicated"] + messages - len(hooks), "webhooks": len(hooks),
              "lost": len(captured) - counts["stored"], "resent": posts - messages, "settled": settle,
              "seconds": round(time.monotonic() - t0, 1), "agent_retries": agent.stats.retries,
              "agent_repeats": agent.stats.repeats, "requeued": _requeued(stack, prefix, config.lost_after_s)}
    if fault == "stop_api":
        result["spooled_during_outage"] = spooled_during_outage
        result["replayed_in_order"] = _in_capture_order(stack, captured)
    return result


def _webhooks(receiver: Receiver, prefix: str) -> tuple[dict[str, set[str]], int]:
    """Inspection id -> the webhook messages (ids) the MES got for it, and the POSTs it got (this
    fault's cars only)."""
    messages: dict[str, set[str]] = {}
    posts = 0
    for message_id, doc in receiver.messages():
        if doc["vin"].startswith(prefix):
            messages.setdefault(doc["id"], set()).add(message_id)
            posts += 1
    return messages, posts


def _requeued(stack: ServiceStack, prefix: str, lost_after_s: float) -> int:
    """Cars the sweeper queued again: queued last lost_after_s or more after they were stored."""
    with stack.sessions() as db:
        rows = db.execute(select(Inspection.submitted_at, Inspection.enqueued_at).where(
            Inspection.vin.like(f"{prefix}%"), Inspection.enqueued_at.is_not(None))).all()
    return sum((enqueued - submitted).total_seconds() >= lost_after_s for submitted, enqueued in rows)


def _in_capture_order(stack: ServiceStack, captured: list[str]) -> bool:
    with stack.sessions() as db:
        arrived = [vin for (vin,) in db.execute(select(Inspection.vin).where(Inspection.vin.in_(captured))
                                                .order_by(Inspection.submitted_at, Inspection.id))]
    return arrived == captured


def format_faults(results: list[dict]) -> str:
    lines = [(f"{'fault':<18}{'submitted':>10}{'stored':>8}{'duplicated':>11}{'webhooks':>9}{'lost':>6}"
             f"{'resent':>7}{'requeued':>9}{'seconds':>9}")]
    for r in results:
        lines.append(f"{r['fault']:<18}{r['submitted']:>10}{r['stored']:>8}{r['duplicated']:>11}{r['webhooks']:>9}"
                     f"{r['lost']:>6}{r['resent']:>7}{r['requeued']:>9}{r['seconds']:>9}")
    return "\n".join(lines)
