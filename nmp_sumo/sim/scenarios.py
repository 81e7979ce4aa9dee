"""Scenarios: a net, its demand, the ego's spawn and route, a time limit and what counts as success.

Shipped scenarios live in :data:`SCENARIOS` (the real-city ones, :data:`REAL_CITY`, run their
own ``.sumocfg`` with a seeded random ego route); any other SUMO net is resolved by
:func:`spec_for_net` (``--net FILE [--routes FILE]``: random demand from the wheel's
``randomTrips.py`` when no routes are given, and a random valid ego route) or
:func:`spec_for_sumocfg` (``--sumocfg FILE``: the demand, signal programs and vehicle types it
names, plus a random valid ego route).  Everything is deterministic per seed.

A user's scenario runs in its own time window (:mod:`nmp_sumo.sim.window`): from the
``.sumocfg``'s begin or the demand's first departure, with the ego departing once the net has
filled.  The bundled vehicle types are added under ``nmp_`` names beside the user's own.

How long an episode may run is one of two rules.  ``fixed`` (the default, and what dataset
generation uses): ``duration`` [s] after the ego departs.  ``route`` (the closed loop's default,
:class:`TimeLimits`): a limit that follows from the ego's route as CARLA's leaderboard derives
its route timeout, and an episode that also ends when the ego is blocked.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from dataclasses import dataclass, field, replace
from pathlib import Path

from nmp_sumo.errors import UserError
from nmp_sumo.sim.hard import BLOCKER, CUT_IN, DENSE_LEFT, DILEMMA, HIDDEN, RED_RUNNER, HardEvent
from nmp_sumo.sim.nets import BundledNet, check_sumo_file, get_net, nets_root, sumocfg_inputs
from nmp_sumo.sim.session import MIX_VTYPE, SumoInputs
from nmp_sumo.sim.window import TimeWindow, WarmupConfig, routes_window, sumocfg_window


@dataclass(frozen=True)
class Success:
    """What counts as success for an episode."""

    min_route_completion: float = 0.9  # fraction of the ego's route driven
    max_ego_collisions: int = 0  # collisions involving the ego
    no_red_light: bool = True  # the ego never crosses a stop line on red

    def describe(self) -> str:
        parts = [f"route completion >= {self.min_route_completion:.0%}"]
        parts.append("no collision" if self.max_ego_collisions == 0 else
                     f"<= {self.max_ego_collisions} collisions")
        if self.no_red_light:
            parts.append("no red-light violation")
        return ", ".join(parts)


@dataclass(frozen=True)
class TimeLimits:
    """The ``route`` time rule: an episode's limit follows from its route, and a blocked ego ends it.

    ``limit = startup + route_length / min_avg_speed + sum(signal waits) + priority_wait x
    (priority junctions)`` [s], with

    - ``route_length`` [m]: the ego route's edges in the net (their first lanes, junction-internal
      lanes excluded; for a random-route scenario the route drawn for the seed);
    - ``min_avg_speed`` 2.5 m/s: CARLA leaderboard 1.0's route timeout gives 0.4 s per metre of
      route (``SECONDS_GIVEN_PER_METERS``), about a quarter of a 36-50 km/h urban limit: it
      leaves room for queues and stop-and-go without waiting on a planner that crawls;
    - a signal wait per signalised junction on the route: the time in one cycle of its active
      programme during which the ego's connection is not green (every phase whose character
      for that link is not ``g`` / ``G``; the longest over the route's lanes of that
      connection): a driver arriving just as its light turns red waits this long;
    - ``priority_wait`` 10 s per unsignalised priority junction on the route: a stated allowance
      for waiting for a gap in the priority stream (SUMO has no programme to read it from);
    - ``startup`` 10 s: the ego's insertion and start from rest (CARLA adds 8 s,
      ``INITIAL_SECONDS_DELAY``; the closed loop also lets the SUMO driver drive the first second).

    A blocked ego, as CARLA's ``AgentBlockedTest`` (below 0.1 m/s for 60 s in leaderboard 2.0),
    ends the episode: the ego has stood (speed < ``blocked_speed``) for ``blocked_after`` [s]
    in a row without a reason to wait.  A reason to wait (:func:`nmp_sumo.sim.episode.wait_reason`)
    restarts the count: a vehicle stands within ``leader_gap`` ahead of it in its path, its next
    signal within ``signal_range`` shows anything but green, or, within ``cross_range`` of the end
    of its lane, a vehicle moving across or against its heading is within ``cross_range`` (it
    yields for a gap).  A vehicle ahead that is an obstacle to pass, not traffic to queue behind,
    leaves the ego no reason at all, whatever the light shows: one parked at a SUMO stop of its
    own (a blocker or a broken-down car), or one stuck for good, which has driven less than
    ``stuck_distance`` in ``stuck_after`` [s] (:class:`nmp_sumo.sim.episode.StuckWatch`; longer
    than a red of the bundled signal programmes, cycles of 80-90 s, and than the longest
    minor-road time loss measured at priority_junction, 150 s, sumo_nets/README.md; shorter than
    a car and its gap, so a queue that moves up one place is not stuck).  A SUMO driver that
    cannot make the lane change its route needs creeps to its lane's end and stands there: it is
    stuck.  So a correct wait at a red light, in a queue or for a gap never counts as blocked; an
    ego that stands on an empty road, in front of nobody, behind a parked car, or behind a car
    stuck for good at a signal, does.
    """

    min_avg_speed: float = 2.5  # [m/s]
    startup: float = 10.0  # [s]
    priority_wait: float = 10.0  # [s] per unsignalised priority junction on the route
    blocked_after: float = 60.0  # [s] standing without a reason to wait
    blocked_speed: float = 0.1  # [m/s] below this the ego stands
    stuck_after: float = 180.0  # [s] a leader that drives less than stuck_distance in this long is stuck
    stuck_distance: float = 5.0  # [m]
    signal_range: float = 80.0  # [m] a non-green next signal this close is a reason to wait
    leader_gap: float = 15.0  # [m] box centre to box centre: a vehicle this close ahead is a leader
    path_half_width: float = 2.0  # [m] lateral half-width of the path ahead for a leader
    cross_range: float = 30.0  # [m] crossing or oncoming traffic this close is a reason to wait
    cross_speed: float = 1.0  # [m/s] a vehicle at least this fast is moving
    cross_angle: float = 0.52  # [rad] heading difference from which a vehicle crosses (30 deg)

    def __post_init__(self) -> None:
        for name in ("min_avg_speed", "blocked_after", "blocked_speed", "stuck_after", "stuck_distance",
                     "signal_range", "leader_gap", "path_half_width", "cross_range", "cross_speed",
                     "cross_angle"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0, got {getattr(self, name)}")
        for name in ("startup", "priority_wait"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: must be >= 0 [s], got {getattr(self, name)}")

    def limit(self, route_length: float, signal_waits: list[float] | tuple[float, ...],
              priority_junctions: int) -> float:
        """The episode's limit [s] for a route of ``route_length`` [m] with these signal waits [s]
        and this many priority junctions."""
        return (self.startup + route_length / self.min_avg_speed + float(sum(signal_waits))
                + self.priority_wait * priority_junctions)


# the time rules an episode can run under (``EpisodeSpec.time_rule``)
FIXED, ROUTE = "fixed", "route"


@dataclass(frozen=True)
class Scenario:
    """A shipped scenario on a bundled net."""

    name: str
    tests: str  # one line: what it tests
    net: str  # bundled net name (sumo_nets/catalog.json)
    ego_routes: tuple[str, ...]  # catalog route names, the seed picks one; () a random route
    duration: float  # [s] simulated after the ego departs under the fixed time rule
    signal: str = ""  # '' | 'red_on_arrival'' | 'permissive_on_arrival': staged signal timing
    cut_in_after: float | None = None  # [s] after departure: a neighbour cuts in ahead of the ego
    success: Success = field(default_factory=Success)
    hard: HardEvent | None = None  # a staged hard event (:mod:`nmp_sumo.sim.hard`)
    # the ego's edges instead of its catalog route's (departure time, lane and position kept)
    route_edges: tuple[str, ...] = ()
    depart_time: float | None = None  # [s] the ego's insertion instead of its catalog route's


# the hard scenarios share one approach: eastbound on the arterial through its first signal, J1
# (WJ1 234 m, its 45 m bay, J1J2 225 m) after 60 s of traffic, so each episode is short
_HARD_ROUTE = ("WJ1", "WJ1.bay", "J1J2")
_HARD_DEPART = 60.0  # [s]

SCENARIOS: dict[str, Scenario] = {s.name: s for s in (
    Scenario("traffic_light", "approach a red light, stop at the line, go on green",
             "grid_town", ("traffic_light",), duration=100.0, signal="red_on_arrival"),
    Scenario("unprotected_left", "turn left on a permissive green, yielding to oncoming traffic",
             "unprotected_left", ("left_turn",), duration=60.0, signal="permissive_on_arrival"),
    Scenario("priority_yield", "minor road yields to cross traffic at an unsignalised junction",
             "priority_junction", ("minor_to_major",), duration=60.0),
    Scenario("car_following", "dense queue with stop-and-go and a cut-in ahead of the ego",
             "arterial", ("queue",), duration=60.0, cut_in_after=6.0),
    Scenario("town", "random routes through dense grid-town traffic with signals and turns",
             "grid_town", ("town_eastbound_turns", "town_northbound_turns", "town_westbound_turns",
                           "town_southbound_turns"), duration=90.0,
             success=Success(min_route_completion=0.6)),
    # real cities (sumo_nets/real/): each runs its own .sumocfg (window, demand, signal plans,
    # types); the seed draws an ego route that crosses a signalised or priority junction
    Scenario("real_bologna", "real city centre (Bologna): real signal plans, buses and bus lanes, "
             "a random route through signalised or priority junctions", "bologna_acosta", (),
             duration=60.0, success=Success(min_route_completion=0.5)),
    Scenario("real_hamburg", "real multi-lane arterials (Hamburg test field, half demand): a random "
             "route through signalised or priority junctions", "hamburg_tavf", (),
             duration=60.0, success=Success(min_route_completion=0.5)),
    Scenario("real_bangalore", "real LEFT-hand traffic (Bengaluru): a random route through "
             "signalised or priority junctions", "bangalore_krcircle", (),
             duration=60.0, success=Success(min_route_completion=0.5)),
    # the hard suite: staged events where a rule-based planner is not at the ceiling
    Scenario("hard_red_runner", "a car from the cross street runs its red across the ego's green "
             "path at J1 (on the junction 1.5 s before the ego reaches its line)", "arterial",
             ("corridor",), duration=60.0, route_edges=_HARD_ROUTE, depart_time=_HARD_DEPART,
             hard=HardEvent(RED_RUNNER, runner_routes=(("N1J1", "J1S1"), ("S1J1", "J1N1")))),
    Scenario("hard_blocker", "a car stands in the ego's lane 110 m ahead for the whole episode: "
             "change lanes around it on the two-lane approach", "arterial", ("corridor",),
             duration=60.0, route_edges=_HARD_ROUTE, depart_time=_HARD_DEPART, hard=HardEvent(BLOCKER)),
    Scenario("hard_cut_in", "the neighbour 8 m ahead in the next lane (bumper gap, near the ego's "
             "speed, the ego at 8 m/s or more) cuts in, then brakes to 60 % of its speed over 2 s", "arterial", ("corridor",), duration=60.0,
             route_edges=_HARD_ROUTE, depart_time=_HARD_DEPART, hard=HardEvent(CUT_IN, gap_tolerance=1.0, speed_tolerance=3.0)),
    Scenario("hard_dilemma", "the ego's green turns yellow 2.75 s before its stop line at its speed "
             "(the dilemma zone): stop or clear the line before red", "arterial", ("corridor",),
             duration=60.0, route_edges=_HARD_ROUTE, depart_time=_HARD_DEPART, hard=HardEvent(DILEMMA)),
    Scenario("hard_hidden", "a row of trucks parked at the corner of the unsignalised junction hides the "
             "priority road's traffic from the left until the ego is a few metres from its line; a "
             "priority car comes as the ego arrives first at its line (the demand's cars ahead of it "
             "are taken out; seeded timing): yield to it before turning left",
             "priority_junction", ("minor_to_major",), duration=60.0,
             depart_time=45.0, hard=HardEvent(HIDDEN, truck_edge="CS", hidden_route=("WC", "CE"))),
    Scenario("hard_dense_left", "an unprotected left turn on a permissive green across a dense "
             "oncoming stream: seeded gaps, most of 1.6-3 s, about one in four of 9-12 s",
             "unprotected_left", ("left_turn",), duration=60.0, depart_time=60.0,
             hard=HardEvent(DENSE_LEFT, stream_route=("NC", "NC.bay", "CS"), green_for=60.0)),
)}

# the real-city scenarios, one per bundled city (the ``real_city`` suite of ``drive``)
REAL_CITY: tuple[str, ...] = ("real_bologna", "real_hamburg", "real_bangalore")
# the hard scenarios (the ``hard`` suite of ``drive``)
HARD: tuple[str, ...] = tuple(n for n, s in SCENARIOS.items() if s.hard is not None)


def get_scenario(name: str) -> Scenario:
    if name not in SCENARIOS:
        raise UserError(f"scenario: unknown scenario {name!r}, expected one of {', '.join(SCENARIOS)}")
    return SCENARIOS[name]


@dataclass(frozen=True)
class EpisodeSpec:
    """Everything one episode needs, resolved to files."""

    name: str  # scenario name, or the net / sumocfg file stem
    inputs: SumoInputs
    ego_route: tuple[str, ...] | None  # None: a random valid route (seeded)
    # [s] when the ego is inserted (simulation time); None: once the net has filled (``warmup``)
    depart_time: float | None
    # [s] simulated after the ego departs under the fixed rule; under the route rule it still
    # sizes the warm-up cap and a random route's draw (at least this long at the speed limits)
    duration: float
    depart_lane: str = "best"
    depart_pos: str = "base"
    signal: str = ""
    cut_in_after: float | None = None
    success: Success = field(default_factory=Success)
    window: TimeWindow = field(default_factory=TimeWindow)  # SUMO starts at window.begin
    warmup: WarmupConfig = field(default_factory=WarmupConfig)  # used when depart_time is None
    # None: the fixed time rule (``duration``); else the route rule (:class:`TimeLimits`)
    limits: TimeLimits | None = None
    hard: HardEvent | None = None  # a staged hard event (:mod:`nmp_sumo.sim.hard`)

    @property
    def time_rule(self) -> str:
        return FIXED if self.limits is None else ROUTE

    def __post_init__(self) -> None:
        if self.inputs.begin != self.window.begin:
            raise ValueError(f"inputs: begin {self.inputs.begin} s differs from the window's "
                             f"{self.window.begin} s")
        if self.depart_time is not None and not self.window.begin <= self.depart_time < self.window.end:
            raise ValueError(f"depart_time: must lie in the window [{self.window.begin}, "
                             f"{self.window.end}) [s], got {self.depart_time}")
        if not self.duration > 0:
            raise ValueError(f"duration: must be > 0 [s], got {self.duration}")

    def describe(self) -> dict:
        return {"name": self.name, "net": str(self.inputs.net or ""),
                "sumocfg": str(self.inputs.sumocfg or ""),
                "routes": [str(p) for p in self.inputs.routes],
                "ego_route": list(self.ego_route) if self.ego_route else None,
                "depart_time": self.depart_time, "duration": self.duration, "signal": self.signal,
                "cut_in_after": self.cut_in_after, **self.window.describe(),
                **({"scale": self.inputs.scale} if self.inputs.scale != 1.0 else {}),
                # only the route rule is named: a fixed-rule log (a dataset's) keeps its bytes
                **({"time_rule": ROUTE} if self.limits is not None else {}),
                **({"hard": self.hard.kind} if self.hard is not None else {})}


def with_route_limits(spec: EpisodeSpec, limits: TimeLimits | None = None) -> EpisodeSpec:
    """``spec`` under the route time rule (``limits``, default :class:`TimeLimits`)."""
    return replace(spec, limits=limits or TimeLimits())


def spec_for_scenario(name: str, seed: int) -> EpisodeSpec:
    """The episode of scenario ``name`` for ``seed`` (the seed picks the ego route among the
    scenario's routes; SUMO's seed varies the traffic), under the fixed time rule
    (:func:`with_route_limits` gives the route rule)."""
    sc = get_scenario(name)
    net = get_net(sc.net)
    if net.sumocfg is not None:
        return _spec_for_bundled_sumocfg(sc, net, seed)
    routes = [net.ego_routes[r] for r in sc.ego_routes if r in net.ego_routes]
    if not routes:
        raise UserError(f"scenario {name}: net {sc.net} has none of the ego routes {list(sc.ego_routes)}")
    r = routes[seed % len(routes)]
    window = routes_window(net.routes)
    return EpisodeSpec(sc.name, SumoInputs(net=net.net, routes=net.routes, additional=net.additional,
                                           begin=window.begin),
                       sc.route_edges or r.edges,
                       r.depart_time if sc.depart_time is None else sc.depart_time, sc.duration, r.depart_lane,
                       r.depart_pos, sc.signal, sc.cut_in_after, sc.success, window, hard=sc.hard)


def bundled_inputs(net: BundledNet) -> SumoInputs:
    """What SUMO loads for bundled net ``net`` from t = 0: its net, demand and additional files,
    or, for a real city, its ``.sumocfg`` (its additional files, then the bundled types) at its
    share of the demand."""
    if net.sumocfg is None:
        return SumoInputs(net=net.net, routes=net.routes, additional=net.additional)
    return SumoInputs(net=net.net, sumocfg=net.sumocfg, additional=net.additional + (vtypes_file(),),
                      scale=net.scale)


def _spec_for_bundled_sumocfg(sc: Scenario, net: BundledNet, seed: int) -> EpisodeSpec:
    """A real-city scenario: its ``.sumocfg`` in its own window (the ego departs once the net has
    filled), ``net.scale`` of its demand, a random ego route per seed.  The net file is named
    beside the configuration (SUMO loads it either way) for the closed loop's map."""
    spec = spec_for_sumocfg(net.sumocfg, seed, sc.duration)
    return replace(spec, name=sc.name, inputs=replace(spec.inputs, net=net.net, scale=net.scale),
                   signal=sc.signal, cut_in_after=sc.cut_in_after, success=sc.success)


