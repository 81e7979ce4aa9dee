"""Running one episode: warm up the traffic, insert the ego, stage the scenario, step, log.

The warm-up (:func:`warm_up`) runs from the scenario's window begin to the spec's
``depart_time``, or, when that is None (a user's net or ``.sumocfg``), until the net has filled
(:class:`~nmp_sumo.sim.window.WarmupConfig`); the episode is cut to end by the window's end.
The log's metadata and the result's ``window`` say which window and warm-up were used.

An episode ends on the ego's arrival, when it leaves the network (an externally driven ego SUMO
cannot place), at its time limit, and, under the route time rule
(:class:`~nmp_sumo.sim.scenarios.TimeLimits`), when the ego is blocked; the result's
``end_reason`` says which.  Under the fixed rule the limit is the spec's ``duration``; under the
route rule it is :func:`route_time_limit` of the ego's route.

:func:`run_episode` never raises for a SUMO failure inside the episode: the episode ends, its
reason is recorded in the result and in the log's metadata.  User mistakes found while setting
up (no drivable ego route) are :class:`~nmp_sumo.errors.UserError`.  A ``controller`` callback —
the closed loop's planner — may command the ego each step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from nmp_sumo.errors import UserError
from nmp_sumo.sim.hard import HardStager
from nmp_sumo.sim.log import LogWriter
from nmp_sumo.sim.scenarios import EpisodeSpec, TimeLimits
from nmp_sumo.sim.session import Session, SimConfig, SimulationError
from nmp_sumo.sim.state import Collision, WorldState
from nmp_sumo.sim.window import has_filled
from nmp_sumo.sim.tracker import TrackerConfig

Controller = Callable[[Session, WorldState], None]

# The externally driven ego ended up on no lane at all: SUMO's moveToXY (keepRoute=2) found no
# lane within its search distance of the commanded pose (about 3 m off the lane's edge, or a gap
# between a junction's internal lanes).  The episode ends there, as a CARLA route ends on a route
# deviation: stepping on would have SUMO re-map the ego onto whatever internal lane is nearest
# and, after it leaves that one, crash the process (a segfault in simulationStep, SUMO issues
# #12063 / #12065 family).
LEFT_NETWORK = "left_network"
# The ego stood without a reason to wait for TimeLimits.blocked_after (CARLA's "agent blocked").
BLOCKED = "blocked"
# SUMO never found room to insert the ego (its departure lanes stayed occupied) before the limit:
# nothing was driven, so the closed loop scores no planner on it (a failed episode)
NOT_INSERTED = "not_inserted"
# why an episode ended (``EpisodeResult.end_reason``): the ego arrived at its route's end, was
# blocked, left the network, the time limit (or the window's end) came, it was never inserted, or
# SUMO failed
END_REASONS = ("arrived", BLOCKED, LEFT_NETWORK, "time_limit", NOT_INSERTED, "error")


@dataclass
class EpisodeResult:
    """What happened in one episode."""

    name: str
    seed: int
    status: str  # 'ok' or 'error'
    reason: str = ""
    steps: int = 0
    ego_route: tuple[str, ...] = ()
    ego_arrived: bool = False
    route_completion: float = 0.0  # distance driven / route length, 1.0 on arrival
    ego_collisions: list[Collision] = field(default_factory=list)
    red_light_stops: int = 0  # times the ego stopped within 80 m of a red signal (at the line or queued)
    red_light_violations: int = 0  # times the ego passed a signal whose link was red
    staged: list[str] = field(default_factory=list)
    log: Path | None = None
    steps_to_arrival: int = -1  # steps after the ego's insertion until it arrived (-1: it did not)
    depart_step: int = -1  # steps after the ego's insertion until it appeared in the state
    # why the episode ended before its limit other than by arriving: '', LEFT_NETWORK or BLOCKED
    terminated: str = ""
    end_reason: str = ""  # one of END_REASONS
    time_rule: str = "fixed"  # 'fixed' (the spec's duration) or 'route' (TimeLimits)
    time_limit: float = 0.0  # [s] after the ego's insertion (the window's end may cut it shorter)
    # the route rule's terms: route_length [m], signal_waits [s] per signalised junction,
    # priority_junctions (count); empty under the fixed rule
    limit_terms: dict = field(default_factory=dict)
    # the time window used: {'begin': [s], 'end': [s] or None, 'warmup': [s] from begin to the
    # ego's insertion, 'vehicles_at_depart': vehicles in the net then}
    window: dict = field(default_factory=dict)
    # a random ego route's signalised and priority junctions within the episode at the speed
    # limits: [{'junction': id, 'kind': 'traffic_light' | 'priority'}] (empty for a named route)
    route_junctions: list[dict] = field(default_factory=list)

    def summary(self) -> dict:
        return {"name": self.name, "seed": self.seed, "status": self.status, "reason": self.reason,
                "steps": self.steps, "ego_arrived": self.ego_arrived,
                "route_completion": round(self.route_completion, 4),
                "ego_collisions": len(self.ego_collisions), "red_light_stops": self.red_light_stops,
                "red_light_violations": self.red_light_violations, "staged": self.staged,
                "terminated": self.terminated, "end_reason": self.end_reason,
                "time_rule": self.time_rule, "time_limit": round(self.time_limit, 3),
                "limit_terms": dict(self.limit_terms), "window": dict(self.window),
                "route_junctions": [dict(r) for r in self.route_junctions],
                "log": str(self.log) if self.log else None}


def _stage_signal(session: Session, ego_id: str, kind: str) -> str:
    """Time the ego's next signal: ``red_on_arrival`` jumps it to the start of the red run of
    the ego's link (so the ego meets a red and later a green); ``permissive_on_arrival`` to the
    start of its permissive-green ('g') run."""
    nxt = session.next_signal(ego_id)
    if nxt is None:
        return f"{kind}: no signal ahead of the ego"
    tls, link, dist, _ = nxt
    phases = session.signal_phases(tls)
    want = "rR" if kind == "red_on_arrival" else "g"
    n = len(phases)
    for k in range(n):
        cur = phases[k][0][link] if link < len(phases[k][0]) else ""
        prev = phases[k - 1][0][link] if link < len(phases[k - 1][0]) else ""
        if cur in want and prev not in want:
            session.set_signal_phase(tls, k)
            return f"{kind}: {tls} link {link} set to phase {k} ({dist:.0f} m ahead)"
    return f"{kind}: {tls} link {link} never shows {want!r}"


def _stage_cut_in(session: Session, st: WorldState) -> str:
    """Make the nearest vehicle ahead in a neighbouring lane of the ego's edge change into the
    ego's lane."""
    ego = st.ego
    if ego is None or not ego.lane or ego.lane.startswith(":"):
        return "cut_in: ego not on a normal lane"
    edge, idx = ego.lane.rsplit("_", 1)
    a = st.actors
    c, s = np.cos(ego.heading), np.sin(ego.heading)
    best, best_d = None, np.inf
    for i in range(len(a)):
        lane = str(a.lane[i])
        if i == st.ego_index or not lane.startswith(edge + "_") or lane == ego.lane:
            continue
        d = c * (a.x[i] - ego.x) + s * (a.y[i] - ego.y)
        if 6.0 < d < 30.0 and d < best_d:
            best, best_d = i, d
    if best is None:
        return "cut_in: no neighbour 6-30 m ahead"
    session.change_lane(str(a.ids[best]), int(idx), duration=2.0)
    return f"cut_in: {a.ids[best]} into lane {ego.lane} {best_d:.1f} m ahead"


