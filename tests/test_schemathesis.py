"""Schemathesis against the OpenAPI schema, on an API with a database of its own (the generated
requests revoke keys and retire recipes at random): no request may get a server error."""

from __future__ import annotations

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, settings

from backend.settings import Settings
from bench.stack import REDIS_URL, create_database, delete_queues, drop_database

EXAMPLES_PER_OPERATION = 25  # bounds the run: ~45 operations, about a minute on this machine


@pytest.fixture(scope="module")
def fuzzed_app(tmp_path_factory):
    import uuid

    from backend.app import create_app
    from backend.db import make_engine, make_sessionmaker
    from backend.migrate import upgrade
    from backend.seed import seed_twin

    name, url = create_database("wheelarch_fuzz")
    settings = Settings(data_dir=tmp_path_factory.mktemp("fuzz"), database_url=url, broker_url=REDIS_URL,
                        queue_prefix=f"wheelarch-fuzz-{uuid.uuid4().hex[:8]}", max_upload_bytes=8 * 1024 * 1024)
    upgrade(settings.sqlalchemy_url)
    engine = make_engine(settings.sqlalchemy_url)
    with make_sessionmaker(engine)() as db:
        creds = seed_twin(db)
    engine.dispose()
    app = create_app(settings)
    from fastapi.testclient import TestClient

    with TestClient(app) as c:
        app.state.fuzz_token = c.post("/api/v1/auth/login", json=creds["admin"]).json()["token"]
    yield app
    app.state.engine.dispose()
    delete_queues(settings)
    drop_database(name)


def test_no_request_gets_a_server_error(fuzzed_app):
    from hypothesis import given

    schema = schemathesis.openapi.from_asgi("/openapi.json", fuzzed_app)
    headers = {"Authorization": f"Bearer {fuzzed_app.state.fuzz_token}"}
    server_errors, calls, operations = [], [0], 0
    for result in schema.get_all_operations():
        operation = result.ok()
        operations += 1

        @given(case=operation.as_strategy())
        @settings(max_examples=EXAMPLES_PER_OPERATION, deadline=None, derandomize=True, database=None,
                  suppress_health_check=list(HealthCheck), phases=[Phase.explicit, Phase.generate])
        def fuzz(case):
            calls[0] += 1
            try:
                response = case.call(headers=headers)
            except Exception as exc:  # the test client re-raises what the app did not handle (a 500)
                server_errors.append(f"{case.method} {case.formatted_path}: {exc.__class__.__name__}: {exc}"[:400])
                return
            if response.status_code >= 500:
                server_errors.append(f"{case.method} {case.formatted_path} -> {response.status_code}: "
                                     f"{response.text[:200]}")

        fuzz()
    print(f"schemathesis: {operations} operations, {calls[0]} requests, {len(server_errors)} server errors")
    assert operations > 30 and calls[0] > 20 * operations
    assert not server_errors, "\n".join(server_errors[:20])
