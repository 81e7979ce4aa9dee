"""Planning at junctions, by manoeuvre: what aggregate L2 hides when most samples drive straight.

A sample counts when its demonstration reaches into a junction within the horizon (one of its
waypoints lies inside a junction polygon of the net, :meth:`MapQueries.points_in_junction`:
samples inside or before a junction).  Its manoeuvre (:func:`nmp_sumo.dataset.maneuvers.classify_maneuver`)
is the demonstration's heading change over the horizon: **left** above +20 deg, **right** below
-20 deg, **straight** otherwise; a demonstration that moves less than 2 m has none and is left out.

Per manoeuvre and method: the number of samples, the plan's L2 at the horizon [m], and the share
of plans that **leave the route** [%]: a plan leaves it when one of its waypoints after t = 0
that lies inside the BEV grid falls on a cell whose 3x3 neighbourhood holds no route pixel (the
map's ``route`` channel: the lanes of the ego's route ahead, through the junction lanes that
connect them; the neighbourhood is a one-cell tolerance for the raster's edges).  Samples whose
route channel is empty are left out of the share.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nmp_sumo.config import GridConfig
from nmp_sumo.dataset.maneuvers import MANEUVERS
from nmp_sumo.geometry import ego_to_pixel, ego_to_world


def reaches_junction(demo: np.ndarray, pose, queries) -> bool:
    """A waypoint of the demonstration ``(T, 2)`` (ego frame of ``pose`` = world x, y, heading)
    lies inside a junction of the net that ``queries`` (:class:`MapQueries`) holds."""
    x, y, h = pose
    world = ego_to_world(np.asarray(demo, np.float64), np.array([x, y]), float(h))
    return bool(queries.points_in_junction(world).any())


def leaves_route(plan_xy: np.ndarray, route: np.ndarray, grid: GridConfig) -> bool | None:
    """The plan ``(T, 2)`` [m] leaves the route mask ``(H, W)`` (module docstring); None when the
    mask holds no route pixel."""
    m = np.asarray(route) > 0
    if not m.any():
        return None
    pad = np.pad(m, 1)
    near = np.zeros_like(m)
    for dr in (0, 1, 2):
        for dc in (0, 1, 2):
            near |= pad[dr:dr + m.shape[0], dc:dc + m.shape[1]]
    rc = np.floor(ego_to_pixel(np.asarray(plan_xy, np.float64)[1:], grid)).astype(np.int64)
    inside = (rc[:, 0] >= 0) & (rc[:, 0] < m.shape[0]) & (rc[:, 1] >= 0) & (rc[:, 1] < m.shape[1])
    rc = rc[inside]
    return bool(len(rc) and (~near[rc[:, 0], rc[:, 1]]).any())


@dataclass
class ManeuverAccumulator:
    """Junction samples of one method, by manoeuvre; :meth:`result` gives the table's row."""

    _l2: dict = field(default_factory=lambda: {k: [] for k in MANEUVERS})
    _left: dict = field(default_factory=lambda: {k: [] for k in MANEUVERS})

    def add(self, maneuver: str, plan_xy: np.ndarray, demo: np.ndarray, left_route: bool | None) -> None:
        if maneuver not in MANEUVERS:
            raise ValueError(f"maneuver: expected one of {', '.join(MANEUVERS)}, got {maneuver!r}")
        self._l2[maneuver].append(float(np.linalg.norm(np.asarray(plan_xy)[-1] - np.asarray(demo)[-1])))
        if left_route is not None:
            self._left[maneuver].append(bool(left_route))

    def result(self) -> dict[str, dict]:
        """``{maneuver: {"n": samples, "l2_end": m or None, "left_route": % or None}}``."""
        return {k: {"n": len(self._l2[k]),
                    "l2_end": float(np.mean(self._l2[k])) if self._l2[k] else None,
                    "left_route": 100.0 * float(np.mean(self._left[k])) if self._left[k] else None}
                for k in MANEUVERS}
