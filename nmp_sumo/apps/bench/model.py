"""Benchmark of the NMP network, the planner and training throughput on this machine.

    nmp-sumo bench model [--json] [--map-channels 13] [--presets tiny,cpu,paper] [--threads N]

Prints a table, then (with ``--json``) one JSON line with ``forward_ms``, ``gflops``,
``matmul_gflops``, ``efficiency`` (each per preset), ``train_samples_per_s``, ``plan_ms`` and
``score_10k_ms`` (the cpu preset).  GFLOP/s counts 2 FLOPs per multiply-accumulate of the
convolutions (:func:`nmp_sumo.model.network.count_macs`); the reference is ``torch.mm`` of two 2048 x 2048
fp32 matrices in the same run.  Forward passes are batch 1, eval mode, no grad, in the faster of
the default and ``channels_last`` memory formats.  The paper preset is timed over 2 iterations
(it takes seconds on a CPU).
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.model.network import NMP, count_macs, for_inference
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.sensors.renderer import MAP_CHANNELS
from nmp_sumo.model.sampler import plan, sample_trajectories, score
from nmp_sumo.training.batches import PrepareBatch
from nmp_sumo.training.train import optimizer_step, step_losses
from nmp_sumo.model.config import TrainConfig, apply_overrides


def _best_of(fn, reps: int, warmup: int = 1) -> float:
    for _ in range(warmup):
        fn()
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def matmul_gflops(n: int = 2048) -> float:
    a, b = torch.randn(n, n), torch.randn(n, n)
    return 2 * n ** 3 / _best_of(lambda: torch.mm(a, b), 5) / 1e9


def forward_time(name: str, m: int, reps: int) -> tuple[float, int, str]:
    p = get_preset(name)
    c = p.grid.Z * p.time.num_sweeps + m
    torch.manual_seed(0)
    model = NMP(p, c, map_channels=m).eval()
    x = torch.rand(1, c, p.grid.H, p.grid.W)
    macs = count_macs(model, x)
    best, fmt = float("inf"), ""
    for label, mf in (("default", torch.contiguous_format), ("channels_last", torch.channels_last)):
        mod = model.to(memory_format=mf)
        xx = x.contiguous(memory_format=mf)
        with torch.no_grad():
            t = _best_of(lambda: mod(xx), reps, warmup=1 if reps > 2 else 0)
        if t < best:
            best, fmt = t, label
    return best, macs, fmt


def train_samples_per_s(batch: int = 4, steps: int = 3) -> float:
    p = get_preset("cpu")
    ds = SyntheticDataset(p, 16, map_channels=MAP_CHANNELS)
    cfg = apply_overrides(TrainConfig(preset="cpu", batch_size=batch), [])
    torch.manual_seed(0)
    model = NMP(p, p.grid.Z * p.time.num_sweeps + MAP_CHANNELS, map_channels=MAP_CHANNELS)
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4)
    prep_fn = PrepareBatch(p, cfg, None)

    def one(step: int) -> None:
        prep = prep_fn([(step, i, ds[i]) for i in range(step * batch % 16, step * batch % 16 + batch)])
        ls = step_losses(model, prep, p, cfg, torch.device("cpu"), MAP_CHANNELS)
        optimizer_step(model, opt, ls.total, cfg.grad_clip)

    one(0)
    t0 = time.perf_counter()
    for s in range(1, steps + 1):
        one(s)
    return batch * steps / (time.perf_counter() - t0)


def planner_times(m: int) -> tuple[float, float, float]:
    """(plan_ms end to end, score_10k_ms, sample_10k_ms) at the cpu preset."""
    p = get_preset("cpu")
    c = p.grid.Z * p.time.num_sweeps + m
    torch.manual_seed(0)
    model = for_inference(NMP(p, c, map_channels=m).eval())  # what NMPPlanner runs: BN folded, channels-last
    x = torch.rand(1, c, p.grid.H, p.grid.W).contiguous(memory_format=torch.channels_last)

    def end_to_end() -> None:
        with torch.no_grad():
            cost = model.cost_volume(x)[0].contiguous()
        plan(cost, 8.0, 0.01, p.grid, p.time, num_samples=10_000, seed=0)

    t_plan = _best_of(end_to_end, 5)
    cost = torch.randn(p.time.num_plan_steps, p.grid.H, p.grid.W)
    tr = sample_trajectories(10_000, 8.0, 0.01, p.time, np.random.default_rng(0))
    xy = torch.from_numpy(tr.xy.astype(np.float32))
    with torch.no_grad():
        t_score = _best_of(lambda: score(cost, xy, p.grid), 20)
    t_sample = _best_of(lambda: sample_trajectories(10_000, 8.0, 0.01, p.time,
                                                    np.random.default_rng(0)), 5)
    return t_plan * 1e3, t_score * 1e3, t_sample * 1e3


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="nmp-sumo bench model", description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print one JSON line last")
    ap.add_argument("--map-channels", type=int, default=MAP_CHANNELS, help="M, the map raster's channels")
    ap.add_argument("--presets", default="tiny,cpu,paper")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0 = torch's default)")
    args = ap.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    mm = matmul_gflops()
    rows = {}
    for name in [s for s in args.presets.split(",") if s]:
        get_preset(name)
        t, macs, fmt = forward_time(name, args.map_channels, reps=2 if name == "paper" else 10)
        g = 2 * macs / t / 1e9
        rows[name] = {"forward_ms": t * 1e3, "gflop": 2 * macs / 1e9, "gflops": g,
                      "efficiency": g / mm, "format": fmt}
    tsps = train_samples_per_s()
    plan_ms, score_ms, sample_ms = planner_times(args.map_channels)
    print(f"threads {torch.get_num_threads()}, M = {args.map_channels}, matmul {mm:.1f} GFLOP/s")
    print(f"{'preset':8s} {'GFLOP':>8s} {'fwd ms':>9s} {'GFLOP/s':>8s} {'eff':>6s}  format")
    for name, r in rows.items():
        print(f"{name:8s} {r['gflop']:8.3f} {r['forward_ms']:9.1f} {r['gflops']:8.1f} "
              f"{r['efficiency']:6.1%}  {r['format']}")
    print(f"train (cpu preset, batch 4): {tsps:.2f} samples/s")
    print(f"planner (cpu preset: cost volume of the BN-folded model + 10k candidates + scoring + argmin): "
          f"{plan_ms:.1f} ms")
    print(f"scoring 10k candidates: {score_ms:.2f} ms; sampling 10k: {sample_ms:.1f} ms")
    if args.json:
        print(json.dumps({
            "forward_ms": {k: round(r["forward_ms"], 3) for k, r in rows.items()},
            "gflops": {k: round(r["gflops"], 2) for k, r in rows.items()},
            "matmul_gflops": round(mm, 2),
            "efficiency": {k: round(r["efficiency"], 4) for k, r in rows.items()},
            "train_samples_per_s": round(tsps, 3), "plan_ms": round(plan_ms, 2),
            "score_10k_ms": round(score_ms, 3), "sample_10k_ms": round(sample_ms, 2),
            "map_channels": args.map_channels, "threads": torch.get_num_threads()}))
    return 0
