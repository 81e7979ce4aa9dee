"""The traffic-rule term of the planning loss (gamma, paper Eq. costmap_obj): which timesteps of
which negative trajectories break a rule, from the HD map.

A timestep violates when the ego footprint there leaves the drivable area, touches the solid
yellow line (the opposite-direction divider), or the step into it crosses the stop line of a lane
whose signal is red.  (Collisions with other vehicles' future boxes are checked by
:func:`nmp_sumo.model.losses.collision_violations` from the labels.)
"""

from __future__ import annotations

import numpy as np

from nmp_sumo.dataset.loader import RuleContext, resolve_net
from nmp_sumo.geometry import ego_to_world
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.vector import load_vector_map

_QUERIES: dict[str, MapQueries] = {}  # per process: one index per net


def queries_for(net: str) -> MapQueries:
    q = _QUERIES.get(net)
    if q is None:
        q = _QUERIES[net] = MapQueries(load_vector_map(resolve_net(net)))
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
    return bad
