"""End-to-end training of the Neural Motion Planner (paper section 3.3).

The training loop (:func:`train`) and its validation; the command line is
:mod:`nmp_sumo.training.cli`, the batches :mod:`nmp_sumo.training.batches`.

``--model`` picks what is trained: ``nmp`` (the default, the paper's model and loss), ``ego-motion``
(:class:`nmp_sumo.model.baselines.ego_motion.EgoMotionMLP`) or ``il``
(:class:`nmp_sumo.model.baselines.il.ILPlanner`); the baselines are trained with the imitation loss
(mean squared error of the future positions, logged as ``planning``; ``cls`` and ``reg`` are 0)
and share the checkpoints, resume, validation and TensorBoard logs of the NMP.

``--data DIR`` opens the dataset directory's ``train`` and ``val`` splits
(:func:`nmp_sumo.dataset.open_dataset`) and uses its rule violations for the gamma term;
``--data synthetic:N`` trains on N samples of :class:`nmp_sumo.dataset.sample.SyntheticDataset` (tests and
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

import dataclasses
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist

from nmp_sumo.config import Preset, get_preset
from nmp_sumo.dataset.sample import Batch, SampleDataset, collate
from nmp_sumo import jsonio
from nmp_sumo.fileio import atomic_write_text
from nmp_sumo.errors import UserError
from nmp_sumo.model.baselines.ego_motion import imitation_loss
from nmp_sumo.model.checkpoint import build_model, check_dataset, in_channels, predict_positions, \
    read_checkpoint, rescaled_init, run_preset, save_checkpoint, select_channels
from nmp_sumo.model.config import PERCEPTION_HEADS, TrainConfig
from nmp_sumo.model.precision import autocast, resolve_precision
from nmp_sumo.model.losses import Losses, ViolationFn, flatten_logits, total_loss
from nmp_sumo.model.sampler import plan
from nmp_sumo.training.batches import PrepareBatch, Prepared, StepBatches, IndexedSteps, negative_seed, turn_weights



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
class TrainResult:
    step: int  # optimizer steps completed
    losses: list[float]  # total training loss of each step run in this call (global batch mean)
    out_dir: Path


class NonFiniteLoss(UserError):
    """The loss became NaN/Inf; the message names the step and the batch's sample indices."""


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


def _keep_rows_to(path: Path, step: int) -> None:
    """Drop the rows of a run log (``losses.jsonl``, ``val.jsonl``) past ``step``.

    A run stopped between two checkpoints has logged steps that its resume trains and logs again;
    without this the curve holds those steps twice.  A torn last line (killed mid-write) goes too.
    """
    if not path.exists():
        return
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    kept = []
    for line in lines:
        try:
            if int(json.loads(line)["step"]) <= step:
                kept.append(line if line.endswith("\n") else line + "\n")
        except (ValueError, KeyError, TypeError):
            continue
    if kept != lines:
        atomic_write_text(path, "".join(kept))


def _mean_over_ranks(x: torch.Tensor, world: int) -> torch.Tensor:
    if world > 1:
        x = x.clone()
        dist.all_reduce(x)
        x /= world
    return x


def network_input(inputs: torch.Tensor, preset: Preset, map_channels: int) -> torch.Tensor:
    """The batch's inputs ``(B, C, H, W)`` (any dtype) as the network takes them: the run's
    sweeps and the map (:func:`select_channels`), float32, channels-last (the faster layout for
    oneDNN's convolutions; the model is kept channels-last too)."""
    x = select_channels(inputs, preset.grid.Z, preset.time.num_sweeps, map_channels)
    return x.to(dtype=torch.float32, memory_format=torch.channels_last)


def step_losses(model, prep: Prepared, preset: Preset, cfg: TrainConfig, device,
                 map_channels: int) -> Losses:
    batch = prep.batch.to(device)
    x = network_input(batch.inputs, preset, map_channels)
    if cfg.model != "nmp":
        with autocast(cfg.precision, device):
            return _baseline_losses(model, cfg.model, x, batch)
    with autocast(cfg.precision, device):
        out = model(x)
    out = out.float()  # the losses run in fp32
    targets = None if cfg.planning_only else tuple(t.to(device) for t in prep.targets)
    neg = None if cfg.detection_only else prep.negatives
    return total_loss(out, batch, targets, neg, preset.grid, cfg.loss, prep.plan_mask)


