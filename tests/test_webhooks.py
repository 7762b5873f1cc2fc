"""Standard Webhooks signing, and delivery with retries against a local receiver."""

from __future__ import annotations

import json

import pytest

from backend.models import WebhookDelivery, WebhookSubscription
from backend.webhooks import attempt_delivery, queue_deliveries, sign, verify
from bench.webhook_receiver import Receiver
from tests.service_support import bearer


def test_signature_matches_the_standard_webhooks_example():
    # the example of the Standard Webhooks specification
    secret = "whsec_MfKQ9r8GKYqrTwjUPD8ILPZIo2LaLaSw"
    sig = sign(secret, "msg_p5jXN8AQM9LWM0D4loKWxJek", 1614265330, '{"test": 2432232314}')
    assert sig == "v1,g0hM9SsE+OTPJTGt/tmIKtSyZlE3uFJELVlNIOLJ1OE="
    headers = {"webhook-id": "msg_p5jXN8AQM9LWM0D4loKWxJek", "webhook-timestamp": "1614265330",
               "webhook-signature": "v1,bm9wZQ== " + sig}
    assert verify(secret, headers, '{"test": 2432232314}', now=1614265330 + 10)
    assert not verify(secret, headers, '{"test": 2432232315}', now=1614265330 + 10)
    assert not verify(secret, headers, '{"test": 2432232314}', now=1614265330 + 3600)  # replayed late


@pytest.mark.parametrize("case", ["wrong_secret", "future_timestamp", "no_signature", "no_id", "no_timestamp",
                                  "timestamp_not_a_number", "signature_of_another_message"])
def test_a_receiver_refuses_what_the_sender_did_not_sign_now(case):
    """verify() as a receiver runs it: the right message passes, and each of these fails."""
    secret, body, ts = "whsec_MfKQ9r8GKYqrTwjUPD8ILPZIo2LaLaSw", '{"event": "inspection.completed"}', 1_800_000_000
    good = {"webhook-id": "msg_1", "webhook-timestamp": str(ts), "webhook-signature": sign(secret, "msg_1", ts, body)}
    assert verify(secret, good, body, now=ts + 1)
    bad = {
        "wrong_secret": dict(good, **{"webhook-signature": sign("whsec_" + "A" * 32, "msg_1", ts, body)}),
        "future_timestamp": dict(good, **{"webhook-timestamp": str(ts + 3600),
                                          "webhook-signature": sign(secret, "msg_1", ts + 3600, body)}),
        "no_signature": {k: v for k, v in good.items() if k != "webhook-signature"},
        "no_id": {k: v for k, v in good.items() if k != "webhook-id"},
        "no_timestamp": {k: v for k, v in good.items() if k != "webhook-timestamp"},
        "timestamp_not_a_number": dict(good, **{"webhook-timestamp": "soon"}),
        "signature_of_another_message": dict(good, **{"webhook-id": "msg_2"}),
    }[case]
    assert not verify(secret, bad, body, now=ts + 1)


@pytest.fixture
def subscribe(client, tokens, service_app):
    made = []

    def _subscribe(url: str) -> dict:
        resp = client.post("/api/v1/webhooks", json={"url": url}, headers=bearer(tokens["mes"]))
        assert resp.status_code == 201, resp.text
        made.append(resp.json()["id"])
        return resp.json()

    yield _subscribe
    for sub_id in made:  # later tests' inspections should not be sent here
        client.delete(f"/api/v1/webhooks/{sub_id}", headers=bearer(tokens["mes"]))


