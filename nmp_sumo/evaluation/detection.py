"""Detection mAP (Table 4) and the orientation table.

Detections come from :func:`nmp_sumo.model.decode.decode_detections`.

mAP (paper section 4.2 "vehicles without LiDAR points are not considered"): per IoU threshold,
over the whole split, detections sorted by score; within its sample a detection is a true
positive when its best-IoU ground-truth box (among those with >= ``min_points`` points) reaches
the threshold and is not yet taken, a false positive when that box is taken (a duplicate) or
nothing reaches the threshold -- unless it reaches the threshold with a box that has no points,
in which case it is ignored (neither).  AP is the area under the precision envelope over recall
(all points, VOC 2010 style), x 100.  With no countable ground truth, AP is ``None``.

Orientation (not in the paper; nuScenes' true-positive matching and orientation error, AOE, by
orientation bin): detections at least ``score_threshold`` probable are matched to ground-truth
vehicles (with >= ``min_points`` points) greedily by descending score when their centres are
within ``match_distance`` = 2 m at t = 0, each vehicle at most once.  A vehicle's bin is its
heading in the ego frame folded to [0, 90] deg (0: parallel to the ego, 90: crossing); per bin
the table gives the share of vehicles matched and the median orientation error of the matched
ones, the smallest angle between the two boxes' headings, with period 180 deg (a box turned by
half a turn is the same footprint).  An IoU-matched metric cannot show a detector that puts
every box parallel to the ego: a box 20 deg off rarely reaches IoU 0.5 with its vehicle.

The vehicles ahead (not in the paper): the same matches, by where the vehicle is.  A vehicle
whose centre lies in the ego's corridor (``|y| <= AHEAD_HALF_WIDTH`` = 2.5 m, half a lane either
side of the ego's axis) and ``AHEAD_BANDS`` metres ahead is one a planner must see to brake for;
per band the share matched, and the same share over every other vehicle.  mAP pools them with
the parked and distant vehicles, and a collision guard that plans on the detections (the
``nmp`` planner's) sees only those above its threshold.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nmp_sumo.model.anchors import iou_matrix

MAP_IOUS = (0.5, 0.6, 0.7, 0.8, 0.9)  # Table 4's thresholds
ORIENTATION_BINS = (0.0, 5.0, 15.0, 35.0, 60.0, 90.0)  # [deg] of the vehicle's heading vs the ego
AHEAD_BANDS = (0.0, 10.0, 20.0, 30.0)  # [m] ahead of the ego's centre
AHEAD_HALF_WIDTH = 2.5  # [m] either side of the ego's axis


@dataclass
class DetectionAccumulator:
    """Collects detections and ground truth at t = 0 over a split; :meth:`mean_ap` at the end."""

    min_points: int = 1
    _dets: list = field(default_factory=list)  # (boxes (D, 5), scores (D,)) per sample
    _gts: list = field(default_factory=list)  # (boxes (K, 5), counted (K,) bool) per sample

    def add(self, det_boxes: np.ndarray, det_scores: np.ndarray, gt_boxes: np.ndarray,
            gt_valid: np.ndarray, gt_points: np.ndarray) -> None:
        """One sample: detections at t = 0 ``(D, 5)`` and ``(D,)``; ground truth ``(K, T, 5)``,
        ``(K, T)``, ``(K,)`` (only boxes present at t = 0 take part)."""
        present = np.asarray(gt_valid)[:, 0] if len(gt_boxes) else np.zeros(0, bool)
        gb = np.asarray(gt_boxes, np.float64)[present, 0] if len(gt_boxes) else np.zeros((0, 5))
        counted = np.asarray(gt_points)[present] >= self.min_points
        self._dets.append((np.asarray(det_boxes, np.float64).reshape(-1, 5),
                           np.asarray(det_scores, np.float64).reshape(-1)))
        self._gts.append((gb.reshape(-1, 5), counted))

    @property
    def num_gt(self) -> int:
        """Counted ground-truth boxes (with LiDAR points)."""
        return int(sum(c.sum() for _, c in self._gts))

    def _ranked(self, iou: float) -> tuple[np.ndarray, np.ndarray]:
        """Every considered detection's score and true-positive flag at ``iou``, best first."""
        scores, tps = [], []
        for (db, ds), (gb, counted) in zip(self._dets, self._gts):
            if len(db) == 0:
                continue
            m = iou_matrix(db, gb) if len(gb) else np.zeros((len(db), 0))
            taken = np.zeros(len(gb), bool)
            for i in np.argsort(-ds, kind="stable"):
                cm = np.where(counted, m[i], -1.0)
                j = int(cm.argmax()) if len(gb) else -1
                if j >= 0 and cm[j] >= iou:
                    tps.append(not taken[j])
                    taken[j] = True
                elif len(gb) and np.where(~counted, m[i], -1.0).max() >= iou:
                    continue  # on a vehicle without points: not considered
                else:
                    tps.append(False)
                scores.append(ds[i])
        order = np.argsort(-np.asarray(scores, np.float64), kind="stable")
        return np.asarray(scores, np.float64)[order], np.asarray(tps, np.float64)[order]

    def average_precision(self, iou: float) -> float | None:
        """AP x 100 at BEV IoU ``iou``; None without countable ground truth."""
        n_gt = self.num_gt
        if n_gt == 0:
            return None
        _, tp = self._ranked(iou)
        if len(tp) == 0:
            return 0.0
        ctp, cfp = np.cumsum(tp), np.cumsum(1.0 - tp)
        recall = ctp / n_gt
        precision = ctp / (ctp + cfp)
        mrec = np.concatenate([[0.0], recall, [1.0]])
        mpre = np.concatenate([[0.0], precision, [0.0]])
        mpre = np.maximum.accumulate(mpre[::-1])[::-1]
        return float(100.0 * np.sum((mrec[1:] - mrec[:-1]) * mpre[1:]))

    def operating_point(self, iou: float = 0.5) -> dict[str, float] | None:
        """The score threshold of highest F1 at BEV IoU ``iou`` (every detection at least that
        probable kept) with its precision and recall; None without ground truth or detections."""
        n_gt = self.num_gt
        scores, tp = self._ranked(iou)
        if n_gt == 0 or len(tp) == 0:
            return None
        ctp = np.cumsum(tp)
        k = np.arange(1, len(tp) + 1)
        last = np.r_[scores[1:] != scores[:-1], True]  # a threshold keeps every tie
        f1 = np.where(last, 2 * ctp / (k + n_gt), -1.0)
        i = int(f1.argmax())
        return {"threshold": float(scores[i]), "precision": float(ctp[i] / k[i]),
                "recall": float(ctp[i] / n_gt), "f1": float(f1[i])}

    def mean_ap(self, ious=MAP_IOUS) -> dict[float, float | None]:
        """``{iou: AP x 100 or None}`` (one class, vehicles: AP is the mAP)."""
        return {float(t): self.average_precision(t) for t in ious}


