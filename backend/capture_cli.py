"""`wheelarch capture ...`: the station agent (run), a one-car CLI trigger (once), a trigger sent to
a running agent (trigger), and replaying a spool (replay)."""

from __future__ import annotations

import json
import signal
import threading
from pathlib import Path
from typing import Annotated

import typer

from wheelarch.console import fail

app = typer.Typer(no_args_is_help=True)

Url = Annotated[str, typer.Option("--url", help="the inspection API")]
Key = Annotated[str | None, typer.Option("--key", envvar="WHEELARCH_STATION_KEY", help="the station's API key")]
SpoolDir = Annotated[Path, typer.Option("--spool", help="the spool folder (survives restarts)")]
Station = Annotated[str, typer.Option("--station", help="station id")]
Source = Annotated[str, typer.Option("--source", help="twin, opencv or folder")]
Devices = Annotated[list[str] | None, typer.Option("--device", help="opencv: POS=index-or-URL, once per wheel")]
Folder = Annotated[Path | None, typer.Option("--folder", help="folder: watched folder with FL/ FR/ RL/ RR/")]
Exposure = Annotated[float, typer.Option("--exposure-ms", min=0.01, help="twin: exposure time")]
Gain = Annotated[float, typer.Option("--gain", min=0.01, help="twin: sensor gain")]
Light = Annotated[float, typer.Option("--light-power", min=0.0, help="twin: light power, 1 = nominal")]


def make_source(source: str, devices: list[str] | None, folder: Path | None, exposure_ms: float, gain: float,
                light_power: float):
    from backend.capture.sources import FolderSource, OpenCVSource, TwinSource
    from sim.camera import CameraSettings, TwinCamera
    from workers.vision.config import POSITIONS

    if source == "twin":
        return TwinSource(TwinCamera(CameraSettings(exposure_ms, gain, light_power)), list(POSITIONS))
    if source == "opencv":
        pairs = [d.split("=", 1) for d in devices or []]
        if not pairs or any(len(p) != 2 or p[0] not in POSITIONS for p in pairs):
            fail("--source opencv needs --device POS=index-or-URL for each wheel (POS one of FL, FR, RL, RR)")
        return OpenCVSource(dict(pairs))
    if source == "folder":
        if folder is None or not folder.is_dir():
            fail(f"--source folder needs --folder DIR, an existing folder ({folder})")
        return FolderSource(folder, list(POSITIONS))
    fail(f"unknown --source '{source}' (twin, opencv or folder)")


def _agent(station, source, spool_dir, url, key):
    from backend.capture.agent import Agent
    from backend.capture.spool import Spool, SpoolBusy

    if not key:
        fail("capture needs the station's API key (--key or WHEELARCH_STATION_KEY)")
    try:
        spool = Spool(spool_dir)
    except SpoolBusy as exc:
        fail(str(exc))
    return Agent(station, source, spool, url, key, echo=typer.echo)


@app.command()
def run(
    station: Station = "TWIN-1", source: Source = "twin", device: Devices = None, folder: Folder = None,
    exposure_ms: Exposure = 2.0, gain: Gain = 1.0, light_power: Light = 1.0,
    url: Url = "http://127.0.0.1:8000", key: Key = None, spool: SpoolDir = Path("spool"),
    host: Annotated[str, typer.Option("--host", help="the HTTP trigger's address")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", help="the HTTP trigger's port")] = 8100,
) -> None:
    """The station agent: HTTP trigger (POST /trigger {"vin", "model"}), spool, ordered replay."""
    from backend.capture.agent import serve_triggers

    agent = _agent(station, make_source(source, device, folder, exposure_ms, gain, light_power), spool, url, key)
    server = serve_triggers(agent, host, port)
    agent.start()
    typer.echo(f"capture agent {station}: trigger at http://{host}:{port}/trigger, spool {spool} "
               f"({len(agent.spool)} car(s) waiting)")
    signal.signal(signal.SIGTERM, lambda *_: threading.Thread(target=server.shutdown).start())
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
        agent.stop()
        typer.echo(json.dumps(agent.status()))


@app.command()
def once(
    vin: Annotated[str, typer.Option("--vin")], model: Annotated[str, typer.Option("--model")],
    twin_index: Annotated[int, typer.Option("--twin-index", min=0, help="twin: which car of the model")] = 0,
    station: Station = "TWIN-1", source: Source = "twin", device: Devices = None, folder: Folder = None,
    exposure_ms: Exposure = 2.0, gain: Gain = 1.0, light_power: Light = 1.0,
    url: Url = "http://127.0.0.1:8000", key: Key = None, spool: SpoolDir = Path("spool"),
    wait_s: Annotated[float, typer.Option("--wait-s", min=0, help="how long to keep trying to send")] = 10.0,
) -> None:
    """Trigger from the command line: capture one car, spool it, send the spool (exit 3: left spooled)."""
    import time

    from backend.capture.sources import CaptureError, Trigger

    agent = _agent(station, make_source(source, device, folder, exposure_ms, gain, light_power), spool, url, key)
    try:
        car = agent.capture(Trigger(vin, model, twin={"index": twin_index}))
        typer.echo(f"captured {vin} as #{car.meta['sequence']} (key {car.meta['idempotency_key']})")
        left = agent.send_pending(deadline=time.monotonic() + wait_s)
    except CaptureError as exc:
        agent.stop()
        fail(str(exc))
    for answer in agent.stats.answers:
        typer.echo(f"sent {answer['vin']}: inspection {answer['id']}")
    agent.stop()
    if left:
        typer.echo(f"{left} car(s) left in {spool} ({agent.stats.last_error}); they go with the next send")
        raise typer.Exit(3)


@app.command()
def replay(url: Url = "http://127.0.0.1:8000", key: Key = None, spool: SpoolDir = Path("spool"),
           station: Station = "TWIN-1",
           wait_s: Annotated[float, typer.Option("--wait-s", min=0)] = 60.0) -> None:
    """Send a spool's cars in order (exit 3 when some are still there after --wait-s)."""
    import time

    agent = _agent(station, None, spool, url, key)
    left = agent.send_pending(deadline=time.monotonic() + wait_s)
    typer.echo(json.dumps(agent.status()))
    agent.stop()
    if left:
        raise typer.Exit(3)


@app.command()
def trigger(
    vin: Annotated[str, typer.Option("--vin")], model: Annotated[str, typer.Option("--model")],
    agent_url: Annotated[str, typer.Option("--agent", help="a running agent's trigger address")] = "http://127.0.0.1:8100",
    twin_index: Annotated[int, typer.Option("--twin-index", min=0)] = 0,
) -> None:
    """Trigger a running agent (what a PLC or the line does over HTTP)."""
    import httpx

    try:
        resp = httpx.post(f"{agent_url}/trigger", json={"vin": vin, "model": model, "twin": {"index": twin_index}},
                          timeout=60)
    except httpx.HTTPError as exc:
        fail(f"{agent_url}: {exc}")
    typer.echo(resp.text)
    if resp.status_code != 202:
        raise typer.Exit(1)
