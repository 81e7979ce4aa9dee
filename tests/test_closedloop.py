"""The closed loop on real libsumo: planners drive traffic_light, the fallback catches bad plans,
staged collisions are classified, the drive CLI's errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from nmp_sumo.closedloop.drive import main as drive_main
from nmp_sumo.closedloop.loop import LoopConfig, run_closed_loop
from nmp_sumo.closedloop.metrics import (ACTIVE_FRONT, STOPPED_EGO, TraceRecorder, classify_collision,
                                         episode_metrics, route_length)
from nmp_sumo.closedloop.suites import Job, partial_path, run_local
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.vector import load_vector_map
from nmp_sumo.planning.acc import ACCPlanner
from nmp_sumo.planning.base import Planner, PlannedTrajectory, PlannerInput
from nmp_sumo.planning.pdm import PDMPlanner
from nmp_sumo.sim.scenarios import spec_for_scenario
from nmp_sumo.sim.session import Session, SumoInputs
from nmp_sumo.sim.tracker import Trajectory


@pytest.fixture(scope="module")
def traffic_light():
    spec = spec_for_scenario("traffic_light", 1)
    return spec, load_vector_map(spec.inputs.net)


@pytest.mark.parametrize("name", ["acc", "pdm"])
def test_planner_stops_at_the_red_line_and_completes_the_route_on_green(name, traffic_light):
    spec, vm = traffic_light
    planner = ACCPlanner(vm) if name == "acc" else PDMPlanner(vm)
    rec = TraceRecorder()
    res = run_closed_loop(spec, 1, planner, on_step=rec)
    ep = res.episode
    assert ep.status == "ok", ep.reason
    assert "set to phase" in ep.staged[0]  # the light was red on arrival
    assert ep.red_light_stops >= 1  # it stood at (or queued before) the red line
    assert ep.red_light_violations == 0
    assert ep.ego_arrived and ep.route_completion == 1.0  # and went on green to the route's end
    assert res.planning_failures == 0
    m = episode_metrics(rec.trace(ep.ego_route, route_length(vm, ep.ego_route), ep.ego_arrived), vm)
    assert m.red_light_violations == 0 and m.collisions == 0 and m.off_road == 0
    assert m.driving_score == pytest.approx(100.0)
    # the ego waited while its light was red with its front bumper before the stop line
    speeds = np.array([s.ego.speed for s in rec.states])
    assert (speeds < 0.1).sum() > 50


class _NaNPlanner(Planner):
    name = "nan"

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        return PlannedTrajectory(np.arange(7) * 0.5, np.full((7, 2), np.nan))


class _RaisingPlanner(Planner):
    name = "raises"

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        raise RuntimeError("boom")


@pytest.mark.parametrize("planner, reason", [(_NaNPlanner(), "plan contains NaN or Inf"),
                                             (_RaisingPlanner(), "planner raised RuntimeError: boom")])
def test_bad_plans_fall_back_to_braking_and_the_episode_is_scored(planner, reason):
    spec = spec_for_scenario("priority_yield", 2)
    vm = load_vector_map(spec.inputs.net)
    rec = TraceRecorder()
    res = run_closed_loop(spec, 2, planner, LoopConfig(replan_hz=5.0), steps=60, on_step=rec)
    assert res.episode.status == "ok" and res.episode.steps == 60
    assert res.records and all(r.fallback and r.reason == reason for r in res.records)
    assert len(res.records) == pytest.approx((60 - 10) / 2, abs=1)  # 5 Hz after 1 s of history
    speeds = [s.ego.speed for s in rec.states]
    assert speeds[-1] < 0.1 < speeds[10]  # braked to a stop
    m = episode_metrics(rec.trace(res.episode.ego_route, route_length(vm, res.episode.ego_route), False), vm)
    assert 0.0 < m.route_completion < 1.0 and m.collisions == 0


class _EmergencyEveryOther(Planner):
    """Brakes to a stop straight ahead, calls every other such plan an emergency brake and every
    third one an escape."""

    name = "emergency"

    def __init__(self) -> None:
        self.calls = 0

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        from nmp_sumo.planning.fallback import brake_to_stop
        self.calls += 1
        p = brake_to_stop(inp, "")
        return PlannedTrajectory(p.t, p.xy, emergency=self.calls % 2 == 0, escape=self.calls % 3 == 0)


def test_emergency_brakes_and_escapes_are_counted_per_episode_and_summed_per_suite():
    from nmp_sumo.closedloop.suites import aggregate

    spec = spec_for_scenario("priority_yield", 2)
    planner = _EmergencyEveryOther()
    res = run_closed_loop(spec, 2, planner, LoopConfig(replan_hz=5.0), steps=40)
    assert res.planning_failures == 0 and planner.calls == len(res.records) >= 10
    assert res.emergency_brakes == planner.calls // 2
    assert res.escapes == planner.calls // 3 and res.escapes != res.emergency_brakes
    # a fallback plan is a failure, never an emergency brake
    nan = run_closed_loop(spec, 2, _NaNPlanner(), LoopConfig(replan_hz=5.0), steps=30)
    assert nan.planning_failures == len(nan.records) and nan.emergency_brakes == 0 and nan.escapes == 0
    eps = [{"planner": "nmp", "suite": "s", "seed": i, "status": "ok", "metrics": m}
           for i, m in enumerate([{"emergency_brakes": 2, "escapes": 5}, {"emergency_brakes": 1}, {}])]
    agg = aggregate(eps)["nmp"]["s"]
    assert agg["emergency_brakes"] == 3 and agg["escapes"] == 5  # an older episode without it adds none


def _straight_session(straight_net, straight_types) -> Session:
    return Session(SumoInputs(net=straight_net, routes=(straight_types,)), seed=1)


def _drive_until_collision(s: Session, steps: int, each=None):
    for _ in range(steps):
        st = s.step()
        if each is not None:
            each(st)
        if any("ego" in (c.id_a, c.id_b) for c in st.collisions):
            return st
    return None


def test_staged_rear_end_by_the_ego_is_at_fault(straight_net, straight_types):
    """The ego (external, 12 m/s) runs into a car crawling at 2 m/s in its lane."""
    with _straight_session(straight_net, straight_types) as s:
        s.add_vehicle("slow", ["E"], vtype="car", depart_lane="0", depart_pos="80", depart_speed="2")
        s.add_ego(["E"], mode="external", vtype="ego", depart_lane="0", depart_pos="20", depart_speed="12")
        st = s.step()
        s.set_actor_speed("slow", 2.0)
        t = st.time + np.arange(0, 20.0, 0.5)
        s.command_ego(Trajectory(t, np.stack([st.ego.x + 12.0 * (t - st.time), np.full(len(t), st.ego.y)], 1)))
        hit = _drive_until_collision(s, 100)
        assert hit is not None
        kind, fault = classify_collision(hit, "slow", MapQueries(load_vector_map(straight_net)))
        assert (kind, fault) == (ACTIVE_FRONT, True)


def test_staged_cut_in_into_the_standing_ego_is_not_at_fault(straight_net, straight_types):
    """The ego stands in lane 0; a car beside it in lane 1 is made to change into lane 0."""
    with _straight_session(straight_net, straight_types) as s:
        s.add_ego(["E"], mode="external", vtype="ego", depart_lane="0", depart_pos="100", depart_speed="0")
        s.add_vehicle("cutter", ["E"], vtype="car", depart_lane="1", depart_pos="100", depart_speed="0.3")
        s.step()
        s.command_ego(None)  # stand still (Trajectory.stop_at spins the tracker's look-ahead loop)
        s.set_actor_speed("cutter", 0.3)
        s.change_lane("cutter", 0, duration=1.0)
        hit = _drive_until_collision(s, 60)
        assert hit is not None
        assert classify_collision(hit, "cutter", MapQueries(load_vector_map(straight_net))) == (STOPPED_EGO, False)


def test_drive_cli_errors_are_one_line(tmp_path, capsys):
    assert drive_main(["--planner", "nope", "--scenario", "traffic_light", "--episodes", "1",
                       "--seed", "0", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "unknown planner 'nope'" in err and "acc, pdm, sumo" in err and err.count("\n") == 1
    assert drive_main(["--planner", "il", "--scenario", "traffic_light", "--episodes", "1",
                       "--seed", "0", "--out", str(tmp_path)]) == 2
    assert "needs --checkpoint" in capsys.readouterr().err  # only nmp / manual have a shipped one
    ck = tmp_path / "model.pt"
    ck.write_bytes(b"x")
    assert drive_main(["--planner", "il", "--checkpoint", str(ck), "--scenario", "traffic_light",
                       "--episodes", "1", "--seed", "0", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "model.pt is not a readable checkpoint" in err and err.count("\n") == 1
    assert drive_main(["--planner", "acc", "--suite", "traffic_light,moon", "--episodes", "1",
                       "--seed", "0", "--out", str(tmp_path)]) == 2
    assert "unknown scenario 'moon'" in capsys.readouterr().err
    # plan commitment: only the sampling planners take it, and only as a weight >= 0
    assert drive_main(["--planner", "acc", "--commitment", "1", "--scenario", "traffic_light", "--episodes",
                       "1", "--seed", "0", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--commitment" in err and "nmp, manual" in err and err.count("\n") == 1
    assert drive_main(["--planner", "nmp", "--commitment", "-0.5", "--scenario", "traffic_light",
                       "--episodes", "1", "--seed", "0", "--out", str(tmp_path)]) == 2
    assert "got -0.5" in capsys.readouterr().err
    # the collision guard is nmp's alone
    assert drive_main(["--planner", "pdm", "--no-guard", "--scenario", "traffic_light", "--episodes", "1",
                       "--seed", "0", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "--no-guard" in err and "only the nmp planner" in err and err.count("\n") == 1


def test_drive_cli_writes_the_summary_and_a_failed_job_does_not_stop_the_others(tmp_path):
    out = tmp_path / "run"
    assert drive_main(["--planner", "acc", "--scenario", "priority_yield", "--episodes", "2", "--seed", "12",
                       "--out", str(out), "--workers", "2", "--steps", "40", "--json"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    row = summary["acc"]["priority_yield"]
    for key in ("episodes", "route_completion", "collisions_at_fault", "red_light_violations",
                "failures_to_yield", "driving_score", "cls"):
        assert key in row
    assert row["episodes"] == 2 and row["failed"] == 0
    assert summary["sumo"]["priority_yield"]["progress_vs_sumo"] == pytest.approx(1.0)
    assert "| acc |" in (out / "results.md").read_text() and (out / "results.csv").is_file()
    # each episode says which window it ran in and how much traffic was around the ego; in its
    # first 4 s, seed 12 meets no one within the grid, and the table says so
    eps = {r["seed"]: r for r in map(json.loads, (out / "episodes" / "acc" / "priority_yield.jsonl")
                                     .read_text().splitlines())}
    for r in eps.values():
        assert r["window"]["begin"] == 0.0 and r["window"]["warmup"] == pytest.approx(120.0)
    assert eps[12]["vehicles_around"] == 0.0 and eps[13]["vehicles_around"] > 1.0
    assert row["vehicles_around"] == pytest.approx(eps[13]["vehicles_around"] / 2, abs=1e-4)
    assert row["alone_seeds"] == [12]
    md = (out / "results.md").read_text()
    assert "- **warning**: acc: 1 of 2 episodes had no other vehicle within the BEV grid" in md
    assert "(seed 12)" in md
    # a shorter run into the same folder reuses the SUMO reference of seed 12 and keeps seed 13's,
    # and keeps acc's seed 13 too (the same settings): nothing a run did not redo is dropped
    assert drive_main(["--planner", "acc", "--scenario", "priority_yield", "--episodes", "1", "--seed", "12",
                       "--out", str(out), "--workers", "1", "--steps", "40"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["acc"]["priority_yield"]["episodes"] == 2
    assert summary["sumo"]["priority_yield"]["episodes"] == 2
    assert len((out / "episodes" / "sumo" / "priority_yield.jsonl").read_text().splitlines()) == 2
    # an interrupted run leaves each finished episode in a partial file; the same command again
    # reuses those (same seed, steps, checkpoint, commitment) and runs only the rest
    ep_file = out / "episodes" / "acc" / "priority_yield.jsonl"
    lines = [json.loads(x) for x in ep_file.read_text().splitlines()]
    assert [r["seed"] for r in lines] == [12, 13] and not partial_path(out, "acc", "priority_yield").exists()
    done = dict(lines[0], wall_s=12345.0)  # a marker: only a reused line has it
    other_steps = dict(lines[0], seed=13, steps=30)  # another command's episode: not reused
    partial_path(out, "acc", "priority_yield").write_text(
        json.dumps(done) + "\n" + json.dumps(other_steps) + "\n" + '{"seed": 14, "trunc')
    ep_file.unlink()
    assert drive_main(["--planner", "acc", "--scenario", "priority_yield", "--episodes", "2", "--seed", "12",
                       "--out", str(out), "--workers", "2", "--steps", "40"]) == 0
    lines = {r["seed"]: r for r in map(json.loads, ep_file.read_text().splitlines())}
    assert sorted(lines) == [12, 13] and lines[12]["wall_s"] == 12345.0 and lines[13]["wall_s"] != 12345.0
    assert lines[13]["steps"] == 40 and not partial_path(out, "acc", "priority_yield").exists()
    # one bad job among good ones: it fails alone, with its reason
    res = run_local([Job("acc", None, "priority_yield", 3, steps=20), Job("acc", None, "no_such_scenario", 3)], 2)
    assert res[0]["status"] == "ok"
    assert res[1]["status"] == "failed" and "no_such_scenario" in res[1]["reason"]


def test_video_has_one_bev_frame_per_step(tmp_path):
    import cv2

    from nmp_sumo.closedloop.video import FRAME_H, FRAME_W, record_episode

    p = record_episode(Job("acc", None, "priority_yield", 1, steps=25), tmp_path / "v.mp4")
    cap = cv2.VideoCapture(str(p))
    n, ok = 0, True
    while ok:
        ok, frame = cap.read()
        if ok:
            n += 1
            assert frame.shape == (FRAME_H, FRAME_W, 3)
    assert n == 25


def test_bench_drive_reports_the_realtime_factor_per_planner(capsys):
    from nmp_sumo.apps.bench.drive import main as bench_main

    assert bench_main(["--scenario", "priority_yield", "--steps", "30", "--planners", "sumo,acc", "--json"]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert set(res["realtime_factor"]) == {"sumo", "acc"} and all(v > 0 for v in res["realtime_factor"].values())


class _VeerPlanner(Planner):
    """Drives 8 m/s at 0.8 rad left of the ego's heading: straight off the road."""

    name = "veer"

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        t = np.arange(7) * 0.5
        h = inp.ego.heading + 0.8
        return PlannedTrajectory(t, np.stack([inp.ego.x + 8.0 * t * np.cos(h), inp.ego.y + 8.0 * t * np.sin(h)], 1))


def test_an_ego_driven_off_every_lane_ends_the_episode_scored_not_crashed():
    """SUMO places an external ego that is on no lane nowhere (lane ''); stepping on can crash
    it, so the episode ends there with ``terminated = left_network`` and is scored."""
    from nmp_sumo.closedloop.suites import run_job

    res = run_closed_loop(spec_for_scenario("priority_yield", 2), 2, _VeerPlanner(), steps=300)
    ep = res.episode
    assert ep.status == "ok" and ep.terminated == "left_network"
    assert 10 < ep.steps < 300 and not ep.ego_arrived and 0.0 < ep.route_completion < 1.0
    out = run_job(Job("acc", None, "priority_yield", 2, steps=300))  # a lane-keeping planner: not ended
    assert out["status"] == "ok" and out["terminated"] == "" and out["metrics"]["left_network"] is False