def folded_heading_deg(heading: np.ndarray) -> np.ndarray:
    """Headings [rad] -> their angle to the ego's axis, folded to [0, 90] deg."""
    return np.abs((np.degrees(np.asarray(heading, np.float64)) + 90.0) % 180.0 - 90.0)


@dataclass
class OrientationAccumulator:
    """nuScenes-style centre-distance matching and orientation error per orientation bin
    (module doc)."""

    score_threshold: float = 0.5
    match_distance: float = 2.0  # [m]
    min_points: int = 1
    bins: tuple[float, ...] = ORIENTATION_BINS
    _rel: list = field(default_factory=list)  # folded headings of the counted vehicles [deg]
    _err: list = field(default_factory=list)  # their orientation errors [deg], NaN when missed
    _xy: list = field(default_factory=list)  # their centres (K, 2) in the ego frame [m]

    def add(self, det_boxes: np.ndarray, det_scores: np.ndarray, gt_boxes: np.ndarray,
            gt_valid: np.ndarray, gt_points: np.ndarray) -> int:
        """One sample: detections at t = 0 ``(D, 5)``, ``(D,)``; ground truth ``(K, T, 5)``,
        ``(K, T)``, ``(K,)``.  Returns the number of matched vehicles."""
        if len(gt_boxes) == 0:
            return 0
        gb = np.asarray(gt_boxes, np.float64)[:, 0]
        counted = np.asarray(gt_valid, bool)[:, 0] & (np.asarray(gt_points) >= self.min_points)
        gb = gb[counted]
        err = np.full(len(gb), np.nan)
        db = np.asarray(det_boxes, np.float64).reshape(-1, 5)
        ds = np.asarray(det_scores, np.float64).reshape(-1)
        keep = ds >= self.score_threshold
        db, ds = db[keep], ds[keep]
        if len(db) and len(gb):
            d = np.hypot(db[:, None, 0] - gb[None, :, 0], db[:, None, 1] - gb[None, :, 1])
            for i in np.argsort(-ds, kind="stable"):
                row = np.where(np.isnan(err), d[i], np.inf)
                j = int(row.argmin())
                if row[j] <= self.match_distance:
                    err[j] = folded_heading_deg(db[i, 4] - gb[j, 4])
        self._rel.append(folded_heading_deg(gb[:, 4]))
        self._err.append(err)
        self._xy.append(gb[:, :2])
        return int(np.isfinite(err).sum())

    def ahead_result(self, bands: tuple[float, ...] = AHEAD_BANDS,
                     half_width: float = AHEAD_HALF_WIDTH) -> list[dict]:
        """The vehicles ahead (module doc): per band ``{"lo", "hi", "vehicles", "matched" (share
        or None)}``, then ``{"lo": None, "hi": None, ...}`` for every other vehicle."""
        xy = np.concatenate(self._xy) if self._xy else np.zeros((0, 2))
        hit = np.isfinite(np.concatenate(self._err)) if self._err else np.zeros(0, bool)
        corridor = np.abs(xy[:, 1]) <= half_width
        rest = np.ones(len(xy), bool)
        out = []
        for lo, hi in zip(bands[:-1], bands[1:]):
            m = corridor & (xy[:, 0] > lo) & (xy[:, 0] <= hi)
            rest &= ~m
            out.append({"lo": lo, "hi": hi, "vehicles": int(m.sum()),
                        "matched": float(hit[m].mean()) if m.any() else None})
        out.append({"lo": None, "hi": None, "vehicles": int(rest.sum()),
                    "matched": float(hit[rest].mean()) if rest.any() else None})
        return out

    def result(self) -> list[dict]:
        """Per bin: ``{"lo", "hi", "vehicles", "matched" (share or None), "median_error" [deg]
        or None, "mean_error"}``."""
        rel = np.concatenate(self._rel) if self._rel else np.zeros(0)
        err = np.concatenate(self._err) if self._err else np.zeros(0)
        out = []
        for k, (lo, hi) in enumerate(zip(self.bins[:-1], self.bins[1:])):
            last = k == len(self.bins) - 2
            m = (rel >= lo) & ((rel <= hi) if last else (rel < hi))
            e = err[m][np.isfinite(err[m])]
            out.append({"lo": lo, "hi": hi, "vehicles": int(m.sum()),
                        "matched": float(len(e) / m.sum()) if m.sum() else None,
                        "median_error": float(np.median(e)) if len(e) else None,
                        "mean_error": float(np.mean(e)) if len(e) else None})
        return out
