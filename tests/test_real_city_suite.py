"""`drive --suite real_city` means the bundled real-city scenarios, and a drive record names the
junctions its ego route crosses."""

from __future__ import annotations

from nmp_sumo.closedloop.drive import _suites, build_parser
from nmp_sumo.sim.scenarios import HARD, REAL_CITY


def test_real_city_expands_to_the_bundled_cities():
    a = build_parser().parse_args(["--planner", "pdm", "--suite", "real_city,traffic_light", "--episodes", "1",
                                   "--seed", "0", "--out", "x"])
    assert [s.name for s in _suites(a)] == list(REAL_CITY) + ["traffic_light"]
    assert len(REAL_CITY) == 3
    a = build_parser().parse_args(["--planner", "pdm", "--suite", "hard", "--episodes", "1", "--seed", "0",
                                   "--out", "x"])
    assert [s.name for s in _suites(a)] == list(HARD)
    assert set(HARD) == {"hard_red_runner", "hard_blocker", "hard_cut_in", "hard_dilemma", "hard_hidden",
                         "hard_dense_left"}


def test_a_drive_record_names_the_junctions_of_a_random_route():
    from pathlib import Path

    from nmp_sumo.closedloop.suites import Job, run_job

    net = Path(__file__).resolve().parents[1] / "sumo_nets" / "priority_junction" / "priority_junction.net.xml"
    r = run_job(Job("sumo", None, "priority_junction", 0, net=str(net), steps=20))
    assert r["status"] == "ok", r.get("reason")
    assert r["route_junctions"] and all({"junction", "kind"} <= set(j) for j in r["route_junctions"])
    assert len(r["ego_route"]) >= 2
