"""The hub detector network and its loss (PyTorch; training and export only, never on a worker).

A compact one-stage anchor-free detector: a plain conv backbone to stride 32, a top-down merge
back to stride 8 (the rim disc spans ~110 input px, so the cells near its centre need context
of the whole disc), and per stride-8 cell a centre score (CenterNet-style Gaussian target,
focal loss) and the distances to the box's four sides (FCOS-style, GIoU + L1 loss).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from workers.vision.detector import INPUT_HEIGHT, INPUT_WIDTH, STRIDE

BOX_UNIT = 64.0  # side distances are predicted in units of 64 input px (a rim is ~1 unit each way)


def conv(c_in: int, c_out: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(c_in, c_out, 3, stride, 1, bias=False), nn.BatchNorm2d(c_out), nn.ReLU(inplace=True))


class HubNet(nn.Module):
    def __init__(self, width: int = 16) -> None:
        super().__init__()
        w = width
        self.stem = nn.Sequential(conv(1, w // 2, 2), conv(w // 2, w, 2), conv(w, w))  # stride 4
        self.s8 = nn.Sequential(conv(w, 2 * w, 2), conv(2 * w, 2 * w))
        self.s16 = nn.Sequential(conv(2 * w, 4 * w, 2), conv(4 * w, 4 * w))
        self.s32 = nn.Sequential(conv(4 * w, 6 * w, 2), conv(6 * w, 6 * w))
        self.lat16 = nn.Conv2d(4 * w, 2 * w, 1)
        self.lat32 = nn.Conv2d(6 * w, 2 * w, 1)
        self.head = conv(2 * w, 2 * w)
        self.score = nn.Conv2d(2 * w, 1, 1)
        self.sides = nn.Conv2d(2 * w, 4, 1)
        nn.init.constant_(self.score.bias, -4.0)  # start near "no rim anywhere" (focal-loss prior)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """x (B, 1, H, W) in [0, 1] -> score logits (B, 1, H/8, W/8), side distances (B, 4, H/8, W/8)."""
        c8 = self.s8(self.stem(x))
        c16 = self.s16(c8)
        c32 = self.s32(c16)
        p16 = self.lat16(c16) + F.interpolate(self.lat32(c32), size=c16.shape[-2:], mode="nearest")
        p8 = c8 + F.interpolate(p16, size=c8.shape[-2:], mode="nearest")
        h = self.head(p8)
        return self.score(h), F.softplus(self.sides(h)) * BOX_UNIT


def cell_centres(height: int, width: int, device=None) -> tuple[torch.Tensor, torch.Tensor]:
    """Input-pixel coordinates of the stride-8 cell centres (pixel centres at integers)."""
    ys = torch.arange(height, device=device, dtype=torch.float32) * STRIDE + (STRIDE - 1) / 2
    xs = torch.arange(width, device=device, dtype=torch.float32) * STRIDE + (STRIDE - 1) / 2
    return torch.meshgrid(ys, xs, indexing="ij")


class ExportedHubNet(nn.Module):
    """What the ONNX file holds: sigmoid scores and boxes x0 y0 x1 y1 in input pixels."""

    def __init__(self, net: HubNet) -> None:
        super().__init__()
        self.net = net
        cy, cx = cell_centres(INPUT_HEIGHT // STRIDE, INPUT_WIDTH // STRIDE)
        self.register_buffer("cx", cx)
        self.register_buffer("cy", cy)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.outputs(*self.net(x))

    def outputs(self, logits: torch.Tensor, sides: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The network's raw maps -> the file's outputs (scores, boxes)."""
        return torch.sigmoid(logits), sides_to_boxes(sides, self.cx, self.cy)


def sides_to_boxes(sides: torch.Tensor, cx: torch.Tensor, cy: torch.Tensor) -> torch.Tensor:
    """Each cell's distances to the box sides (B, 4, h, w) -> boxes x0 y0 x1 y1 in input px."""
    return torch.stack([cx - sides[:, 0], cy - sides[:, 1], cx + sides[:, 2], cy + sides[:, 3]], 1)


