"""Schemathesis against the OpenAPI schema, on an API with a database of its own (the generated
requests revoke keys and retire recipes at random): no request may get a server error.

Beyond what the schema allows by itself, every time (format date-time) is drawn across the whole
calendar with any offset, year 1 and 9999 at their edges included, and every operation is also
fuzzed with values that break its schema (Schemathesis's negative mode: integers past their
bounds, 2**63 and more, wrong types)."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, settings
from hypothesis import strategies as st
from hypothesis.errors import Unsatisfiable
from schemathesis import GenerationMode

from backend.settings import Settings
from bench.stack import REDIS_URL, create_database, delete_queues, drop_database, prepare_database

EXAMPLES_PER_OPERATION = {GenerationMode.POSITIVE: 25, GenerationMode.NEGATIVE: 15}  # about 2 min here

# the calendar's ends, shifted past them by an offset, and times that are not times at all
EDGE_TIMES = ["0001-01-01T00:00:00+14:00", "0001-01-01T00:00:00-23:59", "0001-01-01T00:00:00Z",
              "9999-12-31T23:59:59.999999-23:59", "9999-12-31T23:59:59+00:00", "9999-12-31T23:59:59+14:00",
              "2026-02-29T08:00:00Z", "2026-12-17T24:00:00Z", "1969-12-31T23:59:59.999999+00:00"]
ANY_TIME = st.builds(
    lambda when, offset: when.replace(tzinfo=timezone(offset)).isoformat(),
    st.datetimes(min_value=datetime(1, 1, 1), max_value=datetime(9999, 12, 31, 23, 59, 59, 999999)),
    st.timedeltas(min_value=timedelta(hours=-23, minutes=-59), max_value=timedelta(hours=23, minutes=59)))
EXTREME_INTEGER = 2**63


def _extremes(value) -> tuple[bool, bool]:
    """(holds an integer of 2**63 or more in size, holds a time in year 1 or 9999) anywhere in value."""
    if isinstance(value, bool):
        return False, False
    if isinstance(value, int):
        return abs(value) >= EXTREME_INTEGER, False
    if isinstance(value, str):
        return False, value.startswith(("0001-", "9999-"))
    items = value.values() if isinstance(value, dict) else value if isinstance(value, list | tuple) else ()
    found = [_extremes(v) for v in items]
    return any(f[0] for f in found), any(f[1] for f in found)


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

    schemathesis.openapi.format("date-time", st.one_of(st.sampled_from(EDGE_TIMES), ANY_TIME))
    schema = schemathesis.openapi.from_asgi("/openapi.json", fuzzed_app)
    server_errors, calls, operations = [], [0], 0
    sent_extreme = {"integer": 0, "time": 0}
    nothing_to_break = 0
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

            def fuzz(case):
                calls[0] += 1
                big, edge = _extremes([case.path_parameters, case.query, case.body])
                sent_extreme["integer"] += big
                sent_extreme["time"] += edge
                try:
                    response = case.call(headers=headers)  # fuzz() runs in this iteration  # noqa: B023
                except Exception as exc:  # the test client re-raises what the app did not handle (a 500)  # noqa: BLE001
                    server_errors.append(f"{case.method} {case.formatted_path}: {exc.__class__.__name__}: {exc}"[:400])
                    return
                statuses.append(response.status_code)  # noqa: B023
                if response.status_code >= 500:
                    server_errors.append(f"{case.method} {case.formatted_path} -> {response.status_code}: "
                                         f"{response.text[:200]}")

            for mode, examples in EXAMPLES_PER_OPERATION.items():
                run = settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                               suppress_health_check=list(HealthCheck), phases=[Phase.explicit, Phase.generate])
                try:
                    run(given(case=operation.as_strategy(generation_mode=mode))(lambda case: fuzz(case)))()
                except Unsatisfiable:
                    if mode is not GenerationMode.NEGATIVE:
                        raise
                    nothing_to_break += 1  # no parameter and no body: nothing to send against the schema
            name = f"{operation.method.upper()} {operation.path}"
            if statuses and all(code == 401 for code in statuses) and name not in REFUSES_EVERY_FUZZED_CASE:
                never_past_login.append(name)
    print(f"schemathesis: {operations} operations, {calls[0]} requests ({sent_extreme['integer']} with an "
          f"integer of 2**63 or more, {sent_extreme['time']} with a time in year 1 or 9999; "
          f"{nothing_to_break} operations with nothing to send against the schema), "
          f"{len(server_errors)} server errors")
    assert operations > 30 and calls[0] > 30 * operations
    assert sent_extreme["integer"] >= 10 and sent_extreme["time"] >= 50, sent_extreme
    assert not never_past_login, f"every request stopped at the login check: {never_past_login}"
    assert not server_errors, "\n".join(server_errors[:20])
