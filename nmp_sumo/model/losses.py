"""The multi-task loss ``L = L_perception + beta * L_planning`` (paper section 3.3).

Perception: binary cross-entropy over anchors with hard negative mining (every positive, and the
``neg_ratio`` x as many highest-loss background anchors, at least ``min_negatives``), plus
``alpha`` times a weighted smooth-L1 over the 6 regression outputs of every associated anchor,
summed over all timesteps where its box exists.  Both are normalized by the sample's number of
positive anchors (at least 1).  ``cls_loss="focal"`` replaces the mined BCE by RetinaNet's focal
loss over every non-ignored anchor (same normalization).

Planning: the max-margin loss of Eq. (costmap_obj), per sample

    max_i  sum_{t=1}^{T-1} [ c_hat^t - c_i^t + d_i^t + gamma_i^t ]_+

with ``c_hat^t`` the cost at the demonstration's waypoint, ``c_i^t`` at negative ``i``'s,
``d_i^t`` their L2 distance [m], and ``gamma_i^t = gamma`` where negative ``i`` violates a traffic
rule at ``t`` (0 elsewhere).  ``t = 0`` is left out of the sum: every trajectory starts at the
ego's pose, so its term is the same constant for all of them.  Negatives come from the sampler;
with probability ``p_random_init`` a negative ignores the ego's initial speed (a speed drawn from
``U[0, random_init_speed]`` replaces it).  Violations: collision of the ego box with another
vehicle's ground-truth box at ``t`` (here), plus whatever a caller's :data:`ViolationFn` returns
(red stop line, solid yellow line, off-road, failure to yield: :mod:`nmp_sumo.dataset.rules`;
``yield_violations=False`` hands it the sample's context without its yield situation).

``violation_weight`` (default 0: the paper's loss exactly) adds a term that is not in the paper,
the *located violation* term, per sample

    violation_weight * mean_{i violating}  sum_{t: negative i violates at t} [ c_hat^t - c_i^t + gamma ]_+

over the negatives that violate at some ``t >= 1`` (0 for a sample without one).  The paper's
``max_i`` trains the cost at the single worst negative only, and with ``d_i^t`` in metres that is
nearly always a far-off, rule-abiding one, so the cost at other vehicles' future positions gets
almost no gradient; this term charges every violating waypoint, where the violation happens, by
at least ``gamma`` over the demonstration.

Every loss is a per-sample value averaged over the batch, so that DDP's gradient averaging over
equal shards gives exactly the single-process gradient of the same global batch.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Any, Callable

import numpy as np
import torch
import torch.nn.functional as F

from nmp_sumo.model.anchors import AnchorTargets
from nmp_sumo.config import GridConfig, TimeConfig
from nmp_sumo.geometry import hits_over_time
from nmp_sumo.model.network import NMPOutput
from nmp_sumo.dataset.loader import RuleContext
from nmp_sumo.dataset.sample import Batch
from nmp_sumo.model.sampler import SamplerConfig, sample_trajectories, waypoint_costs

# (violation_context, xy (N, T, 2) [m], heading (N, T) [rad]) -> (N, T) bool
ViolationFn = Callable[[Any, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class LossConfig:
    """Weights and sampling of the multi-task loss."""

    alpha: float = 1.0  # regression weight in L_perception
    cls_weight: float = 1.0  # classification weight in L_perception (the paper: 1)
    cls_loss: str = "ohem"  # "ohem": the paper's BCE + hard negative mining; "focal": RetinaNet's
    focal_alpha: float = 0.25  # focal loss: weight of the positives (RetinaNet: 0.25)
    focal_gamma: float = 2.0  # focal loss: focusing exponent (RetinaNet: 2)
    beta: float = 0.1  # planning weight in L
    reg_weights: tuple[float, ...] = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0)  # (l_x, l_y, s_w, s_h, sin, cos)
    neg_ratio: float = 3.0  # hard negatives per positive anchor
    min_negatives: int = 16  # hard negatives when a sample has (almost) no positive
    min_points: int = 1  # boxes with fewer LiDAR points are ignored by perception
    num_negatives: int = 256  # N sampled negative trajectories per sample
    p_random_init: float = 0.8  # a negative ignores the ego's initial speed with this probability
    random_init_speed: float = 15.0  # [m/s] upper end of that random initial speed
    gamma: float = 10.0  # traffic-rule violation cost (same units as the cost volume)
    use_gamma: bool = True  # False: the "no penalty" ablation
    collision_margin: float = 0.0  # [m] SAT margin of the collision violation (>= 0: overlap by more)
    violation_weight: float = 0.0  # weight of the located violation term (not in the paper; 0 = off)
    # gamma charges a failure to yield (the closed loop's PET / DRAC rule, :mod:`nmp_sumo.dataset.rules`);
    # off by default: it costs several times the other map rules on samples near a yielding link
    yield_violations: bool = False

    def __post_init__(self) -> None:
        for f in fields(self):
            vals = getattr(self, f.name)
            for v in (vals if isinstance(vals, tuple) else (vals,)):
                if isinstance(v, float) and not math.isfinite(v):
                    raise ValueError(f"{f.name}: must be finite numbers, got {vals}")
        if len(self.reg_weights) != 6:
            raise ValueError(f"reg_weights: needs 6 values, got {len(self.reg_weights)}")
        for name in ("alpha", "cls_weight", "beta", "neg_ratio", "gamma", "random_init_speed",
                     "violation_weight", "collision_margin"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: must be >= 0, got {getattr(self, name)}")
        if self.cls_loss not in ("ohem", "focal"):
            raise ValueError(f"cls_loss: expected 'ohem' or 'focal', got {self.cls_loss!r}")
        if not 0 <= self.focal_alpha <= 1:
            raise ValueError(f"focal_alpha: must be in [0, 1], got {self.focal_alpha}")
        if self.num_negatives < 1:
            raise ValueError(f"num_negatives: must be >= 1, got {self.num_negatives}")
        if not 0 <= self.p_random_init <= 1:
            raise ValueError(f"p_random_init: must be in [0, 1], got {self.p_random_init}")
        if not isinstance(self.yield_violations, bool):
            raise ValueError(f"yield_violations: must be true or false, got {self.yield_violations!r}")


@dataclass
class Losses:
    """Scalar losses of a batch (tensors with grad where they enter ``total``)."""

    total: torch.Tensor
    perception: torch.Tensor
    cls: torch.Tensor
    reg: torch.Tensor
    planning: torch.Tensor


@dataclass(frozen=True)
class Negatives:
    """Negative trajectories of a batch."""

    xy: torch.Tensor  # (B, N, T, 2) [m]
    heading: torch.Tensor  # (B, N, T) [rad]
    violation: torch.Tensor  # (B, N, T) bool


# --- perception -------------------------------------------------------------------------------

def stack_targets(targets: list[AnchorTargets], device: torch.device) -> tuple[torch.Tensor, ...]:
    """``label (B, N)``, ``reg (B, N, T, 6)``, ``reg_valid (B, N, T)`` on ``device``."""
    label = torch.from_numpy(np.stack([t.label for t in targets]).astype(np.int64)).to(device)
    reg = torch.from_numpy(np.stack([t.reg for t in targets])).to(device)
    valid = torch.from_numpy(np.stack([t.reg_valid for t in targets])).to(device)
    return label, reg, valid


def flatten_logits(out: NMPOutput) -> torch.Tensor:
    """``cls (B, N)`` in the anchors' ``(h, w, A)`` order."""
    b, a, h, w = out.cls_logits.shape
    return out.cls_logits.permute(0, 2, 3, 1).reshape(b, h * w * a)


