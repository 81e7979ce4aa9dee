"""Collision guard: the NMP's own detections and motion forecasts as a constraint on its samples.

The paper's planner (Eq. (1)) takes the argmin of the learned cost alone; its perception header
(detections + forecasts) only shapes the backbone in training and explains the plan.  In closed
loop a cost volume that is too low where another vehicle will be lets a sample through that
drives into it: on ``traffic_light`` the ego drifted across the lane line into a car it was
overtaking in the next lane (README, closed loop).  The guard makes that a hard constraint, the
way trajectory-scoring planners use their own forecasts (the at-fault collision multiplier of
nuPlan's PDM-Closed, Dauner et al., CoRL 2023):

    s* = argmin_s  ( K * n_hit(s) + sum_t c^t(s^t) ),

``n_hit(s)`` the number of waypoints ``t >= 1`` at which the ego box at ``s^t`` (inflated by
``margin_lon`` / ``margin_lat``) overlaps the forecast box at ``t`` of a detection at least
``score_threshold`` probable, and ``K`` larger than any difference of learned cost sums, so the
learned cost decides among the samples that hit least, and alone when none hits (then the plan
is the paper's exactly).  As in nuPlan's at-fault rule, two contacts are not the ego's to avoid
and are not counted: at a waypoint where the ego has not moved since the one before (a standing
ego is never at fault; and a guard that charged it would push the ego away from a car forecast
to close in, across a red stop line), and with a box straight behind the ego now (centre behind
the ego's at ``t = 0``, overlapping it sideways: a follower, whose driver is to avoid it).  Only the NMP's own
outputs are used, never the simulator's ground truth about other vehicles.

The same count takes the one traffic rule a learned cost can miss by a metre: a waypoint whose
step from the one before carries the ego's front-bumper point across, in the lane's direction,
the stop line of a lane whose every signal is red (:meth:`MapQueries.crosses_red_stop_line`,
the rule of the loss's gamma term; the signal state is the live one the map raster draws).  It
keeps the ego from creeping over a red line, which a cost with a soft ramp at the line allows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from nmp_sumo.geometry import sat_boxes


@dataclass(frozen=True)
class GuardConfig:
    """Which detections are obstacles and how much room the ego keeps from them."""

    score_threshold: float = 0.3  # detections at least this probable are obstacles
    margin_lon: float = 0.5  # [m] added to the ego box's front and back
    margin_lat: float = 0.3  # [m] added to each side
    min_move: float = 0.1  # [m] since the last waypoint: less is standing (never at fault)

    def __post_init__(self) -> None:
        if not 0 <= self.score_threshold <= 1:
            raise ValueError(f"score_threshold: must be in [0, 1], got {self.score_threshold}")
        if not (self.margin_lon >= 0 and self.margin_lat >= 0):
            raise ValueError(f"margin_lon: the margins must be >= 0 [m], got {self.margin_lon}, "
                             f"{self.margin_lat}")
        if not self.min_move >= 0:
            raise ValueError(f"min_move: must be >= 0 [m], got {self.min_move}")


def hit_counts(xy: np.ndarray, heading: np.ndarray, ego_size: tuple[float, float],
               boxes: np.ndarray, cfg: GuardConfig = GuardConfig()) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading (N, T)`` (ego frame), the number
    of waypoints ``t >= 1`` where the ego, having moved since ``t - 1``, overlaps with its
    inflated box one of ``boxes (D, T, 5)``, leaving out those straight behind it at ``t = 0``
    (the ego at the origin heading +x: centre x < 0 and overlapping it sideways)."""
    xy = np.ascontiguousarray(xy, np.float64)
    heading = np.ascontiguousarray(heading, np.float64)
    b = np.asarray(boxes, np.float64)
    if b.ndim != 3 or b.shape[1:] != (xy.shape[1], 5):
        raise ValueError(f"boxes: expected (D, T={xy.shape[1]}, 5), got {b.shape}")
    follower = (b[:, 0, 0] < 0) & (np.abs(b[:, 0, 1]) < 0.5 * (float(ego_size[1]) + b[:, 0, 3]))
    b = np.ascontiguousarray(b[~follower])
    if len(b) == 0:
        return np.zeros(len(xy), np.int64)
    return _hit_kernel(xy, heading, float(ego_size[0]) + 2 * cfg.margin_lon,
                       float(ego_size[1]) + 2 * cfg.margin_lat, b, cfg.min_move)


