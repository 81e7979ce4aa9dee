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
At an unsignalised junction the count takes the yield line the same way: a candidate that carries
the front bumper over the stop line of a lane that must yield (the side road of a priority
junction) and is still slower than ``yield_exit_speed`` at the horizon's end would stop in the
junction, and counts one.  The learned cost stops the ego about a metre past SUMO's stop line;
there SUMO's drivers on the main road take it for a vehicle in the junction and stand for it,
while its cost keeps it standing for them (traced on priority_yield seed 0: a deadlock from
268 s to the limit).  A candidate that enters and keeps going, or stops before the line, is not
charged; once past the line nothing is.
The yield gap (``yield_pet`` > 0, the default) takes the closed-loop yield rule's measures to
the same entries: a candidate that carries the front bumper over such a yield line counts one
when, where its path first crosses the forecast path of a moving detection (the two at least
``yield_min_angle`` apart), the ego's front enters the conflict area first and that vehicle
then reaches it less than ``yield_pet`` after the ego's rear has left (PET) or would need to
brake harder than ``yield_drac`` to stop short of it (kinematic DRAC), both paths driven on past
the horizon at their last step's velocity for ``yield_extend`` (:func:`yield_gap_kernel`).  It
is SSAM's measures (:mod:`nmp_sumo.dataset.yield_rule`) on the NMP's own forecasts, with three
differences from the metric: any moving detection counts, not only a vehicle with priority on
a conflicting link (the guard does not know which link a detection takes); paths that only come
near each other or merge (under ``yield_min_angle``) are not seen; and the braking a vehicle
applied, which the metric reads from the log, is not known in advance.  The hit count only sees
boxes that overlap at the same waypoint, so an entry that a car reaches two seconds after the
ego, braking hard, goes uncharged by it.  It is on by default (``yield_pet`` 1.5; 0 turns it
off): it passed its calibration against the guard without it (docs/results.md).
And it takes the drivable area (``offroad_steps`` > 0, the default): a candidate that puts the
ego box's centre or a corner off the drivable channel of the model's own map raster at a waypoint
counts one, as the drivable-area compliance multiplier of PDM-Closed does.  The learned cost can
let a sample leave the road while most candidates keep to it (traced on unprotected_left seed 16:
past the junction 83 % of the candidates stay on the road and hit nothing, and the chosen one
turns off it, until the ego leaves the net).  A candidate that would otherwise collide still counts one hit
per waypoint of contact, so a swerve off the road stays cheaper than a crash; when every
candidate leaves the road, all count the same and the order is the learned cost's.  It is on by
default over the whole horizon (``offroad_steps`` 6; 0 turns it off): it passed its calibration
against the guard without it (docs/results.md, rules of the guard on calibration seeds).

A lead rule (``lead_range`` 40 m by default; 0 turns it off) keeps a safe distance to the vehicle
ahead as the LiDAR shows it, for the leaders the detector misses (traced on car_following seed 19:
a leader braking from 9.8 to 2.5 m/s 21-13 m ahead in the ego's lane had no detection for 2.2 s
while its returns were in the current sweep; the emergency brake came at 7 m, too late). The
nearest returns ahead within the ego's width (plus ``margin_lat``) and ``lead_range`` are the rear
of a leader; its speed is how far its nearest returns moved between the oldest sweep of the input
and the current one (both in the current ego frame, :mod:`nmp_sumo.sensors.lidar.sweeps`), and it
is taken to drive on at that speed. A waypoint counts when the candidate, braking at
``lead_ego_decel`` from its speed there, would stop further on than the leader braking at
``lead_decel`` from its own: RSS's safe longitudinal distance (Shalev-Shwartz et al., 2017) with no
response time, measured along the lane (+x) from the front of the ego's inflated box and only where
the ego's box overlaps the leader's lane position sideways. A candidate that leaves the lane is not
charged; nor is a waypoint at which the ego stands. It charges the count, not the emergency brake.

A merge rule (``merge_drac`` > 0; off by default) takes the other side of the follower test: a
car from behind that the ego cuts in front of is not the ego's follower until the ego is in its
lane, and by then the boxes may touch within the horizon too late to matter (traced on
priority_yield seeds 24 and 38: turning onto the major road in front of a car from behind at
15 m/s).  A candidate counts one when at a waypoint (the ego moving) its box is ahead of a moving
detection's forecast box along that vehicle's direction of motion, overlaps it sideways, the two
at most ``merge_max_angle`` apart, and the vehicle would need to brake harder than ``merge_drac``
to stay behind it (the kinematic DRAC of a rear-end conflict, SSAM's measure), or no gap is left.
A detection whose forecast path already runs through where the ego is now (the ego in its lane)
and the ego's followers are left out: being followed is not the ego's to avoid.  It did not pass
its calibration (docs/results.md: pooled DS -0.5, one bad event more; traced on priority_yield
seed 191, it stops the ego inside a junction it was turning through, where a car hits it).

A standstill escape (``escape_after`` 20 s by default; 0 turns it off) ranks the candidates once
the ego has stood for ``escape_after`` seconds in a row: fewer hits first, then a candidate that
moves at least ``escape_move`` over the horizon with its box centre on the route channel of the
model's own map input at every waypoint before one that does not, then the learned cost (without
the route, the cheapest mover was a turn onto the oncoming lane, traced on priority_yield seed
104). While it lasts (until the ego has driven ``escape_distance`` from where it began), the
current sweep's LiDAR returns count at every waypoint, not only the first ``lidar_steps``: from
a stand, anything in the path now is taken to stay there. The learned cost can hold a standing
ego at a yield line although the guard finds many candidates that go and hit nothing (traced on
priority_yield seed 36: 150 s at the line, 28 % of the candidates driving on more than 8 m
uncharged at the median plan); the escape lets such a candidate win, and leaves the ego standing
wherever every mover is charged (a car in front, a forecast priority car), or whose lane's
signal is not green (the count sees a red line only where a step crosses it, not once the bumper
is over it).

