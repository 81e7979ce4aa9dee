"""Motion-forecasting metrics (Table 1): centre errors of detections matched to ground truth.

A detection of score ``>= score_threshold`` is matched to a ground-truth vehicle (present at
t = 0, with >= ``min_points`` LiDAR points) greedily by descending score when their BEV IoU at
t = 0 is ``>= match_iou`` (0.5), each vehicle at most once.  For every matched pair and every
output time at which the vehicle exists, the centre error ``e = c_pred - c_gt`` [m] gives

- L1 = ``|e_x| + |e_y|``, L2 = ``||e||``;
- along = ``|e . u|``, across = ``|e . n|``, with ``u`` the ground-truth trajectory's direction at
  that time -- the ground-truth box heading (a vehicle drives along its heading; unlike a finite
  difference it stays defined when the vehicle stands still) -- and ``n`` its normal.

Each is averaged over all matched pairs present at that time; a time with no pair is ``None``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nmp_sumo.model.anchors import iou_matrix

FORECAST_TIMES = (0.0, 1.0, 2.0, 3.0)  # [s] Table 1's columns
KINDS = ("along", "across", "l1", "l2")


def match_detections(det_boxes0: np.ndarray, det_scores: np.ndarray, gt_boxes0: np.ndarray,
                     counted: np.ndarray, iou: float = 0.5) -> list[tuple[int, int]]:
    """Greedy by score: ``(detection, ground truth)`` index pairs with IoU ``>= iou`` at t = 0."""
    if len(det_boxes0) == 0 or len(gt_boxes0) == 0:
        return []
    m = np.where(np.asarray(counted)[None, :], iou_matrix(det_boxes0, gt_boxes0), -1.0)
    taken = np.zeros(len(gt_boxes0), bool)
    pairs = []
    for i in np.argsort(-np.asarray(det_scores), kind="stable"):
        row = np.where(taken, -1.0, m[i])
        j = int(row.argmax())
        if row[j] >= iou:
            pairs.append((int(i), j))
            taken[j] = True
    return pairs


def centre_errors(pred_xy: np.ndarray, gt_boxes: np.ndarray) -> dict[str, np.ndarray]:
    """Errors of predicted centres ``(..., 2)`` against ground-truth boxes ``(..., 5)``:
    ``{"along", "across", "l1", "l2"}`` each ``(...)`` [m]."""
    e = np.asarray(pred_xy, np.float64) - np.asarray(gt_boxes, np.float64)[..., :2]
    h = np.asarray(gt_boxes, np.float64)[..., 4]
    u = np.stack([np.cos(h), np.sin(h)], -1)
    along = np.sum(e * u, -1)
    across = e[..., 1] * u[..., 0] - e[..., 0] * u[..., 1]
    return {"along": np.abs(along), "across": np.abs(across),
            "l1": np.abs(e).sum(-1), "l2": np.linalg.norm(e, axis=-1)}


@dataclass
class ForecastAccumulator:
    """Sums of the errors per output timestep over a split."""

    num_steps: int  # T
    match_iou: float = 0.5
    score_threshold: float = 0.5
    min_points: int = 1
    _sum: dict = field(default_factory=dict)
    _count: np.ndarray | None = None

    def __post_init__(self) -> None:
        self._sum = {k: np.zeros(self.num_steps) for k in KINDS}
        self._count = np.zeros(self.num_steps, np.int64)

    def add(self, det_boxes: np.ndarray, det_scores: np.ndarray, gt_boxes: np.ndarray,
            gt_valid: np.ndarray, gt_points: np.ndarray) -> int:
        """One sample: detections ``(D, T, 5)``, ``(D,)``; ground truth ``(K, T, 5)``, ``(K, T)``,
        ``(K,)``.  Returns the number of matched pairs."""
        if len(gt_boxes) == 0 or len(det_boxes) == 0:
            return 0
        keep = np.asarray(det_scores) >= self.score_threshold
        db, ds = np.asarray(det_boxes, np.float64)[keep], np.asarray(det_scores)[keep]
        gb = np.asarray(gt_boxes, np.float64)
        valid = np.asarray(gt_valid, bool)
        counted = valid[:, 0] & (np.asarray(gt_points) >= self.min_points)
        pairs = match_detections(db[:, 0] if len(db) else np.zeros((0, 5)), ds, gb[:, 0], counted,
                                 self.match_iou)
        for i, j in pairs:
            err = centre_errors(db[i, :, :2], gb[j])
            v = valid[j]
            for k in KINDS:
                self._sum[k] += np.where(v, err[k], 0.0)
            self._count += v
        return len(pairs)

    def result(self, plan_times, times=FORECAST_TIMES) -> dict[str, dict[float, float | None]]:
        """``{kind: {time: mean error [m] or None}}`` at ``times`` (those among ``plan_times``)."""
        idx = {t: _time_index(plan_times, t) for t in times}
        out = {}
        for k in KINDS:
            out[k] = {t: (None if i is None or self._count[i] == 0
                          else float(self._sum[k][i] / self._count[i])) for t, i in idx.items()}
        return out


def _time_index(plan_times, t: float) -> int | None:
    """Index of time ``t`` [s] among ``plan_times`` (None when it is not one of them)."""
    d = np.abs(np.asarray(plan_times, np.float64) - t)
    i = int(d.argmin())
    return i if d[i] < 1e-6 else None
