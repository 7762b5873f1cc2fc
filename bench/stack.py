"""A whole inspection service of a benchmark's own: database, queues, the API and workers as
processes, started and stopped (or killed) at will; and a private Redis and PostgreSQL for the
fault benchmarks, which restart them without touching the machine's shared ones.

Used by `wheelarch bench service|load|faults` and by the fault tests.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import httpx

from backend.settings import Settings

PG_ADMIN = os.environ.get("WHEELARCH_TEST_PG", "postgresql://postgres@127.0.0.1:5432/postgres")
REDIS_URL = os.environ.get("WHEELARCH_TEST_REDIS", "redis://127.0.0.1:6379/0")
REPO = Path(__file__).resolve().parents[1]
PG_BIN = Path("/usr/lib/postgresql/15/bin")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(predicate, timeout_s: float = 120.0, what: str | None = "condition", every_s: float = 0.2,
             retry_on: tuple[type[BaseException], ...] = ()):
    """Poll predicate() until it returns something truthy, and return that: a deadline for a hung
    process, not a timing test. An exception of a retry_on type counts as not yet (a server
    restarting under the check). Past the deadline: TimeoutError naming `what`, or False when
    what is None."""
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            value = predicate()
            if value:
                return value
        except retry_on:
            pass
        if time.monotonic() >= deadline:
            if what is None:
                return False
            raise TimeoutError(f"timed out after {timeout_s:g} s waiting for {what}")
        time.sleep(every_s)


def _wait_port(port: int, timeout_s: float = 30.0) -> None:
    def listening() -> bool:
        with socket.socket() as s:
            return s.connect_ex(("127.0.0.1", port)) == 0

    wait_for(listening, timeout_s, f"a server on port {port}", every_s=0.1)


def create_database(prefix: str) -> tuple[str, str]:
    """A new database on the shared PostgreSQL under a unique name: (name, SQLAlchemy URL)."""
    import psycopg

    name = f"{prefix}_{uuid.uuid4().hex[:10]}"
    with psycopg.connect(PG_ADMIN, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    base = PG_ADMIN.rsplit("/", 1)[0].replace("postgresql://", "postgresql+psycopg://", 1)
    return name, f"{base}/{name}"


def drop_database(name: str) -> None:
    import psycopg

    with psycopg.connect(PG_ADMIN, autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def delete_queues(settings: Settings) -> None:
    """The Redis keys of the settings' queues (their names carry its unique queue prefix)."""
    import redis

    client = redis.Redis.from_url(settings.broker_url)
    keys = list(client.scan_iter(f"*{settings.queue_prefix}*"))
    if keys:
        client.delete(*keys)


def prepare_database(settings: Settings) -> dict:
    """Migrate and seed the settings' database; the credentials (also saved in its data_dir)."""
    from backend.db import make_engine, make_sessionmaker
    from backend.migrate import upgrade
    from backend.seed import save_credentials, seed_twin

    upgrade(settings.sqlalchemy_url)
    engine = make_engine(settings.sqlalchemy_url)
    try:
        with make_sessionmaker(engine)() as db:
            creds = seed_twin(db)
    finally:
        engine.dispose()
    save_credentials(settings.data_dir, creds)
    return creds


def service_env(settings: Settings, extra: dict[str, str] | None = None) -> dict[str, str]:
    """The environment that gives a `wheelarch serve` or `worker` process these settings."""
    env = {**os.environ, "WHEELARCH_DATA_DIR": str(settings.data_dir), "WHEELARCH_BROKER_URL": settings.broker_url,
           "WHEELARCH_QUEUE_PREFIX": settings.queue_prefix,
           "WHEELARCH_WEBHOOK_BACKOFF_S": str(settings.webhook_backoff_s)}
    if settings.database_url:
        env["WHEELARCH_DATABASE_URL"] = settings.database_url
    if settings.webhook_allowed_cidrs:
        env["WHEELARCH_WEBHOOK_ALLOWED_CIDRS"] = json.dumps([str(net) for net in settings.webhook_allowed_cidrs])
    return {**env, **(extra or {})}


def spawn(settings: Settings, args: list[str], log, extra_env: dict[str, str] | None = None) -> subprocess.Popen:
    """`wheelarch ARGS` as a child process with these settings, in a session of its own (so that a
    kill of its group takes a worker's pool processes with it)."""
    return subprocess.Popen([sys.executable, "-m", "wheelarch.cli", *args], env=service_env(settings, extra_env),
                            cwd=REPO, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)


class PrivateRedis:
    """redis-server on a port of its own, no persistence: a restart loses every queued message."""

    def __init__(self, folder: Path):
        self.folder, self.port = Path(folder), free_port()
        self.folder.mkdir(parents=True, exist_ok=True)
        self.proc: subprocess.Popen | None = None
        self.url = f"redis://127.0.0.1:{self.port}/0"

    def start(self) -> None:
        self.proc = subprocess.Popen(["redis-server", "--port", str(self.port), "--bind", "127.0.0.1", "--save", "",
                                      "--appendonly", "no", "--dir", str(self.folder)],
                                     stdout=open(self.folder / "redis.log", "ab"), stderr=subprocess.STDOUT)  # the server's log while it runs  # noqa: SIM115
        _wait_port(self.port)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()  # like a crash: what it held is gone
            self.proc.wait()

    def unacked(self) -> int:
        """Messages delivered to a worker and not yet acknowledged (kombu's unacked hash)."""
        import redis

        return int(redis.Redis.from_url(self.url).hlen("unacked"))


