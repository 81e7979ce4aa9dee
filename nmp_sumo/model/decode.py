"""Detections from the model's outputs: every anchor's classification logit and per-timestep
regression decoded with :func:`nmp_sumo.model.anchors.decode` on
:func:`nmp_sumo.model.anchors.make_anchors`; anchors of probability ``>= score_threshold`` (at
most ``pre_nms`` of the best) go through greedy rotated-box NMS at t = 0 (``nms_iou``), keeping at
most ``max_detections``.  A detection carries its box at every output time: t = 0 is the
detection, t > 0 its motion forecast.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import torch

from nmp_sumo.config import GridConfig
from nmp_sumo.model.anchors import decode, make_anchors, nms_sorted
from nmp_sumo.model.losses import flatten_logits
from nmp_sumo.model.network import NMPOutput


@dataclass(frozen=True)
class DetectionConfig:
    """Decoding and NMS."""

    score_threshold: float = 0.05  # min vehicle probability of a decoded anchor
    pre_nms: int = 500  # best anchors that enter NMS
    nms_iou: float = 0.1  # BEV IoU above which the lower-scored box is suppressed
    max_detections: int = 100  # per sample, after NMS
    min_points: int = 1  # ground truth with fewer LiDAR points is not considered

    def __post_init__(self) -> None:
        if not 0 <= self.score_threshold < 1:
            raise ValueError(f"score_threshold: must be in [0, 1), got {self.score_threshold}")
        if not 0 < self.nms_iou <= 1:
            raise ValueError(f"nms_iou: must be in (0, 1], got {self.nms_iou}")
        for name in ("pre_nms", "max_detections"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: must be >= 1, got {getattr(self, name)}")


@dataclass(frozen=True)
class Detections:
    """``D`` detections of one sample, best first."""

    boxes: np.ndarray  # (D, T, 5) [x, y, length, width, heading] ego frame; t = 0 detection
    scores: np.ndarray  # (D,) vehicle probability, descending

    def __len__(self) -> int:
        return int(len(self.scores))


def nms(boxes: np.ndarray, scores: np.ndarray, iou: float) -> np.ndarray:
    """Greedy NMS of BEV boxes ``(D, 5)``: indices kept, by descending score (compiled:
    :func:`nmp_sumo.model.anchors.nms_sorted`)."""
    order = np.argsort(-np.asarray(scores), kind="stable")
    if len(order) == 0:
        return order
    b = np.ascontiguousarray(np.asarray(boxes, np.float64).reshape(-1, 5)[order])
    return order[nms_sorted(b, float(iou))]


@lru_cache(maxsize=8)
def _flat_anchors(grid: GridConfig) -> np.ndarray:
    return make_anchors(grid).reshape(-1, 5)


def decode_detections(out: NMPOutput, grid: GridConfig,
                      cfg: DetectionConfig = DetectionConfig()) -> list[Detections]:
    """The ``B`` samples' detections with forecasts from the network's output.

    Only the regression of the anchors above ``score_threshold`` is read (gathered from the
    network's layout), so a closed-loop planner pays for its candidates, not for every anchor."""
    anchors = _flat_anchors(grid)
    bsz, a, t, _, h, w = out.reg.shape
    logits = flatten_logits(out)  # the anchors' (h, w, A) order
    prob = torch.sigmoid(logits.float()).detach().cpu().numpy()
    res = []
    for b in range(len(prob)):
        cand = np.nonzero(prob[b] >= cfg.score_threshold)[0]
        cand = cand[np.argsort(-prob[b, cand], kind="stable")[:cfg.pre_nms]]
        if len(cand) == 0:
            res.append(Detections(np.zeros((0, t, 5)), np.zeros(0)))
            continue
        cell, ai = np.divmod(cand, a)
        yy, xx = np.divmod(cell, w)
        idx = [torch.from_numpy(v).to(out.reg.device) for v in (ai, yy, xx)]
        reg = out.reg[b][idx[0], :, :, idx[1], idx[2]].float().detach().cpu().numpy()  # (K, T, 6)
        boxes = decode(np.repeat(anchors[cand][:, None], t, 1), reg.astype(np.float64))
        keep = nms(boxes[:, 0], prob[b, cand], cfg.nms_iou)[:cfg.max_detections]
        res.append(Detections(boxes[keep], prob[b, cand][keep].astype(np.float64)))
    return res