def _cache_dir() -> Path:
    d = Path(os.environ.get("NMP_SUMO_CACHE", Path.home() / ".cache" / "nmp_sumo"))
    d.mkdir(parents=True, exist_ok=True)
    return d


def random_demand(net: Path, seed: int, end: float = 3600.0, density: float = 40.0) -> Path:
    """Random trips for ``net`` from the wheel's ``randomTrips.py`` (cached by net hash + seed).

    ``density``: insertions per hour per km of lane.  Uses the bundled vehicle-type mix.
    """
    vtypes = vtypes_file()
    digest = hashlib.sha256(net.read_bytes() + vtypes.read_bytes()).hexdigest()[:16]
    out = _cache_dir() / f"trips_{digest}_{seed}_{int(end)}_{density:g}.rou.xml"
    if out.is_file():
        return out
    import sumo  # the eclipse-sumo wheel: its tools/ ships randomTrips.py

    tool = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
    tmp = out.with_suffix(f".{os.getpid()}.tmp.xml")
    cmd = [sys.executable, str(tool), "-n", str(net), "-o", str(tmp), "--seed", str(seed),
           "-b", "0", "-e", f"{end:g}", "--insertion-density", f"{density:g}",
           "--fringe-factor", "5", "--allow-fringe", "--min-distance", "150", "--validate",
           "--edge-permission", "passenger", "--trip-attributes",
           f'type="{MIX_VTYPE}" departLane="best" departSpeed="max"',
           "--additional-files", str(vtypes), "--remove-loops"]
    side = tmp.with_suffix(".routes.xml")  # randomTrips' own routed output; not kept
    cmd += ["-r", str(side)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp.parent)
    finally:
        for extra in (side, side.with_suffix(".alt.xml")):
            extra.unlink(missing_ok=True)
    if proc.returncode != 0 or not tmp.exists():
        msg = " ".join((proc.stderr or proc.stdout).split())[-200:]
        raise UserError(f"{net}: could not generate random demand ({msg or 'randomTrips failed'})")
    os.replace(tmp, out)
    return out


