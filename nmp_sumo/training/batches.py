"""The training batches: which samples each step sees and what is computed for them.

:class:`StepBatches` yields the global batch of every step (a slice of a seeded permutation of
the dataset per epoch, or, with turn balancing, a seeded weighted draw), each DDP rank its
slice; :class:`PrepareBatch` (in the DataLoader's workers) collates it and builds the anchor
targets and the negative trajectories with their rule violations, the negatives of sample ``i``
at step ``s`` from the seed ``(seed, s, i)``.
"""


from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from nmp_sumo.config import Preset
from nmp_sumo.dataset.maneuvers import balance_weights, classify_maneuver
from nmp_sumo.dataset.sample import Batch, SampleDataset, collate
from nmp_sumo.model.anchors import build_targets, make_anchors
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.losses import Negatives, ViolationFn, sample_negatives, stack_targets
from nmp_sumo.training.augment import draw_rotation, rotate_sample


@dataclass
class Prepared:
    """One step's local batch with its anchor targets and negative trajectories."""

    step: int
    batch: Batch
    targets: tuple[torch.Tensor, ...]  # () for the baselines
    negatives: Negatives | None  # None for the baselines
    plan_mask: torch.Tensor | None = None  # (B,) bool: the samples the planning loss sees
    #   (None: all; rotated samples train perception only)


class IndexedSteps(torch.utils.data.Dataset):
    """``(step, i)`` -> ``(step, i, sample)``."""

    def __init__(self, ds: SampleDataset) -> None:
        self.ds = ds

    def __len__(self) -> int:
        return len(self.ds)

    def __getitem__(self, key: tuple[int, int]):
        step, i = key
        return step, i, self.ds[i]


def turn_weights(ds: SampleDataset, cfg: TrainConfig) -> np.ndarray | None:
    """The sampling probabilities of ``cfg.turn_balance`` (None at 0: the uniform permutation),
    from every sample's demonstration (:meth:`NMPDataset.demos`, or the samples themselves)."""
    if cfg.turn_balance == 0:
        return None
    demos = ds.demos() if hasattr(ds, "demos") else np.stack([ds[i].demo for i in range(len(ds))])
    return balance_weights([classify_maneuver(d, starts=cfg.start_class) for d in demos], cfg.turn_balance)


def negative_seed(seed: int, step: int, index: int) -> int:
    """The seed of sample ``index``'s negatives at ``step`` (-1: validation)."""
    return int(np.random.SeedSequence([seed, step + 1, index]).generate_state(1)[0])


class PrepareBatch:
    """collate + anchor targets + negatives (runs in DataLoader workers).  The inputs stay in
    the dataset's dtype (uint8: a quarter of float32's bytes to pass between processes);
    :func:`network_input` converts them where the network runs."""

    def __init__(self, preset: Preset, cfg: TrainConfig, violation_fn: ViolationFn | None) -> None:
        self.preset, self.cfg, self.violation_fn = preset, cfg, violation_fn
        self.anchors = make_anchors(preset.grid)

    def __call__(self, items: list) -> Prepared:
        step = items[0][0]
        if self.cfg.model != "nmp":  # the baselines learn from the demonstration alone
            return Prepared(step, collate([(i, s) for _, i, s in items], float_inputs=False), (), None)
        pairs, keep = [], []
        for _, i, s in items:
            theta = draw_rotation(self.cfg.seed, step, int(i), self.cfg.rot_aug, self.cfg.rot_aug_deg)
            pairs.append((i, s if theta is None else rotate_sample(s, self.preset.grid, theta)))
            keep.append(theta is None)
        batch = collate(pairs, float_inputs=False)
        boxes, valid = batch.gt_boxes.numpy().astype(np.float64), batch.gt_valid.numpy()
        pts = batch.gt_points.numpy()
        tg = [build_targets(self.anchors, boxes[b], valid[b], pts[b], self.cfg.loss.min_points)
              for b in range(len(batch))]
        seeds = [negative_seed(self.cfg.seed, step, int(i)) for i in batch.index]
        # a rotated sample's planning loss is masked: its negatives' violations are not needed
        neg = sample_negatives(batch, self.preset.time, self.cfg.loss, seeds, self.violation_fn,
                               skip=[not k for k in keep])
        mask = None if all(keep) else torch.tensor(keep)
        return Prepared(step, batch, stack_targets(tg, torch.device("cpu")), neg, mask)


class StepBatches(torch.utils.data.Sampler):
    """Yields, for each step from ``start``, this rank's slice of the global batch.

    Without ``weights``: a slice of a seeded permutation of the dataset per epoch (every sample
    equally often).  With ``weights`` ``(n,)`` (turn balancing): ``batch_size`` indices drawn
    with replacement with those probabilities, from the seed ``(seed, step)``, so that a resumed
    run and every DDP rank draw the same global batch."""

    def __init__(self, n: int, cfg: TrainConfig, start: int, stop: int, rank: int, world: int,
                 weights: np.ndarray | None = None) -> None:
        self.n, self.cfg, self.start, self.stop = n, cfg, start, stop
        self.rank, self.world = rank, world
        self.local = cfg.batch_size // world
        if weights is not None and len(weights) != n:
            raise ValueError(f"weights: {len(weights)} for {n} samples")
        self.weights = weights

    def global_indices(self, step: int) -> np.ndarray:
        b = self.cfg.batch_size
        if self.weights is not None:
            return np.random.default_rng([self.cfg.seed, step, 1]).choice(self.n, b, p=self.weights)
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


