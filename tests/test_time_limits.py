"""The route time rule on real libsumo: a limit that follows from the ego's route, an episode
that ends on arrival or on a blocked ego, and the fixed durations kept under a flag."""

from __future__ import annotations

import numpy as np
import pytest

from nmp_sumo.closedloop.drive import _suites, build_parser
from nmp_sumo.closedloop.suites import Job, aggregate, job_spec, run_job
from nmp_sumo.sim.episode import BLOCKED, NOT_INSERTED, route_time_limit, run_episode, wait_reason
from nmp_sumo.sim.scenarios import (SCENARIOS, TimeLimits, spec_for_net, spec_for_scenario,
                                    with_route_limits)
from nmp_sumo.sim.session import Session
from nmp_sumo.sim.state import Actors, EgoState, WorldState


def test_time_limit_of_the_traffic_light_route_is_the_hand_computed_one():
    spec = spec_for_scenario("traffic_light", 1)
    with Session(spec.inputs, 1) as s:
        limit, terms = route_time_limit(s, spec.ego_route, TimeLimits())
    # grid_town.net.xml: lanes west1A1_0 184.00 m + west1A1.bay_0 38.10 m + A1B1_0 98.10 m; signal
    # A1 links 13 / 14 (west1A1.bay -> A1B1) are 'G' only in the first 32 s phase of the 90 s
    # cycle: 3 + 6 + 3 + 1 + 32 + 3 + 6 + 3 + 1 = 58 s not green
    assert terms == {"route_length": 320.2, "signal_waits": [58.0], "priority_junctions": 0}
    assert limit == pytest.approx(10.0 + 320.2 / 2.5 + 58.0)  # 196.08 s
    # a slower minimum average speed gives a longer limit
    assert TimeLimits(min_avg_speed=1.25).limit(320.2, [58.0], 0) == pytest.approx(10.0 + 256.16 + 58.0)


def test_limit_counts_every_signal_and_priority_junction():
    assert TimeLimits().limit(1000.0, [36.0, 36.0], 3) == pytest.approx(10.0 + 400.0 + 72.0 + 30.0)
    with pytest.raises(ValueError, match="min_avg_speed"):
        TimeLimits(min_avg_speed=0.0)
    with pytest.raises(ValueError, match="blocked_after"):
        TimeLimits(blocked_after=-1.0)


def test_arrival_ends_the_episode_before_its_route_limit(straight_net):
    fixed = spec_for_net(straight_net, None, seed=5, duration=5.0, warmup=5.0)
    short = run_episode(fixed, 5)
    assert short.status == "ok", short.reason
    assert short.time_rule == "fixed" and short.time_limit == 5.0
    assert short.end_reason == "time_limit" and short.steps == 50 and not short.ego_arrived

    res = run_episode(with_route_limits(fixed), 5)
    assert res.status == "ok", res.reason
    assert res.time_rule == "route"
    # the 500 m edge alone, no junction: 10 s + 500 m / 2.5 m/s
    assert res.limit_terms["route_length"] == pytest.approx(500.0, abs=1.0)
    assert res.time_limit == pytest.approx(10.0 + res.limit_terms["route_length"] / 2.5)
    assert res.end_reason == "arrived" and res.ego_arrived and res.route_completion == 1.0
    assert res.steps == res.steps_to_arrival < 0.5 * res.time_limit / 0.1  # long before the limit


def test_blocked_ego_ends_the_episode(straight_net):
    spec = with_route_limits(spec_for_net(straight_net, None, seed=5, duration=5.0, warmup=5.0),
                             TimeLimits(blocked_after=2.0))

    def hold(session, st):  # the ego stands where it was inserted, with nobody ahead of it
        session.set_actor_speed(st.ego.id, 0.0)

    res = run_episode(spec, 5, controller=hold)
    assert res.status == "ok", res.reason
    assert res.end_reason == BLOCKED and res.terminated == BLOCKED and not res.ego_arrived
    assert res.steps < res.time_limit / 0.1
    assert res.steps >= res.depart_step + 20  # it stood at least blocked_after = 2 s
    # the fixed rule never ends a standing ego early
    fixed = run_episode(spec_for_net(straight_net, None, seed=5, duration=5.0, warmup=5.0), 5,
                        controller=hold)
    assert fixed.end_reason == "time_limit" and fixed.steps == 50


