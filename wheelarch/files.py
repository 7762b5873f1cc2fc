"""Reading station, recipe and image files, with errors that name the file and the problem."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from workers.vision.config import ConfigError, Station, VehicleModel, parse_station, parse_vehicle_models

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")  # what a folder of frames is searched for

# Refuse absurd images before decoding them whole (decompression bombs).
MAX_IMAGE_PIXELS = 60_000_000
# A frame's file may exceed its raw pixel values by this much (headers, EXIF, a colour profile).
MAX_METADATA_BYTES = 1024 * 1024


class InputFileError(Exception):
    """A station, recipe or other input file that cannot be used; str() is one line."""


def _load_json(path: Path, what: str):
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputFileError(f"{path}: {what} file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputFileError(f"{path}: cannot read {what} file ({exc.__class__.__name__}: {exc})") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputFileError(f"{path}: not valid JSON ({exc.msg} at line {exc.lineno} column {exc.colno})") from None


def load_station(path: str | Path) -> Station:
    doc = _load_json(Path(path), "station")
    try:
        return parse_station(doc)
    except ConfigError as exc:
        raise InputFileError(f"{path}: {exc}") from None


def load_vehicle_models(path: str | Path) -> dict[str, VehicleModel]:
    doc = _load_json(Path(path), "vehicle model")
    try:
        return parse_vehicle_models(doc)
    except ConfigError as exc:
        raise InputFileError(f"{path}: {exc}") from None


def pick_vehicle_model(models: dict[str, VehicleModel], code: str | None, path: str | Path) -> VehicleModel:
    if code is None:
        if len(models) > 1:
            raise InputFileError(f"{path}: holds {len(models)} recipes ({', '.join(models)}); pick one with --model-code")
        return next(iter(models.values()))
    if code not in models:
        raise InputFileError(f"{path}: no recipe with code '{code}' (has {', '.join(models)})")
    return models[code]


def read_image(path: str | Path) -> np.ndarray:
    """Decode an 8-bit mono or colour image; raise ValueError with the reason otherwise."""
    data = np.fromfile(str(path), dtype=np.uint8) if Path(path).is_file() else None
    if data is None:
        raise ValueError("file not found")
    return decode_image(data.tobytes())


class ImageSizeMismatch(ValueError):
    """The header's width x height is not the size the caller expects (the camera's)."""

    def __init__(self, width: int, height: int):
        super().__init__(f"{width}x{height}")
        self.width, self.height = width, height


def check_image(data: bytes, expected_size: tuple[int, int] | None = None) -> None:
    """That these bytes are a whole 8-bit grey or colour PNG/JPEG/BMP/TIFF (of `expected_size`,
    width x height, when given) that decode_image will decode; ValueError says what is wrong.

    For what an upload must prove before it is stored, without keeping or even making its pixels
    where the format allows: a PNG's header, chunks and image data are checked as its stream is
    inflated (no unfiltering, no array), a JPEG is decoded to grey by libjpeg-turbo in strict mode;
    BMP and TIFF, which no station sends, are decoded."""
    kind, size = read_header(data, expected_size)
    if not _check_whole(data, kind, size):
        _decoded(data, kind)  # BMP, TIFF: no check short of decoding them


def decode_image(data: bytes, expected_size: tuple[int, int] | None = None, check_whole: bool = True) -> np.ndarray:
    """Bytes of a PNG/JPEG/BMP/TIFF -> uint8 array (HxW or HxWx3 BGR); ValueError says what is wrong.

    The header is checked before decoding (see read_header): a file whose header cannot be
    read, with too many pixels, or not of `expected_size` (ImageSizeMismatch) is never decoded.
    Then that the file is whole (check_image): a truncated PNG or JPEG decodes into a half-grey
    picture without an error, even with its end marker appended. check_whole False skips that,
    which costs a second inflate or decode: for bytes checked whole before (a stored frame, read
    back under its verified checksum)."""
    kind, size = read_header(data, expected_size)
    if check_whole:
        _check_whole(data, kind, size)
    return _decoded(data, kind)


def _check_whole(data: bytes, kind: str, size: tuple[int, int]) -> bool:
    """The whole-file check of a PNG or JPEG (ValueError when cut short or corrupt); False for a
    format that has none."""
    if kind == "png":
        _check_png_data(data, size)
    elif kind == "jpeg":
        _check_jpeg_data(data, size)
    else:
        return False
    return True


def read_header(data: bytes, expected_size: tuple[int, int] | None = None) -> tuple[str, tuple[int, int]]:
    """(kind, (width, height)), read without inflating or decoding anything, once the format (only these four reach a decoder), the header's size
    (a file whose header cannot be read is refused, never decoded to find out), the pixel count
    (decompression bombs), `expected_size` and the end marker of a PNG or JPEG are right."""
    if not data:
        raise ValueError("empty file")
    kind = _image_kind(data)
    if kind is None:
        raise ValueError("not a PNG, JPEG, BMP or TIFF file")
    size = _header_size(kind, data)
    if size is None:
        raise ValueError(f"the {kind.upper()} header does not give the image size")
    if size[0] * size[1] > MAX_IMAGE_PIXELS:
        raise ValueError(f"image of {size[0] * size[1]} pixels is over the {MAX_IMAGE_PIXELS} limit")
    if expected_size is not None and tuple(size) != tuple(expected_size):
        raise ImageSizeMismatch(*size)
    if kind == "png" and len(data) > 25 and data[25] == 4:
        raise ValueError("grey + alpha PNG (two channels); expected grey or colour")
    if kind == "png" and b"IEND" not in data[-16:]:
        raise ValueError("truncated PNG (no IEND chunk at the end)")
    if kind == "jpeg" and b"\xff\xd9" not in data[-64:]:
        raise ValueError("truncated JPEG (no end-of-image marker)")
    return kind, size


def _decoded(data: bytes, kind: str) -> np.ndarray:
    image = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise ValueError(f"not a decodable {kind.upper()} image")
    if image.dtype != np.uint8:
        raise ValueError(f"{image.dtype} pixels; expected 8-bit")
    if image.ndim == 3 and image.shape[2] == 4:
        image = cv2.cvtColor(image, cv2.COLOR_BGRA2BGR)
    if image.ndim == 3 and image.shape[2] not in (1, 3):
        raise ValueError(f"{image.shape[2]} channels; expected 1 or 3")
    _check_length(len(data), image.size)
    return image


def _check_length(n_bytes: int, n_values: int) -> None:
    """A file may exceed the pixel values it decodes to (grey or BGR) by MAX_METADATA_BYTES."""
    if n_bytes > n_values + MAX_METADATA_BYTES:
        raise ValueError(f"{n_bytes} bytes for {n_values} pixel values: over {MAX_METADATA_BYTES} bytes of "
                         "metadata or padding")


def _check_jpeg_data(data: bytes, size: tuple[int, int]) -> None:
    """libjpeg-turbo in strict mode: a scan cut short (even with an end marker appended) or corrupt
    entropy data is an error, where OpenCV only warns and fills the rest with grey."""
    import simplejpeg

    try:
        _, _, colourspace, _ = simplejpeg.decode_jpeg_header(data)
        simplejpeg.decode_jpeg(data, colorspace="GRAY", strict=True)
    except ValueError as exc:
        raise ValueError(f"truncated or corrupt JPEG ({str(exc).strip()[:120]})") from None
    _check_length(len(data), size[0] * size[1] * (1 if colourspace == "Gray" else 3))


# colour type -> (channels in the file, channels decode_image gives, the bit depths the standard allows)
_PNG_TYPES = {0: (1, 1, (1, 2, 4, 8, 16)), 2: (3, 3, (8, 16)), 3: (1, 3, (1, 2, 4, 8)), 6: (4, 3, (8, 16))}


def _check_png_data(data: bytes, size: tuple[int, int]) -> None:
    """What libpng would stop at or only warn about, without unfiltering a row: the header's
    fields, 8-bit samples, a palette before the image data where one is needed, every chunk's CRC,
    each row's filter type, and the IDAT stream inflating to exactly the rows the header promises
    (libpng takes a short stream followed by IEND as a warning). Inflated in pieces: the check holds
    no more than a megabyte of the stream at a time."""
    import zlib

    bit_depth, colour_type, compression, filter_method, interlace = data[24:29]
    if colour_type not in _PNG_TYPES or bit_depth not in _PNG_TYPES[colour_type][2]:
        raise ValueError(f"PNG colour type {colour_type} with bit depth {bit_depth} is not one of the standard's")
    if bit_depth == 16:
        raise ValueError("16-bit PNG (uint16 pixels); expected 8-bit")
    if compression != 0 or filter_method != 0 or interlace not in (0, 1):
        raise ValueError("PNG header names an unknown compression, filter or interlace method")
    width, height = size
    file_channels, decoded_channels, _ = _PNG_TYPES[colour_type]
    _check_length(len(data), width * height * decoded_channels)
    row_bytes = (width * file_channels * bit_depth + 7) // 8
    # without interlacing, each row is a filter-type byte (0-4) and its samples (interlaced: the
    # passes' rows differ in length, and only the stream's end is checked)
    stride = 1 + row_bytes if interlace == 0 else None
    inflater, inflated, i, palette = zlib.decompressobj(), 0, 8, False
    while i + 12 <= len(data):
        length = int.from_bytes(data[i:i + 4], "big")
        kind, body = data[i + 4:i + 8], data[i + 8:i + 8 + length]
        crc = data[i + 8 + length:i + 12 + length]
        if len(body) != length or len(crc) != 4 or zlib.crc32(kind + body) != int.from_bytes(crc, "big"):
            raise ValueError(f"truncated or corrupt PNG (chunk {kind.decode('latin-1')!r} at byte {i})")
        palette = palette or kind == b"PLTE"
        if kind == b"IDAT":
            if colour_type == 3 and not palette:
                raise ValueError("palette PNG without a PLTE chunk before its image data")
            try:
                chunk = inflater.decompress(body, 1 << 20)
                while chunk:
                    if stride is not None:
                        if inflated + len(chunk) > height * stride:
                            raise ValueError("PNG image data longer than its header says")
                        first = -inflated % stride  # the first row start within this piece
                        if np.frombuffer(chunk, np.uint8)[first::stride].max(initial=0) > 4:
                            raise ValueError("corrupt PNG image data (a row's filter type is not 0-4)")
                    inflated += len(chunk)
                    chunk = inflater.decompress(inflater.unconsumed_tail, 1 << 20)
            except zlib.error as exc:
                raise ValueError(f"corrupt PNG image data ({exc})") from None
        if kind == b"IEND":
            break
        i += 12 + length
    if not inflater.eof or (stride is not None and inflated != height * stride):
        raise ValueError("truncated PNG (its image data ends before the last row)")


def _image_kind(data: bytes) -> str | None:
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        return "png"
    if data[:3] == b"\xff\xd8\xff":
        return "jpeg"
    if data[:2] == b"BM":
        return "bmp"
    if data[:4] in (b"II*\0", b"MM\0*"):
        return "tiff"
    return None


def _header_size(kind: str, data: bytes) -> tuple[int, int] | None:
    """(width, height) from the file's header, without decoding; None when the header cannot be read."""
    if kind == "png":
        if len(data) < 33 or data[12:16] != b"IHDR":
            return None
        return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    if kind == "bmp":
        if len(data) < 26:
            return None
        return (abs(int.from_bytes(data[18:22], "little", signed=True)),
                abs(int.from_bytes(data[22:26], "little", signed=True)))
    if kind == "jpeg":
        return _jpeg_size(data)
    return _tiff_size(data)


_JPEG_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}


def _jpeg_size(data: bytes) -> tuple[int, int] | None:
    i = 2
    while i + 9 < len(data):
        if data[i] != 0xFF:
            return None
        marker = data[i + 1]
        if marker in _JPEG_SOF:
            return int.from_bytes(data[i + 7:i + 9], "big"), int.from_bytes(data[i + 5:i + 7], "big")
        if marker == 0xFF:  # fill byte
            i += 1
            continue
        i += 2 + int.from_bytes(data[i + 2:i + 4], "big")
    return None


def _tiff_size(data: bytes) -> tuple[int, int] | None:
    order = "little" if data[:2] == b"II" else "big"
    ifd = int.from_bytes(data[4:8], order)
    count = int.from_bytes(data[ifd:ifd + 2], order)
    dims = {}
    for k in range(count):
        entry = data[ifd + 2 + 12 * k: ifd + 14 + 12 * k]
        tag, kind = int.from_bytes(entry[0:2], order), int.from_bytes(entry[2:4], order)
        if tag in (256, 257):
            dims[tag] = int.from_bytes(entry[8:10] if kind == 3 else entry[8:12], order)
    return (dims[256], dims[257]) if len(dims) == 2 else None
