"""``nmp-sumo train``: the command line of the training loop (:func:`nmp_sumo.training.train.train`).

    nmp-sumo train --data DIR --preset cpu --out RUN [--resume] [--steps N] [--set key=value ...]
    nmp-sumo train --model ego-motion --data DIR --preset cpu --out RUN_EGO   # the baselines of
    nmp-sumo train --model il --data DIR --preset cpu --out RUN_IL            # paper section 4.1
    torchrun --nproc_per_node 2 training/train.py --data synthetic:64 --preset tiny --out RUN

``--data DIR`` opens the dataset directory's ``train`` and ``val`` splits
(:func:`nmp_sumo.dataset.open_dataset`) and uses its rule violations for the gamma term; a
repeated ``--data`` trains on several directories as one (:class:`nmp_sumo.dataset.DatasetUnion`:
the same grid, sweeps and map channels, each directory's own train / val split);
``--data synthetic:N`` trains on N samples of :class:`nmp_sumo.dataset.sample.SyntheticDataset`
(tests and benchmarks only).  ``--set`` takes any :class:`nmp_sumo.model.config.TrainConfig`
field (``lr=3e-4``) or loss field (``loss.use_gamma=false``), optionally prefixed by its section
``train.`` (``train.lr=3e-4``, ``train.loss.use_gamma=false``).  The run folder's ``config.json``
records the ``data`` directories, the resolved ``train`` section and the preset
(:func:`nmp_sumo.settings.write_config`), written before the first step.
"""


from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import torch.distributed as dist

from nmp_sumo.config import Preset, get_preset
from nmp_sumo.dataset import open_dataset
from nmp_sumo.dataset.rules import rule_violations
from nmp_sumo.dataset.sample import SampleDataset, SyntheticDataset
from nmp_sumo.errors import UserError
from nmp_sumo.model.config import MODELS, TrainConfig, apply_overrides
from nmp_sumo.settings import write_config
from nmp_sumo.training.train import train


def synthetic_count(spec: str, minimum: int) -> int:
    """N of a ``--data synthetic:N`` spec; a UserError naming the spec when it is not >= ``minimum``."""
    try:
        n = int(spec.split(":", 1)[1])
    except ValueError:
        raise UserError(f"--data: expected synthetic:N, got {spec!r}") from None
    if n < minimum:
        raise UserError(f"--data: synthetic:N needs N >= {minimum}, got {n}")
    return n


def load_dataset(specs: str | list[str], preset: Preset, seed: int) -> tuple[SampleDataset, SampleDataset]:
    """``synthetic:N`` -> (train, val) synthetic datasets; one or more directories -> their
    ``train`` and ``val`` splits (:func:`nmp_sumo.dataset.open_dataset`, which checks the preset's
    grid; several directories train as one :class:`~nmp_sumo.dataset.DatasetUnion`)."""
    specs = [specs] if isinstance(specs, str) else list(specs)
    if any(s.startswith("synthetic:") for s in specs):
        if len(specs) > 1:
            raise UserError("--data: synthetic:N cannot be combined with other datasets")
        n = synthetic_count(specs[0], minimum=1)
        return (SyntheticDataset(preset, n, seed=seed),
                SyntheticDataset(preset, max(2, n // 8), seed=seed + 1))
    for spec in specs:
        if not Path(spec).is_dir():
            raise UserError(f"--data: {spec!r} is neither a dataset directory nor synthetic:N")
    return open_dataset(specs, "train", preset), open_dataset(specs, "val", preset)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="nmp-sumo train", description=__doc__.splitlines()[0])
    p.add_argument("--data", required=True, action="append",
                   help="dataset directory (repeat to train on several as one), or synthetic:N")
    p.add_argument("--preset", default="cpu")
    p.add_argument("--model", default="nmp", choices=MODELS,
                   help="nmp (default) or a learned baseline of paper section 4.1")
    p.add_argument("--out", required=True, help="run directory (checkpoints, logs)")
    p.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    p.add_argument("--steps", type=int, default=None, help="total optimizer steps")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="a TrainConfig field: lr=3e-4, loss.use_gamma=false (train. prefix optional)")
    args = p.parse_args(argv)
    try:
        cfg = TrainConfig(preset=args.preset, model=args.model)
    except ValueError as e:
        raise UserError(str(e)) from None
    cfg = apply_overrides(cfg, args.overrides + ([f"steps={args.steps}"] if args.steps is not None else []))
    ds_train, ds_val = load_dataset(args.data, get_preset(cfg.preset), cfg.seed)
    violation_fn = None if args.data[0].startswith("synthetic:") else rule_violations
    rank0 = int(os.environ.get("RANK", "0")) == 0
    # recorded before the first step (a run that stops early says what it ran with); not over an
    # existing run that train() will refuse to overwrite (its last.pt without --resume)
    if rank0 and (args.resume or not (Path(args.out) / "last.pt").exists()):
        write_config(args.out, {"data": args.data, "train": cfg, "preset": get_preset(cfg.preset)})
    res = train(cfg, ds_train, ds_val, args.out, resume=args.resume, violation_fn=violation_fn)
    if rank0:
        print(f"trained to step {res.step}; checkpoints in {res.out_dir}")
    if dist.is_initialized():
        dist.destroy_process_group()
    return 0


if __name__ == "__main__":
    sys.exit(main())