def test_a_leader_stuck_for_good_is_no_reason_to_wait(straight_net):
    """Two cars stand for good across both lanes 40 m ahead of the SUMO-driven ego, which queues
    behind one of them. They creep a few centimetres every 2.8 s, as a SUMO driver stuck at its
    lane's end does, so SUMO's waiting time never reaches ``stuck_after`` = 3 s: a leader while
    it has been watched for less than ``stuck_after``, an obstacle after, because it drives less
    than ``stuck_distance`` in that time."""
    held = ("stuck0", "stuck1")
    creeps = []

    def block(session, st):
        if held[0] not in {str(v) for v in st.actors.ids}:
            if st.ego.lane.startswith(":") or session.time > 30.0:
                return
            pos = session.lane_position(st.ego.id) + 40.0
            edge = st.ego.lane.rsplit("_", 1)[0]
            for k, vid in enumerate(held):
                session.add_vehicle(vid, [edge], depart_lane=str(k), depart_pos=f"{pos:.1f}")
            return
        creep = int(round(session.time * 10)) % 28 == 0
        creeps.append(creep)
        for vid in held:
            session.set_actor_speed(vid, 0.5 if creep else 0.0)

    base = spec_for_net(straight_net, None, seed=5, duration=5.0, warmup=5.0)
    stuck = run_episode(with_route_limits(base, TimeLimits(blocked_after=2.0, stuck_after=3.0)), 5,
                        controller=block, steps=400)
    assert stuck.status == "ok", stuck.reason
    assert stuck.end_reason == BLOCKED and not stuck.ego_arrived
    assert sum(creeps) >= 2  # it crept more than once before the end
    # the same cars within the default 180 s are a queue's leaders: the ego is not blocked
    waited = run_episode(with_route_limits(base, TimeLimits(blocked_after=2.0)), 5,
                         controller=block, steps=400)
    assert waited.status == "ok", waited.reason
    assert waited.end_reason != BLOCKED and waited.steps == 400 and not waited.ego_arrived
    assert stuck.steps < waited.steps


def _state(others: list[tuple[float, float, float, float]], speed: float = 0.0) -> WorldState:
    """The ego at the origin heading +x, and other vehicles (x [m], y [m], heading [rad], speed [m/s])."""
    rows = [(0.0, 0.0, 0.0, speed)] + others
    n = len(rows)
    col = lambda k: np.array([r[k] for r in rows], dtype=np.float64)  # noqa: E731
    ids = np.array(["ego"] + [f"v{k}" for k in range(1, n)], dtype=object)
    s = np.full(n, "", dtype=object)
    z = np.zeros(n)
    actors = Actors(ids, s, s, col(0), col(1), col(2), z + 4.5, z + 1.8, z + 1.5, col(3), z, z, s)
    ego = EgoState("ego", 0.0, 0.0, 0.0, speed, 0.0, 0.0, 0.0, 4.5, 1.8, "E_0", ("E",), 0, "external")
    return WorldState(0, 0.0, actors, (), ego, 0)


def test_wait_reason_excuses_a_red_a_leader_and_cross_traffic_and_nothing_else():
    lim = TimeLimits()
    assert wait_reason(_state([]), None, lim) == ""  # an empty road: standing counts
    assert wait_reason(_state([]), ("A1", 13, 30.0, "r"), lim) == "signal"
    assert wait_reason(_state([]), ("A1", 13, 30.0, "y"), lim) == "signal"
    assert wait_reason(_state([]), ("A1", 13, 30.0, "G"), lim) == ""  # green: no reason
    assert wait_reason(_state([]), ("A1", 13, 120.0, "r"), lim) == ""  # a red 120 m away: none
    assert wait_reason(_state([(7.0, 0.3, 0.0, 0.0)]), None, lim) == "leader"  # stands 7 m ahead
    assert wait_reason(_state([(7.0, 3.2, 0.0, 0.0)]), None, lim) == ""  # in the next lane
    assert wait_reason(_state([(-7.0, 0.0, 0.0, 0.0)]), None, lim) == ""  # behind the ego
    assert wait_reason(_state([(20.0, 10.0, -np.pi / 2, 12.0)]), None, lim) == "cross_traffic"
    assert wait_reason(_state([(20.0, 10.0, -np.pi / 2, 0.0)]), None, lim) == ""  # it stands
    assert wait_reason(_state([(20.0, 3.2, 0.0, 12.0)]), None, lim) == ""  # same way, beside
    assert wait_reason(_state([(60.0, 10.0, -np.pi / 2, 12.0)]), None, lim) == ""  # 61 m away
    # a car parked at a stop of its own (a blocker, a broken-down car) is an obstacle to pass,
    # not a leader to queue behind; a queue's car beside it still is
    parked = lambda vid: vid == "v1"  # noqa: E731
    assert wait_reason(_state([(7.0, 0.3, 0.0, 0.0)]), None, lim, parked) == ""
    assert wait_reason(_state([(7.0, 0.3, 0.0, 0.0), (12.0, -0.2, 0.0, 0.0)]), None, lim, parked) == "leader"
    # nor does a red or cross traffic beyond it: the ego cannot go on at green either (a car
    # stuck for good at the stop line would otherwise excuse it at every red)
    assert wait_reason(_state([(7.0, 0.3, 0.0, 0.0)]), ("A1", 13, 30.0, "r"), lim, parked) == ""
    assert wait_reason(_state([(7.0, 0.3, 0.0, 0.0), (20.0, 10.0, -np.pi / 2, 12.0)]), None, lim,
                       parked, to_junction=10.0) == ""
    # oncoming traffic excuses standing near the junction (a gap for a left turn), not on an open
    # road 80 m before it (behind a parked car, with the other direction passing)
    oncoming = _state([(20.0, 3.2, np.pi, 12.0)])
    assert wait_reason(oncoming, None, lim, parked, to_junction=10.0) == "cross_traffic"
    assert wait_reason(oncoming, None, lim, parked, to_junction=80.0) == ""
    assert wait_reason(oncoming, None, lim) == "cross_traffic"  # no lane end known: as before


