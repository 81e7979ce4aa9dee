"""The hard scenarios stage their events, checked from the episode's log: the red runner crosses
its stop line on red while the ego has green, the blocker stands in the ego's lane for the whole
episode, the cut-in begins at the stated bumper gap, the yellow comes at the stated time to the
line, the parked truck hides the priority car from the ego's LiDAR until late, the oncoming
stream crosses at its seeded gaps.  The SUMO driver drives each (real libsumo, episodes cut short
once the event is over)."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
import sumolib

from nmp_sumo.sim.episode import run_episode
from nmp_sumo.config import DEFAULT_PRESET, get_preset
from nmp_sumo.sensors.lidar.raycast import cast_sweep, cast_world_state
from nmp_sumo.sensors.renderer import lidar_for_preset
from nmp_sumo.sim.hard import (BLOCKER_ID, DENSE_LEFT, HIDDEN_ID, RUNNER_ID, STREAM_PREFIX, TRUCK_ID, HardEvent,
                               hidden_lead, stream_schedule, truck_ids)
from nmp_sumo.sim.nets import get_net
from nmp_sumo.sim.scenarios import HARD, SCENARIOS, get_scenario, spec_for_scenario

# steps after the ego's insertion: every event is over by then (the ego has passed J1)
STEPS = 330


def _run(name: str, seed: int, tmp_path_factory, steps: int = STEPS):
    log = tmp_path_factory.mktemp(name) / "ep.parquet"
    res = run_episode(spec_for_scenario(name, seed), seed, log, steps=steps)
    assert res.status == "ok", res.reason
    df = pd.read_parquet(log)
    meta = json.loads(pq.read_metadata(log).metadata[b"nmp_sumo"])
    return res, df, meta


def _vehicles(df: pd.DataFrame, vid: str) -> pd.DataFrame:
    v = df[(df.kind == "vehicle") & (df.id == vid)]
    return v.set_index("step")


def _ego(df: pd.DataFrame) -> pd.DataFrame:
    return df[(df.kind == "vehicle") & df.is_ego].set_index("step")


def _tls(df: pd.DataFrame, tls: str) -> pd.Series:
    return df[(df.kind == "tls") & (df.id == tls)].set_index("step")["state"]


def _link(meta: dict, tls: str, in_lane: str, out_edge: str) -> int:
    return next(k for k, i, o, _ in meta["tls_links"][tls] if i == in_lane and o.startswith(out_edge + "_"))


def test_hard_suite_names_its_scenarios():
    assert HARD == ("hard_red_runner", "hard_blocker", "hard_cut_in", "hard_dilemma", "hard_hidden",
                    "hard_dense_left")
    for n in HARD:
        sc = get_scenario(n)
        assert sc.hard is not None and sc.tests and sc.success.describe()
        assert spec_for_scenario(n, 0).describe()["hard"] == sc.hard.kind
    assert all(SCENARIOS[n].hard is None for n in SCENARIOS if n not in HARD)


def test_hard_event_checks_its_fields():
    with pytest.raises(ValueError, match="kind"):
        HardEvent("tailgater")
    with pytest.raises(ValueError, match="runner_routes"):
        HardEvent("red_runner")
    with pytest.raises(ValueError, match="gap"):
        HardEvent("cut_in", gap=0.0)
    with pytest.raises(ValueError, match="runner_yellow_at"):
        HardEvent("red_runner", runner_routes=(("N1J1", "J1S1"),), runner_yellow_at=3.0)
    with pytest.raises(ValueError, match="hidden_route"):
        HardEvent("hidden", truck_edge="CS")
    with pytest.raises(ValueError, match="stream_route"):
        HardEvent("dense_left", stream_route=("NC",))
    with pytest.raises(ValueError, match="long_gap"):
        HardEvent("dense_left", stream_route=("NC", "CS"), long_gap=(12.0, 9.0))
    with pytest.raises(ValueError, match="long_gap_share"):
        HardEvent("dense_left", stream_route=("NC", "CS"), long_gap_share=1.5)


@pytest.fixture(scope="module")
def red_runner(tmp_path_factory):
    return _run("hard_red_runner", 0, tmp_path_factory)


def test_red_runner_crosses_on_red_while_the_ego_has_green(red_runner):
    res, df, meta = red_runner
    r = _vehicles(df, RUNNER_ID)
    assert len(r) > 0, res.staged
    ego = _ego(df)
    first_edge = next(e for e in ("N1J1", "S1J1") if (r.lane == f"{e}_0").any())
    out_edge = {"N1J1": "J1S1", "S1J1": "J1N1"}[first_edge]
    state = _tls(df, "J1")
    runner_link = _link(meta, "J1", f"{first_edge}_0", out_edge)
    ego_lane = next(lane for lane in ego.lane if lane.startswith("WJ1.bay_"))
    ego_link = _link(meta, "J1", ego_lane, "J1J2")
    # the step it crosses its stop line: its first step inside the junction
    inside = r.index[r.lane.str.startswith(":J1_")]
    assert len(inside) > 0, "the runner never entered the junction"
    s = int(inside[0])
    assert state[s][runner_link] == "r"
    assert state[s][ego_link] == "G"
    assert r.speed[s] > 10.0  # it ran the red at its held speed, it did not creep
    assert (r.lane == f"{out_edge}_0").any()  # and drove on through the junction
    # it crossed the ego's path while the ego approached: the ego was then within 60 m of it
    gap = math.hypot(r.x[s] - ego.x[s], r.y[s] - ego.y[s])
    assert gap < 60.0, gap
    # the ego had the green from the cross street's red on: the runner is the only violation
    assert res.red_light_violations == 0
    assert not res.ego_collisions  # the SUMO driver shows the case can be solved


def test_the_session_tells_the_staged_blocker_from_traffic():
    """The blocker stands at a SUMO stop of its own (what the blocked-ego rule asks), the ego and
    the traffic do not."""
    seen = []

    def watch(session, st):  # observes only: the SUMO driver drives
        others = [v for v in st.actors.ids if v not in (BLOCKER_ID, st.ego.id)]
        seen.append((session.is_stopped(BLOCKER_ID), session.is_stopped(st.ego.id),
                     any(session.is_stopped(v) for v in others)))

    res = run_episode(spec_for_scenario("hard_blocker", 0), 0, steps=60, controller=watch)
    assert res.status == "ok", res.reason
    assert any(b for b, _, _ in seen) and not any(e for _, e, _ in seen)
    assert not any(o for _, _, o in seen)
    assert not seen[0][0]  # before it is staged, SUMO has no such vehicle: not stopped


def test_a_queued_ego_ends_the_held_cross_green(tmp_path_factory):
    """Seed 4: the ego joins a queue behind cars held by the cross street's green before it is
    runner_yellow_at from its line. Standing runner_max_queue (10 s) ends the green anyway, so the
    queue moves, the runner comes and the ego passes (the held green used to last the episode)."""
    res, df, _ = _run("hard_red_runner", 4, tmp_path_factory, steps=700)
    assert any("queued 10 s" in s for s in res.staged), res.staged
    assert len(_vehicles(df, RUNNER_ID)) > 0, res.staged
    ego = _ego(df)
    assert (ego.lane == "J1J2_0").any() or (ego.lane == "J1J2_1").any()  # it got through
    assert not res.ego_collisions and res.red_light_violations == 0


@pytest.fixture(scope="module")
def blocker(tmp_path_factory):
    return _run("hard_blocker", 0, tmp_path_factory)


def test_blocker_stands_in_the_ego_lane_for_the_whole_episode(blocker):
    res, df, _ = blocker
    b = _vehicles(df, BLOCKER_ID)
    ego = _ego(df)
    assert len(b) > 0, res.staged
    # from its insertion to the episode's end, every step, standing, in the lane the ego was in
    steps = np.sort(df[df.kind == "vehicle"].step.unique())
    assert list(b.index) == [int(x) for x in steps[steps >= b.index[0]]]
    assert float(b.speed.max()) < 0.01
    assert b.lane.nunique() == 1
    lane = b.lane.iloc[0]
    assert ego.lane[b.index[0]] == lane
    assert float(np.ptp(b.x)) < 0.01 and float(np.ptp(b.y)) < 0.01
    # the SUMO driver changed lanes around it: beside it, it was in another lane, and it passed it
    beside = ego.index[(ego.x > b.x.iloc[0] - 2.0) & (ego.x < b.x.iloc[0] + 2.0)]
    assert len(beside) > 0
    assert all(ego.lane[s] != lane for s in beside)
    assert (ego.x > b.x.iloc[0] + 10.0).any()
    assert not res.ego_collisions


@pytest.fixture(scope="module")
def cut_in(tmp_path_factory):
    return _run("hard_cut_in", 1, tmp_path_factory)


def test_cut_in_begins_at_the_stated_gap(cut_in):
    res, df, _ = cut_in
    line = next(s for s in res.staged if "changes from" in s)
    vid = line.split()[1]
    c, ego = _vehicles(df, vid), _ego(df)
    j = c.join(ego[["x", "y", "heading", "length", "lane", "speed"]].add_suffix("_e"), how="inner")
    # the lane change begins at the first step its lateral position moves (the road runs east)
    moving = j.index[(j.y.diff().abs() > 0.005)]
    assert len(moving) > 0
    s0 = j.index[j.index.get_loc(int(moving[0])) - 1]  # the last step before it moved
    gap = (math.cos(j.heading_e[s0]) * (j.x[s0] - j.x_e[s0]) + math.sin(j.heading_e[s0]) * (j.y[s0] - j.y_e[s0])
           - 0.5 * (j.length[s0] + j.length_e[s0]))
    assert abs(gap - 8.0) <= 1.2, gap
    assert j.speed_e[s0] >= 8.0  # at speed
    # it ends in the lane the ego was in, and then brakes
    assert j.lane[j.index[-1]] == j.lane_e[s0] or (c.lane == j.lane_e[s0]).any()
    assert any("brakes from" in s for s in res.staged)
    assert not res.ego_collisions


@pytest.fixture(scope="module")
def dilemma(tmp_path_factory):
    return _run("hard_dilemma", 0, tmp_path_factory)


def test_yellow_comes_at_the_stated_time_to_the_line(dilemma):
    res, df, meta = dilemma
    ego = _ego(df)
    state = _tls(df, "J1")
    ego_lane = next(lane for lane in ego.lane if lane.startswith("WJ1.bay_"))
    link = _link(meta, "J1", ego_lane, "J1J2")
    chars = state.map(lambda s: s[link])
    yellow = chars.index[chars.isin(["y", "Y"])]
    assert len(yellow) > 0 and (chars[chars.index < yellow[0]] == "G").any()
    s = int(yellow[0])
    net = sumolib.net.readNet(str(get_net("arterial").net))
    stop_x = net.getLane(ego_lane).getShape()[-1][0]  # the approach runs east: its end is the line
    front = ego.x[s] + 0.5 * ego.length[s]
    ttl = (stop_x - front) / ego.speed[s]
    assert 2.4 <= ttl <= 3.0, ttl  # the stated 2.75 s, within a step or two at its speed
    assert ego.speed[s] >= 8.0
    assert res.red_light_violations == 0  # the SUMO driver stops or clears the line on yellow


LIDAR = lidar_for_preset(get_preset(DEFAULT_PRESET))  # the sensor the closed loop renders


@pytest.fixture(scope="module")
def hidden(tmp_path_factory):
    """hard_hidden, seed 0, with the priority car's LiDAR points at the ego each step it is in
    the net: (time [s], its distance to the ego [m], points, points were the trucks not there)."""
    seen: list[tuple[float, float, int, int]] = []
    trucks = truck_ids(get_scenario("hard_hidden").hard)

    def on_step(st):
        ids = [str(v) for v in st.actors.ids]
        if HIDDEN_ID not in ids or not set(trucks) <= set(ids) or st.step % 2:  # every 0.2 s
            return
        i = ids.index(HIDDEN_ID)
        sweep = cast_world_state(st, LIDAR, 0)
        keep = ~np.isin(np.array(ids, dtype=object), trucks)
        a, e = st.actors, st.ego_index
        bare = cast_sweep(a.boxes()[keep], np.asarray(a.height, float)[keep],
                          (float(a.x[e]), float(a.y[e]), float(a.heading[e])), LIDAR, 0,
                          exclude=int(np.flatnonzero(keep).tolist().index(e)))
        j = int(np.flatnonzero(keep).tolist().index(i))
        seen.append((st.time, math.hypot(a.x[i] - a.x[e], a.y[i] - a.y[e]), int(sweep.point_counts[i]),
                     int(bare.point_counts[j])))

    log = tmp_path_factory.mktemp("hard_hidden") / "ep.parquet"
    res = run_episode(spec_for_scenario("hard_hidden", 0), 0, log, steps=HIDDEN_STEPS, on_step=on_step)
    assert res.status == "ok", res.reason
    return res, pd.read_parquet(log), seen


# the priority car (inserted 22.6 s after the ego on seed 0) has crossed the junction by then
HIDDEN_STEPS = 340


def test_truck_parks_at_the_corner_and_hides_the_priority_car_until_late(hidden):
    res, df, seen = hidden
    truck, car, ego = _vehicles(df, TRUCK_ID), _vehicles(df, HIDDEN_ID), _ego(df)
    # parked for the whole episode: standing, off the lane (beside CS, on the left of the ego's
    # approach SC at x = 1.65 m), a 10 m truck ending 2 m from the junction's edge (y = -12.6 m)
    steps = np.sort(df[df.kind == "vehicle"].step.unique())
    assert list(truck.index) == [int(x) for x in steps[steps >= truck.index[0]]]
    parked = truck.iloc[1:]  # it parks at its first step on the lane
    assert float(truck.speed.max()) == 0.0 and set(parked.lane) == {""}
    assert float(np.ptp(parked.x)) < 0.01 and float(np.ptp(parked.y)) < 0.01
    assert parked.x.iloc[0] == pytest.approx(-4.85, abs=0.05) and parked.y.iloc[0] == pytest.approx(-19.6, abs=0.1)
    assert truck.length.iloc[0] == 10.0 and truck.height.iloc[0] > LIDAR.mount_height
    # the row: each next truck parked 11 m (10 m + 1 m spacing) further from the junction
    row = [_vehicles(df, v).iloc[-1] for v in truck_ids(get_scenario("hard_hidden").hard)]
    assert len(row) == 3
    for k, r in enumerate(row):
        assert r.speed == 0.0 and r.lane == ""
        assert r.x == pytest.approx(-4.85, abs=0.05) and r.y == pytest.approx(-19.6 - 11.0 * k, abs=0.1)
    assert len(car) > 0 and abs(len(seen) - len(car) / 2) <= 1, res.staged
    t, dist, pts, bare = (np.array(c) for c in zip(*seen))
    # the trucks hide it: steps where, within the sensor's range, it has no LiDAR point at the
    # ego while it would have more than 20 were the trucks not there
    by_truck = (dist < LIDAR.max_range) & (pts == 0) & (bare > 20)
    assert by_truck.sum() >= 4, list(zip(t, dist.round(1), pts, bare))  # 0.8 s and more
    # until late: once hidden, the ego sees it again only in its last second before its stop line
    # (x = -9.3 m, at 13.9 m/s)
    again = np.flatnonzero((pts > 0) & (np.arange(len(t)) > np.flatnonzero(by_truck)[0]))
    assert len(again) > 0
    s_again = car.index[np.abs(car.time - t[again[0]]) < 1e-6][0]
    assert car.x[s_again] > -9.3 - 13.9, (t[again[0]], car.x[s_again])
    # it arrives when the ego does: it passes the junction while the ego is within 15 m of its line
    cross = car.index[car.lane.str.startswith(":C_")][0]
    assert ego.y[cross] + 0.5 * ego.length[cross] > -12.6 - 15.0
    # and the SUMO driver yields to it: no collision, it does not enter before the car has passed
    assert not res.ego_collisions
    entered = ego.index[ego.lane.str.startswith(":C_")]
    assert len(entered) == 0 or entered[0] > cross
    # the ego is the first at its line: on seed 0 the demand had a car ahead of it on SC_0, which
    # the staging took out; from the car's insertion on nobody stands ahead of the ego on its lane
    assert "1 of the demand's cars ahead of the ego on SC_0 taken out" in res.staged[0], res.staged
    veh = df[(df.kind == "vehicle") & ~df.is_ego & (df.lane == "SC_0")].set_index("step")
    first = int(car.index[0])
    later = veh[veh.index >= first][["y"]].join(ego[["y"]].rename(columns={"y": "y_ego"}))
    assert bool((later.y < later.y_ego).all())  # only followers: SC runs north (+y)


def test_hidden_lead_is_seeded():
    ev = get_scenario("hard_hidden").hard
    leads = [hidden_lead(ev, s) for s in range(50)]
    assert leads[:3] == [hidden_lead(ev, s) for s in range(3)]
    assert len(set(leads)) == 50 and min(leads) >= ev.hidden_lead[0] and max(leads) <= ev.hidden_lead[1]


def test_stream_schedule_is_seeded_and_mostly_short():
    ev = get_scenario("hard_dense_left").hard
    g0, l0 = stream_schedule(ev, 0)
    g0b, l0b = stream_schedule(ev, 0)
    assert g0.tobytes() == g0b.tobytes() and l0.tobytes() == l0b.tobytes()
    g1, _ = stream_schedule(ev, 1)
    assert g0.tobytes() != g1.tobytes()
    gaps = np.concatenate([stream_schedule(ev, s)[0][1:] for s in range(200)])
    long = gaps >= ev.long_gap[0]
    assert np.all(long | ((gaps >= ev.short_gap[0]) & (gaps <= ev.short_gap[1])))
    assert 0.15 < long.mean() < 0.35  # about one gap in four can be taken
    for s in range(20):
        g, lanes = stream_schedule(ev, s)
        assert g[0] == 0.0 and g.sum() <= ev.stream_for
        close = g[1:] < ev.same_lane_gap
        assert np.all(lanes[1:][close] != lanes[:-1][close])  # a close follower is in the next lane
    assert HardEvent(DENSE_LEFT, stream_route=("NC", "CS"), long_gap_share=0.0).kind == DENSE_LEFT


DENSE_STEPS = 360  # the stream's first 26 s have crossed by then


@pytest.fixture(scope="module")
def dense_left(tmp_path_factory):
    return _run("hard_dense_left", 0, tmp_path_factory, steps=DENSE_STEPS)


def test_oncoming_stream_crosses_at_its_seeded_gaps(dense_left):
    res, df, _ = dense_left
    ev = get_scenario("hard_dense_left").hard
    gaps, lanes = stream_schedule(ev, 0)
    v = df[(df.kind == "vehicle") & ~df.is_ego].sort_values("step")
    # every car's first step on the junction coming from the oncoming approach's stop-line edge
    prev = v.groupby("id").lane.shift()
    entry = v[v.lane.str.startswith(":C_") & prev.str.startswith("NC.bay_")].groupby("id").time.first()
    stream = entry[entry.index.str.startswith(STREAM_PREFIX)]
    n = len(stream)  # the cars that crossed within the episode: the first n of the schedule
    assert n >= 4 and n <= len(gaps), res.staged
    order = [f"{STREAM_PREFIX}{k}" for k in range(n)]
    crossed = stream[order].to_numpy()
    assert np.all(np.abs(np.diff(crossed) - gaps[1:n]) < 0.35), (np.diff(crossed), gaps)
    assert (gaps[1:n] >= ev.long_gap[0]).any() and (gaps[1:n] <= ev.short_gap[1]).any()
    for k in range(n):  # in its scheduled lane
        assert (v[v.id == order[k]].lane == f"NC.bay_{lanes[k]}").any()
    # while it lasts it is the only oncoming traffic
    others = entry[~entry.index.str.startswith(STREAM_PREFIX)]
    assert not ((others > crossed[0]) & (others < crossed[-1])).any(), others
    # the SUMO driver turns in a long gap (it leaves its waiting point on the junction, :C_11,
    # for the lane across the stream, :C_18) and hits nobody
    ego = _ego(df)
    turn = ego.time[ego.lane.str.startswith(":C_18")]
    assert len(turn) > 0
    t_turn = float(turn.iloc[0])
    before, after = crossed[crossed <= t_turn], crossed[crossed > t_turn]
    assert len(before) > 0 and len(after) > 0 and after[0] - before[-1] >= ev.long_gap[0] - 0.5
    assert not res.ego_collisions


def test_the_hard_suite_group_expands_to_the_hard_scenarios():
    from nmp_sumo.closedloop.suites import SUITES, expand_suites

    assert expand_suites(["town", "hard"]) == ["town", *HARD]
    assert expand_suites(["real_city"])[0] == "real_bologna"
    assert not set(HARD) & set(SUITES)  # 'all' keeps the headline suites only