def signal_wait(session: Session, a: str, b: str) -> float:
    """[s] in one cycle of its active programme that the signal controlling edge ``a`` -> ``b``
    keeps that connection from green (phases whose character for the link is not ``g`` / ``G``;
    the longest over the lanes of that connection); 0 when no signal controls it."""
    best = 0.0
    for tls, links in session.tls_links.items():
        idx = [k for k, i, o, _ in links if i.rsplit("_", 1)[0] == a and o.rsplit("_", 1)[0] == b]
        if not idx:
            continue
        phases = session.signal_phases(tls)
        for k in idx:
            best = max(best, sum(d for state, d in phases if k < len(state) and state[k] not in "gG"))
    return float(best)


def route_time_limit(session: Session, route: tuple[str, ...] | list[str],
                     limits: TimeLimits) -> tuple[float, dict]:
    """The route rule's limit [s] for ``route`` and its terms (see
    :class:`~nmp_sumo.sim.scenarios.TimeLimits`): ``{'route_length': [m], 'signal_waits': [[s],
    ...], 'priority_junctions': n}``."""
    length = session.route_length(route)
    waits: list[float] = []
    priority = 0
    for a, b in zip(route, route[1:]):
        kind = session.junction_kind(a, b)
        if kind == "traffic_light":
            waits.append(signal_wait(session, a, b))
        elif kind == "priority":
            priority += 1
    terms = {"route_length": round(length, 3), "signal_waits": [round(w, 3) for w in waits],
             "priority_junctions": priority}
    return limits.limit(length, waits, priority), terms


