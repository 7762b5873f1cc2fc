"""Alembic environment: the URL comes from the caller (backend.migrate) or WHEELARCH_DATABASE_URL."""

from alembic import context

from backend import models  # noqa: F401  (registers the tables on Base.metadata)
from backend.db import Base, make_engine
from backend.settings import Settings

config = context.config
url = config.get_main_option("sqlalchemy.url") or Settings().sqlalchemy_url


def run_migrations_offline() -> None:
    context.configure(url=url, target_metadata=Base.metadata, literal_binds=True, render_as_batch=True)
    with context.begin_transaction():
        context.run_migrations()


def run_migrations_online() -> None:
    engine = make_engine(url)
    with engine.connect() as connection:
        sqlite = connection.dialect.name == "sqlite"
        if sqlite:
            # batch mode copies a table and drops the old one; with foreign keys enforced, that drop
            # deletes every row that refers to it (ON DELETE CASCADE). SQLite's own procedure for
            # altering a table turns them off first, and checks them after (below).
            connection.exec_driver_sql("PRAGMA foreign_keys=OFF")
            connection.commit()
        # batch mode: SQLite can only alter tables by copying them
        context.configure(connection=connection, target_metadata=Base.metadata, render_as_batch=True)
        with context.begin_transaction():
            context.run_migrations()
            if sqlite:
                broken = connection.exec_driver_sql("PRAGMA foreign_key_check").all()
                if broken:
                    raise RuntimeError(f"the migration left rows whose references are broken: {broken[:5]}")
    engine.dispose()


if context.is_offline_mode():
    run_migrations_offline()
else:
    run_migrations_online()
