"""Datasets from real SUMO runs (tiny preset): shapes, labels vs LiDAR, resume, kill, corruption, Ray."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.config import get_preset
from nmp_sumo.dataset import open_dataset
from nmp_sumo.dataset.store import read_manifest
from nmp_sumo.errors import UserError
from nmp_sumo.geometry import boxes_overlap
from nmp_sumo.dataset.sample import collate

EXE = str(Path(sys.executable).parent / "nmp-sumo")
ARGS = ["--scenario", "priority_yield", "--seed", "0", "--preset", "tiny", "--duration", "6", "--egos", "2"]


def generate(out: Path, episodes: int = 2, *extra: str, check: bool = True) -> subprocess.CompletedProcess:
    proc = subprocess.run([EXE, "generate", *ARGS, "--episodes", str(episodes), "--out", str(out), *extra],
                          capture_output=True, text=True, timeout=600)
    if check:
        assert proc.returncode == 0, proc.stderr[-2000:]
    return proc


def episode_files(out: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted((out / "episodes").iterdir())}


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ds") / "small"
    generate(out, 2, "--workers", "2")
    return out


def test_dataset_loads_with_the_preset_shapes(small):
    p = get_preset("tiny")
    ds = open_dataset(small, "all", p)
    assert len(ds) > 10
    m = read_manifest(small)
    assert sum(e["samples"] for e in m["episodes"].values()) == len(ds)
    s = ds[0]
    s.check(p.grid, p.time, ds.map_channels)
    assert s.inputs.dtype == np.uint8
    assert set(np.unique(s.inputs[: p.grid.Z * p.time.num_sweeps])) <= {0, 1}
    np.testing.assert_allclose(s.demo[0], [0.0, 0.0], atol=1e-5)  # the demonstration starts at the ego
    np.testing.assert_allclose(s.ego_past[-1], [0.0, 0.0], atol=1e-5)
    assert s.demo.shape == (p.time.num_plan_steps, 2)
    b = collate([(i, ds[i]) for i in range(4)])
    assert b.inputs.shape == (4, s.inputs.shape[0], p.grid.H, p.grid.W)
    # every demonstration moves forward or stays (humans do not reverse)
    for i in range(0, len(ds), 5):
        assert np.all(np.diff(ds[i].demo[:, 0]) >= -0.05)


@pytest.fixture(scope="module")
def dense(tmp_path_factory) -> Path:
    """One episode in the arterial's queues: many vehicles close to the egos."""
    out = tmp_path_factory.mktemp("ds") / "dense"
    subprocess.run([EXE, "generate", "--scenario", "car_following", "--seed", "0", "--preset", "tiny",
                    "--duration", "6", "--egos", "3", "--episodes", "1", "--out", str(out)], check=True,
                   capture_output=True, timeout=600)
    return out


def test_labelled_boxes_contain_the_lidar_points_on_their_vehicle(dense):
    from nmp_sumo.geometry import world_to_ego
    from nmp_sumo.sensors.lidar.sweeps import points_in_ego_frame
    from nmp_sumo.sensors.renderer import InputRenderer

    p = get_preset("tiny")
    ds = open_dataset(dense, "all", p)
    checked = 0
    for i in range(len(ds)):
        s = ds[i]
        if not len(s.gt_points) or s.gt_points.max() == 0:
            continue
        ws = ds.world_state(s.key)
        e = list(ws.actors.ids).index(s.key[2])
        r = InputRenderer(p, ds.net(s.key))
        sw = r.sweep(ws, e)
        pose = (ws.actors.x[e], ws.actors.y[e], ws.actors.heading[e])
        pts = points_in_ego_frame(sw.points, r.lidar)
        for k in np.flatnonzero(s.gt_points > 0):
            box = s.gt_boxes[k, 0]
            # the actor the label is: the one whose world box maps onto it
            j = int(np.argmin(np.hypot(*(world_to_ego(ws.actors.boxes()[:, :2], pose[:2], pose[2]) - box[:2]).T)))
            own = pts[sw.actor == j]
            assert len(own) == s.gt_points[k]
            grown = box.copy()
            grown[2:4] += 0.3  # 15 cm each side: the sensor has 2 cm range noise
            inside = boxes_overlap(np.column_stack([own[:, :2], np.full((len(own), 2), 1e-3), np.zeros(len(own))]),
                                   grown[None])
            assert inside.all()
            checked += 1
        if checked >= 5:
            break
    assert checked >= 1


def test_rerun_skips_finished_episodes_and_changes_no_byte(small):
    before = {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in sorted(small.rglob("*")) if p.is_file()}
    t0 = time.time()
    generate(small, 2, "--workers", "2")
    assert time.time() - t0 < 30  # no episode was re-simulated
    after = {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in sorted(small.rglob("*")) if p.is_file()}
    assert after == before


