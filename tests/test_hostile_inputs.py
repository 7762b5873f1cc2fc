"""A corpus of hostile inputs: every one refused with a 4xx and a code, never a 5xx; what passes
the API but cannot be measured is stored as a rejection with a reason."""

from __future__ import annotations

import hashlib

import cv2
import numpy as np
import pytest

from bench.hostile import (FIELD_CASES, FRAME_CASES, Case, Car, _encode, account_cases, check_answer, field_cases,
                           frame_cases, memory_cases, param_cases, webhook_cases)
from tests.service_support import bearer, car_form


@pytest.fixture(scope="module")
def car(twin_car) -> Car:
    return Car.from_files({pos: path for pos, (path, _) in twin_car.items()})


def _assert_refused(case: Case, resp) -> None:
    problem = check_answer(case, resp)
    assert problem is None, (case.kind, case.name, problem, resp.text[:300])


def _run(client, case: Case, tokens) -> None:
    headers = {"Authorization": f"Bearer {tokens[case.role]}"} if case.role else {}
    _assert_refused(case, client.request(case.method, case.path, headers=headers, **case.request))


@pytest.fixture(scope="module")
def frame_corpus(car) -> dict[str, Case]:
    return {c.name: c for c in frame_cases(car)}


@pytest.mark.parametrize("name", list(FRAME_CASES))
def test_a_hostile_frame_is_refused_with_a_code(name, frame_corpus, client, tokens):
    _run(client, frame_corpus[name], tokens)


def test_the_memory_class_is_refused_without_decoding_what_is_not_a_camera_frame(car, client, tokens, service_settings,
                                                                              monkeypatch):
    """Frames of another size are refused from their header, never read further; a frame too long
    for the camera is refused unread; the frames that are read whole are read two at a time, and
    the API decodes none of them (the worker does, once)."""
    from wheelarch import files

    checked, live = [], [0]

    def counting(check):
        def run(*args):
            live[0] += 1
            checked.append(live[0])
            try:
                return check(*args)
            finally:
                live[0] -= 1
        return run

    monkeypatch.setattr(files, "_check_png_data", counting(files._check_png_data))
    monkeypatch.setattr(files, "_check_jpeg_data", counting(files._check_jpeg_data))
    monkeypatch.setattr(files, "_decoded", lambda *_: pytest.fail("the API decoded an inspection's frame"))
    for case in memory_cases(car, service_settings.max_upload_bytes, service_settings.max_frames_per_wheel):
        checked.clear()
        _run(client, case, tokens)
        if case.name == "every_frame_read_then_refused":
            # every frame (the last is cut short), at most two at once (the check pool)
            assert len(checked) == len(case.request["files"]) > 4 and max(checked) <= 2
        else:
            assert checked == [], case.name


@pytest.mark.parametrize("name", [*FIELD_CASES, "content_type_100_characters"])
def test_hostile_form_fields_are_refused_with_a_code(name, car, client, tokens):
    _run(client, next(c for c in field_cases(car) if c.name == name), tokens)


def test_zero_length_and_unnamed_parts(client, tokens, twin_car):
    data, files = car_form(twin_car, vin="WHOSTILEPARTS001", positions=("FR", "RL", "RR"))
    for part, code in ((("FL", ("", b"", "application/octet-stream")), "not_an_image"),
                       (("XX", ("x.png", b"123", "image/png")), "unknown_position")):
        resp = client.post("/api/v1/inspections", data=data, files=files + [part], headers=bearer(tokens["station"]))
        assert resp.status_code == 422 and resp.json()["code"] == code and resp.json()["field"] == part[0], resp.text
    raw = client.post("/api/v1/inspections", content=b"--x\r\n\r\n", headers={
        **bearer(tokens["station"]), "content-type": "multipart/form-data; boundary=x"})
    assert 400 <= raw.status_code < 500 and raw.json()["code"], raw.text


