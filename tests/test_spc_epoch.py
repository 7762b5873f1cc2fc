"""The database computes a series' times (ms since 1970 UTC) exactly as Python does, on both engines."""

from datetime import datetime, timedelta

import pytest
from sqlalchemy import Column, DateTime, Integer, MetaData, Table, create_engine, insert, select

from backend.spc_store import epoch_us

STAMPS = [datetime(2026, 12, 16, 7, 59, 59, 999999), datetime(2026, 1, 1), datetime(2030, 6, 30, 23, 0, 0, 1),
          datetime(1999, 12, 31, 23, 59, 59, 500000)]


@pytest.mark.parametrize("engine_url", ["sqlite://", "postgresql"])
def test_epoch_microseconds_match_python(engine_url, request):
    if engine_url == "postgresql":
        engine_url = request.getfixturevalue("pg_database")
    engine = create_engine(engine_url)
    meta = MetaData()
    table = Table("epoch_check", meta, Column("id", Integer, primary_key=True), Column("at", DateTime))
    try:
        meta.create_all(engine)
        with engine.begin() as conn:
            conn.execute(insert(table), [{"id": i, "at": t} for i, t in enumerate(STAMPS)])
            got = conn.execute(select(epoch_us(table.c.at)).order_by(table.c.id)).scalars().all()
        epoch = datetime(1970, 1, 1)
        assert got == [(t - epoch) // timedelta(microseconds=1) for t in STAMPS]
    finally:
        meta.drop_all(engine)
        engine.dispose()
