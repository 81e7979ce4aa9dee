"""Closed-loop metrics and scores against hand-made episodes (no SUMO run; nets from netconvert)."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.closedloop.metrics import (ACTIVE_FRONT, ACTIVE_LATERAL, ACTIVE_REAR, STOPPED_EGO,
                                         STOPPED_TRACK, EpisodeTrace, classify_collision,
                                         episode_metrics, failures_to_yield, pet_drac, red_light_violations,
                                         trace_from_log, yield_encounters)
from nmp_sumo.dataset.yield_rule import conflict_area
from nmp_sumo.sensors.hdmap.polyline import polyline_length
from nmp_sumo.closedloop.scores import cls_score, driving_score
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.vector import load_vector_map, via_chain
from nmp_sumo.sim.log import LogWriter, read_log
from nmp_sumo.sim.state import Actors, EgoState, SignalLink, WorldState

FIX = Path(__file__).parent / "fixtures" / "hdmap"


def _netconvert(out: Path, nod: str, edg: str) -> Path:
    exe = Path(sys.executable).parent / "netconvert"
    exe = str(exe) if exe.exists() else shutil.which("netconvert")
    subprocess.run([exe, "-n", str(FIX / nod), "-e", str(FIX / edg), "-o", str(out),
                    "--offset.disable-normalization", "true", "--no-warnings", "true",
                    "--no-turnarounds", "true"], check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def straight(straight_net):
    vm = load_vector_map(straight_net)
    return vm, MapQueries(vm)


@pytest.fixture(scope="module")
def cross(tmp_path_factory):
    vm = load_vector_map(_netconvert(tmp_path_factory.mktemp("cl_cross") / "cross.net.xml",
                                     "cross.nod.xml", "cross.edg.xml"))
    return vm, MapQueries(vm)


def _state(step, ego, others=(), signals=(), lane="E_0", route=("E",), accel=0.0, yaw_rate=0.0,
           collisions=()):
    """ego / others: (id, x, y, heading, speed[, length, width, lane])."""
    rows = [("ego", *ego, 4.5, 1.8, lane)] + [tuple(o) + (4.5, 1.8, "E_1")[len(o) - 5:] for o in others]
    n = len(rows)
    col = lambda k, dt=np.float64: np.array([r[k] for r in rows], dtype=dt)  # noqa: E731
    acc = np.zeros(n)
    acc[0] = accel
    yr = np.zeros(n)
    yr[0] = yaw_rate
    actors = Actors(col(0, object), np.array(["car"] * n, object), np.array(["passenger"] * n, object),
                    col(1), col(2), col(3), col(5), col(6), np.full(n, 1.5), col(4), acc, yr, col(7, object))
    x, y, h, v = ego
    e = EgoState("ego", x, y, h, v, accel, yaw_rate, yaw_rate / v if v > 0.5 else 0.0, 4.5, 1.8, lane,
                 tuple(route), 0, "external")
    return WorldState(step, round(0.1 * step, 6), actors, tuple(signals), e, 0, tuple(collisions))


def test_metrics_of_a_hand_made_log(straight, tmp_path):
    """10 m/s for 2 s, then -5 m/s^2 for 1 s, written as an episode log and read back."""
    vm, q = straight
    y0 = float(vm.lane_polyline(vm.lane_lookup["E_0"])[0, 1])
    w = LogWriter({"name": "hand"})
    x, v = 10.0, 10.0
    for k in range(30):
        a = 0.0 if k < 20 else -5.0
        if k >= 20:
            v -= 0.5
        x += v * 0.1
        w.append(_state(k + 1, (x, y0, 0.0, v), accel=a))
    log = read_log(w.write(tmp_path / "hand.parquet", []))
    trace = trace_from_log(log, vm)
    m = episode_metrics(trace, vm, q, reference_progress=54.5)
    length = float(vm.lane_length[vm.lane_lookup["E_0"]])
    driven = (20 * 10.0 + sum(10.0 - 0.5 * i for i in range(1, 11))) * 0.1  # 27.25 m
    assert m.route_completion == pytest.approx(driven / length)
    assert m.progress == pytest.approx(27.25)
    assert m.progress_vs_sumo == pytest.approx(0.5)
    assert not m.arrived and math.isnan(m.time_to_goal)
    assert m.min_lon_accel == pytest.approx(-5.0) and m.max_lon_accel == pytest.approx(0.0)
    assert m.max_abs_lon_jerk == pytest.approx(10.0)  # the 0.5 s average ramps 1 m/s^2 per 0.1 s
    assert m.comfortable is False  # -5 < nuPlan's -4.05 m/s^2
    assert m.collisions == 0 and m.red_light_violations == 0 and m.off_road == 0
    assert m.solid_yellow_violations == 0 and m.speed_limit_compliance == pytest.approx(1.0)
    assert m.duration == pytest.approx(3.0)


def test_speed_limit_off_road_and_solid_yellow(straight):
    vm, q = straight
    y0 = float(vm.lane_polyline(vm.lane_lookup["E_0"])[0, 1])
    y_yellow = 0.0  # E and W meet at y = 0: the opposite-direction divider
    states = []
    for k in range(20):
        v = 15.89 if k < 10 else 13.89  # 2.0 m/s over the 13.89 m/s limit for 1 s
        y = y0
        if 4 <= k < 6:
            y = -30.0  # off the road for two steps
        if 12 <= k < 15:
            y = y_yellow + 0.5  # touching the yellow line for three steps
        states.append(_state(k + 1, (100.0 + k, y, 0.0, v)))
    tr = EpisodeTrace(tuple(states), ("E",), 500.0, False, ())
    m = episode_metrics(tr, vm, q)
    assert m.speed_limit_compliance == pytest.approx(1.0 - 2.0 * 10 * 0.1 / (2.23 * 2.0))
    assert m.off_road == 1
    assert m.off_road_fraction == pytest.approx(2 * 15.89 / (10 * 15.89 + 10 * 13.89))
    assert m.solid_yellow_violations == 1
    # 3 steps x 13.89 m/s x 0.1 s = 4.2 m along the yellow line: nuPlan's 0.5 band (2 m < d <= 6 m)
    assert m.driving_direction == 0.5


def test_collision_classifier_by_hand(straight):
    vm, q = straight
    y0 = float(vm.lane_polyline(vm.lane_lookup["E_0"])[0, 1])
    ego = (100.0, y0, 0.0, 10.0)
    cases = [
        ((104.0, y0, 0.0, 5.0), ACTIVE_FRONT, True),  # the ego runs into a slower car ahead
        ((96.0, y0, 0.0, 15.0), ACTIVE_REAR, False),  # a faster car runs into the ego from behind
        ((104.0, y0, 0.0, 0.0), STOPPED_TRACK, True),  # the ego runs into a standing car
        ((100.0, y0 + 3.0, -np.pi / 2, 3.0), ACTIVE_LATERAL, False),  # side hit, ego within its lane
    ]
    for (x, y, h, v), kind, fault in cases:
        st = _state(1, ego, [("other", x, y, h, v)])
        assert classify_collision(st, "other", q) == (kind, fault), kind
    st = _state(1, (100.0, y0, 0.0, 0.0), [("other", 96.0, y0, 0.0, 5.0)])
    assert classify_collision(st, "other", q) == (STOPPED_EGO, False)
    # a faster car merging from the next lane behind-left touches the ego's front-left flank with
    # its front-right corner, the ego centred in its lane: active-lateral, not at fault (a rule on
    # the ego's front *quarter* would call it a front hit and blame the ego)
    st = _state(1, ego, [("other", 99.1, y0 + 1.75, np.deg2rad(-4.0), 12.0)])
    assert classify_collision(st, "other", q) == (ACTIVE_LATERAL, False)
    # the same car a little further ahead reaches the ego's front bumper: a front hit, at fault
    st = _state(1, ego, [("other", 100.4, y0 + 1.75, np.deg2rad(-4.0), 12.0)])
    assert classify_collision(st, "other", q) == (ACTIVE_FRONT, True)
    # behind is judged from the rear axle (1.4 m behind the centre), as nuPlan's is_agent_behind:
    # a car overlapping the rear-left corner whose centre is 150+ deg off the heading is behind
    st = _state(1, ego, [("other", 96.0, y0 + 1.2, 0.0, 15.0)])
    assert classify_collision(st, "other", q) == (ACTIVE_REAR, False)
    # side hit while straddling E_0 and E_1 (changing lanes): at fault
    st = _state(1, (100.0, y0 + 1.6, 0.0, 10.0), [("other", 100.0, y0 + 4.6, -np.pi / 2, 3.0)])
    assert classify_collision(st, "other", q) == (ACTIVE_LATERAL, True)


def _cross_signals(vm, state_of_lane: dict[str, str]) -> tuple[SignalLink, ...]:
    out = []
    for c in range(len(vm.link_from)):
        if vm.link_tls[c]:
            frm = str(vm.lane_ids[vm.link_from[c]])
            out.append(SignalLink(str(vm.link_tls[c]), int(vm.link_tls_index[c]), frm,
                                  str(vm.lane_ids[vm.link_to[c]]),
                                  str(vm.lane_ids[vm.link_via[c]]) if vm.link_via[c] >= 0 else "",
                                  state_of_lane.get(frm, "r")))
    return tuple(out)


def test_red_light_violation_is_the_bumper_crossing_the_stop_line_on_red(cross):
    vm, q = cross
    k = int(np.flatnonzero(vm.stop_lane == vm.lane_lookup["WC_0"])[0])
    x_stop = float(vm.stop_pts[k, :, 0].mean())
    y = float(vm.stop_pts[k, :, 1].mean())
    for state, expected in (("r", 1), ("G", 0), ("y", 0)):
        sig = _cross_signals(vm, {"WC_0": state})
        # box centres from 8 m before to 2 m past the line: the front bumper (+2.25 m) crosses it
        states = [_state(i + 1, (x_stop - 8.0 + i, y, 0.0, 10.0), signals=sig, lane="WC_0",
                         route=("WC", "CE")) for i in range(11)]
        assert red_light_violations(states, q) == expected, state


def test_red_light_is_judged_on_the_link_the_ego_takes(cross):
    """A red straight beside a green left arrow on the same lane: crossing the line and going
    straight is a violation, turning left on the arrow is not (the old rule, every link of the
    lane red, saw neither)."""
    vm, q = cross
    wc = vm.lane_lookup["WC_0"]
    to_edge = lambda c: str(vm.lane_edge[vm.link_to[c]])  # noqa: E731
    straight = [c for c in vm.links_from[wc] if to_edge(c) == "CE"][0]
    left = [c for c in vm.links_from[wc] if to_edge(c) == "CN"][0]
    sig = tuple(SignalLink(str(vm.link_tls[c]), int(vm.link_tls_index[c]), str(vm.lane_ids[vm.link_from[c]]),
                           str(vm.lane_ids[vm.link_to[c]]), str(vm.lane_ids[vm.link_via[c]]),
                           "G" if c == left else "r") for c in range(len(vm.link_from)) if vm.link_tls[c])
    k = int(np.flatnonzero(vm.stop_lane == wc)[0])
    x_stop = float(vm.stop_pts[k, :, 0].mean())
    y = float(vm.stop_pts[k, :, 1].mean())
    for link, expected in ((straight, 1), (left, 0)):
        via = str(vm.lane_ids[vm.link_via[link]])
        states = [_state(i + 1, (x_stop - 8.0 + i, y, 0.0, 10.0), signals=sig,
                         lane="WC_0" if i < 9 else via, route=("WC", to_edge(link))) for i in range(12)]
        assert red_light_violations(states, q) == expected, to_edge(link)


def _connection(vm, from_lane: str, to_edge: str):
    """(link, its path: from lane + internal lanes + to lane, the from lane's length [m], the
    internal lanes' centre line) of the connection from ``from_lane`` to ``to_edge``."""
    f = vm.lane_lookup[from_lane]
    c = [c for c in vm.links_from[f] if str(vm.lane_edge[vm.link_to[c]]) == to_edge][0]
    via = via_chain(vm, c)
    frm = vm.lane_polyline(f)
    path = np.concatenate([frm] + [vm.lane_polyline(v) for v in via] + [vm.lane_polyline(int(vm.link_to[c]))])
    internal = np.concatenate([vm.lane_polyline(v) for v in via])
    return c, path, polyline_length(frm), internal


def _on_path(vm, path, c, s: float):
    """(x, y, heading, lane) of a 4.5 m box whose centre is ``s`` [m] along ``path``; the lane
    is the one under its front bumper (SUMO's), from connection ``c``'s lanes in order."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    x, y = np.interp(s, cum, path[:, 0]), np.interp(s, cum, path[:, 1])
    k = min(max(int(np.searchsorted(cum, s)) - 1, 0), len(seg) - 1)
    d = path[k + 1] - path[k]
    lanes = [int(vm.link_from[c])] + via_chain(vm, c) + [int(vm.link_to[c])]
    ends = np.cumsum([polyline_length(vm.lane_polyline(i)) for i in lanes])
    front = s + 2.25
    lane = str(vm.lane_ids[lanes[min(int(np.searchsorted(ends, front)), len(lanes) - 1)]])
    return float(x), float(y), float(np.arctan2(d[1], d[0])), lane


def _left_turn_episode(vm, arrival_after_exit: float, ego_state: str = "g"):
    """The ego turns left from WC_0 on a permissive green at 5 m/s while an oncoming car goes
    straight from EC_0 at 10 m/s on its protected green, its front reaching the conflict area
    ``arrival_after_exit`` [s] after the ego's rear has left it.  Returns (states, PET [s])."""
    ce, pe, fe, ie = _connection(vm, "WC_0", "CN")
    co, po, fo, io = _connection(vm, "EC_0", "CW")
    a_in, a_out, b_in, _ = conflict_area(ie, io, 1.8)
    se0 = fe - 10.0  # the ego's centre 10 m before the end of its lane at t = 0
    t_exit = (fe + a_out + 2.25 - se0) / 5.0
    so0 = fo + b_in - 2.25 - 10.0 * (t_exit + arrival_after_exit)
    sig = _cross_signals(vm, {"WC_0": ego_state, "EC_0": "G"})
    states = []
    for i in range(int(round((t_exit + max(arrival_after_exit, 0) + 3.0) / 0.1))):
        t = 0.1 * i
        ex, ey, eh, el = _on_path(vm, pe, ce, se0 + 5.0 * t)
        ox, oy, oh, ol = _on_path(vm, po, co, so0 + 10.0 * t)
        states.append(_state(i + 1, (ex, ey, eh, 5.0), [("car", ox, oy, oh, 10.0, 4.5, 1.8, ol)], sig, el,
                             ("WC", "CN")))
    return states, arrival_after_exit


def test_failure_to_yield_on_a_permissive_left_is_judged_by_pet(cross):
    """An oncoming car arriving 0.8 s after the ego has cleared the conflict area is a failure
    to yield (PET < 1.5 s), one arriving 3 s after is not, and one that passed before the ego
    entered means the ego yielded (the old rule, a constant-velocity path within 3 s, flagged
    every one of them)."""
    vm, q = cross
    for after, expected in ((0.8, 1), (3.0, 0)):
        states, pet = _left_turn_episode(vm, after)
        enc = yield_encounters(states, vm)
        assert [e.other_id for e in enc] == ["car"], after
        assert enc[0].result.ego_entered_first
        assert enc[0].result.pet == pytest.approx(pet, abs=0.06), after  # 0.1 s steps, 0.25 m area sampling
        assert failures_to_yield(states, vm) == expected, after
        assert pet_drac(enc)[0] == pytest.approx(pet, abs=0.06)
    # the oncoming car is through the conflict area before the ego enters it: the ego yielded
    states, _ = _left_turn_episode(vm, -4.0)
    enc = yield_encounters(states, vm)
    assert failures_to_yield(states, vm) == 0
    assert all(not e.result.ego_entered_first for e in enc)
    assert math.isnan(pet_drac(enc)[0]) and math.isnan(pet_drac(enc)[1])
    # a protected green is no yield situation
    states, _ = _left_turn_episode(vm, 0.8, ego_state="G")
    assert yield_encounters(states, vm) == [] and failures_to_yield(states, vm) == 0


def test_driving_score_by_hand():
    # 100 x RC 0.8 x vehicle 0.60 x red 0.70 x stop 0.80 x (1 - 0.1 off route)
    assert driving_score(0.8, 1, 1, 1, 0.1) == pytest.approx(100 * 0.8 * 0.6 * 0.7 * 0.8 * 0.9)
    assert driving_score(1.0, 0, 0, 0) == pytest.approx(100.0)
    assert driving_score(0.5, 2, 0, 0) == pytest.approx(100 * 0.5 * 0.36)
    with pytest.raises(ValueError, match="route_completion"):
        driving_score(1.5, 0, 0, 0)


def test_cls_by_hand():
    # progress 0.5, TTC ok, speed compliance 0.9, uncomfortable: (5*0.5 + 5 + 4*0.9 + 0) / 16
    assert cls_score(0, False, 1.0, 0.5, True, 0.9, False) == pytest.approx((2.5 + 5 + 3.6) / 16)
    assert cls_score(1, False, 1.0, 1.0, True, 1.0, True) == 0.0  # at-fault collision
    assert cls_score(0, True, 1.0, 1.0, True, 1.0, True) == 0.0  # left the drivable area
    assert cls_score(0, False, 0.5, 1.0, True, 1.0, True) == pytest.approx(0.5)  # direction
    assert cls_score(0, False, 1.0, 0.1, True, 1.0, True) == 0.0  # not making progress
    assert cls_score(0, False, 1.0, float("nan"), True, 1.0, True) == pytest.approx(1.0)  # no reference


def test_compare_pairs_min_pet_only_where_both_met_a_priority_vehicle(tmp_path):
    """``min_pet`` is null in an episode without an encounter: the paired difference is over the
    seeds where both planners have one (here seeds 0 and 2: (1.0 - 3.0 + 2.0 - 2.5) / 2)."""
    from nmp_sumo.closedloop.compare import compare
    from nmp_sumo.jsonio import dumps

    values = {"a": [1.0, None, 2.0, float("nan")], "b": [3.0, 4.0, 2.5, 1.0]}
    for planner, vals in values.items():
        d = tmp_path / "episodes" / planner
        d.mkdir(parents=True)
        lines = [dumps({"planner": planner, "suite": "unprotected_left", "seed": s, "status": "ok",
                        "metrics": {"min_pet": v}}) for s, v in enumerate(vals)]
        (d / "unprotected_left.jsonl").write_text("\n".join(lines) + "\n")
    r = compare(tmp_path, "a", "b", "min_pet")["unprotected_left"]
    assert r["seeds"] == 2
    assert r["diff"] == pytest.approx((1.0 - 3.0 + 2.0 - 2.5) / 2)
    assert (r["wins"], r["losses"], r["ties"]) == (0, 2, 0)
