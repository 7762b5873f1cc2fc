"""`wheelarch opcua serve`: the station's OPC UA server (OPC 40100-1) beside its capture agent."""

from __future__ import annotations

import asyncio
import logging
import signal
from pathlib import Path
from typing import Annotated

import typer

from wheelarch.console import fail

app = typer.Typer(no_args_is_help=True)


def admin_token(url: str, password: str) -> str:
    """A session token of the seeded admin (a reader), when no read key is given."""
    import httpx

    resp = httpx.post(f"{url}/api/v1/auth/login", json={"username": "admin", "password": password}, timeout=30)
    if resp.status_code != 200:
        fail(f"{url}: admin login failed ({resp.status_code} {resp.text[:200]})")
    return resp.json()["token"]


@app.command()
def serve(
    url: Annotated[str, typer.Option("--url", help="the inspection service")] = "http://127.0.0.1:8000",
    station: Annotated[str, typer.Option("--station")] = "TWIN-1",
    key: Annotated[str | None, typer.Option("--key", envvar="WHEELARCH_LINE_KEY", help="the station's key (submits)")] = None,
    read_key: Annotated[str | None, typer.Option("--read-key", envvar="WHEELARCH_OPCUA_READ_KEY",
                                                 help="a key that reads results (mes); default: admin login "
                                                      "from credentials.json")] = None,
    host: Annotated[str, typer.Option("--host")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port")] = 4840,
    data_dir: Annotated[Path | None, typer.Option("--data-dir", help="certificates in DATA_DIR/opcua/ "
                                                                     "(default WHEELARCH_DATA_DIR)")] = None,
    folder: Annotated[Path | None, typer.Option("--folder", help="frames from a watched folder (FL/ FR/ RL/ RR/) "
                                                                 "instead of the twin")] = None,
    allow_anonymous: Annotated[bool, typer.Option("--allow-anonymous", help="anonymous sessions may read")] = False,
    trust_any_client: Annotated[bool, typer.Option("--trust-any-client", help="accept any client certificate "
                                                   "(commissioning); else only those in DATA_DIR/opcua/pki/trusted/")
                                ] = False,
) -> None:
    """Serve OPC 40100-1 on opc.tcp://HOST:PORT (Basic256Sha256 Sign / SignAndEncrypt, service users)."""
    from backend.capture.sources import FolderSource, TwinSource
    from backend.opcua.server import OpcUaConfig, start_station, stop_station
    from backend.seed import read_credentials
    from backend.settings import Settings
    from sim.camera import TwinCamera
    from workers.vision.config import POSITIONS

    data_dir = data_dir or Settings().data_dir
    creds = read_credentials(data_dir)
    key = key or creds.get("line_key")
    if not key:
        fail("opcua serve needs the station's key (--key or WHEELARCH_LINE_KEY)")
    if read_key is None:
        password = creds.get("admin", {}).get("password")
        if not password:
            fail("opcua serve needs a key that reads results (--read-key), or credentials.json with the admin")
        read_key = admin_token(url, password)
    if folder is not None:
        source = FolderSource(folder, list(POSITIONS))
    else:
        camera = TwinCamera()
        camera.truth_path()  # render (or find) the twin set before the first trigger
        source = TwinSource(camera, list(POSITIONS))
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    logging.getLogger("wheelarch.opcua").setLevel(logging.INFO)
    config = OpcUaConfig(station, f"opc.tcp://{host}:{port}", data_dir, url, allow_anonymous=allow_anonymous,
                         trust_any_client=trust_any_client)

    async def run() -> None:
        server = await start_station(config, source, key, read_key, data_dir / "spool" / f"opcua-{station}",
                                     echo=typer.echo)
        typer.echo(f"OPC UA vision system {station} at {config.endpoint} (certificate in {data_dir / 'opcua'})")
        stop = asyncio.Event()
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(sig, stop.set)
        await stop.wait()
        await stop_station(server)

    asyncio.run(run())
