"""The wheel carries what an installed nmp-sumo needs: every bundled net of the catalog, the
vehicle types, the shipped checkpoint, every module; and installed, it finds its nets through
importlib.resources.  Regression: a non-editable install held none of sumo_nets/."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DATA = "nmp_sumo/sim/nets_data/"  # where pyproject.toml maps sumo_nets/


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel built offline from a copy of the source (the checkout stays untouched)."""
    d = tmp_path_factory.mktemp("wheel")
    src = d / "src"
    src.mkdir()
    skip = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    for name in ("nmp_sumo", "sumo_nets"):
        shutil.copytree(ROOT / name, src / name, ignore=skip)
    env = {**os.environ, "PIP_NO_INDEX": "1", "PIP_DISABLE_PIP_VERSION_CHECK": "1"}
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                           "-w", str(d / "dist"), str(src)], capture_output=True, text=True, env=env,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    (whl,) = (d / "dist").glob("nmp_sumo-*.whl")
    return whl


def test_wheel_holds_every_catalog_net_the_vtypes_and_the_checkpoint(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    cat = json.loads((ROOT / "sumo_nets" / "catalog.json").read_text())["nets"]
    need = {DATA + "catalog.json", DATA + "vtypes.add.xml", "nmp_sumo/model/weights/nmp_cpu.pt"}
    for e in cat:
        need |= {DATA + p for p in [e["net"], *e.get("routes", []), *e.get("additional", [])]}
        if "sumocfg" in e:  # a real city: its configuration, source note and licence too
            folder = e["sumocfg"].rsplit("/", 1)[0]
            need |= {DATA + e["sumocfg"], DATA + e["source"]}
            need |= {DATA + p.relative_to(ROOT / "sumo_nets").as_posix()
                     for p in (ROOT / "sumo_nets" / folder).glob("LICENSE*")}
    assert len(cat) == 8 and not need - names, sorted(need - names)
    # every module of the package (a package missing from pyproject's list would be dropped)
    modules = {p.relative_to(ROOT).as_posix() for p in (ROOT / "nmp_sumo").rglob("*.py")}
    assert not modules - names, sorted(modules - names)


def test_installed_wheel_finds_its_nets_without_the_source_tree(wheel, tmp_path):
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)  # a pure wheel unpacked is its installed layout
    code = ("import nmp_sumo, nmp_sumo.sim.nets as n; c = n.catalog(); "
            "print(nmp_sumo.__file__); print(n.nets_root()); print(sorted(c)); "
            "print(all(v.net.is_file() for v in c.values()))")
    env = {k: v for k, v in os.environ.items() if k != "NMP_SUMO_NETS"}
    env["PYTHONPATH"] = str(site)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                          cwd=tmp_path, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    pkg, root, names, ok = proc.stdout.strip().splitlines()
    assert Path(pkg).is_relative_to(site)  # the unpacked wheel, not the checkout
    assert Path(root) == site / "nmp_sumo" / "sim" / "nets_data"
    assert names == str(["arterial", "bangalore_krcircle", "bologna_acosta", "grid_town", "hamburg_tavf",
                         "priority_junction", "roundabout", "unprotected_left"])
    assert ok == "True"
