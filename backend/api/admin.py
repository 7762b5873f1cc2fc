"""People and machines: login, users, API keys, and the audit log."""

from __future__ import annotations

from datetime import timedelta
from typing import Annotated

from fastapi import APIRouter, Depends, Query, Request
from fastapi.security import HTTPAuthorizationCredentials
from pydantic import Field
from sqlalchemy import select
from sqlalchemy.orm import Session

from backend.api.deps import StrictBody, allow, bearer, current_principal, get_db
from backend.audit import audit
from backend.db import utcnow
from backend.errors import APIError
from backend.models import ApiKey, AuditEntry, User
from backend.principal import Principal
from backend.results import iso
from backend.security import ADMIN, CONFIGURE, MACHINE_ROLES, PEOPLE_ROLES, ROLES, hash_password, new_token, token_sha256, verify_password

router = APIRouter(prefix="/api/v1", tags=["access"])


class Login(StrictBody):
    username: str
    password: str


class NewUser(StrictBody):
    username: str = Field(min_length=1, max_length=64)
    password: str = Field(min_length=10)
    role: str = Field(pattern="^(" + "|".join(PEOPLE_ROLES) + ")$")


class NewKey(StrictBody):
    name: str = Field(min_length=1, max_length=128)
    role: str = Field(pattern="^(" + "|".join(ROLES) + ")$")
    station_id: str | None = None


@router.post("/auth/login", summary="Password in, session token out")
def login(body: Login, request: Request, db: Annotated[Session, Depends(get_db)]):
    user = db.scalars(select(User).where(User.username == body.username)).first()
    if user is None or user.disabled or not verify_password(body.password, user.password_hash):
        raise APIError(401, "unauthorized", "unknown user or wrong password")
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
def revoke_key(key_id: int, p: Annotated[Principal, Depends(allow(ADMIN))], db: Annotated[Session, Depends(get_db)]):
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
