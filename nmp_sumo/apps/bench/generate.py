"""``nmp-sumo bench generate [--json]``: end-to-end dataset generation and loading speed.

For each preset (default: cpu and paper) one episode of the ``town`` scenario on the grid town is
generated in this process, on one core: SUMO stepping (warm-up included), LiDAR for every ego
and step, map rasters, labels, shard + log writing.  Reported: samples/s per core, bytes per
sample on disk, samples/s served by the torch ``Dataset`` + ``collate`` (batches of 8, one
process), and — for comparison, in the same run — the samples/s that training consumes at the
cpu preset.  Target: >= 50 samples/s per core generated at the cpu preset, and the loader never
slower than training.
"""

from __future__ import annotations

import json
import os
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from nmp_sumo.config import get_preset
from nmp_sumo.dataset.build import DatasetConfig
from nmp_sumo.dataset.generate import Job, run_job
from nmp_sumo.dataset.store import FORMAT_VERSION, write_manifest
from nmp_sumo.errors import ArgumentParser
from nmp_sumo.sensors.renderer import MAP_CHANNELS


def _generate(preset: str, cfg: DatasetConfig, seed: int, out: Path) -> tuple[dict, float]:
    job = Job(0, "scenario:town", None, seed, preset, cfg.to_dict(), str(out))
    t0 = time.perf_counter()
    rec = run_job(job)
    dt = time.perf_counter() - t0
    if rec["status"] != "ok":
        raise RuntimeError(f"bench episode failed: {rec['reason']}")
    rec["split"] = "train"
    write_manifest(out, {"format_version": FORMAT_VERSION, "command": "nmp-sumo bench generate",
                         "preset": get_preset(preset).to_dict(), "config": cfg.to_dict(), "lidar": {},
                         "map_channels": MAP_CHANNELS, "sources": ["scenario:town"], "seed": seed,
                         "episodes": {"000000": rec}})
    return rec, dt


def _load_rate(out: Path, batch: int = 8, limit: int = 400) -> tuple[float, list]:
    from nmp_sumo.dataset import open_dataset
    from nmp_sumo.dataset.sample import collate

    ds = open_dataset(out, "all")
    n = min(len(ds), limit)
    order = np.random.default_rng(0).permutation(len(ds))[:n]
    t0 = time.perf_counter()
    first = []
    for k in range(0, n, batch):
        items = [(int(i), ds[int(i)]) for i in order[k:k + batch]]
        collate(items)
        if len(first) < 3:
            first.append(items)
    return n / (time.perf_counter() - t0), first


def _train_rate(batches: list) -> float:
    """Optimizer steps of the cpu-preset NMP on real samples (anchor targets, negatives with the
    rule term, forward, backward): the samples/s that training consumes on one core."""
    import torch

    from nmp_sumo.dataset.rules import rule_violations
    from nmp_sumo.model.losses import total_loss
    from nmp_sumo.model.network import NMP
    from nmp_sumo.training.batches import PrepareBatch
    from nmp_sumo.model.config import TrainConfig

    preset = get_preset("cpu")
    cfg = TrainConfig()
    prep = PrepareBatch(preset, cfg, rule_violations)
    model = NMP(preset, in_channels=int(batches[0][0][1].inputs.shape[0]))
    opt = torch.optim.AdamW(model.parameters(), 1e-3)
    t0, n = None, 0
    for k, items in enumerate(batches * 2):
        if k == 1:
            t0 = time.perf_counter()
        pr = prep([(k, i, s) for i, s in items])
        losses = total_loss(model(pr.batch.inputs), pr.batch, pr.targets, pr.negatives, preset.grid, cfg.loss)
        opt.zero_grad()
        losses.total.backward()
        opt.step()
        if k >= 1:
            n += len(items)
    return n / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo bench generate", description=__doc__.splitlines()[0])
    p.add_argument("--presets", default="cpu,paper")
    p.add_argument("--duration", type=float, default=DatasetConfig.duration, help="[s] cpu-preset episode")
    p.add_argument("--paper-duration", type=float, default=6.0, help="[s] paper-preset episode (it is heavy)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--no-train", action="store_true", help="skip the training-rate comparison")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    import torch

    torch.set_num_threads(1)
    res: dict = {"samples_per_s_per_core": {}, "bytes_per_sample": {}, "load_samples_per_s": {}, "preset": []}
    rows = []
    train_rate = None
    for name in a.presets.split(","):
        cfg = DatasetConfig() if name != "paper" else replace(DatasetConfig(), duration=a.paper_duration, egos=2)
        if name == "cpu":
            cfg = replace(cfg, duration=a.duration)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d)
            rec, dt = _generate(name, cfg, a.seed, out)
            size = sum(r["size"] for r in rec["files"].values())
            n = rec["samples"]
            load, batches = _load_rate(out)
            if name == "cpu" and not a.no_train:
                train_rate = _train_rate(batches)
        res["samples_per_s_per_core"][name] = round(n / dt, 2)
        res["bytes_per_sample"][name] = round(size / n)
        res["load_samples_per_s"][name] = round(load, 1)
        res["preset"].append(name)
        rows.append((name, n, dt, n / dt, size / n, load))
    if train_rate is not None:
        res["train_samples_per_s"] = round(train_rate, 2)
    if not a.json:
        print("bench generate: one 'town' episode per preset on one core (SUMO warm-up included)")
        print(f"{'preset':8s}{'samples':>9s}{'wall s':>9s}{'samples/s/core':>16s}{'bytes/sample':>14s}{'load samples/s':>16s}")
        for name, n, dt, rate, bps, load in rows:
            print(f"{name:8s}{n:9d}{dt:9.1f}{rate:16.1f}{bps:14.0f}{load:16.1f}")
        if train_rate is not None:
            print(f"training consumes {train_rate:.2f} samples/s (cpu preset, batch 8, one core): "
                  f"loader/training = {res['load_samples_per_s'].get('cpu', 0) / train_rate:.0f}x")
    print(json.dumps(res))
    return 0
