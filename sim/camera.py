"""The twin as a station's virtual camera: frames of twin cars taken with the station's exposure,
gain and light power, and bursts of shots as a trigger takes them.

A twin car is (model, index) of a rendered field set: the same seeds as sim.dataset.render_set, so
its geometry and ground truth are those of the set's truth line. At the default settings a frame
is the set's own image (rendered once and cached, shared with every user of the set); other
settings render the frame again through sim.render.render_exposed, cached per setting.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import cached_property
from pathlib import Path

import cv2
import numpy as np

from sim.catalog import MODELS, default_station
from sim.dataset import SIM_VERSION, cache_key, cache_root, frame_seeds, read_truth, render_set
from sim.render import EXPOSURE_MS, encode_image, render_exposed
from sim.scene import sample_car
from wheelarch.files import decode_image
from workers.vision.config import Station

# a shaken shot: the station's camera vibrating during the exposure smears it by this many pixels
SHAKE_PX = (3.0, 9.0)


@dataclass(frozen=True)
class CameraSettings:
    exposure_ms: float = EXPOSURE_MS
    gain: float = 1.0
    light_power: float = 1.0

    def is_default(self) -> bool:
        return self == CameraSettings()


@dataclass(frozen=True)
class Shot:
    """One frame as a camera delivers it: the pixels, and the encoded file when there is one."""

    image: np.ndarray
    encoded: bytes | None = None
    media_type: str = "image/png"


class TwinCamera:
    """Frames of the twin cars of one field set (`count` cars per model) at one setting."""

    def __init__(self, settings: CameraSettings = CameraSettings(), count: int = 1, seed: int = 0,
                 out_of_tolerance_fraction: float = 0.0, station: Station | None = None, workers: int = 2):
        self.settings = settings
        self.count, self.seed, self.oot = count, seed, out_of_tolerance_fraction
        self.station = station or default_station()
        self.workers = workers
        self._set: Path | None = None
        self._truth: dict[str, dict] = {}

    def truth_path(self) -> Path:
        """The field set the cars come from (rendered on first use, about 2 s CPU per frame)."""
        if self._set is None:
            self._set = render_set("field", self.count, seed=self.seed, station=self.station, models=dict(MODELS),
                                   workers=self.workers, progress=True, out_of_tolerance_fraction=self.oot)
        return self._set

    def cars(self) -> list[tuple[str, int]]:
        return [(code, k) for code in MODELS for k in range(self.count)]

    def truth(self, model_code: str, index: int, position: str) -> dict:
        """The set's ground-truth line of the car's wheel."""
        if not self._truth:
            self._truth = {Path(t["image"]).stem: t for t in read_truth(self.truth_path())}
        return self._truth[f"{position}_{model_code}_{index:05d}"]

    def frame(self, model_code: str, index: int, position: str) -> Shot:
        """The car's wheel at this camera's settings (the set's own file at the defaults)."""
        if self.settings.is_default():
            path = self.truth_path().parent / self.truth(model_code, index, position)["image"]
            data = path.read_bytes()
            # the twin's own rendered file, not an upload: the whole-file check is for uploads
            return Shot(decode_image(data, check_whole=False), data, "image/png" if path.suffix == ".png" else "image/jpeg")
        path = self._settings_dir / f"{position}_{model_code}_{index:05d}.png"
        if not path.exists():
            camera = self.station.cameras[position]
            model = MODELS[model_code]
            car_seed, noise_seed = frame_seeds(self.seed, "field", position, model_code, index)
            car = sample_car(model, position, camera, "field", np.random.default_rng(car_seed),
                             out_of_tolerance_fraction=self.oot)
            image, _ = render_exposed(camera, model, car, np.random.default_rng(noise_seed), **asdict(self.settings))
            tmp = path.with_suffix(".tmp")
            tmp.write_bytes(encode_image(image, "png"))
            tmp.replace(path)  # never a half-written frame in the cache
        data = path.read_bytes()
        return Shot(decode_image(data, check_whole=False), data, "image/png")

    def burst(self, model_code: str, index: int, position: str, count: int, rng: np.random.Generator,
              bad: bool = False) -> list[Shot]:
        """`count` shots of a standing car: one steady, the others shaken by the camera's vibration
        (a smear of SHAKE_PX), in random order. bad: the flash misfired on every shot (a dark frame)."""
        steady = self.frame(model_code, index, position)
        steady_at = int(rng.integers(count))
        shots = []
        for k in range(count):
            if bad:
                shots.append(Shot(np.clip(steady.image * 0.04, 0, 255).astype(np.uint8)))
            elif k == steady_at:
                shots.append(steady)
            else:
                shots.append(Shot(shake(steady.image, float(rng.uniform(*SHAKE_PX)), float(rng.uniform(0, np.pi)))))
        return shots

    @cached_property
    def _settings_dir(self) -> Path:
        """The cache folder of this camera's setting (fixed for the camera's life)."""
        doc = {"version": SIM_VERSION, "seed": self.seed, "oot": self.oot, "settings": asdict(self.settings),
               "station": self.station.to_dict(), "models": {c: m.to_dict() for c, m in sorted(MODELS.items())}}
        folder = cache_root() / f"camera-{cache_key(doc)}"
        folder.mkdir(parents=True, exist_ok=True)
        return folder


def shake(image: np.ndarray, length_px: float, angle_rad: float) -> np.ndarray:
    """A linear smear of `length_px` at `angle_rad`: the frame of a camera moving during the exposure."""
    size = int(np.ceil(length_px)) | 1
    kernel = np.zeros((size, size), np.float32)
    c = size // 2
    dx, dy = np.cos(angle_rad) * length_px / 2, np.sin(angle_rad) * length_px / 2
    cv2.line(kernel, (round(c - dx), round(c - dy)), (round(c + dx), round(c + dy)), 1.0, 1)
    kernel /= kernel.sum()
    return cv2.filter2D(image, -1, kernel, borderType=cv2.BORDER_REPLICATE)