@njit(cache=True)
def _hit_kernel(xy, heading, length, width, boxes, min_move):
    n, t_n = heading.shape
    d = boxes.shape[0]
    r_ego = 0.5 * np.sqrt(length * length + width * width)
    out = np.zeros(n, np.int64)
    for i in range(n):
        for t in range(1, t_n):
            x, y = xy[i, t, 0], xy[i, t, 1]
            mx, my = x - xy[i, t - 1, 0], y - xy[i, t - 1, 1]
            if mx * mx + my * my < min_move * min_move:
                continue  # standing
            for k in range(d):
                dx, dy = boxes[k, t, 0] - x, boxes[k, t, 1] - y
                rr = r_ego + 0.5 * np.sqrt(boxes[k, t, 2] ** 2 + boxes[k, t, 3] ** 2)
                if dx * dx + dy * dy >= rr * rr:
                    continue
                if sat_boxes(x, y, length, width, heading[i, t], boxes[k, t, 0], boxes[k, t, 1],
                             boxes[k, t, 2], boxes[k, t, 3], boxes[k, t, 4], 0.0):
                    out[i] += 1
                    break
    return out


def red_line_crossings(xy: np.ndarray, heading: np.ndarray, ego_length: float, ego_pose,
                       queries, signals) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading (N, T)`` in the frame of the ego
    at ``ego_pose`` (world x, y, heading), the waypoints whose step carries the front-bumper point
    over a red stop line (``queries``: the net's :class:`MapQueries`; ``signals``: the live
    :class:`SignalLink` states)."""
    xy = np.asarray(xy, np.float64)
    n, t = xy.shape[:2]
    red = queries.red_stop_lines(signals) if signals else np.zeros(0, np.int64)
    if len(red) == 0:
        return np.zeros(n, np.int64)
    # no red stop line within the candidates' reach: nothing to cross (the common case, cheaply)
    ends = queries.vm.stop_pts[red]  # (R, 2, 2) world
    mid = ends.mean(1)
    half = 0.5 * np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
    reach = float(np.abs(xy).max()) * np.sqrt(2.0) + float(ego_length)  # an upper bound
    near = np.hypot(mid[:, 0] - ego_pose[0], mid[:, 1] - ego_pose[1]) <= reach + half
    if not near.any():
        return np.zeros(n, np.int64)
    lines = red[near]  # the red stop lines within reach (the same answer as all of them)
    return _red_kernel(np.ascontiguousarray(xy), np.ascontiguousarray(heading, np.float64),
                       0.5 * float(ego_length), float(ego_pose[0]), float(ego_pose[1]),
                       float(ego_pose[2]), np.ascontiguousarray(queries.vm.stop_pts[lines], np.float64),
                       np.ascontiguousarray(queries.stop_direction[lines], np.float64))


@njit(cache=True)
def _cross(ox, oy, ax, ay, bx, by):
    return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox)


@njit(cache=True)
def _red_kernel(xy, heading, half_length, ex, ey, eh, stops, direction):
    """:meth:`MapQueries.crosses_red_stop_line` of the front-bumper steps, summed over t, for
    the given (red) stop lines ``stops (R, 2, 2)`` (world) and their ``direction (R, 2)``."""
    n, t_n = heading.shape
    c, s = np.cos(eh), np.sin(eh)
    out = np.zeros(n, np.int64)
    for i in range(n):
        px = py = 0.0
        for t in range(t_n):
            fx = xy[i, t, 0] + half_length * np.cos(heading[i, t])
            fy = xy[i, t, 1] + half_length * np.sin(heading[i, t])
            qx, qy = c * fx - s * fy + ex, s * fx + c * fy + ey  # world, as ego_to_world
            if t > 0:
                for r in range(stops.shape[0]):
                    ax, ay, bx, by = stops[r, 0, 0], stops[r, 0, 1], stops[r, 1, 0], stops[r, 1, 1]
                    d1, d2 = _cross(ax, ay, bx, by, px, py), _cross(ax, ay, bx, by, qx, qy)
                    d3, d4 = _cross(px, py, qx, qy, ax, ay), _cross(px, py, qx, qy, bx, by)
                    if (d1 * d2 <= 0 and d3 * d4 <= 0 and not (d1 == 0 and d2 == 0 and d3 == 0 and d4 == 0)
                            and (qx - px) * direction[r, 0] + (qy - py) * direction[r, 1] > 0):
                        out[i] += 1
                        break
            px, py = qx, qy
    return out
