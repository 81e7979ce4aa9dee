"""Per-episode closed-loop metrics, computed from an :class:`EpisodeTrace` (the world state at
every step after the ego's insertion), which is recorded live (:class:`TraceRecorder`) or read
back from an episode log (:func:`trace_from_log`).

| metric | definition | source |
|---|---|---|
| ``route_completion`` | distance driven (sum of speed x dt) / route length (sum of the route edges' lane lengths), capped at 1; 1 on arrival | CARLA leaderboard "route completion" |
| ``time_to_goal`` [s] | from the ego's first step to its arrival; NaN when it did not arrive | — |
| ``progress_vs_sumo`` | distance driven (capped at the route length) / the SUMO driver's on the same scenario and seed; NaN without a reference | nuPlan ``ego_progress_along_expert_route`` (the SUMO driver is the expert) |
| ``collisions`` | collision onsets with the ego (oriented-box overlap, checked by the session every step) | — |
| ``collisions_at_fault`` | collisions classified at fault by the nuPlan rule (below) | nuPlan ``no_ego_at_fault_collisions`` |
| ``red_light_violations`` | steps at which the ego's front-bumper point crosses, in the lane's direction, a stop line whose signal is red (``r``/``u``) for the link the ego then takes (its next internal lane); when that link cannot be resolved (the ego is off its lanes, or the episode ends first), for every link of that lane | CARLA ``RunningRedLightTest`` (crossing the stop line on red) |
| ``failures_to_yield`` | junction entries (the ego's lane turns from a normal lane into an internal lane) through a link that must yield — unsignalised ``m``/``s``/``w``/``=``, or a permissive green ``g`` — while a vehicle with priority would reach the ego's conflict area within ``yield_ttc`` = 3 s (rule below) | — (rule stated here) |
| ``off_road`` | onsets of the ego box (centre and 4 corners) leaving the drivable area (:meth:`MapQueries.on_drivable`); ``off_road_fraction`` of the driven distance | nuPlan ``drivable_area_compliance``; CARLA "outside route lanes" |
| ``left_network`` | the episode ended early because SUMO could place the ego on no lane (its front bumper about 3 m off every lane); the route completion is what it had driven by then | CARLA leaderboard: a route deviation ends the route |
| ``solid_yellow_violations`` | onsets of the ego box touching a solid-yellow (opposite-direction) line | the paper's lane-violation term, §3.3 |
| ``ttc_violations`` | steps where ego and another vehicle, both extrapolated at constant velocity, overlap within 0.95 s (0.1 s steps) while the ego moves and the other is not behind the ego | nuPlan ``time_to_collision_within_bound`` (threshold 0.95 s) |
| ``speed_limit_compliance`` | ``max(0, 1 - sum(max(0, v - v_lim) dt) / (2.23 m/s x duration))`` with the lane limit of the ego's lane | nuPlan ``speed_limit_compliance`` (``max_overspeed_value_threshold`` 2.23 m/s) |
| comfort | max of lon. accel, lat. accel (``v x yaw rate``), lon. jerk, yaw rate, yaw accel (0.5 s moving average); ``comfortable`` when all within nuPlan's bounds: lon. accel in [-4.05, 2.40] m/s^2, abs lat. accel <= 4.89 m/s^2, abs lon. jerk <= 4.13 m/s^3, abs yaw rate <= 0.95 rad/s, abs yaw accel <= 1.93 rad/s^2 | nuPlan ``ego_is_comfortable`` thresholds (nuplan-devkit v1.x metric configs) |
| ``driving_direction`` | 1 / 0.5 / 0 when the distance driven while touching a solid-yellow line is <= 2 m / <= 6 m / more (a proxy for driving against traffic) | nuPlan ``driving_direction_compliance`` thresholds (2 m, 6 m) |
| ``driving_score``, ``cls`` | see :mod:`nmp_sumo.closedloop.scores` | CARLA leaderboard 2.x, nuPlan CLS |

Beside the metrics, :func:`vehicles_around` says what traffic the ego met: the mean number of
other vehicles whose box centre lies inside the ``cpu`` preset's BEV grid around the ego
(28.8 m behind to 48 m ahead, 19.2 m to each side), whatever the planner; 0 is an ego alone.

**At-fault rule** (nuPlan's collision classification, ``no_ego_at_fault_collisions``): at the
collision onset, *stopped-ego* (ego speed < 0.05 m/s) is not at fault; *stopped-track* (the other
vehicle < 0.05 m/s) is at fault; otherwise *active-rear* — the other's centre lies more than 150
deg off the ego's heading as seen from the ego's rear axle (1.4 m behind its box centre) — is not
at fault; *active-front* — the other box touches the ego's front bumper (the front edge of its
box) — is at fault; anything else is *active-lateral*, at fault when the ego box overlaps two or
more lanes (changing lanes, straddling a lane line, or inside a junction where the lane
connectors overlap), else not.  These are nuPlan's tests in nuPlan's order (``get_collision_type``:
stopped ego, stopped track, ``is_agent_behind`` from the rear axle, front-bumper line, lateral).

**Yield rule**: a vehicle has priority over the ego's yielding entry when it is on an internal
lane of the same junction (already inside), or on a normal lane with a link into that junction
that is major — unsignalised ``M``/``O``, or a signalised link that shows protected green ``G``.
It "would reach the conflict area within the threshold" when its centre, extrapolated at
constant velocity over ``[0, 3] s`` (0.25 s steps), comes within ``w_ego / 2 + l_other / 2`` of
the ego's conflict path (the centre line of the internal lanes of the ego's connection).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nmp_sumo.config import GridConfig, get_preset
from nmp_sumo.geometry import boxes_overlap, world_to_ego
from nmp_sumo.sensors.hdmap.polyline import point_polyline_distance, segments_intersect
from nmp_sumo.sensors.hdmap.queries import RED_STATES, MapQueries
from nmp_sumo.sensors.hdmap.vector import INTERNAL, YIELD_STATES, VectorMap
from nmp_sumo.planning.route import junction_of, via_chain
from nmp_sumo.sim.state import Collision, WorldState

STOPPED_SPEED = 0.05  # [m/s] nuPlan's stopped threshold
TTC_THRESHOLD = 0.95  # [s] nuPlan time_to_collision_within_bound
YIELD_TTC = 3.0  # [s] failure-to-yield threshold
MAX_OVERSPEED = 2.23  # [m/s] nuPlan max_overspeed_value_threshold
COMFORT = {  # nuPlan ego_is_comfortable bounds
    "min_lon_accel": -4.05, "max_lon_accel": 2.40, "max_abs_lat_accel": 4.89,
    "max_abs_lon_jerk": 4.13, "max_abs_yaw_rate": 0.95, "max_abs_yaw_accel": 1.93,
}

BEHIND_ANGLE_DEG = 150.0  # nuPlan is_agent_behind angle_tolerance
REAR_AXLE_OFFSET = 1.4  # [m] rear axle behind the box centre (half the tracker's 2.8 m wheelbase)
STOPPED_EGO, STOPPED_TRACK, ACTIVE_FRONT, ACTIVE_REAR, ACTIVE_LATERAL = (
    "stopped_ego", "stopped_track", "active_front", "active_rear", "active_lateral")


@dataclass(frozen=True)
class EpisodeTrace:
    """What the metrics need: the world state at every step from the ego's first appearance
    (``states[k].ego`` is set for every ``k``), the route and how the episode ended."""

    states: tuple[WorldState, ...]
    route_edges: tuple[str, ...]
    route_length: float  # [m]
    arrived: bool
    collisions: tuple[Collision, ...]  # onsets involving the ego

    def ego_array(self, name: str) -> np.ndarray:
        return np.array([getattr(s.ego, name) for s in self.states])


class TraceRecorder:
    """``on_step`` hook for :func:`run_episode`: keeps every step's state once the ego is in."""

    def __init__(self) -> None:
        self.states: list[WorldState] = []

    def __call__(self, st: WorldState) -> None:
        if st.ego is not None:
            self.states.append(st)

    def trace(self, route_edges, route_length: float, arrived: bool) -> EpisodeTrace:
        ego_id = self.states[0].ego.id if self.states else "ego"
        return EpisodeTrace(tuple(self.states), tuple(route_edges), float(route_length), bool(arrived),
                            _ego_collisions(self.states, ego_id))