def wait_reason(st: WorldState, next_signal: tuple[str, int, float, str] | None,
                limits: TimeLimits, obstacle: Callable[[str], bool] | None = None,
                to_junction: float | None = None) -> str:
    """Why a standing ego may be waiting: ``'leader'`` (a vehicle's box centre lies within
    ``limits.leader_gap`` ahead of the ego's and ``limits.path_half_width`` of its heading line,
    unless ``obstacle(id)`` says it is an obstacle to pass, not traffic to queue behind (the loop
    passes :class:`StuckWatch`: a parked or broken-down car at a stop of its own, or a car stuck
    for good)), ``'signal'`` (its next signal within ``limits.signal_range`` is not green),
    ``'cross_traffic'`` (a vehicle within ``limits.cross_range`` moves at ``limits.cross_speed``
    or more across or against the ego's heading: ``limits.cross_angle`` or more off it; only while
    the ego is within ``limits.cross_range`` of the end of its lane, ``to_junction`` [m], when
    that is given: oncoming traffic on an open two-way road is no gap to wait for), or ``''`` (no
    reason: standing counts towards blocked).  An obstacle in the ego's path leaves it no reason
    at all: a red light or a gap in the cross traffic ahead of a car stuck for good is nothing the
    ego waits for, as it cannot go on at green either."""
    ego = st.ego
    if ego is None:
        return ""
    a = st.actors
    others = np.arange(len(a)) != st.ego_index
    dx, dy = np.asarray(a.x, float) - ego.x, np.asarray(a.y, float) - ego.y
    c, s = math.cos(ego.heading), math.sin(ego.heading)
    ahead, side = c * dx + s * dy, -s * dx + c * dy
    lead = np.flatnonzero(others & (ahead > 0) & (ahead < limits.leader_gap)
                          & (np.abs(side) < limits.path_half_width))
    if any(obstacle is None or not obstacle(str(a.ids[i])) for i in lead):
        return "leader"
    if len(lead):  # every vehicle ahead in its path is an obstacle to pass
        return ""
    if next_signal is not None and next_signal[3] not in "gG" and next_signal[2] < limits.signal_range:
        return "signal"
    off = np.abs((np.asarray(a.heading, float) - ego.heading + np.pi) % (2 * np.pi) - np.pi)
    moving_across = (np.asarray(a.speed, float) >= limits.cross_speed) & (off >= limits.cross_angle)
    near_junction = to_junction is None or to_junction <= limits.cross_range
    if near_junction and np.any(others & moving_across & (np.hypot(dx, dy) < limits.cross_range)):
        return "cross_traffic"
    return ""


class StuckWatch:
    """Which vehicles ahead of a standing ego are obstacles to pass rather than traffic to queue
    behind: one at a stop of its own (a parked or broken-down car), or one stuck for good, which
    has driven less than ``limits.stuck_distance`` [m] in the ``limits.stuck_after`` [s] since it
    was first asked about (its odometer, so a car that creeps to its lane's end, as a SUMO driver
    that cannot make the lane change its route needs does, is stuck all the same; SUMO's waiting
    time restarts at every creep).  Call it with a vehicle's id; it reads the session's clock."""

    def __init__(self, session: Session, limits: TimeLimits):
        self.session, self.limits = session, limits
        self._anchor: dict[str, tuple[float, float]] = {}  # id -> (time [s], odometer [m])

    def __call__(self, vid: str) -> bool:
        sess = self.session
        if sess.is_stopped(vid):
            return True
        odo = sess.odometer(vid)
        if odo is None:
            return False
        t = sess.time
        t0, odo0 = self._anchor.setdefault(vid, (t, odo))
        if odo - odo0 >= self.limits.stuck_distance:
            self._anchor[vid] = (t, odo)
            return False
        return t - t0 + 1e-9 >= self.limits.stuck_after


