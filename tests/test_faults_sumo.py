"""A SUMO error in the middle of an episode ends that episode with its reason recorded, its log
still written, and the closed-loop job reports it instead of raising (a batch goes on)."""

from __future__ import annotations

import libsumo
import pytest

from nmp_sumo.sim import session as session_mod


@pytest.fixture
def sumo_fails_after(monkeypatch):
    def arm(n_steps: int):
        real = libsumo.simulationStep
        calls = {"n": 0}

        def step(*a, **kw):
            calls["n"] += 1
            if calls["n"] > n_steps:
                raise libsumo.TraCIException("connection lost (injected)")
            return real(*a, **kw)

        monkeypatch.setattr(session_mod.libsumo, "simulationStep", step)
    return arm


def test_simulate_records_the_failure_and_writes_the_log(sumo_fails_after, tmp_path):
    from nmp_sumo.sim.episode import run_episode
    from nmp_sumo.sim.log import read_log
    from nmp_sumo.sim.scenarios import spec_for_scenario

    sumo_fails_after(1300)  # 120 s warm-up at 0.1 s, then 100 steps with the ego
    res = run_episode(spec_for_scenario("priority_yield", 0), 0, tmp_path / "a.parquet", steps=300)
    assert res.status == "error" and "SUMO failed at t=" in res.reason and "injected" in res.reason
    log = read_log(tmp_path / "a.parquet")
    assert log.status == "error" and len(log.steps) > 50  # the steps before the failure are kept


def test_a_drive_job_reports_a_sumo_failure_instead_of_raising(sumo_fails_after):
    from nmp_sumo.closedloop.suites import Job, run_job

    sumo_fails_after(1250)
    r = run_job(Job("acc", None, "priority_yield", 0, steps=300))
    assert r["status"] != "ok" and "injected" in r["reason"]


def test_only_sumos_own_answer_means_no_route_or_no_signal(monkeypatch):
    """find_route / next_signal map libsumo's TraCIException to "none"; any other failure is a
    SimulationError with its message, not a silent "no route"."""
    from nmp_sumo.sim.session import Session, SimulationError

    def traci(*a, **kw):
        raise libsumo.TraCIException("Unknown from-edge 'x'")

    def broken(*a, **kw):
        raise RuntimeError("connection reset")

    monkeypatch.setattr(session_mod.libsumo.simulation, "findRoute", traci)
    monkeypatch.setattr(session_mod.libsumo.vehicle, "getNextTLS", traci)
    assert Session.find_route(None, "x", "y") == ()
    assert Session.next_signal(None, "v") is None
    monkeypatch.setattr(session_mod.libsumo.simulation, "findRoute", broken)
    monkeypatch.setattr(session_mod.libsumo.vehicle, "getNextTLS", broken)
    with pytest.raises(SimulationError, match="connection reset"):
        Session.find_route(None, "x", "y")
    with pytest.raises(SimulationError, match="connection reset"):
        Session.next_signal(None, "v")


def test_simulate_of_routes_with_unknown_edges_is_a_users_one_line_error(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    from cli_checks import assert_one_line_error

    routes = tmp_path / "bad.rou.xml"
    routes.write_text('<routes><vehicle id="v0" depart="0"><route edges="no_such_edge other"/></vehicle></routes>')
    net = Path(__file__).resolve().parents[1] / "sumo_nets" / "priority_junction" / "priority_junction.net.xml"
    proc = subprocess.run([str(Path(sys.executable).parent / "nmp-sumo"), "simulate", "--net", str(net),
                           "--routes", str(routes), "--seed", "0", "--steps", "5", "--log", str(tmp_path / "a.parquet")],
                          capture_output=True, text=True, timeout=300)
    assert_one_line_error(proc, str(routes), "no_such_edge")