class PrivatePostgres:
    """A PostgreSQL cluster of its own (initdb in a temporary folder, trust auth, its own port)."""

    def __init__(self, folder: Path):
        self.folder, self.port = Path(folder), free_port()
        self.data = self.folder / "pgdata"
        self.url = f"postgresql+psycopg://postgres@127.0.0.1:{self.port}/wheelarch"

    def _pg(self, *args: str, check: bool = True) -> subprocess.CompletedProcess:
        # PostgreSQL refuses to run as root: its commands run as the postgres user
        done = subprocess.run(["runuser", "-u", "postgres", "--", *args], capture_output=True, text=True, check=False)
        if check and done.returncode != 0:
            raise RuntimeError(f"{Path(args[0]).name} failed ({done.returncode}): {done.stderr.strip()[-500:]}")
        return done

    def start(self) -> None:
        if not self.data.exists():
            self.folder.mkdir(parents=True, exist_ok=True)
            os.chmod(self.folder.parent, 0o755)  # a temporary folder is the owner's only: let postgres in
            shutil.chown(self.folder, "postgres")
            self._pg(str(PG_BIN / "initdb"), "-D", str(self.data), "-A", "trust", "-U", "postgres", "--no-sync")
            self._ctl("start")
            self._pg(str(PG_BIN / "createdb"), "-h", "127.0.0.1", "-p", str(self.port), "-U", "postgres", "wheelarch")
        else:
            self._ctl("start")

    def _ctl(self, action: str) -> None:
        self._pg(str(PG_BIN / "pg_ctl"), "-D", str(self.data), "-w", "-t", "60", "-l", str(self.folder / "pg.log"),
                 "-o", f"-p {self.port} -k {self.folder} -c listen_addresses=127.0.0.1 -c fsync=off", action)

    def restart(self) -> None:
        """Fast shutdown (every connection dropped) and start again."""
        self._pg(str(PG_BIN / "pg_ctl"), "-D", str(self.data), "-w", "-m", "fast", "stop")
        self._ctl("start")

    def stop(self) -> None:
        if self.data.exists():
            self._pg(str(PG_BIN / "pg_ctl"), "-D", str(self.data), "-w", "-m", "immediate", "stop", check=False)


class ServiceStack:
    """Migrated, seeded database; the API (one process) and workers as child processes."""

    def __init__(self, embedded: bool = False, database_url: str | None = None, broker_url: str | None = None,
                 env: dict[str, str] | None = None, folder: Path | None = None):
        self.folder = Path(folder or tempfile.mkdtemp(prefix="wheelarch-stack-"))
        self.folder.mkdir(parents=True, exist_ok=True)
        self.db_name = None
        if embedded:
            self.settings = Settings(data_dir=self.folder, broker_url="filesystem://")
        else:
            if database_url is None:
                self.db_name, database_url = create_database("wheelarch_bench")
            self.settings = Settings(data_dir=self.folder, database_url=database_url,
                                     broker_url=broker_url or REDIS_URL,
                                     queue_prefix=f"wheelarch-bench-{uuid.uuid4().hex[:8]}")
        self.extra_env = env or {}
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.api: subprocess.Popen | None = None
        self.workers: list[subprocess.Popen] = []
        self._log = open(self.folder / "processes.log", "ab")  # closed by stop()  # noqa: SIM115
        self.engine = None
        self.creds: dict = {}

    def prepare(self) -> None:
        from backend.db import make_engine, make_sessionmaker

        self.creds = prepare_database(self.settings)
        self.engine = make_engine(self.settings.sqlalchemy_url)
        self.sessions = make_sessionmaker(self.engine)

    def start(self, workers: int) -> None:
        """prepare(), then the API and `workers` workers, until ready."""
        self.prepare()
        self.start_api(wait=False)
        for _ in range(workers):
            self.start_worker()
        self.wait_ready()

    def _spawn(self, *args: str) -> subprocess.Popen:
        return spawn(self.settings, list(args), self._log, self.extra_env)

    def start_api(self, wait: bool = True) -> None:
        self.api = self._spawn("serve", "--port", str(self.port))
        if wait:
            self.wait_ready()

    def stop_api(self, kill: bool = False) -> None:
        if self.api is not None:
            _end(self.api, signal.SIGKILL if kill else signal.SIGTERM)
            self.api = None

    def start_worker(self) -> subprocess.Popen:
        proc = self._spawn("worker", "--loglevel", "WARNING")
        self.workers.append(proc)
        return proc

    def kill_worker(self, proc: subprocess.Popen) -> None:
        """kill -9 the worker and its pool's processes, mid-task: nothing gets to acknowledge or clean up."""
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        self.workers.remove(proc)

    def wait_ready(self, timeout_s: float = 60.0) -> None:
        def ready() -> bool:
            if self.api is not None and self.api.poll() is not None:
                raise RuntimeError(f"the API exited during start-up (log: {self.folder / 'processes.log'})")
            return httpx.get(f"{self.url}/readyz", timeout=2).status_code == 200

        wait_for(ready, timeout_s, f"the service to become ready (log: {self.folder / 'processes.log'})",
                 retry_on=(httpx.HTTPError,))

    def close(self) -> None:
        for proc in list(self.workers):
            _end(proc, signal.SIGTERM)
        self.workers.clear()
        self.stop_api()
        if self.engine is not None:
            self.engine.dispose()
        if self.db_name:
            drop_database(self.db_name)
        if self.settings.broker_url == REDIS_URL:
            delete_queues(self.settings)
        self._log.close()


def _end(proc: subprocess.Popen, sig: int) -> None:
    """SIGTERM to the process itself (a worker's warm shutdown finishes its car), SIGKILL to its group."""
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, sig) if sig == signal.SIGKILL else os.kill(proc.pid, sig)
        except ProcessLookupError:
            pass
    try:
        proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