def test_failed_attempts_back_off_exponentially_then_deliver(service_app, subscribe):
    settings = service_app.state.settings
    with Receiver([500, 503]) as rx:
        sub = subscribe(rx.url)
        assert sub["secret"].startswith("whsec_")
        with service_app.state.sessions() as db:
            deliveries = queue_deliveries(db, "inspection.completed", {"id": "test-1", "verdict": "OK"})
            db.commit()
            delivery_id = next(d.id for d in deliveries if d.subscription_id == sub["id"])
        outcomes = []
        for _ in range(3):
            with service_app.state.sessions() as db:
                outcomes.append(attempt_delivery(db, delivery_id, settings))
        assert outcomes == [("pending", settings.webhook_backoff_s), ("pending", 2 * settings.webhook_backoff_s),
                            ("delivered", None)]
        assert len(rx.received) == 3
        ids = {h["webhook-id"] for h, _ in rx.received}
        assert len(ids) == 1  # every retry carries the same id, so the receiver can drop duplicates
        for headers, body in rx.received:
            assert verify(sub["secret"], headers, body)
            assert json.loads(body)["type"] == "inspection.completed"
        with service_app.state.sessions() as db:  # delivered: a late duplicate task sends nothing
            assert attempt_delivery(db, delivery_id, settings) == ("delivered", None)
    assert len(rx.received) == 3


def test_delivery_gives_up_after_max_attempts_and_can_be_redelivered(client, tokens, service_app, subscribe):
    settings = service_app.state.settings
    with Receiver([500] * settings.webhook_max_attempts) as rx:
        sub = subscribe(rx.url)
        with service_app.state.sessions() as db:
            delivery_id = next(d.id for d in queue_deliveries(db, "inspection.completed", {"id": "test-2"})
                               if d.subscription_id == sub["id"])
            db.commit()
        for _ in range(settings.webhook_max_attempts):
            with service_app.state.sessions() as db:
                status, _ = attempt_delivery(db, delivery_id, settings)
        assert status == "failed"
        log = client.get(f"/api/v1/webhooks/{sub['id']}/deliveries", headers=bearer(tokens["mes"])).json()["items"]
        assert log[0]["status"] == "failed" and [a["status_code"] for a in log[0]["attempt_log"]] == \
            [500] * settings.webhook_max_attempts
        again = client.post(f"/api/v1/webhooks/deliveries/{delivery_id}/redeliver", headers=bearer(tokens["mes"]))
        assert again.status_code == 202 and again.json()["status"] == "pending"
        with service_app.state.sessions() as db:
            assert attempt_delivery(db, delivery_id, settings) == ("delivered", None)
            assert db.get(WebhookDelivery, delivery_id).attempts == 1


def test_unreachable_receiver_is_logged_as_an_error(service_app, subscribe):
    sub = subscribe("http://127.0.0.1:9/nothing-listens-here")
    with service_app.state.sessions() as db:
        delivery_id = next(d.id for d in queue_deliveries(db, "inspection.completed", {"id": "t3"})
                           if d.subscription_id == sub["id"])
        db.commit()
    with service_app.state.sessions() as db:
        status, delay = attempt_delivery(db, delivery_id, service_app.state.settings)
        assert status == "pending" and delay > 0
        delivery = db.get(WebhookDelivery, delivery_id)
        # the subscriber reads a fixed word, never the socket error (an internal port-scan oracle)
        assert delivery.attempt_log[0].status_code is None and delivery.attempt_log[0].error == "connection failed"


def test_subscription_rejects_unknown_events(client, tokens):
    resp = client.post("/api/v1/webhooks", json={"url": "http://x", "event_types": ["car.painted"]},
                       headers=bearer(tokens["mes"]))
    assert resp.status_code == 422 and resp.json()["field"] == "event_types"


def test_inactive_subscriptions_get_nothing(service_app, client, tokens, subscribe):
    sub = subscribe("http://127.0.0.1:9/x")
    client.delete(f"/api/v1/webhooks/{sub['id']}", headers=bearer(tokens["mes"]))
    with service_app.state.sessions() as db:
        assert db.get(WebhookSubscription, sub["id"]).active is False
        assert all(d.subscription_id != sub["id"] for d in queue_deliveries(db, "inspection.completed", {}))
        db.rollback()
