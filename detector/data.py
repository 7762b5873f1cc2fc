"""Labelled frames for the hub detector: YOLO-format folders or DATA.yaml, and the augmentations.

A data source is a folder (searched recursively for images with a YOLO .txt label beside them,
or in the parallel labels/ folder as YOLO lays them out: the twin's sets and LabelImg's output
both qualify) or a YOLO DATA.yaml (`path`, `train`, `val`, `test`: folders, image list files,
or lists of them). An image without a label file has no rim on it (a background frame). No
torch here: evaluation reads data too.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from wheelarch.files import IMAGE_SUFFIXES
from workers.vision.detector import Letterbox, letterbox


class DataError(Exception):
    """A data source that cannot be used; str() names the file and the problem."""


@dataclass(frozen=True)
class LabelledImage:
    image: Path
    boxes: np.ndarray  # (N, 4) x0 y0 x1 y1 in full-resolution pixels (pixel centres at integers)
    size: tuple[int, int]  # (width, height)


def label_path(image: Path) -> Path | None:
    beside = image.with_suffix(".txt")
    if beside.is_file():
        return beside
    parts = list(image.parts)
    if "images" in parts:
        i = len(parts) - 1 - parts[::-1].index("images")
        yolo = Path(*parts[:i], "labels", *parts[i + 1:]).with_suffix(".txt")
        if yolo.is_file():
            return yolo
    return None


def parse_yolo_label(text: str, width: int, height: int, source: Path | str) -> np.ndarray:
    """YOLO lines `class cx cy w h` (normalised) -> boxes (N, 4) in full-resolution pixels."""
    boxes = []
    for n, line in enumerate(text.splitlines(), 1):
        fields = line.split()
        if not fields:
            continue
        try:
            _, cx, cy, w, h = (float(v) for v in fields[:5])
        except ValueError:
            raise DataError(f"{source}: line {n}: expected 'class cx cy w h', got '{line.strip()}'") from None
        if len(fields) < 5 or not (0 <= cx <= 1 and 0 <= cy <= 1 and 0 < w <= 1 and 0 < h <= 1):
            raise DataError(f"{source}: line {n}: expected 'class cx cy w h' normalised to 0..1, got '{line.strip()}'")
        # the twin's convention (sim/dataset.py yolo_label): the image spans [-0.5, W - 0.5]
        u, v = cx * width - 0.5, cy * height - 0.5
        boxes.append([u - w * width / 2, v - h * height / 2, u + w * width / 2, v + h * height / 2])
    return np.array(boxes, np.float64).reshape(-1, 4)


def _image_size(path: Path) -> tuple[int, int]:
    image = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise DataError(f"{path}: not a decodable image")
    return image.shape[1], image.shape[0]


def _images_in(entry: Path) -> list[Path]:
    if entry.is_dir():
        return sorted(p for p in entry.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())
    if entry.is_file() and entry.suffix == ".txt":  # a YOLO image list
        return [(entry.parent / line.strip()).resolve() for line in entry.read_text().splitlines() if line.strip()]
    raise DataError(f"{entry}: no such folder or image list")


def _yaml_split(path: Path, split: str) -> list[Path]:
    import yaml

    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise DataError(f"{path}: cannot read the data file ({exc.__class__.__name__}: {exc})") from None
    if not isinstance(doc, dict) or split not in doc:
        raise DataError(f"{path}: no '{split}' entry (a YOLO data file has path/train/val)")
    root = Path(doc.get("path") or ".")
    root = root if root.is_absolute() else path.parent / root
    entries = doc[split] if isinstance(doc[split], list) else [doc[split]]
    return [Path(e) if Path(e).is_absolute() else root / e for e in entries]


def load_source(source: Path, split: str = "train") -> list[LabelledImage]:
    """Every labelled image of a folder or a DATA.yaml split, in a stable order."""
    source = Path(source)
    if not source.exists():
        raise DataError(f"{source}: not found")
    entries = _yaml_split(source, split) if source.suffix in (".yaml", ".yml") else [source]
    items = []
    for entry in entries:
        images = _images_in(entry)
        if not images:
            raise DataError(f"{entry}: no images ({', '.join(IMAGE_SUFFIXES)})")
        for image in images:
            label = label_path(image)
            size = _image_size(image)
            boxes = parse_yolo_label(label.read_text(), *size, label) if label else np.zeros((0, 4))
            items.append(LabelledImage(image=image, boxes=boxes, size=size))
    return items


def read_grey(path: Path) -> np.ndarray:
    grey = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if grey is None:
        raise DataError(f"{path}: not a decodable image")
    return grey


def to_input(item: LabelledImage) -> tuple[np.ndarray, np.ndarray, Letterbox]:
    """The network's letterboxed grey input, the boxes in its pixels, and the scaling."""
    small, lb = letterbox(read_grey(item.image))
    return small, lb.to_input(item.boxes), lb