def optimizer_step(model: torch.nn.Module, opt: torch.optim.Optimizer, total: torch.Tensor,
                   grad_clip: float) -> torch.Tensor:
    """One optimizer step on loss ``total``: clear the gradients, backpropagate, clip their norm
    to ``grad_clip``, step.  Returns the norm before clipping (the optimizer's errors propagate)."""
    opt.zero_grad(set_to_none=True)
    total.backward()
    gnorm = torch.nn.utils.clip_grad_norm_(model.parameters(), grad_clip)
    opt.step()
    return gnorm


def _baseline_losses(model, kind: str, x: torch.Tensor, batch: Batch) -> Losses:
    """The imitation loss of a baseline, in the :class:`Losses` slots (as ``planning``)."""
    pred = predict_positions(model, kind, x, batch.ego_past).float()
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
            batch = collate([(i, ds[i]) for i in idx], float_inputs=False).to(device)
            x = network_input(batch.inputs, preset, map_channels)
            with autocast(cfg.precision, device):
                pred = predict_positions(model, cfg.model, x, batch.ego_past).float()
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
    prep_fn = PrepareBatch(preset, dataclasses.replace(cfg, rot_aug=0.0), violation_fn)  # no augmentation
    model.eval()
    sums: dict[str, float] = {}
    count = hits = positives = 0
    with torch.no_grad():
        for idx in _val_batches(ds, cfg):
            prep = prep_fn([(-1, i, ds[i]) for i in idx])
            batch = prep.batch.to(device)
            x = network_input(batch.inputs, preset, map_channels)
            with autocast(cfg.precision, device):
                out = model(x)
            out = out.float()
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
    if len(dataset_train) == 0:
        raise UserError("dataset_train: no training samples (an empty train split); generate "
                        "more episodes or use --split auto")
    m = cfg.map_channels or dataset_train.map_channels
    if m != dataset_train.map_channels:
        raise UserError(f"map_channels: {m} set, the dataset has {dataset_train.map_channels}")
    last = out_dir / "last.pt"
    ck = None
    if resume:
        ck = read_checkpoint(last)
        if ck["train_cfg"]["preset"] != cfg.preset or Preset.from_dict(ck["preset"]) != get_preset(cfg.preset):
            raise UserError(f"checkpoint: {last} is of preset {ck['preset']['name']!r}, "
                            f"this run is {cfg.preset!r}")
        if ck["model_kind"] != cfg.model:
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
    cfg = dataclasses.replace(cfg, precision=resolve_precision(cfg.precision, device))  # recorded
    torch.manual_seed(cfg.seed)
    model = build_model(cfg, preset, in_channels(preset, m)).to(device, memory_format=torch.channels_last)
    apply_trainable(model, cfg)
    opt = torch.optim.AdamW([p for p in model.parameters() if p.requires_grad], lr=cfg.lr,
                            weight_decay=cfg.weight_decay)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, _lr_lambda(cfg))
    start = 0
    if ck is None and cfg.init_from:
        init = read_checkpoint(Path(cfg.init_from))
        base = get_preset(cfg.preset)
        if cfg.model == "nmp" and init["model_kind"] == "nmp" \
                and init["in_channels"] == in_channels(base, m) != in_channels(preset, m):
            # the "5 sweeps" ablation from a full-input NMP: block 1 keeps the filters of the
            # sweeps it still sees (the newest) and of the map
            w = select_channels(init["model"]["block1.0.weight"], preset.grid.Z, preset.time.num_sweeps, m)
            sliced = {"block1.0.weight": w}
            if "input_norm.scale" in init["model"]:
                sc = init["model"]["input_norm.scale"][None, :, None, None]
                sliced["input_norm.scale"] = select_channels(sc, preset.grid.Z, preset.time.num_sweeps, m)[0, :, 0, 0]
            init = dict(init, model={**init["model"], **sliced}, in_channels=in_channels(preset, m))
        if init["model_kind"] != cfg.model or init["train_cfg"]["preset"] != cfg.preset \
                or init["in_channels"] != in_channels(preset, m):
            raise UserError(f"init_from: {cfg.init_from} is a {init.get('model_kind', 'nmp')!r} "
                            f"{init['train_cfg']['preset']!r} model with {init['in_channels']} input "
                            f"channels; this run is {cfg.model!r} {cfg.preset!r} with "
                            f"{in_channels(preset, m)}")
        missing = sorted(set(model.state_dict()) - set(init["model"]))
        if missing:
            raise UserError(f"init_from: {cfg.init_from} lacks {len(missing)} of this model's tensors "
                            f"({', '.join(missing[:3])}{', ...' if len(missing) > 3 else ''})")
        model.load_state_dict(rescaled_init({k: v.float() for k, v in init["model"].items()}, model))
    if ck is not None:
        model.load_state_dict(ck["model"])
        opt.load_state_dict(ck["optimizer"])
        sched.load_state_dict(ck["scheduler"])
        torch.set_rng_state(ck["rng"]["torch"])
        start = int(ck["step"])
    if rank == 0:
        out_dir.mkdir(parents=True, exist_ok=True)
        if ck is not None:
            for log in ("losses.jsonl", "val.jsonl"):
                _keep_rows_to(out_dir / log, start)
    ddp = model
    if world > 1:
        ddp = torch.nn.parallel.DistributedDataParallel(
            model, device_ids=[device.index] if device.type == "cuda" else None)

    loader = torch.utils.data.DataLoader(
        IndexedSteps(dataset_train),
        batch_sampler=StepBatches(len(dataset_train), cfg, start, cfg.steps, rank, world,
                                  turn_weights(dataset_train, cfg)),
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
            ls = step_losses(ddp, prep, preset, cfg, device, m)
            finite = torch.tensor([float(torch.isfinite(ls.total))], device=device)
            if world > 1:
                dist.all_reduce(finite, op=dist.ReduceOp.MIN)
            if finite.item() < 1:
                if rank == 0:
                    save_checkpoint(out_dir, step, model, opt, sched, cfg, m, numbered=False)
                raise NonFiniteLoss(f"non-finite loss at step {step} (batch of samples "
                                    f"{prep.batch.index.tolist()} on rank {rank}); the last good "
                                    f"state is in {last}")
            kept = f"the last good state is in {last}" if last.exists() else "no checkpoint was written"
            try:
                gnorm = optimizer_step(model, opt, ls.total, cfg.grad_clip)
            except RuntimeError as e:  # AdamW's step size itself overflows float32 (a huge lr)
                if "overflow" not in str(e):
                    raise
                raise NonFiniteLoss(f"the weights became non-finite at step {step + 1}: the optimizer's "
                                    f"step overflows float32 (lr {sched.get_last_lr()[0]:g}); {kept}") from None
            if not all(bool(torch.isfinite(q).all()) for q in model.parameters()):
                raise NonFiniteLoss(f"the weights became non-finite at step {step + 1} (lr "
                                    f"{sched.get_last_lr()[0]:g}, gradient norm {float(gnorm):g}); "
                                    f"nothing was saved for that step, {kept}")
            sched.step()
            step += 1
            logged = _mean_over_ranks(torch.stack([ls.total, ls.cls, ls.reg, ls.planning]).detach(),
                                      world).tolist()
            history.append(logged[0])
            if rank == 0:
                rec = {"step": step, "total": logged[0], "cls": logged[1], "reg": logged[2],
                       "planning": logged[3], "grad_norm": float(gnorm), "lr": sched.get_last_lr()[0]}
                with open(out_dir / "losses.jsonl", "a") as f:
                    f.write(jsonio.dumps(rec) + "\n")
                if writer is not None:
                    for key in ("total", "cls", "reg", "planning", "grad_norm", "lr"):
                        writer.add_scalar(f"train/{key}", rec[key], step)
                if bar is not None:
                    bar.update(1)
                    bar.set_postfix(loss=f"{logged[0]:.3f}")
            if cfg.val_every and step % cfg.val_every == 0 and dataset_val is not None and rank == 0:
                vals = validate(model, dataset_val, preset, cfg, device, m, violation_fn)
                with open(out_dir / "val.jsonl", "a") as f:
                    f.write(jsonio.dumps({"step": step, **vals}) + "\n")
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


