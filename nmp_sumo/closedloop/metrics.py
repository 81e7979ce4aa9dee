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
| ``failures_to_yield`` | junction entries (the ego's lane turns from a normal lane into an internal lane) through a link that must yield — unsignalised ``m``/``s``/``w``/``=``, or a permissive green ``g`` — after which the ego entered a conflict area first and a vehicle with priority then reached it with a post-encroachment time below 1.5 s or needed a deceleration (DRAC) above 3.35 m/s^2 (rule below) | FHWA SSAM's PET (Gettman et al. 2008) and DRAC; thresholds in :mod:`nmp_sumo.dataset.yield_rule` |
| ``min_pet`` [s], ``max_drac`` [m/s^2] | the smallest PET and the largest DRAC over the episode's encounters in which the ego entered the conflict area first; NaN (``null`` in JSON) without one | as above |
| ``off_road`` | onsets of the ego box (centre and 4 corners) leaving the drivable area (:meth:`MapQueries.on_drivable`); ``off_road_fraction`` of the driven distance | nuPlan ``drivable_area_compliance``; CARLA "outside route lanes" |
| ``left_network`` | the episode ended early because SUMO could place the ego on no lane (its front bumper about 3 m off every lane; not at its lane's end, :data:`nmp_sumo.sim.ego.LANE_END_GAP`); the route completion is what it had driven by then | CARLA leaderboard: a route deviation ends the route |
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

**Yield rule** (the computation is :mod:`nmp_sumo.dataset.yield_rule`; the conflict finding is
:mod:`nmp_sumo.dataset.conflicts`, shared with the yield term of the planning loss's gamma): at
each yielding entry, a vehicle has priority when it is on an internal lane of the same junction
(already inside), or when the link it takes through that junction (the one of the first internal
lane it is logged on) is major at the ego's entry — unsignalised ``M``/``O``, or a
signalised link that shows protected green ``G``; vehicles from the ego's own edge are not
crossing traffic.  Candidates are the vehicles inside the junction at the entry and those that
enter it up to ``ENCOUNTER_HORIZON`` = 5 s after the ego has left it (SUMO's SSM device keeps an
encounter 5 s, ``device.ssm.extratime``).  The conflict area is where the centre lines of the
two connections' internal lanes come within the sum of the two half widths; each vehicle's
arclength along its own connection (from lane, internal lanes, to lane) is its box centre
projected on it while it is on one of those lanes, and its distance driven from there on the
steps before or after.  PET is then the time from the ego's rear leaving the area to the
priority vehicle's front entering it; DRAC is the larger of that vehicle's ``v^2 / (2 d)`` at
the ego's entry into the area and its hardest logged braking while the ego held the area.  An
entry counts once however many vehicles it forced.  A priority vehicle that entered the area
before the ego did means the ego yielded: no failure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from nmp_sumo.config import GridConfig, get_preset
from nmp_sumo.geometry import boxes_overlap, world_to_ego
from nmp_sumo.dataset.conflicts import (ENCOUNTER_HORIZON, connection_lanes, connection_path, junction_entries,
                                        link_of, link_state, must_yield, priority_vehicles, signal_states,
                                        track)
from nmp_sumo.dataset.yield_rule import Encounter, YieldRuleConfig, conflict_area, encounter, is_failure
from nmp_sumo.sensors.hdmap.polyline import segments_intersect
from nmp_sumo.sensors.hdmap.queries import RED_STATES, MapQueries
from nmp_sumo.sensors.hdmap.vector import VectorMap
from nmp_sumo.sim.state import Collision, WorldState

STOPPED_SPEED = 0.05  # [m/s] nuPlan's stopped threshold
TTC_THRESHOLD = 0.95  # [s] nuPlan time_to_collision_within_bound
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
            c = link_of(vm, str(vm.lane_ids[vm.stop_lane[si]]), via) if via else -1
            if c >= 0 and vm.link_tls[c]:  # the link the ego then took: its own signal
                red = link_state(vm, c, sig) in RED_STATES  # (a red straight beside a green arrow)
            else:  # not resolved (off its lanes, the episode ended): every link of the lane red
                if red_all is None:
                    red_all = set(queries.red_stop_lines(states[k].signals).tolist())
                red = int(si) in red_all
            if red:
                n += 1
                break
    return n


def _yielding_entries(states, vm: VectorMap) -> list[tuple[int, int]]:
    """``(step index, link)`` of every junction entry of the ego through a link that must yield
    (:func:`nmp_sumo.dataset.conflicts.must_yield` under the signals of the entry step)."""
    return [(k, c) for k, c in junction_entries(vm, [s.ego.lane for s in states])
            if must_yield(vm, c, signal_states(states[k].signals))]


@dataclass(frozen=True)
class YieldEncounter:
    """A priority vehicle at the conflict area of one of the ego's yielding entries."""

    step: int  # index into the states of the ego's junction entry
    link: int  # the ego's connection (VectorMap link index)
    other_id: str
    other_link: int  # the priority vehicle's connection through the same junction
    area: tuple[float, float, float, float]  # [m] conflict area on the ego's / other's path (in, out, in, out)
    result: Encounter


def yield_encounters(states, vm: VectorMap, horizon: float = ENCOUNTER_HORIZON) -> list[YieldEncounter]:
    """Every priority vehicle whose path through the junction crosses or merges with the
    ego's connection at one of the ego's yielding entries, with PET and DRAC (rule in the
    module doc): vehicles inside the junction at the entry, and vehicles that enter it through
    a major link until ``horizon`` [s] after the ego has left the junction."""
    entries = _yielding_entries(states, vm)
    if not entries:
        return []
    index = [dict(zip(s.actors.ids.tolist(), range(len(s.actors)))) for s in states]
    dt = _dt(states)
    pad = int(round(horizon / dt))
    ego_id = states[0].ego.id
    out = []
    for k, c in entries:
        e_path, e_from_len, e_via = connection_path(vm, c)
        if not e_via:
            continue
        e_via_ids = {str(vm.lane_ids[v]) for v in e_via}
        e_internal = np.concatenate([vm.lane_polyline(v) for v in e_via])
        k_exit = next((i for i in range(k, len(states)) if states[i].ego.lane not in e_via_ids), len(states))
        e_on = connection_lanes(vm, c, e_via)
        window = range(max(0, k - pad), min(len(states), k_exit + pad))
        ego = states[k].ego
        for i, j, vid, oc in priority_vehicles(states, index, vm, ego_id, c, k,
                                                range(max(window.start, k - 1), window.stop)):
            a = states[i].actors
            o_path, o_from_len, o_via = connection_path(vm, oc)
            o_internal = np.concatenate([vm.lane_polyline(v) for v in o_via])
            area = conflict_area(e_internal, o_internal, 0.5 * (ego.width + float(a.width[j])))
            if area is None:
                continue
            area = (e_from_len + area[0], e_from_len + area[1], o_from_len + area[2], o_from_len + area[3])
            o_on = connection_lanes(vm, oc, o_via)
            et = track(states, index, ego_id, window, e_path, e_on, ego.length, area[0], area[1])
            ot = track(states, index, vid, range(max(0, k - pad), min(len(states), i + 3 * pad)),
                       o_path, o_on, float(a.length[j]), area[2], area[3])
            if et is None or ot is None:
                continue
            out.append(YieldEncounter(k, c, vid, oc, area, encounter(et, ot)))
    return out


def failures_to_yield(states, vm: VectorMap, cfg: YieldRuleConfig = YieldRuleConfig(),
                      encounters: list[YieldEncounter] | None = None) -> int:
    """Yielding junction entries after which a priority vehicle arrived within the PET
    threshold or needed a DRAC above its threshold (rule in the module doc)."""
    enc = yield_encounters(states, vm) if encounters is None else encounters
    return len({e.step for e in enc if is_failure(e.result, cfg)})


def pet_drac(encounters: list[YieldEncounter]) -> tuple[float, float]:
    """(min PET [s], max DRAC [m/s^2]) over the encounters in which the ego entered the
    conflict area first; NaN when there is none."""
    first = [e.result for e in encounters if e.result.ego_entered_first]
    pets = [r.pet for r in first if not math.isnan(r.pet)]
    dracs = [r.drac for r in first if not math.isnan(r.drac)]
    return (min(pets) if pets else float("nan"), max(dracs) if dracs else float("nan"))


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
    min_pet: float = float("nan")  # [s] smallest post-encroachment time after a yielding entry
    max_drac: float = float("nan")  # [m/s^2] largest deceleration a priority vehicle needed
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
    escapes: int = 0  # planner calls ranked by the standstill escape (nmp's guard, guard.escape_after)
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
    encounters = yield_encounters(states, vm)
    m.failures_to_yield = failures_to_yield(states, vm, encounters=encounters)
    m.min_pet, m.max_drac = pet_drac(encounters)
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
