"""The simulation session: the only module that talks to libsumo.

A :class:`Session` starts SUMO headless (step 0.1 s, an explicit seed, continuous lane changes,
teleports off, SUMO's own collision handling off — the testbed detects collisions itself from
oriented-box overlap), and each :meth:`Session.step` returns a typed
:class:`~nmp_sumo.sim.state.WorldState` read with subscriptions: one ``getAllSubscriptionResults``
per step, never a per-vehicle getter loop (static attributes — type, class, size — are read once
when a vehicle departs).

The ego runs in one of two modes:

- ``human``: SUMO's driver model drives it along its route (demonstrations);
- ``external``: a :class:`~nmp_sumo.sim.tracker.BicycleTracker` tracks a commanded trajectory and the
  resulting pose is pushed into SUMO every step with ``moveToXY(keepRoute=2)`` + ``setSpeed`` so
  that the other vehicles see and react to it.

libsumo allows one simulation per process: parallelism is processes (see ``nmp_sumo.sim.episode``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from nmp_sumo.geometry import (centre_to_front_bumper, heading_to_sumo_angle, pairwise_overlaps,
                               sumo_angle_to_heading, wrap_angle)
from nmp_sumo.sim.state import Actors, Collision, EgoState, SignalLink, WorldState
from nmp_sumo.sim.tracker import BicycleTracker, TrackerConfig, Trajectory

import libsumo  # noqa: E402  (only this module imports it)

_VEH_VARS = (libsumo.VAR_POSITION, libsumo.VAR_ANGLE, libsumo.VAR_SPEED, libsumo.VAR_ACCELERATION,
             libsumo.VAR_LANE_ID)
_SIM_VARS = (libsumo.VAR_DEPARTED_VEHICLES_IDS, libsumo.VAR_ARRIVED_VEHICLES_IDS)


class SimulationError(RuntimeError):
    """SUMO failed inside an episode; the episode ends with this reason recorded."""


@dataclass(frozen=True)
class SimConfig:
    """How SUMO is started."""

    step_length: float = 0.1  # [s]
    lanechange_duration: float = 3.0  # [s] continuous lane changes (0 would make them jumps)
    time_to_teleport: float = -1.0  # [s] -1: never teleport (teleports hide crashes)
    collision_margin: float = 0.0  # [m] boxes must overlap by more than this to count
    extra_args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.step_length > 0:
            raise ValueError(f"step_length: must be > 0 [s], got {self.step_length}")
        if self.lanechange_duration < 0:
            raise ValueError(f"lanechange_duration: must be >= 0 [s], got {self.lanechange_duration}")


# The bundled vehicle types (sumo_nets/vtypes.add.xml) carry this prefix so that they never
# clash with a user's own types (``bus``, ``passenger``, ``DEFAULT_VEHTYPE``): SUMO refuses to
# start when two files define the same id, and a user's type is never redefined.
BUNDLED_VTYPE_PREFIX = "nmp_"
EGO_VTYPE = "nmp_ego"  # the ego car
MIX_VTYPE = "nmp_mix"  # the random-demand mix (a vTypeDistribution)


@dataclass(frozen=True)
class SumoInputs:
    """What SUMO loads: a net with demand and additional files, or a ``.sumocfg``; SUMO starts
    at ``begin`` [s] (the scenario's window, see :mod:`nmp_sumo.sim.window`).

    With a ``.sumocfg``, ``additional`` replaces the configuration's additional files on SUMO's
    command line: list theirs too (``spec_for_sumocfg`` does)."""

    net: Path | None = None
    routes: tuple[Path, ...] = ()
    additional: tuple[Path, ...] = ()
    sumocfg: Path | None = None
    begin: float = 0.0  # [s]
    scale: float = 1.0  # [-] SUMO's --scale: the share of the demand inserted (1: all of it)

    def __post_init__(self) -> None:
        if not self.begin >= 0:
            raise ValueError(f"begin: must be >= 0 [s], got {self.begin}")
        if not 0 < self.scale < float("inf"):
            raise ValueError(f"scale: must be a finite number > 0, got {self.scale}")


def sumo_args(inputs: SumoInputs, seed: int, cfg: SimConfig) -> list[str]:
    """The command line for libsumo.start (pure; tested without SUMO)."""
    args = ["sumo"]
    if inputs.sumocfg is not None:
        args += ["-c", str(inputs.sumocfg)]
    if inputs.net is not None:
        args += ["-n", str(inputs.net)]
    if inputs.routes:
        args += ["-r", ",".join(str(p) for p in inputs.routes)]
    if inputs.additional:
        args += ["-a", ",".join(str(p) for p in inputs.additional)]
    args += [
        "--step-length", f"{cfg.step_length:g}",
        "--seed", str(int(seed)),
        "--time-to-teleport", f"{cfg.time_to_teleport:g}",
        "--lanechange.duration", f"{cfg.lanechange_duration:g}",
        "--collision.action", "none",
        "--no-step-log", "true",
        "--no-warnings", "true",
        "--duration-log.disable", "true",
        "--ignore-route-errors", "true",
        "--begin", f"{inputs.begin:g}",
    ]
    if inputs.scale != 1.0:
        args += ["--scale", f"{inputs.scale:g}"]
    return args + list(cfg.extra_args)


@dataclass
class _Static:
    vtype: str
    vclass: str
    length: float
    width: float
    height: float


@dataclass
class _Ego:
    id: str
    mode: str
    route_edges: tuple[str, ...]
    route_index: int = 0
    tracker: BicycleTracker | None = None
    inserted: bool = False


@dataclass
class Session:
    """One running SUMO simulation.  Use as a context manager, or call :meth:`close`."""

    inputs: SumoInputs
    seed: int
    cfg: SimConfig = field(default_factory=SimConfig)
    tracker_cfg: TrackerConfig = field(default_factory=TrackerConfig)

    def __post_init__(self) -> None:
        try:
            libsumo.start(sumo_args(self.inputs, self.seed, self.cfg))
        except Exception as e:  # libsumo raises its own exception types; all mean "could not load"
            raise SimulationError(f"SUMO could not start: {_one_line(e)}") from None
        self._open = True
        self._static: dict[str, _Static] = {}
        self._order: dict[str, None] = {}  # active vehicles in departure order (deterministic)
        self._prev_ids: list[str] | None = None
        self._prev_heading_arr = np.zeros(0)
        self._static_arrays: tuple = ()
        self._ego: _Ego | None = None
        self._step = 0
        self.dt = float(libsumo.simulation.getDeltaT())
        libsumo.simulation.subscribe(list(_SIM_VARS))
        self._tls_ids = tuple(libsumo.trafficlight.getIDList())
        self._tls_links: dict[str, list[tuple[int, str, str, str]]] = {}
        for tls in self._tls_ids:
            links = []
            for idx, group in enumerate(libsumo.trafficlight.getControlledLinks(tls)):
                for (in_lane, out_lane, via) in group:
                    links.append((idx, in_lane, out_lane, via))
            self._tls_links[tls] = links
            libsumo.trafficlight.subscribe(tls, [libsumo.TL_RED_YELLOW_GREEN_STATE])
        self._signal_cache: dict[str, tuple[str, tuple[SignalLink, ...]]] = {}
        self._link_cache: dict[str, list[tuple[str, str, str]]] | None = None
        self._tls_edges: set[tuple[str, str]] | None = None
        self._junction_yields: dict[str, bool] = {}
        self.collision_events: list[Collision] = []
        self.vehicle_routes: dict[str, tuple[str, ...]] = {}  # every departed vehicle's route edges
        self._colliding: set[tuple[str, str]] = set()
        self.state: WorldState | None = None

    # --- lifecycle ------------------------------------------------------------------------------

    def close(self) -> None:
        if getattr(self, "_open", False):
            try:
                libsumo.close()
            except Exception:  # closing a failed simulation may raise; nothing left to do
                pass
            self._open = False

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def time(self) -> float:
        """Current simulation time [s]."""
        return float(libsumo.simulation.getTime())

    @property
    def tls_ids(self) -> tuple[str, ...]:
        return self._tls_ids

    @property
    def tls_links(self) -> dict[str, list[tuple[int, str, str, str]]]:
        """{tls id: [(link index, incoming lane, outgoing lane, via lane), ...]} (static)."""
        return {k: list(v) for k, v in self._tls_links.items()}

    # --- the net through SUMO's own router (keeps sumolib out of this module) -------------------

    def drivable_edges(self, vclass: str = "passenger") -> list[str]:
        """Non-internal edges with at least one lane that ``vclass`` may use, sorted."""
        out = []
        for e in libsumo.edge.getIDList():
            if e.startswith(":"):
                continue
            for k in range(libsumo.edge.getLaneNumber(e)):
                lane = f"{e}_{k}"
                allowed = libsumo.lane.getAllowed(lane)
                if (not allowed or vclass in allowed) and vclass not in libsumo.lane.getDisallowed(lane):
                    out.append(e)
                    break
        return sorted(out)

    def find_route(self, from_edge: str, to_edge: str, vtype: str = "") -> tuple[str, ...]:
        """SUMO's fastest route between two edges (empty when there is none)."""
        try:
            r = libsumo.simulation.findRoute(from_edge, to_edge, vType=vtype)
        except libsumo.TraCIException:  # SUMO's answer for an edge it cannot route from or to
            return ()
        except Exception as e:  # anything else is SUMO failing, not "no route"
            raise SimulationError(f"SUMO failed finding a route {from_edge} -> {to_edge}: {_one_line(e)}") from None
        return tuple(r.edges)

    def route_length(self, edges: tuple[str, ...] | list[str]) -> float:
        """Length [m] of a route along its edges' first lanes (internal lanes excluded)."""
        return float(sum(libsumo.lane.getLength(f"{e}_0") for e in edges))

    def _links(self) -> dict[str, list[tuple[str, str, str]]]:
        """{edge: [(next edge, direction, link state), ...]} over every lane's connections
        (direction as in the net: 's', 'l', 'r', 't' for a turnaround ...; state 'M' major,
        'm' minor, 's' stop, 'G'/'g'/'r' signalised ...), read once."""
        if self._link_cache is None:
            out: dict[str, list[tuple[str, str, str]]] = {}
            for e in libsumo.edge.getIDList():
                if e.startswith(":"):
                    continue
                rows = out.setdefault(e, [])
                for k in range(libsumo.edge.getLaneNumber(e)):
                    for link in libsumo.lane.getLinks(f"{e}_{k}"):
                        rows.append((str(link[0]).rsplit("_", 1)[0], str(link[6]), str(link[5])))
            self._link_cache = out
        return self._link_cache

    def is_turnaround(self, a: str, b: str) -> bool:
        """Whether driving from edge ``a`` onto ``b`` turns around: every connection between them
        is a turnaround (``dir="t"``), or ``b`` runs between the same two junctions the other way."""
        dirs = {d for nxt, d, _ in self._links().get(a, ()) if nxt == b}
        if dirs and dirs <= {"t", "T"}:
            return True
        return (libsumo.edge.getFromJunction(b) == libsumo.edge.getToJunction(a)
                and libsumo.edge.getToJunction(b) == libsumo.edge.getFromJunction(a))

    def junction_kind(self, a: str, b: str) -> str:
        """What the ego crosses going from edge ``a`` onto ``b``: ``traffic_light`` (a signal
        controls the connection), ``priority`` (an unsignalised junction where some stream
        yields: a minor or stop link enters it) or ``''`` (anything else)."""
        if self._tls_edges is None:
            self._tls_edges = {(i.rsplit("_", 1)[0], o.rsplit("_", 1)[0])
                               for links in self._tls_links.values() for _, i, o, _ in links}
        if (a, b) in self._tls_edges:
            return "traffic_light"
        j = libsumo.edge.getToJunction(a)
        if j not in self._junction_yields:
            links = self._links()
            self._junction_yields[j] = any(
                st in ("m", "s") for e in libsumo.junction.getIncomingEdges(j) if not e.startswith(":")
                for _, _, st in links.get(e, ()))
        return "priority" if self._junction_yields[j] else ""

    def route_junctions(self, edges: tuple[str, ...] | list[str],
                        within: float = float("inf")) -> list[tuple[str, str]]:
        """The signalised and priority junctions a route crosses: [(junction id, kind)], in
        order, those reached within ``within`` [s] at the speed limits."""
        out = []
        t = 0.0
        for a, b in zip(edges, edges[1:]):
            t += libsumo.lane.getLength(f"{a}_0") / max(libsumo.lane.getMaxSpeed(f"{a}_0"), 0.1)
            if t > within:
                break
            kind = self.junction_kind(a, b)
            if kind:
                out.append((str(libsumo.edge.getToJunction(a)), kind))
        return out

    def route_time(self, edges: tuple[str, ...] | list[str]) -> float:
        """Time [s] to drive a route at its speed limits (first lanes, junctions excluded)."""
        return float(sum(libsumo.lane.getLength(f"{e}_0") / max(libsumo.lane.getMaxSpeed(f"{e}_0"), 0.1)
                         for e in edges))

    def ends_in_dead_end(self, edges: tuple[str, ...] | list[str]) -> bool:
        """Whether the route's last edge leads on only by turning around (a cul-de-sac: SUMO's
        router and a follower of the route would turn there)."""
        last = edges[-1]
        nexts = [nxt for nxt, _, _ in self._links().get(last, ())]
        return bool(nexts) and all(self.is_turnaround(last, n) for n in nexts)

    def random_route(self, rng: np.random.Generator, min_length: float = 300.0,
                     tries: int = 200, duration: float | None = None) -> tuple[str, ...]:
        """A random drivable route for the ego (seeded by ``rng``), drawn as SUMO's fastest route
        between two random edges that a passenger car may use; empty when none was found.

        Never a turnaround (:meth:`is_turnaround`) anywhere along it.  Among the draws, the first
        that has all of the following wins, else the one with most of them (in this order):
        where the net has signalised or priority junctions, it crosses one
        (:meth:`route_junctions`) within ``duration`` [s] at the speed limits; it does not end in
        a cul-de-sac (:meth:`ends_in_dead_end`); and it is long enough: at least
        ``min_length`` [m] and, given ``duration``, at least ``duration`` [s] at the speed
        limits (the longest one found otherwise)."""
        edges = self.drivable_edges()
        if len(edges) < 1:
            return ()
        within = float("inf") if duration is None else float(duration)
        any_junction = any(self.junction_kind(a, b) for a in edges
                           for b in {n for n, _, _ in self._links().get(a, ())})
        ego_type = self.resolve_vtype("ego")  # as add_ego resolves it
        best: tuple[str, ...] = ()
        best_key: tuple = ()
        for _ in range(tries):
            a, b = rng.choice(len(edges), size=2, replace=True)  # a single-edge route is a route too
            r = self.find_route(edges[a], edges[b], ego_type)
            if not r or any(self.is_turnaround(x, y) for x, y in zip(r, r[1:])):
                continue
            crosses = bool(self.route_junctions(r, within)) or not any_junction
            long_enough = self.route_length(r) >= min_length and (
                duration is None or self.route_time(r) >= duration)
            key = (crosses, not self.ends_in_dead_end(r), long_enough, self.route_time(r))
            if key[:3] == (True, True, True):
                return r
            if not best or key > best_key:
                best, best_key = r, key
        return best

    # --- traffic lights -------------------------------------------------------------------------

    def next_signal(self, vid: str) -> tuple[str, int, float, str] | None:
        """The next traffic light on ``vid``'s route: (tls id, link index, distance [m], state)."""
        try:
            nxt = libsumo.vehicle.getNextTLS(vid)
        except libsumo.TraCIException:  # SUMO's answer for a vehicle it does not know (any more)
            return None
        except Exception as e:  # anything else is SUMO failing, not "no signal"
            raise SimulationError(f"SUMO failed reading the next signal of {vid}: {_one_line(e)}") from None
        return tuple(nxt[0]) if nxt else None

    def signal_phases(self, tls: str) -> list[tuple[str, float]]:
        """The active program's phases: (state string, duration [s])."""
        prog = libsumo.trafficlight.getProgram(tls)
        for logic in libsumo.trafficlight.getAllProgramLogics(tls):
            if logic.programID == prog:
                return [(p.state, float(p.duration)) for p in logic.phases]
        return []

    def set_signal_phase(self, tls: str, phase_index: int) -> None:
        """Jump ``tls`` to ``phase_index`` of its program (the cycle continues from there)."""
        libsumo.trafficlight.setPhase(tls, int(phase_index))

    def min_expected_vehicles(self) -> int:
        """Vehicles running or still to be inserted (0: the demand is exhausted)."""
        return int(libsumo.simulation.getMinExpectedNumber())

    def running_vehicles(self) -> int:
        """Vehicles in the net now (departed, not arrived)."""
        return int(libsumo.vehicle.getIDCount())

    def resolve_vtype(self, vtype: str) -> str:
        """The loaded type for ``vtype``: itself when a loaded file defines it (a user's type
        wins), else the bundled ``nmp_`` type of that name, else ``DEFAULT_VEHTYPE``."""
        types = set(libsumo.vehicletype.getIDList())
        for name in (vtype, BUNDLED_VTYPE_PREFIX + vtype):
            if name in types:
                return name
        return "DEFAULT_VEHTYPE"

    # --- the ego --------------------------------------------------------------------------------

    def add_ego(self, route_edges: list[str] | tuple[str, ...], mode: str = "human",
                ego_id: str = "ego", vtype: str = "ego", depart_lane: str = "best",
                depart_pos: str = "base", depart_speed: str = "max") -> None:
        """Insert the ego now on ``route_edges`` (it appears in the state after the next step);
        ``vtype`` is resolved by :meth:`resolve_vtype`: by default a type ``ego`` of the loaded
        files, else the bundled ``nmp_ego``."""
        if mode not in ("human", "external"):
            raise ValueError(f"mode: expected 'human' or 'external', got {mode!r}")
        if self._ego is not None:
            raise RuntimeError("the ego was added already")
        route_edges = tuple(route_edges)
        vtype = self.resolve_vtype(vtype)
        try:
            libsumo.route.add(f"{ego_id}_route", list(route_edges))
            libsumo.vehicle.add(ego_id, f"{ego_id}_route", typeID=vtype, depart="now",
                                departLane=depart_lane, departPos=depart_pos, departSpeed=depart_speed)
            libsumo.vehicle.subscribe(ego_id, [libsumo.VAR_ROUTE_INDEX])
        except Exception as e:
            raise SimulationError(f"cannot insert the ego on route {list(route_edges)}: {_one_line(e)}") from None
        self._ego = _Ego(ego_id, mode, route_edges)

    def set_ego_mode(self, mode: str) -> None:
        """Switch the inserted ego to ``external`` (the tracker starts from its current state) or
        back to ``human``."""
        ego = self._require_ego()
        if mode == ego.mode:
            return
        if mode == "external":
            st = self._ego_actor_row()
            if st is None:  # not inserted yet: the tracker starts when it appears
                ego.mode = mode
                return
            self._start_tracker(ego, *st)
        elif mode == "human":
            ego.tracker = None
            libsumo.vehicle.setSpeedMode(ego.id, 31)
            libsumo.vehicle.setLaneChangeMode(ego.id, 1621)
            libsumo.vehicle.setSpeed(ego.id, -1)
        else:
            raise ValueError(f"mode: expected 'human' or 'external', got {mode!r}")
        ego.mode = mode

    def _start_tracker(self, ego: _Ego, x: float, y: float, heading: float, speed: float,
                       curvature: float) -> None:
        ego.tracker = BicycleTracker(self.tracker_cfg, x, y, heading, speed, curvature)
        libsumo.vehicle.setSpeedMode(ego.id, 0)
        libsumo.vehicle.setLaneChangeMode(ego.id, 0)

    def command_ego(self, trajectory: Trajectory | None) -> None:
        """External mode: track ``trajectory`` (world frame, absolute times) from now on;
        ``None`` brakes to a stop."""
        ego = self._require_ego()
        if ego.mode != "external" or ego.tracker is None:
            raise RuntimeError("command_ego needs the ego in 'external' mode, in the simulation")
        ego.tracker.command(trajectory)

    def _require_ego(self) -> _Ego:
        if self._ego is None:
            raise RuntimeError("no ego: call add_ego first")
        return self._ego

    def _ego_actor_row(self):
        st = self.state
        if st is None or st.ego_index < 0:
            return None
        a, i = st.actors, st.ego_index
        v = float(a.speed[i])
        curv = float(a.yaw_rate[i] / v) if v > 0.5 else 0.0
        return float(a.x[i]), float(a.y[i]), float(a.heading[i]), v, curv

    # --- other vehicles (staging scenarios) ------------------------------------------------------

    def set_actor_speed(self, vid: str, speed: float, duration: float = 0.0) -> None:
        """Force a SUMO vehicle's speed [m/s] (``-1`` gives it back to its driver model);
        with ``duration`` > 0 it reaches the speed smoothly over that time [s]."""
        try:
            if duration > 0:
                libsumo.vehicle.slowDown(vid, speed, duration)
            else:
                libsumo.vehicle.setSpeed(vid, speed)
        except Exception as e:
            raise SimulationError(f"cannot set the speed of {vid}: {_one_line(e)}") from None

    def change_lane(self, vid: str, lane_index: int, duration: float = 3.0) -> None:
        """Ask a SUMO vehicle to change to ``lane_index`` (a staged cut-in) and hold it there."""
        try:
            libsumo.vehicle.setLaneChangeMode(vid, 0)
            libsumo.vehicle.changeLane(vid, lane_index, duration)
        except Exception as e:
            raise SimulationError(f"cannot change the lane of {vid}: {_one_line(e)}") from None

    def keep_lane(self, vid: str) -> None:
        """Forbid a SUMO vehicle's own lane changes (staged following situations)."""
        try:
            libsumo.vehicle.setLaneChangeMode(vid, 0)
        except Exception as e:
            raise SimulationError(f"cannot fix the lane of {vid}: {_one_line(e)}") from None

    def add_vehicle(self, vid: str, route_edges: list[str], vtype: str = "DEFAULT_VEHTYPE",
                    depart_lane: str = "best", depart_pos: str = "base", depart_speed: str = "0") -> None:
        """Insert a plain SUMO vehicle now (for staged situations in scenarios and tests);
        ``vtype`` is resolved by :meth:`resolve_vtype`."""
        try:
            libsumo.route.add(f"{vid}_route", list(route_edges))
            libsumo.vehicle.add(vid, f"{vid}_route", typeID=self.resolve_vtype(vtype),
                                depart="now", departLane=depart_lane, departPos=depart_pos,
                                departSpeed=depart_speed)
        except Exception as e:
            raise SimulationError(f"cannot insert {vid}: {_one_line(e)}") from None

    # --- stepping -------------------------------------------------------------------------------

    def step(self, observe: bool = True) -> WorldState | None:
        """Advance one step (``dt`` seconds) and return the new world state.

        ``observe=False`` (warm-up before the ego is inserted) only keeps the departure /
        arrival bookkeeping: no state read-out, no collision check; it returns ``None``.
        """
        ego = self._ego
        t_now = self.time
        if ego is not None and ego.mode == "external" and ego.tracker is not None and ego.inserted:
            s = ego.tracker.step(t_now, self.dt)
            length = self._static[ego.id].length
            fx, fy = centre_to_front_bumper(s.x, s.y, s.heading, length)
            libsumo.vehicle.moveToXY(ego.id, "", -1, float(fx), float(fy),
                                     float(heading_to_sumo_angle(s.heading)), 2)
            libsumo.vehicle.setSpeed(ego.id, s.speed)
        try:
            libsumo.simulationStep()
        except Exception as e:
            raise SimulationError(f"SUMO failed at t={self.time:.1f} s: {_one_line(e)}") from None
        self._step += 1
        if not observe:
            self._track_departures()
            self.state = None
            return None
        self.state = self._read_state()
        return self.state

    def _track_departures(self) -> None:
        sim = libsumo.simulation.getSubscriptionResults()
        for vid in sim.get(libsumo.VAR_ARRIVED_VEHICLES_IDS, ()):
            self._order.pop(vid, None)
            self._static.pop(vid, None)
        for vid in sim.get(libsumo.VAR_DEPARTED_VEHICLES_IDS, ()):
            libsumo.vehicle.subscribe(vid, list(_VEH_VARS))
            self._static[vid] = _Static(libsumo.vehicle.getTypeID(vid), libsumo.vehicle.getVehicleClass(vid),
                                        libsumo.vehicle.getLength(vid), libsumo.vehicle.getWidth(vid),
                                        libsumo.vehicle.getHeight(vid))
            self._order[vid] = None
            self.vehicle_routes[vid] = tuple(libsumo.vehicle.getRoute(vid))

    def _read_state(self) -> WorldState:
        self._track_departures()
        res = libsumo.vehicle.getAllSubscriptionResults()
        ids = [v for v in self._order if v in res]
        n = len(ids)
        P, A, S, ACC, L = _VEH_VARS
        rows = [res[v] for v in ids]
        pos = np.array([r[P] for r in rows], dtype=np.float64).reshape(n, 2)
        angle = np.fromiter((r[A] for r in rows), np.float64, n)
        speed = np.fromiter((r[S] for r in rows), np.float64, n)
        accel = np.fromiter((r[ACC] for r in rows), np.float64, n)
        lane = np.array([r[L] for r in rows] + [None], dtype=object)[:n]
        same = ids == self._prev_ids  # the common case: nobody departed or arrived
        if not same:
            stat = [self._static[v] for v in ids]
            self._static_arrays = (
                np.fromiter((st.length for st in stat), np.float64, n),
                np.fromiter((st.width for st in stat), np.float64, n),
                np.fromiter((st.height for st in stat), np.float64, n),
                np.array([st.vtype for st in stat] + [None], dtype=object)[:n],
                np.array([st.vclass for st in stat] + [None], dtype=object)[:n])
        length, width, height, vtype, vclass = (a.copy() for a in self._static_arrays)
        heading = sumo_angle_to_heading(angle) if n else np.zeros(0)
        half = 0.5 * length
        x = pos[:, 0] - half * np.cos(heading)
        y = pos[:, 1] - half * np.sin(heading)
        if same:
            prev = self._prev_heading_arr
        else:  # match last step's headings by id (a new vehicle has yaw rate 0)
            last = dict(zip(self._prev_ids or (), self._prev_heading_arr.tolist()))
            prev = np.array([last.get(v, h) for v, h in zip(ids, heading.tolist())]) if n else np.zeros(0)
        yaw_rate = wrap_angle(heading - prev) / self.dt if n else np.zeros(0)
        self._prev_heading_arr = heading.copy()
        self._prev_ids = ids
        idx = {v: i for i, v in enumerate(ids)}
        ego_state, ego_index = None, -1
        ego = self._ego
        if ego is not None and ego.id in idx:
            ego_index = idx[ego.id]
            if not ego.inserted:
                ego.inserted = True
                if ego.mode == "external":  # external from the start: the tracker starts here
                    self._start_tracker(ego, float(x[ego_index]), float(y[ego_index]),
                                        float(heading[ego_index]), float(speed[ego_index]), 0.0)
            if ego.mode == "external" and ego.tracker is not None:
                # the commanded pose is the ego's truth; SUMO placed it there
                ts = ego.tracker.state
                x[ego_index], y[ego_index], heading[ego_index] = ts.x, ts.y, ts.heading
                speed[ego_index], accel[ego_index] = ts.speed, ts.accel
                yaw_rate[ego_index] = ego.tracker.yaw_rate
                curv = ego.tracker.curvature
                edge = lane[ego_index].rsplit("_", 1)[0]
                if edge and not edge.startswith(":") and edge in ego.route_edges[ego.route_index:]:
                    ego.route_index = ego.route_edges.index(edge, ego.route_index)
            else:
                v = float(speed[ego_index])
                curv = float(yaw_rate[ego_index] / v) if v > 0.5 else 0.0
                ri = res[ego.id].get(libsumo.VAR_ROUTE_INDEX)
                if ri is not None and ri >= 0:
                    ego.route_index = int(ri)
            ego_state = EgoState(ego.id, float(x[ego_index]), float(y[ego_index]),
                                 float(heading[ego_index]), float(speed[ego_index]),
                                 float(accel[ego_index]), float(yaw_rate[ego_index]), curv,
                                 float(length[ego_index]), float(width[ego_index]),
                                 str(lane[ego_index]), ego.route_edges, ego.route_index, ego.mode)
        actors = Actors(np.array(ids, dtype=object), vtype, vclass, x, y, heading, length, width,
                        height, speed, accel, yaw_rate, lane)
        collisions = self._collisions(actors)
        return WorldState(self._step, self.time, actors, self._signals(), ego_state, ego_index,
                          collisions)

    def _signals(self) -> tuple[SignalLink, ...]:
        out: list[SignalLink] = []
        res = libsumo.trafficlight.getAllSubscriptionResults()
        for tls in self._tls_ids:
            state = res.get(tls, {}).get(libsumo.TL_RED_YELLOW_GREEN_STATE, "")
            cached = self._signal_cache.get(tls)
            if cached is None or cached[0] != state:
                links = tuple(SignalLink(tls, idx, i, o, v, state[idx] if idx < len(state) else "o")
                              for idx, i, o, v in self._tls_links[tls])
                cached = (state, links)
                self._signal_cache[tls] = cached
            out.extend(cached[1])
        return tuple(out)

    def _collisions(self, actors: Actors) -> tuple[Collision, ...]:
        if len(actors) < 2:
            self._colliding = set()
            return ()
        pairs = pairwise_overlaps(actors.boxes(), self.cfg.collision_margin)
        t = self.time
        now: set[tuple[str, str]] = set()
        out = []
        for i, j in pairs:
            a, b = sorted((str(actors.ids[i]), str(actors.ids[j])))
            now.add((a, b))
            c = Collision(t, a, b)
            out.append(c)
            if (a, b) not in self._colliding:
                self.collision_events.append(c)
        self._colliding = now
        return tuple(out)


def _one_line(e: BaseException) -> str:
    msg = " ".join(str(e).split())
    return msg or type(e).__name__



def bare_stepping(inputs: SumoInputs, seed: int, cfg: SimConfig, warmup_steps: int,
                  steps: int) -> tuple[float, float]:
    """The benchmark's baseline: bare ``libsumo.simulationStep()`` with the same subscriptions as
    a :class:`Session` (each departing vehicle subscribed to the same variables, results fetched
    once per step) but no state assembly and no collision check.

    Returns (wall seconds for ``steps`` steps after ``warmup_steps``, mean vehicle count).
    """
    import time as _time

    libsumo.start(sumo_args(inputs, seed, cfg))
    try:
        libsumo.simulation.subscribe(list(_SIM_VARS))
        for tls in libsumo.trafficlight.getIDList():
            libsumo.trafficlight.subscribe(tls, [libsumo.TL_RED_YELLOW_GREEN_STATE])

        def one() -> int:
            libsumo.simulationStep()
            for vid in libsumo.simulation.getSubscriptionResults().get(libsumo.VAR_DEPARTED_VEHICLES_IDS, ()):
                libsumo.vehicle.subscribe(vid, list(_VEH_VARS))
            libsumo.trafficlight.getAllSubscriptionResults()
            return len(libsumo.vehicle.getAllSubscriptionResults())

        for _ in range(warmup_steps):
            one()
        counts = 0
        t0 = _time.perf_counter()
        for _ in range(steps):
            counts += one()
        return _time.perf_counter() - t0, counts / max(steps, 1)
    finally:
        libsumo.close()