RECIPE = {"format": "wheelarch.vehicle_model/1", "code": "HX", "name": "Hostile", "body": "sedan",
          "rim_diameter_mm": 431.8, "lip_offset_mm": 30.0,
          "nominal_mm": {"FL": 765.0, "FR": 765.0, "RL": 770.0, "RR": 770.0}, "tolerance_mm": 1.0}


@pytest.mark.parametrize("bad", ["NaN", "Infinity", "-Infinity", "1e999"])
def test_nan_and_inf_in_recipes_and_calibrations_are_refused(bad, client, tokens):
    admin = {**bearer(tokens["admin"]), "content-type": "application/json"}
    body = (json_text(RECIPE).replace('"tolerance_mm": 1.0', f'"tolerance_mm": {bad}'))
    resp = client.post("/api/v1/vehicle-models", content=body, headers=admin)
    assert resp.status_code == 422, resp.text
    station = client.get("/api/v1/stations/TWIN-1/export", headers=bearer(tokens["admin"])).json()
    camera = json_text(station["cameras"]["FL"])
    camera = camera.replace(f'"k1": {station["cameras"]["FL"]["correction"]["k1"]}', f'"k1": {bad}', 1)
    assert bad in camera
    resp = client.put("/api/v1/stations/TWIN-1/cameras/FL", content=camera, headers=admin)
    assert resp.status_code == 422, resp.text


def test_unknown_fields_in_json_bodies_are_refused(client, tokens):
    resp = client.post("/api/v1/vehicle-models", json={**RECIPE, "code": "HY", "colour": "red"},
                       headers=bearer(tokens["admin"]))
    assert resp.status_code == 422 and "colour" in resp.text, resp.text
    resp = client.post("/api/v1/webhooks", json={"url": "http://127.0.0.1:9/x", "retries": 99},
                       headers=bearer(tokens["mes"]))
    assert resp.status_code == 422 and resp.json()["code"] == "unknown_field", resp.text


def json_text(doc) -> str:
    import json

    return json.dumps(doc)


def test_a_frame_the_api_takes_but_the_pipeline_cannot_measure_is_stored_as_a_rejection(
        client, tokens, twin_car, service_app, service_settings, monkeypatch):
    from workers import tasks
    from backend.storage import FrameStore

    data, files = car_form(twin_car, vin="WHOSTILEWORKER01")
    h, w = cv2.imread(str(twin_car["FL"][0]), cv2.IMREAD_UNCHANGED).shape[:2]
    noise = np.random.default_rng(0).integers(0, 256, (h, w), dtype=np.uint8)
    black = np.zeros((h, w), np.uint8)
    files = [(p, ("noise.png", _encode(".png", noise), "image/png")) if p == "FL" else
             (p, ("black.png", _encode(".png", black), "image/png")) if p == "RR" else (p, part) for p, part in files]
    posted = client.post("/api/v1/inspections", data=data, files=files, headers=bearer(tokens["station"]))
    assert posted.status_code == 202, posted.text
    monkeypatch.setattr(tasks, "_sessions", service_app.state.sessions)
    tasks.process_inspection(posted.json()["id"], FrameStore(service_settings.frames_dir))
    doc = client.get(f"/api/v1/inspections/{posted.json()['id']}", headers=bearer(tokens["viewer"])).json()
    wheels = {w["position"]: w for w in doc["wheels"]}
    assert doc["status"] == "done" and doc["verdict"] in ("INCOMPLETE", "NOK")  # NOK: a measured wheel out of its specification
    for pos in ("FL", "RR"):
        assert wheels[pos]["status"] == "rejected" and wheels[pos]["reason"] and wheels[pos]["arch_height_mm"] is None
    assert wheels["FR"]["status"] == "ok"


