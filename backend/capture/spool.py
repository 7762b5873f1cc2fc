"""The station agent's disk spool: every captured car is written here before it is posted.

One folder per car under queue/, named by a sequence number so the order of capture is the order
of replay. A car is written into .tmp/ first (files fsynced) and renamed into queue/ in one step,
so a crash never leaves half a car in the queue; it leaves the folder only once the API has
answered 2xx (or refused it for good: then it moves to rejected/ with the answer). The spool is on
disk, so it survives a restart of the agent; one agent owns a spool at a time (a lock file).
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

META = "car.json"
_EXT = {"image/png": ".png", "image/jpeg": ".jpg", "image/bmp": ".bmp", "image/tiff": ".tif"}


class SpoolBusy(RuntimeError):
    """Another agent holds the spool folder."""


@dataclass
class SpooledCar:
    path: Path
    meta: dict  # the form fields, idempotency_key, and frames: [{position, file, media_type, ...}]

    def files(self) -> list[tuple[str, tuple[str, bytes, str]]]:
        """The multipart file parts, in the order captured."""
        return [(f["position"], (f["file"], (self.path / f["file"]).read_bytes(), f["media_type"]))
                for f in self.meta["frames"]]


def _fsync_write(path: Path, data: bytes) -> None:
    with open(path, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class Spool:
    def __init__(self, root: Path):
        self.root = Path(root)
        self.queue, self.rejected, self.tmp = self.root / "queue", self.root / "rejected", self.root / ".tmp"
        for d in (self.queue, self.rejected, self.tmp):
            d.mkdir(parents=True, exist_ok=True)
        self._lock = open(self.root / "agent.lock", "w")  # held (flocked) while the spool is open  # noqa: SIM115
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._lock.close()
            raise SpoolBusy(f"{self.root}: another capture agent uses this spool") from None
        shutil.rmtree(self.tmp)  # cars a crash left half written were never queued: nothing to keep
        self.tmp.mkdir()
        self._next = self._last_sequence() + 1

    def close(self) -> None:
        self._lock.close()

    def _last_sequence(self) -> int:
        seqs = [int(p.name.split("-", 1)[0]) for d in (self.queue, self.rejected) for p in d.iterdir()
                if p.name.split("-", 1)[0].isdigit()]
        counter = self.root / "sequence"
        if counter.exists():
            seqs.append(int(counter.read_text() or 0))
        return max(seqs, default=0)

    def put(self, meta: dict, frames: list[tuple[str, bytes, str]]) -> SpooledCar:
        """Write a car (form fields + (position, data, media type) frames) durably; returns it queued."""
        seq = self._next
        self._next += 1
        counter = self.root / "sequence"
        counter.with_suffix(".tmp").write_text(str(seq))
        counter.with_suffix(".tmp").replace(counter)
        name = f"{seq:012d}-{meta['idempotency_key']}"
        work = self.tmp / name
        work.mkdir()
        entries = []
        for k, (position, data, media_type) in enumerate(frames):
            file = f"{k:02d}_{position}{_EXT.get(media_type, '.bin')}"
            _fsync_write(work / file, data)
            entries.append({"position": position, "file": file, "media_type": media_type})
        meta = {**meta, "sequence": seq, "frames": entries}
        _fsync_write(work / META, json.dumps(meta, indent=1).encode())
        _fsync_dir(work)
        target = self.queue / name
        os.rename(work, target)
        _fsync_dir(self.queue)
        return SpooledCar(target, meta)

    def pending(self) -> list[SpooledCar]:
        """Queued cars, oldest capture first."""
        return [SpooledCar(p, json.loads((p / META).read_text())) for p in sorted(self.queue.iterdir())
                if (p / META).exists()]

    def oldest(self) -> SpooledCar | None:
        """The queued car captured first; only its own metadata is read (a backlog replays in
        linear time)."""
        for path in sorted(self.queue.iterdir()):
            if (path / META).exists():
                return SpooledCar(path, json.loads((path / META).read_text()))
        return None

    def __len__(self) -> int:
        return sum(1 for _ in self.queue.iterdir())

    def done(self, car: SpooledCar) -> None:
        shutil.rmtree(car.path)

    def reject(self, car: SpooledCar, answer: dict) -> Path:
        """Move a car the API refused for good aside, with the answer, for someone to look at."""
        (car.path / "answer.json").write_text(json.dumps(answer, indent=1))
        target = self.rejected / car.path.name
        os.rename(car.path, target)
        return target
