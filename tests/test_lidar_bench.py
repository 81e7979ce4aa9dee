"""``nmp-sumo bench lidar``: a readable table, then one JSON line with the agreed fields."""

import json

from nmp_sumo.apps.bench.lidar import main

ARGS = ["--repeats", "1", "--azimuth", "128", "--boxes", "5", "--threads", "1"]


def test_bench_prints_a_table_then_one_json_line(capsys, tmp_path):
    assert main(ARGS + ["--png", str(tmp_path / "bev.png")]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) > 4 and lines[1].split("|")[0].strip() == "threads"
    result = json.loads(lines[-1])
    assert {"rays_per_s", "open3d_rays_per_s", "ratio", "agreement", "voxelize_ms"} <= set(result)
    assert result["agreement"] >= 0.999 and result["rays"] == 64 * 128
    assert result["ratio"] == round(result["rays_per_s"] / result["open3d_rays_per_s"], 3)
    assert (tmp_path / "bev.png").stat().st_size > 0


def test_bench_json_prints_only_the_json_line(capsys):
    assert main(ARGS + ["--json"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1 and json.loads(out[0])["threads"] == 1
