"""Idempotency keys unique per station: another station's key is never a replay, and two
stations' agents may make the same key.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-22
"""
from alembic import op
import sqlalchemy as sa


revision = '0006'
down_revision = '0005'
branch_labels = None
depends_on = None

# 0001 left the key's unique constraint unnamed: SQLite then reflects it without a name, and batch
# mode needs one to drop it (PostgreSQL named it inspections_idempotency_key_key itself)
_UNNAMED = {"uq": "uq_%(table_name)s_%(column_0_name)s"}


def _key_constraint_name() -> str:
    for uq in sa.inspect(op.get_bind()).get_unique_constraints('inspections'):
        if uq['column_names'] == ['idempotency_key']:
            return uq['name'] or 'uq_inspections_idempotency_key'
    raise RuntimeError("inspections has no unique constraint on idempotency_key to replace")


def upgrade() -> None:
    name = _key_constraint_name()
    with op.batch_alter_table('inspections', schema=None, naming_convention=_UNNAMED) as batch_op:
        batch_op.drop_constraint(name, type_='unique')
        batch_op.create_unique_constraint('uq_inspections_station_idempotency_key', ['station_id', 'idempotency_key'])


def downgrade() -> None:
    # fails where two stations used one key: those rows cannot be told apart under 0005's rule
    with op.batch_alter_table('inspections', schema=None) as batch_op:
        batch_op.drop_constraint('uq_inspections_station_idempotency_key', type_='unique')
        batch_op.create_unique_constraint('inspections_idempotency_key_key', ['idempotency_key'])