def flatten_outputs(out: NMPOutput) -> tuple[torch.Tensor, torch.Tensor]:
    """``cls (B, N)`` and ``reg (B, N, T, 6)`` in the anchors' ``(h, w, A)`` order."""
    b, a, t, _, h, w = out.reg.shape
    return flatten_logits(out), out.reg.permute(0, 4, 5, 1, 2, 3).reshape(b, h * w * a, t, 6)


def classification_loss(logits: torch.Tensor, label: torch.Tensor, cfg: LossConfig) -> torch.Tensor:
    """Per-sample BCE with hard negative mining: logits, label ``(B, N)`` -> ``(B,)``."""
    ce = F.binary_cross_entropy_with_logits(logits, (label == 1).to(logits.dtype), reduction="none")
    pos = label == 1
    neg = label == 0
    num_pos = pos.sum(1)
    k = torch.maximum((cfg.neg_ratio * num_pos).long(), torch.full_like(num_pos, cfg.min_negatives))
    k = torch.minimum(k, neg.sum(1))
    neg_loss = torch.where(neg, ce, torch.full_like(ce, -1.0))
    ranked = neg_loss.detach().sort(dim=1, descending=True).indices
    rank = torch.empty_like(ranked)
    rank.scatter_(1, ranked, torch.arange(ce.shape[1], device=ce.device).expand_as(ranked))
    hard = neg & (rank < k[:, None])
    total = (ce * (pos | hard)).sum(1)
    return total / num_pos.clamp(min=1)


