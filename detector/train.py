"""Training the hub detector from scratch on CPU, and exporting it to ONNX."""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from detector.data import PHOTO_AUGMENTATION, Augmentation, LabelledImage, augment, to_input
from detector.metrics import detection_report, json_safe
from detector.model import ExportedHubNet, HubNet, box_loss, focal_loss, targets
from workers.vision.detector import INPUT_HEIGHT, INPUT_WIDTH, MIN_SCORE, Letterbox, decode

CHECKPOINT = "model.pt"
ONNX_FILE = "hub_detector.onnx"
HISTORY = "history.jsonl"
KEEP_RULES = ("best", "last")  # TrainConfig.keep


@dataclass
class TrainConfig:
    epochs: int = 60
    batch: int = 16
    lr: float = 3e-3
    weight_decay: float = 1e-4
    patience: int = 10  # epochs without a better validation loss before stopping
    seed: int = 0
    width: int = 16
    threads: int = 1
    steps_per_epoch: int | None = None  # None: one pass over the training images
    progress: bool = True
    twin_aug: Augmentation = field(default_factory=Augmentation)  # the augmentation of the --data frames
    photo_aug: Augmentation = PHOTO_AUGMENTATION  # the augmentation of the --photos frames
    photo_repeat: int = 1  # each --photos frame this many times per pass
    init: Path | None = None  # start from this model (model.pt or an exported ONNX file), not from scratch
    freeze_bn: bool = False  # keep the batch-norm statistics of `init` (fine-tuning)
    # "best": the epoch of the lowest validation loss, with early stopping; "last": every epoch runs
    # and the last is kept (the schedule's annealed end), for a model whose aim is not the validation
    # frames' loss, such as a second stage for real photographs fine-tuned away from the twin
    keep: str = "best"


def _seed(seed: int) -> None:
    torch.manual_seed(seed)  # augmentation and splits draw from their own numpy generators


def _batch(inputs: list[tuple], index: np.ndarray, rng: np.random.Generator | None):
    """inputs: (image, boxes), training's with the Augmentation they take third; rng None: none."""
    images, boxes = [], []
    for i in index:
        image, b = inputs[i][:2]
        if rng is not None:
            image, b = augment(image, b, rng, inputs[i][2])
        images.append(image)
        boxes.append(torch.as_tensor(b, dtype=torch.float32))
    x = torch.from_numpy(np.stack(images)[:, None].astype(np.float32) / 255.0)
    return x, boxes


def _loss(logits: torch.Tensor, sides: torch.Tensor, boxes: list[torch.Tensor]) -> torch.Tensor:
    heat, target_box, weight = targets(boxes, logits.shape[-2], logits.shape[-1])
    return focal_loss(logits, heat) + box_loss(sides, target_box, weight)


@torch.no_grad()
def validate(net: HubNet, inputs: list[tuple[np.ndarray, np.ndarray]], scales: list[Letterbox], batch: int = 16) -> dict:
    """Validation loss and detection metrics (centre error in full-resolution px)."""
    net.eval()
    exported = ExportedHubNet(net).eval()
    losses, preds, truths = [], [], []
    for start in range(0, len(inputs), batch):
        index = np.arange(start, min(start + batch, len(inputs)))
        x, boxes = _batch(inputs, index, None)
        logits, sides = net(x)  # once: the loss and the exported outputs come from the same maps
        losses.append(float(_loss(logits, sides, boxes)) * len(index))
        heat, pred = exported.outputs(logits, sides)
        for k, i in enumerate(index):
            found, scores = decode(heat[k, 0].numpy(), pred[k].numpy())
            preds.append((scales[i].to_full(found), scores))
            truths.append(scales[i].to_full(inputs[i][1]))
    report = detection_report(preds, truths, MIN_SCORE)
    report["loss"] = sum(losses) / len(inputs)
    return report


