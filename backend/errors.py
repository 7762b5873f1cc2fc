"""Every error the API answers is JSON `{code, message, field}`; the code is stable for machines."""

from __future__ import annotations

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DataError, DBAPIError, InterfaceError, OperationalError
from starlette.exceptions import HTTPException as StarletteHTTPException


class APIError(StarletteHTTPException):
    # a Starlette HTTPException so that FastAPI passes it through its own body parsing untouched
    def __init__(self, status: int, code: str, message: str, field: str | None = None, headers: dict | None = None):
        super().__init__(status_code=status, detail=message, headers=headers)
        self.code = code
        self.message = message
        self.field = field


def error_body(code: str, message: str, field: str | None = None) -> dict:
    return {"code": code, "message": message, "field": field}


_STATUS_CODES = {401: "unauthorized", 403: "forbidden", 404: "not_found", 405: "method_not_allowed",
                 409: "conflict", 413: "upload_too_large", 415: "unsupported_media_type"}


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(StarletteHTTPException)
    async def _http(_request: Request, exc: StarletteHTTPException):
        if isinstance(exc, APIError):
            body = error_body(exc.code, exc.message, exc.field)
        else:
            body = error_body(_STATUS_CODES.get(exc.status_code, f"http_{exc.status_code}"), str(exc.detail))
        return JSONResponse(body, status_code=exc.status_code, headers=exc.headers)

    @app.exception_handler(DBAPIError)
    async def _database(_request: Request, exc: DBAPIError):
        if isinstance(exc, DataError):
            # a value the database cannot hold (an id past its integer range, a NUL in a text):
            # the request's fault, though no check before the database caught it
            return JSONResponse(error_body("invalid_value", f"a value the database cannot store: {exc.orig}"),
                                status_code=422)
        if not exc.connection_invalidated and not isinstance(exc, (OperationalError, InterfaceError)):
            raise exc
        # the database restarting or out of reach: nothing was stored, the same request can be retried
        return JSONResponse(error_body("database_unavailable", f"the database cannot be reached: {exc.orig}"),
                            status_code=503, headers={"Retry-After": "2"})

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, exc: RequestValidationError):
        first = exc.errors()[0] if exc.errors() else {"loc": (), "msg": "invalid request"}
        loc = [str(p) for p in first.get("loc", ()) if p not in ("body", "query", "path", "header")]
        field = ".".join(loc) or None
        code = "unknown_field" if first.get("type") == "extra_forbidden" else "invalid_field"
        return JSONResponse(error_body(code, first.get("msg", "invalid"), field), status_code=422)