def _to_lane_end(session: Session, st: WorldState) -> float | None:
    """[m] from the ego's front to the end of its lane (0 inside a junction; None: unknown)."""
    lane = st.ego.lane
    if not lane:
        return None
    if lane.startswith(":"):
        return 0.0
    return session.to_lane_end(st.ego.id, lane)


def warm_up(session: Session, spec: EpisodeSpec) -> float:
    """Step the traffic (unobserved) from the window's begin until the ego departs: until
    ``spec.depart_time``, or (None) until the net has filled, capped at
    ``spec.warmup.max_warmup`` and so that ``spec.duration`` still fits before the window's end.
    Stops early when the demand is exhausted.  Returns the warm-up used [s]."""
    begin = spec.window.begin
    dt = session.dt
    if spec.depart_time is not None:
        while session.time + 1e-9 < spec.depart_time:
            session.step(observe=False)
            if session.min_expected_vehicles() == 0 and session.time > begin + 1.0:
                break
        return session.time - begin
    w = spec.warmup
    cap = max(0.0, min(w.max_warmup, spec.window.end - begin - spec.duration))
    per_window = max(1, int(round(w.window / dt)))
    counts: list[int] = []
    while session.time + 1e-9 < begin + cap:
        session.step(observe=False)
        counts.append(session.running_vehicles())
        if has_filled(counts, per_window, w.min_growth):
            break
        if session.min_expected_vehicles() == 0 and session.time > begin + 1.0:
            break
    return session.time - begin