def prepare_inputs(items: list[LabelledImage], progress: bool) -> tuple[list, list[Letterbox]]:
    from tqdm import tqdm

    inputs, scales = [], []
    for item in tqdm(items, desc="reading", unit="image", disable=not progress):
        small, boxes, lb = to_input(item)
        inputs.append((small, boxes))
        scales.append(lb)
    return inputs, scales


def init_from_onnx(net: HubNet, path: Path) -> HubNet:
    """Load an exported file's weights into `net`. Export folds each batch norm into its conv, so
    the conv takes the folded weights and its batch norm becomes the identity plus the folded bias
    (unit scale, zero mean, unit variance): the same function, to be fine-tuned with frozen
    batch-norm statistics."""
    import onnx
    from onnx import numpy_helper

    model = onnx.load(str(path))
    weights = {t.name: numpy_helper.to_array(t) for t in model.graph.initializer}
    convs = [node for node in model.graph.node if node.op_type == "Conv"]
    state = net.state_dict()
    named = {"net.lat16", "net.lat32", "net.score", "net.sides"}
    folded = [m for m in net.modules() if isinstance(m, torch.nn.Sequential) and len(m) == 3
              and isinstance(m[0], torch.nn.Conv2d) and isinstance(m[1], torch.nn.BatchNorm2d)]
    plain = [c for c in convs if not c.input[1].rsplit(".", 1)[0] in named]
    if len(plain) != len(folded):
        raise ValueError(f"{path}: {len(plain)} folded convolutions, the network has {len(folded)}")
    names = {id(m): n for n, m in net.named_modules()}
    for node, block in zip(plain, folded):
        prefix = names[id(block)]
        w, b = weights[node.input[1]], weights[node.input[2]]
        if tuple(state[f"{prefix}.0.weight"].shape) != w.shape:
            raise ValueError(f"{path}: {node.input[1]} is {w.shape}, {prefix} wants {tuple(state[f'{prefix}.0.weight'].shape)}")
        eps = block[1].eps
        state[f"{prefix}.0.weight"] = torch.from_numpy(w.copy())
        state[f"{prefix}.1.weight"] = torch.ones_like(state[f"{prefix}.1.weight"])
        state[f"{prefix}.1.bias"] = torch.from_numpy(b.copy())
        state[f"{prefix}.1.running_mean"] = torch.zeros_like(state[f"{prefix}.1.running_mean"])
        state[f"{prefix}.1.running_var"] = torch.full_like(state[f"{prefix}.1.running_var"], 1.0 - eps)
    for name in named:
        for kind in ("weight", "bias"):
            key = f"{name}.{kind}"
            state[key[4:]] = torch.from_numpy(weights[key].copy())
    net.load_state_dict(state)
    return net


def _initial_net(config: TrainConfig) -> HubNet:
    if config.init is None:
        return HubNet(config.width)
    if Path(config.init).suffix == ".onnx":
        return init_from_onnx(HubNet(config.width), Path(config.init))
    return load_checkpoint(Path(config.init))


def _train_mode(net: HubNet, freeze_bn: bool) -> None:
    net.train()
    if freeze_bn:
        for m in net.modules():
            if isinstance(m, torch.nn.BatchNorm2d):
                m.eval()


