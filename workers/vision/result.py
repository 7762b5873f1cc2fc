"""What a measurement returns: a height with its evidence, or a rejection with a reason code."""

from __future__ import annotations

from dataclasses import dataclass, field

# Reason codes a frame can be rejected with (short snake_case, interfaces.md).
REASONS = {
    "unreadable_image": "the file could not be decoded as an image",
    "image_size_mismatch": "the frame's size differs from the camera's calibrated image size",
    "too_dark": "the wheel region is too dark to measure",
    "saturated": "the wheel or lip region is overexposed",
    "blurred": "edges are too soft (focus or motion blur)",
    "no_hub_found": "no rim circle of the recipe's size was found",
    "hub_unexpected_position": "the hub is far from where the station expects it",
    "rim_edge_incomplete": "too little of the rim edge was found, or it is not a circle",
    "rim_edge_ambiguous": "a dark rim's edge against the tyre is not visible; the circle found is not the rim's",
    "lip_out_of_view": "the measuring point on the lip lies outside the image",
    "lip_not_found": "no fender lip edge above the hub",
    "lip_ambiguous": "the lip edge is not consistent along the lip",
    "lip_implausible": "the lip edge found is implausibly far from the recipe's nominal height",
    "no_usable_frame": "none of the wheel's frames could be measured",
    "mser_no_region": "MSER found no hub region inside the hub box (paper method)",
}


class Rejected(Exception):
    """Raised inside a stage: the frame cannot give a trustworthy height."""

    def __init__(self, reason: str, detail: str = ""):
        assert reason in REASONS, reason
        super().__init__(f"{reason}: {detail}" if detail else reason)
        self.reason = reason
        self.detail = detail or REASONS[reason]


@dataclass
class Measurement:
    status: str  # "ok" | "rejected"
    arch_height_mm: float | None = None
    arch_height_raw_mm: float | None = None
    hub_center_px: tuple[float, float] | None = None
    rim_radius_px: float | None = None
    arch_point_px: tuple[float, float] | None = None
    hub_center_mm: tuple[float, float, float] | None = None  # world frame of the camera
    reason: str | None = None
    detail: str | None = None
    localiser: str | None = None
    method: str = "default"
    quality: dict[str, float] = field(default_factory=dict)
    timings_ms: dict[str, float] = field(default_factory=dict)
    # expanded uncertainty U (k = 2) of arch_height_mm, and the standard uncertainties (1 sigma, mm)
    # of the budget's components it combines (workers/vision/uncertainty.py, docs/metrology.md)
    uncertainty_mm: float | None = None
    uncertainty_budget: dict[str, float] = field(default_factory=dict)
    # Evidence for drawing and diagnosis (world mm, not part of the JSON contract).
    rim_edge_px: list[tuple[float, float]] | None = None
    lip_edge_px: list[tuple[float, float]] | None = None

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def to_json(self, image: str) -> dict:
        """The `wheelarch measure --json` line of interfaces.md (a rejection never has a height)."""
        if not self.ok:
            return {"image": image, "status": "rejected", "reason": self.reason, "detail": self.detail,
                    "method": self.method, "localiser": self.localiser, "timings_ms": _rounded(self.timings_ms, 2)}
        # an ok measurement has all of them (the pipeline builds it so)
        assert self.arch_height_mm is not None and self.arch_height_raw_mm is not None
        assert self.hub_center_px and self.rim_radius_px is not None and self.arch_point_px
        return {
            "image": image,
            "status": "ok",
            "arch_height_mm": round(self.arch_height_mm, 3),
            "arch_height_raw_mm": round(self.arch_height_raw_mm, 3),
            # the paper's method states none: null, never a guess
            "uncertainty_mm": None if self.uncertainty_mm is None else round(self.uncertainty_mm, 4),
            "uncertainty_budget": _rounded(self.uncertainty_budget, 4),
            "hub_center_px": [round(v, 3) for v in self.hub_center_px],
            "rim_radius_px": round(self.rim_radius_px, 3),
            "arch_point_px": [round(v, 3) for v in self.arch_point_px],
            "hub_center_mm": [round(v, 3) for v in self.hub_center_mm] if self.hub_center_mm else None,
            "method": self.method,
            "localiser": self.localiser,
            "quality": _rounded(self.quality, 4),
            "timings_ms": _rounded(self.timings_ms, 2),
        }


def _rounded(values: dict[str, float], digits: int) -> dict[str, float]:
    return {k: round(float(v), digits) for k, v in values.items()}


def rejected(reason: str, detail: str = "", **kwargs) -> Measurement:
    return Measurement(status="rejected", reason=reason, detail=detail or REASONS[reason], **kwargs)