Before the count, the obstacles may be put on the lanes under them (:func:`align_to_lanes`):
the detector turns the boxes of vehicles that stand at an angle to the ego back towards 0 or 90
degrees (median heading error 9.6 / 7.3 degrees for vehicles 15-35 / 35-60 degrees off the ego's
heading, 24 / 36 before rotation augmentation; docs/results.md, detection orientation), and its
forecasts move them along that wrong heading.  A
vehicle whose centre is on a lane's centre line drives along that lane, so a detection within
``lane_offset`` of a centre line whose heading is ``lane_min_angle``-``lane_max_angle`` off the
closest-aligned such lane is turned onto it, its forecast path turned with it about the present
centre.  The map is one of the model's own inputs; no ground truth enters.  And a detection the
detector drops for a frame or two stays an obstacle for a short while (:class:`ObstacleMemory`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from numba import njit

from nmp_sumo.config import Preset
from nmp_sumo.geometry import box_corners_into, ego_to_world, pixel_to_ego, sat_corners, world_to_ego
from nmp_sumo.model.decode import DetectionConfig
from nmp_sumo.model.sampler import SamplerConfig
from nmp_sumo.sensors.hdmap.channels import DRIVABLE, ROUTE
from nmp_sumo.sensors.hdmap.polyline import point_polyline_distance
from nmp_sumo.sensors.renderer import lidar_for_preset, map_channel


@dataclass(frozen=True)
class GuardConfig:
    """Which detections are obstacles and how much room the ego keeps from them."""

    score_threshold: float = 0.3  # detections at least this probable are obstacles
    margin_lon: float = 0.5  # [m] added to the ego box's front and back
    margin_lat: float = 0.3  # [m] added to each side
    # [m] since the last waypoint: less is standing (never at fault); nuPlan's stopped speed,
    # 0.05 m/s (closedloop.metrics.STOPPED_SPEED), over the 0.5 s between waypoints: an ego that
    # creeps faster than that is moving for the at-fault rule, and so for the guard
    min_move: float = 0.025
    # align_to_lanes: a detection within lane_offset [m] of a drivable lane's centre line whose
    # heading is lane_min_angle..lane_max_angle [deg] off it takes the lane's (0: off); below
    # lane_min_angle the detector is right (median error 0.7 deg for vehicles within 5 deg of
    # the ego's heading) and a turn would only move the box by the map's own noise
    lane_offset: float = 1.0
    lane_min_angle: float = 3.0
    lane_max_angle: float = 40.0
    # ObstacleMemory: a detection the detector drops keeps being an obstacle, moved along its last
    # forecast, for coast_s [s] (0: off) unless a detection within coast_match [m] replaces it
    coast_s: float = 0.3
    coast_match: float = 2.0
    # lidar_hits: the waypoints t = 1..lidar_steps (0: off) at which the ego's inflated box may not
    # take in a return of the current LiDAR sweep from at least lidar_min_height [m] above the
    # ground (the returns stand still: 1 = the first 0.5 s, less than the gap a car ahead keeps)
    lidar_steps: int = 1
    lidar_min_height: float = 0.3
    # emergency braking: when the chosen plan still hits an obstacle (a box or a LiDAR return),
    # emergency_samples candidates braking harder than the sampler's -5 m/s^2, down to
    # emergency_decel [m/s^2] (0: off; the tracker's max_decel, TrackerConfig), are scored the
    # same way, and the best is taken if it hits fewer obstacles
    emergency_decel: float = 8.0
    emergency_samples: int = 2000
    # the yield line (module docstring): a candidate that carries the front bumper over the stop
    # line of a lane that must yield at an unsignalised junction counts one hit when its last
    # step is slower than yield_exit_speed [m/s] (0: off): it would stand in the junction
    yield_exit_speed: float = 1.0
    # the drivable area (module docstring): a candidate whose ego box (centre and four corners) is
    # off the drivable channel of the model's own map input at any waypoint t = 1..offroad_steps
    # counts one hit (0: off)
    offroad_steps: int = 6
    # the yield gap (module docstring): a candidate that carries the front bumper over the stop
    # line of a lane that must yield at an unsignalised junction counts one hit when it enters a
    # crossing detection's path first and that vehicle then arrives with a post-encroachment time
    # below yield_pet [s] (0: off) or needs a deceleration above yield_drac [m/s^2]; both paths
    # go on past the horizon at their last step's velocity for yield_extend [s]; crossing: the
    # paths meet at least yield_min_angle [deg] apart, the detection at least yield_min_speed [m/s]
    yield_pet: float = 1.5
    yield_drac: float = 3.35
    yield_extend: float = 3.0
    yield_min_angle: float = 20.0
    yield_min_speed: float = 1.0
    # the lead rule (module docstring): the nearest LiDAR returns ahead within the ego's width
    # and lead_range [m] (0: off) are a leader; a waypoint counts when braking at lead_ego_decel
    # [m/s^2] would stop the ego past where the leader stops braking at lead_decel [m/s^2]
    lead_range: float = 40.0
    lead_ego_decel: float = 4.0
    lead_decel: float = 6.0
    # the standstill escape (module docstring): after the ego has stood (slower than escape_speed
    # [m/s]) for escape_after [s] in a row (0: off), a hit-free candidate that moves at least
    # escape_move [m] over the horizon wins over a standing one, until the ego has driven
    # escape_distance [m] from where it began; meanwhile the LiDAR returns count at every waypoint
    escape_after: float = 20.0
    escape_speed: float = 0.1
    escape_move: float = 8.0
    escape_distance: float = 15.0
    # the follower test (:func:`followers`): a box behind the ego that overlaps sideways the path
    # the ego drove over its last follower_path [m] (0: the ego's present axis, straight back) is
    # its follower, which no rule charges (30 m did not pass its calibration: docs/results.md)
    follower_path: float = 0.0
    # the merge rule (:func:`merge_entries`): a candidate that moves its box into the lane of a
    # moving detection, ahead of it, counts one when that vehicle would then need to brake harder
    # than merge_drac [m/s^2] (0: off) to stay behind (or the two are not a gap apart); only
    # vehicles whose motion is at most merge_max_angle [deg] from the ego's heading: crossing
    # traffic is the yield gap's (3.35 did not pass its calibration: docs/results.md)
    merge_drac: float = 0.0
    merge_max_angle: float = 45.0

    def __post_init__(self) -> None:
        if not 0 <= self.score_threshold <= 1:
            raise ValueError(f"score_threshold: must be in [0, 1], got {self.score_threshold}")
        if not (self.margin_lon >= 0 and self.margin_lat >= 0):
            raise ValueError(f"margin_lon: the margins must be >= 0 [m], got {self.margin_lon}, "
                             f"{self.margin_lat}")
        if not self.min_move >= 0:
            raise ValueError(f"min_move: must be >= 0 [m], got {self.min_move}")
        if not self.lane_offset >= 0:
            raise ValueError(f"lane_offset: must be >= 0 [m], got {self.lane_offset}")
        if not (self.coast_s >= 0 and self.coast_match >= 0):
            raise ValueError(f"coast_s, coast_match: must be >= 0, got {self.coast_s}, {self.coast_match}")
        if not (isinstance(self.lidar_steps, int) and self.lidar_steps >= 0):
            raise ValueError(f"lidar_steps: must be an integer >= 0 (waypoints), got {self.lidar_steps!r}")
        if not self.emergency_decel >= 0:  # against the sampler: emergency_sampler()
            raise ValueError(f"emergency_decel: must be 0 (off) or > 0 [m/s^2], got {self.emergency_decel}")
        if not (isinstance(self.emergency_samples, int) and self.emergency_samples >= 1):
            raise ValueError(f"emergency_samples: must be an integer >= 1, got {self.emergency_samples!r}")
        if not self.yield_exit_speed >= 0:
            raise ValueError(f"yield_exit_speed: must be >= 0 [m/s] (0: off), got {self.yield_exit_speed}")
        if not (isinstance(self.offroad_steps, int) and self.offroad_steps >= 0):
            raise ValueError(f"offroad_steps: must be an integer >= 0 (waypoints; 0: off), got {self.offroad_steps!r}")
        for name in ("yield_pet", "yield_extend", "yield_min_speed"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"{name}: must be >= 0, got {getattr(self, name)}")
        if not self.yield_drac > 0:
            raise ValueError(f"yield_drac: must be > 0 [m/s^2], got {self.yield_drac}")
        if not 0 < self.yield_min_angle <= 90:
            raise ValueError(f"yield_min_angle: must be in (0, 90] [deg], got {self.yield_min_angle}")
        if not self.lidar_min_height >= 0:
            raise ValueError(f"lidar_min_height: must be >= 0 [m], got {self.lidar_min_height}")
        if not self.lead_range >= 0:
            raise ValueError(f"lead_range: must be >= 0 [m] (0: off), got {self.lead_range}")
        for name in ("lead_ego_decel", "lead_decel"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0 [m/s^2], got {getattr(self, name)}")
        for name in ("escape_after", "escape_speed", "escape_move", "escape_distance"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"{name}: must be >= 0, got {getattr(self, name)}")
        if not self.merge_drac >= 0:
            raise ValueError(f"merge_drac: must be >= 0 [m/s^2] (0: off), got {self.merge_drac}")
        if not 0 < self.merge_max_angle < 90:
            raise ValueError(f"merge_max_angle: must be in (0, 90) [deg], got {self.merge_max_angle}")
        if not self.follower_path >= 0:
            raise ValueError(f"follower_path: must be >= 0 [m] (0: the ego's axis), got {self.follower_path}")
        if not 0 <= self.lane_min_angle <= self.lane_max_angle <= 90:
            raise ValueError(f"lane_min_angle, lane_max_angle: need 0 <= min <= max <= 90 [deg], got "
                             f"{self.lane_min_angle}, {self.lane_max_angle}")


def _to_world(b: np.ndarray, ego_pose) -> np.ndarray:
    """Boxes ``(..., 5)`` from the frame of the ego at ``ego_pose`` to the world (headings not wrapped)."""
    w = b.copy()
    w[..., :2] = ego_to_world(b[..., :2], np.asarray(ego_pose[:2], np.float64), float(ego_pose[2]))
    w[..., 4] = b[..., 4] + float(ego_pose[2])
    return w


def _to_ego(w: np.ndarray, ego_pose) -> np.ndarray:
    """The inverse of :func:`_to_world` (:func:`~nmp_sumo.geometry.boxes_world_to_ego` for
    ``(..., 5)``, headings not wrapped)."""
    b = w.copy()
    b[..., :2] = world_to_ego(w[..., :2], np.asarray(ego_pose[:2], np.float64), float(ego_pose[2]))
    b[..., 4] = w[..., 4] - float(ego_pose[2])
    return b


def shift_forecast(w: np.ndarray, dt, plan_dt: float) -> np.ndarray:
    """Forecast boxes ``w (D, T, 5)`` (waypoints ``plan_dt`` apart from their t = 0) as seen
    ``dt >= 0`` [s] later (one for all, or ``(D,)``, one each): centres interpolated along the
    forecast, past its end extrapolated with its last step; heading, length and width those of the
    waypoint at or before each time."""
    dt = np.broadcast_to(np.asarray(dt, np.float64), (len(w),))
    if not (dt >= 0).all():
        raise ValueError(f"dt: must be >= 0 [s], got {dt.min()}")
    t_n = w.shape[1]
    u = (np.arange(t_n)[None] * plan_dt + dt[:, None]) / plan_dt  # (D, T)
    at = np.floor(u + 1e-9).astype(np.int64)  # 0.3 / 0.1 is 2.999...: that is waypoint 3
    k = np.minimum(at, t_n - 2)
    f = (u - k)[..., None]
    row = np.arange(len(w))[:, None]
    out = w[row, np.minimum(at, t_n - 1)].copy()
    out[..., :2] = w[row, k, :2] + f * (w[row, k + 1, :2] - w[row, k, :2])
    return out


class ObstacleMemory:
    """Coasting, as trackers coast a track through missed frames: the detector drops a vehicle
    for a frame or two (an askew car stopped ahead, README: closed loop), and a guard that forgets
    it plans through it.  Each plan's obstacles are kept in the world frame; at the next plan an
    obstacle no detection replaces (none with its present centre within ``coast_match`` of where
    the old forecast puts it now) stays one, moved along that forecast, until ``coast_s`` after it
    was last detected.  A second plan at the same time (age 0) coasts nothing: it sees what the
    first saw."""

    def __init__(self, cfg: GuardConfig, plan_dt: float) -> None:
        self.cfg, self.plan_dt = cfg, float(plan_dt)
        self.reset()

    def reset(self) -> None:
        self._seen = np.zeros(0)  # (M,) [s] when each remembered obstacle was detected
        self._boxes = None  # (M, T, 5) world, its forecast from then

    def update(self, now: float, ego_pose, boxes: np.ndarray) -> np.ndarray:
        """This plan's detections ``boxes (D, T, 5)`` (ego frame at ``ego_pose``), followed by the
        remembered ones still coasting, as ``(D + C, T, 5)`` in the same frame."""
        b = np.asarray(boxes, np.float64)
        if self.cfg.coast_s <= 0:
            return b
        keep = np.zeros(0, np.int64)
        if self._boxes is not None and len(self._seen):
            age = now - self._seen
            live = np.nonzero((age > 0) & (age <= self.cfg.coast_s + 1e-9))[0]
            if len(live):
                mb = _to_ego(shift_forecast(self._boxes[live], age[live], self.plan_dt), ego_pose)
                if len(b):
                    d = np.hypot(mb[:, None, 0, 0] - b[None, :, 0, 0], mb[:, None, 0, 1] - b[None, :, 0, 1])
                    unmatched = d.min(1) > self.cfg.coast_match
                    live, mb = live[unmatched], mb[unmatched]
                keep = live
        world = _to_world(b, ego_pose)
        if len(keep):
            self._boxes = np.concatenate([world, self._boxes[keep]])
            self._seen = np.concatenate([np.full(len(b), float(now)), self._seen[keep]])
            return np.concatenate([b, mb])
        self._boxes, self._seen = world, np.full(len(b), float(now))
        return b


def align_to_lanes(boxes: np.ndarray, ego_pose, queries, cfg: GuardConfig = GuardConfig()) -> np.ndarray:
    """Forecast detections ``boxes (D, T, 5)`` in the frame of the ego at ``ego_pose`` (world x,
    y, heading), each turned onto the lane under it where one fits (module docstring): among the
    drivable lanes' centre-line segments within ``cfg.lane_offset`` of its present centre, the one
    closest in direction (as an axis: the detector's heading keeps its sense); if that is
    ``lane_min_angle``-``lane_max_angle`` off, the headings at every ``t`` and the forecast
    centres (about the centre at ``t = 0``) turn by the difference.  A new array; ``boxes`` is
    not changed."""
    b = np.array(boxes, dtype=np.float64)
    if b.ndim != 3 or b.shape[-1] != 5:
        raise ValueError(f"boxes: expected (D, T, 5), got {b.shape}")
    if len(b) == 0 or cfg.lane_offset <= 0 or cfg.lane_max_angle <= 0:
        return b
    eh = float(ego_pose[2])
    qi, direction, _ = queries.lane_directions_near(_to_world(b[:, 0], ego_pose)[:, :2], cfg.lane_offset)
    if not len(qi):
        return b
    delta = (direction - (b[qi, 0, 4] + eh) + 0.5 * np.pi) % np.pi - 0.5 * np.pi  # [-pi/2, pi/2)
    best = np.full(len(b), np.inf)
    np.minimum.at(best, qi, np.abs(delta))
    turn = np.zeros(len(b))
    pick = np.abs(delta) == best[qi]
    turn[qi[pick]] = delta[pick]  # ties: equal magnitude; either sign is as close
    lo, hi = np.radians(cfg.lane_min_angle), np.radians(cfg.lane_max_angle)
    turn[(best < lo) | (best > hi)] = 0.0
    k = np.nonzero(turn)[0]
    if len(k):
        ct, st = np.cos(turn[k])[:, None], np.sin(turn[k])[:, None]
        d = b[k, :, :2] - b[k, :1, :2]
        b[k, :, 0] = b[k, :1, 0] + ct * d[..., 0] - st * d[..., 1]
        b[k, :, 1] = b[k, :1, 1] + st * d[..., 0] + ct * d[..., 1]
        b[k, :, 4] += turn[k][:, None]
    return b


def followers(boxes: np.ndarray, ego_width: float, path: np.ndarray | None = None) -> np.ndarray:
    """``(D,)`` bool: the boxes ``(D, T, 5)`` behind the ego at ``t = 0`` that follow it, which no
    rule charges: centre x < 0 (the ego at the origin heading +x) and overlapping sideways the
    path it came along.  That path is its present axis straight back, or, given ``path`` ``(P, 2)``
    (where the ego's centre has been, ego frame, oldest first, ending at it), that polyline
    extended straight back from its oldest point.  Along a straight path the two are the same;
    after a turn or a lane change a vehicle in the lane the ego has moved into is not on the
    path it came along, so it is not a follower (traced on priority_yield seed 38: a car from
    behind-right at 15 m/s, 1.8 m to the side of the ego finishing its turn onto the major road,
    taken for a follower 0.3 s before it hit the ego's side)."""
    b = np.asarray(boxes, np.float64)
    reach = 0.5 * (float(ego_width) + b[:, 0, 3])
    c = b[:, 0, :2]
    if path is None:
        return (c[:, 0] < 0) & (np.abs(c[:, 1]) < reach)
    return (c[:, 0] < 0) & (path_distance(c, path) < reach)


def moving_others(boxes: np.ndarray, ego_width: float, plan_dt: float, min_speed: float,
                  path: np.ndarray | None = None) -> np.ndarray:
    """``(D,)`` bool: the forecast ``boxes (D, T, 5)`` (``plan_dt`` apart) that move at least
    ``min_speed`` [m/s] on average over the horizon and are not the ego's followers
    (:func:`followers`, along ``path`` when given): the vehicles the yield gap and the merge
    rule take."""
    b = np.asarray(boxes, np.float64)
    span = (b.shape[1] - 1) * float(plan_dt)
    moving = np.hypot(b[:, -1, 0] - b[:, 0, 0], b[:, -1, 1] - b[:, 0, 1]) >= min_speed * span
    return moving & ~followers(b, ego_width, path)


def path_distance(points: np.ndarray, path: np.ndarray) -> np.ndarray:
    """``(D,)``: the distance of each of ``points (D, 2)`` to the polyline ``path (P, 2)`` (oldest
    first) extended from its first point straight on, away from the second; a path of one point
    (or none) is the ray from the origin along -x."""
    c = np.asarray(points, np.float64).reshape(-1, 2)
    p = np.asarray(path, np.float64).reshape(-1, 2)
    if len(p) < 2:
        p = np.array([[-1.0, 0.0], [0.0, 0.0]])
    u = p[0] - p[1]
    u = u / max(float(np.hypot(*u)), 1e-9)
    t = np.maximum(0.0, (c - p[0]) @ u)  # the ray back from the oldest point
    ray = np.hypot(*(c - (p[0] + t[:, None] * u)).T)
    return np.minimum(ray, point_polyline_distance(c, p))


class EgoTrail:
    """Where the ego's centre has been (world frame) over its last ``length`` metres of driving,
    a point every ``spacing`` metres, for the follower test (:func:`followers`)."""

    def __init__(self, length: float, spacing: float = 0.5) -> None:
        self.length, self.spacing = float(length), float(spacing)
        self.reset()

    def reset(self) -> None:
        self._xy: list[tuple[float, float]] = []

    def update(self, x: float, y: float) -> None:
        if self.length <= 0:
            return
        if self._xy and np.hypot(x - self._xy[-1][0], y - self._xy[-1][1]) < self.spacing:
            return  # nothing new: the trail was trimmed when its last point came
        self._xy.append((float(x), float(y)))
        pts = np.asarray(self._xy)  # drop what lies more than length back along the trail
        back = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts[::-1], axis=0).T))])
        keep = int(np.searchsorted(back, self.length, side="right")) + 1
        if keep < len(self._xy):
            del self._xy[:len(self._xy) - keep]

    def in_ego(self, ego_pose) -> np.ndarray | None:
        """The trail up to the ego's present centre, ``(P, 2)`` in its frame (oldest first), or
        None when it is off or the ego has not yet driven ``spacing``."""
        if self.length <= 0:
            return None
        x, y, h = ego_pose
        pts = [p for p in self._xy if np.hypot(p[0] - x, p[1] - y) >= 1e-6] + [(float(x), float(y))]
        if len(pts) < 2:
            return None
        return world_to_ego(np.asarray(pts), np.array([x, y]), h)


