"""Planning metrics (Table 3), defined once here (and in docs/reference.md, Open-loop metrics).

For each plan -- ``T`` ego positions ``(T, 2)`` [m] in the current ego frame at the output times
``0, 0.5, ..., 3.0`` s, the first at the ego's pose:

- **L2 at t**: ``||plan[t] - demo[t]||`` [m] to the demonstrated (human / SUMO-driven)
  trajectory, averaged over plans.
- **Collision rate at t**: percentage of plans whose ego footprint overlaps (separating-axis test,
  touching is not overlapping) the ground-truth box of any other vehicle at any output step
  ``0 < s <= t``.  The footprint is the ego's box ``(length, width)`` centred on ``plan[s]`` with
  the heading of the plan's direction of motion (:func:`plan_headings`).
- **Lane violation at t**: percentage of plans whose footprint touches or crosses a solid yellow
  (opposite-direction) line at any output step ``0 < s <= t``; the test is a callable
  (:data:`LaneFn`) so that the map query (:meth:`nmp_sumo.sensors.hdmap.queries.MapQueries.touches_solid_yellow`)
  or hand-made segments plug in.

Step 0 is left out of both rates: every planner starts from the same recorded pose, so a
collision or a touch there is the recording's, not the plan's.  Only the output times are tested
(the ground-truth boxes exist only there).  With no plan, every value is ``None``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from nmp_sumo.geometry import boxes_overlap, path_headings

L2_TIMES = (1.0, 2.0, 3.0)  # [s]
COLLISION_TIMES = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)  # [s]
LANE_TIMES = (1.0, 2.0, 3.0)  # [s]

# ego-frame footprints (T, 5) of one plan -> (T,) bool "touches a solid yellow line"
LaneFn = Callable[[np.ndarray], np.ndarray]


def plan_headings(xy: np.ndarray, min_step: float = 1e-3) -> np.ndarray:
    """Heading ``(T,)`` [rad] of a plan ``(T, 2)`` in the ego frame (:func:`path_headings`: 0 at
    t = 0, then the direction of the last step, held while stopped)."""
    return path_headings(xy, min_step)


def ego_footprints(xy: np.ndarray, ego_size: tuple[float, float]) -> np.ndarray:
    """The ego box along a plan: ``(T, 2)`` -> ``(T, 5)`` [x, y, length, width, heading]."""
    xy = np.asarray(xy, np.float64)
    out = np.zeros((len(xy), 5))
    out[:, :2] = xy
    out[:, 2], out[:, 3] = ego_size
    out[:, 4] = plan_headings(xy)
    return out


def collision_steps(footprints: np.ndarray, boxes: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """``(T,)`` bool: the footprint ``(T, 5)`` overlaps one of the boxes ``(K, T, 5)`` that exist
    at that step (``valid (K, T)``)."""
    boxes = np.asarray(boxes, np.float64).reshape(-1, len(footprints), 5)
    valid = np.asarray(valid, bool).reshape(-1, len(footprints))
    if len(boxes) == 0:
        return np.zeros(len(footprints), bool)
    hit = boxes_overlap(np.asarray(footprints, np.float64)[None], boxes)  # (K, T)
    return (hit & valid).any(0)


def up_to(steps: np.ndarray) -> np.ndarray:
    """``(T,)`` bool per step -> "at any step ``0 < s <= t``" ``(T,)`` (step 0 left out)."""
    s = np.asarray(steps, bool).copy()
    s[0] = False
    return np.logical_or.accumulate(s)


@dataclass
class PlanningAccumulator:
    """Per-plan results of one method over a split; :meth:`result` gives Table 3's row."""

    plan_times: tuple[float, ...]
    _l2: list = field(default_factory=list)  # (T,) per plan
    _col: list = field(default_factory=list)  # (T,) bool per plan, cumulative
    _lane: list = field(default_factory=list)  # (T,) bool per plan, cumulative

    def add(self, plan_xy: np.ndarray, demo: np.ndarray, gt_boxes: np.ndarray, gt_valid: np.ndarray,
            ego_size: tuple[float, float], lane_fn: LaneFn | None = None) -> None:
        """One plan ``(T, 2)`` against the demonstration ``(T, 2)`` and the other vehicles'
        ground truth ``(K, T, 5)`` / ``(K, T)``; ``lane_fn`` None: no solid yellow line known."""
        plan_xy = np.asarray(plan_xy, np.float64)
        if plan_xy.shape != (len(self.plan_times), 2) or not np.isfinite(plan_xy).all():
            raise ValueError(f"plan_xy: expected finite ({len(self.plan_times)}, 2), got "
                             f"{plan_xy.shape}")
        fp = ego_footprints(plan_xy, ego_size)
        self._l2.append(np.linalg.norm(plan_xy - np.asarray(demo, np.float64), axis=-1))
        self._col.append(up_to(collision_steps(fp, gt_boxes, gt_valid)))
        lane = np.zeros(len(fp), bool) if lane_fn is None else np.asarray(lane_fn(fp), bool)
        self._lane.append(up_to(lane))

    def __len__(self) -> int:
        return len(self._l2)

    def result(self) -> dict[str, dict[float, float | None]]:
        """``{"l2": {t: m}, "collision": {t: %}, "lane": {t: %}}``; None where nothing counts."""
        def at(rows: list, times, scale: float) -> dict[float, float | None]:
            out = {}
            for t in times:
                d = np.abs(np.asarray(self.plan_times) - t)
                i = int(d.argmin())
                out[t] = (None if not rows or d[i] > 1e-6
                          else float(scale * np.mean([r[i] for r in rows])))
            return out
        return {"l2": at(self._l2, L2_TIMES, 1.0), "collision": at(self._col, COLLISION_TIMES, 100.0),
                "lane": at(self._lane, LANE_TIMES, 100.0)}
