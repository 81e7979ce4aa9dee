"""The traffic-rule term of the planning loss (gamma, paper Eq. costmap_obj): which timesteps of
which negative trajectories break a rule, from the HD map.

A timestep violates when the ego footprint there leaves the drivable area, touches the solid
yellow line (the opposite-direction divider), or the step into it crosses the stop line of a lane
whose signal is red, or when the negative fails to yield (below).  (Collisions with other
vehicles' future boxes are checked by :func:`nmp_sumo.model.losses.collision_violations` from
the labels.)

**Failure to yield** (:func:`yield_violations`, the closed loop's rule,
:mod:`nmp_sumo.dataset.yield_rule`): for each vehicle with priority over the demonstrator's
yielding link ahead (the sample's :class:`~nmp_sumo.dataset.conflicts.YieldContext`), the
conflict area is the stretch of the negative's footprint path (its centre line at the plan's
steps, and on by half its length ahead of the last, where its front reaches) and of the priority
vehicle's internal lanes that come within the sum of the two half widths of each other
(:func:`~nmp_sumo.dataset.yield_rule.conflict_areas`).  The negative's entry and exit times
interpolate between its steps (step ``k`` at ``k * plan_dt``; a negative still inside at the
horizon's end never exits: PET 0 if the other arrives), and the priority vehicle's logged track
is the one it drove in the world in which the demonstrator yielded.  A failure
(:func:`~nmp_sumo.dataset.yield_rule.is_failure` of
:func:`~nmp_sumo.dataset.yield_rule.encounter`, vectorised over the negatives:
:func:`~nmp_sumo.dataset.yield_rule.failures`, :func:`~nmp_sumo.dataset.yield_rule.encounters`) marks the negative's steps from its entry into
the conflict area on.
"""

from __future__ import annotations

import numpy as np

from nmp_sumo.dataset.conflicts import YieldContext
from nmp_sumo.dataset.loader import RuleContext, vector_map_for
from nmp_sumo.dataset.yield_rule import YieldRuleConfig, conflict_areas, encounters, failures
from nmp_sumo.geometry import ego_to_world
from nmp_sumo.sensors.hdmap.queries import MapQueries

_QUERIES: dict[str, MapQueries] = {}  # per process: one index per net


def queries_for(net: str) -> MapQueries:
    q = _QUERIES.get(net)
    if q is None:
        q = _QUERIES[net] = MapQueries(vector_map_for(net))
    return q


def rule_violations(ctx: RuleContext, xy: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """``xy (N, T, 2)`` [m] and ``heading (N, T)`` [rad] in the sample's ego frame -> ``(N, T)`` bool."""
    xy = np.asarray(xy, dtype=np.float64)
    heading = np.asarray(heading, dtype=np.float64)
    n, t = xy.shape[:2]
    if ctx is None:
        return np.zeros((n, t), dtype=bool)
    q = queries_for(ctx.net)
    x0, y0, h0 = ctx.pose
    wxy = ego_to_world(xy.reshape(-1, 2), np.array([x0, y0]), h0).reshape(n, t, 2)
    fp = np.concatenate([wxy, np.full((n, t, 1), ctx.ego_size[0]), np.full((n, t, 1), ctx.ego_size[1]),
                         (heading + h0)[..., None]], axis=-1)
    bad = ~q.on_drivable(fp) | q.touches_solid_yellow(fp)
    if ctx.signals:
        bad |= q.crosses_red_stop_line(wxy, ctx.signals)
    if ctx.yield_context.vehicles:
        bad |= yield_violations(ctx.yield_context, wxy, heading + h0, ctx.ego_size)
    return bad


def yield_violations(yc: YieldContext, wxy: np.ndarray, wheading: np.ndarray, ego_size,
                     cfg: YieldRuleConfig = YieldRuleConfig()) -> np.ndarray:
    """``(N, T)`` bool: the steps, from its entry into the conflict area on, of each negative at
    world positions ``wxy (N, T, 2)`` [m] with world headings ``wheading (N, T)`` [rad] that fails
    to yield to one of ``yc``'s priority vehicles (module doc); ``ego_size`` (length, width) [m]."""
    n, t = wxy.shape[:2]
    bad = np.zeros((n, t), dtype=bool)
    if not yc.vehicles or n == 0:
        return bad
    length, width = float(ego_size[0]), float(ego_size[1])
    times = np.arange(t) * yc.plan_dt
    last = wheading[:, -1]
    tip = wxy[:, -1] + 0.5 * length * np.stack([np.cos(last), np.sin(last)], axis=1)
    paths = np.concatenate([wxy, tip[:, None]], axis=1)  # (N, T + 1, 2) the footprint's path
    s = np.concatenate([np.zeros((n, 1)), np.cumsum(np.linalg.norm(np.diff(wxy, axis=1), axis=2), axis=1)], axis=1)
    lo, hi = paths.min(axis=1), paths.max(axis=1)
    found: dict[tuple[int, float], tuple[np.ndarray, np.ndarray]] = {}  # one per corridor
    for pv in yc.vehicles:
        hw = 0.5 * (width + pv.width)
        if (pv.link, hw) not in found:
            box_lo, box_hi = pv.internal.min(axis=0) - hw, pv.internal.max(axis=0) + hw
            near = np.flatnonzero(np.all((hi >= box_lo) & (lo <= box_hi), axis=1))
            found[(pv.link, hw)] = (near, conflict_areas(paths[near], pv.internal, hw) if len(near)
                                    else np.zeros((0, 4)))
        near, areas = found[(pv.link, hw)]
        hit = ~np.isnan(areas[:, 0])
        if not hit.any():
            continue
        near, areas = near[hit], areas[hit]
        other = pv.conflict_track(0.0, 0.0)
        enc = encounters(times, s[near], length, areas[:, 0], areas[:, 1], other,
                         pv.from_len + areas[:, 2], pv.from_len + areas[:, 3])
        fail = failures(enc, cfg)
        bad[near[fail]] |= times[None] >= enc.entry_time[fail, None] - 1e-9
    return bad