def hit_counts(xy: np.ndarray, heading: np.ndarray, ego_size: tuple[float, float],
               boxes: np.ndarray, cfg: GuardConfig = GuardConfig(), path: np.ndarray | None = None) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading (N, T)`` (ego frame), the number
    of waypoints ``t >= 1`` where the ego, having moved since ``t - 1``, overlaps with its
    inflated box one of ``boxes (D, T, 5)``, leaving out those straight behind it at ``t = 0``
    (:func:`followers`, along ``path`` when given)."""
    xy = np.ascontiguousarray(xy, np.float64)
    heading = np.ascontiguousarray(heading, np.float64)
    b = np.asarray(boxes, np.float64)
    if b.ndim != 3 or b.shape[1:] != (xy.shape[1], 5):
        raise ValueError(f"boxes: expected (D, T={xy.shape[1]}, 5), got {b.shape}")
    follower = followers(b, float(ego_size[1]), path)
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
    # each box's corners, axes and reach (r_ego + its bounding radius) once, not per candidate
    corners = np.empty((d, t_n, 4, 2))
    cos_b, sin_b, reach = np.empty((d, t_n)), np.empty((d, t_n)), np.empty((d, t_n))
    for k in range(d):
        for t in range(1, t_n):
            box_corners_into(boxes[k, t, 0], boxes[k, t, 1], boxes[k, t, 2], boxes[k, t, 3], boxes[k, t, 4],
                             corners[k, t])
            cos_b[k, t], sin_b[k, t] = np.cos(boxes[k, t, 4]), np.sin(boxes[k, t, 4])
            reach[k, t] = r_ego + 0.5 * np.sqrt(boxes[k, t, 2] ** 2 + boxes[k, t, 3] ** 2)
    ego = np.empty((4, 2))
    out = np.zeros(n, np.int64)
    for i in range(n):
        for t in range(1, t_n):
            x, y = xy[i, t, 0], xy[i, t, 1]
            mx, my = x - xy[i, t - 1, 0], y - xy[i, t - 1, 1]
            if mx * mx + my * my < min_move * min_move:
                continue  # standing
            ready = False  # the ego's corners at (i, t), made when a box first comes near
            for k in range(d):
                dx, dy = boxes[k, t, 0] - x, boxes[k, t, 1] - y
                if dx * dx + dy * dy >= reach[k, t] * reach[k, t]:
                    continue
                if not ready:
                    box_corners_into(x, y, length, width, heading[i, t], ego)
                    ca, sa = np.cos(heading[i, t]), np.sin(heading[i, t])
                    ready = True
                if sat_corners(ego, ca, sa, corners[k, t], cos_b[k, t], sin_b[k, t], 0.0):
                    out[i] += 1
                    break
    return out


def lidar_points(occupancy: np.ndarray, grid, mount_height: float, min_height: float) -> np.ndarray:
    """``(P, 2)`` ego-frame centres [m] of the BEV cells where the current sweep's occupancy
    ``(Z, H, W)`` (the model input's first ``Z`` channels; z in the sensor frame) has a return in a
    height bin that starts at least ``min_height`` above the ground, which is ``mount_height``
    below the sensor: the other vehicles' surfaces, not the road.  With coarse bins that can be
    little: the ``tiny`` preset's 1.8 m bins leave only returns from 1.53 m up (``cpu``: 0.33 m)."""
    occ = np.asarray(occupancy)
    if occ.shape != (grid.Z, grid.H, grid.W):
        raise ValueError(f"occupancy: expected (Z, H, W) = {(grid.Z, grid.H, grid.W)}, got {occ.shape}")
    # first bin whose bottom, z_min + k z_voxel, is at least min_height above the ground
    k0 = int(np.ceil((min_height - mount_height - grid.z_min) / grid.z_voxel - 1e-9))
    k0 = min(max(k0, 0), grid.Z)
    r, c = np.nonzero(occ[k0:].any(0))
    return pixel_to_ego(np.stack([r + 0.5, c + 0.5], axis=1), grid)  # the cells' centres


def lidar_hits(xy: np.ndarray, heading: np.ndarray, ego_size: tuple[float, float],
               points: np.ndarray, cfg: GuardConfig = GuardConfig()) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading (N, T)`` (ego frame), the number
    of waypoints ``t = 1 .. cfg.lidar_steps`` where the ego, having moved since ``t - 1``, takes
    into its inflated box one of the LiDAR returns ``points (P, 2)`` (ego frame, held still).

    A return already inside the inflated box at ``t = 0`` (a car standing beside the ego within
    the margin) counts only where the ego would touch it (its box, not inflated), so that one
    cannot hold the ego, only stop it driving into it."""
    xy = np.ascontiguousarray(xy, np.float64)
    heading = np.ascontiguousarray(heading, np.float64)
    steps = min(int(cfg.lidar_steps), xy.shape[1] - 1)
    p = np.asarray(points, np.float64).reshape(-1, 2)
    if steps <= 0 or len(p) == 0 or len(xy) == 0:
        return np.zeros(len(xy), np.int64)
    hl, hw = 0.5 * float(ego_size[0]), 0.5 * float(ego_size[1])
    ml, mw = hl + cfg.margin_lon, hw + cfg.margin_lat
    # only returns within the inflated box's circumradius of some candidate's waypoint can count
    r = np.hypot(ml, mw)
    wx, wy = xy[:, 1:steps + 1, 0], xy[:, 1:steps + 1, 1]  # (one axis at a time: 10x faster)
    p = np.ascontiguousarray(p[(p[:, 0] >= wx.min() - r) & (p[:, 0] <= wx.max() + r)
                               & (p[:, 1] >= wy.min() - r) & (p[:, 1] <= wy.max() + r)])
    if len(p) == 0:
        return np.zeros(len(xy), np.int64)
    near = (np.abs(p[:, 0]) <= ml) & (np.abs(p[:, 1]) <= mw)  # inside the inflated box now
    return _lidar_kernel(xy, heading, steps, hl, hw, ml, mw, p, near, cfg.min_move)


@njit(cache=True)
def _lidar_kernel(xy, heading, steps, hl, hw, ml, mw, p, near, min_move):
    n = xy.shape[0]
    r2 = ml * ml + mw * mw
    out = np.zeros(n, np.int64)
    for i in range(n):
        for t in range(1, steps + 1):
            x, y = xy[i, t, 0], xy[i, t, 1]
            mx, my = x - xy[i, t - 1, 0], y - xy[i, t - 1, 1]
            if mx * mx + my * my < min_move * min_move:
                continue  # standing
            c = s = 0.0
            ready = False  # the box's axes at (i, t), made when a return first comes near
            for k in range(p.shape[0]):
                dx, dy = p[k, 0] - x, p[k, 1] - y
                if dx * dx + dy * dy > r2:
                    continue
                if not ready:
                    c, s = np.cos(heading[i, t]), np.sin(heading[i, t])
                    ready = True
                lx, ly = c * dx + s * dy, -s * dx + c * dy  # in the ego's box frame at t
                if near[k]:
                    inside = abs(lx) <= hl and abs(ly) <= hw
                else:
                    inside = abs(lx) <= ml and abs(ly) <= mw
                if inside:
                    out[i] += 1
                    break
    return out


def offroad_counts(xy: np.ndarray, heading: np.ndarray, ego_size: tuple[float, float],
                   drivable: np.ndarray, grid, steps: int) -> np.ndarray:
    """``(N,)`` int, 0 or 1: the candidates ``xy (N, T, 2)``, ``heading (N, T)`` (ego frame)
    whose ego box of ``ego_size`` (length, width) has its centre or a corner on a cell of
    ``drivable`` ``(H, W)`` (the map raster's channel, rows/columns per ``grid``) that is 0, at a
    waypoint ``t = 1..steps``.  A point outside the grid is not charged."""
    steps = min(int(steps), xy.shape[1] - 1)
    if steps < 1 or len(xy) == 0:
        return np.zeros(len(xy), np.int64)
    d = np.ascontiguousarray(np.asarray(drivable) > 0)
    return _offroad_kernel(np.ascontiguousarray(xy, np.float64), np.ascontiguousarray(heading, np.float64),
                           steps, 0.5 * float(ego_size[0]), 0.5 * float(ego_size[1]), d,
                           float(grid.x_max), float(grid.y_max), float(grid.voxel))


@njit(cache=True)
def _offroad_kernel(xy, heading, steps, hl, hw, drv, x_max, y_max, voxel):
    n = xy.shape[0]
    nr, nc = drv.shape
    out = np.zeros(n, np.int64)
    for i in range(n):
        for t in range(1, steps + 1):
            x, y = xy[i, t, 0], xy[i, t, 1]
            c, s = np.cos(heading[i, t]), np.sin(heading[i, t])
            off = False
            for k in range(5):
                a = 0.0 if k == 0 else (hl if k <= 2 else -hl)
                b = 0.0 if k == 0 else (hw if k % 2 == 1 else -hw)
                px, py = x + a * c - b * s, y + a * s + b * c
                r = int(np.floor((x_max - px) / voxel))  # geometry.ego_to_pixel
                q = int(np.floor((y_max - py) / voxel))
                if 0 <= r < nr and 0 <= q < nc and not drv[r, q]:
                    off = True
                    break
            if off:
                out[i] = 1
                break
    return out


def red_line_crossings(xy: np.ndarray, heading: np.ndarray, ego_length: float, ego_pose,
                       queries, signals) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading (N, T)`` in the frame of the ego
    at ``ego_pose`` (world x, y, heading), the waypoints whose step carries the front-bumper point
    over a red stop line (``queries``: the net's :class:`MapQueries`; ``signals``: the live
    :class:`SignalLink` states)."""
    red = queries.red_stop_lines(signals) if signals else np.zeros(0, np.int64)
    return stop_line_crossings(xy, heading, ego_length, ego_pose, queries, red)


def yield_line_crossings(xy: np.ndarray, heading: np.ndarray, ego_length: float, ego_pose,
                         queries) -> np.ndarray:
    """``(N,)`` int: :func:`stop_line_crossings` of the stop lines of the lanes that must yield at
    an unsignalised junction (:meth:`MapQueries.yield_stop_lines`)."""
    return stop_line_crossings(xy, heading, ego_length, ego_pose, queries, queries.yield_stop_lines())


def yield_line_stops(xy: np.ndarray, heading: np.ndarray, ego_length: float, ego_pose, queries,
                     exit_speed: float, plan_dt: float, crossings: np.ndarray | None = None) -> np.ndarray:
    """``(N,)`` int, 0 or 1: the candidates (as :func:`red_line_crossings`) that carry the
    front-bumper point over the stop line of a lane that must yield at an unsignalised junction
    (:meth:`MapQueries.yield_stop_lines`) and are slower than ``exit_speed`` [m/s] over their last
    step, ``plan_dt`` [s]: they would stop in the junction, not cross it (module docstring).
    ``crossings``: :func:`yield_line_crossings` of the same candidates when already known."""
    xy = np.asarray(xy, np.float64)
    out = np.zeros(len(xy), np.int64)
    if exit_speed <= 0 or len(xy) == 0 or xy.shape[1] < 2:
        return out
    slow = np.nonzero(np.hypot(*(xy[:, -1] - xy[:, -2]).T) / float(plan_dt) < exit_speed)[0]
    if len(slow):  # only the slow ones can stop in the junction: count their crossings alone
        out[slow] = (np.asarray(crossings)[slow] if crossings is not None else
                     yield_line_crossings(xy[slow], np.asarray(heading)[slow], ego_length, ego_pose, queries)) > 0
    return out


def yield_gap_entries(xy: np.ndarray, heading: np.ndarray, ego_size: tuple[float, float], ego_pose,
                      queries, boxes: np.ndarray, plan_dt: float, cfg: GuardConfig,
                      crossings: np.ndarray | None = None, path: np.ndarray | None = None) -> np.ndarray:
    """``(N,)`` int, 0 or 1: the candidates (as :func:`red_line_crossings`) that carry the
    front-bumper point over the stop line of a lane that must yield at an unsignalised junction
    and fail to yield to one of the forecast ``boxes (D, T, 5)`` (ego frame) by
    :func:`yield_gap_kernel`'s rule (module docstring); all 0 when ``cfg.yield_pet`` is 0.
    ``crossings``: :func:`yield_line_crossings` of the same candidates when already known;
    ``path``: the follower test's (:func:`followers`)."""
    xy = np.asarray(xy, np.float64)
    out = np.zeros(len(xy), np.int64)
    b = np.asarray(boxes, np.float64)
    if cfg.yield_pet <= 0 or len(xy) == 0 or xy.shape[1] < 2 or len(b) == 0:
        return out
    if b.ndim != 3 or b.shape[1:] != (xy.shape[1], 5):
        raise ValueError(f"boxes: expected (D, T={xy.shape[1]}, 5), got {b.shape}")
    b = b[moving_others(b, float(ego_size[1]), plan_dt, cfg.yield_min_speed, path)]
    if len(b) == 0:
        return out
    if crossings is None:
        crossings = yield_line_crossings(xy, heading, float(ego_size[0]), ego_pose, queries)
    enter = np.nonzero(np.asarray(crossings) > 0)[0]
    if len(enter):
        out[enter] = yield_gap_kernel(np.ascontiguousarray(xy[enter]), np.ascontiguousarray(b),
                                      float(ego_size[0]), float(ego_size[1]), float(plan_dt),
                                      float(cfg.yield_extend), float(cfg.yield_pet), float(cfg.yield_drac),
                                      float(np.sin(np.radians(cfg.yield_min_angle))))
    return out


@njit(cache=True)
def _time_at(arc, tau, level):
    """The first time [s] the arclength ``arc`` (non-decreasing, at the times ``tau``) reaches
    ``level``, linear between waypoints; ``tau[0]`` when it is there already, inf if never."""
    if arc[0] >= level:
        return tau[0]
    for j in range(1, arc.shape[0]):
        if arc[j] >= level:
            return tau[j - 1] + (level - arc[j - 1]) / (arc[j] - arc[j - 1]) * (tau[j] - tau[j - 1])
    return np.inf


@njit(cache=True)
def _extended(p, t_n, f, out, arc):
    """Waypoints ``p (T, 2)`` with one more, its last step driven on ``f`` steps' worth, into
    ``out (T + 1, 2)``, and their arclengths into ``arc (T + 1,)``."""
    for t in range(t_n):
        out[t, 0], out[t, 1] = p[t, 0], p[t, 1]
    out[t_n, 0] = p[t_n - 1, 0] + f * (p[t_n - 1, 0] - p[t_n - 2, 0])
    out[t_n, 1] = p[t_n - 1, 1] + f * (p[t_n - 1, 1] - p[t_n - 2, 1])
    arc[0] = 0.0
    for t in range(1, t_n + 1):
        arc[t] = arc[t - 1] + np.sqrt((out[t, 0] - out[t - 1, 0]) ** 2 + (out[t, 1] - out[t - 1, 1]) ** 2)


@njit(cache=True)
def yield_gap_kernel(xy, boxes, ego_length, ego_width, plan_dt, extend, pet_max, drac_max, sin_min):
    """``(N,)`` 0/1 for paths ``xy (N, T, 2)`` of the ego against the forecast ``boxes (D, T, 5)``
    (the same frame and clock, ``plan_dt`` apart), each path and forecast driven on past its end
    at its last step's velocity for ``extend`` [s].  Where the ego's centre path first crosses a
    box's (the two directions there at least ``asin(sin_min)`` apart; paths that only come near
    each other, or merge, are not seen), the conflict area reaches ``half`` = the summed half
    widths over the sine of the angle either side of the crossing on each path (the closed-loop
    rule's area, where the two centre lines come within the sum of the half widths, for straight
    paths).  Along each path's own arclength and clock: the ego's front enters it at ``e_in``
    (when the centre is ``half + length / 2`` short of the crossing), its rear leaves at ``e_out``
    (as far past; never, if the path stops short of that), and the vehicle's front enters at
    ``o_in``.  A path counts when the ego enters first (``e_in <= o_in``) and then the
    post-encroachment time ``o_in - e_out`` is below ``pet_max`` or the vehicle's kinematic DRAC,
    ``v^2 / (2 d)`` with ``v`` its speed on its crossing segment and ``d = v (o_in - e_in)`` its
    distance to the area at the ego's entry, is above ``drac_max`` (:mod:`nmp_sumo.dataset.
    yield_rule`'s measures; the one that also takes the braking a vehicle applied needs its log)."""
    n, t_n = xy.shape[0], xy.shape[1]
    d = boxes.shape[0]
    m = t_n + 1  # waypoints with the extension point
    f = extend / plan_dt
    tau = np.empty(m)  # [s] the time of each waypoint
    for t in range(t_n):
        tau[t] = t * plan_dt
    tau[t_n] = (t_n - 1) * plan_dt + extend
    ob = np.empty((d, m, 2))
    oarc = np.empty((d, m))
    obox = np.empty((d, 4))  # each extended path's bounding box: no crossing outside it
    for k in range(d):
        _extended(boxes[k, :, :2], t_n, f, ob[k], oarc[k])
        obox[k, 0], obox[k, 1] = ob[k, :, 0].min(), ob[k, :, 0].max()
        obox[k, 2], obox[k, 3] = ob[k, :, 1].min(), ob[k, :, 1].max()
    ep = np.empty((m, 2))
    earc = np.empty(m)
    out = np.zeros(n, np.int64)
    for i in range(n):
        _extended(xy[i], t_n, f, ep, earc)
        x0, x1, y0, y1 = ep[:, 0].min(), ep[:, 0].max(), ep[:, 1].min(), ep[:, 1].max()
        for k in range(d):
            if x1 < obox[k, 0] or x0 > obox[k, 1] or y1 < obox[k, 2] or y0 > obox[k, 3]:
                continue
            done = False
            for j in range(m - 1):
                ux, uy = ep[j + 1, 0] - ep[j, 0], ep[j + 1, 1] - ep[j, 1]
                le = earc[j + 1] - earc[j]
                if le < 1e-6:
                    continue
                for q in range(m - 1):
                    wx, wy = ob[k, q + 1, 0] - ob[k, q, 0], ob[k, q + 1, 1] - ob[k, q, 1]
                    lo = oarc[k, q + 1] - oarc[k, q]
                    if lo < 1e-6:
                        continue
                    den = ux * wy - uy * wx
                    sin_a = abs(den) / (le * lo)
                    if sin_a < sin_min:
                        continue
                    rx, ry = ob[k, q, 0] - ep[j, 0], ob[k, q, 1] - ep[j, 1]
                    fe = (rx * wy - ry * wx) / den  # along the ego's segment
                    fo = (rx * uy - ry * ux) / den  # along the vehicle's
                    if fe < 0.0 or fe > 1.0 or fo < 0.0 or fo > 1.0:
                        continue
                    half = 0.5 * (ego_width + boxes[k, 0, 3]) / sin_a
                    se, so = earc[j] + fe * le, oarc[k, q] + fo * lo
                    e_in = _time_at(earc, tau, se - half - 0.5 * ego_length)
                    e_out = _time_at(earc, tau, se + half + 0.5 * ego_length)
                    o_in = _time_at(oarc[k], tau, so - half - 0.5 * boxes[k, 0, 2])
                    if e_in <= o_in and o_in < np.inf:
                        vo = lo / (tau[q + 1] - tau[q])
                        gap = max(o_in - e_in, 1e-6)
                        if o_in - e_out < pet_max or vo / (2.0 * gap) > drac_max:
                            out[i] = 1
                    done = True  # the first crossing of the two paths decides
                    break
                if done:
                    break
            if out[i]:
                break
    return out


def merge_entries(xy: np.ndarray, heading: np.ndarray, speed: np.ndarray, ego_size: tuple[float, float],
                  boxes: np.ndarray, plan_dt: float, cfg: GuardConfig, path: np.ndarray | None = None) -> np.ndarray:
    """``(N,)`` int, 0 or 1: the candidates ``xy (N, T, 2)``, ``heading``, ``speed (N, T)`` (ego
    frame) that merge in front of one of the forecast ``boxes (D, T, 5)`` too close for it, by
    :func:`merge_kernel`'s rule; all 0 when ``cfg.merge_drac`` is 0.  Only moving detections (at
    least ``cfg.yield_min_speed`` over the horizon) that are not the ego's followers at ``t = 0``
    (:func:`followers`, along ``path`` when given) and whose forecast path, driven on for
    ``cfg.yield_extend`` past the horizon at its last step's velocity, does not already run
    through the ego's present position (within the summed half widths, the ego's with
    ``margin_lat`` a side as in the kernel: the ego is in that vehicle's lane now, and being
    followed is not the ego's to avoid) are taken.  Where no gap is left the boxes mostly overlap
    too, so such a candidate has the hit count's charges as well as this one."""
    xy = np.ascontiguousarray(xy, np.float64)
    out = np.zeros(len(xy), np.int64)
    b = np.asarray(boxes, np.float64)
    if cfg.merge_drac <= 0 or len(xy) == 0 or xy.shape[1] < 2 or len(b) == 0:
        return out
    if b.ndim != 3 or b.shape[1:] != (xy.shape[1], 5):
        raise ValueError(f"boxes: expected (D, T={xy.shape[1]}, 5), got {b.shape}")
    if np.shape(heading) != xy.shape[:2] or np.shape(speed) != xy.shape[:2]:
        raise ValueError(f"heading, speed: expected {xy.shape[:2]} like xy, got {np.shape(heading)}, "
                         f"{np.shape(speed)}")
    length, width = float(ego_size[0]), float(ego_size[1])
    keep = moving_others(b, width, plan_dt, cfg.yield_min_speed, path)
    t_n = b.shape[1]
    line, arc = np.empty((t_n + 1, 2)), np.empty(t_n + 1)
    for k in np.nonzero(keep)[0]:  # the ego on that vehicle's path now: not a merge
        _extended(np.ascontiguousarray(b[k, :, :2]), t_n, cfg.yield_extend / float(plan_dt), line, arc)
        if point_polyline_distance(np.zeros((1, 2)), line)[0] < 0.5 * (width + 2 * cfg.margin_lat + b[k, 0, 3]):
            keep[k] = False
    b = np.ascontiguousarray(b[keep])
    if len(b) == 0:
        return out
    return merge_kernel(xy, np.ascontiguousarray(heading, np.float64), np.ascontiguousarray(speed, np.float64),
                        length + 2 * cfg.margin_lon, width + 2 * cfg.margin_lat, b, float(plan_dt),
                        float(cfg.merge_drac), float(np.cos(np.radians(cfg.merge_max_angle))), cfg.min_move)


@njit(cache=True)
def merge_kernel(xy, heading, speed, length, width, boxes, plan_dt, drac_max, cos_max, min_move):
    """``(N,)`` 0/1: a path counts when at a waypoint ``t >= 1`` at which the ego has moved at
    least ``min_move`` since ``t - 1`` its box (``length`` x ``width``, the margins included) is
    ahead of a box of ``boxes (D, T, 5)`` along that vehicle's direction of motion (its forecast
    step into ``t``; its box heading when it stands), overlaps its width sideways, the two
    headings at most ``acos(cos_max)`` apart, and the gap between the ego's box (its extent
    along that vehicle's axis) and the vehicle's front is not positive, or the vehicle, closing in at ``v_d - v_e cos(delta)``, would need to brake
    harder than ``drac_max`` to stop closing before the gap is gone: the kinematic DRAC of a
    rear-end conflict, ``(v_d - v_e cos(delta))^2 / (2 gap)`` (SSAM's measure, as the yield
    gap's)."""
    n, t_n = heading.shape
    d = boxes.shape[0]
    out = np.zeros(n, np.int64)
    cd, sd, vd = np.empty((d, t_n)), np.empty((d, t_n)), np.empty((d, t_n))
    for k in range(d):
        for t in range(1, t_n):
            ux, uy = boxes[k, t, 0] - boxes[k, t - 1, 0], boxes[k, t, 1] - boxes[k, t - 1, 1]
            step = np.sqrt(ux * ux + uy * uy)
            if step > 1e-3:
                cd[k, t], sd[k, t] = ux / step, uy / step
            else:
                cd[k, t], sd[k, t] = np.cos(boxes[k, t, 4]), np.sin(boxes[k, t, 4])
            vd[k, t] = step / plan_dt
    for i in range(n):
        for t in range(1, t_n):
            x, y = xy[i, t, 0], xy[i, t, 1]
            mx, my = x - xy[i, t - 1, 0], y - xy[i, t - 1, 1]
            if mx * mx + my * my < min_move * min_move:
                continue  # standing: never at fault
            ch, sh = np.cos(heading[i, t]), np.sin(heading[i, t])
            for k in range(d):
                cos_d = ch * cd[k, t] + sh * sd[k, t]
                if cos_d < cos_max:
                    continue  # crossing or oncoming
                sin_d = abs(sh * cd[k, t] - ch * sd[k, t])
                rx, ry = x - boxes[k, t, 0], y - boxes[k, t, 1]
                lon = rx * cd[k, t] + ry * sd[k, t]
                if lon <= 0.0:
                    continue  # the ego behind it: the vehicle is the ego's to follow
                lat = abs(-rx * sd[k, t] + ry * cd[k, t])
                if lat >= 0.5 * (length * sin_d + width * cos_d + boxes[k, t, 3]):
                    continue  # not in its lane
                gap = lon - 0.5 * (length * cos_d + width * sin_d + boxes[k, t, 2])
                close = vd[k, t] - speed[i, t] * cos_d
                if gap <= 0.0 or (close > 0.0 and close * close > 2.0 * drac_max * gap):
                    out[i] = 1
                    break
            if out[i]:
                break
    return out


def stop_line_crossings(xy: np.ndarray, heading: np.ndarray, ego_length: float, ego_pose,
                        queries, lines: np.ndarray) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading (N, T)`` in the frame of the ego
    at ``ego_pose``, the waypoints whose step carries the front-bumper point over one of the stop
    lines ``lines`` (indices into ``queries.vm.stop_lane``) in its lane's direction of travel."""
    xy = np.asarray(xy, np.float64)
    n, t = xy.shape[:2]
    lines = np.asarray(lines, np.int64)
    if len(lines) == 0 or n == 0:
        return np.zeros(n, np.int64)
    # no such stop line within the candidates' reach: nothing to cross (the common case, cheaply)
    ends = queries.vm.stop_pts[lines]  # (R, 2, 2) world
    mid = ends.mean(1)
    half = 0.5 * np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
    reach = float(np.abs(xy).max()) * np.sqrt(2.0) + float(ego_length)  # an upper bound
    near = np.hypot(mid[:, 0] - ego_pose[0], mid[:, 1] - ego_pose[1]) <= reach + half
    if not near.any():
        return np.zeros(n, np.int64)
    lines = lines[near]  # the stop lines within reach (the same answer as all of them)
    return _stop_line_kernel(np.ascontiguousarray(xy), np.ascontiguousarray(heading, np.float64),
                       0.5 * float(ego_length), float(ego_pose[0]), float(ego_pose[1]),
                       float(ego_pose[2]), np.ascontiguousarray(queries.vm.stop_pts[lines], np.float64),
                       np.ascontiguousarray(queries.stop_direction[lines], np.float64))


@njit(cache=True)
def _cross(ox, oy, ax, ay, bx, by):
    return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox)


@njit(cache=True)
def _stop_line_kernel(xy, heading, half_length, ex, ey, eh, stops, direction):
    """:meth:`MapQueries.crosses_red_stop_line` of the front-bumper steps, summed over t, for
    the given stop lines ``stops (R, 2, 2)`` (world) and their ``direction (R, 2)``."""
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


# --- the guard as a component of a sampling planner -------------------------------------------

def emergency_sampler(emergency_decel: float, sampler: SamplerConfig) -> SamplerConfig | None:
    """The sampler of the guard's emergency pass over the planner's ``sampler``: the same draws
    braking from ``sampler.min_accel`` down to ``-emergency_decel`` [m/s^2]; None when it is off
    (0).  The one check that the pass brakes harder than the planner's sampler does: a
    ValueError naming both settings otherwise."""
    if not emergency_decel:
        return None
    if not emergency_decel > -sampler.min_accel:
        raise ValueError(f"guard.emergency_decel {emergency_decel:g} m/s^2 must exceed the sampler's "
                         f"hardest braking, -sampler.min_accel = {-sampler.min_accel:g} m/s^2 "
                         f"(or be 0: off)")
    return dataclasses.replace(sampler, min_accel=-emergency_decel, max_accel=sampler.min_accel)


@dataclass(frozen=True)
class Lead:
    """The vehicle ahead as the LiDAR shows it (:func:`lidar_lead`), ego frame."""

    rear: float  # [m] x of its nearest returns
    y: float  # [m] their mean y
    speed: float  # [m/s] along +x, >= 0


LEAD_WIDTH = 1.8  # [m] the leader's width (a car)


def lidar_lead(inputs: np.ndarray, grid, num_sweeps: int, sweep_dt: float, mount_height: float,
               cfg: GuardConfig, ego_size: tuple[float, float], current: np.ndarray | None = None) -> Lead | None:
    """The leader of the lead rule (module docstring) from a model input ``(Z*T' + M, H, W)``
    (sweep 0 the current one, T' = ``num_sweeps`` every ``sweep_dt`` [s]), None when no return
    is ahead within the ego's width and ``cfg.lead_range``; ``current``: the current sweep's
    :func:`lidar_points`, when the caller has them already."""
    a = np.asarray(inputs)
    z = grid.Z
    hl, half = 0.5 * float(ego_size[0]), 0.5 * float(ego_size[1]) + cfg.margin_lat
    cur = lidar_points(a[:z], grid, mount_height, cfg.lidar_min_height) if current is None else current
    ahead = (cur[:, 0] > hl) & (cur[:, 0] <= cfg.lead_range) & (np.abs(cur[:, 1]) <= half)
    if not ahead.any():
        return None
    rear = float(cur[ahead, 0].min())
    y = float(cur[ahead & (cur[:, 0] <= rear + 1.0), 1].mean())
    speed = 0.0
    if num_sweeps >= 2:
        k = num_sweeps - 1  # the oldest sweep, k * sweep_dt ago
        old = lidar_points(a[k * z:(k + 1) * z], grid, mount_height, cfg.lidar_min_height)
        # where the same rear was then: behind it by what a leader up to 40 m/s drives, not ahead
        was = (np.abs(old[:, 1] - y) <= half) & (old[:, 0] >= rear - 40.0 * k * sweep_dt) \
            & (old[:, 0] <= rear + grid.voxel) & (old[:, 0] > -hl)
        if was.any():
            speed = max(0.0, (rear - float(old[was, 0].min())) / (k * sweep_dt))
    return Lead(rear, y, speed)


def lead_hits(xy: np.ndarray, heading: np.ndarray, speed: np.ndarray, ego_size: tuple[float, float],
              lead: Lead, plan_dt: float, cfg: GuardConfig = GuardConfig()) -> np.ndarray:
    """``(N,)`` int: for candidates ``xy (N, T, 2)``, ``heading``, ``speed (N, T)`` (ego frame),
    the waypoints ``t >= 1`` at which the ego has moved since ``t - 1`` and, overlapping the
    leader ``lead`` sideways, would stop braking at ``cfg.lead_ego_decel`` past where the leader,
    driven on at its speed to ``t``, stops braking at ``cfg.lead_decel`` (module docstring)."""
    xy = np.asarray(xy, np.float64)
    n, t_n = xy.shape[:2]
    if n == 0 or t_n < 2:
        return np.zeros(n, np.int64)
    h, v = np.asarray(heading, np.float64)[:, 1:], np.asarray(speed, np.float64)[:, 1:]
    t = np.arange(1, t_n) * float(plan_dt)
    rear = lead.rear + lead.speed * t  # (T-1,) where the leader's rear is at each waypoint
    reach = np.maximum(0.0, v * v / (2.0 * cfg.lead_ego_decel) - lead.speed ** 2 / (2.0 * cfg.lead_decel))
    # along the lane (+x), from the front of the inflated box: a braking ego follows its lane, so
    # the reach is not swung out along the heading of the moment
    px = xy[:, 1:, 0] + 0.5 * float(ego_size[0]) * np.cos(h) + cfg.margin_lon + reach
    side = np.abs(xy[:, 1:, 1] - lead.y) <= 0.5 * (float(ego_size[1]) + LEAD_WIDTH) + cfg.margin_lat
    moved = np.hypot(*(xy[:, 1:] - xy[:, :-1]).transpose(2, 0, 1)) >= cfg.min_move
    return ((px >= rear) & side & moved).sum(1).astype(np.int64)


def signal_holds(inp) -> bool:
    """The ego's lane has a signalled link that is not green (red, yellow, off-blinking): a
    stand there is the light's, so the standstill escape waits (``inp.world.signals``, the live
    state the map raster draws; False without them)."""
    world = getattr(inp, "world", None)
    lane = getattr(inp.ego, "lane", "")
    if world is None or not lane:
        return False
    return any(s.in_lane == lane and s.state not in "Gg" for s in getattr(world, "signals", ()))


class StandstillEscape:
    """When the standstill escape is on (module docstring): :meth:`update` at each plan says
    whether the ego has stood long enough, and stays so until it has driven
    ``escape_distance`` from where the escape began."""

    def __init__(self, cfg: GuardConfig) -> None:
        self.cfg = cfg
        self.reset()

    def reset(self) -> None:
        self.since: float | None = None  # [s] when the ego began to stand
        self.origin: tuple[float, float] | None = None  # where the escape began (None: not escaping)

    def update(self, now: float, ego, hold: bool = False) -> bool:
        """Whether the escape ranks this plan; ``hold``: the ego has a reason to stand that no
        candidate's count sees (its lane's signal is not green), which ends an escape and
        restarts the count."""
        cfg = self.cfg
        if cfg.escape_after <= 0:
            return False
        if hold:
            self.since = self.origin = None
            return False
        if self.origin is not None:
            if np.hypot(ego.x - self.origin[0], ego.y - self.origin[1]) < cfg.escape_distance:
                return True
            self.origin = self.since = None
        if ego.speed >= cfg.escape_speed:
            self.since = None
            return False
        if self.since is None:
            self.since = float(now)
        if now - self.since + 1e-9 >= cfg.escape_after:
            self.origin = (float(ego.x), float(ego.y))
            return True
        return False


class CollisionGuard:
    """The guard as a component that a sampling planner is composed with (:class:`NMPPlanner`
    takes one; any planner that scores sampled candidates can): per plan, :meth:`step` takes the
    planner's input and its decoded detections and returns a :class:`GuardStep`, whose
    :meth:`GuardStep.penalty` is the ``K * n_hit`` term of the argmin (the sampler's
    ``extra_cost``) and whose :meth:`GuardStep.emergency` is the emergency brake.

    ``cost_clip`` bounds the planner's per-step cost, so ``K`` (:attr:`hit_cost`) is larger than
    any difference of two cost sums; ``queries`` (the net's MapQueries) turns on the red stop
    line rule and the lane alignment (None: off)."""

    def __init__(self, cfg: GuardConfig, preset: Preset, cost_clip: float, queries=None,
                 sampler: SamplerConfig = SamplerConfig()) -> None:
        self.cfg, self.preset, self.queries = cfg, preset, queries
        # as the Manual-cost planner: only detections the guard keeps enter NMS
        self.detection = DetectionConfig(score_threshold=min(max(DetectionConfig.score_threshold,
                                                                 cfg.score_threshold), 0.999))
        # larger than any difference of two learned cost sums (each within +-clip per step)
        self.hit_cost = 2.0 * preset.time.num_plan_steps * float(cost_clip) + 1.0
        self.memory = ObstacleMemory(cfg, preset.time.plan_dt)
        self.mount_height = lidar_for_preset(preset).mount_height  # the inputs' sensor
        self.emergency_sampler = emergency_sampler(cfg.emergency_decel, sampler)
        self.escape = StandstillEscape(cfg)
        self.trail = EgoTrail(cfg.follower_path)

    def reset(self) -> None:
        self.memory.reset()
        self.escape.reset()
        self.trail.reset()

    def step(self, inp, boxes: np.ndarray) -> "GuardStep":
        """The obstacles of this plan: the detections ``boxes`` ``(D, T, 5)`` (ego frame, with
        forecasts) put on their lanes, remembered ones coasted in, and the current sweep's
        above-ground LiDAR returns."""
        pose = (inp.ego.x, inp.ego.y, inp.ego.heading)
        if self.queries is not None:
            boxes = align_to_lanes(boxes, pose, self.queries, self.cfg)
        boxes = self.memory.update(inp.time, pose, boxes)
        self.trail.update(inp.ego.x, inp.ego.y)
        escaping = self.escape.update(inp.time, inp.ego, signal_holds(inp))
        lidar_rule = self.cfg.lidar_steps > 0 or escaping
        leading = self.cfg.lead_range > 0 and getattr(inp, "inputs", None) is not None
        points = lead = None
        if lidar_rule or leading:
            g = self.preset.grid  # the current sweep: the input's first Z channels
            points = lidar_points(np.asarray(inp.inputs)[:g.Z], g, self.mount_height,
                                  self.cfg.lidar_min_height)
        if leading:
            t = self.preset.time
            lead = lidar_lead(inp.inputs, self.preset.grid, t.num_sweeps, t.sweep_dt, self.mount_height,
                              self.cfg, (inp.ego.length, inp.ego.width), current=points)
        # with the LiDAR rule off the returns served the lead rule only
        return GuardStep(self, inp, pose, boxes, points if lidar_rule else None, escaping, lead,
                         self.trail.in_ego(pose))


@dataclass
class GuardStep:
    """The guard at one plan (:meth:`CollisionGuard.step`)."""

    guard: CollisionGuard
    inp: object  # the PlannerInput
    pose: tuple[float, float, float]  # the ego's world pose [m, m, rad]
    boxes: np.ndarray  # (D, T, 5) obstacles, ego frame
    points: np.ndarray | None  # (P, 2) LiDAR obstacle points, ego frame (None: rule off)
    escaping: bool = False  # the standstill escape ranks this plan's candidates
    lead: Lead | None = None  # the lead rule's leader (None: none, or the rule is off)
    path: np.ndarray | None = None  # (P, 2) the ego's driven path, ego frame (None: its axis)
    obstacle_hits: np.ndarray | None = None  # (N,) of the candidates scored last (boxes + LiDAR)

    def penalty(self, cands) -> np.ndarray | None:
        """``K * n_hit`` per candidate ``(N,)`` float32, None when no candidate hits anything;
        keeps the obstacle share of the count in :attr:`obstacle_hits` (the emergency brake is
        for obstacles, not for red lines)."""
        cfg, ego = self.guard.cfg, self.inp.ego
        hits = np.zeros(len(cands), np.int64)
        if len(self.boxes):
            hits += hit_counts(cands.xy, cands.heading, (ego.length, ego.width), self.boxes, cfg, self.path)
        if self.points is not None and len(self.points):
            lcfg = dataclasses.replace(cfg, lidar_steps=cands.xy.shape[1] - 1) if self.escaping else cfg
            hits += lidar_hits(cands.xy, cands.heading, (ego.length, ego.width), self.points, lcfg)
        self.obstacle_hits = hits.copy()
        if self.lead is not None:  # a distance rule: it charges the count, not the emergency brake
            hits += lead_hits(cands.xy, cands.heading, cands.speed, (ego.length, ego.width), self.lead,
                              self.guard.preset.time.plan_dt, cfg)
        if cfg.merge_drac > 0 and len(self.boxes):  # a distance rule too
            hits += merge_entries(cands.xy, cands.heading, cands.speed, (ego.length, ego.width), self.boxes,
                                  self.guard.preset.time.plan_dt, cfg, self.path)
        world = getattr(self.inp, "world", None)
        if self.guard.queries is not None and world is not None:
            hits += red_line_crossings(cands.xy, cands.heading, ego.length, self.pose, self.guard.queries,
                                       world.signals)
        crossings = None  # the yield lines' crossings, counted once for both yield rules
        if self.guard.queries is not None and cfg.yield_pet > 0 and len(self.boxes):
            crossings = yield_line_crossings(cands.xy, cands.heading, ego.length, self.pose, self.guard.queries)
        if self.guard.queries is not None and cfg.yield_exit_speed > 0:
            hits += yield_line_stops(cands.xy, cands.heading, ego.length, self.pose, self.guard.queries,
                                     cfg.yield_exit_speed, self.guard.preset.time.plan_dt, crossings)
        if self.guard.queries is not None and cfg.yield_pet > 0:
            hits += yield_gap_entries(cands.xy, cands.heading, (ego.length, ego.width), self.pose,
                                      self.guard.queries, self.boxes, self.guard.preset.time.plan_dt, cfg,
                                      crossings, self.path)
        inputs = getattr(self.inp, "inputs", None)  # the model's input (None: a stand-in without it)
        if cfg.offroad_steps > 0 and inputs is not None:
            hits += offroad_counts(cands.xy, cands.heading, (ego.length, ego.width),
                                   map_channel(inputs, DRIVABLE), self.guard.preset.grid,
                                   cfg.offroad_steps)
        if self.escaping:  # fewer hits, then moving on along the route, then the learned cost
            disp = np.hypot(cands.xy[:, -1, 0] - cands.xy[:, 0, 0], cands.xy[:, -1, 1] - cands.xy[:, 0, 1])
            moves = disp >= cfg.escape_move
            if inputs is not None:  # the box centre on the route channel at every waypoint
                moves &= offroad_counts(cands.xy, cands.heading, (0.0, 0.0), map_channel(inputs, ROUTE),
                                        self.guard.preset.grid, cands.xy.shape[1] - 1) == 0
            return (self.guard.hit_cost * (2 * hits + ~moves)).astype(np.float32)
        if not hits.any():
            return None
        return (self.guard.hit_cost * hits).astype(np.float32)

    def emergency(self, chosen, replan):
        """``(plan, emergency)``: when the ``chosen`` plan (scored through :meth:`penalty`) still
        hits an obstacle, ``replan(num_samples, sampler_cfg)`` draws candidates braking harder
        than the sampler does (down to ``emergency_decel``), and its plan is taken if it hits
        fewer obstacles (a red line that only a harder stop would keep is crossed: no emergency
        brake for a light)."""
        g = self.guard
        if g.emergency_sampler is None or self.obstacle_hits is None or self.obstacle_hits[chosen.index] == 0:
            return chosen, False
        first = int(self.obstacle_hits[chosen.index])
        hard = replan(g.cfg.emergency_samples, g.emergency_sampler)
        if int(self.obstacle_hits[hard.index]) < first:
            return hard, True
        return chosen, False
