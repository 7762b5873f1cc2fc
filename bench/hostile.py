"""`wheelarch bench hostile`: the hostile corpus against a live stack, and the API's peak memory.

The corpus is the attacker's and the careless client's probe of issue 17, one list of requests per
class (frames, memory, fields, params, accounts, webhooks); tests/test_hostile_inputs.py runs the
same lists against the test stack. Every request must get a 4xx. The bench starts a stack of its
own (PostgreSQL, Redis, one API process, no worker), sends the corpus, the memory class several
requests at once, and reports how many answers were 5xx, the API process's peak resident memory
(VmHWM: the high-water mark since it started, so no sampling can miss a peak), and what was
stored by the refused requests (inspections, frame rows, frame files: all must be 0).
"""

from __future__ import annotations

import struct
import urllib.parse
import zlib
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from pathlib import Path

import cv2
import httpx
import numpy as np
from sqlalchemy import func, select

from backend.models import Frame, Inspection
from bench.stack import ServiceStack

@dataclass
class Case:
    """One hostile request; `code` and `field` are what its 4xx must say (None: not checked)."""

    name: str
    kind: str  # the probe's class
    method: str
    path: str
    role: str = "admin"
    code: str | None = None
    field: str | None = None
    reason: str | None = None  # words the message must hold
    request: dict = dataclass_field(default_factory=dict)  # httpx keyword arguments: params, json, data, files
    status: int | None = None  # a status it must get, where the 4xx is a particular one


# --- frames --------------------------------------------------------------------------------------

def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png_of(rows, width: int, colour_type: int, bit_depth: int = 8, chunks: tuple[tuple[bytes, bytes], ...] = (),
           filtered: bool = False) -> bytes:
    """A PNG from raw rows (filter byte 0 added, or with filtered each row's own first byte kept);
    `chunks` (kind, data) go between the header and the image data; rows may be a generator."""
    z = zlib.compressobj(9)
    body, height = [], 0
    for row in rows:
        body.append(z.compress(row if filtered else b"\0" + row))
        height += 1
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + b"".join(_png_chunk(k, d) for k, d in chunks)
            + _png_chunk(b"IDAT", b"".join(body) + z.flush()) + _png_chunk(b"IEND", b""))


def png_zeros(width: int, height: int, colour: bool) -> bytes:
    """A real PNG of zeros: kilobytes on the wire, width x height (x 3) bytes decoded."""
    row = bytes(width * (3 if colour else 1))
    return png_of((row for _ in range(height)), width, 2 if colour else 0)


def jpeg_claiming(width: int, height: int, real: bytes) -> bytes:
    """A JPEG whose frame header (SOF0) claims width x height."""
    i = real.index(b"\xff\xc0")
    return real[:i + 5] + struct.pack(">HH", height, width) + real[i + 9:]


def _encode(ext: str, image: np.ndarray, params=()) -> bytes:
    ok, buf = cv2.imencode(ext, image, list(params))
    assert ok
    return buf.tobytes()


