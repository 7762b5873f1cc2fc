"""The dashboard: the static files of frontend/ under /ui, and Plotly.js from the installed plotly
package (no CDN: a station PC may have no internet)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from fastapi import APIRouter, FastAPI
from fastapi.responses import FileResponse, RedirectResponse
from fastapi.staticfiles import StaticFiles

from backend.errors import APIError

FRONTEND = Path(__file__).resolve().parents[2] / "frontend"

router = APIRouter(include_in_schema=False)


@lru_cache
def plotly_js() -> Path:
    import plotly

    path = Path(plotly.__file__).parent / "package_data" / "plotly.min.js"
    if not path.is_file():
        raise APIError(500, "plotly_missing", f"{path} is not in the installed plotly package")
    return path


@router.get("/")
def root():
    return RedirectResponse("/ui/")


@router.get("/ui/vendor/plotly.min.js")
def plotly_bundle():
    # versioned by the pinned package: the browser may keep it a day
    return FileResponse(plotly_js(), media_type="text/javascript", headers={"Cache-Control": "public, max-age=86400"})


def mount_dashboard(app: FastAPI) -> None:
    app.include_router(router)
    app.mount("/ui", StaticFiles(directory=FRONTEND, html=True), name="ui")
