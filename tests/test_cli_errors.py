"""Every bad input gets a one-line error naming the file or value, exit code 2, no traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import FIXTURES, netconvert

BAD = FIXTURES / "bad"


def run_cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    exe = Path(sys.executable).parent / "nmp-sumo"
    return subprocess.run([str(exe), *args], capture_output=True, text=True, cwd=cwd, timeout=300)


def assert_user_error(proc: subprocess.CompletedProcess, *needles: str) -> None:
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("error:")
    assert "Traceback" not in proc.stderr
    for n in needles:
        assert n in lines[0], (n, lines[0])


@pytest.fixture(scope="module")
def pedestrian_net(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ped") / "pedestrian_only.net.xml"
    subprocess.run([netconvert(), "-n", str(BAD / "pedestrian_only.nod.xml"), "-e",
                    str(BAD / "pedestrian_only.edg.xml"), "-o", str(out)], check=True, capture_output=True)
    return out


def test_missing_net_file(tmp_path):
    p = tmp_path / "nope.net.xml"
    assert_user_error(run_cli("simulate", "--net", str(p), "--seed", "1", "--log", str(tmp_path / "o.parquet")),
                      str(p), "no such file")


def test_malformed_net_file(tmp_path):
    p = BAD / "truncated.net.xml"
    assert_user_error(run_cli("simulate", "--net", str(p), "--seed", "1", "--log", str(tmp_path / "o.parquet")),
                      "truncated.net.xml", "not well-formed XML")


def test_routes_file_given_as_net(tmp_path):
    p = BAD / "empty.rou.xml"
    assert_user_error(run_cli("simulate", "--net", str(p), "--seed", "1", "--log", str(tmp_path / "o.parquet")),
                      "empty.rou.xml", "expected <net>")


def test_missing_routes_file(tmp_path, straight_net):
    p = tmp_path / "missing.rou.xml"
    assert_user_error(run_cli("simulate", "--net", str(straight_net), "--routes", str(p), "--seed", "1",
                              "--log", str(tmp_path / "o.parquet")), str(p), "no such file")


def test_sumocfg_naming_a_missing_net(tmp_path):
    assert_user_error(run_cli("simulate", "--sumocfg", str(BAD / "missing_net.sumocfg"), "--seed", "1",
                              "--log", str(tmp_path / "o.parquet")), "does_not_exist.net.xml")


def test_unknown_scenario(tmp_path):
    assert_user_error(run_cli("simulate", "--scenario", "no_such_scenario", "--seed", "1",
                              "--log", str(tmp_path / "o.parquet")), "no_such_scenario", "traffic_light")


def test_seed_not_an_integer(tmp_path, straight_net):
    assert_user_error(run_cli("simulate", "--net", str(straight_net), "--seed", "1.5",
                              "--log", str(tmp_path / "o.parquet")), "--seed", "1.5")


def test_net_without_a_drivable_ego_route(tmp_path, pedestrian_net):
    log = tmp_path / "o.parquet"
    assert_user_error(run_cli("simulate", "--net", str(pedestrian_net), "--routes", str(BAD / "footpath_trip.rou.xml"),
                              "--seed", "1", "--log", str(log)), "pedestrian_only.net.xml", "no drivable route")
    assert not log.exists()
    # without demand the random-demand generator fails first: still one line naming the net
    assert_user_error(run_cli("simulate", "--net", str(pedestrian_net), "--seed", "1", "--log", str(log)),
                      "pedestrian_only.net.xml")


def test_unreadable_log_names_the_file(tmp_path):
    from nmp_sumo.errors import UserError
    from nmp_sumo.sim.log import read_log

    p = tmp_path / "broken.parquet"
    p.write_bytes(b"PAR1 not really")
    with pytest.raises(UserError, match="broken.parquet"):
        read_log(p)


def test_atomic_write_leaves_no_half_file(tmp_path):
    from nmp_sumo.fileio import atomic_write_bytes

    target = tmp_path / "log.parquet"

    def crash(tmp: str) -> None:
        Path(tmp).write_bytes(b"half")
        raise RuntimeError("killed mid-write")

    with pytest.raises(RuntimeError):
        atomic_write_bytes(target, crash)
    assert list(tmp_path.iterdir()) == []


def test_atomic_write_text_replaces_whole_files_only(tmp_path):
    from nmp_sumo.fileio import atomic_write_text

    target = tmp_path / "results.json"
    atomic_write_text(target, '{"a": 1}\n')
    atomic_write_text(target, "é\n")
    assert target.read_bytes() == "é\n".encode()
    assert [p.name for p in tmp_path.iterdir()] == ["results.json"]
    folder = tmp_path / "a_folder"
    folder.mkdir()
    with pytest.raises(IsADirectoryError):
        atomic_write_text(folder, "x")  # the rename onto a folder fails: no temp file is left
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_folder", "results.json"]


@pytest.mark.parametrize("setting, needle", [("loss.cls_loss=hinge", "cls_loss"),
                                             ("det_threshold=1.5", "det_threshold"),
                                             ("trainable=perception_heads", "detection_only"),
                                             ("trainable=backbone", "trainable")])
def test_train_rejects_a_bad_setting_in_one_line(tmp_path, setting, needle):
    proc = run_cli("train", "--data", "synthetic:4", "--preset", "tiny", "--out", str(tmp_path / "run"),
                   "--steps", "1", "--set", setting)
    assert_user_error(proc, needle)
    assert not (tmp_path / "run" / "last.pt").exists()


def test_train_refuses_synthetic_data_beside_a_dataset_in_one_line(tmp_path):
    proc = run_cli("train", "--data", "synthetic:4", "--data", str(tmp_path), "--preset", "tiny",
                   "--out", str(tmp_path / "run"), "--steps", "1")
    assert_user_error(proc, "--data", "synthetic:N cannot be combined")
    assert not (tmp_path / "run" / "last.pt").exists()


def run_script(script: str, *args: str) -> subprocess.CompletedProcess:
    root = Path(__file__).resolve().parents[1]
    return subprocess.run([sys.executable, str(root / script), *args], capture_output=True, text=True,
                          cwd=root, timeout=300)


def test_evaluation_scripts_report_bad_input_like_the_cli(tmp_path):
    missing = tmp_path / "nope.pt"
    assert_user_error(run_script("evaluation/openloop.py", "--checkpoint", str(missing), "--data", "synthetic:4",
                                 "--out", str(tmp_path / "ol")), str(missing))
    assert_user_error(run_script("evaluation/drive.py", "--planner", "nmp", "--checkpoint", str(missing),
                                 "--scenario", "traffic_light", "--episodes", "1", "--seed", "0",
                                 "--out", str(tmp_path / "cl")), str(missing))
    assert_user_error(run_script("evaluation/drive.py", "--planner", "warp-drive", "--scenario", "traffic_light",
                                 "--episodes", "1", "--seed", "0", "--out", str(tmp_path / "cl")), "warp-drive")


def test_evaluation_drive_script_runs_an_episode(tmp_path):
    out = tmp_path / "cl"
    proc = run_script("evaluation/drive.py", "--planner", "acc", "--scenario", "traffic_light", "--episodes", "1",
                      "--seed", "0", "--steps", "30", "--out", str(out), "--workers", "1", "--no-reference", "--json")
    assert proc.returncode == 0, proc.stderr
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert summary["acc"]["traffic_light"]["episodes"] == 1
