"""ACC: follow the route's lane centre line, keep a safe gap, stop at red lights.

The speed along the :class:`~nmp_sumo.planning.route.RoutePath` comes from the Intelligent
Driver Model (Treiber, Hennecke & Helbing 2000) integrated over the horizon at the run's sim step
(``TimeConfig.sim_dt``, the planner's ``rollout_dt``)::

    a = a_max [1 - (v / v0)^delta - (s* / gap)^2],   s* = s0 + v T + v (v - v_lead) / (2 sqrt(a_max b))

with ``v0`` the route's advisory speed at the ego's position (the speed limit, lowered ahead of
curves), and the obstacles along the path:

- every other vehicle whose box centre is within the ego's corridor (``|lateral| <= (w_ego +
  w_other) / 2 + corridor_margin``) ahead of the ego, moving at its speed projected on the path
  (constant velocity; a crossing vehicle counts as standing);
- the stop line of every traffic-light link of the route that shows red (``r``, ``u``), or amber
  (``y``) when the ego can still stop before it at ``amber_decel`` — a stationary obstacle.

The lateral offset of the ego from the centre line decays linearly over ``blend_distance``
(at least ``blend_time`` times the speed), so the plan starts at the ego and joins the line.
The obstacle search and the IDM roll-out are shared with the PDM planner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nmp_sumo.config import DEFAULT_PRESET, get_preset
from nmp_sumo.sensors.hdmap.vector import VectorMap
from nmp_sumo.planning.base import Planner, PlannedTrajectory, PlannerInput
from nmp_sumo.planning.route import RouteFollower, RoutePath
from nmp_sumo.sim.state import WorldState

STOP_STATES = frozenset("rRu")
AMBER_STATES = frozenset("yY")
DEFAULT_ROLLOUT_DT = get_preset(DEFAULT_PRESET).time.sim_dt  # [s] the default preset's sim step (TimeConfig.sim_dt)


@dataclass(frozen=True)
class IDMConfig:
    """Intelligent Driver Model parameters."""

    max_accel: float = 1.5  # [m/s^2] a_max
    comfort_decel: float = 2.0  # [m/s^2] b
    headway: float = 1.5  # [s] T
    min_gap: float = 2.0  # [m] s0 (bumper to bumper, also in front of a stop line)
    delta: float = 4.0  # acceleration exponent
    max_decel: float = 7.0  # [m/s^2] the planned deceleration never exceeds this
    amber_decel: float = 3.0  # [m/s^2] stop for amber only when this suffices
    corridor_margin: float = 0.4  # [m] added to the half widths of the lateral corridor test
    lookahead: float = 100.0  # [m] obstacles searched this far along the path
    blend_distance: float = 12.0  # [m] lateral offset decays to 0 over this (at least)
    blend_time: float = 1.5  # [s] ... or over this times the speed

    def __post_init__(self) -> None:
        for name in ("max_accel", "comfort_decel", "headway", "delta", "max_decel", "amber_decel",
                     "lookahead", "blend_distance", "blend_time"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0, got {getattr(self, name)}")
        if self.min_gap < 0:
            raise ValueError(f"min_gap: must be >= 0 [m], got {self.min_gap}")


@dataclass(frozen=True)
class Obstacles:
    """What the ego must not run into along its path, ``M`` obstacles.

    ``s`` is the arc length of the obstacle's rear (the near side as seen from the ego) at t=0,
    ``v`` its speed along the path (0 for stop lines), ``kind`` 0 = vehicle, 1 = stop line.
    """

    s: np.ndarray  # (M,) [m]
    v: np.ndarray  # (M,) [m/s]
    kind: np.ndarray  # (M,) int8
    ids: tuple[str, ...]  # vehicle id, or 'stop:<tls>:<index>'


def signal_states(world: WorldState) -> dict[tuple[str, int], str]:
    """{(tls id, link index): state char} of this step."""
    return {(s.tls_id, s.link_index): s.state for s in world.signals}


def find_obstacles(path: RoutePath, s_ego: float, ego_length: float, ego_width: float, ego_speed: float,
                   world: WorldState, ego_index: int, cfg: IDMConfig) -> Obstacles:
    """The vehicles in the ego's corridor ahead and the stop lines it must stop at (see module doc)."""
    a = world.actors
    front = s_ego + 0.5 * ego_length
    s_list, v_list, k_list, ids = [], [], [], []
    n = len(a)
    if n > 1:
        others = np.array([i for i in range(n) if i != ego_index], dtype=np.int64)
        ex, ey = (float(a.x[ego_index]), float(a.y[ego_index])) if ego_index >= 0 else path.interp(s_ego)[0]
        d = np.hypot(a.x[others] - ex, a.y[others] - ey)
        others = others[d < cfg.lookahead + 10.0]
        if len(others):
            pts = np.stack([a.x[others], a.y[others]], axis=1)
            s, lat = path.project(pts, s_hint=s_ego + 0.5 * cfg.lookahead, window=0.5 * cfg.lookahead + 10.0)
            _, h_path = path.interp(s)
            rel = a.heading[others] - h_path
            half_along = 0.5 * (np.abs(a.length[others] * np.cos(rel)) + np.abs(a.width[others] * np.sin(rel)))
            half_across = 0.5 * (np.abs(a.length[others] * np.sin(rel)) + np.abs(a.width[others] * np.cos(rel)))
            inside = np.abs(lat) <= 0.5 * ego_width + half_across + cfg.corridor_margin - 0.5 * 0.0
            rear = s - half_along
            ahead = (s > s_ego) & (rear < s_ego + cfg.lookahead) & (s < path.length - 0.5)
            keep = inside & ahead
            for j, r, vv in zip(others[keep], rear[keep], (a.speed[others] * np.cos(rel))[keep]):
                s_list.append(float(r))
                v_list.append(max(0.0, float(vv)))
                k_list.append(0)
                ids.append(str(a.ids[j]))
    states = signal_states(world)
    for c in path.controls:
        if not c.tls_id or c.s < front - 0.5 or c.s > s_ego + cfg.lookahead:
            continue
        st = states.get((c.tls_id, c.tls_index), "")
        stop = st in STOP_STATES
        if st in AMBER_STATES:
            gap = max(c.s - front, 0.01)
            stop = ego_speed ** 2 / (2.0 * gap) <= cfg.amber_decel
        if stop:
            s_list.append(float(c.s))
            v_list.append(0.0)
            k_list.append(1)
            ids.append(f"stop:{c.tls_id}:{c.tls_index}")
    return Obstacles(np.array(s_list, dtype=np.float64), np.array(v_list, dtype=np.float64),
                     np.array(k_list, dtype=np.int8), tuple(ids))


