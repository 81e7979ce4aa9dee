"""``nmp-sumo bench train [--data DIR] [--json]``: the training step's throughput on real batches.

    nmp-sumo bench train                       # generates a small cpu-preset dataset first (~1 min)
    nmp-sumo bench train --data DIR --steps 20 --workers 1 --json

On real dataset batches at the cpu preset (batch 8, the DataLoader with ``--workers`` processes
running :class:`nmp_sumo.training.batches.PrepareBatch`: collation, anchor targets, negatives with
the rule term), in one run:

- ``supply_samples_per_s``: what the DataLoader delivers when nothing trains;
- ``train_samples_per_s``: whole optimizer steps (loader, forward, the losses in fp32, backward,
  gradient clipping, AdamW) at fp32 and at bf16 autocast, side by side -- measured in alternating
  blocks of ``--steps`` steps after two warm-up steps, the better block of each kept, so that a
  burst of other load on a shared machine does not favour one precision;
- ``default_precision``: what ``precision=auto`` picks on this machine (bf16 only with AMX or
  AVX512-BF16; emulated bf16 is slower than fp32).

Prints a table, then one JSON line.
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch

from nmp_sumo.config import get_preset
from nmp_sumo.dataset import open_dataset
from nmp_sumo.dataset.rules import rule_violations
from nmp_sumo.errors import ArgumentParser, UserError
from nmp_sumo.model.checkpoint import build_model, in_channels
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.precision import cpu_has_bf16, resolve_precision
from nmp_sumo.training.batches import IndexedSteps, PrepareBatch, StepBatches
from nmp_sumo.training.train import optimizer_step, step_losses


def _loader(ds, cfg: TrainConfig, preset, start: int, steps: int, workers: int):
    return torch.utils.data.DataLoader(
        IndexedSteps(ds), batch_sampler=StepBatches(len(ds), cfg, start, start + steps, 0, 1),
        collate_fn=PrepareBatch(preset, cfg, rule_violations), num_workers=workers)


def supply_rate(ds, cfg: TrainConfig, preset, steps: int, workers: int) -> float:
    """Samples/s the DataLoader delivers with nothing training (after its first batch)."""
    it = iter(_loader(ds, cfg, preset, 0, steps + 1, workers))
    next(it)
    t0 = time.perf_counter()
    n = sum(len(p.batch) for p in it)
    return n / (time.perf_counter() - t0)


class _Run:
    """A model, optimizer and step counter at one precision (the train loop's step, unlogged)."""

    def __init__(self, ds, cfg: TrainConfig, preset, workers: int) -> None:
        self.ds, self.cfg, self.preset, self.workers = ds, cfg, preset, workers
        torch.manual_seed(cfg.seed)
        self.model = build_model(cfg, preset, in_channels(preset, ds.map_channels)).to(
            memory_format=torch.channels_last).train()
        self.opt = torch.optim.AdamW(self.model.parameters(), lr=1e-4)
        self.step = 0

    def block(self, steps: int) -> float:
        """Samples/s over ``steps`` whole optimizer steps, loader included (its first batch and
        the first step excluded)."""
        t0, n = None, 0
        for k, prep in enumerate(_loader(self.ds, self.cfg, self.preset, self.step, steps + 1, self.workers)):
            ls = step_losses(self.model, prep, self.preset, self.cfg, torch.device("cpu"), self.ds.map_channels)
            optimizer_step(self.model, self.opt, ls.total, self.cfg.grad_clip)
            if not torch.isfinite(ls.total):
                raise RuntimeError(f"bench train: non-finite loss at {self.cfg.precision}")
            if k == 0:
                t0 = time.perf_counter()
            else:
                n += len(prep.batch)
        self.step += steps + 1
        return n / (time.perf_counter() - t0)


def make_dataset(out: Path) -> None:
    """A small real cpu-preset dataset: one 40 s traffic_light episode, 4 egos, every 3rd step."""
    exe = Path(sys.executable).parent / "nmp-sumo"
    cmd = [str(exe), "generate", "--scenario", "traffic_light", "--seed", "7", "--preset", "cpu",
           "--duration", "40", "--egos", "4", "--stride", "3", "--episodes", "1", "--split", "train",
           "--out", str(out), "--workers", "1"]
    subprocess.run(cmd, check=True, capture_output=True)


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo bench train", description=__doc__.splitlines()[0])
    p.add_argument("--data", default="", help="a cpu-preset dataset (default: generate a small one)")
    p.add_argument("--steps", type=int, default=10, help="timed steps per block")
    p.add_argument("--blocks", type=int, default=2, help="alternating blocks per precision")
    p.add_argument("--batch", type=int, default=8)
    p.add_argument("--workers", type=int, default=1, help="DataLoader worker processes")
    p.add_argument("--threads", type=int, default=0, help="torch threads (0 = torch's default)")
    p.add_argument("--precisions", default="fp32,bf16")
    p.add_argument("--json", action="store_true", help="(the JSON line is always printed last)")
    a = p.parse_args(argv)
    for name in ("steps", "blocks", "batch"):
        if getattr(a, name) < 1:
            raise UserError(f"--{name}: must be >= 1, got {getattr(a, name)}")
    if a.workers < 0:
        raise UserError(f"--workers: must be >= 0, got {a.workers}")
    precisions = [s for s in a.precisions.split(",") if s]
    for s in precisions:
        if s not in ("fp32", "bf16"):
            raise UserError(f"--precisions: expected fp32 and/or bf16, got {s!r}")
    if a.threads:
        torch.set_num_threads(a.threads)
    preset = get_preset("cpu")
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(a.data) if a.data else Path(tmp) / "data"
        if not a.data:
            print("bench train: generating a small cpu-preset dataset (one traffic_light episode)...",
                  file=sys.stderr)
            make_dataset(data)
        ds = open_dataset(str(data), "train", preset)
        if len(ds) < a.batch:
            raise UserError(f"--data: {data} has {len(ds)} training samples, fewer than --batch {a.batch}")
        base = TrainConfig(preset="cpu", batch_size=a.batch, tensorboard=False, progress=False)
        supply = supply_rate(ds, base, preset, a.steps, a.workers)
        runs = {s: _Run(ds, dataclasses.replace(base, precision=s), preset, a.workers)
                for s in precisions}
        rates: dict[str, list[float]] = {s: [] for s in precisions}
        for _ in range(a.blocks):
            for s in precisions:
                rates[s].append(runs[s].block(a.steps))
    best = {s: max(v) for s, v in rates.items()}
    res = {"train_samples_per_s": {s: round(v, 2) for s, v in best.items()},
           "supply_samples_per_s": round(supply, 2),
           "default_precision": resolve_precision("auto"), "cpu_has_bf16": cpu_has_bf16(),
           "batch": a.batch, "workers": a.workers, "threads": torch.get_num_threads(),
           "samples": len(ds), "blocks": {s: [round(x, 2) for x in v] for s, v in rates.items()}}
    print(f"bench train: cpu preset, batch {a.batch}, {a.workers} loader worker(s), "
          f"{torch.get_num_threads()} torch threads, {len(ds)} real samples")
    print(f"{'':28s}{'samples/s':>10s}{'ms/step':>9s}")
    print(f"{'DataLoader supply':28s}{supply:10.2f}{1000 * a.batch / supply:9.0f}")
    for s, v in best.items():
        print(f"{'train step, ' + s:28s}{v:10.2f}{1000 * a.batch / v:9.0f}")
    print(f"precision=auto here: {res['default_precision']} (bf16 units: {cpu_has_bf16()})")
    print(json.dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
