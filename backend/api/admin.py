"""People and machines: login, users, API keys, and the audit log."""

from __future__ import annotations

import math
from datetime import timedelta
from typing import Annotated

from fastapi import APIRouter, Depends, Query, Request
from fastapi.security import HTTPAuthorizationCredentials
from pydantic import Field
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.api.deps import ROW_ID_MAX, RowId, StrictBody, allow, bearer, current_principal, get_db
from backend.audit import audit
from backend.db import utcnow
from backend.errors import APIError
from backend.login_throttle import LoginThrottle
from backend.models import ApiKey, AuditEntry, User
from backend.principal import Principal
from backend.results import iso
from backend.security import (ADMIN, CONFIGURE, MACHINE_ROLES, PEOPLE_ROLES, ROLES, USERNAME_PATTERN,
                               hash_password, new_token, password_problem, token_sha256, unknown_user_hash,
                               MAX_PASSWORD_LENGTH, verify_password)

router = APIRouter(prefix="/api/v1", tags=["access"])


class Login(StrictBody):
    username: str = Field(max_length=64)
    password: str = Field(max_length=MAX_PASSWORD_LENGTH)


class NewUser(StrictBody):
    username: str = Field(pattern=f"^{USERNAME_PATTERN.pattern}$",
                          description="letters, digits and . _ - (at most 64), starting with a letter or digit")
    password: str = Field(max_length=MAX_PASSWORD_LENGTH, description="backend/security.py password_problem")
    role: str = Field(pattern="^(" + "|".join(PEOPLE_ROLES) + ")$")


class UserChange(StrictBody):
    disabled: bool


class NewKey(StrictBody):
    name: str = Field(min_length=1, max_length=128, pattern=r"^[^\x00-\x1f\x7f]+$")
    role: str = Field(pattern="^(" + "|".join(ROLES) + ")$")
    station_id: str | None = Field(default=None, max_length=64)


def login_throttle(request: Request) -> LoginThrottle:
    state = request.app.state
    if getattr(state, "login_throttle", None) is None:
        state.login_throttle = LoginThrottle(state.sessions, state.settings.login_window_s,
                                             state.settings.login_lockout_s)
    return state.login_throttle


@router.post("/auth/login", summary="Password in, session token out",
             responses={401: {"description": "unknown user or wrong password (audited)"},
                        429: {"description": "too many failed logins for this user or address; see Retry-After"}})
def login(body: Login, request: Request, db: Annotated[Session, Depends(get_db)]):
    settings, throttle = request.app.state.settings, login_throttle(request)
    address = request.client.host if request.client else "unknown"
    user_key, address_key = f"user:{body.username.lower()}", f"address:{address}"
    wait = throttle.retry_after([user_key, address_key])
    if wait is not None:
        # refused before the password is looked at: guessing on during the lock learns nothing
        raise APIError(429, "too_many_attempts", f"too many failed logins; try again in {math.ceil(wait)} s",
                       headers={"Retry-After": str(math.ceil(wait))})
    user = db.scalars(select(User).where(User.username == body.username)).first()
    # an unknown user costs the same scrypt as a known one: the answer's time tells nothing
    matches = verify_password(body.password, user.password_hash if user is not None else unknown_user_hash())
    if user is None or user.disabled or not matches:
        reason = "unknown_user" if user is None else "disabled" if user.disabled else "wrong_password"
        audit(db, f"address:{address}", "user.login_failed", "user", body.username,
              after={"address": address, "reason": reason})
        for key, limit in ((user_key, settings.login_failures_per_user),
                           (address_key, settings.login_failures_per_address)):
            if throttle.failed(key, limit):
                audit(db, f"address:{address}", "user.login_locked", key.split(":", 1)[0], key.split(":", 1)[1],
                      after={"address": address, "retry_after_s": throttle.retry_after([key])})
        db.commit()
        raise APIError(401, "unauthorized", "unknown user or wrong password")
    throttle.succeeded(user_key)
    token = new_token("session")
    expires = utcnow() + timedelta(hours=request.app.state.settings.session_hours)
    db.add(ApiKey(name=f"session:{user.username}", kind="session", role=user.role, key_sha256=token_sha256(token),
                  prefix=token[:14], user_id=user.id, expires_at=expires))
    audit(db, f"user:{user.username}", "user.login", "user", user.username)
    db.commit()
    return {"token": token, "role": user.role, "expires_at": iso(expires)}


