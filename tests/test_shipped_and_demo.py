"""The shipped planner, the demo's quick run, and the README's commands against the CLI."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import cv2
import pytest

from nmp_sumo.errors import UserError

ROOT = Path(__file__).resolve().parents[1]
EXE = str(Path(sys.executable).parent / "nmp-sumo")


def test_shipped_checkpoint_verifies_and_drives_one_episode():
    from nmp_sumo.closedloop.loop import run_closed_loop
    from nmp_sumo.closedloop.planners import make_planner
    from nmp_sumo.sensors.hdmap.vector import load_vector_map
    from nmp_sumo.sim.scenarios import spec_for_scenario
    from nmp_sumo.model.shipped import shipped_checkpoint

    ckpt = shipped_checkpoint()
    assert ckpt.stat().st_size < 5_000_000  # small enough to ship
    spec = spec_for_scenario("traffic_light", seed=3)
    lp = make_planner("nmp", None, load_vector_map(spec.inputs.net))
    assert lp.preset is not None and lp.preset.name == "cpu"
    res = run_closed_loop(spec, 3, lp.planner, steps=25, preset=lp.preset)
    assert res.episode.status == "ok", res.episode.reason
    assert len(res.records) >= 10  # it replanned at 10 Hz once the ego went external
    assert res.planning_failures < len(res.records)


def test_the_shipped_provenance_describes_the_shipped_file():
    """nmp_cpu.json is the README's record of how the checkpoint was made: its checksum,
    operating point and step count are those of the file that ships."""
    from nmp_sumo.model.shipped import DATA, shipped_checkpoint
    from nmp_sumo.model.checkpoint import load_checkpoint

    prov = json.loads((DATA / "nmp_cpu.json").read_text())
    assert prov["sha256"] == (DATA / "nmp_cpu.pt.sha256").read_text().split()[0]
    _, _, cfg, step = load_checkpoint(shipped_checkpoint())
    assert cfg.det_threshold == pytest.approx(prov["det_threshold"]["value"])
    assert step == prov["stages"][-1]["steps"]  # a fine-tune counts its own steps
    assert prov["total_steps"] == sum(st["steps"] for st in prov["stages"])
    assert f"--out {prov['stages'][-1]['out']} " in prov["stages"][-1]["command"] + " "


def test_modified_shipped_checkpoint_is_a_clear_error(tmp_path, monkeypatch):
    import nmp_sumo.model.shipped as shipped

    d = tmp_path / "data"
    shutil.copytree(shipped.DATA, d)
    p = d / shipped.NAME
    b = bytearray(p.read_bytes())
    b[len(b) // 2] ^= 0xFF
    p.write_bytes(bytes(b))
    monkeypatch.setattr(shipped, "DATA", d)
    with pytest.raises(UserError, match="checksum"):
        shipped.shipped_checkpoint()


def test_readme_commands_exist_in_the_cli():
    help_text = subprocess.run([EXE, "--help"], capture_output=True, text=True).stdout
    listed = set(re.findall(r"\{([a-z,]+)\}", help_text)[0].split(","))
    readme = (ROOT / "README.md").read_text()
    used = set(re.findall(r"`nmp-sumo ([a-z]+)", readme))
    assert used and used <= listed, used - listed
    bench = subprocess.run([EXE, "bench", "--help"], capture_output=True, text=True).stdout
    for name in re.findall(r"nmp-sumo bench ([a-z]+)", readme):
        assert name in bench, name


def test_demo_quick_leaves_every_promised_file(tmp_path):
    out = tmp_path / "demo_out"
    proc = subprocess.run([EXE, "demo", "--quick", "--out", str(out)], capture_output=True, text=True,
                          timeout=1200)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    s = json.loads((out / "summary.json").read_text())
    table = Path(s["closed_loop_table"]).read_text()
    assert "| nmp |" in table and "| acc |" in table and "| pdm |" in table
    summary = json.loads(Path(s["closed_loop_json"]).read_text())
    assert set(summary) >= {"nmp", "acc", "pdm"}
    ol = Path(s["open_loop_tables"]).read_text()
    assert "L2" in ol and "Collision" in ol
    assert len(s["videos"]) >= 2
    for v in s["videos"]:
        cap = cv2.VideoCapture(v)
        ok, frame = cap.read()
        assert ok and frame is not None and frame.size > 0, v
    assert s["figures"]
    for f in s["figures"]:
        img = cv2.imread(f)
        assert img is not None and img.size > 0, f
