"""The ego vehicle inside SUMO: its insertion, its two driving modes and its tracker.

- ``human``: SUMO's driver model drives it along its route (demonstrations);
- ``external``: a :class:`~nmp_sumo.sim.tracker.BicycleTracker` tracks a commanded trajectory and
  the resulting pose is pushed into SUMO before every step with ``moveToXY(keepRoute=2)`` +
  ``setSpeed`` so that the other vehicles see and react to it; the read-out then reports the
  tracker's pose as the ego's truth.

:class:`Ego` works through the libsumo handle a :class:`~nmp_sumo.sim.session.Session` gives it.
"""

from __future__ import annotations

import math
from types import ModuleType

from nmp_sumo.geometry import centre_to_front_bumper, heading_to_sumo_angle, world_to_ego
from nmp_sumo.sim.failure import SimulationError, one_line
from nmp_sumo.sim.state import Actors, EgoState, WorldState
from nmp_sumo.sim.tracker import BicycleTracker, TrackerConfig, Trajectory

MODES = ("human", "external")
# SUMO's defaults that ``human`` mode gives back: all speed checks on, default lane-change mode
_HUMAN_SPEED_MODE = 31
_HUMAN_LANE_CHANGE_MODE = 1621
# SUMO's moveToXY (keepRoute=2) maps a front bumper a few centimetres before a lane's end onto
# no lane, although the lane's junction lane starts right there: traced at grid_town's B2, where a
# bumper 0.38 m left of B3B2.bay_2's centre line and 2.7 deg off it is on no lane from 4 to 1 cm
# before the end point (y 335.86-335.89 against 335.90) and on the left-turn lane :B2_3_0 past
# it, with SUMO's route of the moment re-routed straight on.  A bumper within LANE_END_GAP [m]
# of the end of the lane SUMO had the ego on, along the lane, and on the lane sideways, is still
# on that lane, for up to LANE_END_STEPS steps in a row; beyond either the ego is off the
# network (episode.LEFT_NETWORK)
LANE_END_GAP = 0.3
LANE_END_STEPS = 5


def check_mode(mode: str) -> str:
    if mode not in MODES:
        raise ValueError(f"mode: expected 'human' or 'external', got {mode!r}")
    return mode