def hostile_frames(image: np.ndarray) -> dict[str, bytes]:
    """Files that must never pass as a frame of a camera of this image's size."""
    png, jpg = _encode(".png", image), _encode(".jpg", image)
    h, w = image.shape[:2]
    corrupt = bytearray(png)
    corrupt[len(png) // 2: len(png) // 2 + 2000] = bytes(2000)
    app0_end = 4 + int.from_bytes(jpg[4:6], "big")
    # half the rows under a header claiming all, every chunk whole down to IEND: libpng only warns
    half = png_of([bytes(w)] * (h // 2), w, 0)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
    short_png = half[:8] + _png_chunk(b"IHDR", ihdr) + half[33:]
    return {
        "truncated_png": png[: len(png) // 2],
        "truncated_png_with_iend": short_png,
        "truncated_jpeg": jpg[: len(jpg) // 2],
        "truncated_jpeg_with_eoi": jpg[: len(jpg) // 2] + b"\xff\xd9",
        "jpeg_junk_after_app0": jpg[:app0_end] + b"\x00" + jpg[app0_end:],
        "corrupt_png": bytes(corrupt),
        "garbage": b"\x89PNG\r\n\x1a\n" + bytes(range(256)) * 10,
        "png_bomb_20000": png_zeros(20000, 20000, colour=False),
        "jpeg_bomb_60000": jpeg_claiming(60000, 60000, jpg),
        "one_pixel": _encode(".png", np.zeros((1, 1), np.uint8)),
        "tiff_16bit": _encode(".tiff", image.astype(np.uint16) * 256),
        "tiff_float": _encode(".tiff", image.astype(np.float32) / 255),
        "png_16bit": _encode(".png", image.astype(np.uint16) * 256),
        "grey_alpha": png_of([bytes(2 * w)] * h, w, 4),
        "webp": _encode(".webp", image),
        "zero_length": b"",
        "huge_metadata": png[:33] + _png_chunk(b"tEXt", b"Comment\0" + b"x" * (8 * 1024 * 1024)) + png[33:],
        "wrong_size": _encode(".png", np.zeros((h // 2, w // 2), np.uint8)),
    }


# each frame case's code and the words of its reason: refused for what it is, not for something else
FRAME_CASES = {
    "truncated_png": ("not_an_image", "truncated PNG"),
    "truncated_png_with_iend": ("not_an_image", "truncated PNG"),
    "truncated_jpeg": ("not_an_image", "truncated JPEG"),
    "truncated_jpeg_with_eoi": ("not_an_image", "truncated or corrupt JPEG"),
    "jpeg_junk_after_app0": ("not_an_image", "header does not give the image size"),
    "corrupt_png": ("not_an_image", "corrupt PNG"),
    "garbage": ("not_an_image", "header does not give the image size"),
    "png_bomb_20000": ("not_an_image", "400000000 pixels is over"),
    "jpeg_bomb_60000": ("not_an_image", "3600000000 pixels is over"),
    "one_pixel": ("image_size_mismatch", "is 1x1"),
    "tiff_16bit": ("not_an_image", "uint16 pixels"),
    "tiff_float": ("not_an_image", "bytes, more than a"),  # 4 bytes a pixel: longer than any frame
    "png_16bit": ("not_an_image", "uint16 pixels"),
    "grey_alpha": ("not_an_image", "grey + alpha"),
    "webp": ("not_an_image", "not a PNG, JPEG, BMP or TIFF"),
    "zero_length": ("not_an_image", "empty file"),
    "huge_metadata": ("not_an_image", "of metadata or padding"),
    "wrong_size": ("image_size_mismatch", "x"),
}


@dataclass(frozen=True)
class Car:
    """A good car's form: the hostile cases change one part of it."""

    frames: dict[str, tuple[str, bytes, str]]  # position -> (file name, bytes, content type)
    station: str = "TWIN-1"
    model: str = "A"

    @classmethod
    def from_files(cls, paths: dict[str, Path], **kw) -> Car:
        return cls({pos: (p.name, p.read_bytes(), "image/png" if p.suffix == ".png" else "image/jpeg")
                    for pos, p in paths.items()}, **kw)

    def form(self, vin: str, fields: dict | None = None, replace: dict | None = None) -> dict:
        """httpx keyword arguments of a submission; `replace` maps a position to its list of parts."""
        data = {"vin": vin, "model": self.model, "station": self.station, "captured_at": "2026-06-01T08:00:00Z",
                **(fields or {})}
        files = []
        for pos, part in self.frames.items():
            files += [(pos, p) for p in (replace or {}).get(pos, [part])]
        return {"data": data, "files": files}


def frame_cases(car: Car) -> list[Case]:
    image = cv2.imdecode(np.frombuffer(car.frames["FL"][1], np.uint8), cv2.IMREAD_UNCHANGED)
    frames = hostile_frames(image)
    return [Case(name, "frames", "POST", "/api/v1/inspections", "station", code, "FL", reason,
                 car.form(f"WHOSTILEF{i:07d}", replace={"FL": [(f"{name}.png", frames[name], "image/png")]}))
            for i, (name, (code, reason)) in enumerate(FRAME_CASES.items())]


def memory_cases(car: Car, max_upload_bytes: int, frames_per_wheel: int) -> list[Case]:
    """The requests that took the API to gigabytes: big frames under the pixel limit, cheap on the
    wire; and the worst a request may hold: every frame of the camera's size read whole before the
    last is refused, and a body at the upload limit whose frame is of the camera's size."""
    big = png_zeros(7700, 7700, colour=True)
    image = cv2.imdecode(np.frombuffer(car.frames["FL"][1], np.uint8), cv2.IMREAD_UNCHANGED)
    png = _encode(".png", image)
    others = sum(len(b) for pos, (_, b, _) in car.frames.items() if pos != "FL")
    padding = max_upload_bytes - others - len(png) - 64 * 1024
    padded = png[:33] + _png_chunk(b"tEXt", b"Comment\0" + b"x" * padding) + png[33:]
    # of the camera's size, so its header passes, but cut short: refused by the whole-file check,
    # after every frame before it was read
    cut = png[:len(png) // 2] + png[-12:]
    # as many frames per wheel as the limits take
    per_wheel = max(1, min(frames_per_wheel, (max_upload_bytes - 256 * 1024) // sum(len(b) for _, b, _ in
                                                                                  car.frames.values())))
    every_frame = {pos: [part] * per_wheel for pos, part in car.frames.items()}
    every_frame["RR"] = every_frame["RR"][:-1] + [("cut.png", cut, "image/png")]
    return [
        Case("every_frame_read_then_refused", "memory", "POST", "/api/v1/inspections", "station",
             "not_an_image", "RR", "truncated", car.form("WHOSTILEMEM00004", replace=every_frame)),
        Case("png_7700_x_frames", "memory", "POST", "/api/v1/inspections", "station", "image_size_mismatch", "FL",
             "is 7700x7700", car.form("WHOSTILEMEM00001", replace={
                 "FL": [(f"big{k}.png", big, "image/png") for k in range(frames_per_wheel)]})),
        Case("body_at_the_upload_limit", "memory", "POST", "/api/v1/inspections", "station", "not_an_image", "FL",
             "bytes of metadata or padding", car.form("WHOSTILEMEM00002", replace={
                 "FL": [("padded.png", padded, "image/png")]})),
        Case("body_over_the_upload_limit", "memory", "POST", "/api/v1/inspections", "station", "upload_too_large",
             None, None, car.form("WHOSTILEMEM00003", replace={
                 "FL": [("padded.png", padded, "image/png"), ("again.png", padded, "image/png")]}), status=413),
    ]


FIELD_CASES = {
    "vin_unicode": ({"vin": "WТWIN\u0411ÄÖ0000001"}, "invalid_field", "vin"),
    "vin_sql": ({"vin": "1'; DROP TABLE x;--"}, "invalid_field", "vin"),
    "vin_nul": ({"vin": "WTWIN\x000000000001"}, "invalid_field", "vin"),
    "vin_too_long": ({"vin": "W" * 33}, "invalid_field", "vin"),
    "operator_huge": ({"operator": "o" * 5000}, "invalid_field", "operator"),
    "shift_control": ({"shift": "A\x07\x1b[2J"}, "invalid_field", "shift"),
    "model_sql": ({"model": "A' OR '1'='1"}, "unknown_model", "model"),
    "model_crlf": ({"model": "A\r\nX-Injected: 1"}, "invalid_field", "model"),
    "station_unicode": ({"station": "TWIN-\u2460"}, "forbidden", "station"),  # a station key: its own only
    "captured_nan": ({"captured_at": "NaN"}, "invalid_field", "captured_at"),
    "captured_year_0": ({"captured_at": "0000-01-01T00:00:00Z"}, "invalid_field", "captured_at"),
    "captured_year_1_east": ({"captured_at": "0001-01-01T00:00:00+01:00"}, "invalid_field", "captured_at"),
    "captured_year_9999_west": ({"captured_at": "9999-12-31T23:59:59-01:00"}, "invalid_field", "captured_at"),
    "captured_year_9999": ({"captured_at": "9999-12-31T23:59:59Z"}, "invalid_field", "captured_at"),
    "unknown_field": ({"colour": "red"}, "unknown_field", "colour"),
}


def field_cases(car: Car) -> list[Case]:
    cases = [Case(name, "fields", "POST", "/api/v1/inspections", "station", code, field_name, None,
                  car.form("WHOSTILEFIELDS01", fields=extra))
             for name, (extra, code, field_name) in FIELD_CASES.items()]
    name, data, _kind = car.frames["FL"]
    cases.append(Case("content_type_100_characters", "fields", "POST", "/api/v1/inspections", "station",
                      "invalid_field", "FL", "content type",
                      car.form("WHOSTILEFIELDS02", replace={"FL": [(name, data, "image/" + "x" * 94)]})))
    return cases


# --- parameters ----------------------------------------------------------------------------------

BIG = str(2**63)
HUGE = str(2**64 + 1)
EXTREME_TIMES = ["0001-01-01T00:00:00+01:00", "9999-12-31T23:59:59-01:00", "9999-12-31T23:59:59Z"]


def param_cases() -> list[Case]:
    cases = [
        Case("events_after_2_63", "params", "GET", "/api/v1/events", "admin", "invalid_field", "after",
             request={"params": {"after": BIG}}),
        Case("events_after_2_64", "params", "GET", "/api/v1/events", "admin", "invalid_field", "after",
             request={"params": {"after": HUGE}}),
        Case("api_key_id_2_63", "params", "DELETE", f"/api/v1/api-keys/{BIG}", "admin", "invalid_field", "key_id"),
        Case("webhook_id_2_63", "params", "DELETE", f"/api/v1/webhooks/{BIG}", "mes", "invalid_field",
             "subscription_id"),
        Case("webhook_deliveries_id_2_64", "params", "GET", f"/api/v1/webhooks/{HUGE}/deliveries", "mes",
             "invalid_field", "subscription_id"),
        Case("redeliver_id_2_63", "params", "POST", f"/api/v1/webhooks/deliveries/{BIG}/redeliver", "mes",
             "invalid_field", "delivery_id"),
        Case("user_id_2_63", "params", "DELETE", f"/api/v1/users/{BIG}", "admin", "invalid_field", "user_id"),
        Case("session_id_2_63", "params", "DELETE", f"/api/v1/sessions/{BIG}", "admin", "invalid_field",
             "session_id"),
        Case("recipe_version_2_63", "params", "GET", "/api/v1/vehicle-models/A", "admin", "invalid_field",
             "version", request={"params": {"version": BIG}}),
        Case("master_id_2_63", "params", "GET", f"/api/v1/stations/TWIN-1/cameras/FL/master/{BIG}", "admin",
             "invalid_field", "master_id"),
        Case("spc_subgroup_huge", "params", "GET", "/api/v1/spc/A/FL", "admin", "invalid_field", "subgroup",
             request={"params": {"chart": "xbar-r", "subgroup": "9" * 30}}),
    ]
    for k, t in enumerate(EXTREME_TIMES):
        for path in ("/api/v1/inspections", "/api/v1/overview", "/api/v1/spc/A/FL", "/api/v1/export/A/FL.csv",
                     "/api/v1/export/A/FL.dfq"):
            for name in ("from", "to"):
                cases.append(Case(f"time_{k}_{name}_{path.rsplit('/', 2)[-2]}_{path.rsplit('/', 1)[-1]}", "params",
                                  "GET", path, "admin", "invalid_field", name, request={"params": {name: t}}))
    for value in ("nan", "inf", "-inf", "1e308", "-1e308"):
        cases.append(Case(f"gauge_reference_{value}", "params", "GET", "/api/v1/spc/A/FL/gauge", "admin",
                          "invalid_field", "reference", request={"params": {"vin": "WTWIN1", "reference": value}}))
    for value in ("inf", "nan"):
        cases.append(Case(f"cusum_k_{value}", "params", "GET", "/api/v1/spc/A/FL", "admin", "invalid_field", "k",
                          request={"params": {"chart": "cusum", "k": value}}))
    for name, model in (("non_ascii", "Ä€"), ("crlf", "A\r\nSet-Cookie: x=1"), ("quotes", 'A"; filename="x.exe'),
                        ("too_long", "A" * 33)):
        for ext in ("csv", "dfq"):
            cases.append(Case(f"export_model_{name}_{ext}", "params", "GET",
                              f"/api/v1/export/{urllib.parse.quote(model, safe='')}/FL.{ext}",
                              "admin", "invalid_field", "model"))
    return cases


# --- accounts and webhooks -----------------------------------------------------------------------

def _common_long_password() -> str:
    from backend.security import MIN_DISTINCT_CHARACTERS, MIN_PASSWORD_LENGTH, common_passwords

    return min(p for p in common_passwords() if len(p) >= MIN_PASSWORD_LENGTH
               and len(set(p)) >= MIN_DISTINCT_CHARACTERS)


def account_cases() -> list[Case]:
    def new_user(name: str, username: str, password: str, code: str, field_name: str) -> Case:
        return Case(name, "accounts", "POST", "/api/v1/users", "admin", code, field_name,
                    request={"json": {"username": username, "password": password, "role": "admin"}})

    good = "correct horse battery staple 7"
    return [
        new_user("password_short", "hostile-a", "Xy7!abcd", "weak_password", "password"),
        new_user("password_ten_same", "hostile-b", "a" * 12, "weak_password", "password"),
        new_user("password_is_username", "hostile-username-1", "hostile-username-1", "weak_password", "password"),
        new_user("password_common", "hostile-c", _common_long_password(), "weak_password", "password"),
        new_user("password_huge", "hostile-d", "x" * 2048 + "y7!Z", "invalid_field", "password"),
        new_user("username_space", "eve admin", good, "invalid_field", "username"),
        new_user("username_control", "eve\x07", good, "invalid_field", "username"),
        new_user("username_rtl_override", "eve\u202egnp.exe", good, "invalid_field", "username"),
        new_user("username_markup", "<img src=x onerror=alert(1)>", good, "invalid_field", "username"),
        new_user("username_too_long", "e" * 65, good, "invalid_field", "username"),
        Case("login_huge_username", "accounts", "POST", "/api/v1/auth/login", None, "invalid_field", "username",
             request={"json": {"username": "u" * 5000, "password": "x"}}),
        Case("api_key_name_control", "accounts", "POST", "/api/v1/api-keys", "admin", "invalid_field", "name",
             request={"json": {"name": "mes\r\nx", "role": "mes"}}),
    ]


THROTTLED_USER = "hostile-throttled"


def throttle_cases(failures: int) -> list[Case]:
    """`failures` wrong passwords for one user, then one more: that one answers 429."""
    wrong = {"json": {"username": THROTTLED_USER, "password": "not-the-password"}}
    return ([Case(f"login_wrong_{k:02d}", "accounts", "POST", "/api/v1/auth/login", None, "unauthorized", None,
                  request=wrong, status=401) for k in range(failures)]
            + [Case("login_after_the_limit", "accounts", "POST", "/api/v1/auth/login", None, "too_many_attempts",
                    None, request=wrong, status=429)])


SITE_URLS = {
    "loopback": "http://127.0.0.1:6379/",
    "localhost": "http://localhost:5432/x",
    "ipv6_loopback": "http://[::1]:8000/hook",
    "decimal_loopback": "http://2130706433/hook",
    "ipv4_mapped_loopback": "http://[::ffff:127.0.0.1]/hook",
    "cloud_metadata": "http://169.254.169.254/latest/meta-data/",
    "private_10": "http://10.0.0.1/hook",
    "private_192": "https://192.168.1.1/hook",
    "unspecified": "http://0.0.0.0:8000/hook",
    "credentials": "http://user:secret@example.com/hook",
    "bad_port": "http://example.com:99999/hook",
    "not_http": "ftp://example.com/hook",
}


def webhook_cases() -> list[Case]:
    return [Case(f"webhook_{name}", "webhooks", "POST", "/api/v1/webhooks", "mes",
                 "invalid_field" if name == "not_http" else "webhook_target_refused", "url",
                 request={"json": {"url": url}}) for name, url in SITE_URLS.items()]


# --- running it ----------------------------------------------------------------------------------

def check_answer(case: Case, resp: httpx.Response) -> str | None:
    """What is wrong with the answer to a case, or None."""
    if not 400 <= resp.status_code < 500:
        return f"status {resp.status_code}"
    if case.status is not None and resp.status_code != case.status:
        return f"status {resp.status_code}, expected {case.status}"
    try:
        body = resp.json()
    except ValueError:
        return "not JSON"
    if set(body) != {"code", "message", "field"}:
        return f"body {body!r:.200}"
    if case.code is not None and body["code"] != case.code:
        return f"code {body['code']}: {body['message'][:200]}"
    if case.field is not None and body["field"] != case.field:
        return f"field {body['field']}"
    if case.reason is not None and case.reason not in body["message"]:
        return f"message {body['message'][:200]}"
    return None


def send(client: httpx.Client, case: Case, tokens: dict[str, str]) -> httpx.Response:
    headers = {"Authorization": f"Bearer {tokens[case.role]}"} if case.role else {}
    return client.request(case.method, case.path, headers=headers, **case.request)


def _peak_rss_mb(pid: int) -> tuple[float, float]:
    """(VmHWM, VmRSS) of a process in MiB."""
    fields = dict(line.split(":", 1) for line in Path(f"/proc/{pid}/status").read_text().splitlines() if ":" in line)
    return (int(fields["VmHWM"].split()[0]) / 1024, int(fields["VmRSS"].split()[0]) / 1024)


def run_hostile(concurrency: int = 4, echo=print) -> dict:
    from backend.line import render_line_set, twin_cars

    line_car = twin_cars(render_line_set())[0]
    car = Car.from_files(line_car.frames, model=line_car.model)
    stack = ServiceStack()
    try:
        stack.start(workers=0)
        settings = stack.settings
        with httpx.Client(base_url=stack.url, timeout=120) as client:
            admin = client.post("/api/v1/auth/login", json=stack.creds["admin"]).json()["token"]
            mes = client.post("/api/v1/api-keys", json={"name": "hostile-mes", "role": "mes"},
                              headers={"Authorization": f"Bearer {admin}"}).json()["key"]
            tokens = {"admin": admin, "station": stack.creds["line_key"], "mes": mes}
            _, baseline_mb = _peak_rss_mb(stack.api.pid)
            memory = memory_cases(car, settings.max_upload_bytes, settings.max_frames_per_wheel)
            sequential = (frame_cases(car) + field_cases(car) + param_cases() + account_cases()
                          + throttle_cases(settings.login_failures_per_user) + webhook_cases())
            results = []

            def run(case: Case) -> dict:
                try:
                    resp = send(client, case, tokens)
                except httpx.HTTPError as exc:  # a dropped connection is a failure, like a 5xx
                    return {"name": case.name, "class": case.kind, "status": None, "problem": repr(exc)}
                return {"name": case.name, "class": case.kind, "status": resp.status_code,
                        "problem": check_answer(case, resp)}

            # the memory class at once, `concurrency` copies of each: what the upload slots bound
            with ThreadPoolExecutor(concurrency) as pool:
                results += list(pool.map(run, [c for c in memory for _ in range(concurrency)]))
            results += [run(c) for c in sequential]
        peak_mb, _ = _peak_rss_mb(stack.api.pid)
        with stack.sessions() as db:
            stored = (db.scalar(select(func.count()).select_from(Inspection))
                      + db.scalar(select(func.count()).select_from(Frame)))
        stored += sum(1 for p in settings.frames_dir.rglob("*") if p.is_file()) if settings.frames_dir.exists() else 0
    finally:
        stack.close()
    failures = [r for r in results if r["problem"]]
    for r in failures:
        echo(f"  {r['class']}/{r['name']}: {r['problem']}")
    return {"requests": len(results), "status_5xx": sum(1 for r in results if r["status"] is None or r["status"] >= 500),
            "peak_api_mb": round(peak_mb, 1), "baseline_api_mb": round(baseline_mb, 1),
            "stored_partial": stored, "unexpected": len(failures),
            "max_upload_bytes": settings.max_upload_bytes, "max_concurrent_uploads": settings.max_concurrent_uploads,
            "concurrency": concurrency, "cases": results}


def format_hostile(report: dict) -> str:
    by_class: dict[str, list[int]] = {}
    for r in report["cases"]:
        by_class.setdefault(r["class"], []).append(r["status"] or 0)
    lines = [f"{'class':<10} {'requests':>8} {'4xx':>5} {'5xx':>5}"]
    for kind, statuses in by_class.items():
        lines.append(f"{kind:<10} {len(statuses):>8} {sum(400 <= s < 500 for s in statuses):>5} "
                     f"{sum(s >= 500 or s == 0 for s in statuses):>5}")
    lines.append(f"requests {report['requests']}, 5xx {report['status_5xx']}, unexpected answers "
                 f"{report['unexpected']}, stored by refused requests {report['stored_partial']}")
    lines.append(f"API process: {report['baseline_api_mb']} MiB after start, peak {report['peak_api_mb']} MiB "
                 f"({report['max_concurrent_uploads']} upload slots, {report['concurrency']} concurrent memory "
                 f"requests, bodies up to {report['max_upload_bytes'] // 2**20} MiB)")
    return "\n".join(lines)
