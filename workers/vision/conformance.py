"""Conformance decisions by ISO 14253-1 with the words of OPC 40001-101: OK, NOK, NotDecidable.

A measured height H with its expanded uncertainty U (k = 2) is judged against the car's ride-height
specification (nominal +- process tolerance), never against the gauge's measurement requirement:
- OK: the whole interval H +- U lies inside the specification;
- NOK: the whole interval lies outside it;
- NotDecidable: the interval straddles a limit (re-measure or check by hand), or U itself exceeds
  the measurement requirement (the gauge is not fit for this frame, whatever the height).
Pure functions, no I/O.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

OK, NOK, NOT_DECIDABLE, INCOMPLETE = "OK", "NOK", "NotDecidable", "INCOMPLETE"
WHEEL_VERDICTS = (OK, NOK, NOT_DECIDABLE)
CAR_VERDICTS = (OK, NOK, NOT_DECIDABLE, INCOMPLETE)


@dataclass(frozen=True)
class Decision:
    verdict: str  # OK | NOK | NotDecidable
    # why NotDecidable: no_uncertainty | uncertainty_exceeds_requirement | straddles_limit, or a
    # cross-check across the car (cross_checks): left_right_implausible | unlike_previous_cars
    reason: str | None = None


def decide(height_mm: float, uncertainty_mm: float | None, nominal_mm: float, process_tolerance_mm: float,
           requirement_mm: float) -> Decision:
    """One wheel's decision (ISO 14253-1, conformance zone = specification shrunk by U). A height
    without a stated U cannot be decided: its interval is unknown."""
    if uncertainty_mm is None:
        return Decision(NOT_DECIDABLE, "no_uncertainty")
    if not uncertainty_mm <= requirement_mm:  # NaN fails too
        return Decision(NOT_DECIDABLE, "uncertainty_exceeds_requirement")
    lsl, usl = nominal_mm - process_tolerance_mm, nominal_mm + process_tolerance_mm
    if lsl + uncertainty_mm <= height_mm <= usl - uncertainty_mm:
        return Decision(OK)
    if height_mm < lsl - uncertainty_mm or height_mm > usl + uncertainty_mm:
        return Decision(NOK)
    return Decision(NOT_DECIDABLE, "straddles_limit")


def decide_difference(left_mm: float, left_u_mm: float | None, right_mm: float, right_u_mm: float | None,
                      limit_mm: float) -> Decision:
    """One axle's |left - right| against the recipe's limit. The two heights come from two cameras
    whose errors are taken as independent, so U of the difference adds in quadrature."""
    if left_u_mm is None or right_u_mm is None:
        return Decision(NOT_DECIDABLE, "no_uncertainty")
    difference = abs(left_mm - right_mm)
    u = (left_u_mm**2 + right_u_mm**2) ** 0.5
    if difference + u <= limit_mm:
        return Decision(OK)
    if difference - u > limit_mm:
        return Decision(NOK)
    return Decision(NOT_DECIDABLE, "straddles_limit")


def car_verdict(verdicts: list[str | None]) -> str:
    """A car from its wheels (and axle checks): NOK as soon as one is NOK; INCOMPLETE when a wheel
    has no height (rejected: None) and none is NOK; NotDecidable when one is; else OK."""
    if NOK in verdicts:
        return NOK
    if None in verdicts:
        return INCOMPLETE
    if NOT_DECIDABLE in verdicts:
        return NOT_DECIDABLE
    return OK


# Cross-checks across the car (issue 23). A wrong edge is one wheel's mistake, and it is large (a
# cladding's top lies 20-80 mm above the arch); the car and the line around it are physical:
# - one axle's two wheels stand on one level floor, on springs built alike: beyond this
#   |left - right| one of them is not the arch (or a spring is broken: a person should look either way);
CROSS_AXLE_MM = 25.0
# - the station's previous cars of the model at this wheel: a height this many robust SDs (and at
#   least CROSS_HISTORY_MIN_MM) from their median is unlike the line's process.
CROSS_HISTORY_SDS, CROSS_HISTORY_MIN_MM, CROSS_HISTORY_MIN_CARS = 6.0, 15.0, 10
AXLE_PAIRS = (("FL", "FR"), ("RL", "RR"))
LEFT_RIGHT_IMPLAUSIBLE, UNLIKE_PREVIOUS_CARS = "left_right_implausible", "unlike_previous_cars"
CROSS_CHECK_REASONS = (LEFT_RIGHT_IMPLAUSIBLE, UNLIKE_PREVIOUS_CARS)


def cross_checks(heights: dict[str, float | None], previous: dict[str, list[float]]) -> dict[str, str]:
    """The wheels whose decision a cross-check makes NotDecidable, with the reason: position ->
    left_right_implausible | unlike_previous_cars. heights: this car's measured heights (None:
    rejected); previous: per position, the heights of the station's earlier cars of the model.
    Nothing here changes a height: a doubtful one is shown as measured, and not decided."""
    doubtful: dict[str, str] = {}
    for left, right in AXLE_PAIRS:
        h_left, h_right = heights.get(left), heights.get(right)
        if h_left is not None and h_right is not None and abs(h_left - h_right) > CROSS_AXLE_MM:
            doubtful[left] = doubtful[right] = LEFT_RIGHT_IMPLAUSIBLE
    for position, height in heights.items():
        earlier = previous.get(position, [])
        if height is None or position in doubtful or len(earlier) < CROSS_HISTORY_MIN_CARS:
            continue
        median = float(np.median(earlier))
        robust_sd = 1.4826 * float(np.median(np.abs(np.asarray(earlier) - median)))
        if abs(height - median) > max(CROSS_HISTORY_SDS * robust_sd, CROSS_HISTORY_MIN_MM):
            doubtful[position] = UNLIKE_PREVIOUS_CARS
    return doubtful