def idm_rollout(path: RoutePath, s0: float, v0: float, ego_length: float, obstacles: Obstacles,
                horizon: float, cfg: IDMConfig, dt: float, speed_scale: np.ndarray | float = 1.0
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Integrate IDM along ``path`` from (``s0`` [m], ``v0`` [m/s]) for ``horizon`` [s] in steps
    of ``dt`` [s] (the run's sim step).

    ``speed_scale`` ``(P,)`` gives ``P`` profiles at once, each with desired speed
    ``speed_scale * advisory(s)``.  Returns times ``(K,)`` [s] and arc lengths / speeds
    ``(P, K)`` (``K = horizon / dt + 1``, t = 0 first)."""
    scale = np.atleast_1d(np.asarray(speed_scale, dtype=np.float64))
    p = len(scale)
    k = int(round(horizon / dt))
    t = np.arange(k + 1) * dt
    s = np.empty((p, k + 1))
    v = np.empty((p, k + 1))
    s[:, 0], v[:, 0] = s0, max(v0, 0.0)
    ab = 2.0 * np.sqrt(cfg.max_accel * cfg.comfort_decel)
    half = 0.5 * ego_length
    for i in range(k):
        si, vi = s[:, i], v[:, i]
        vdes = np.maximum(scale * path.advisory_at(si), 0.1)
        acc = cfg.max_accel * (1.0 - (vi / vdes) ** cfg.delta)
        if len(obstacles.s):
            pos = obstacles.s[None, :] + obstacles.v[None, :] * t[i]  # (1, M)
            gap = np.maximum(pos - (si[:, None] + half), 0.05)  # (P, M)
            dv = vi[:, None] - obstacles.v[None, :]
            sstar = cfg.min_gap + np.maximum(0.0, vi[:, None] * cfg.headway + vi[:, None] * dv / ab)
            inter = -cfg.max_accel * (sstar / gap) ** 2  # (P, M)
            acc = acc + inter.min(axis=1)
        acc = np.clip(acc, -cfg.max_decel, cfg.max_accel)
        vn = np.maximum(vi + acc * dt, 0.0)
        s[:, i + 1] = si + 0.5 * (vi + vn) * dt
        v[:, i + 1] = vn
    return t, s, v


def path_to_xy(path: RoutePath, s0: float, lat0: float, s: np.ndarray, speed: float,
               cfg: IDMConfig, offset: float = 0.0) -> np.ndarray:
    """World positions ``(..., 2)`` at arc lengths ``s``: the centre line shifted left by
    ``offset`` [m], starting ``lat0`` [m] off it and joining it over the blend distance."""
    xy, h = path.interp(s)
    blend = max(cfg.blend_distance, cfg.blend_time * speed)
    w = np.clip(1.0 - (np.asarray(s) - s0) / blend, 0.0, 1.0)
    lat = offset + (lat0 - offset) * w
    normal = np.stack([-np.sin(h), np.cos(h)], axis=-1)
    return xy + lat[..., None] * normal


class ACCPlanner(Planner):
    """Lane-following adaptive cruise control with red-light stops (see the module doc)."""

    name = "acc"

    def __init__(self, vm: VectorMap, cfg: IDMConfig = IDMConfig(),
                 rollout_dt: float = DEFAULT_ROLLOUT_DT) -> None:
        self.vm = vm
        self.cfg = cfg
        self.rollout_dt = rollout_dt  # [s] the IDM roll-out's step: the run's TimeConfig.sim_dt
        self.follower = RouteFollower(vm)

    def reset(self) -> None:
        self.follower.reset()

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        ego, cfg = inp.ego, self.cfg
        path, s0, lat0 = self.follower.locate(ego.x, ego.y, ego.lane, inp.route_edges, ego.route_index)
        obs = find_obstacles(path, s0, ego.length, ego.width, ego.speed, inp.world, inp.world.ego_index, cfg)
        t, s, v = idm_rollout(path, s0, ego.speed, ego.length, obs, inp.horizon, cfg, self.rollout_dt)
        n_out = int(round(inp.horizon / inp.dt)) + 1
        t_out = np.arange(n_out) * inp.dt
        s_out = np.interp(t_out, t, s[0])
        return PlannedTrajectory(t_out, path_to_xy(path, s0, lat0, s_out, ego.speed, cfg))