class Ego:
    """The ego on its route; ``route_index`` follows its progress along ``route_edges``."""

    def __init__(self, sumo: ModuleType, tracker_cfg: TrackerConfig, ego_id: str, mode: str,
                 route_edges: tuple[str, ...]) -> None:
        self._sumo = sumo
        self._tracker_cfg = tracker_cfg
        self.id = ego_id
        self.mode = mode
        self.route_edges = route_edges
        self.route_index = 0
        self.tracker: BicycleTracker | None = None
        self.inserted = False  # SUMO has placed it in the net (seen in a read-out)
        self._bumper: tuple[float, float] | None = None  # the front bumper last pushed [m]
        # the lane-end rule's state (_lane_end_rule); reset whenever the tracker (re)starts
        self._last_lane = ""  # the last lane SUMO had the ego on
        self._unmapped = 0  # steps in a row kept on a lane by the lane-end rule
        self._end_lane = ""  # the lane at whose end SUMO lost the ego, while the bumper is there

    @classmethod
    def insert(cls, sumo: ModuleType, tracker_cfg: TrackerConfig, route_edges: tuple[str, ...],
               mode: str, ego_id: str, vtype: str, depart_lane: str, depart_pos: str,
               depart_speed: str) -> "Ego":
        """Insert the ego now, of the loaded type ``vtype``, on a route of its own
        (``{ego_id}_route``); it appears in the read-out after the next step."""
        try:
            sumo.route.add(f"{ego_id}_route", list(route_edges))
            sumo.vehicle.add(ego_id, f"{ego_id}_route", typeID=vtype, depart="now",
                             departLane=depart_lane, departPos=depart_pos, departSpeed=depart_speed)
            sumo.vehicle.subscribe(ego_id, [sumo.VAR_ROUTE_INDEX])
        except Exception as e:
            raise SimulationError(f"cannot insert the ego on route {list(route_edges)}: {one_line(e)}") from None
        return cls(sumo, tracker_cfg, ego_id, mode, route_edges)

    @property
    def tracking(self) -> bool:
        """In the net and driven by its tracker (its pose is pushed into SUMO each step)."""
        return self.mode == "external" and self.tracker is not None and self.inserted

    def set_mode(self, mode: str, state: WorldState | None) -> None:
        """Switch to ``external`` (the tracker starts from the ego's row of ``state``, or when it
        appears) or back to ``human``."""
        if mode == self.mode:
            return
        if mode == "external":
            row = _actor_row(state)
            if row is None:  # not inserted yet: the tracker starts when it appears
                self.mode = mode
                return
            self._start_tracker(*row)
        elif mode == "human":
            self.tracker = None
            self._sumo.vehicle.setSpeedMode(self.id, _HUMAN_SPEED_MODE)
            self._sumo.vehicle.setLaneChangeMode(self.id, _HUMAN_LANE_CHANGE_MODE)
            self._sumo.vehicle.setSpeed(self.id, -1)
        else:
            check_mode(mode)
        self.mode = mode

    def command(self, trajectory: Trajectory | None) -> None:
        """External mode: track ``trajectory`` (world frame, absolute times) from now on;
        ``None`` brakes to a stop."""
        if self.mode != "external" or self.tracker is None:
            raise RuntimeError("command_ego needs the ego in 'external' mode, in the simulation")
        self.tracker.command(trajectory)

    def push_pose(self, t_now: float, dt: float, length: float) -> None:
        """Advance the tracker by ``dt`` [s] from ``t_now`` [s] and place the ego (box of
        ``length`` [m]) there in SUMO, before SUMO's step."""
        s = self.tracker.step(t_now, dt)
        fx, fy = centre_to_front_bumper(s.x, s.y, s.heading, length)
        self._bumper = (float(fx), float(fy))
        # once SUMO lost the ego at a lane's end (_lane_end_rule), within its route while the
        # bumper stays there: SUMO then keeps it on that lane or its junction lane (a car standing
        # at its stop line is not carried off the network), and freely again past it
        if self._end_lane and not self._at_end(self._end_lane):
            self._end_lane = ""
        self._sumo.vehicle.moveToXY(self.id, "", -1, float(fx), float(fy),
                                    float(heading_to_sumo_angle(s.heading)), 1 if self._end_lane else 2)
        self._sumo.vehicle.setSpeed(self.id, s.speed)

    def observe(self, actors: Actors, subscriptions: dict) -> tuple[EgoState | None, int]:
        """The ego's state and row in this step's ``actors`` ((None, -1) when it is not in the
        net).  In external mode its row is overwritten in place with the tracker's pose."""
        ids = actors.ids.tolist()
        if self.id not in ids:
            return None, -1
        i = ids.index(self.id)
        a = actors
        if not self.inserted:
            self.inserted = True
            if self.mode == "external":  # external from the start: the tracker starts here
                self._start_tracker(float(a.x[i]), float(a.y[i]), float(a.heading[i]),
                                    float(a.speed[i]), 0.0)
        if self.mode == "external" and self.tracker is not None:
            # the commanded pose is the ego's truth; SUMO placed it there
            ts = self.tracker.state
            a.x[i], a.y[i], a.heading[i] = ts.x, ts.y, ts.heading
            a.speed[i], a.accel[i] = ts.speed, ts.accel
            a.yaw_rate[i] = self.tracker.yaw_rate
            curv = self.tracker.curvature
            a.lane[i] = self._lane_end_rule(str(a.lane[i]))
            edge = a.lane[i].rsplit("_", 1)[0]
            if edge and not edge.startswith(":") and edge in self.route_edges[self.route_index:]:
                self.route_index = self.route_edges.index(edge, self.route_index)
        else:
            v = float(a.speed[i])
            curv = float(a.yaw_rate[i] / v) if v > 0.5 else 0.0
            ri = subscriptions[self.id].get(self._sumo.VAR_ROUTE_INDEX)
            if ri is not None and ri >= 0:
                self.route_index = int(ri)
        return EgoState(self.id, float(a.x[i]), float(a.y[i]), float(a.heading[i]), float(a.speed[i]),
                        float(a.accel[i]), float(a.yaw_rate[i]), curv, float(a.length[i]),
                        float(a.width[i]), str(a.lane[i]), self.route_edges, self.route_index,
                        self.mode), i

    def _at_end(self, lane: str) -> bool:
        """The front bumper last pushed is within ``LANE_END_GAP`` of ``lane``'s end along its last
        segment, and on the lane sideways."""
        if not lane or self._bumper is None:
            return False
        try:
            shape = self._sumo.lane.getShape(lane)
            half_width = 0.5 * self._sumo.lane.getWidth(lane)
        except Exception:  # the lane is gone (never for a loaded net)
            return False
        (x0, y0), (x1, y1) = shape[-2], shape[-1]
        if x0 == x1 and y0 == y1:
            return False
        # the bumper in the frame of the lane's last segment, at its end
        along, across = world_to_ego(self._bumper, (x1, y1), math.atan2(y1 - y0, x1 - x0))
        return abs(along) <= LANE_END_GAP and abs(across) <= half_width

    def _lane_end_rule(self, lane: str) -> str:
        """The ego's lane (``LANE_END_GAP``): SUMO's, or the one it was on when SUMO puts a bumper
        at that lane's end onto no lane."""
        if lane:
            self._last_lane, self._unmapped = lane, 0
            return lane
        end = self._end_lane or self._last_lane
        if self._unmapped >= LANE_END_STEPS or not self._at_end(end):
            return lane
        self._unmapped += 1
        self._end_lane = end
        # SUMO re-routed the ego when it lost it (straight on, by its heading): its route again,
        # from the lane's edge, for the next pushes (moveToXY within the route while the bumper
        # is at this lane's end: push_pose)
        edge = end.rsplit("_", 1)[0]
        if edge in self.route_edges[self.route_index:]:
            try:
                self._sumo.vehicle.setRoute(self.id, list(self.route_edges[self.route_edges.index(
                    edge, self.route_index):]))
            except Exception:  # SUMO refuses the route: the next push maps the ego freely
                pass
        return end

    def _start_tracker(self, x: float, y: float, heading: float, speed: float,
                       curvature: float) -> None:
        self.tracker = BicycleTracker(self._tracker_cfg, x, y, heading, speed, curvature)
        self._bumper, self._last_lane, self._unmapped, self._end_lane = None, "", 0, ""
        self._sumo.vehicle.setSpeedMode(self.id, 0)
        self._sumo.vehicle.setLaneChangeMode(self.id, 0)


def _actor_row(state: WorldState | None) -> tuple[float, float, float, float, float] | None:
    """(x [m], y [m], heading [rad], speed [m/s], curvature [1/m]) of the ego's row in ``state``."""
    if state is None or state.ego_index < 0:
        return None
    a, i = state.actors, state.ego_index
    v = float(a.speed[i])
    curv = float(a.yaw_rate[i] / v) if v > 0.5 else 0.0
    return float(a.x[i]), float(a.y[i]), float(a.heading[i]), v, curv