def run_episode(spec: EpisodeSpec, seed: int, log_path: Path | None = None, ego_mode: str = "human",
                steps: int | None = None, controller: Controller | None = None,
                sim_cfg: SimConfig | None = None, on_step: Callable[[WorldState], None] | None = None,
                tracker_cfg: TrackerConfig | None = None) -> EpisodeResult:
    """Run one episode; ``steps`` (default: the spec's time limit / dt) are counted from the
    ego's insertion; ``tracker_cfg``: how a planned ego follows its plan (default
    :class:`TrackerConfig`)."""
    sim_cfg = sim_cfg or SimConfig()
    res = EpisodeResult(spec.name, int(seed), "ok")
    writer = LogWriter({**spec.describe(), "seed": int(seed), "ego_mode": ego_mode})
    session = None
    try:
        session = Session(spec.inputs, seed, sim_cfg, tracker_cfg or TrackerConfig())
        writer.set_tls_links(session.tls_links)
        dt = session.dt
        warmup = warm_up(session, spec)  # nobody reads this traffic yet
        end = spec.window.end
        res.window = {**spec.window.describe(), "warmup": round(warmup, 6),
                      "vehicles_at_depart": session.running_vehicles()}
        writer.episode["window"] = dict(res.window)
        route = spec.ego_route
        if route is None:
            route = session.random_route(np.random.default_rng(seed), duration=spec.duration)
            if not route:
                raise UserError(f"{spec.inputs.net or spec.inputs.sumocfg}: no drivable route for the "
                                "ego (no two connected edges that a passenger car may use)")
            # which signalised / priority junctions the drawn route crosses within the episode
            res.route_junctions = [{"junction": j, "kind": k}
                                   for j, k in session.route_junctions(route, spec.duration)]
            writer.episode["route_junctions"] = [dict(r) for r in res.route_junctions]
        res.ego_route = tuple(route)
        route_len = max(session.route_length(route), 1e-6)
        session.add_ego(route, mode=ego_mode, depart_lane=spec.depart_lane, depart_pos=spec.depart_pos)
        limits = spec.limits
        res.time_rule = spec.time_rule
        if limits is None:
            res.time_limit = spec.duration
        else:
            res.time_limit, res.limit_terms = route_time_limit(session, route, limits)
            # only the route rule is named in the log: a fixed-rule log (a dataset's) keeps its bytes
            writer.episode["time_limit"] = {"rule": res.time_rule, "limit": round(res.time_limit, 3),
                                            **res.limit_terms}
        if steps is not None:
            res.time_limit = steps * dt
        n_steps = steps if steps is not None else int(round(res.time_limit / dt))
        if math.isfinite(end):  # the episode ends by the window's end
            left = int((end - session.time) / dt + 1e-6)
            if left < 1:
                raise UserError(f"{spec.inputs.sumocfg or spec.inputs.net}: its window ends at {end:g} s, "
                                f"no time left for the episode after {warmup:g} s of warm-up")
            n_steps = min(n_steps, left)
        driven = 0.0
        t_depart = None
        prev_sig = None
        stopped_at = None
        hard = HardStager(spec.hard) if spec.hard is not None else None
        standing = 0.0  # [s] the ego has stood without a reason to wait (route rule)
        # a parked car or one stuck for good is passed, not queued behind
        obstacle = StuckWatch(session, limits) if limits is not None else None
        res.end_reason = "time_limit"
        for _ in range(n_steps):
            st = session.step()
            res.steps += 1
            if st.ego is None:
                if t_depart is not None:  # it was there and left: it reached its route's end
                    res.ego_arrived, res.end_reason = True, "arrived"
                    res.steps_to_arrival = res.steps
                    break
                writer.append(st)
                continue
            if t_depart is None:
                t_depart = st.time
                res.depart_step = res.steps
                if spec.signal:
                    res.staged.append(_stage_signal(session, st.ego.id, spec.signal))
            if spec.cut_in_after is not None and not any(s.startswith("cut_in") for s in res.staged) \
                    and st.time - t_depart >= spec.cut_in_after:
                res.staged.append(_stage_cut_in(session, st))
            if hard is not None:
                res.staged += hard.update(session, st)
            writer.append(st)
            if on_step is not None:
                on_step(st)
            driven += st.ego.speed * dt
            if st.ego.mode == "external" and driven >= route_len:
                # SUMO does not end an externally driven (moveToXY) vehicle's route: the ego has
                # arrived once it has driven its route's length
                res.ego_arrived, res.end_reason = True, "arrived"
                res.steps_to_arrival = res.steps
                break
            for c in st.collisions:
                if st.ego.id in (c.id_a, c.id_b) and all(
                        {c.id_a, c.id_b} != {e.id_a, e.id_b} for e in res.ego_collisions):
                    res.ego_collisions.append(c)
            sig = session.next_signal(st.ego.id)
            if prev_sig is not None and (sig is None or sig[:2] != prev_sig[:2]):
                if prev_sig[3] in "rR" and prev_sig[2] < 5.0:
                    res.red_light_violations += 1
            if sig is not None and sig[3] in "rR" and st.ego.speed < 0.1 and sig[2] < 80.0:
                if stopped_at != sig[:2]:
                    res.red_light_stops += 1
                    stopped_at = sig[:2]
            prev_sig = sig
            if st.ego.off_network:
                res.terminated = res.end_reason = LEFT_NETWORK
                break
            if limits is not None:
                if st.ego.speed >= limits.blocked_speed or wait_reason(
                        st, sig, limits, obstacle, _to_lane_end(session, st)):
                    standing = 0.0
                else:
                    standing += dt
                    if standing + 1e-9 >= limits.blocked_after:
                        res.terminated = res.end_reason = BLOCKED
                        break
            if controller is not None:
                controller(session, st)
        res.route_completion = 1.0 if res.ego_arrived else min(1.0, driven / route_len)
        if t_depart is None:
            res.end_reason = NOT_INSERTED
    except SimulationError as e:
        res.status, res.reason, res.end_reason = "error", str(e), "error"
    finally:
        if session is not None:
            events = list(session.collision_events)
            routes = dict(session.vehicle_routes)
            session.close()
        else:
            events, routes = [], {}
    if log_path is not None:
        res.log = writer.write(log_path, events, res.status, res.reason, routes)
    return res
