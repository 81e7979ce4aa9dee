"""``drive`` on a user's scenario folder (the one tests/test_real_scenarios.py builds: demand from
3600 s, its own ``bus`` / ``passenger`` types, a ``.sumocfg`` with begin 3600): ``--sumocfg`` and
``--net --routes`` finish with no failed episode, the records say which window was used and how
many vehicles were around the ego, and an ego alone is a warning in the table.  Real libsumo."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.closedloop.drive import main as drive_main
from nmp_sumo.closedloop.metrics import AROUND_GRID, vehicles_around
from nmp_sumo.sim.state import Actors, EgoState, WorldState
from test_real_scenarios import BEGIN, folder  # noqa: F401 - the scenario folder fixture


def _lines(out: Path, planner: str, suite: str) -> list[dict]:
    return [json.loads(x) for x in (out / "episodes" / planner / f"{suite}.jsonl").read_text().splitlines()]


def test_drive_sumocfg_runs_its_window_with_reference_and_video(folder, tmp_path):  # noqa: F811
    out = tmp_path / "run"
    rc = drive_main(["--planner", "pdm", "--sumocfg", str(folder / "cross.sumocfg"), "--episodes", "1",
                     "--seed", "0", "--steps", "100", "--out", str(out), "--workers", "2", "--video"])
    assert rc == 0
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary) == {"pdm", "sumo"}  # the SUMO driver's reference ran beside it
    for planner in ("pdm", "sumo"):
        row = summary[planner]["cross"]
        assert row["episodes"] == 1 and row["failed"] == 0 and row["alone_seeds"] == []
        assert row["vehicles_around"] > 0
        (r,) = _lines(out, planner, "cross")
        assert r["status"] == "ok" and r["steps"] == 100
        w = r["window"]
        assert (w["begin"], w["end"]) == (BEGIN, 4200.0) and 0.0 < w["warmup"] <= 300.0
        assert w["vehicles_at_depart"] >= 5 and r["vehicles_around"] > 0
    assert summary["pdm"]["cross"]["progress_vs_sumo"] is not None
    md = (out / "results.md").read_text()
    assert "### cross" in md and "| around |" in md and "warning" not in md
    assert (out / "videos" / "pdm_cross_0.mp4").stat().st_size > 0


def test_drive_net_with_the_users_routes_finishes_with_traffic(folder, tmp_path):  # noqa: F811
    """Regression: the bundled types clashed with the user's ``bus``; every episode failed."""
    out = tmp_path / "run"
    rc = drive_main(["--planner", "pdm", "--net", str(folder / "cross.net.xml"), "--routes",
                     str(folder / "cross.rou.xml"), "--episodes", "1", "--seed", "2", "--steps", "100",
                     "--out", str(out), "--workers", "1", "--no-reference"])
    assert rc == 0
    (r,) = _lines(out, "pdm", "cross")
    assert r["status"] == "ok", r.get("reason")
    assert r["window"]["begin"] == BEGIN and r["window"]["end"] == 7200.0
    assert r["vehicles_around"] > 0


def test_a_missing_or_malformed_sumocfg_is_one_line_and_exit_2(folder, tmp_path, capsys):  # noqa: F811
    truncated = tmp_path / "cut.sumocfg"
    truncated.write_text('<configuration>\n  <input>\n    <net-file value="cross.net.xml"/>\n')
    twin = tmp_path / "other" / "cross.sumocfg"
    twin.parent.mkdir()
    twin.write_text((folder / "cross.sumocfg").read_text().replace('value="cross.', f'value="{folder}/cross.'))
    cases = [([str(tmp_path / "none.sumocfg")], "none.sumocfg: no such file"),
             ([str(truncated)], "cut.sumocfg: not well-formed XML"),
             ([str(folder / "cross.rou.xml")], "cross.rou.xml: root element <routes>, expected <configuration>"),
             ([str(folder / "cross.sumocfg"), str(twin)], "would both be suite 'cross'")]
    for cfgs, needle in cases:
        argv = ["--planner", "pdm", "--episodes", "1", "--seed", "0", "--out", str(tmp_path / "o")]
        for c in cfgs:
            argv += ["--sumocfg", c]
        assert drive_main(argv) == 2
        err = capsys.readouterr().err
        assert err.startswith("error: ") and err.count("\n") == 1 and needle in err, err
    assert not (tmp_path / "o").exists()  # nothing ran, nothing written


def test_an_ego_alone_counts_zero_and_the_table_warns(straight_net, tmp_path):
    """The only other vehicle drives the 500 m road and leaves before the ego departs."""
    routes = tmp_path / "lone.rou.xml"
    routes.write_text('<routes><vType id="car" length="4.5" width="1.8" sigma="0"/>'
                      '<vehicle id="lone" type="car" depart="0" departSpeed="max"><route edges="E"/></vehicle>'
                      '</routes>')
    out = tmp_path / "run"
    rc = drive_main(["--planner", "sumo", "--net", str(straight_net), "--routes", str(routes), "--episodes",
                     "2", "--seed", "0", "--steps", "50", "--out", str(out), "--workers", "2"])
    assert rc == 0
    lines = _lines(out, "sumo", "straight")
    assert [r["vehicles_around"] for r in lines] == [0.0, 0.0]
    assert all(r["window"]["vehicles_at_depart"] == 0 for r in lines)
    row = json.loads((out / "summary.json").read_text())["sumo"]["straight"]
    assert row["vehicles_around"] == 0.0 and row["alone_seeds"] == [0, 1]
    warn = [ln for ln in (out / "results.md").read_text().splitlines() if "warning" in ln]
    assert len(warn) == 1 and warn[0].startswith("- **warning**: sumo: 2 of 2 episodes had no other vehicle")
    assert "(seeds 0, 1)" in warn[0]


def _state(others_xy: list[tuple[float, float]], heading: float = np.pi / 2) -> WorldState:
    """The ego at (100, 200) heading ``heading`` and other vehicles at ``others_xy`` [m]."""
    xy = np.array([(100.0, 200.0)] + list(others_xy))
    n = len(xy)
    f = np.zeros(n)
    s = np.array(["v"] * n, dtype=object)
    a = Actors(np.array([f"v{k}" for k in range(n)], dtype=object), s, s, xy[:, 0], xy[:, 1], f + heading,
               f + 4.5, f + 1.8, f + 1.5, f, f, f, s)
    ego = EgoState("v0", 100.0, 200.0, heading, 0.0, 0.0, 0.0, 0.0, 4.5, 1.8, "E_0", ("E",), 0, "human")
    return WorldState(0, 0.0, a, ego=ego, ego_index=0)


def test_vehicles_around_counts_centres_inside_the_cpu_grid_in_the_ego_frame():
    g = AROUND_GRID
    assert (g.x_min, g.x_max, g.y_min, g.y_max) == (-28.8, 48.0, -19.2, 19.2)
    # the ego heads north: ego +x is world +y, ego +y (left) is world -x
    inside = [(100.0, 200.0 + 47.9), (100.0, 200.0 - 28.7), (100.0 - 19.1, 200.0), (100.0 + 19.1, 230.0)]
    outside = [(100.0, 200.0 + 48.1), (100.0, 200.0 - 28.9), (100.0 - 19.3, 200.0), (100.0 + 19.3, 230.0)]
    assert vehicles_around([_state(inside + outside)]) == 4.0
    assert vehicles_around([_state(inside), _state([]), _state(outside)]) == pytest.approx(4.0 / 3)
    assert vehicles_around([_state([])]) == 0.0
    assert vehicles_around([]) is None  # the ego never appeared: not measured, not alone
