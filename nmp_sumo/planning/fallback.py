"""The fallback plan: brake to a stop along the current heading.

Used by the closed loop when a planner raises, returns NaN / Inf, or returns an infeasible plan;
the ego is then commanded to stop (:meth:`nmp_sumo.sim.session.Session.command_ego` with
``None``: the tracker brakes holding its wheel), and this plan is what the log and the video show.
"""

from __future__ import annotations

import numpy as np

from nmp_sumo.planning.base import PlannedTrajectory, PlannerInput

BRAKE_DECEL = 4.0  # [m/s^2] the tracker's brake-to-stop deceleration (max_decel / 2)


def brake_to_stop(inp: PlannerInput, reason: str, decel: float = BRAKE_DECEL) -> PlannedTrajectory:
    """Positions at ``0, dt, ..., horizon`` of a constant ``decel`` [m/s^2] stop straight ahead."""
    n = int(round(inp.horizon / inp.dt)) + 1
    t = np.arange(n) * inp.dt
    v0 = max(inp.ego.speed, 0.0)
    t_stop = v0 / decel
    tc = np.minimum(t, t_stop)
    d = v0 * tc - 0.5 * decel * tc ** 2
    fwd = np.array([np.cos(inp.ego.heading), np.sin(inp.ego.heading)])
    xy = np.array([inp.ego.x, inp.ego.y])[None] + d[:, None] * fwd[None]
    return PlannedTrajectory(t, xy, fallback=True, reason=reason)
