"""Alembic migrations: up from an empty database and back down, on PostgreSQL and on SQLite."""

from __future__ import annotations

import pytest
from sqlalchemy import create_engine, inspect

from backend.db import Base
from backend.migrate import downgrade, upgrade
from bench.stack import create_database, drop_database


@pytest.fixture(params=["postgresql", "sqlite"])
def empty_database(request, tmp_path):
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'migrate.db'}"
        return
    name, url = create_database("wheelarch_migrate")
    yield url
    drop_database(name)


def test_upgrade_from_empty_then_downgrade_to_empty(empty_database):
    upgrade(empty_database)
    engine = create_engine(empty_database)
    insp = inspect(engine)
    tables = set(insp.get_table_names())
    assert set(Base.metadata.tables) <= tables
    spc = {ix["name"]: ix["column_names"] for ix in insp.get_indexes("wheel_results")}
    assert spc["ix_wheel_results_spc"] == ["model_code", "position", "measured_at", "id"]
    vin = {ix["name"]: ix["column_names"] for ix in insp.get_indexes("inspections")}
    assert vin["ix_inspections_vin_captured"] == ["vin", "captured_at"]
    engine.dispose()
    downgrade(empty_database)
    engine = create_engine(empty_database)
    assert set(inspect(engine).get_table_names()) <= {"alembic_version"}
    engine.dispose()
    upgrade(empty_database)  # and up again, as after a rollback of a release


def test_models_and_migrations_agree(empty_database):
    """Nothing left for autogenerate to find: the migration builds exactly the tables the code uses."""
    from alembic.autogenerate import compare_metadata
    from alembic.migration import MigrationContext

    upgrade(empty_database)
    engine = create_engine(empty_database)
    with engine.connect() as conn:
        diff = compare_metadata(MigrationContext.configure(conn), Base.metadata)
    engine.dispose()
    assert diff == []
