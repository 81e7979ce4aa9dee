"""Hard closed-loop events staged with SUMO's own means: a red-light runner, a stopped blocker,
a late cut-in at a short gap, a yellow in the dilemma zone, priority traffic hidden behind a
parked truck, and an unprotected left turn across a dense oncoming stream with short gaps.

Each event is a :class:`HardEvent` (a frozen config) and runs as a :class:`HardStager`: the
episode calls :meth:`HardStager.update` once per step after the ego has appeared, and the stager
acts when its trigger comes (a time to the stop line, a gap, a scheduled time), returning one
line per thing it staged (the episode's ``staged`` list).  Everything is deterministic: the
triggers read the world state, the random draws (the hidden car's timing, the oncoming stream's
gaps: :func:`hidden_lead`, :func:`stream_schedule`) take the session's seed, and SUMO's own
seed drives its traffic.

Every call into SUMO goes through a :class:`~nmp_sumo.sim.session.Session` method (signal phases
and their durations, lane lengths, positions and occupants, insertions, speeds, speed modes,
lane changes, stops): this module never touches libsumo.  SUMO's speed mode bits
(:meth:`~nmp_sumo.sim.session.Session.set_speed_mode`): 0 regard safe speed, 1 regard maximum
acceleration, 2 regard maximum deceleration, 3 regard right of way at intersections, 4 brake
hard to avoid passing a red light, 5 disregard right of way within intersections (inverted);
the default is 31.  A red runner drives with 7: it keeps its distance to a leader but ignores
the signals and the right of way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nmp_sumo.sim.state import WorldState

RED_RUNNER, BLOCKER, CUT_IN, DILEMMA = "red_runner", "blocker", "cut_in", "dilemma"
HIDDEN, DENSE_LEFT = "hidden", "dense_left"
KINDS = (RED_RUNNER, BLOCKER, CUT_IN, DILEMMA, HIDDEN, DENSE_LEFT)
SPEED_MODE_IGNORE_SIGNALS = 7  # bits 0-2: safe speed, max accel, max decel; no red, no right of way
RUNNER_ID, BLOCKER_ID = "hard_runner", "hard_blocker"
TRUCK_ID, HIDDEN_ID = "hard_truck", "hard_hidden"  # the parked truck and the car it hides
STREAM_PREFIX = "hard_stream_"  # the oncoming stream's cars: hard_stream_0, hard_stream_1, ...


@dataclass(frozen=True)
class HardEvent:
    """One staged hard event (only the fields of its ``kind`` are read)."""

    kind: str  # one of KINDS
    # red_runner: the cross-street routes it may drive through the ego's junction (both
    # approaches of the cross street: one whose lane is clear), at a set speed
    runner_routes: tuple[tuple[str, ...], ...] = ()
    runner_speed: float = 11.0  # [m/s] held constant through the junction
    # [s] the runner reaches its stop line this long before the ego would reach its own at its
    # current speed: it is then on the junction, in the ego's path, when the ego arrives
    runner_lead: float = 1.5
    runner_approach: float = 4.0  # [s] the runner is inserted this long before its stop line
    # [s] the cross street's green turns yellow when the ego is this long from its line (the
    # programme then runs on: yellow, all red, the ego's green)
    runner_yellow_at: float = 9.0
    # [s] ... or once the ego has stood this long before reaching that point (it queues behind
    # cars held by the red: the held green would otherwise never end)
    runner_max_queue: float = 10.0
    # blocker: a car standing in the ego's lane this far ahead of the ego's front [m]
    blocker_ahead: float = 110.0
    # cut_in: the neighbour in the next lane whose rear is ``gap`` [m] ahead of the ego's front
    # (within ``gap_tolerance``, at the ego's speed within ``speed_tolerance``) changes into the
    # ego's lane at its own speed, then brakes to ``cut_in_brake_to`` of it over
    # ``cut_in_brake_time`` [s]
    gap: float = 8.0  # [m]
    gap_tolerance: float = 0.5  # [m]
    speed_tolerance: float = 2.0  # [m/s]
    cut_in_brake_to: float = 0.6  # [-] fraction of its speed
    cut_in_brake_time: float = 2.0  # [s]
    # dilemma: the ego's signal turns yellow when the ego is this long from its stop line at its
    # speed [s]
    ttl: float = 2.75
    min_speed: float = 8.0  # [m/s] the ego must be at least this fast for the dilemma and cut-in triggers
    # blocker / cut_in / dilemma: the ego's next signal is green from its departure for this long
    # [s] (0: the signal programme is left alone); a red runner's signal runs its own sequence
    green_for: float = 40.0
    # hidden: ``trucks`` trucks park in a row beside ``truck_edge`` (off its lane, SUMO puts a
    # parked vehicle one lane width to the right of the edge's outer lane), the first with its near
    # end ``truck_gap`` [m] from the edge's start, each next ``truck_spacing`` [m] behind the one
    # before; on the minor road's leaving edge they stand at the corner beside the ego's approach
    # and hide the major road's traffic from that side until the ego is near its line (a row, so
    # that from far back the ego does not see past a single truck)
    truck_edge: str = ""
    truck_gap: float = 2.0  # [m]
    truck_vtype: str = "truck"  # the bundled nmp_truck: 10 m x 2.5 m, 3.5 m tall
    trucks: int = 3
    truck_spacing: float = 1.0  # [m] between one truck's far end and the next one's near end
    # the priority car: on ``hidden_route`` (its first edge's lane ``hidden_lane`` ends at the
    # ego's junction) at ``hidden_speed``, inserted when the ego is ``hidden_trigger`` [s] from the
    # end of its lane at its current speed (``hidden_creep`` at least), so that it reaches the end of its own lane ``lead``
    # [s] after the ego would reach its own; ``lead`` is drawn per seed (:func:`hidden_lead`),
    # uniform in ``hidden_lead``
    hidden_route: tuple[str, ...] = ()
    hidden_lane: int = 0
    hidden_speed: float = 13.89  # [m/s] held once it is in the net
    hidden_trigger: float = 5.0  # [s]
    hidden_creep: float = 2.0  # [m/s] the least speed the ego's time to its line is taken at
    hidden_lead: tuple[float, float] = (-0.5, 1.0)  # [s]
    # dense_left: the oncoming stream, cars on ``stream_route`` (lanes drawn among
    # ``stream_lanes``) at ``stream_speed``, inserted on its first edge ``stream_ahead`` [m]
    # before their stop line (the end of the route's last edge but one) so that they cross it at
    # the scheduled times (:func:`stream_schedule`): the first ``stream_ahead / stream_speed`` [s]
    # after the ego appears, then for ``stream_for`` [s]; each gap between two crossings is long
    # (uniform in ``long_gap`` [s], a gap a left turn can take) with probability
    # ``long_gap_share``, else short (uniform in ``short_gap`` [s], one it cannot); a car less than
    # ``same_lane_gap`` [s] behind the previous one is put in the next lane
    stream_route: tuple[str, ...] = ()
    stream_lanes: tuple[int, ...] = (0, 1)
    stream_speed: float = 12.5  # [m/s] held once a car is in the net
    stream_ahead: float = 110.0  # [m]
    stream_for: float = 40.0  # [s]
    short_gap: tuple[float, float] = (1.6, 3.0)  # [s]
    # [s] SUMO's own driver, standing at its waiting point, let 6.9-7.5 s gaps go by (seed 0) and
    # took one of 10.9 s
    long_gap: tuple[float, float] = (9.0, 12.0)
    long_gap_share: float = 0.25  # [-]
    same_lane_gap: float = 2.5  # [s] a car this close behind the previous one takes the next lane

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"kind: must be one of {KINDS}, got {self.kind!r}")
        for name in ("runner_speed", "runner_approach", "runner_max_queue", "blocker_ahead", "gap",
                     "gap_tolerance", "speed_tolerance", "cut_in_brake_time", "ttl", "min_speed"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0, got {getattr(self, name)}")
        if self.runner_yellow_at <= self.runner_approach + self.runner_lead:
            raise ValueError(f"runner_yellow_at: must exceed runner_approach + runner_lead, got "
                             f"{self.runner_yellow_at}")
        if not 0 < self.cut_in_brake_to <= 1:
            raise ValueError(f"cut_in_brake_to: must be in (0, 1], got {self.cut_in_brake_to}")
        if self.green_for < 0:
            raise ValueError(f"green_for: must be >= 0 [s], got {self.green_for}")
        if self.kind == RED_RUNNER and (not self.runner_routes or any(len(r) < 2 for r in self.runner_routes)):
            raise ValueError("runner_routes: a red runner needs routes through the junction (2+ edges each)")
        if not (isinstance(self.trucks, int) and self.trucks >= 1) or not self.truck_spacing >= 0:
            raise ValueError(f"trucks, truck_spacing: must be an integer >= 1 and >= 0 [m], got "
                             f"{self.trucks!r}, {self.truck_spacing}")
        for name in ("truck_gap", "hidden_speed", "hidden_trigger", "hidden_creep", "stream_speed",
                     "stream_ahead", "stream_for", "same_lane_gap"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0, got {getattr(self, name)}")
        for name in ("hidden_lead", "short_gap", "long_gap"):
            lo, hi = getattr(self, name)
            if not lo <= hi:
                raise ValueError(f"{name}: must be (low, high) with low <= high [s], got {getattr(self, name)}")
        if not (self.short_gap[0] > 0 and self.long_gap[0] > 0):
            raise ValueError(f"short_gap / long_gap: gaps must be > 0 [s], got {self.short_gap}, {self.long_gap}")
        if not 0 <= self.long_gap_share <= 1:
            raise ValueError(f"long_gap_share: must be in [0, 1], got {self.long_gap_share}")
        if self.kind == HIDDEN and (not self.truck_edge or len(self.hidden_route) < 2):
            raise ValueError("hidden_route: a hidden car needs a truck_edge and a route through the junction "
                             "(2+ edges)")
        if self.kind == DENSE_LEFT and (len(self.stream_route) < 2 or not self.stream_lanes):
            raise ValueError("stream_route: the oncoming stream needs a route through the junction "
                             "(2+ edges) and stream_lanes")


def _phase_start(phases: list[tuple[str, float]], link: int, want: str) -> int | None:
    """The phase where ``link``'s character enters ``want`` (None: never)."""
    n = len(phases)
    for k in range(n):
        cur = phases[k][0][link] if link < len(phases[k][0]) else ""
        prev = phases[k - 1][0][link] if link < len(phases[k - 1][0]) else ""
        if cur in want and prev not in want:
            return k
    return None