def _ego_collisions(states, ego_id: str) -> tuple[Collision, ...]:
    out, seen = [], set()
    for st in states:
        now = set()
        for c in st.collisions:
            if ego_id in (c.id_a, c.id_b):
                key = (c.id_a, c.id_b)
                now.add(key)
                if key not in seen:
                    out.append(c)
        seen = now
    return tuple(out)


def trace_from_log(log, vm: VectorMap) -> EpisodeTrace:
    """The trace of an :class:`~nmp_sumo.sim.log.EpisodeLog` (steps with the ego, in order)."""
    df = log.df
    steps = np.unique(df.loc[df["is_ego"], "step"].to_numpy())
    states = tuple(log.world_state(int(s)) for s in steps)
    ego = log.meta.get("ego") or {}
    route = tuple(ego.get("route_edges", ()))
    length = route_length(vm, route)
    driven = sum(st.ego.speed for st in states) * (_dt(states))
    ego_id = ego.get("id", "ego")
    coll = tuple(Collision(t, a, b) for t, a, b in log.meta.get("collisions", []) if ego_id in (a, b))
    arrived = bool(log.meta.get("episode", {}).get("arrived", driven >= length))
    return EpisodeTrace(states, route, length, arrived, coll)


def route_length(vm: VectorMap, route_edges) -> float:
    """[m] sum of the first lane's length of each route edge (internal lanes excluded), as
    :meth:`Session.route_length`."""
    return float(sum(vm.lane_length[vm.edge_lanes[e][0]] for e in route_edges if e in vm.edge_lanes))