@pytest.mark.parametrize("suite", ["unprotected_left", "priority_yield"])
def test_sumo_driver_completes_short_suites_under_the_route_limit(suite):
    r = run_job(Job("sumo", None, suite, 1))
    assert r["status"] == "ok", r.get("reason")
    assert r["time_rule"] == "route" and r["time_limit"] > SCENARIOS[suite].duration
    assert r["metrics"]["route_completion"] >= 0.95
    assert r["end_reason"] == "arrived" and r["metrics"]["arrived"]
    assert r["metrics"]["collisions"] == 0
    if suite == "unprotected_left":  # the suite keeps its staged permissive green
        assert r["staged"] and "permissive_on_arrival" in r["staged"][0] and "set to phase" in r["staged"][0]
    else:  # priority_yield: a limit with its one priority junction's allowance
        assert r["limit_terms"]["priority_junctions"] == 1


def test_fixed_durations_flag_gives_back_the_scenario_duration(tmp_path):
    base = ["--planner", "sumo", "--episodes", "1", "--seed", "0", "--out", str(tmp_path)]
    for argv, rule in ((["--scenario", "priority_yield"], "route"),
                       (["--scenario", "priority_yield", "--fixed-durations"], "fixed")):
        a = build_parser().parse_args(base + argv)
        job = _suites(a)[0].job("sumo", None, 0, a)
        assert job.time_rule == rule
        spec = job_spec(job)
        assert spec.time_rule == rule and spec.duration == SCENARIOS["priority_yield"].duration == 60.0
        assert (spec.limits is None) == (rule == "fixed")
    # the summary row names the rule its episodes ran under
    rows = [{"planner": "sumo", "suite": "x", "seed": k, "status": "ok", "time_rule": "fixed",
             "metrics": {"route_completion": 1.0}} for k in range(2)]
    assert aggregate(rows)["sumo"]["x"]["time_rule"] == "fixed"
    assert aggregate(rows + [dict(rows[0], seed=5, time_rule="route")])["sumo"]["x"]["time_rule"] == \
        "mixed: fixed, route"


def test_dataset_episodes_keep_the_fixed_rule_and_their_log_metadata():
    # guards dataset generation: its specs run DatasetConfig.duration, never the route rule, and
    # their logs name no time rule (the same bytes as before the rule existed)
    from nmp_sumo.dataset.build import resolve_source

    spec = resolve_source("scenario:priority_yield", 0)
    assert spec.limits is None and spec.time_rule == "fixed"
    assert "time_rule" not in spec.describe()
    assert with_route_limits(spec).describe()["time_rule"] == "route"


def test_an_ego_never_inserted_is_a_failed_episode_not_a_zero(straight_net, tmp_path):
    """Cars parked at the start of every lane: SUMO finds no room for the ego. The episode says
    so, and the closed loop scores no planner on it (a failed job, left out of the means)."""
    from tests.conftest import FIXTURES

    routes = FIXTURES / "straight" / "blocked_start.rou.xml"
    spec = spec_for_net(straight_net, routes, seed=5, duration=3.0, warmup=2.0)
    res = run_episode(spec, 5)
    assert res.status == "ok" and res.end_reason == NOT_INSERTED and res.depart_step == -1
    assert res.steps == 30 and res.route_completion == 0.0
    job = Job(planner="sumo", checkpoint=None, suite="blocked_start", seed=5, net=str(straight_net),
              routes=str(routes), steps=30)
    r = run_job(job)
    assert r["status"] == "failed" and "never inserted" in r["reason"] and "metrics" not in r
    row = aggregate([r])["sumo"]["blocked_start"]
    assert row["episodes"] == 1 and row["failed"] == 1 and row["route_completion"] is None
