"""Secrets: passwords hashed with scrypt, bearer tokens stored as SHA-256 (they are long random strings,
so a fast hash is enough), and the roles with what each may do."""

from __future__ import annotations

import base64
import hashlib
import hmac
import re
import secrets
from functools import lru_cache

# viewer < engineer < admin for people; mes and station are machine scopes beside them.
PEOPLE_ROLES = ("viewer", "engineer", "admin")
MACHINE_ROLES = ("mes", "station")
ROLES = PEOPLE_ROLES + MACHINE_ROLES

# What each kind of request needs. A station key submits and reads nothing; the MES reads results
# and manages its own webhook subscriptions.
READ = frozenset({"viewer", "engineer", "admin", "mes"})
SUBMIT = frozenset({"station", "engineer", "admin"})
CONFIGURE = frozenset({"engineer", "admin"})
WEBHOOKS = frozenset({"mes", "admin"})
ADMIN = frozenset({"admin"})

_SCRYPT = {"n": 2**14, "r": 8, "p": 1}


def hash_password(password: str) -> str:
    salt = secrets.token_bytes(16)
    digest = hashlib.scrypt(password.encode(), salt=salt, dklen=32, **_SCRYPT)
    params = f"{_SCRYPT['n']}${_SCRYPT['r']}${_SCRYPT['p']}"
    return f"scrypt${params}${base64.b64encode(salt).decode()}${base64.b64encode(digest).decode()}"


def verify_password(password: str, stored: str) -> bool:
    try:
        scheme, n, r, p, salt_b64, digest_b64 = stored.split("$")
    except ValueError:
        return False
    if scheme != "scrypt":
        return False
    digest = hashlib.scrypt(password.encode(), salt=base64.b64decode(salt_b64), dklen=32, n=int(n), r=int(r), p=int(p))
    return hmac.compare_digest(digest, base64.b64decode(digest_b64))


def new_token(kind: str) -> str:
    """`wa_<kind>_<random>`: the prefix tells a leaked string's origin without revealing it."""
    return f"wa_{kind}_{secrets.token_urlsafe(32)}"


def token_sha256(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


def new_password() -> str:
    return secrets.token_urlsafe(15)


# --- accounts ----------------------------------------------------------------------------------

# letters, digits and . _ - (no spaces, controls, direction overrides or markup), within the column
USERNAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}")
MIN_PASSWORD_LENGTH = 12
MAX_PASSWORD_LENGTH = 1024  # scrypt hashes any length; a bound keeps one login's work bounded
MIN_DISTINCT_CHARACTERS = 5  # refuses 'aaaaaaaaaaaa' and '121212121212'


@lru_cache
def common_passwords() -> frozenset[str]:
    """The 30 000 most common passwords of zxcvbn's frequency lists (the zxcvbn package,
    dwolf/zxcvbn-python, pinned in pyproject.toml), lower-cased."""
    from zxcvbn.frequency_lists import FREQUENCY_LISTS

    return frozenset(p.lower() for p in FREQUENCY_LISTS["passwords"])


def password_problem(password: str, username: str) -> str | None:
    """Why a password may not be used for this user, or None."""
    if len(password) < MIN_PASSWORD_LENGTH:
        return f"a password needs at least {MIN_PASSWORD_LENGTH} characters"
    if len(password) > MAX_PASSWORD_LENGTH:
        return f"a password may have at most {MAX_PASSWORD_LENGTH} characters"
    if len(set(password)) < MIN_DISTINCT_CHARACTERS:
        return f"a password needs at least {MIN_DISTINCT_CHARACTERS} different characters"
    if username and username.lower() in password.lower():
        return "a password may not contain the username"
    if password.lower() in common_passwords():
        return "this password is on the list of the most common passwords"
    return None


@lru_cache
def unknown_user_hash() -> str:
    """A hash to check a password against when there is no such user: the answer then takes as
    long as for a known user, so that timing does not tell which usernames exist."""
    return hash_password(secrets.token_urlsafe(16))