def _dt(states) -> float:
    if len(states) < 2:
        return 0.1
    return float(np.median(np.diff([s.time for s in states])))


# --- the traffic around the ego ----------------------------------------------------------------

# the region counted by vehicles_around: the cpu preset's BEV grid, the same for every planner
# (the rule-based ones have no preset) so that episodes compare
AROUND_GRID = get_preset("cpu").grid


def vehicles_around(states, grid: GridConfig = AROUND_GRID) -> float | None:
    """Mean over ``states`` (each with its ego) of the number of other vehicles whose box centre
    lies inside ``grid``'s region around the ego: ego frame (box centre, +x forward, +y left)
    ``x_min <= x < x_max`` and ``y_min <= y < y_max`` [m].  None when ``states`` is empty (the
    ego never appeared: nothing was measured, which is not an ego alone)."""
    counts = []
    for st in states:
        a, e = st.actors, st.ego
        others = np.arange(len(a)) != st.ego_index
        rel = world_to_ego(np.stack([a.x[others], a.y[others]], axis=1), np.array([e.x, e.y]), e.heading)
        inside = ((rel[:, 0] >= grid.x_min) & (rel[:, 0] < grid.x_max)
                  & (rel[:, 1] >= grid.y_min) & (rel[:, 1] < grid.y_max))
        counts.append(int(inside.sum()))
    return float(np.mean(counts)) if counts else None


# --- collisions -------------------------------------------------------------------------------

def classify_collision(st: WorldState, other_id: str, queries: MapQueries | None) -> tuple[str, bool]:
    """(nuPlan collision type, at fault) of the ego's collision with ``other_id`` at ``st``, in
    nuPlan's order of tests (``no_ego_at_fault_collisions``, ``get_collision_type``)."""
    a, i = st.actors, st.ego_index
    j = int(np.flatnonzero(a.ids == other_id)[0])
    boxes = a.boxes()
    if a.speed[i] < STOPPED_SPEED:
        return STOPPED_EGO, False
    if a.speed[j] < STOPPED_SPEED:
        return STOPPED_TRACK, True
    eb = boxes[i]
    fwd = np.array([np.cos(eb[4]), np.sin(eb[4])])
    # behind: the other's centre more than 150 deg off the ego's heading, seen from its rear axle
    to_other = boxes[j, :2] - (eb[:2] - REAR_AXLE_OFFSET * fwd)
    dist = float(np.linalg.norm(to_other))
    if dist > 1e-9 and float(np.dot(fwd, to_other)) / dist < np.cos(np.deg2rad(BEHIND_ANGLE_DEG)):
        return ACTIVE_REAR, False
    # front: the other's box touches the ego's front bumper (the front edge of its box)
    bumper = np.array([eb[0] + fwd[0] * 0.5 * eb[2], eb[1] + fwd[1] * 0.5 * eb[2], 1e-3, eb[3], eb[4]])
    if bool(boxes_overlap(bumper, boxes[j], -1e-6)):
        return ACTIVE_FRONT, True
    lanes = queries.lanes_overlapping(eb) if queries is not None else []
    return ACTIVE_LATERAL, len(lanes) >= 2


# --- helpers on the ego track -----------------------------------------------------------------

def _ego_boxes(states) -> np.ndarray:
    return np.array([[s.ego.x, s.ego.y, s.ego.length, s.ego.width, s.ego.heading] for s in states]).reshape(-1, 5)


