"""End-to-end training of the Neural Motion Planner (paper section 3.3).

    nmp-sumo train --data DIR --preset cpu --out RUN [--resume] [--steps N] [--set key=value ...]
    nmp-sumo train --model ego-motion --data DIR --preset cpu --out RUN_EGO   # the baselines of
    nmp-sumo train --model il --data DIR --preset cpu --out RUN_IL            # paper section 4.1
    torchrun --nproc_per_node 2 training/train.py --data synthetic:64 --preset tiny --out RUN

``--model`` picks what is trained: ``nmp`` (the default, the paper's model and loss), ``ego-motion``
(:class:`nmp_sumo.baselines.ego_motion.EgoMotionMLP`) or ``il``
(:class:`nmp_sumo.baselines.il.ILPlanner`); the baselines are trained with the imitation loss
(mean squared error of the future positions, logged as ``planning``; ``cls`` and ``reg`` are 0)
and share the checkpoints, resume, validation and TensorBoard logs of the NMP.

``--data DIR`` opens the dataset directory's ``train`` and ``val`` splits
(:func:`nmp_sumo.dataset.open_dataset`) and uses its rule violations for the gamma term;
``--data synthetic:N`` trains on N samples of :class:`nmp_sumo.sample.SyntheticDataset` (tests and
benchmarks only).  ``--set`` takes any :class:`TrainConfig` field (``lr=3e-4``) or loss field
(``loss.use_gamma=false``); the paper's Table 2 ablations are ``detection_only=true``,
``planning_only=true``, ``input_sweeps=5`` and ``loss.use_gamma=false``.  ``trainable=perception_heads``
(with ``detection_only=true`` and ``init_from``) fine-tunes only the detection / forecast heads and
leaves the cost volume bit-identical.

Writes under ``RUN/``: ``step_XXXXXX.pt`` every ``ckpt_every`` steps and ``last.pt`` (atomically;
each carries the preset, the train config, the step, model / optimizer / scheduler / RNG state),
``losses.jsonl`` (one line per step), ``val.jsonl`` and TensorBoard logs in ``RUN/tb``.

Determinism: the model is initialised from ``seed``; the global batch of step ``s`` is a slice of
a seeded permutation of the dataset, and the negatives of sample ``i`` at step ``s`` come from
the seed ``(seed, s, i)`` -- so a resumed run and a DDP run (each of R processes takes a 1/R slice
of the same global batch; BatchNorm statistics are synchronized) follow the same trajectory.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist

from nmp_sumo.anchors import build_targets, make_anchors
from nmp_sumo.baselines.ego_motion import EgoMotionMLP, imitation_loss
from nmp_sumo.baselines.il import ILPlanner
from nmp_sumo.config import Preset, get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.losses import LossConfig, Losses, Negatives, ViolationFn, flatten_logits, sample_negatives, \
    stack_targets, total_loss
from nmp_sumo.model import NMP, legacy_input_norm
from nmp_sumo.sample import Batch, SampleDataset, SyntheticDataset, collate
from nmp_sumo.sampler import plan

MODELS = ("nmp", "ego-motion", "il")  # what ``TrainConfig.model`` may name


TRAINABLE = ("all", "perception_heads")
PERCEPTION_HEADS = ("cls_head", "reg_head")  # the NMP's modules that perception_heads trains


def apply_trainable(model: torch.nn.Module, cfg: "TrainConfig") -> None:
    """Freeze what ``cfg.trainable`` leaves out (``requires_grad``; call once, before the optimizer)."""
    if cfg.trainable == "perception_heads":
        for name, p in model.named_parameters():
            p.requires_grad_(name.split(".")[0] in PERCEPTION_HEADS)


def train_mode(model: torch.nn.Module, cfg: "TrainConfig") -> None:
    """``model.train()``, with the frozen modules kept in eval mode (BatchNorm statistics fixed)."""
    model.train()
    if cfg.trainable == "perception_heads":
        for name, mod in model.named_children():
            if name not in PERCEPTION_HEADS:
                mod.eval()


@dataclass(frozen=True)
class TrainConfig:
    """Everything about a training run except the sizes (those are the preset's)."""

    preset: str = "cpu"
    model: str = "nmp"  # "nmp", "ego-motion" or "il" (the learned baselines)
    seed: int = 0
    steps: int = 20_000  # optimizer steps
    batch_size: int = 8  # global batch (split over DDP processes)
    lr: float = 1e-3  # peak learning rate
    weight_decay: float = 1e-4
    warmup_steps: int = 200  # linear warm-up, then cosine decay to min_lr_ratio * lr
    min_lr_ratio: float = 0.05
    grad_clip: float = 10.0  # max global grad norm
    val_every: int = 1000  # steps (0 = never)
    val_batches: int = 10
    ckpt_every: int = 1000  # steps (last.pt is also written at the end)
    num_workers: int = 0  # DataLoader worker processes
    detection_only: bool = False  # ablation: no planning loss
    planning_only: bool = False  # ablation: no perception loss
    input_sweeps: int = 0  # 0 = the preset's T'; fewer = the "5 sweeps" ablation
    map_channels: int = 0  # M; 0 = take it from the dataset
    plan_samples: int = 1000  # candidates per validation plan
    init_from: str = ""  # checkpoint whose weights start this run (fine-tuning); "" = random init
    # what the optimizer updates: "all", or "perception_heads" (only the detection / forecast
    # heads; backbone and cost head frozen, their BatchNorm statistics too, so a fine-tune from
    # ``init_from`` leaves the cost volume -- the planner -- bit-identical; needs detection_only)
    trainable: str = "all"
    # the detector's operating point: detections at least this probable are the ones kept for
    # Table 1 (forecasting) and as the Manual-cost baseline's obstacles; it travels with the
    # checkpoint (``export_checkpoint(..., det_threshold=...)`` sets it from a validation eval)
    det_threshold: float = 0.5
    tensorboard: bool = True
    progress: bool = True
    loss: LossConfig = field(default_factory=LossConfig)

    def __post_init__(self) -> None:
        get_preset(self.preset)
        if self.model not in MODELS:
            raise ValueError(f"model: unknown model {self.model!r}, expected one of {', '.join(MODELS)}")
        if self.model != "nmp" and (self.detection_only or self.planning_only):
            raise ValueError(f"model: detection_only / planning_only are NMP ablations, not for "
                             f"{self.model!r}")
        for name in ("steps", "batch_size", "val_batches", "plan_samples"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: must be >= 1, got {getattr(self, name)}")
        for name in ("warmup_steps", "val_every", "ckpt_every", "num_workers", "input_sweeps",
                     "map_channels"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: must be >= 0, got {getattr(self, name)}")
        if self.lr <= 0:
            raise ValueError(f"lr: must be > 0, got {self.lr}")
        if not 0 <= self.det_threshold <= 1:
            raise ValueError(f"det_threshold: must be in [0, 1], got {self.det_threshold}")
        if self.detection_only and self.planning_only:
            raise ValueError("detection_only: cannot be combined with planning_only")
        if self.trainable not in TRAINABLE:
            raise ValueError(f"trainable: expected one of {', '.join(TRAINABLE)}, got {self.trainable!r}")
        if self.trainable == "perception_heads" and (self.model != "nmp" or not self.detection_only):
            raise ValueError("trainable: perception_heads trains only the NMP's perception header; "
                             "it needs model=nmp and detection_only=true")
        if self.trainable == "perception_heads" and not self.init_from:
            raise ValueError("trainable: perception_heads fine-tunes a trained model; it needs init_from")

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @staticmethod
    def from_dict(d: dict) -> "TrainConfig":
        d = dict(d)
        loss = dict(d.pop("loss"))
        loss["reg_weights"] = tuple(loss["reg_weights"])
        return TrainConfig(**d, loss=LossConfig(**loss))


@dataclass(frozen=True)
class TrainResult:
    step: int  # optimizer steps completed
    losses: list[float]  # total training loss of each step run in this call (global batch mean)
    out_dir: Path


class NonFiniteLoss(UserError):
    """The loss became NaN/Inf; the message names the step and the batch's sample indices."""


# --- sizes ------------------------------------------------------------------------------------

def run_preset(cfg: TrainConfig) -> Preset:
    """The preset with the run's input sweeps (the "5 sweeps" ablation changes T')."""
    base = get_preset(cfg.preset)
    if cfg.input_sweeps and cfg.input_sweeps != base.time.num_sweeps:
        return dataclasses.replace(base, time=dataclasses.replace(base.time,
                                                                  num_sweeps=cfg.input_sweeps))
    return base


def in_channels(preset: Preset, map_channels: int) -> int:
    return preset.grid.Z * preset.time.num_sweeps + map_channels


def select_channels(inputs: torch.Tensor, z: int, sweeps: int, map_channels: int) -> torch.Tensor:
    """Keep the first ``sweeps`` sweeps (the most recent) and the map: ``(B, C, H, W)``."""
    if inputs.shape[1] == z * sweeps + map_channels:
        return inputs
    return torch.cat([inputs[:, :z * sweeps], inputs[:, inputs.shape[1] - map_channels:]], 1)


def build_model(cfg: TrainConfig, preset: Preset, in_ch: int) -> torch.nn.Module:
    """The network that ``cfg.model`` names, freshly initialised (seed it before calling)."""
    if cfg.model == "ego-motion":
        return EgoMotionMLP(preset.time.num_sweeps, preset.time.num_plan_steps)
    m = in_ch - preset.grid.Z * preset.time.num_sweeps  # the map channels, after the LiDAR's
    if cfg.model == "il":
        return ILPlanner(preset, in_ch, map_channels=m)
    return NMP(preset, in_ch, map_channels=m)


def predict_positions(model: torch.nn.Module, kind: str, inputs: torch.Tensor,
                      ego_past: torch.Tensor | None) -> torch.Tensor:
    """Future ego positions ``(B, T, 2)`` [m] of a baseline network of ``kind`` "ego-motion" or
    "il" (``model`` may be wrapped in DDP)."""
    if ego_past is None:
        raise UserError("ego_past: the ego-motion and IL baselines need the ego's past positions "
                        "(Sample.ego_past), and this dataset's samples have none")
    if kind == "il":
        return model(inputs, ego_past)
    return model(ego_past)


def check_dataset(ds: SampleDataset, preset: Preset, name: str) -> None:
    base = get_preset(preset.name)
    if ds.grid != preset.grid:
        raise UserError(f"{name}: dataset grid {ds.grid.H}x{ds.grid.W}x{ds.grid.Z} "
                        f"({ds.grid}) differs from preset {preset.name!r} "
                        f"{preset.grid.H}x{preset.grid.W}x{preset.grid.Z}")
    if ds.time.num_plan_steps != preset.time.num_plan_steps or ds.time.plan_dt != preset.time.plan_dt:
        raise UserError(f"{name}: dataset has T={ds.time.num_plan_steps} at {ds.time.plan_dt} s, "
                        f"preset {preset.name!r} T={preset.time.num_plan_steps} at "
                        f"{preset.time.plan_dt} s")
    if ds.time.num_sweeps < preset.time.num_sweeps or ds.time.num_sweeps != base.time.num_sweeps:
        raise UserError(f"{name}: dataset has {ds.time.num_sweeps} sweeps, preset "
                        f"{preset.name!r} needs {base.time.num_sweeps}")


# --- data -------------------------------------------------------------------------------------

@dataclass
class Prepared:
    """One step's local batch with its anchor targets and negative trajectories."""

    step: int
    batch: Batch
    targets: tuple[torch.Tensor, ...]  # () for the baselines
    negatives: Negatives | None  # None for the baselines


class _Indexed(torch.utils.data.Dataset):
    """``(step, i)`` -> ``(step, i, sample)``."""

    def __init__(self, ds: SampleDataset) -> None:
        self.ds = ds

    def __len__(self) -> int:
        return len(self.ds)

    def __getitem__(self, key: tuple[int, int]):
        step, i = key
        return step, i, self.ds[i]


def negative_seed(seed: int, step: int, index: int) -> int:
    """The seed of sample ``index``'s negatives at ``step`` (-1: validation)."""
    return int(np.random.SeedSequence([seed, step + 1, index]).generate_state(1)[0])


class PrepareBatch:
    """collate + anchor targets + negatives (runs in DataLoader workers)."""

    def __init__(self, preset: Preset, cfg: TrainConfig, violation_fn: ViolationFn | None) -> None:
        self.preset, self.cfg, self.violation_fn = preset, cfg, violation_fn
        self.anchors = make_anchors(preset.grid)

    def __call__(self, items: list) -> Prepared:
        step = items[0][0]
        batch = collate([(i, s) for _, i, s in items])
        if self.cfg.model != "nmp":  # the baselines learn from the demonstration alone
            return Prepared(step, batch, (), None)
        boxes, valid = batch.gt_boxes.numpy().astype(np.float64), batch.gt_valid.numpy()
        pts = batch.gt_points.numpy()
        tg = [build_targets(self.anchors, boxes[b], valid[b], pts[b], self.cfg.loss.min_points)
              for b in range(len(batch))]
        seeds = [negative_seed(self.cfg.seed, step, int(i)) for i in batch.index]
        neg = sample_negatives(batch, self.preset.time, self.cfg.loss, seeds, self.violation_fn)
        return Prepared(step, batch, stack_targets(tg, torch.device("cpu")), neg)


class StepBatches(torch.utils.data.Sampler):
    """Yields, for each step from ``start``, this rank's slice of the global batch."""

    def __init__(self, n: int, cfg: TrainConfig, start: int, stop: int, rank: int, world: int) -> None:
        self.n, self.cfg, self.start, self.stop = n, cfg, start, stop
        self.rank, self.world = rank, world
        self.local = cfg.batch_size // world

    def global_indices(self, step: int) -> np.ndarray:
        b = self.cfg.batch_size
        first = step * b
        out = []
        while len(out) < b:
            epoch, off = divmod(first + len(out), self.n)
            perm = np.random.default_rng([self.cfg.seed, epoch]).permutation(self.n)
            out.extend(perm[off:off + b - len(out)].tolist())
        return np.asarray(out)

    def __iter__(self):
        for step in range(self.start, self.stop):
            g = self.global_indices(step)
            yield [(step, int(i)) for i in g[self.rank * self.local:(self.rank + 1) * self.local]]

    def __len__(self) -> int:
        return max(0, self.stop - self.start)


# --- checkpoints ------------------------------------------------------------------------------

def _atomic_save(obj: dict, path: Path) -> None:
    tmp = path.with_name(path.name + ".tmp")
    torch.save(obj, tmp)
    os.replace(tmp, path)


def save_checkpoint(out_dir: Path, step: int, model: torch.nn.Module, opt, sched,
                    cfg: TrainConfig, map_channels: int, numbered: bool) -> Path:
    """Write ``last.pt`` (and ``step_XXXXXX.pt`` if ``numbered``) atomically."""
    ck = {"preset": get_preset(cfg.preset).to_dict(), "train_cfg": cfg.to_dict(), "step": step,
          "map_channels": map_channels, "model_kind": cfg.model,
          "in_channels": in_channels(run_preset(cfg), map_channels),
          "model": model.state_dict(), "optimizer": opt.state_dict(),
          "scheduler": sched.state_dict(), "rng": {"torch": torch.get_rng_state()}}
    last = out_dir / "last.pt"
    if numbered:
        p = out_dir / f"step_{step:06d}.pt"
        _atomic_save(ck, p)
        tmp = last.with_name("last.pt.tmp")
        shutil.copyfile(p, tmp)
        os.replace(tmp, last)
        return p
    _atomic_save(ck, last)
    return last


def export_checkpoint(src: str | Path, dst: str | Path, half: bool = True,
                      det_threshold: float | None = None) -> Path:
    """A weights-only copy of a checkpoint (no optimizer / scheduler / RNG state; float16
    weights when ``half``) that :func:`load_checkpoint` reads like the original: what ships
    inside the package.  ``det_threshold`` replaces the detector's operating point."""
    ck = _read_checkpoint(Path(src))
    out = {k: ck[k] for k in ("preset", "train_cfg", "step", "map_channels", "model_kind", "in_channels")}
    if det_threshold is not None:
        out["train_cfg"] = {**ck["train_cfg"], "det_threshold": float(det_threshold)}
        TrainConfig.from_dict(out["train_cfg"])  # checks it
    out["model"] = {k: (v.half() if half and v.is_floating_point() else v) for k, v in ck["model"].items()}
    _atomic_save(out, Path(dst))
    return Path(dst)


def checkpoint_kind(path: str | Path) -> str:
    """Which model a checkpoint holds (``nmp``, ``ego-motion``, ``il``), without building it."""
    ck = _read_checkpoint(Path(path))
    if not isinstance(ck, dict) or "train_cfg" not in ck:
        raise UserError(f"checkpoint: {path} is not an nmp-sumo checkpoint")
    return str(ck.get("model_kind", "nmp"))


def _read_checkpoint(path: Path) -> dict:
    try:
        return torch.load(path, map_location="cpu", weights_only=False)
    except FileNotFoundError:
        raise UserError(f"checkpoint: {path} does not exist") from None
    except Exception as e:  # a truncated or foreign file
        raise UserError(f"checkpoint: {path} is not a readable checkpoint ({' '.join(str(e).split())[:120]})") from None


def _rescaled_init(state: dict, model: torch.nn.Module) -> dict:
    """Initial weights ``state`` for ``model`` with the model's own input normalization: where
    the two scale an input channel differently (a checkpoint from before :class:`InputNorm` has
    all ones), the first convolution's filters of that channel are rescaled so that the network
    computes the same function."""
    out = legacy_input_norm(state, model)
    for key, new in model.state_dict().items():
        if not key.endswith("input_norm.scale"):
            continue
        conv = key[: -len("input_norm.scale")] + "block1.0.weight"
        ratio = (out[key] / new).to(out[conv].dtype)
        out[conv] = out[conv] * ratio[None, :, None, None]
        out[key] = new.clone()
    return out


def load_checkpoint(path: str | Path) -> tuple[torch.nn.Module, Preset, TrainConfig, int]:
    """Rebuild the model from a checkpoint alone: ``(model in eval mode, preset, cfg, step)``.

    The model is the one ``cfg.model`` names (:class:`NMP`, :class:`EgoMotionMLP` or
    :class:`ILPlanner`); the preset is the run's (its ``num_sweeps`` is the run's input sweeps)."""
    ck = _read_checkpoint(Path(path))
    cfg = TrainConfig.from_dict(ck["train_cfg"])
    stored = Preset.from_dict(ck["preset"])
    if stored != get_preset(cfg.preset):
        raise UserError(f"checkpoint: {path} was written with a preset {stored.name!r} that "
                        f"differs from this version's {cfg.preset!r}")
    preset = run_preset(cfg)
    model = build_model(cfg, preset, ck["in_channels"])
    state = {k: (v.float() if v.is_floating_point() else v) for k, v in ck["model"].items()}
    model.load_state_dict(legacy_input_norm(state, model))
    model.eval()
    return model, preset, cfg, int(ck["step"])


# --- training ---------------------------------------------------------------------------------

def _lr_lambda(cfg: TrainConfig):
    def f(step: int) -> float:
        if step < cfg.warmup_steps:
            return (step + 1) / cfg.warmup_steps
        p = (step - cfg.warmup_steps) / max(1, cfg.steps - cfg.warmup_steps)
        return cfg.min_lr_ratio + (1 - cfg.min_lr_ratio) * 0.5 * (1 + math.cos(math.pi * min(1.0, p)))
    return f


def _dist_setup() -> tuple[int, int, torch.device]:
    world = int(os.environ.get("WORLD_SIZE", "1"))
    cuda = torch.cuda.is_available()
    if world > 1 and not dist.is_initialized():
        dist.init_process_group("nccl" if cuda else "gloo")
    rank = dist.get_rank() if dist.is_initialized() else 0
    if cuda:
        local = int(os.environ.get("LOCAL_RANK", "0"))
        torch.cuda.set_device(local)
        return rank, world, torch.device("cuda", local)
    return rank, world, torch.device("cpu")


def _mean_over_ranks(x: torch.Tensor, world: int) -> torch.Tensor:
    if world > 1:
        x = x.clone()
        dist.all_reduce(x)
        x /= world
    return x


def _step_losses(model, prep: Prepared, preset: Preset, cfg: TrainConfig, device,
                 map_channels: int) -> Losses:
    batch = prep.batch.to(device)
    x = select_channels(batch.inputs, preset.grid.Z, preset.time.num_sweeps, map_channels)
    if cfg.model != "nmp":
        return _baseline_losses(model, cfg.model, x, batch)
    out = model(x)
    targets = None if cfg.planning_only else tuple(t.to(device) for t in prep.targets)
    neg = None if cfg.detection_only else prep.negatives
    return total_loss(out, batch, targets, neg, preset.grid, cfg.loss)


def _baseline_losses(model, kind: str, x: torch.Tensor, batch: Batch) -> Losses:
    """The imitation loss of a baseline, in the :class:`Losses` slots (as ``planning``)."""
    pred = predict_positions(model, kind, x, batch.ego_past)
    il = imitation_loss(pred, batch.demo).mean()
    zero = il * 0.0
    return Losses(total=il, perception=zero, cls=zero, reg=zero, planning=il)


def _val_batches(ds: SampleDataset, cfg: TrainConfig):
    """The validation batches: ``val_batches x batch_size`` indices spread evenly over the whole
    split (its first samples would all come from one episode), in runs of ``batch_size``."""
    b = max(1, cfg.batch_size)
    n = min(len(ds), cfg.val_batches * b)
    if n == 0:
        return
    idx = np.unique(np.round(np.linspace(0, len(ds) - 1, n)).astype(np.int64)).tolist()
    for k in range(0, len(idx), b):
        yield idx[k:k + b]


def _validate_baseline(model, ds: SampleDataset, preset: Preset, cfg: TrainConfig, device,
                       map_channels: int) -> dict[str, float]:
    """Imitation loss and the L2 to the demonstration at the horizon [m] of a baseline."""
    model.eval()
    sums = {"total": 0.0, "planning": 0.0, "plan_l2_end": 0.0}
    count = 0
    with torch.no_grad():
        for idx in _val_batches(ds, cfg):
            batch = collate([(i, ds[i]) for i in idx]).to(device)
            x = select_channels(batch.inputs, preset.grid.Z, preset.time.num_sweeps, map_channels)
            pred = predict_positions(model, cfg.model, x, batch.ego_past)
            il = float(imitation_loss(pred, batch.demo).mean())
            end = float(torch.linalg.vector_norm(pred[:, -1] - batch.demo[:, -1], dim=-1).mean())
            for key, v in (("total", il), ("planning", il), ("plan_l2_end", end)):
                sums[key] += v
            count += 1
    train_mode(model, cfg)
    return {key: v / max(1, count) for key, v in sums.items()}


def validate(model: torch.nn.Module, ds: SampleDataset, preset: Preset, cfg: TrainConfig, device,
             map_channels: int, violation_fn: ViolationFn | None = None) -> dict[str, float]:
    """Mean losses over ``val_batches`` batches, the plan's L2 to the demonstration at the
    horizon [m] and the recall of vehicle anchors at p > 0.5 (baselines: imitation loss and L2)."""
    if cfg.model != "nmp":
        return _validate_baseline(model, ds, preset, cfg, device, map_channels)
    prep_fn = PrepareBatch(preset, cfg, violation_fn)
    model.eval()
    sums: dict[str, float] = {}
    count = hits = positives = 0
    with torch.no_grad():
        for idx in _val_batches(ds, cfg):
            prep = prep_fn([(-1, i, ds[i]) for i in idx])
            batch = prep.batch.to(device)
            x = select_channels(batch.inputs, preset.grid.Z, preset.time.num_sweeps, map_channels)
            out = model(x)
            ls = total_loss(out, batch, tuple(t.to(device) for t in prep.targets),
                            prep.negatives, preset.grid, cfg.loss)
            label = prep.targets[0].to(device)
            p = torch.sigmoid(flatten_logits(out))
            pos = label == 1
            hits += int((p[pos] > 0.5).sum())
            positives += int(pos.sum())
            l2 = []
            for j in range(len(batch)):
                pl = plan(out.cost[j].float().cpu(), float(batch.init_speed[j]),
                          float(batch.init_curvature[j]), preset.grid, preset.time,
                          cfg.plan_samples, seed=negative_seed(cfg.seed, -1, int(batch.index[j])))
                l2.append(float(np.linalg.norm(pl.xy[-1] - batch.demo[j, -1].cpu().numpy())))
            vals = {"total": float(ls.total), "perception": float(ls.perception),
                    "cls": float(ls.cls), "reg": float(ls.reg), "planning": float(ls.planning),
                    "plan_l2_end": float(np.mean(l2))}
            for key, v in vals.items():
                sums[key] = sums.get(key, 0.0) + v
            count += 1
    train_mode(model, cfg)
    res = {key: v / max(1, count) for key, v in sums.items()}
    # over every positive anchor of the validation samples (NaN only when there is none)
    res["cls_recall"] = hits / positives if positives else float("nan")
    return res


def train(cfg: TrainConfig, dataset_train: SampleDataset, dataset_val: SampleDataset | None,
          out_dir: str | Path, resume: bool = False,
          violation_fn: ViolationFn | None = None) -> TrainResult:
    """Train (or, with ``resume``, continue from ``out_dir/last.pt``) up to ``cfg.steps``.

    Under ``torchrun`` every process calls this with the same arguments."""
    out_dir = Path(out_dir)
    preset = run_preset(cfg)
    check_dataset(dataset_train, preset, "dataset_train")
    if dataset_val is not None:
        check_dataset(dataset_val, preset, "dataset_val")
    m = cfg.map_channels or dataset_train.map_channels
    if m != dataset_train.map_channels:
        raise UserError(f"map_channels: {m} set, the dataset has {dataset_train.map_channels}")
    last = out_dir / "last.pt"
    ck = None
    if resume:
        ck = _read_checkpoint(last)
        if ck["train_cfg"]["preset"] != cfg.preset or Preset.from_dict(ck["preset"]) != get_preset(cfg.preset):
            raise UserError(f"checkpoint: {last} is of preset {ck['preset']['name']!r}, "
                            f"this run is {cfg.preset!r}")
        if ck.get("model_kind", "nmp") != cfg.model:
            raise UserError(f"checkpoint: {last} is a {ck.get('model_kind', 'nmp')!r} run, this "
                            f"run trains {cfg.model!r}")
        if ck["in_channels"] != in_channels(preset, m):
            raise UserError(f"checkpoint: {last} has {ck['in_channels']} input channels, this run "
                            f"{in_channels(preset, m)} (input_sweeps / map_channels differ)")
        if ck["train_cfg"].get("trainable", "all") != cfg.trainable:
            raise UserError(f"checkpoint: {last} trained {ck['train_cfg'].get('trainable', 'all')!r}, this "
                            f"run {cfg.trainable!r} (pass the same --set trainable=... to resume)")
    elif last.exists():
        raise UserError(f"out: {out_dir} already holds a run (last.pt); pass --resume or another --out")

    rank, world, device = _dist_setup()
    if cfg.batch_size % world:
        raise UserError(f"batch_size: {cfg.batch_size} is not divisible by {world} processes")
    torch.manual_seed(cfg.seed)
    model = build_model(cfg, preset, in_channels(preset, m)).to(device)
    apply_trainable(model, cfg)
    opt = torch.optim.AdamW([p for p in model.parameters() if p.requires_grad], lr=cfg.lr,
                            weight_decay=cfg.weight_decay)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, _lr_lambda(cfg))
    start = 0
    if ck is None and cfg.init_from:
        init = _read_checkpoint(Path(cfg.init_from))
        base = get_preset(cfg.preset)
        if cfg.model == "nmp" and init.get("model_kind", "nmp") == "nmp" \
                and init["in_channels"] == in_channels(base, m) != in_channels(preset, m):
            # the "5 sweeps" ablation from a full-input NMP: block 1 keeps the filters of the
            # sweeps it still sees (the newest) and of the map
            w = select_channels(init["model"]["block1.0.weight"], preset.grid.Z, preset.time.num_sweeps, m)
            sliced = {"block1.0.weight": w}
            if "input_norm.scale" in init["model"]:
                sc = init["model"]["input_norm.scale"][None, :, None, None]
                sliced["input_norm.scale"] = select_channels(sc, preset.grid.Z, preset.time.num_sweeps, m)[0, :, 0, 0]
            init = dict(init, model={**init["model"], **sliced}, in_channels=in_channels(preset, m))
        if init.get("model_kind", "nmp") != cfg.model or init["train_cfg"]["preset"] != cfg.preset \
                or init["in_channels"] != in_channels(preset, m):
            raise UserError(f"init_from: {cfg.init_from} is a {init.get('model_kind', 'nmp')!r} "
                            f"{init['train_cfg']['preset']!r} model with {init['in_channels']} input "
                            f"channels; this run is {cfg.model!r} {cfg.preset!r} with "
                            f"{in_channels(preset, m)}")
        model.load_state_dict(_rescaled_init({k: v.float() for k, v in init["model"].items()}, model))
    if ck is not None:
        model.load_state_dict(ck["model"])
        opt.load_state_dict(ck["optimizer"])
        sched.load_state_dict(ck["scheduler"])
        torch.set_rng_state(ck["rng"]["torch"])
        start = int(ck["step"])
    if rank == 0:
        out_dir.mkdir(parents=True, exist_ok=True)
    ddp = model
    if world > 1:
        ddp = torch.nn.parallel.DistributedDataParallel(
            model, device_ids=[device.index] if device.type == "cuda" else None)

    loader = torch.utils.data.DataLoader(
        _Indexed(dataset_train),
        batch_sampler=StepBatches(len(dataset_train), cfg, start, cfg.steps, rank, world),
        collate_fn=PrepareBatch(preset, cfg, violation_fn), num_workers=cfg.num_workers)
    writer = None
    if rank == 0 and cfg.tensorboard:
        from torch.utils.tensorboard import SummaryWriter
        writer = SummaryWriter(str(out_dir / "tb"))
    bar = None
    if rank == 0 and cfg.progress:
        from tqdm import tqdm
        bar = tqdm(total=cfg.steps, initial=start, desc="train", dynamic_ncols=True)
    history: list[float] = []
    step = start
    train_mode(model, cfg)
    try:
        for prep in loader:
            ls = _step_losses(ddp, prep, preset, cfg, device, m)
            finite = torch.tensor([float(torch.isfinite(ls.total))], device=device)
            if world > 1:
                dist.all_reduce(finite, op=dist.ReduceOp.MIN)
            if finite.item() < 1:
                if rank == 0:
                    save_checkpoint(out_dir, step, model, opt, sched, cfg, m, numbered=False)
                raise NonFiniteLoss(f"non-finite loss at step {step} (batch of samples "
                                    f"{prep.batch.index.tolist()} on rank {rank}); the last good "
                                    f"state is in {last}")
            opt.zero_grad(set_to_none=True)
            ls.total.backward()
            gnorm = torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
            opt.step()
            sched.step()
            step += 1
            logged = _mean_over_ranks(torch.stack([ls.total, ls.cls, ls.reg, ls.planning]).detach(),
                                      world).tolist()
            history.append(logged[0])
            if rank == 0:
                rec = {"step": step, "total": logged[0], "cls": logged[1], "reg": logged[2],
                       "planning": logged[3], "grad_norm": float(gnorm), "lr": sched.get_last_lr()[0]}
                with open(out_dir / "losses.jsonl", "a") as f:
                    f.write(json.dumps(rec) + "\n")
                if writer is not None:
                    for key in ("total", "cls", "reg", "planning", "grad_norm", "lr"):
                        writer.add_scalar(f"train/{key}", rec[key], step)
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix(loss=f"{logged[0]:.3f}")
            if cfg.val_every and step % cfg.val_every == 0 and dataset_val is not None and rank == 0:
                vals = validate(model, dataset_val, preset, cfg, device, m, violation_fn)
                with open(out_dir / "val.jsonl", "a") as f:
                    f.write(json.dumps({"step": step, **vals}) + "\n")
                if writer is not None:
                    for key, v in vals.items():
                        writer.add_scalar(f"val/{key}", v, step)
            if rank == 0 and cfg.ckpt_every and step % cfg.ckpt_every == 0:
                save_checkpoint(out_dir, step, model, opt, sched, cfg, m, numbered=True)
        if rank == 0 and not (cfg.ckpt_every and step % cfg.ckpt_every == 0 and step > start):
            save_checkpoint(out_dir, step, model, opt, sched, cfg, m, numbered=False)
    finally:
        if bar is not None:
            bar.close()
        if writer is not None:
            writer.close()
        if world > 1 and dist.is_initialized():
            dist.barrier()
    return TrainResult(step=step, losses=history, out_dir=out_dir)


# --- command line -----------------------------------------------------------------------------

def _convert(name: str, typ: str, text: str):
    t = typ.replace(" ", "")
    try:
        if t == "bool":
            low = text.lower()
            if low not in ("true", "false", "1", "0", "yes", "no"):
                raise ValueError
            return low in ("true", "1", "yes")
        if t == "int":
            return int(text)
        if t == "float":
            return float(text)
        if t.startswith("tuple[float"):
            return tuple(float(v) for v in text.split(","))
        return text
    except ValueError:
        raise UserError(f"--set {name}: {text!r} is not a valid {typ}") from None


def apply_overrides(cfg: TrainConfig, items: list[str]) -> TrainConfig:
    """``key=value`` (``loss.key=value`` for the loss) -> a new config; unknown keys: UserError."""
    top = {f.name: f for f in dataclasses.fields(TrainConfig) if f.name != "loss"}
    lossf = {f.name: f for f in dataclasses.fields(LossConfig)}
    changes, loss_changes = {}, {}
    for item in items:
        if "=" not in item:
            raise UserError(f"--set: expected key=value, got {item!r}")
        key, text = item.split("=", 1)
        key = key.strip()
        if key.startswith("loss.") and key[5:] in lossf:
            loss_changes[key[5:]] = _convert(key, str(lossf[key[5:]].type), text)
        elif key in top:
            changes[key] = _convert(key, str(top[key].type), text)
        else:
            known = sorted(top) + sorted(f"loss.{k}" for k in lossf)
            raise UserError(f"--set: unknown key {key!r} (known: {', '.join(known)})")
    try:
        loss = dataclasses.replace(cfg.loss, **loss_changes)
        return dataclasses.replace(cfg, **changes, loss=loss)
    except ValueError as e:
        raise UserError(str(e)) from None


def rule_violation_fn() -> ViolationFn | None:
    """The dataset module's traffic-rule violations for the gamma term (None if not installed)."""
    try:
        from nmp_sumo.dataset.rules import rule_violations
    except ImportError:
        return None
    return rule_violations


def synthetic_count(spec: str, minimum: int) -> int:
    """N of a ``--data synthetic:N`` spec; a UserError naming the spec when it is not >= ``minimum``."""
    try:
        n = int(spec.split(":", 1)[1])
    except ValueError:
        raise UserError(f"--data: expected synthetic:N, got {spec!r}") from None
    if n < minimum:
        raise UserError(f"--data: synthetic:N needs N >= {minimum}, got {n}")
    return n


def load_dataset(spec: str, preset: Preset, seed: int) -> tuple[SampleDataset, SampleDataset]:
    """``synthetic:N`` -> (train, val) synthetic datasets; a directory -> its ``train`` and
    ``val`` splits (:func:`nmp_sumo.dataset.open_dataset`, which checks the preset's grid)."""
    if spec.startswith("synthetic:"):
        n = synthetic_count(spec, minimum=1)
        return (SyntheticDataset(preset, n, seed=seed),
                SyntheticDataset(preset, max(2, n // 8), seed=seed + 1))
    if not Path(spec).is_dir():
        raise UserError(f"--data: {spec!r} is neither a dataset directory nor synthetic:N")
    try:
        from nmp_sumo.dataset import open_dataset
    except ImportError:
        raise UserError(f"--data: {spec!r}: the dataset module (nmp_sumo.dataset) is not "
                        "available in this checkout; use --data synthetic:N") from None
    return open_dataset(spec, "train", preset), open_dataset(spec, "val", preset)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="nmp-sumo train", description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, help="dataset directory, or synthetic:N")
    p.add_argument("--preset", default="cpu")
    p.add_argument("--model", default="nmp", choices=MODELS,
                   help="nmp (default) or a learned baseline of paper section 4.1")
    p.add_argument("--out", required=True, help="run directory (checkpoints, logs)")
    p.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    p.add_argument("--steps", type=int, default=None, help="total optimizer steps")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    args = p.parse_args(argv)
    try:
        cfg = TrainConfig(preset=args.preset, model=args.model)
    except ValueError as e:
        raise UserError(str(e)) from None
    cfg = apply_overrides(cfg, args.overrides + ([f"steps={args.steps}"] if args.steps else []))
    ds_train, ds_val = load_dataset(args.data, get_preset(cfg.preset), cfg.seed)
    violation_fn = None if args.data.startswith("synthetic:") else rule_violation_fn()
    res = train(cfg, ds_train, ds_val, args.out, resume=args.resume, violation_fn=violation_fn)
    if int(os.environ.get("RANK", "0")) == 0:
        print(f"trained to step {res.step}; checkpoints in {res.out_dir}")
    if dist.is_initialized():
        dist.destroy_process_group()
    return 0


if __name__ == "__main__":
    sys.exit(main())