def train(train_items: list[LabelledImage], val_items: list[LabelledImage], out: Path, config: TrainConfig,
          echo=print, photo_items: list[LabelledImage] = ()) -> dict:
    """Train, keep the checkpoint config.keep names (the best validation loss, or the last epoch),
    export it to ONNX; the history.

    `train_items` take config.twin_aug; `photo_items` (real photographs), each config.photo_repeat
    times per pass, take config.photo_aug."""
    from tqdm import tqdm

    if config.keep not in KEEP_RULES:
        raise ValueError(f"keep: expected 'best' or 'last', got '{config.keep}'")
    torch.set_num_threads(config.threads)
    _seed(config.seed)
    rng = np.random.default_rng(config.seed)
    out.mkdir(parents=True, exist_ok=True)
    train_inputs, _ = prepare_inputs(train_items, config.progress)
    train_inputs = [(image, boxes, config.twin_aug) for image, boxes in train_inputs]
    if photo_items:
        photos, _ = prepare_inputs(list(photo_items), config.progress)
        train_inputs += [(image, boxes, config.photo_aug) for image, boxes in photos] * config.photo_repeat
    val_inputs, val_scales = prepare_inputs(val_items, config.progress)
    net = _initial_net(config)
    if net.stem[0][0].out_channels != config.width // 2:
        raise ValueError(f"{config.init}: a network of another width than {config.width}")
    _train_mode(net, config.freeze_bn)
    steps = config.steps_per_epoch or math.ceil(len(train_inputs) / config.batch)
    optimiser = torch.optim.AdamW(net.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimiser, config.lr, total_steps=config.epochs * steps, pct_start=0.1)
    best, best_epoch, history = math.inf, -1, []
    (out / HISTORY).write_text("")
    for epoch in range(1, config.epochs + 1):
        t0 = time.perf_counter()
        order = rng.permutation(np.resize(np.arange(len(train_inputs)), steps * config.batch))
        running = []
        bar = tqdm(range(steps), desc=f"epoch {epoch}/{config.epochs}", unit="batch", disable=not config.progress,
                   leave=False)
        for step in bar:
            x, boxes = _batch(train_inputs, order[step * config.batch:(step + 1) * config.batch], rng)
            loss = _loss(*net(x), boxes)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
            schedule.step()
            running.append(loss.item())
            bar.set_postfix(loss=f"{np.mean(running[-20:]):.3f}")
        val = validate(net, val_inputs, val_scales)
        _train_mode(net, config.freeze_bn)
        row = {"epoch": epoch, "train_loss": float(np.mean(running)), "val_loss": val["loss"], "val_map50": val["map50"],
               "val_map50_95": val["map50_95"], "val_recall": val["recall"],
               "val_center_error_px": val["center_error_px"], "seconds": time.perf_counter() - t0}
        history.append(row)
        with open(out / HISTORY, "a") as fh:
            fh.write(json.dumps(json_safe(row)) + "\n")
        echo(f"epoch {epoch:3d}  loss {row['train_loss']:.4f}  val loss {val['loss']:.4f}  mAP50 {val['map50']:.4f}  "
             f"mAP50-95 {val['map50_95']:.4f}  recall {val['recall']:.4f}  centre {val['center_error_px']:.2f} px  "
             f"{row['seconds']:.0f} s")
        improved = val["loss"] < best
        if improved:
            best, best_epoch = val["loss"], epoch
        if improved or config.keep == "last":
            torch.save({"state_dict": net.state_dict(), "width": config.width, "epoch": epoch, "val": val}, out / CHECKPOINT)
        elif epoch - best_epoch >= config.patience:
            echo(f"early stop: no better validation loss since epoch {best_epoch}")
            break
    export(out / CHECKPOINT, out / ONNX_FILE)
    kept = best_epoch if config.keep == "best" else len(history)
    return {"best_epoch": best_epoch, "best_val_loss": best, "kept_epoch": kept,
            "kept_val_loss": history[kept - 1]["val_loss"], "history": history}


def load_checkpoint(path: Path) -> HubNet:
    state = torch.load(path, map_location="cpu", weights_only=True)
    net = HubNet(state["width"])
    net.load_state_dict(state["state_dict"])
    return net.eval()


def export(checkpoint: Path, onnx_path: Path) -> Path:
    """The checkpoint as ONNX: one grey 240 x 320 frame in, score map and boxes out."""
    net = ExportedHubNet(load_checkpoint(checkpoint)).eval()
    dummy = torch.zeros(1, 1, INPUT_HEIGHT, INPUT_WIDTH)
    onnx_path.parent.mkdir(parents=True, exist_ok=True)
    torch.onnx.export(net, (dummy,), str(onnx_path), input_names=["image"], output_names=["scores", "boxes"],
                      dynamic_axes={"image": {0: "batch"}, "scores": {0: "batch"}, "boxes": {0: "batch"}},
                      opset_version=17, dynamo=False)
    return onnx_path


