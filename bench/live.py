"""`wheelarch bench live`: how soon the dashboard's live view shows a result after it is stored.

It starts what it needs, like `bench service`: a fresh PostgreSQL database and Redis queues of its
own, one API process and one worker; then opens the live view in headless Chromium (Debian's
/usr/bin/chromium, driven by Playwright) and posts N twin cars one after the other. A car is
"stored" when the worker writes its results and its event in one transaction (the event row's
created_at, taken just before the commit); it is "shown" when the live view has put the car's
four tiles in the page (a MutationObserver in the page notes the time). Both clocks are this
machine's. Nothing is asserted: it prints and writes figures.
"""

from __future__ import annotations

import os
import statistics
from datetime import UTC, datetime
from pathlib import Path

import httpx
from sqlalchemy import select

CHROMIUM = "/usr/bin/chromium"
# notes when the live view shows a car: {id, at} with at in ms since 1970 (Date.now())
SHOWN_OBSERVER = """
window.__shown = [];
new MutationObserver((changes) => {
  for (const c of changes) {
    const id = c.target.dataset && c.target.dataset.inspectionId;
    if (c.attributeName === "data-inspection-id" && id) window.__shown.push({id, at: Date.now()});
  }
}).observe(document, {subtree: true, attributes: true, attributeFilter: ["data-inspection-id"]});
"""


def launch_chromium(playwright):
    """Debian's chromium; Playwright never downloads a browser here."""
    if not Path(CHROMIUM).exists():
        raise RuntimeError(f"{CHROMIUM} is missing: apt-get install -y chromium")
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox"])


def log_in(page, url: str, username: str, password: str, route: str = "live") -> None:
    """Through the login form, as a person does, then to a page (#/route)."""
    page.goto(f"{url}/ui/#/login")
    page.fill("input[name=username]", username)
    page.fill("input[name=password]", password)
    page.click("button[type=submit]")
    page.wait_for_selector("header.top:not([hidden])")
    if route != "live":
        page.goto(f"{url}/ui/#/{route}")


def run_live_bench(cars: int = 25) -> dict:
    from playwright.sync_api import sync_playwright

    from backend.line import post_car, render_line_set, twin_cars
    from backend.models import Event
    from bench.service import percentile
    from bench.stack import ServiceStack

    line_cars = twin_cars(render_line_set())
    stack = ServiceStack()
    shown: dict[str, float] = {}
    posted: list[str] = []
    try:
        stack.start(workers=1)
        url, creds = stack.url, stack.creds
        with sync_playwright() as pw, httpx.Client(base_url=url, timeout=60,
                                                  headers={"Authorization": f"Bearer {creds['line_key']}"}) as client:
            browser = launch_chromium(pw)
            page = browser.new_page(viewport={"width": 1600, "height": 1000})
            page.add_init_script(SHOWN_OBSERVER)
            log_in(page, url, creds["admin"]["username"], creds["admin"]["password"])
            page.wait_for_selector("#live-conn.live")
            for n in range(cars + 1):  # the first car warms the worker up (prepared cameras) and is not counted
                car = line_cars[n % len(line_cars)]
                answer = post_car(client, car, "TWIN-1", f"WLIVE{n:012d}", captured_at=datetime.now(UTC))
                page.wait_for_function("id => window.__shown.some(s => s.id === id)", arg=answer["id"], timeout=120_000)
                if n:
                    posted.append(answer["id"])
            for entry in page.evaluate("window.__shown"):
                shown.setdefault(entry["id"], entry["at"])
            browser.close()
        with stack.sessions() as db:
            stored = {e.inspection_id: e.created_at.replace(tzinfo=UTC).timestamp() * 1000
                      for e in db.scalars(select(Event).where(Event.inspection_id.in_(posted)))}
    finally:
        stack.close()
    latencies = [(shown[i] - stored[i]) / 1000 for i in posted if i in shown and i in stored]
    return {"cars": len(posted), "measured": len(latencies), "database": "postgresql",
            "median_s": statistics.median(latencies), "p95_s": percentile(latencies, 0.95), "max_s": max(latencies),
            "min_s": min(latencies), "cpu_count": os.cpu_count(), "poll_s": _poll_s()}


def _poll_s() -> float:
    from backend.api.live import POLL_S

    return POLL_S


def format_live(report: dict) -> str:
    return (f"live view, stored -> shown in headless Chromium, PostgreSQL, {report['measured']} of "
            f"{report['cars']} cars, {report['cpu_count']} cores (event poll every {report['poll_s']:g} s)\n"
            f"  median {report['median_s']:.3f} s, p95 {report['p95_s']:.3f} s, max {report['max_s']:.3f} s, "
            f"min {report['min_s']:.3f} s")