@pytest.mark.parametrize("harm", ["missing", "damaged"])
def test_a_stored_frame_gone_or_damaged_on_disk_fails_the_inspection_with_its_event(
        harm, client, tokens, twin_car, service_app, service_settings, monkeypatch):
    """The worker's failure path: a frame file deleted, or changed under its checksum, after the
    API stored it. The inspection is marked failed with the reason, an inspection.failed event is
    stored, and no wheel result is written."""
    from sqlalchemy import select

    from backend.models import Event, WheelResult
    from backend.storage import FrameStore
    from workers import tasks

    data, files = car_form(twin_car, vin=f"WHOSTILEDISK{harm[:4].upper()}")
    image = cv2.imread(str(twin_car["FL"][0]), cv2.IMREAD_UNCHANGED)
    # the same pixels written at another compression: bytes, and so a stored file, of this test's own
    own = cv2.imencode(".png", image, [cv2.IMWRITE_PNG_COMPRESSION, 2 if harm == "missing" else 4])[1].tobytes()
    files = [(p, ("own.png", own, "image/png")) if p == "FL" else (p, part) for p, part in files]
    posted = client.post("/api/v1/inspections", data=data, files=files, headers=bearer(tokens["station"]))
    assert posted.status_code == 202, posted.text
    store = FrameStore(service_settings.frames_dir)
    path = store.path(hashlib.sha256(own).hexdigest())
    if harm == "missing":
        path.unlink()
    else:
        path.write_bytes(own[:-100] + bytes(100))
    monkeypatch.setattr(tasks, "_sessions", service_app.state.sessions)
    assert tasks.process_inspection(posted.json()["id"], store) == []
    doc = client.get(f"/api/v1/inspections/{posted.json()['id']}", headers=bearer(tokens["viewer"])).json()
    assert doc["status"] == "failed" and doc["wheels"] == []
    assert ("No such file" if harm == "missing" else "does not match its checksum") in doc["error"]
    with service_app.state.sessions() as db:
        events = db.scalars(select(Event).where(Event.inspection_id == doc["id"])).all()
        assert [e.kind for e in events] == ["inspection.failed"] and events[0].payload["error"] == doc["error"]
        assert db.scalars(select(WheelResult).where(WheelResult.inspection_id == doc["id"])).first() is None


def test_a_text_field_of_megabytes_is_refused(client, tokens, twin_car):
    data, files = car_form(twin_car, vin="WHOSTILEHUGEMETA")
    data["operator"] = "o" * (2 * 1024 * 1024)
    resp = client.post("/api/v1/inspections", data=data, files=files, headers=bearer(tokens["station"]))
    assert resp.status_code == 400 and resp.json()["code"] == "invalid_multipart", resp.text[:300]


@pytest.mark.parametrize("name", [c.name for c in param_cases()])
def test_hostile_parameters_are_refused_with_a_code(name, client, tokens):
    """Integers past 2**63, times at year 1 and 9999 with offsets, nan/inf/1e308, model codes no
    file name may hold: a 422 naming the parameter, never a 500 or a dropped connection."""
    _run(client, next(c for c in param_cases() if c.name == name), tokens)


@pytest.mark.parametrize("name", [c.name for c in account_cases()])
def test_hostile_accounts_are_refused_with_a_code(name, client, tokens):
    case = next(c for c in account_cases() if c.name == name)
    _run(client, case, tokens)
    if case.path == "/api/v1/users":  # nothing created
        users = client.get("/api/v1/users", headers=bearer(tokens["admin"])).json()["items"]
        assert case.request["json"]["username"] not in {u["username"] for u in users}


@pytest.fixture
def site_blind_client(service_settings):
    """An API like the test one but with no network allowed for webhooks (the tests' allows loopback)."""
    from fastapi.testclient import TestClient

    from backend.app import create_app

    app = create_app(service_settings.model_copy(update={"webhook_allowed_cidrs": []}))
    with TestClient(app) as c:
        yield c
    app.state.engine.dispose()


@pytest.mark.parametrize("name", [c.name for c in webhook_cases()])
def test_webhook_targets_of_this_site_are_refused(name, site_blind_client, tokens):
    _run(site_blind_client, next(c for c in webhook_cases() if c.name == name), tokens)


def test_an_allowed_network_may_be_subscribed(client, tokens):
    resp = client.post("/api/v1/webhooks", json={"url": "http://127.0.0.1:9/allowed"}, headers=bearer(tokens["mes"]))
    assert resp.status_code == 201, resp.text
