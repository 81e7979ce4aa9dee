"""No silent losses in closed-loop results: an unreadable summary.json or a corrupt episode line
is a one-line error naming the file (and the line) with nothing rewritten; every JSON file a
run writes is strict JSON (NaN / inf are null); ``drive`` exits 3, with the count on one line,
when an episode failed."""

from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import pytest

from nmp_sumo.closedloop.drive import main as drive_main
from nmp_sumo.closedloop.suites import _episode_line, write_outputs
from nmp_sumo.errors import UserError
from nmp_sumo.jsonio import dumps, finite_or_none
from tests.conftest import FIXTURES, netconvert


def _strict(text: str):
    """json.loads that refuses NaN / Infinity, as strict JSON parsers do."""
    def refuse(name):
        raise ValueError(f"{name} in a JSON file")
    return json.loads(text, parse_constant=refuse)


def _episode(planner: str, seed: int, status: str = "failed") -> dict:
    return {"planner": planner, "suite": "traffic_light", "seed": seed, "status": status,
            "reason": "no route", "steps": None}


def _snapshot(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_a_corrupt_summary_is_an_error_and_nothing_is_rewritten(tmp_path):
    write_outputs(tmp_path, [_episode("acc", 0), _episode("sumo", 0)])
    summary = tmp_path / "summary.json"
    assert set(json.loads(summary.read_text())) == {"acc", "sumo"}
    summary.write_text(summary.read_text()[:-20])  # cut short: other planners' rows are in it
    before = _snapshot(tmp_path)
    with pytest.raises(UserError) as e:
        write_outputs(tmp_path, [_episode("pdm", 0)])
    msg = str(e.value)
    assert str(summary) in msg and "line" in msg and "move it away" in msg and "\n" not in msg
    assert _snapshot(tmp_path) == before  # not even pdm's episode file was written


def test_the_drive_cli_refuses_a_corrupt_summary_before_running_anything(tmp_path, capsys):
    (tmp_path / "summary.json").write_text('{"acc": {"traffic_light": {"episodes": 3')
    before = _snapshot(tmp_path)
    assert drive_main(["--planner", "pdm", "--scenario", "traffic_light", "--episodes", "1", "--seed", "0",
                       "--out", str(tmp_path), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and "summary.json" in err
    assert _snapshot(tmp_path) == before


def test_a_corrupt_episode_line_names_the_file_and_line_and_is_kept(tmp_path, capsys):
    write_outputs(tmp_path, [_episode("sumo", 0), _episode("sumo", 1), _episode("sumo", 2)])
    path = tmp_path / "episodes" / "sumo" / "traffic_light.jsonl"
    lines = path.read_text().splitlines()
    lines[1] = lines[1][:25]  # line 2 cut short
    path.write_text("\n".join(lines) + "\n")
    before = _snapshot(tmp_path)
    # the SUMO driver's stored episodes are merged into a rewrite: seed 1 would be dropped
    with pytest.raises(UserError) as e:
        write_outputs(tmp_path, [_episode("sumo", 5)])
    msg = str(e.value)
    assert f"{path} line 2" in msg and "repair or delete" in msg and "\n" not in msg
    assert _snapshot(tmp_path) == before
    # and the CLI says it before any episode runs
    assert drive_main(["--planner", "acc", "--scenario", "traffic_light", "--episodes", "1", "--seed", "0",
                       "--out", str(tmp_path), "--workers", "1"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "traffic_light.jsonl line 2" in err
    assert _snapshot(tmp_path) == before


def test_non_finite_floats_are_written_as_null():
    assert finite_or_none({"a": [1.0, float("nan"), (float("inf"), -float("inf"))], "b": "x", "c": 3}) == \
        {"a": [1.0, None, [None, None]], "b": "x", "c": 3}
    np = pytest.importorskip("numpy")
    assert dumps({"t": np.float64("nan"), "u": np.float32(2.5), "v": np.float32("inf")}, sort_keys=True) == \
        '{"t": null, "u": 2.5, "v": null}'
    line = _episode_line({**_episode("acc", 0, "ok"), "metrics": {"time_to_goal": float("nan")}})
    assert _strict(line)["metrics"]["time_to_goal"] is None
    with pytest.raises(ValueError):  # the guard above is real: the standard library writes NaN
        _strict(json.dumps({"x": float("nan")}))


def test_every_json_file_of_a_drive_run_is_strict_json(tmp_path):
    out = tmp_path / "run"
    assert drive_main(["--planner", "acc", "--scenario", "priority_yield", "--episodes", "1", "--seed", "3",
                       "--out", str(out), "--workers", "2", "--steps", "30"]) == 0
    files = sorted(p for p in out.rglob("*") if p.suffix in (".json", ".jsonl"))
    assert {p.name for p in files} >= {"summary.json", "priority_yield.jsonl"}
    for p in files:
        for line in (p.read_text().splitlines() if p.suffix == ".jsonl" else [p.read_text()]):
            _strict(line)
    ep = _strict((out / "episodes" / "acc" / "priority_yield.jsonl").read_text())
    assert ep["status"] == "ok" and ep["metrics"]["time_to_goal"] is None  # 3 s: not arrived, was NaN
    assert all(v is None or not isinstance(v, float) or math.isfinite(v) for v in ep["metrics"].values())


@pytest.fixture(scope="module")
def pedestrian_net(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ped") / "pedestrian_only.net.xml"
    bad = FIXTURES / "bad"
    subprocess.run([netconvert(), "-n", str(bad / "pedestrian_only.nod.xml"), "-e",
                    str(bad / "pedestrian_only.edg.xml"), "-o", str(out)], check=True, capture_output=True)
    return out


def test_drive_exits_3_with_a_count_when_episodes_fail_and_still_writes_the_summary(tmp_path, capsys,
                                                                                   pedestrian_net):
    out = tmp_path / "run"
    rc = drive_main(["--planner", "acc", "--net", str(pedestrian_net), "--episodes", "2", "--seed", "0",
                     "--out", str(out), "--workers", "2", "--no-reference", "--json"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 3
    assert err[-1] == f"error: 2 of 2 episodes failed; see {out / 'episodes'}"
    row = json.loads((out / "summary.json").read_text())["acc"]["pedestrian_only"]
    assert row["episodes"] == 2 and row["failed"] == 2 and row["failure_reasons"]
    assert "| acc |" in (out / "results.md").read_text() and (out / "results.csv").is_file()
    lines = (out / "episodes" / "acc" / "pedestrian_only.jsonl").read_text().splitlines()
    assert [json.loads(x)["status"] for x in lines] == ["failed", "failed"]


def test_a_second_seed_range_into_the_same_folder_adds_to_the_row(tmp_path):
    """Seeds 10-11 after seeds 0-1 of the same planner and settings make a 4-episode row; a run
    with another checkpoint replaces the row, as it measures something else."""
    write_outputs(tmp_path, [_episode("nmp", 0), _episode("nmp", 1)])
    write_outputs(tmp_path, [_episode("nmp", 10), _episode("nmp", 11)])
    path = tmp_path / "episodes" / "nmp" / "traffic_light.jsonl"
    assert [json.loads(x)["seed"] for x in path.read_text().splitlines()] == [0, 1, 10, 11]
    assert json.loads((tmp_path / "summary.json").read_text())["nmp"]["traffic_light"]["episodes"] == 4
    other = {**_episode("nmp", 12), "checkpoint": "other.pt"}
    write_outputs(tmp_path, [other])
    assert [json.loads(x)["seed"] for x in path.read_text().splitlines()] == [12]