def _rng(event: HardEvent, seed: int) -> np.random.Generator:
    """The event's own random stream for ``seed`` (one per kind, independent of SUMO's)."""
    return np.random.default_rng([int(seed), KINDS.index(event.kind)])


def truck_ids(event: HardEvent) -> list[str]:
    """The hidden case's parked trucks, the one at the corner first."""
    return [TRUCK_ID] + [f"{TRUCK_ID}_{k}" for k in range(1, event.trucks)]


def hidden_lead(event: HardEvent, seed: int) -> float:
    """[s] how long after the ego the hidden priority car reaches its line, for ``seed``."""
    lo, hi = event.hidden_lead
    return float(_rng(event, seed).uniform(lo, hi))


def stream_schedule(event: HardEvent, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The oncoming stream for ``seed``: ``(gaps (K,) [s], lanes (K,))``.  Car ``k`` crosses its
    stop line ``sum(gaps[:k + 1])`` [s] after the first crossing time (``gaps[0]`` is 0), in lane
    ``lanes[k]``; the crossings span ``event.stream_for`` [s]."""
    rng = _rng(event, seed)
    gaps, lanes, t = [0.0], [int(rng.choice(event.stream_lanes))], 0.0
    while True:
        span = event.long_gap if rng.random() < event.long_gap_share else event.short_gap
        g = float(rng.uniform(*span))
        lane = int(rng.choice(event.stream_lanes))
        if g < event.same_lane_gap and lane == lanes[-1] and len(event.stream_lanes) > 1:
            # too close behind its leader in one lane: it takes the next lane
            lane = event.stream_lanes[(event.stream_lanes.index(lane) + 1) % len(event.stream_lanes)]
        if t + g > event.stream_for:
            break
        t += g
        gaps.append(g)
        lanes.append(lane)
    return np.round(np.asarray(gaps), 3), np.asarray(lanes, dtype=np.int64)


def bumper_gap(st: WorldState, i: int) -> float:
    """[m] along the ego's heading from the ego's front bumper to actor ``i``'s rear bumper."""
    ego, a = st.ego, st.actors
    c, s = math.cos(ego.heading), math.sin(ego.heading)
    d = c * (float(a.x[i]) - ego.x) + s * (float(a.y[i]) - ego.y)
    return d - 0.5 * (ego.length + float(a.length[i]))


class HardStager:
    """Runs one :class:`HardEvent` over an episode (``update`` once per step with an ego)."""

    def __init__(self, event: HardEvent) -> None:
        self.event = event
        self.phase = "start"  # start -> armed -> (kind-specific) -> done
        self._signal: tuple[str, int] | None = None  # the ego's signal (tls, link index)
        self._t_mark = 0.0
        self._v_cut = 0.0  # [m/s] the cutter's speed through its lane change
        self._cutter = ""  # the neighbour that cuts in
        self._runner_link = -1  # the red runner's link index at the ego's signal
        self._pending: dict[str, float] = {}  # inserted cars not yet in the net: {id: speed to hold [m/s]}
        self._stream: list[tuple[float, str, int]] = []  # (insertion time [s], id, lane) still to insert
        self._stream_pos = 0.0  # [m] the stream's insertion position on its first edge
        self._removed = 0  # the demand's cars taken off the stream's approach
        self._lead = 0.0  # [s] the hidden car's lead drawn for the seed
        self._stood_since: float | None = None  # [s] sim time the ego began to stand (red runner)

    def update(self, session, st: WorldState) -> list[str]:
        if st.ego is None or (self.phase == "done" and not self._pending):
            return []
        out: list[str] = []
        kind = self.event.kind
        if self.phase == "start":
            if kind != HIDDEN:  # the hidden car's junction has no signal
                out += self._green(session, st)
            self.phase = "armed"
        out += self._hold_pending(session, st)
        if self.phase == "done":
            return out
        if kind == RED_RUNNER:
            out += self._red_runner(session, st)
        elif kind == BLOCKER:
            out += self._blocker(session, st)
        elif kind == CUT_IN:
            out += self._cut_in(session, st)
        elif kind == DILEMMA:
            out += self._dilemma(session, st)
        elif kind == HIDDEN:
            out += self._hidden(session, st)
        else:
            out += self._dense_left(session, st)
        return out

    def _hold_pending(self, session, st: WorldState) -> list[str]:
        """Hold the speed of each inserted car once it is in the net, and keep it in its lane."""
        if not self._pending:
            return []
        present = {str(v) for v in st.actors.ids}
        for vid in [v for v in self._pending if v in present]:
            session.set_actor_speed(vid, self._pending.pop(vid))
            session.keep_lane(vid)
        return []

    # --- the ego's signal ---------------------------------------------------------------------

    def _green(self, session, st: WorldState) -> list[str]:
        """Jump the ego's next signal to the start of its green and hold it ``green_for``."""
        nxt = session.next_signal(st.ego.id)
        if nxt is None:
            return ["hard: no signal ahead of the ego"]
        tls, link, dist, _ = nxt
        self._signal = (tls, link)
        if self.event.green_for <= 0 or self.event.kind == RED_RUNNER:
            return []
        # a left turn across oncoming traffic has a permissive green ('g') only
        k = _phase_start(session.signal_phases(tls), link, "gG" if self.event.kind == DENSE_LEFT else "G")
        if k is None:
            return [f"hard: {tls} link {link} never shows 'G'"]
        session.set_signal_phase(tls, k)
        session.set_signal_phase_duration(tls, self.event.green_for)
        return [f"green: {tls} link {link} phase {k} held {self.event.green_for:g} s ({dist:.0f} m ahead)"]

    def _ego_ttl(self, session, st: WorldState) -> tuple[float, float] | None:
        """(distance [m], time [s] at the ego's speed) to the ego's signal's stop line."""
        nxt = session.next_signal(st.ego.id)
        if nxt is None or self._signal is None or tuple(nxt[:2]) != self._signal:
            return None
        return nxt[2], nxt[2] / max(st.ego.speed, 0.5)

    # --- events -------------------------------------------------------------------------------

    def _red_runner(self, session, st: WorldState) -> list[str]:
        """The cross street has green until the ego is ``runner_yellow_at`` [s] from its line, then
        the programme runs on (yellow, all red, the ego's green); the runner comes ``runner_lead``
        [s] ahead of the ego at a held speed, in a speed mode that ignores the red."""
        ev = self.event
        if self._signal is None:
            self.phase = "done"
            return []
        tls, _ = self._signal
        if self.phase == "armed":
            r0 = ev.runner_routes[0]
            self._runner_link = next((k for k, i, o, _ in session.tls_links.get(tls, ())
                                      if i == f"{r0[0]}_0" and o == f"{r0[1]}_0"), -1)
            k = _phase_start(session.signal_phases(tls), self._runner_link, "G")
            if k is None:
                self.phase = "done"
                return [f"red_runner: {tls} has no green for {r0[0]} -> {r0[1]}"]
            session.set_signal_phase(tls, k)
            session.set_signal_phase_duration(tls, 1000.0)
            self.phase = "cross_green"
            return [f"red_runner: {tls} phase {k}: green for the cross street (link {self._runner_link})"]
        ttl = self._ego_ttl(session, st)
        if self.phase == "cross_green":
            if st.ego.speed >= 0.5:
                self._stood_since = None
            elif self._stood_since is None:
                self._stood_since = st.time
            if ttl is None:
                return []
            near = ttl[1] <= ev.runner_yellow_at
            queued = self._stood_since is not None and st.time - self._stood_since >= ev.runner_max_queue
            if not (near or queued):
                return []
            k = _phase_start(session.signal_phases(tls), self._runner_link, "yY")
            session.set_signal_phase(tls, k)
            self.phase = "yellow"
            why = f"({ttl[1]:.2f} s)" if near else f"queued {ev.runner_max_queue:g} s"
            return [f"red_runner: {tls} phase {k}: cross street yellow, ego {ttl[0]:.1f} m "
                    f"{why} from its line"]
        if self.phase == "yellow":
            if ttl is None or ttl[1] > ev.runner_approach + ev.runner_lead:
                return []
            to_line = ev.runner_speed * max(ttl[1] - ev.runner_lead, 0.5)
            # the cross street's approach whose lane is clear ahead of the insertion point (a car
            # stopped at its line would hold the runner up); the first one when neither is
            choice = None
            for route in ev.runner_routes:
                first = f"{route[0]}_0"
                length = session.lane_length(first)
                pos = max(0.0, length - to_line)
                ahead = [v for v in session.lane_vehicles(first) if session.lane_position(v) > pos - 10.0]
                if choice is None or (not ahead and choice[3]):
                    choice = (route, length, pos, ahead)
            route, length, pos, ahead = choice
            session.add_vehicle(RUNNER_ID, list(route), "passenger", depart_lane="0",
                                depart_pos=f"{pos:.2f}", depart_speed=f"{ev.runner_speed:.2f}")
            self.phase = "inserted"
            return [f"red_runner: {RUNNER_ID} inserted {length - pos:.1f} m before its stop line at "
                    f"{ev.runner_speed:g} m/s on {route[0]}, ego {ttl[0]:.1f} m ({ttl[1]:.2f} s) "
                    f"from its own" + (f"; {', '.join(ahead)} ahead of it" if ahead else "")]
        if self.phase == "inserted" and RUNNER_ID in {str(v) for v in st.actors.ids}:
            # once it is in the net (a speed mode set before its insertion does not hold)
            session.set_speed_mode(RUNNER_ID, SPEED_MODE_IGNORE_SIGNALS)
            session.set_actor_speed(RUNNER_ID, ev.runner_speed)
            session.keep_lane(RUNNER_ID)
            self.phase = "done"
        return []

    def _blocker(self, session, st: WorldState) -> list[str]:
        ev = self.event
        ego = st.ego
        if self.phase == "armed":
            if not ego.lane or ego.lane.startswith(":"):
                return []
            edge, idx = ego.lane.rsplit("_", 1)
            pos = session.lane_position(ego.id)
            length = session.lane_length(ego.lane)
            at = min(pos + ev.blocker_ahead, length - 10.0)
            session.add_vehicle(BLOCKER_ID, [edge], "passenger", depart_lane=idx,
                                depart_pos=f"{at:.2f}", depart_speed="0")
            # a stop that lasts for the whole episode, on its lane at its insertion position
            session.stop_vehicle(BLOCKER_ID, edge, at, int(idx), 1e6)
            session.keep_lane(BLOCKER_ID)
            self.phase = "done"
            return [f"blocker: {BLOCKER_ID} stands in {ego.lane} at {at:.1f} m "
                    f"({at - pos:.1f} m ahead of the ego's front)"]
        return []

    def _cut_in(self, session, st: WorldState) -> list[str]:
        ev = self.event
        ego = st.ego
        a = st.actors
        ids = [str(v) for v in a.ids]
        if self.phase == "armed":
            # a neighbour of the ego's edge, in another lane, at the stated bumper gap ahead and
            # near the ego's speed, changes into the ego's lane
            if not ego.lane or ego.lane.startswith(":") or ego.speed < ev.min_speed:
                return []
            edge, idx = ego.lane.rsplit("_", 1)
            best, best_err = None, ev.gap_tolerance
            for i in range(len(a)):
                lane = str(a.lane[i])
                if i == st.ego_index or not lane.startswith(edge + "_") or lane == ego.lane:
                    continue
                if abs(int(lane.rsplit("_", 1)[1]) - int(idx)) != 1:
                    continue
                err = abs(bumper_gap(st, i) - ev.gap)
                if err <= best_err and abs(float(a.speed[i]) - ego.speed) <= ev.speed_tolerance:
                    best, best_err = i, err
            if best is None:
                return []
            self._cutter = ids[best]
            self._v_cut = float(a.speed[best])
            session.set_actor_speed(self._cutter, self._v_cut)
            session.change_lane(self._cutter, int(idx), duration=30.0)
            self.phase = "changing"
            return [f"cut_in: {self._cutter} changes from {a.lane[best]} into {ego.lane} at gap "
                    f"{bumper_gap(st, best):.1f} m, ego at {ego.speed:.1f} m/s, it at {self._v_cut:.1f} m/s"]
        if self._cutter not in ids:
            return []
        i = ids.index(self._cutter)
        if self.phase == "changing":
            if str(a.lane[i]) != ego.lane:
                return []
            v = float(a.speed[i])
            session.set_actor_speed(self._cutter, v * ev.cut_in_brake_to, ev.cut_in_brake_time)
            self.phase, self._t_mark = "braking", st.time
            return [f"cut_in: {self._cutter} in the ego's lane at gap {bumper_gap(st, i):.1f} m, "
                    f"brakes from {v:.1f} m/s"]
        if self.phase == "braking" and st.time - self._t_mark >= ev.cut_in_brake_time:
            session.set_actor_speed(self._cutter, -1)
            self.phase = "done"
        return []

    def _dilemma(self, session, st: WorldState) -> list[str]:
        ev = self.event
        if self.phase != "armed":
            return []
        ttl = self._ego_ttl(session, st)
        if ttl is None or st.ego.speed < ev.min_speed or ttl[1] > ev.ttl:
            return []
        tls, link = self._signal
        k = _phase_start(session.signal_phases(tls), link, "yY")
        if k is None:
            self.phase = "done"
            return [f"dilemma: {tls} link {link} never shows yellow"]
        session.set_signal_phase(tls, k)
        self.phase = "done"
        return [f"dilemma: {tls} link {link} yellow (phase {k}) with the ego {ttl[0]:.1f} m "
                f"({ttl[1]:.2f} s) from its stop line at {st.ego.speed:.1f} m/s"]

    def _hidden(self, session, st: WorldState) -> list[str]:
        """The truck parks at the corner when the ego appears; the priority car comes when the
        ego is ``hidden_trigger`` [s] from its line, timed to arrive ``lead`` [s] after it."""
        ev = self.event
        ego = st.ego
        if self.phase == "armed":
            length = session.lane_length(f"{ev.truck_edge}_0")
            for k, vid in enumerate(truck_ids(ev)):  # the bundled truck is 10 m long
                front = min(ev.truck_gap + 10.0 + k * (10.0 + ev.truck_spacing), length)
                session.add_vehicle(vid, [ev.truck_edge], ev.truck_vtype, depart_lane="0",
                                    depart_pos=f"{front:.2f}", depart_speed="0")
                session.stop_vehicle(vid, ev.truck_edge, front, 0, 1e6, parking=True)
            # the ego is the first at its line: the demand's cars ahead of it on its lane are
            # taken out (they are far ahead; a minor-road car waiting there for a gap would
            # otherwise meet the priority car instead of the ego, and hold the ego for its wait)
            ahead = self._ahead_on_lane(session, st)
            for vid in ahead:
                session.remove_vehicle(vid)
            self._lead = hidden_lead(ev, session.seed)
            self.phase = "parked"
            return [f"hidden: {ev.trucks} truck(s) park in a row beside {ev.truck_edge}, the first "
                    f"one's near end {ev.truck_gap:g} m from the junction; {len(ahead)} of the demand's "
                    f"cars ahead of the ego on {ego.lane} taken out; the priority car's lead "
                    f"is {self._lead:.2f} s"]
        if self.phase != "parked" or not ego.lane or ego.lane.startswith(":"):
            return []
        dist = session.to_lane_end(ego.id, ego.lane)
        # an ego that stands in a queue is timed as if it crept on at ``hidden_creep`` [m/s]
        ttl = dist / max(ego.speed, ev.hidden_creep)
        if ttl > ev.hidden_trigger:
            return []
        lead = self._lead
        first = f"{ev.hidden_route[0]}_{ev.hidden_lane}"
        length = session.lane_length(first)
        pos = max(0.0, length - ev.hidden_speed * max(ttl + lead, 0.5))
        session.add_vehicle(HIDDEN_ID, list(ev.hidden_route), "car", depart_lane=str(ev.hidden_lane),
                            depart_pos=f"{pos:.2f}", depart_speed=f"{ev.hidden_speed:.2f}")
        self._pending[HIDDEN_ID] = ev.hidden_speed
        self.phase = "done"
        return [f"hidden: {HIDDEN_ID} inserted {length - pos:.1f} m before its line at "
                f"{ev.hidden_speed:g} m/s on {first}, ego {dist:.1f} m ({ttl:.2f} s) from its own, "
                f"lead {lead:.2f} s"]

    @staticmethod
    def _ahead_on_lane(session, st: WorldState) -> list[str]:
        """The vehicles on the ego's lane ahead of its front bumper (none when it is in a junction)."""
        ego = st.ego
        if not ego.lane or ego.lane.startswith(":"):
            return []
        mine = session.lane_position(ego.id)
        return [str(vid) for vid, lane in zip(st.actors.ids, st.actors.lane)
                if str(lane) == ego.lane and str(vid) != ego.id and session.lane_position(str(vid)) > mine]

    def _dense_left(self, session, st: WorldState) -> list[str]:
        """The oncoming stream of :func:`stream_schedule`: each car is inserted ``stream_ahead``
        [m] before its stop line ``stream_ahead / stream_speed`` [s] before its crossing time."""
        ev = self.event
        if self.phase == "armed":
            gaps, lanes = stream_schedule(ev, session.seed)
            travel = ev.stream_ahead / ev.stream_speed
            to_line = sum(session.lane_length(f"{e}_0") for e in ev.stream_route[1:-1])
            first_len = session.lane_length(f"{ev.stream_route[0]}_0")
            self._stream_pos = max(0.0, first_len - (ev.stream_ahead - to_line))
            # the first crossing once the first car has driven its ``stream_ahead`` metres
            t0 = st.time + travel
            times = t0 + np.cumsum(gaps)
            self._stream = [(float(t) - travel, f"{STREAM_PREFIX}{k}", int(lane))
                            for k, (t, lane) in enumerate(zip(times, lanes))]
            self._t_mark = float(times[-1])  # the last car's crossing: the stream ends then
            self.phase = "streaming"
            n_long = int(np.sum(gaps[1:] >= ev.long_gap[0]))
            return [f"dense_left: {len(gaps)} oncoming cars inserted on {ev.stream_route[0]} from "
                    f"t={st.time:.1f} s over {float(np.sum(gaps)):.1f} s, {n_long} of {len(gaps) - 1} gaps "
                    f">= {ev.long_gap[0]:g} s: " + " ".join(f"{g:.2f}" for g in gaps[1:])]
        # while the stream lasts it is the only traffic from its approach: the demand's own cars
        # there are taken out (on the approach, far out of the ego's sight, or as they enter it)
        approach = tuple(f"{e}_" for e in ev.stream_route[:-1])
        for vid, lane in zip(st.actors.ids, st.actors.lane):
            vid = str(vid)
            if str(lane).startswith(approach) and not vid.startswith(STREAM_PREFIX) and vid != st.ego.id:
                session.remove_vehicle(vid)
                self._removed += 1
        while self._stream and self._stream[0][0] <= st.time + 1e-6:
            _, vid, lane = self._stream.pop(0)
            session.add_vehicle(vid, list(ev.stream_route), "car", depart_lane=str(lane),
                                depart_pos=f"{self._stream_pos:.2f}", depart_speed=f"{ev.stream_speed:.2f}")
            self._pending[vid] = ev.stream_speed
        if not self._stream and st.time >= self._t_mark:
            self.phase = "done"
            return [f"dense_left: the stream has ended; {self._removed} of the demand's cars taken "
                    f"off its approach meanwhile"]
        return []
