"""Schemathesis against the OpenAPI schema, on an API with a database of its own (the generated
requests revoke keys and retire recipes at random): no request may get a server error."""

from __future__ import annotations

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, settings

from backend.settings import Settings
from bench.stack import REDIS_URL, create_database, delete_queues, drop_database, prepare_database

EXAMPLES_PER_OPERATION = 25  # bounds the run: ~45 operations, about a minute on this machine


@pytest.fixture(scope="module")
def fuzzed_app(tmp_path_factory):
    import uuid

    from backend.app import create_app

    name, url = create_database("wheelarch_fuzz")
    settings = Settings(data_dir=tmp_path_factory.mktemp("fuzz"), database_url=url, broker_url=REDIS_URL,
                        queue_prefix=f"wheelarch-fuzz-{uuid.uuid4().hex[:8]}", max_upload_bytes=8 * 1024 * 1024)
    app = create_app(settings)
    app.state.fuzz_admin = prepare_database(settings)["admin"]
    yield app
    app.state.engine.dispose()
    delete_queues(settings)
    drop_database(name)


# the live stream answers until its token is revoked: a fuzzed call would never end (the stream
# is tested in tests/test_api_dashboard.py)
NOT_FUZZED = {("GET", "/api/v1/events/stream")}
# answers 401 to wrong credentials, which is all the fuzzer can send
REFUSES_EVERY_FUZZED_CASE = {"POST /api/v1/auth/login"}


def test_no_request_gets_a_server_error(fuzzed_app):
    from fastapi.testclient import TestClient
    from hypothesis import given

    schema = schemathesis.openapi.from_asgi("/openapi.json", fuzzed_app)
    server_errors, calls, operations = [], [0], 0
    never_past_login = []
    with TestClient(fuzzed_app) as client:
        for result in schema.get_all_operations():
            operation = result.ok()
            if (operation.method.upper(), operation.path) in NOT_FUZZED:
                continue
            operations += 1
            # a session of its own per operation: a fuzzed logout or key deletion revokes it, and
            # every later request would stop at the login check
            token = client.post("/api/v1/auth/login", json=fuzzed_app.state.fuzz_admin).json()["token"]
            headers = {"Authorization": f"Bearer {token}"}
            statuses = []

            @given(case=operation.as_strategy())
            @settings(max_examples=EXAMPLES_PER_OPERATION, deadline=None, derandomize=True, database=None,
                      suppress_health_check=list(HealthCheck), phases=[Phase.explicit, Phase.generate])
            def fuzz(case):
                calls[0] += 1
                try:
                    response = case.call(headers=headers)  # fuzz() runs in this iteration  # noqa: B023
                except Exception as exc:  # the test client re-raises what the app did not handle (a 500)  # noqa: BLE001
                    server_errors.append(f"{case.method} {case.formatted_path}: {exc.__class__.__name__}: {exc}"[:400])
                    return
                statuses.append(response.status_code)  # noqa: B023
                if response.status_code >= 500:
                    server_errors.append(f"{case.method} {case.formatted_path} -> {response.status_code}: "
                                         f"{response.text[:200]}")

            fuzz()
            name = f"{operation.method.upper()} {operation.path}"
            if statuses and all(code == 401 for code in statuses) and name not in REFUSES_EVERY_FUZZED_CASE:
                never_past_login.append(name)
    print(f"schemathesis: {operations} operations, {calls[0]} requests, {len(server_errors)} server errors")
    assert operations > 30 and calls[0] > 20 * operations
    assert not never_past_login, f"every request stopped at the login check: {never_past_login}"
    assert not server_errors, "\n".join(server_errors[:20])
