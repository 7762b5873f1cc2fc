"""The Celery application: two queues (measuring, webhooks), at-least-once delivery made safe by
idempotent tasks. The broker is Redis in production and kombu's filesystem transport embedded."""

from __future__ import annotations

from celery import Celery
from kombu import Exchange, Queue

from backend.settings import Settings, get_settings

MEASURE_TASK = "wheelarch.measure_inspection"
WEBHOOK_TASK = "wheelarch.deliver_webhook"


def broker_options(settings: Settings) -> dict:
    if settings.uses_filesystem_broker:
        folder = settings.broker_dir / "queue"
        control = settings.broker_dir / "control"
        for d in (folder, control):
            d.mkdir(parents=True, exist_ok=True)
        # one folder in and out: every process on this host reads and writes the same messages
        return {"data_folder_in": str(folder), "data_folder_out": str(folder), "control_folder": str(control),
                "store_processed": False, "polling_interval": 0.05}
    # an unacknowledged message (worker killed mid-task) goes back to the queue after this long
    return {"visibility_timeout": 600}


def make_celery(settings: Settings) -> Celery:
    app = Celery("wheelarch", broker=settings.broker_url, set_as_current=False)
    if settings.uses_filesystem_broker:
        app.conf.broker_transport = "workers.fs_transport:Transport"  # atomic writes (see there)
    app.conf.update(
        broker_transport_options=broker_options(settings),
        broker_connection_retry_on_startup=True,
        task_queues=[Queue(q, Exchange(q, type="direct"), routing_key=q)
                     for q in (settings.measure_queue, settings.webhook_queue)],
        task_default_queue=settings.measure_queue,
        task_routes={MEASURE_TASK: {"queue": settings.measure_queue}, WEBHOOK_TASK: {"queue": settings.webhook_queue}},
        task_ignore_result=True,  # results live in the database, not in a result backend
        task_acks_late=True,  # acknowledge after the work is committed: a crash means redelivery, not loss
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,  # a busy worker does not sit on cars another could measure
        task_soft_time_limit=settings.task_soft_time_limit_s,
        task_time_limit=settings.task_time_limit_s,
        task_serializer="json",
        accept_content=["json"],
        worker_hijack_root_logger=False,
        # the filesystem transport has no fanout worth relying on for remote control
        worker_enable_remote_control=not settings.uses_filesystem_broker,
    )
    return app


def send_measure(app: Celery, settings: Settings, inspection_id: str) -> None:
    app.send_task(MEASURE_TASK, args=[inspection_id], queue=settings.measure_queue)


def send_webhook(app: Celery, settings: Settings, delivery_id: int, countdown: float | None = None) -> None:
    app.send_task(WEBHOOK_TASK, args=[delivery_id], queue=settings.webhook_queue, countdown=countdown)


app = make_celery(get_settings())


def queue_depths(app: Celery, settings: Settings) -> dict[str, int]:
    """Messages waiting per queue; raises when the broker cannot be reached (what /readyz asks)."""
    with app.connection_for_read() as conn:
        conn.ensure_connection(max_retries=1, timeout=3)
        channel = conn.default_channel
        # both transports used here are kombu virtual transports, whose channels count a queue with _size
        return {q: int(channel._size(q)) for q in (settings.measure_queue, settings.webhook_queue)}