def _onsets(flags: np.ndarray) -> int:
    f = np.asarray(flags, dtype=bool)
    if len(f) == 0:
        return 0
    return int(f[0]) + int(np.sum(f[1:] & ~f[:-1]))


def _smooth(x: np.ndarray, n: int = 5) -> np.ndarray:
    if len(x) < n:
        return x
    k = np.ones(n) / n
    return np.convolve(np.pad(x, (n // 2, n - 1 - n // 2), mode="edge"), k, mode="valid")


def red_light_violations(states, queries: MapQueries, look_ahead: int = 100) -> int:
    """Stop-line crossings on red by the ego's front-bumper point (see the module doc)."""
    if len(states) < 2:
        return 0
    vm = queries.vm
    b = _ego_boxes(states)
    fb = b[:, :2] + 0.5 * b[:, 2:3] * np.stack([np.cos(b[:, 4]), np.sin(b[:, 4])], axis=1)
    st_pts = vm.stop_pts
    if len(st_pts) == 0:
        return 0
    p0, p1 = fb[:-1], fb[1:]
    cross = segments_intersect(p0[:, None], p1[:, None], st_pts[None, :, 0], st_pts[None, :, 1])
    cross &= ((p1 - p0) @ queries.stop_direction.T) > 0  # in the lane's direction of travel
    lanes = [s.ego.lane for s in states]
    n = 0
    for k in np.flatnonzero(cross.any(axis=1)) + 1:
        sig = {(s.tls_id, s.link_index): s.state for s in states[k].signals}
        via = next((ln for ln in lanes[k - 1:k + look_ahead] if ln.startswith(":")), "")
        red_all = None
        for si in np.flatnonzero(cross[k - 1]):
            c = _link_of(vm, str(vm.lane_ids[vm.stop_lane[si]]), via) if via else -1
            if c >= 0 and vm.link_tls[c]:  # the link the ego then took: its own signal
                red = _link_state(vm, c, sig) in RED_STATES  # (a red straight beside a green arrow)
            else:  # not resolved (off its lanes, the episode ended): every link of the lane red
                if red_all is None:
                    red_all = set(queries.red_stop_lines(states[k].signals).tolist())
                red = int(si) in red_all
            if red:
                n += 1
                break
    return n


def _link_state(vm: VectorMap, c: int, sig: dict) -> str:
    """Link ``c``'s state now: its signal's (``sig``: ``{(tls_id, link_index): state}``, "" when
    absent) if it is signalled, else its fixed junction state from the net."""
    tls = str(vm.link_tls[c])
    return sig.get((tls, int(vm.link_tls_index[c])), "") if tls else str(vm.link_state[c])


def _link_of(vm: VectorMap, from_lane: str, via_lane: str) -> int:
    f, v = vm.lane_lookup.get(from_lane), vm.lane_lookup.get(via_lane)
    if f is None or v is None:
        return -1
    for c in vm.links_from.get(f, ()):
        if int(vm.link_via[c]) == v:
            return c
    return -1


def failures_to_yield(states, vm: VectorMap, ttc: float = YIELD_TTC) -> int:
    """Yielding junction entries made while a vehicle with priority was within ``ttc`` [s]
    of the ego's conflict area (rule in the module doc)."""
    lanes = [s.ego.lane for s in states]
    n = 0
    for k in range(1, len(states)):
        if not (lanes[k].startswith(":") and lanes[k - 1] and not lanes[k - 1].startswith(":")):
            continue
        c = _link_of(vm, lanes[k - 1], lanes[k])
        if c < 0:
            continue
        st = states[k]
        sig = {(s.tls_id, s.link_index): s.state for s in st.signals}
        tls = str(vm.link_tls[c])
        state = _link_state(vm, c, sig)
        if not ((tls and state == "g") or (not tls and state in YIELD_STATES)):
            continue
        junction = junction_of(lanes[k])
        conflict = np.concatenate([vm.lane_polyline(v) for v in via_chain(vm, c)])
        if _priority_vehicle_near(st, vm, junction, conflict, sig, ttc):
            n += 1
    return n


def _priority_vehicle_near(st: WorldState, vm: VectorMap, junction: str, conflict: np.ndarray,
                           sig: dict, ttc: float) -> bool:
    a, e = st.actors, st.ego
    tt = np.arange(0.0, ttc + 1e-9, 0.25)
    for j in range(len(a)):
        if j == st.ego_index:
            continue
        lane = str(a.lane[j])
        li = vm.lane_lookup.get(lane)
        if li is None:
            continue
        if vm.lane_kind[li] == INTERNAL:
            prio = junction_of(lane) == junction
        else:
            prio = False
            for c in vm.links_from.get(li, ()):
                v = int(vm.link_via[c])
                if v < 0 or junction_of(str(vm.lane_ids[v])) != junction:
                    continue
                tls = str(vm.link_tls[c])
                st_c = _link_state(vm, c, sig)
                if (tls and st_c == "G") or (not tls and st_c in "MO"):
                    prio = True
                    break
        if not prio:
            continue
        v = np.array([np.cos(a.heading[j]), np.sin(a.heading[j])]) * a.speed[j]
        pts = np.array([a.x[j], a.y[j]])[None] + tt[:, None] * v[None]
        if float(point_polyline_distance(pts, conflict).min()) <= 0.5 * e.width + 0.5 * a.length[j]:
            return True
    return False


def ttc_violations(states, threshold: float = TTC_THRESHOLD, radius: float = 40.0) -> int:
    """Steps with a constant-velocity overlap within ``threshold`` [s] (see the module doc)."""
    n = 0
    tt = np.arange(0.0, threshold + 1e-9, 0.1)
    for st in states:
        e, a, i = st.ego, st.actors, st.ego_index
        if e.speed < STOPPED_SPEED or len(a) < 2:
            continue
        d = np.hypot(a.x - e.x, a.y - e.y)
        idx = np.flatnonzero((d < radius) & (np.arange(len(a)) != i))
        if len(idx) == 0:
            continue
        rel = world_to_ego(np.stack([a.x[idx], a.y[idx]], axis=1), np.array([e.x, e.y]), e.heading)
        idx = idx[rel[:, 0] > -0.5 * e.length]  # not behind the ego
        if len(idx) == 0:
            continue
        def boxes(x, y, h, v, length, width):
            x = x[..., None] + np.cos(h)[..., None] * v[..., None] * tt
            y = y[..., None] + np.sin(h)[..., None] * v[..., None] * tt
            shape = x.shape
            return np.stack([x, y, np.broadcast_to(length[..., None], shape),
                             np.broadcast_to(width[..., None], shape), np.broadcast_to(h[..., None], shape)], -1)
        eb = boxes(np.array([e.x]), np.array([e.y]), np.array([e.heading]), np.array([e.speed]),
                   np.array([e.length]), np.array([e.width]))  # (1, T, 5)
        ob = boxes(a.x[idx], a.y[idx], a.heading[idx], a.speed[idx], a.length[idx], a.width[idx])  # (M, T, 5)
        if bool(boxes_overlap(eb, ob).any()):
            n += 1
    return n


# --- the episode's metrics ----------------------------------------------------------------------

@dataclass
class EpisodeMetrics:
    """One episode's metrics (definitions in the module doc)."""

    route_completion: float = 0.0
    arrived: bool = False
    time_to_goal: float = float("nan")  # [s]
    progress: float = 0.0  # [m] distance driven, capped at the route length
    progress_vs_sumo: float = float("nan")
    collisions: int = 0
    collisions_at_fault: int = 0
    collision_types: list[str] = field(default_factory=list)
    red_light_violations: int = 0
    failures_to_yield: int = 0
    off_road: int = 0
    off_road_fraction: float = 0.0
    left_network: bool = False  # the episode ended because the ego was on no lane (episode.LEFT_NETWORK)
    solid_yellow_violations: int = 0
    ttc_violations: int = 0
    speed_limit_compliance: float = 1.0
    driving_direction: float = 1.0
    max_lon_accel: float = 0.0  # [m/s^2]
    min_lon_accel: float = 0.0  # [m/s^2]
    max_abs_lat_accel: float = 0.0  # [m/s^2]
    max_abs_lon_jerk: float = 0.0  # [m/s^3]
    max_abs_yaw_rate: float = 0.0  # [rad/s]
    max_abs_yaw_accel: float = 0.0  # [rad/s^2]
    comfortable: bool = True
    duration: float = 0.0  # [s] simulated from the ego's first step
    planning_failures: int = 0  # fallback steps (closed loop only)
    emergency_brakes: int = 0  # planner calls that braked harder than the planner samples (nmp's guard)
    plan_latency_ms: float = float("nan")  # mean planner wall time per call
    driving_score: float = 0.0  # [0, 100]
    cls: float = 0.0  # [0, 1]

    def to_dict(self) -> dict:
        return {k: (round(v, 6) if isinstance(v, float) else v) for k, v in self.__dict__.items()}


def episode_metrics(trace: EpisodeTrace, vm: VectorMap, queries: MapQueries | None = None,
                    reference_progress: float | None = None) -> EpisodeMetrics:
    """Every metric of the module doc's table for one episode (``reference_progress`` [m]: the
    SUMO driver's progress on the same scenario and seed)."""
    from nmp_sumo.closedloop.scores import cls_score, driving_score

    q = queries or MapQueries(vm)
    m = EpisodeMetrics()
    states = trace.states
    if not states:
        return m
    dt = _dt(states)
    speed = trace.ego_array("speed")
    driven = float(speed.sum() * dt)
    m.duration = float(len(states) * dt)
    m.arrived = trace.arrived
    m.route_completion = 1.0 if trace.arrived else min(1.0, driven / max(trace.route_length, 1e-6))
    m.progress = min(driven, trace.route_length)
    if trace.arrived:
        m.time_to_goal = m.duration
    if reference_progress is not None and reference_progress > 0:
        m.progress_vs_sumo = m.progress / reference_progress
    by_time = {round(s.time, 6): s for s in states}
    ego_id = states[0].ego.id
    for c in trace.collisions:
        st = by_time.get(round(c.time, 6))
        other = c.id_b if c.id_a == ego_id else c.id_a
        m.collisions += 1
        if st is None or other not in set(st.actors.ids.tolist()):
            m.collision_types.append("unknown")
            continue
        kind, fault = classify_collision(st, other, q)
        m.collision_types.append(kind)
        m.collisions_at_fault += int(fault)
    m.red_light_violations = red_light_violations(states, q)
    m.failures_to_yield = failures_to_yield(states, vm)
    boxes = _ego_boxes(states)
    off = ~q.on_drivable(boxes)
    m.off_road = _onsets(off)
    m.off_road_fraction = float((speed * off).sum() / max(speed.sum(), 1e-9)) if speed.sum() > 0 else float(off.mean())
    yellow = q.touches_solid_yellow(boxes)
    m.solid_yellow_violations = _onsets(yellow)
    wrong = float((speed * yellow).sum() * dt)
    m.driving_direction = 1.0 if wrong <= 2.0 else (0.5 if wrong <= 6.0 else 0.0)
    m.ttc_violations = ttc_violations(states)
    limits = np.array([vm.lane_speed[vm.lane_lookup[s.ego.lane]] if s.ego.lane in vm.lane_lookup else np.inf
                       for s in states])
    over = np.maximum(speed - limits, 0.0)
    m.speed_limit_compliance = float(max(0.0, 1.0 - over.sum() * dt / (MAX_OVERSPEED * max(m.duration, dt))))
    acc = _smooth(trace.ego_array("accel"))
    yaw = _smooth(trace.ego_array("yaw_rate"))
    lat = _smooth(speed * trace.ego_array("yaw_rate"))
    jerk = np.diff(acc) / dt if len(acc) > 1 else np.zeros(1)
    yaw_acc = np.diff(yaw) / dt if len(yaw) > 1 else np.zeros(1)
    m.max_lon_accel, m.min_lon_accel = float(acc.max()), float(acc.min())
    m.max_abs_lat_accel = float(np.abs(lat).max())
    m.max_abs_lon_jerk = float(np.abs(jerk).max())
    m.max_abs_yaw_rate = float(np.abs(yaw).max())
    m.max_abs_yaw_accel = float(np.abs(yaw_acc).max())
    m.comfortable = (m.min_lon_accel >= COMFORT["min_lon_accel"] and m.max_lon_accel <= COMFORT["max_lon_accel"]
                     and m.max_abs_lat_accel <= COMFORT["max_abs_lat_accel"]
                     and m.max_abs_lon_jerk <= COMFORT["max_abs_lon_jerk"]
                     and m.max_abs_yaw_rate <= COMFORT["max_abs_yaw_rate"]
                     and m.max_abs_yaw_accel <= COMFORT["max_abs_yaw_accel"])
    m.driving_score = driving_score(m.route_completion, m.collisions, m.red_light_violations,
                                    m.failures_to_yield, m.off_road_fraction)
    m.cls = cls_score(m.collisions_at_fault, m.off_road > 0, m.driving_direction,
                      m.progress_vs_sumo, m.ttc_violations == 0, m.speed_limit_compliance, m.comfortable)
    return m