# --- augmentation (the paper's flip, +-10 deg rotation, +-20 % brightness; blur, noise, dust) -----
@dataclass(frozen=True)
class Augmentation:
    """The random geometry and exposure of `augment`. The defaults are the twin frames' (what the
    shipped detector trained with); `PHOTO_AUGMENTATION` is the one for real photographs."""

    scale_p: float = 0.5  # share of samples scaled, log-uniform in scale_range
    scale_range: tuple[float, float] = (0.35, 1.15)
    squeeze_p: float = 0.25  # share of samples squeezed horizontally, uniform in squeeze_range
    squeeze_range: tuple[float, float] = (0.6, 1.0)
    strong_squeeze_p: float = 0.0  # share (of all samples) squeezed log-uniform in strong_squeeze_range instead
    strong_squeeze_range: tuple[float, float] = (0.3, 0.6)
    exposure_p: float = 0.0  # share given a gamma, contrast and over-exposure (clipping) change


# photographs are already small and oblique (rims 0.15-0.4 as wide as high, 50-100 input px
# high): their own scale, stretched or squeezed further, and the exposure of another day
PHOTO_AUGMENTATION = Augmentation(scale_p=0.5, scale_range=(0.7, 1.3), squeeze_p=0.5, squeeze_range=(0.7, 1.5),
                                  exposure_p=0.6)


def augment(image: np.ndarray, boxes: np.ndarray, rng: np.random.Generator,
            aug: Augmentation = Augmentation()) -> tuple[np.ndarray, np.ndarray]:
    """A randomly altered copy of a letterboxed input and its boxes (input px).

    The boxes are of rim discs, i.e. ellipses with axes along the image axes, so a rotated
    and scaled box is the box of the rotated ellipse, exactly. With the default `aug` the
    random draws are those of the shipped detector's training.
    """
    h, w = image.shape
    angle = np.deg2rad(rng.uniform(-10.0, 10.0))
    # other stations and real photographs show the rim smaller and, seen obliquely, narrower
    lo, hi = aug.scale_range
    scale = float(np.exp(rng.uniform(np.log(lo), np.log(hi)))) if rng.random() < aug.scale_p else 1.0
    squeeze = rng.uniform(*aug.squeeze_range) if rng.random() < aug.squeeze_p else 1.0
    if aug.strong_squeeze_p > 0 and rng.random() < aug.strong_squeeze_p:
        lo, hi = aug.strong_squeeze_range
        squeeze = float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
    rot = np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]])
    lin = scale * rot @ np.diag([squeeze, 1.0])
    centre = np.array([rng.uniform(0.3, 0.7) * w, rng.uniform(0.3, 0.7) * h])
    shift = rng.uniform(-25, 25, size=2)
    m = np.hstack([lin, (centre + shift - lin @ centre)[:, None]])
    if rng.random() < 0.5:  # horizontal flip folded into the affine map
        m = np.array([[-1.0, 0.0, w - 1.0], [0.0, 1.0, 0.0]]) @ np.vstack([m, [0, 0, 1]])
    out = cv2.warpAffine(image, m, (w, h), flags=cv2.INTER_LINEAR, borderValue=0)

    new_boxes = []
    for x0, y0, x1, y1 in boxes:
        c = m @ np.array([(x0 + x1) / 2, (y0 + y1) / 2, 1.0])
        a, b = (x1 - x0) / 2, (y1 - y0) / 2
        # half extents of the ellipse x = c + lin @ (a cos t, b sin t)
        hw = np.hypot(lin[0, 0] * a, lin[0, 1] * b)
        hh = np.hypot(lin[1, 0] * a, lin[1, 1] * b)
        box = np.array([c[0] - hw, c[1] - hh, c[0] + hw, c[1] + hh])
        if -0.5 <= c[0] <= w - 0.5 and -0.5 <= c[1] <= h - 0.5:
            new_boxes.append(np.clip(box, -0.5, [w - 0.5, h - 0.5, w - 0.5, h - 0.5]))
    boxes = np.array(new_boxes).reshape(-1, 4)

    img = out.astype(np.float32) * rng.uniform(0.8, 1.2)
    if aug.exposure_p > 0 and rng.random() < aug.exposure_p:
        # another exposure: gamma 0.5-2, contrast 0.6-1.4 about mid-grey, gain up to 2.5 (clipping)
        img = 255.0 * (np.clip(img, 0, 255) / 255.0) ** float(np.exp(rng.uniform(np.log(0.5), np.log(2.0))))
        img = (img - 128.0) * rng.uniform(0.6, 1.4) + 128.0
        if rng.random() < 0.5:
            img = img * rng.uniform(1.3, 2.5)
        img = np.clip(img, 0, 255)
    if rng.random() < 0.3:
        img = cv2.GaussianBlur(img, (0, 0), rng.uniform(0.3, 1.5))
    if rng.random() < 0.2:  # motion blur along the line (a moving car)
        length = int(rng.integers(3, 8))
        img = cv2.filter2D(img, -1, np.full((1, length), 1.0 / length, np.float32))
    if rng.random() < 0.3:  # dust: a veil and specks
        veil = rng.uniform(0.0, 0.25)
        img = img * (1 - veil) + veil * rng.uniform(100, 200)
        for _ in range(int(rng.integers(0, 30))):
            cv2.circle(img, (int(rng.integers(0, w)), int(rng.integers(0, h))), int(rng.integers(1, 3)),
                       float(rng.uniform(120, 255)), -1)
    if rng.random() < 0.5:
        img = img + rng.normal(0.0, rng.uniform(1.0, 6.0), img.shape)
    return np.clip(img, 0, 255).astype(np.uint8), boxes

