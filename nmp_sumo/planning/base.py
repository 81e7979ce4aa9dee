"""The one planner interface (nuPlan-style): a frozen input in, a trajectory over the horizon out.

Every planner — the learned NMP, the paper's baselines (ego-motion, IL, ACC, manual cost), the
rule-based PDM-Closed-style planner and the SUMO driver — implements only :meth:`Planner.plan`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np

from nmp_sumo.config import DEFAULT_PRESET, TimeConfig, get_preset
from nmp_sumo.sim.state import EgoState, WorldState

_TIME = get_preset(DEFAULT_PRESET).time  # the defaults below; callers pass their preset's


@dataclass(frozen=True)
class PlannerInput:
    """What a planner may see at one replanning step.

    ``world`` is the simulator's ground truth (rule-based planners use it: ACC, PDM); learned
    planners use ``inputs`` (the sensor + map tensor, :mod:`nmp_sumo.sensors.renderer`) and ``history``.
    ``horizon`` and ``dt`` are the preset's :class:`~nmp_sumo.config.TimeConfig` ``horizon`` and
    ``plan_dt`` (:meth:`for_time`); the defaults are the default preset's.
    """

    time: float  # [s] simulation time
    ego: EgoState  # world frame
    world: WorldState
    route_edges: tuple[str, ...]
    history: np.ndarray  # (T_hist, 3) past ego poses [x, y, heading] in the world, oldest first,
    #                      every sweep_dt, the current pose last
    inputs: np.ndarray | None = None  # (Z*T' + M, H, W) uint8 model input, sample layout
    horizon: float = _TIME.horizon  # [s] the preset's TimeConfig.horizon
    dt: float = _TIME.plan_dt  # [s] spacing of the output waypoints, TimeConfig.plan_dt

    @classmethod
    def for_time(cls, clock: TimeConfig, **fields) -> "PlannerInput":
        """A PlannerInput asking for ``clock``'s horizon at ``clock.plan_dt`` (``clock``: the
        preset's TimeConfig; ``fields``: the rest)."""
        return cls(**fields, horizon=clock.horizon, dt=clock.plan_dt)


@dataclass(frozen=True)
class PlannedTrajectory:
    """The plan: ``xy (T, 2)`` world-frame box-centre positions at relative times ``t (T,)``
    [s] (``t[0] = 0`` is now).  ``cost_volume (T, H, W)`` is set by cost-volume planners (NMP,
    manual cost) for pictures, ``detections (D, T, 5)`` by planners that decode the model's
    detections (NMP): world-frame boxes ``[x, y, length, width, heading]`` [m, m, m, m, rad] at
    the plan's times, t = 0 the detection and t > 0 its motion forecast; ``fallback`` marks a
    brake-to-stop plan made after a failure, ``emergency`` a plan braking harder than the
    planner's own envelope."""

    t: np.ndarray
    xy: np.ndarray
    cost_volume: np.ndarray | None = None
    fallback: bool = False
    reason: str = ""
    # an emergency brake: the plan brakes harder than the planner samples, because nothing it
    # samples keeps clear of an obstacle (NMP's guard, GuardConfig.emergency_decel)
    emergency: bool = False
    # the standstill escape ranked this plan's candidates (NMP's guard, GuardConfig.escape_after)
    escape: bool = False
    detections: np.ndarray | None = None  # (D, T, 5) world frame, for pictures (see above)

    def is_valid(self) -> bool:
        t, xy = np.asarray(self.t), np.asarray(self.xy)
        return (t.ndim == 1 and len(t) >= 2 and xy.shape == (len(t), 2) and bool(np.all(np.isfinite(t)))
                and bool(np.all(np.isfinite(xy))) and bool(np.all(np.diff(t) > 0)))


class Planner(ABC):
    """A planner: ``plan(PlannerInput) -> PlannedTrajectory``."""

    name: str = "planner"

    @abstractmethod
    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        """The trajectory for the next ``inp.horizon`` seconds."""

    def reset(self) -> None:
        """Forget per-episode state (called at the start of every episode)."""
