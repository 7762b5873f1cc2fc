"""Fixtures for the service tests: a PostgreSQL database and Redis queues of this test session only.

The database is created under a unique name and dropped at the end; queue names carry a unique
prefix, and their Redis keys are deleted at the end. Frames are the twin's (tests/conftest.py).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import uuid
from datetime import UTC, datetime
from pathlib import Path

import psycopg
import pytest

from backend.settings import Settings
from bench.stack import PG_ADMIN, REDIS_URL, REPO, free_port


def create_database(prefix: str = "wheelarch_test") -> tuple[str, str]:
    name = f"{prefix}_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(PG_ADMIN, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    base = PG_ADMIN.rsplit("/", 1)[0].replace("postgresql://", "postgresql+psycopg://", 1)
    return name, f"{base}/{name}"


def drop_database(name: str) -> None:
    with psycopg.connect(PG_ADMIN, autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def delete_queues(settings: Settings) -> None:
    import redis

    client = redis.Redis.from_url(settings.broker_url)
    for pattern in (f"{settings.queue_prefix}*", f"*{settings.queue_prefix}*"):
        keys = list(client.scan_iter(pattern))
        if keys:
            client.delete(*keys)


@pytest.fixture(scope="session")
def pg_database():
    name, url = create_database()
    yield url
    drop_database(name)


@pytest.fixture(scope="session")
def service_settings(pg_database, tmp_path_factory) -> Settings:
    settings = Settings(data_dir=tmp_path_factory.mktemp("service"), database_url=pg_database, broker_url=REDIS_URL,
                        queue_prefix=f"wheelarch-test-{uuid.uuid4().hex[:8]}", webhook_backoff_s=0.2,
                        webhook_max_attempts=4, max_upload_bytes=24 * 1024 * 1024)
    prepare_database(settings)
    yield settings
    delete_queues(settings)


def prepare_database(settings: Settings) -> dict:
    """Migrate and seed the settings' database; the credentials (also in its data_dir)."""
    from backend.db import make_engine, make_sessionmaker
    from backend.migrate import upgrade
    from backend.seed import read_credentials, save_credentials, seed_twin

    upgrade(settings.sqlalchemy_url)
    engine = make_engine(settings.sqlalchemy_url)
    with make_sessionmaker(engine)() as db:
        save_credentials(settings.data_dir, seed_twin(db))
    engine.dispose()
    return read_credentials(settings.data_dir)


@pytest.fixture(scope="session")
def service_app(service_settings):
    from backend.app import create_app

    app = create_app(service_settings)
    yield app
    app.state.engine.dispose()


@pytest.fixture(scope="session")
def client(service_app):
    from fastapi.testclient import TestClient

    with TestClient(service_app) as c:
        yield c


def bearer(token: str) -> dict:
    return {"Authorization": f"Bearer {token}"}


@pytest.fixture(scope="session")
def tokens(client, service_settings) -> dict[str, str]:
    """A token per role: admin by login, the others made through the API as an admin would."""
    from backend.seed import read_credentials

    creds = read_credentials(service_settings.data_dir)
    resp = client.post("/api/v1/auth/login", json=creds["admin"])
    assert resp.status_code == 200, resp.text
    out = {"admin": resp.json()["token"], "station": creds["line_key"]}
    admin = bearer(out["admin"])
    for role in ("viewer", "engineer"):
        r = client.post("/api/v1/users", json={"username": f"{role}-1", "password": f"{role}-password-1", "role": role},
                        headers=admin)
        assert r.status_code == 201, r.text
        r = client.post("/api/v1/auth/login", json={"username": f"{role}-1", "password": f"{role}-password-1"})
        out[role] = r.json()["token"]
    r = client.post("/api/v1/api-keys", json={"name": "mes-1", "role": "mes"}, headers=admin)
    out["mes"] = r.json()["key"]
    return out


@pytest.fixture(scope="session")
def twin_car(field_set):
    """Four frames of one model-A twin car, with their ground truth."""
    truth_path, lines = field_set
    car = {ln["camera"]: ln for ln in lines if ln["model"] == "A"}
    assert set(car) == {"FL", "FR", "RL", "RR"}
    return {pos: (truth_path.parent / ln["image"], ln) for pos, ln in car.items()}


def car_form(twin_car, vin: str = "WTWINTEST0000001", model: str = "A", station: str = "TWIN-1",
             captured_at: str | None = None, positions=("FL", "FR", "RL", "RR")) -> tuple[dict, list]:
    data = {"vin": vin, "model": model, "station": station,
            "captured_at": captured_at or datetime.now(UTC).isoformat()}
    files = []
    for pos in positions:
        path = twin_car[pos][0]
        files.append((pos, (path.name, path.read_bytes(), "image/png" if path.suffix == ".png" else "image/jpeg")))
    return data, files


def wait_for(predicate, timeout_s: float = 120.0, every_s: float = 0.2, what: str = "condition"):
    """Poll until predicate() returns something truthy (a deadline for a hung worker, not a timing test)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(every_s)
    raise AssertionError(f"timed out waiting for {what}")


def service_env(settings: Settings) -> dict[str, str]:
    env = {**os.environ, "WHEELARCH_DATA_DIR": str(settings.data_dir), "WHEELARCH_BROKER_URL": settings.broker_url,
           "WHEELARCH_QUEUE_PREFIX": settings.queue_prefix,
           "WHEELARCH_WEBHOOK_BACKOFF_S": str(settings.webhook_backoff_s)}
    if settings.database_url:
        env["WHEELARCH_DATABASE_URL"] = settings.database_url
    return env


def start_worker(settings: Settings, log_path: Path) -> subprocess.Popen:
    log = open(log_path, "wb")
    return subprocess.Popen([sys.executable, "-m", "wheelarch.cli", "worker", "--loglevel", "INFO"],
                            env=service_env(settings), cwd=REPO, stdout=log, stderr=subprocess.STDOUT)


def stop_process(proc: subprocess.Popen) -> int:
    proc.terminate()
    try:
        return proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait()




def start_api(settings: Settings, log_path: Path, env: dict[str, str] | None = None) -> tuple[subprocess.Popen, str]:
    """A real `wheelarch serve` on a free port (what browsers and streaming clients need); waits until ready."""
    import httpx

    port = free_port()
    log = open(log_path, "wb")
    proc = subprocess.Popen([sys.executable, "-m", "wheelarch.cli", "serve", "--port", str(port)],
                            env={**service_env(settings), **(env or {})}, cwd=REPO, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"

    def ready():
        if proc.poll() is not None:
            raise AssertionError(f"the API exited: {log_path.read_text()[-2000:]}")
        try:
            return httpx.get(f"{url}/healthz", timeout=2).status_code == 200
        except httpx.HTTPError:
            return False

    wait_for(ready, timeout_s=60, what="the API to start")
    return proc, url


@pytest.fixture(scope="session")
def api_server(service_settings, tmp_path_factory):
    """The service API as its own process on the session's PostgreSQL database: its URL."""
    proc, url = start_api(service_settings, tmp_path_factory.mktemp("api") / "api.log")
    yield url
    stop_process(proc)
