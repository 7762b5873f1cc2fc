"""Faults on loopback, bounded: no car lost, none counted twice (bench/faults.py, shortened)."""

from __future__ import annotations

from bench.faults import FAULTS, FaultConfig, run_faults


def test_every_car_is_stored_and_pushed_once_through_every_fault():
    config = FaultConfig(cars=4, api_stop_s=4.0, lost_after_s=3.0, sweep_interval_s=1.0, settle_timeout_s=120.0)
    results = run_faults(config, echo=lambda m: None)
    assert [r["fault"] for r in results] == list(FAULTS)
    for r in results:
        assert (r["submitted"], r["stored"], r["webhooks"], r["duplicated"]) == (4, 4, 4, 0), r
    stop = results[-1]
    assert stop["spooled_during_outage"] == 4 and stop["replayed_in_order"], stop
