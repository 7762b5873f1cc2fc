import json
from pathlib import Path

import pytest

from sim.catalog import MODELS

SHARED = Path(__file__).resolve().parents[1].parent / "shared"

# Tests that start the service or its parts (PostgreSQL, Redis, API, worker or browser processes)
# beyond the fixtures of tests/service_support.py: marked `service`, which `make test-fast` leaves out.
SERVICE_MODULES = {"test_dashboard_browser", "test_faults", "test_line", "test_metrology_service", "test_migrations",
                   "test_opcua", "test_schemathesis", "test_service_e2e", "test_service_embedded",
                   "test_master_service"}


def pytest_collection_modifyitems(config, items):
    for item in items:
        if "pg_database" in getattr(item, "fixturenames", ()) or item.module.__name__.rsplit(".", 1)[-1] in SERVICE_MODULES:
            item.add_marker(pytest.mark.service)


@pytest.fixture(scope="session")
def field_set() -> tuple[Path, list[dict]]:
    """A small twin set (every camera, three models, field scenario), cached across runs."""
    from sim.dataset import render_set

    models = {code: MODELS[code] for code in ("A", "D", "F")}
    truth = render_set("field", 1, seed=424242, models=models, workers=2)
    lines = [json.loads(line) for line in truth.read_text().splitlines() if line.strip()]
    return truth, lines


# PostgreSQL, Redis and service fixtures for the inspection service tests
pytest_plugins = ("tests.service_support",)