@router.get("/auth/me", summary="Who this token is and what it may do")
def whoami(p: Annotated[Principal, Depends(current_principal)]):
    return {"name": p.name, "role": p.role, "station_id": p.station_id, "may_configure": p.role in CONFIGURE}


@router.post("/auth/logout", status_code=204, summary="End this session (its token stops working)")
def logout(p: Annotated[Principal, Depends(current_principal)], db: Annotated[Session, Depends(get_db)],
           creds: Annotated[HTTPAuthorizationCredentials, Depends(bearer)]):
    key = db.scalars(select(ApiKey).where(ApiKey.key_sha256 == token_sha256(creds.credentials))).first()
    if key.kind != "session":
        raise APIError(422, "not_a_session", "machine keys are revoked by an admin (DELETE /api/v1/api-keys/{id})")
    key.revoked_at = utcnow()
    audit(db, p.name, "user.logout", "user", p.name.removeprefix("user:"))
    db.commit()


def create_user(db: Session, username: str, password: str, role: str, actor: str) -> User:
    if not USERNAME_PATTERN.fullmatch(username):
        raise APIError(422, "invalid_field", "a username holds letters, digits and . _ - (at most 64), starting "
                       "with a letter or digit", "username")
    problem = password_problem(password, username)
    if problem:
        raise APIError(422, "weak_password", problem, "password")
    if db.scalars(select(User).where(User.username == username)).first() is not None:
        raise APIError(409, "already_exists", f"user '{username}' exists", "username")
    user = User(username=username, password_hash=hash_password(password), role=role)
    db.add(user)
    db.flush()
    audit(db, actor, "user.create", "user", username, after={"username": username, "role": role})
    return user


def create_key(db: Session, name: str, role: str, station_id: str | None, actor: str) -> tuple[ApiKey, str]:
    if role == "station" and not station_id:
        raise APIError(422, "missing_field", "a station key needs the station it submits for", "station_id")
    token = new_token(role if role in MACHINE_ROLES else "key")
    key = ApiKey(name=name, kind="machine", role=role, key_sha256=token_sha256(token), prefix=token[:14],
                 station_id=station_id if role == "station" else None)
    db.add(key)
    db.flush()
    audit(db, actor, "api_key.create", "api_key", str(key.id), after={"name": name, "role": role, "station_id": station_id})
    return key, token


