"""The simulation session: the libsumo boundary.

A :class:`Session` starts SUMO headless (step 0.1 s, an explicit seed, continuous lane changes,
teleports off, SUMO's own collision handling off — the testbed detects collisions itself from
oriented-box overlap), and each :meth:`Session.step` returns a typed
:class:`~nmp_sumo.sim.state.WorldState` read with subscriptions: one ``getAllSubscriptionResults``
per step, never a per-vehicle getter loop (static attributes — type, class, size — are read once
when a vehicle departs).

This is the only module that imports libsumo.  A session is composed of helpers that work
through the libsumo handle it gives them, one job each:

- :mod:`nmp_sumo.sim.routing`: the net through SUMO's router, and the random-route policy;
- :mod:`nmp_sumo.sim.signals`: the traffic lights' controlled links, states and phases;
- :mod:`nmp_sumo.sim.ego`: the ego's insertion, its two modes and its tracker;
- :mod:`nmp_sumo.sim.staging`: SUMO's own vehicles staged by scenarios and tests;
- :mod:`nmp_sumo.sim.readout`: each step's vehicles as arrays, and the collision events.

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

from nmp_sumo.config import DEFAULT_PRESET, TimeConfig, get_preset
from nmp_sumo.sim import routing, signals, staging
from nmp_sumo.sim.ego import Ego, check_mode
from nmp_sumo.sim.failure import SimulationError, one_line
from nmp_sumo.sim.readout import CollisionEvents, VehicleReadout, simulation_variables, vehicle_variables
from nmp_sumo.sim.signals import Signals
from nmp_sumo.sim.staging import BUNDLED_VTYPE_PREFIX, EGO_VTYPE, MIX_VTYPE
from nmp_sumo.sim.state import WorldState
from nmp_sumo.sim.tracker import TrackerConfig, Trajectory

import libsumo  # noqa: E402  (only this module imports it)

# the names that callers import from the session module
__all__ = ["BUNDLED_VTYPE_PREFIX", "EGO_VTYPE", "MIX_VTYPE", "Session", "SimConfig",
           "SimulationError", "SumoInputs", "bare_stepping", "sumo_args"]

_VEH_VARS = vehicle_variables(libsumo)
_SIM_VARS = simulation_variables(libsumo)


@dataclass(frozen=True)
class SimConfig:
    """How SUMO is started.  The step length is the preset's ``TimeConfig.sim_dt``: build one with
    :meth:`for_time` (the default is the default preset's)."""

    step_length: float = get_preset(DEFAULT_PRESET).time.sim_dt  # [s] = TimeConfig.sim_dt
    lanechange_duration: float = 3.0  # [s] continuous lane changes (0 would make them jumps)
    time_to_teleport: float = -1.0  # [s] -1: never teleport (teleports hide crashes)
    collision_margin: float = 0.0  # [m] boxes must overlap by more than this to count
    extra_args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.step_length > 0:
            raise ValueError(f"step_length: must be > 0 [s], got {self.step_length}")
        if self.lanechange_duration < 0:
            raise ValueError(f"lanechange_duration: must be >= 0 [s], got {self.lanechange_duration}")

    @classmethod
    def for_time(cls, time: TimeConfig, **fields) -> "SimConfig":
        """A SimConfig that steps SUMO at ``time.sim_dt`` (``fields``: the other settings)."""
        return cls(step_length=time.sim_dt, **fields)

    def check_time(self, time: TimeConfig) -> None:
        """``ValueError`` naming both fields when ``step_length`` is not ``time.sim_dt``."""
        if abs(self.step_length - time.sim_dt) > 1e-9:
            raise ValueError(f"step_length: {self.step_length:g} s differs from the preset's "
                             f"time.sim_dt = {time.sim_dt:g} s (the preset owns the rates)")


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
            raise SimulationError(f"SUMO could not start: {one_line(e)}") from None
        self._open = True
        self._ego: Ego | None = None
        self._step = 0
        self.dt = float(libsumo.simulation.getDeltaT())
        self._vehicles = VehicleReadout(libsumo, self.dt)
        libsumo.simulation.subscribe(list(_SIM_VARS))
        self._signals = Signals(libsumo)
        self._routes = routing.RouteNet(libsumo, self._signals.links)
        self._collisions = CollisionEvents(self.cfg.collision_margin)
        self.collision_events = self._collisions.events  # every collision, once, when it began
        self.vehicle_routes = self._vehicles.vehicle_routes  # every departed vehicle's route edges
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

    def min_expected_vehicles(self) -> int:
        """Vehicles running or still to be inserted (0: the demand is exhausted)."""
        return int(libsumo.simulation.getMinExpectedNumber())

    def running_vehicles(self) -> int:
        """Vehicles in the net now (departed, not arrived)."""
        return int(libsumo.vehicle.getIDCount())

    # --- stepping -------------------------------------------------------------------------------

    def step(self, observe: bool = True) -> WorldState | None:
        """Advance one step (``dt`` seconds) and return the new world state.

        ``observe=False`` (warm-up before the ego is inserted) only keeps the departure /
        arrival bookkeeping: no state read-out, no collision check; it returns ``None``.
        """
        ego = self._ego
        t_now = self.time
        if ego is not None and ego.tracking:
            ego.push_pose(t_now, self.dt, self._vehicles.length_of(ego.id))
        try:
            libsumo.simulationStep()
        except Exception as e:
            raise SimulationError(f"SUMO failed at t={self.time:.1f} s: {one_line(e)}") from None
        self._step += 1
        if not observe:
            self._vehicles.track_departures()
            self.state = None
            return None
        actors, subscriptions = self._vehicles.read()
        ego_state, ego_index = (None, -1) if ego is None else ego.observe(actors, subscriptions)
        collisions = self._collisions.update(actors, self.time)
        self.state = WorldState(self._step, self.time, actors, self._signals.read(), ego_state,
                                ego_index, collisions)
        return self.state

    # --- the net through SUMO's own router (nmp_sumo.sim.routing) -------------------------------

    def drivable_edges(self, vclass: str = "passenger") -> list[str]:
        """Non-internal edges with at least one lane that ``vclass`` may use, sorted."""
        return self._routes.drivable_edges(vclass)

    def find_route(self, from_edge: str, to_edge: str, vtype: str = "") -> tuple[str, ...]:
        """SUMO's fastest route between two edges (empty when there is none)."""
        return routing.find_route(libsumo, from_edge, to_edge, vtype)

    def route_length(self, edges: tuple[str, ...] | list[str]) -> float:
        """Length [m] of a route along its edges' first lanes (internal lanes excluded)."""
        return self._routes.route_length(edges)

    def route_time(self, edges: tuple[str, ...] | list[str]) -> float:
        """Time [s] to drive a route at its speed limits (first lanes, junctions excluded)."""
        return self._routes.route_time(edges)

    def is_turnaround(self, a: str, b: str) -> bool:
        """Whether driving from edge ``a`` onto ``b`` turns around (see
        :meth:`~nmp_sumo.sim.routing.RouteNet.is_turnaround`)."""
        return self._routes.is_turnaround(a, b)

    def junction_kind(self, a: str, b: str) -> str:
        """``traffic_light``, ``priority`` or ``''``: what the ego crosses going from edge ``a``
        onto ``b`` (see :meth:`~nmp_sumo.sim.routing.RouteNet.junction_kind`)."""
        return self._routes.junction_kind(a, b)

    def route_junctions(self, edges: tuple[str, ...] | list[str],
                        within: float = float("inf")) -> list[tuple[str, str]]:
        """The signalised and priority junctions a route crosses: [(junction id, kind)], in
        order, those reached within ``within`` [s] at the speed limits."""
        return self._routes.route_junctions(edges, within)

    def ends_in_dead_end(self, edges: tuple[str, ...] | list[str]) -> bool:
        """Whether the route's last edge leads on only by turning around (a cul-de-sac)."""
        return self._routes.ends_in_dead_end(edges)

    def random_route(self, rng: np.random.Generator, min_length: float = 300.0,
                     tries: int = 200, duration: float | None = None) -> tuple[str, ...]:
        """A random drivable route for the ego (seeded by ``rng``), of at least ``min_length``
        [m] and ``duration`` [s] at the speed limits, through a signalised or priority junction
        where the net has one: :func:`nmp_sumo.sim.routing.random_route` for the type
        :meth:`add_ego` resolves."""
        return routing.random_route(self._routes, rng, self.resolve_vtype("ego"), min_length,
                                    tries, duration)

    # --- traffic lights (nmp_sumo.sim.signals) --------------------------------------------------

    @property
    def tls_ids(self) -> tuple[str, ...]:
        return self._signals.ids

    @property
    def tls_links(self) -> dict[str, list[tuple[int, str, str, str]]]:
        """{tls id: [(link index, incoming lane, outgoing lane, via lane), ...]} (static)."""
        return {k: list(v) for k, v in self._signals.links.items()}

    def next_signal(self, vid: str) -> tuple[str, int, float, str] | None:
        """The next traffic light on ``vid``'s route: (tls id, link index, distance [m], state)."""
        return signals.next_signal(libsumo, vid)

    def signal_phases(self, tls: str) -> list[tuple[str, float]]:
        """The active program's phases: (state string, duration [s])."""
        return self._signals.phases(tls)

    def set_signal_phase(self, tls: str, phase_index: int) -> None:
        """Jump ``tls`` to ``phase_index`` of its program (the cycle continues from there)."""
        self._signals.set_phase(tls, phase_index)

    def set_signal_phase_duration(self, tls: str, duration: float) -> None:
        """Hold ``tls``'s current phase for ``duration`` [s] from now (then the cycle goes on)."""
        try:
            libsumo.trafficlight.setPhaseDuration(tls, float(duration))
        except Exception as e:
            raise SimulationError(f"cannot hold the phase of {tls}: {one_line(e)}") from None

    # --- lanes ----------------------------------------------------------------------------------

    def lane_length(self, lane: str) -> float:
        """[m] the length of ``lane``."""
        try:
            return float(libsumo.lane.getLength(lane))
        except Exception as e:
            raise SimulationError(f"cannot read the length of lane {lane}: {one_line(e)}") from None

    def lane_vehicles(self, lane: str) -> tuple[str, ...]:
        """The vehicles on ``lane`` after the last step."""
        try:
            return tuple(libsumo.lane.getLastStepVehicleIDs(lane))
        except Exception as e:
            raise SimulationError(f"cannot read the vehicles of lane {lane}: {one_line(e)}") from None

    def lane_position(self, vid: str) -> float:
        """[m] ``vid``'s front bumper along its current lane."""
        return staging.lane_position(libsumo, vid)

    def to_lane_end(self, vid: str, lane: str) -> float:
        """[m] from a vehicle's front bumper to the end of ``lane``, the lane it is on."""
        return self.lane_length(lane) - self.lane_position(vid)

    # --- the ego (nmp_sumo.sim.ego) -------------------------------------------------------------

    def add_ego(self, route_edges: list[str] | tuple[str, ...], mode: str = "human",
                ego_id: str = "ego", vtype: str = "ego", depart_lane: str = "best",
                depart_pos: str = "base", depart_speed: str = "max") -> None:
        """Insert the ego now on ``route_edges`` (it appears in the state after the next step);
        ``vtype`` is resolved by :meth:`resolve_vtype`: by default a type ``ego`` of the loaded
        files, else the bundled ``nmp_ego``."""
        check_mode(mode)
        if self._ego is not None:
            raise RuntimeError("the ego was added already")
        route_edges = tuple(route_edges)
        self._ego = Ego.insert(libsumo, self.tracker_cfg, route_edges, mode, ego_id,
                               self.resolve_vtype(vtype), depart_lane, depart_pos, depart_speed)

    def set_ego_mode(self, mode: str) -> None:
        """Switch the inserted ego to ``external`` (the tracker starts from its current state) or
        back to ``human``."""
        self._require_ego().set_mode(mode, self.state)

    def command_ego(self, trajectory: Trajectory | None) -> None:
        """External mode: track ``trajectory`` (world frame, absolute times) from now on;
        ``None`` brakes to a stop."""
        self._require_ego().command(trajectory)

    def _require_ego(self) -> Ego:
        if self._ego is None:
            raise RuntimeError("no ego: call add_ego first")
        return self._ego

    # --- other vehicles (nmp_sumo.sim.staging) --------------------------------------------------

    def resolve_vtype(self, vtype: str) -> str:
        """The loaded type for ``vtype``: itself when a loaded file defines it (a user's type
        wins), else the bundled ``nmp_`` type of that name, else ``DEFAULT_VEHTYPE``."""
        return staging.resolve_vtype(libsumo, vtype)

    def add_vehicle(self, vid: str, route_edges: list[str], vtype: str = "DEFAULT_VEHTYPE",
                    depart_lane: str = "best", depart_pos: str = "base", depart_speed: str = "0") -> None:
        """Insert a plain SUMO vehicle now (for staged situations in scenarios and tests);
        ``vtype`` is resolved by :meth:`resolve_vtype`."""
        staging.add_vehicle(libsumo, vid, route_edges, self.resolve_vtype(vtype), depart_lane,
                            depart_pos, depart_speed)

    def set_actor_speed(self, vid: str, speed: float, duration: float = 0.0) -> None:
        """Force a SUMO vehicle's speed [m/s] (``-1`` gives it back to its driver model);
        with ``duration`` > 0 it reaches the speed smoothly over that time [s]."""
        staging.set_speed(libsumo, vid, speed, duration)

    def change_lane(self, vid: str, lane_index: int, duration: float = 3.0) -> None:
        """Ask a SUMO vehicle to change to ``lane_index`` (a staged cut-in) and hold it there."""
        staging.change_lane(libsumo, vid, lane_index, duration)

    def keep_lane(self, vid: str) -> None:
        """Forbid a SUMO vehicle's own lane changes (staged following situations)."""
        staging.keep_lane(libsumo, vid)

    def set_speed_mode(self, vid: str, mode: int) -> None:
        """Set a SUMO vehicle's speed mode bits (``vehicle.setSpeedMode``: 0 safe speed, 1 maximum
        acceleration, 2 maximum deceleration, 3 right of way, 4 brake for a red light, 5
        disregard right of way within junctions (inverted); SUMO's default is 31).  Only for a
        vehicle already in the net: a mode set before its insertion does not hold."""
        staging.set_speed_mode(libsumo, vid, mode)

    def remove_vehicle(self, vid: str) -> None:
        """Take a SUMO vehicle out of the simulation now (a staged stream replaces the demand)."""
        staging.remove(libsumo, vid)

    def is_stopped(self, vid: str) -> bool:
        """The vehicle stands at a stop of its own, not in traffic (:func:`staging.is_stopped`)."""
        return staging.is_stopped(libsumo, vid)

    def odometer(self, vid: str) -> float | None:
        """[m] the distance the vehicle has driven since its insertion; None once SUMO no longer
        has it (:func:`staging.odometer`)."""
        return staging.odometer(libsumo, vid)

    def stop_vehicle(self, vid: str, edge: str, pos: float, lane_index: int, duration: float,
                     parking: bool = False) -> None:
        """Stop a SUMO vehicle on ``edge``'s lane ``lane_index`` at ``pos`` [m] for ``duration``
        [s]; ``parking``: it parks beside the road, off the lane (a parked truck)."""
        staging.stop(libsumo, vid, edge, pos, lane_index, duration, parking)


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