def vtypes_file() -> Path:
    """The bundled vehicle types: the ``nmp_mix`` distribution and the ``nmp_ego`` type (names
    that no user's demand defines, so the file loads beside it)."""
    p = nets_root() / "vtypes.add.xml"
    if not p.is_file():
        raise UserError(f"{p}: the bundled vehicle types are missing (set NMP_SUMO_NETS)")
    return p


def _depart_time(window: TimeWindow, warmup: float | None) -> float | None:
    return None if warmup is None else window.begin + warmup


def spec_for_net(net: str | Path, routes: str | Path | None, seed: int,
                 duration: float = 60.0, warmup: float | None = None) -> EpisodeSpec:
    """An episode on a user's net: given demand, or random demand; a random ego route.

    SUMO starts at the demand's first departure; the ego departs ``warmup`` [s] later, or (None)
    once the net has filled (:class:`~nmp_sumo.sim.window.WarmupConfig`)."""
    netp = check_sumo_file(net, "net")
    if routes is not None:
        route_files = (check_sumo_file(routes, "routes"),)
    else:
        route_files = (random_demand(netp, seed),)
    window = routes_window(route_files)
    return EpisodeSpec(netp.name.split(".")[0], SumoInputs(net=netp, routes=route_files,
                       additional=(vtypes_file(),), begin=window.begin), None,
                       _depart_time(window, warmup), duration, window=window)


def spec_for_sumocfg(cfg: str | Path, seed: int, duration: float = 60.0,
                     warmup: float | None = None) -> EpisodeSpec:
    """An episode from a ``.sumocfg`` (its demand, signals, types) with a random ego route.

    SUMO starts at the configuration's ``<begin>``; the ego departs ``warmup`` [s] later, or
    (None) once the net has filled; the episode ends by its ``<end>``.  The bundled types are
    added after the configuration's own additional files (SUMO's ``-a`` replaces that list)."""
    p = check_sumo_file(cfg, "configuration")
    _, routes, adds = sumocfg_inputs(p)  # validates every file it names, with errors naming them
    window = sumocfg_window(p, routes + adds)
    return EpisodeSpec(p.name.split(".")[0], SumoInputs(sumocfg=p, additional=adds + (vtypes_file(),),
                                                        begin=window.begin), None,
                       _depart_time(window, warmup), duration, window=window)

