"""Stored wheel results of one model and position as CSV, or as Q-DAS AQDEF (.dfq) for SPC tools.

AQDEF layout written: K0100 (characteristics in the file), part K1001/K1002 = vehicle model,
characteristic K2001/K2002 = arch height at the position, K2101 nominal, K2110/K2111 lower/upper
limit, K2142 unit; then per value K0001 value, K0002 attribute (0 = valid), K0004 date/time
(DD.MM.YYYY/HH:MM:SS, UTC like every stored time), K0008 operator, K0010 machine = station, K0014
part ident = VIN. Every value field carries the characteristic index (/1).
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from datetime import datetime

from backend.results import iso

CSV_COLUMNS = ("measured_at", "vin", "station", "operator", "shift", "model", "position", "arch_height_mm",
               "nominal_mm", "tolerance_mm", "deviation_mm", "verdict")


@dataclass(frozen=True)
class ExportRow:
    measured_at: datetime
    vin: str
    station: str
    operator: str | None
    shift: str | None
    model: str
    position: str
    arch_height_mm: float
    nominal_mm: float
    tolerance_mm: float
    deviation_mm: float
    verdict: str


def to_csv(rows: list[ExportRow]) -> str:
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(CSV_COLUMNS)
    for r in rows:
        out.writerow([iso(r.measured_at), r.vin, r.station, r.operator or "",
                      r.shift or "", r.model, r.position, repr(r.arch_height_mm), repr(r.nominal_mm),
                      repr(r.tolerance_mm), repr(r.deviation_mm), r.verdict])
    return buf.getvalue()


def _field(text: str | None) -> str:
    # a K-field value runs to the end of its line
    return (text or "").replace("\r", " ").replace("\n", " ")


def to_dfq(rows: list[ExportRow], model: str, position: str, nominal: float, tolerance: float) -> str:
    lines = ["K0100 1", f"K1001 {_field(model)}", f"K1002 {_field('vehicle model ' + model)}",
             f"K2001/1 H_{position}", f"K2002/1 wheel-arch height {position}", f"K2101/1 {nominal!r}",
             f"K2110/1 {nominal - tolerance!r}", f"K2111/1 {nominal + tolerance!r}", "K2142/1 mm"]
    for r in rows:
        lines += [f"K0001/1 {r.arch_height_mm!r}", "K0002/1 0",
                  f"K0004/1 {r.measured_at.strftime('%d.%m.%Y/%H:%M:%S')}", f"K0008/1 {_field(r.operator)}",
                  f"K0010/1 {_field(r.station)}", f"K0014/1 {_field(r.vin)}"]
    return "\r\n".join(lines) + "\r\n"  # Q-DAS files use CR LF