def test_killed_worker_fails_only_its_episode_and_rerun_matches_uninterrupted(small, tmp_path):
    out = tmp_path / "killed"
    cmd = [EXE, "generate", *ARGS, "--episodes", "3", "--out", str(out), "--workers", "1"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    killed = None
    deadline = time.time() + 120
    while killed is None and time.time() < deadline:
        for pid in _children(proc.pid):
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
            if b"spawn_main" in cmdline and b"resource_tracker" not in cmdline:
                time.sleep(1.5)  # let it get into the episode
                os.kill(pid, signal.SIGKILL)
                killed = pid
                break
        time.sleep(0.1)
    assert killed is not None
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 3  # the run completed, reporting the failed episode (exit 3: some failed)
    m = read_manifest(out)
    failed = [k for k, e in m["episodes"].items() if e["status"] != "ok"]
    assert failed == ["000000"] and "killed by signal 9" in m["episodes"]["000000"]["reason"]
    assert [m["episodes"][k]["status"] for k in ("000001", "000002")] == ["ok", "ok"]
    generate(out, 3, "--workers", "1")  # re-run: redoes only the failed episode
    ref = tmp_path / "ref"
    generate(ref, 3, "--workers", "2")
    assert episode_files(out) == episode_files(ref)
    assert read_manifest(out)["episodes"] == read_manifest(ref)["episodes"]
    # the first two episodes are the same episodes as in the 2-episode dataset
    assert {k: v for k, v in episode_files(ref).items() if k[:6] in ("000000", "000001")} == episode_files(small)


def test_truncated_shard_is_a_clear_error(small, tmp_path):
    import shutil

    bad = tmp_path / "bad"
    shutil.copytree(small, bad)
    shard = bad / "episodes" / "000001.shard.zip"
    shard.write_bytes(shard.read_bytes()[:-100])
    ds = open_dataset(bad, "all")
    with pytest.raises(UserError, match=r"000001\.shard\.zip.*(truncated|corrupt).*re-run 'nmp-sumo generate"):
        for i in range(len(ds)):
            ds[i]
    proc = subprocess.run([EXE, "dataset", "info", str(bad)], capture_output=True, text=True)
    assert proc.returncode == 2 and "000001.shard.zip" in proc.stderr and "Traceback" not in proc.stderr


def test_other_format_version_is_a_clear_error(small, tmp_path):
    import shutil

    old = tmp_path / "old"
    shutil.copytree(small, old)
    m = json.loads((old / "manifest.json").read_text())
    m["format_version"] = 0
    (old / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(UserError, match="format version 0"):
        open_dataset(old)


def test_a_rerun_into_a_dataset_of_the_older_route_channel_is_refused(small, tmp_path):
    import shutil

    old = tmp_path / "old_route"
    shutil.copytree(small, old)
    m = json.loads((old / "manifest.json").read_text())
    del m["route_lanes"]  # made when the route channel drew every lane of the route's edges
    (old / "manifest.json").write_text(json.dumps(m))
    proc = generate(old, 2, "--workers", "1", check=False)
    assert proc.returncode == 2 and "route_lanes differs" in proc.stderr and "Traceback" not in proc.stderr


def test_a_union_of_datasets_reads_each_part_under_its_own_key(small, dense, tmp_path):
    from nmp_sumo.dataset import DatasetUnion

    p = get_preset("tiny")
    a, b = open_dataset(small, "all", p), open_dataset(dense, "all", p)
    u = open_dataset([small, dense], "all", p)
    assert isinstance(u, DatasetUnion) and len(u) == len(a) + len(b)
    first, last = u[len(a) - 1], u[len(a)]  # the last of the first part, the first of the second
    assert first.key == (f"0:{a[len(a) - 1].key[0]}", *a[len(a) - 1].key[1:])
    assert last.key == (f"1:{b[0].key[0]}", *b[0].key[1:])
    assert last.inputs.tobytes() == b[0].inputs.tobytes() and last.inputs.tobytes() != a[0].inputs.tobytes()
    np.testing.assert_array_equal(u.demos(), np.concatenate([a.demos(), b.demos()]))
    assert u.world_state(last.key).time == b.world_state(b[0].key).time
    assert u.net(last.key) == b.net(b[0].key)
    # a part made with other map channels is refused, naming it
    other = tmp_path / "other"
    other.mkdir()
    (other / "episodes").symlink_to(dense / "episodes")
    m = read_manifest(dense)
    m["map_channels"] += 1
    (other / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(UserError, match=rf"{other}.*must match"):
        open_dataset([small, other], "all", p)
    # and one whose route channel drew every lane of the route's edges (no route_lanes: made by
    # an older nmp-sumo), naming both
    m = read_manifest(dense)
    assert m["route_lanes"] == "going_on"
    del m["route_lanes"]
    (other / "manifest.json").write_text(json.dumps(m))
    assert open_dataset(other, "all", p).route_lanes == "every"
    with pytest.raises(UserError, match=rf"{other}.*'every'.*{small}.*'going_on'.*regenerate"):
        open_dataset([small, other], "all", p)


def test_train_on_two_datasets_records_both(small, dense, tmp_path):
    out = tmp_path / "run"
    proc = subprocess.run([EXE, "train", "--data", str(small), "--data", str(dense), "--preset", "tiny",
                           "--steps", "1", "--out", str(out), "--set", "val_every=0",
                           "--set", "num_workers=0", "--set", "tensorboard=false", "--set", "progress=false"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["data"] == [str(small), str(dense)]
    assert (out / "last.pt").exists()


def test_preset_mismatch_is_a_clear_error(small):
    with pytest.raises(UserError, match="preset"):
        open_dataset(small, "all", get_preset("cpu"))


def test_ray_backend_makes_the_same_dataset_as_the_local_pool(small, tmp_path):
    pytest.importorskip("ray")
    out = tmp_path / "ray"
    generate(out, 2, "--ray", "local")
    assert episode_files(out) == episode_files(small)
    assert read_manifest(out)["episodes"] == read_manifest(small)["episodes"]


def _children(pid: int) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(d.name))
    return out


def test_a_shard_that_fails_while_streaming_leaves_no_file(tmp_path):
    """The shard is streamed sample by sample; an error half-way (a full disk, a crash of the
    renderer) leaves neither the shard nor its temp file, and a finished one reads back."""
    from nmp_sumo.dataset.store import Shard, ShardWriter

    occ = (np.arange(3 * 8 * 8).reshape(3, 8, 8) % 3 == 0).astype(np.uint8)
    mp = np.full((2, 8, 8), 255, np.uint8)
    path = tmp_path / "episodes" / "000000.shard.zip"
    with pytest.raises(OSError):
        with ShardWriter(path) as w:
            w.add(occ, mp)
            raise OSError(28, "No space left on device")
    assert list((tmp_path / "episodes").iterdir()) == []
    with ShardWriter(path) as w:
        w.add(occ, mp)
        w.add(1 - occ, mp)
        w.finish({"step": np.array([3, 4], np.int32)})
    assert [p.name for p in (tmp_path / "episodes").iterdir()] == [path.name]
    sh = Shard(path, occ.shape)
    assert len(sh) == 2 and (sh.lidar(1) == 1 - occ).all() and (sh.map(0) == mp).all()
    sh.close()


def test_manifest_says_which_window_each_episode_ran_in(small):
    from nmp_sumo.dataset.generate import episode_seed
    from nmp_sumo.sim.scenarios import spec_for_scenario

    eps = read_manifest(small)["episodes"]
    assert len(eps) == 2
    for k, e in sorted(eps.items()):
        w = e["window"]
        depart = spec_for_scenario("priority_yield", episode_seed(0, int(k))).depart_time
        assert (w["begin"], w["end"]) == (0.0, 3600.0)
        assert w["warmup"] == pytest.approx(depart, abs=1e-6) and w["vehicles_at_depart"] > 0


def test_dataset_info_reports_the_vehicles_the_lidar_sees_per_net(dense):
    ds = open_dataset(dense, "all")
    seen = [int((ds[i].gt_points > 0).sum()) for i in range(len(ds))]
    proc = subprocess.run([EXE, "dataset", "info", str(dense)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    s = json.loads(proc.stdout.splitlines()[-1], parse_constant=lambda c: pytest.fail(f"{c} in the JSON"))
    net = read_manifest(dense)["episodes"]["000000"]["net"]
    assert s["vehicles_per_sample"] == {net: {"samples": len(ds), "mean": round(float(np.mean(seen)), 3)}}
    assert np.mean(seen) > 1.0  # the arterial's queues, seen by the LiDAR
    assert f"  {net}: {np.mean(seen):.2f} ({len(ds)} samples)" in proc.stdout
    assert "warning" not in proc.stdout


def test_dataset_info_warns_of_an_ego_alone(straight_net, tmp_path):
    """The only other vehicle leaves the 500 m road before the ego departs: every sample is empty."""
    routes = tmp_path / "lone.rou.xml"
    routes.write_text('<routes><vType id="car" length="4.5" width="1.8" sigma="0"/>'
                      '<vehicle id="lone" type="car" depart="0" departSpeed="max"><route edges="E"/></vehicle>'
                      '</routes>')
    out = tmp_path / "alone"
    subprocess.run([EXE, "generate", "--net", str(straight_net), "--routes", str(routes), "--seed", "0",
                    "--preset", "tiny", "--duration", "6", "--egos", "1", "--stride", "3", "--episodes", "1",
                    "--workers", "1", "--out", str(out)], check=True, capture_output=True, timeout=300)
    proc = subprocess.run([EXE, "dataset", "info", str(out)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    (v,) = json.loads(proc.stdout.splitlines()[-1])["vehicles_per_sample"].values()
    assert v["samples"] >= 3 and v["mean"] == 0.0
    assert f"warning: {straight_net}: no other vehicle in the LiDAR in any sample" in proc.stdout
