"""Typed world-state containers: what the testbed knows at one simulation step.

All positions are SUMO network coordinates (world frame, x east, y north) [m]; headings are
radians counter-clockwise from +x; ``(x, y)`` is the *box centre* (already converted from SUMO's
front bumper).  Arrays are indexed by actor, ``N = num_actors``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Actors:
    """Every vehicle in the simulation at one step (the ego included, see ``WorldState.ego_index``).

    Shapes: every array is ``(N,)``.
    """

    ids: np.ndarray  # (N,) str  SUMO vehicle id
    vtype: np.ndarray  # (N,) str  SUMO vehicle type id
    vclass: np.ndarray  # (N,) str  SUMO vehicle class (passenger, truck, bus, ...)
    x: np.ndarray  # (N,) [m] box centre
    y: np.ndarray  # (N,) [m] box centre
    heading: np.ndarray  # (N,) [rad] CCW from +x
    length: np.ndarray  # (N,) [m]
    width: np.ndarray  # (N,) [m]
    height: np.ndarray  # (N,) [m]
    speed: np.ndarray  # (N,) [m/s]
    accel: np.ndarray  # (N,) [m/s^2]
    yaw_rate: np.ndarray  # (N,) [rad/s] from the heading change over the last step
    lane: np.ndarray  # (N,) str  lane id ('' when unknown)

    def __len__(self) -> int:
        return len(self.ids)

    def boxes(self) -> np.ndarray:
        """``(N, 5)`` boxes ``[x, y, length, width, heading]`` [m, rad]."""
        return np.stack([self.x, self.y, self.length, self.width, self.heading], axis=1) \
            if len(self) else np.zeros((0, 5))

    @staticmethod
    def empty() -> "Actors":
        f = np.zeros(0, dtype=np.float64)
        s = np.zeros(0, dtype=object)
        return Actors(s, s, s, f, f, f, f, f, f, f, f, f, s)


@dataclass(frozen=True)
class SignalLink:
    """One controlled link of a traffic light: ``state`` is SUMO's character for it
    (``r``, ``y``, ``g`` = permissive green, ``G`` = protected green, ``s``, ``u``, ``o``, ``O``)."""

    tls_id: str
    link_index: int
    in_lane: str
    out_lane: str
    via_lane: str
    state: str


@dataclass(frozen=True)
class Collision:
    """Two actors whose oriented boxes overlap at time ``time`` [s]."""

    time: float
    id_a: str
    id_b: str


@dataclass(frozen=True)
class EgoState:
    """The ego vehicle: its state and its intended route."""

    id: str
    x: float  # [m] box centre
    y: float  # [m]
    heading: float  # [rad]
    speed: float  # [m/s]
    accel: float  # [m/s^2]
    yaw_rate: float  # [rad/s]
    curvature: float  # [1/m] yaw_rate / speed (0 when stopped)
    length: float  # [m]
    width: float  # [m]
    lane: str
    route_edges: tuple[str, ...]  # the edges it intends to take
    route_index: int  # index into route_edges of the current edge
    mode: str  # 'human' or 'external'

    @property
    def off_network(self) -> bool:
        """Externally driven and placed by SUMO on no lane (``lane == ''``): SUMO cannot carry
        it on from here (see :data:`nmp_sumo.sim.episode.LEFT_NETWORK`)."""
        return self.mode == "external" and not self.lane


@dataclass(frozen=True)
class WorldState:
    """Everything at one step; the single source of truth that the log records."""

    step: int
    time: float  # [s]
    actors: Actors
    signals: tuple[SignalLink, ...] = ()
    ego: EgoState | None = None
    ego_index: int = -1  # index of the ego in ``actors`` (-1: no ego in the simulation)
    collisions: tuple[Collision, ...] = field(default_factory=tuple)