def focal_loss(logits: torch.Tensor, label: torch.Tensor, cfg: LossConfig) -> torch.Tensor:
    """Per-sample focal loss (Lin et al., ICCV 2017) over every non-ignored anchor, normalized by
    the sample's number of positives (at least 1): logits, label ``(B, N)`` -> ``(B,)``."""
    y = (label == 1).to(logits.dtype)
    ce = F.binary_cross_entropy_with_logits(logits, y, reduction="none")
    p = torch.sigmoid(logits)
    p_t = p * y + (1 - p) * (1 - y)
    a_t = cfg.focal_alpha * y + (1 - cfg.focal_alpha) * (1 - y)
    fl = a_t * (1 - p_t).pow(cfg.focal_gamma) * ce * (label >= 0).to(logits.dtype)
    return fl.sum(1) / (label == 1).sum(1).clamp(min=1)


def regression_loss(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor,
                    label: torch.Tensor, cfg: LossConfig) -> torch.Tensor:
    """Per-sample weighted smooth-L1 over valid timesteps: ``(B, N, T, 6)`` -> ``(B,)``."""
    w = torch.tensor(cfg.reg_weights, dtype=pred.dtype, device=pred.device)
    l1 = F.smooth_l1_loss(pred, target, reduction="none", beta=1.0 / 9.0) * w
    per = (l1.sum(-1) * valid).sum((1, 2))
    return per / (label == 1).sum(1).clamp(min=1)


# --- planning ---------------------------------------------------------------------------------

def max_margin_loss(gt_cost: torch.Tensor, neg_cost: torch.Tensor, dist: torch.Tensor,
                    violation: torch.Tensor, gamma: float) -> torch.Tensor:
    """Eq. (costmap_obj) per sample.

    gt_cost ``(B, T)``, neg_cost / dist ``(B, N, T)``, violation ``(B, N, T)`` bool -> ``(B,)``;
    timestep 0 is left out (module docstring).
    """
    g = violation.to(neg_cost.dtype) * gamma
    margin = F.relu(gt_cost[:, None, 1:] - neg_cost[..., 1:] + dist[..., 1:] + g[..., 1:])
    return margin.sum(-1).max(-1).values


def located_violation_loss(gt_cost: torch.Tensor, neg_cost: torch.Tensor,
                           violation: torch.Tensor, gamma: float) -> torch.Tensor:
    """The located violation term per sample (module docstring), without its weight.

    gt_cost ``(B, T)``, neg_cost ``(B, N, T)``, violation ``(B, N, T)`` bool -> ``(B,)``;
    timestep 0 is left out as in :func:`max_margin_loss`.
    """
    v = violation[..., 1:].to(neg_cost.dtype)
    hinge = F.relu(gt_cost[:, None, 1:] - neg_cost[..., 1:] + gamma) * v  # 0 where none
    violating = (v.sum(-1) > 0).sum(-1).to(neg_cost.dtype)  # (B,) negatives that violate
    return hinge.sum((1, 2)) / violating.clamp(min=1)


def collision_violations(xy: np.ndarray, heading: np.ndarray, ego_size, boxes: np.ndarray,
                         valid: np.ndarray, margin: float = 0.0) -> np.ndarray:
    """``(N, T)`` bool: the ego box at ``xy (N, T, 2)``, ``heading (N, T)`` overlaps one of the
    other vehicles' boxes ``(K, T, 5)`` that exist at ``t`` (``valid (K, T)``); SAT test
    (:func:`nmp_sumo.geometry.hits_over_time`, compiled)."""
    n, t = heading.shape
    if len(boxes) == 0 or not valid.any():
        return np.zeros((n, t), bool)
    ego = np.concatenate([xy, np.broadcast_to(np.asarray(ego_size, np.float64), (n, t, 2)),
                          heading[..., None]], -1)  # (N, T, 5)
    return hits_over_time(ego, boxes, valid, margin)


