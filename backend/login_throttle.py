"""Login throttling: failed logins per key (a username, an address) within a sliding window, kept
in the database so that every API process, and a restarted one, counts the same failures."""

from __future__ import annotations

import time
from collections.abc import Callable

from sqlalchemy import delete, select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import sessionmaker

from backend.models import LoginFailure


class LoginThrottle:
    """`limit` failures of a key within window_s lock it for lockout_s, doubling with each further
    lockout until a login succeeds (capped at max_lockout_s).

    A key's row is forgotten once it has had no failure for max(window_s, max_lockout_s) and holds
    no lock, so a spray of random usernames leaves rows for that long only. On PostgreSQL the row
    is locked while it is counted (SELECT ... FOR UPDATE); SQLite serialises the writes."""

    def __init__(self, sessions: sessionmaker, window_s: float, lockout_s: float, max_lockout_s: float = 3600.0,
                 clock: Callable[[], float] = time.time):
        # wall-clock epoch seconds: the rows are shared between processes, where monotonic clocks differ
        self.sessions, self.clock = sessions, clock
        self.window_s, self.lockout_s, self.max_lockout_s = window_s, lockout_s, max_lockout_s

    def retry_after(self, keys: list[str]) -> float | None:
        """Seconds until the latest lock among these keys ends, or None when none is locked."""
        now = self.clock()
        with self.sessions() as db:
            until = db.scalars(select(LoginFailure.locked_until).where(LoginFailure.key.in_(keys))).all()
        left = [u - now for u in until if u > now]
        return max(left) if left else None

    def failed(self, key: str, limit: int) -> bool:
        """Count a failure; True when it locks the key."""
        try:
            return self._count_failure(key, limit)
        except IntegrityError:
            # a concurrent first failure of this key inserted its row: count on that row
            return self._count_failure(key, limit)

    def _count_failure(self, key: str, limit: int) -> bool:
        now = self.clock()
        forget_before = now - max(self.window_s, self.max_lockout_s)
        with self.sessions() as db, db.begin():
            db.execute(delete(LoginFailure).where(LoginFailure.seen_at < forget_before,
                                                  LoginFailure.locked_until < now))
            row = db.scalars(select(LoginFailure).where(LoginFailure.key == key).with_for_update()).first()
            if row is None:
                row = LoginFailure(key=key, failures=[], locked_until=0.0, lockouts=0, seen_at=now)
                db.add(row)
            failures = [t for t in row.failures if t > now - self.window_s] + [now]
            locked = len(failures) >= limit
            if locked:
                row.lockouts += 1
                row.locked_until = now + min(self.lockout_s * 2 ** (row.lockouts - 1), self.max_lockout_s)
                failures = []
            row.failures, row.seen_at = failures, now
        return locked

    def succeeded(self, key: str) -> None:
        with self.sessions() as db, db.begin():
            db.execute(delete(LoginFailure).where(LoginFailure.key == key))
