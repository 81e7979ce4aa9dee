"""PDM-Closed-style planner (Dauner et al., CoRL 2023, "Parting with Misconceptions about
Learning-based Vehicle Motion Planning"), on the SUMO world state.

Proposals: the route's centre line shifted by each of ``offsets`` (default -1, 0, +1 m), each
with an IDM speed profile (:func:`nmp_sumo.planning.acc.idm_rollout`, lead vehicles and red
stop lines as in ACC) towards each fraction of the advisory speed in ``speed_fractions``
(default 0.2 ... 1.0) — 15 proposals.  Each is simulated against constant-velocity forecasts of
the other vehicles over the horizon (every ``score_dt``) and scored with PDM's metrics::

    score = NC * DAC * DDC * RL * (5 EP + 5 TTC + 2 C) / 12

- ``NC`` no at-fault collision: 0 when the ego box overlaps a forecast box while the ego moves
  and the other is not behind the ego (rear-end by a follower is not the ego's fault);
- ``DAC`` drivable area: 0 when an ego box leaves the drivable area;
- ``DDC`` driving direction: 0.5 when an ego box touches a solid-yellow line;
- ``RL`` red light: 0 when the ego's path crosses a red stop line;
- ``EP`` ego progress: the proposal's progress / the best proposal's (1 when all are < 0.5 m);
- ``TTC``: 0 when the ego box stretched forward by ``speed * ttc_threshold`` overlaps a forecast
  box (not behind the ego) at some step;
- ``C`` comfort: 0 when the planned longitudinal acceleration leaves nuPlan's bounds.

The best proposal is returned (the first, centre line at full speed, on ties); when every score is
0 the proposal that brakes most (least progress, centre line) is returned.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nmp_sumo.geometry import boxes_overlap, world_to_ego
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.vector import VectorMap
from nmp_sumo.planning.acc import (DEFAULT_ROLLOUT_DT, IDMConfig, find_obstacles, idm_rollout,
                                  path_to_xy)
from nmp_sumo.planning.base import Planner, PlannedTrajectory, PlannerInput
from nmp_sumo.planning.route import RouteFollower


@dataclass(frozen=True)
class PDMConfig:
    """Proposals and scoring of the PDM-Closed-style planner."""

    offsets: tuple[float, ...] = (0.0, -1.0, 1.0)  # [m] lateral shifts of the centre line (+ left)
    speed_fractions: tuple[float, ...] = (1.0, 0.8, 0.6, 0.4, 0.2)  # of the advisory speed
    score_dt: float = 0.25  # [s] forecast / scoring step
    forecast_radius: float = 60.0  # [m] vehicles closer than this are forecast
    ttc_threshold: float = 0.95  # [s] nuPlan's time-to-collision bound
    min_lon_accel: float = -4.05  # [m/s^2] nuPlan comfort bounds
    max_lon_accel: float = 2.40  # [m/s^2]
    weight_progress: float = 5.0
    weight_ttc: float = 5.0
    weight_comfort: float = 2.0

    def __post_init__(self) -> None:
        if not self.offsets:
            raise ValueError("offsets: need at least one [m]")
        if not self.speed_fractions or min(self.speed_fractions) <= 0:
            raise ValueError(f"speed_fractions: need values > 0, got {self.speed_fractions}")
        if not self.score_dt > 0:
            raise ValueError(f"score_dt: must be > 0 [s], got {self.score_dt}")


class PDMPlanner(Planner):
    """PDM-Closed-style: IDM proposals along centre-line offsets, scored against forecasts."""

    name = "pdm"

    def __init__(self, vm: VectorMap, cfg: PDMConfig = PDMConfig(), idm: IDMConfig = IDMConfig(),
                 queries: MapQueries | None = None, rollout_dt: float = DEFAULT_ROLLOUT_DT) -> None:
        self.vm = vm
        self.cfg = cfg
        self.idm = idm
        self.rollout_dt = rollout_dt  # [s] the IDM roll-out's step: the run's TimeConfig.sim_dt
        self.queries = queries or MapQueries(vm)
        self.follower = RouteFollower(vm)
        self.last_scores: np.ndarray | None = None

    def reset(self) -> None:
        self.follower.reset()

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        ego, cfg, idm = inp.ego, self.cfg, self.idm
        world = inp.world
        path, s0, lat0 = self.follower.locate(ego.x, ego.y, ego.lane, inp.route_edges, ego.route_index)
        obs = find_obstacles(path, s0, ego.length, ego.width, ego.speed, world, world.ego_index, idm)
        fr = np.array(cfg.speed_fractions, dtype=np.float64)
        t, s, v = idm_rollout(path, s0, ego.speed, ego.length, obs, inp.horizon, idm, self.rollout_dt, fr)
        offs = np.array(cfg.offsets, dtype=np.float64)
        n_o, n_f = len(offs), len(fr)
        # proposals in order: offset-major, so index 0 = first offset at the first fraction
        t_sc = np.arange(0.0, inp.horizon + 1e-9, cfg.score_dt)
        s_sc = np.stack([np.interp(t_sc, t, s[i]) for i in range(n_f)])  # (F, K)
        v_sc = np.stack([np.interp(t_sc, t, v[i]) for i in range(n_f)])
        xy = np.stack([path_to_xy(path, s0, lat0, s_sc, ego.speed, idm, o) for o in offs])  # (O, F, K, 2)
        _, h = path.interp(s_sc)
        P, K = n_o * n_f, len(t_sc)
        xy = xy.reshape(P, K, 2)
        head = np.broadcast_to(h[None], (n_o, n_f, K)).reshape(P, K)
        spd = np.broadcast_to(v_sc[None], (n_o, n_f, K)).reshape(P, K)
        prog = np.broadcast_to((s_sc[:, -1] - s0)[None], (n_o, n_f)).reshape(P)
        boxes = np.concatenate([xy, np.full((P, K, 1), ego.length), np.full((P, K, 1), ego.width),
                                head[..., None]], axis=-1)
        scores = self._score(boxes, spd, prog, t_sc, inp)
        self.last_scores = scores
        if scores.max() <= 0.0:
            centre = int(np.argmin(np.abs(offs)))
            best = centre * n_f + int(np.argmin(s_sc[:, -1]))
        else:
            best = int(np.argmax(scores))
        o_i, f_i = divmod(best, n_f)
        n_out = int(round(inp.horizon / inp.dt)) + 1
        t_out = np.arange(n_out) * inp.dt
        s_out = np.interp(t_out, t, s[f_i])
        return PlannedTrajectory(t_out, path_to_xy(path, s0, lat0, s_out, ego.speed, idm, float(offs[o_i])))

    def _forecast(self, inp: PlannerInput, t_sc: np.ndarray) -> np.ndarray:
        """Constant-velocity boxes ``(M, K, 5)`` of the vehicles near the ego, not behind it."""
        a, e = inp.world.actors, inp.ego
        i = inp.world.ego_index
        d = np.hypot(a.x - e.x, a.y - e.y)
        idx = np.flatnonzero((d < self.cfg.forecast_radius) & (np.arange(len(a)) != i))
        if len(idx):
            rel = world_to_ego(np.stack([a.x[idx], a.y[idx]], axis=1), np.array([e.x, e.y]), e.heading)
            idx = idx[rel[:, 0] > -0.5 * e.length - 0.5 * a.length[idx]]
        if len(idx) == 0:
            return np.zeros((0, len(t_sc), 5))
        c, s = np.cos(a.heading[idx]), np.sin(a.heading[idx])
        x = a.x[idx, None] + (c * a.speed[idx])[:, None] * t_sc[None]
        y = a.y[idx, None] + (s * a.speed[idx])[:, None] * t_sc[None]
        k = len(t_sc)
        return np.stack([x, y, np.repeat(a.length[idx, None], k, 1), np.repeat(a.width[idx, None], k, 1),
                         np.repeat(a.heading[idx, None], k, 1)], axis=-1)

    def _score(self, boxes: np.ndarray, spd: np.ndarray, prog: np.ndarray, t_sc: np.ndarray,
               inp: PlannerInput) -> np.ndarray:
        cfg, q = self.cfg, self.queries
        P, K = boxes.shape[:2]
        others = self._forecast(inp, t_sc)  # (M, K, 5)
        nc = np.ones(P)
        ttc = np.ones(P)
        if len(others):
            others = np.transpose(others, (1, 0, 2))[None]  # (1, K, M, 5)
            hit = boxes_overlap(boxes[:, :, None, :], others)  # (P, K, M)
            moving = spd > 0.05
            nc = np.where((hit.any(axis=2) & moving).any(axis=1), 0.0, 1.0)
            stretch = boxes.copy()
            ext = spd * cfg.ttc_threshold
            stretch[..., 0] += 0.5 * ext * np.cos(boxes[..., 4])
            stretch[..., 1] += 0.5 * ext * np.sin(boxes[..., 4])
            stretch[..., 2] += ext
            near = boxes_overlap(stretch[:, :, None, :], others)
            ttc = np.where((near.any(axis=2) & moving).any(axis=1), 0.0, 1.0)
        dac = np.where(q.on_drivable(boxes).all(axis=1), 1.0, 0.0)
        ddc = np.where(q.touches_solid_yellow(boxes).any(axis=1), 0.5, 1.0)
        front = boxes[..., :2] + 0.5 * boxes[..., 2:3] * np.stack([np.cos(boxes[..., 4]), np.sin(boxes[..., 4])], -1)
        rl = np.where(q.crosses_red_stop_line(front, inp.world.signals).any(axis=1), 0.0, 1.0)
        best = prog.max()
        ep = prog / best if best > 0.5 else np.ones(P)
        acc = np.diff(spd, axis=1) / np.diff(t_sc)[None]
        comfort = np.where((acc.min(axis=1) >= cfg.min_lon_accel) & (acc.max(axis=1) <= cfg.max_lon_accel), 1.0, 0.0)
        w = cfg.weight_progress + cfg.weight_ttc + cfg.weight_comfort
        return nc * dac * ddc * rl * (cfg.weight_progress * ep + cfg.weight_ttc * ttc + cfg.weight_comfort * comfort) / w