@router.get("/users")
def list_users(_: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
    return {"items": [{"id": u.id, "username": u.username, "role": u.role, "disabled": u.disabled,
                       "created_at": iso(u.created_at)} for u in db.scalars(select(User).order_by(User.id))]}


@router.post("/users", status_code=201)
def add_user(body: NewUser, p: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
    user = create_user(db, body.username, body.password, body.role, p.name)
    db.commit()
    return {"id": user.id, "username": user.username, "role": user.role}


def _user(db: Session, user_id: int) -> User:
    user = db.get(User, user_id)
    if user is None:
        raise APIError(404, "not_found", f"no user {user_id}")
    return user


def _not_oneself(p: Principal, user: User, what: str) -> None:
    if p.user_id == user.id:
        raise APIError(422, "own_account", f"an admin may not {what} their own account (ask another admin)")


def revoke_sessions(db: Session, user: User) -> int:
    """End every open session of the user; how many there were."""
    now = utcnow()
    open_ = db.scalars(select(ApiKey).where(ApiKey.user_id == user.id, ApiKey.kind == "session",
                                            ApiKey.revoked_at.is_(None))).all()
    for key in open_:
        key.revoked_at = now
    return len(open_)


@router.patch("/users/{user_id}", summary="Disable a user (their sessions end) or enable them again")
def change_user(user_id: RowId, body: UserChange, p: Annotated[Principal, Depends(allow(ADMIN))],
                db: Annotated[Session, Depends(get_db)]):
    user = _user(db, user_id)
    _not_oneself(p, user, "disable")
    if user.disabled != body.disabled:
        user.disabled = body.disabled
        ended = revoke_sessions(db, user) if body.disabled else 0
        audit(db, p.name, "user.disable" if body.disabled else "user.enable", "user", user.username,
              before={"disabled": not body.disabled}, after={"disabled": body.disabled, "sessions_ended": ended})
        db.commit()
    return {"id": user.id, "username": user.username, "role": user.role, "disabled": user.disabled}


@router.delete("/users/{user_id}", status_code=204, summary="Delete a user and their sessions (the audit log keeps "
                                                             "their name)")
def delete_user(user_id: RowId, p: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
    user = _user(db, user_id)
    _not_oneself(p, user, "delete")
    for key in db.scalars(select(ApiKey).where(ApiKey.user_id == user.id)).all():
        db.delete(key)  # session tokens only: machine keys belong to no user
    db.delete(user)
    audit(db, p.name, "user.delete", "user", user.username, before={"username": user.username, "role": user.role})
    db.commit()


def _session_json(key: ApiKey, username: str, current_sha256: str | None) -> dict:
    return {"id": key.id, "username": username, "role": key.role, "prefix": key.prefix,
            "created_at": iso(key.created_at), "expires_at": iso(key.expires_at),
            "current": key.key_sha256 == current_sha256}


@router.get("/sessions", summary="Open sessions (not revoked, not expired), newest first")
def list_sessions(_: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)],
                  creds: Annotated[HTTPAuthorizationCredentials, Depends(bearer)],
                  user_id: Annotated[int | None, Query(ge=1, le=ROW_ID_MAX)] = None):
    q = (select(ApiKey, User.username).join(User, User.id == ApiKey.user_id)
         .where(ApiKey.kind == "session", ApiKey.revoked_at.is_(None), ApiKey.expires_at > utcnow()))
    if user_id is not None:
        q = q.where(ApiKey.user_id == user_id)
    current = token_sha256(creds.credentials)
    return {"items": [_session_json(k, name, current) for k, name in db.execute(q.order_by(ApiKey.id.desc()))]}


@router.delete("/sessions/{session_id}", status_code=204, summary="End a session (its token stops working)")
def revoke_session(session_id: RowId, p: Annotated[Principal, Depends(allow(ADMIN))],
                   db: Annotated[Session, Depends(get_db)]):
    key = db.get(ApiKey, session_id)
    if key is None or key.kind != "session":
        raise APIError(404, "not_found", f"no session {session_id}")
    if key.revoked_at is None:
        key.revoked_at = utcnow()
        audit(db, p.name, "session.revoke", "session", str(key.id), before={"user": key.name.removeprefix("session:")})
        db.commit()


@router.get("/api-keys")
def list_keys(_: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
    keys = db.scalars(select(ApiKey).where(ApiKey.kind == "machine").order_by(ApiKey.id))
    return {"items": [{"id": k.id, "name": k.name, "role": k.role, "station_id": k.station_id, "prefix": k.prefix,
                       "created_at": iso(k.created_at), "revoked_at": iso(k.revoked_at)} for k in keys]}


@router.post("/api-keys", status_code=201, summary="A machine key; the key is shown only in this answer")
def add_key(body: NewKey, p: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
    key, token = create_key(db, body.name, body.role, body.station_id, p.name)
    db.commit()
    return {"id": key.id, "name": key.name, "role": key.role, "station_id": key.station_id, "key": token}


@router.delete("/api-keys/{key_id}", status_code=204)
def revoke_key(key_id: RowId, p: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
    key = db.get(ApiKey, key_id)
    if key is None or key.kind != "machine":
        raise APIError(404, "not_found", f"no API key {key_id}")
    if key.revoked_at is None:
        key.revoked_at = utcnow()
        audit(db, p.name, "api_key.revoke", "api_key", str(key_id))
        db.commit()


@router.get("/audit", summary="The audit log, newest first")
def audit_log(_: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)],
              entity: str | None = None, entity_id: str | None = None,
              limit: Annotated[int, Query(ge=1, le=1000)] = 100):
    q = select(AuditEntry)
    if entity:
        q = q.where(AuditEntry.entity == entity)
    if entity_id:
        q = q.where(AuditEntry.entity_id == entity_id)
    rows = db.scalars(q.order_by(AuditEntry.id.desc()).limit(limit))
    return {"items": [{"id": a.id, "at": iso(a.at), "actor": a.actor, "action": a.action, "entity": a.entity,
                       "entity_id": a.entity_id, "before": a.before, "after": a.after} for a in rows]}