def sample_negatives(batch: Batch, time: TimeConfig, cfg: LossConfig, seeds: list[int],
                     violation_fn: ViolationFn | None = None,
                     sampler_cfg: SamplerConfig = SamplerConfig(),
                     skip: list[bool] | None = None) -> Negatives:
    """``cfg.num_negatives`` negatives per sample, sample ``b`` drawn from ``seeds[b]``.

    ``skip[b]`` (optional): sample ``b`` carries no planning loss (a rotated sample), so its
    negatives are drawn as usual but their violations (collisions, rules) are not computed: all
    False.  The other samples' negatives are the same bytes either way."""
    xs, hs, vs = [], [], []
    boxes = batch.gt_boxes.cpu().numpy().astype(np.float64)
    valid = batch.gt_valid.cpu().numpy()
    for b in range(len(batch)):
        rng = np.random.default_rng(seeds[b])
        n = cfg.num_negatives
        v0 = np.full(n, max(0.0, float(batch.init_speed[b])))
        rand = rng.random(n) < cfg.p_random_init
        v0[rand] = rng.uniform(0.0, cfg.random_init_speed, int(rand.sum()))
        tr = sample_trajectories(n, v0, float(batch.init_curvature[b]), time, rng, sampler_cfg)
        if skip is not None and skip[b]:
            xs.append(tr.xy)
            hs.append(tr.heading)
            vs.append(np.zeros(tr.xy.shape[:2], dtype=bool))
            continue
        viol = collision_violations(tr.xy, tr.heading, batch.ego_size[b].tolist(), boxes[b],
                                    valid[b], cfg.collision_margin)
        if violation_fn is not None:
            ctx = batch.violation_context[b]
            if not cfg.yield_violations and isinstance(ctx, RuleContext):
                ctx = ctx.without_yield()
            viol |= np.asarray(violation_fn(ctx, tr.xy, tr.heading), bool)
        xs.append(tr.xy)
        hs.append(tr.heading)
        vs.append(viol)
    return Negatives(xy=torch.from_numpy(np.stack(xs).astype(np.float32)),
                     heading=torch.from_numpy(np.stack(hs).astype(np.float32)),
                     violation=torch.from_numpy(np.stack(vs)))


def planning_loss(cost: torch.Tensor, demo: torch.Tensor, neg: Negatives, grid: GridConfig,
                  cfg: LossConfig) -> torch.Tensor:
    """Max-margin loss per sample ``(B,)`` of cost ``(B, T, H, W)`` and demo ``(B, T, 2)``."""
    nxy = neg.xy.to(cost.device)
    gt_c = waypoint_costs(cost, demo[:, None], grid)[:, 0]  # (B, T)
    neg_c = waypoint_costs(cost, nxy, grid)  # (B, N, T)
    dist = torch.linalg.vector_norm(nxy - demo[:, None].to(nxy.dtype), dim=-1)
    gamma = cfg.gamma if cfg.use_gamma else 0.0
    viol = neg.violation.to(cost.device)
    loss = max_margin_loss(gt_c, neg_c, dist, viol, gamma)
    if cfg.violation_weight > 0:
        loss = loss + cfg.violation_weight * located_violation_loss(gt_c, neg_c, viol, gamma)
    return loss


def total_loss(out: NMPOutput, batch: Batch, targets: tuple[torch.Tensor, ...] | None,
               neg: Negatives | None, grid: GridConfig, cfg: LossConfig,
               plan_mask: torch.Tensor | None = None) -> Losses:
    """``L = L_perception + beta * L_planning``, averaged over the batch.  ``targets=None`` drops
    perception (planning-only), ``neg=None`` drops planning (detection-only); ``plan_mask (B,)``
    bool averages the planning loss over the marked samples only (0 when none is)."""
    zero = out.cost.sum() * 0.0
    cls = reg = zero
    if targets is not None:
        label, reg_t, reg_valid = targets
        logits, reg_p = flatten_outputs(out)
        cls_fn = focal_loss if cfg.cls_loss == "focal" else classification_loss
        cls = cls_fn(logits, label, cfg).mean()
        reg = regression_loss(reg_p, reg_t, reg_valid, label, cfg).mean()
    perception = cfg.cls_weight * cls + cfg.alpha * reg
    plan = zero
    if neg is not None:
        per = planning_loss(out.cost, batch.demo.to(out.cost.device), neg, grid, cfg)
        if plan_mask is None:
            plan = per.mean()
        else:
            m = plan_mask.to(per.device, per.dtype)
            plan = (per * m).sum() / m.sum().clamp(min=1.0)
    return Losses(total=perception + cfg.beta * plan, perception=perception, cls=cls, reg=reg,
                  planning=plan)