def targets(boxes: list[torch.Tensor], height: int, width: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Per image a list of boxes (N, 4) in input px -> Gaussian centre heatmap (B, 1, h, w),
    the box each cell answers for (B, 4, h, w), and the regression weight of each cell (B, 1, h, w)."""
    cy, cx = cell_centres(height, width)
    heat = torch.zeros(len(boxes), 1, height, width)
    target_box = torch.zeros(len(boxes), 4, height, width)
    weight = torch.zeros(len(boxes), 1, height, width)
    for i, b in enumerate(boxes):
        for x0, y0, x1, y1 in b.tolist():
            bx, by = (x0 + x1) / 2, (y0 + y1) / 2
            # Gaussian of about a sixth of the box: cells well inside the rim, not its edge
            sigma = max(min(x1 - x0, y1 - y0) / 12.0, 0.6 * STRIDE)
            g = torch.exp(-((cx - bx) ** 2 + (cy - by) ** 2) / (2 * sigma**2))
            # the cell nearest the centre is the peak (1.0) for the focal loss
            r, c = min(max(int(by // STRIDE), 0), height - 1), min(max(int(bx // STRIDE), 0), width - 1)
            g[r, c] = 1.0
            closer = g > heat[i, 0]
            heat[i, 0] = torch.where(closer, g, heat[i, 0])
            inside = closer & (g > 0.3)
            for k, v in enumerate((x0, y0, x1, y1)):
                target_box[i, k] = torch.where(inside, torch.tensor(v), target_box[i, k])
            weight[i, 0] = torch.where(inside, g, weight[i, 0])
    return heat, target_box, weight


def focal_loss(logits: torch.Tensor, heat: torch.Tensor, alpha: float = 2.0, beta: float = 4.0) -> torch.Tensor:
    """CenterNet's penalty-reduced focal loss, normalised by the number of objects."""
    p = torch.sigmoid(logits).clamp(1e-4, 1 - 1e-4)
    peak = heat >= 1.0
    pos = -((1 - p) ** alpha) * torch.log(p) * peak
    neg = -((1 - heat) ** beta) * (p**alpha) * torch.log(1 - p) * (~peak)
    return (pos.sum() + neg.sum()) / peak.sum().clamp(min=1)


def box_loss(sides: torch.Tensor, target_box: torch.Tensor, weight: torch.Tensor) -> torch.Tensor:
    """GIoU + L1 (per stride) of each weighted cell's box against the box it answers for."""
    h, w = sides.shape[-2:]
    cy, cx = cell_centres(h, w, sides.device)
    pred = sides_to_boxes(sides, cx, cy)
    m = weight[:, 0] > 0
    if not m.any():
        return sides.sum() * 0.0
    p = pred.permute(0, 2, 3, 1)[m]
    t = target_box.permute(0, 2, 3, 1)[m]
    wgt = weight[:, 0][m]
    ix0, iy0 = torch.max(p[:, 0], t[:, 0]), torch.max(p[:, 1], t[:, 1])
    ix1, iy1 = torch.min(p[:, 2], t[:, 2]), torch.min(p[:, 3], t[:, 3])
    inter = (ix1 - ix0).clamp(min=0) * (iy1 - iy0).clamp(min=0)
    area_p = (p[:, 2] - p[:, 0]) * (p[:, 3] - p[:, 1])
    area_t = (t[:, 2] - t[:, 0]) * (t[:, 3] - t[:, 1])
    union = area_p + area_t - inter
    hull = (torch.max(p[:, 2], t[:, 2]) - torch.min(p[:, 0], t[:, 0])) * (torch.max(p[:, 3], t[:, 3]) - torch.min(p[:, 1], t[:, 1]))
    giou = inter / union - (hull - union) / hull
    # L1 per stride: a side 1 input px off costs 1/8, so the last pixel still pulls (GIoU alone
    # barely sees it on a box of 110 px)
    l1 = (p - t).abs().sum(dim=1) / STRIDE
    return ((1 - giou + l1) * wgt).sum() / wgt.sum()
