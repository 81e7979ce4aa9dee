"""The bundled SUMO networks in sumo_nets/: they load, are connected, rebuild byte-for-byte, and
show the signal / priority behaviour their scenarios rely on. libsumo checks run in subprocesses
(libsumo allows one simulation per process)."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

NETS = Path(__file__).resolve().parent.parent / "sumo_nets"
CATALOG = json.loads((NETS / "catalog.json").read_text())["nets"]
BY_NAME = {e["name"]: e for e in CATALOG}
BUILT = {n: e for n, e in BY_NAME.items() if "sumocfg" not in e}  # drawn here, built by build.py
REAL = {n: e for n, e in BY_NAME.items() if "sumocfg" in e}  # real cities, run by their .sumocfg


def _net(name: str):
    return sumolib.net.readNet(str(NETS / BY_NAME[name]["net"]), withInternal=True)


def test_catalog_lists_the_five_nets_and_the_three_cities():
    assert sorted(BUILT) == ["arterial", "grid_town", "priority_junction", "roundabout", "unprotected_left"]
    assert sorted(REAL) == ["bangalore_krcircle", "bologna_acosta", "hamburg_tavf"]


@pytest.mark.parametrize("name", sorted(BUILT))
def test_net_loads_with_internal_lanes_and_its_files_parse(name):
    entry = BY_NAME[name]
    net = _net(name)
    internal = [e for e in net.getEdges(withInternal=True) if e.getFunction() == "internal"]
    assert internal, f"{name}: no junction-internal lanes"
    for rel in entry["routes"] + entry["additional"]:
        root = ET.parse(NETS / rel).getroot()
        assert root.tag in ("routes", "additional")
    assert sorted(t.getID() for t in net.getTrafficLights()) == entry["tls"]
    # every flow uses the shared vehicle mix
    for rel in entry["routes"]:
        flows = ET.parse(NETS / rel).getroot().findall("flow")
        assert flows and all(f.get("type") == "nmp_mix" for f in flows)
        assert all(float(f.get("end")) - float(f.get("begin")) >= 3600 for f in flows)


def test_vtypes_mix_has_real_sizes_and_an_ego():
    root = ET.parse(NETS / "vtypes.add.xml").getroot()
    mix = root.find("vTypeDistribution[@id='nmp_mix']")
    types = {t.get("id"): t for t in mix.findall("vType")}
    assert sorted(types) == ["nmp_bus", "nmp_car", "nmp_truck", "nmp_van"]
    assert sum(float(t.get("probability")) for t in types.values()) == pytest.approx(1.0)
    assert (float(types["nmp_car"].get("length")), float(types["nmp_car"].get("width"))) == (4.5, 1.8)
    assert float(types["nmp_bus"].get("length")) == 12.0 and float(types["nmp_truck"].get("height")) == 3.5
    ego = root.find("vType[@id='nmp_ego']")
    assert ego is not None and float(ego.get("length")) == 4.5


def test_every_bundled_type_id_carries_the_prefix_that_cannot_clash():
    """Regression: a user's routes defining ``bus`` made SUMO refuse the bundled vtypes.add.xml."""
    root = ET.parse(NETS / "vtypes.add.xml").getroot()
    ids = [e.get("id") for e in root.iter() if e.tag in ("vType", "vTypeDistribution")]
    assert len(ids) == 6 and all(i.startswith("nmp_") for i in ids), ids


@pytest.mark.parametrize("name", sorted(REAL))
def test_real_city_folder_holds_what_its_sumocfg_names_and_its_licence(name):
    """Each real-city folder is complete (its .sumocfg's files, as the catalog lists them) and
    carries its source note and licence beside the files."""
    from nmp_sumo.sim.nets import get_net, sumocfg_inputs

    entry = BY_NAME[name]
    net, routes, adds = sumocfg_inputs((NETS / entry["sumocfg"]).resolve())
    assert net == (NETS / entry["net"]).resolve()
    assert [p.relative_to(NETS.resolve()).as_posix() for p in routes] == entry["routes"]
    assert [p.relative_to(NETS.resolve()).as_posix() for p in adds] == entry["additional"]
    folder = (NETS / entry["sumocfg"]).parent
    assert (folder / "SOURCE.md").is_file() and entry["source"] == entry["sumocfg"].rsplit("/", 1)[0] + "/SOURCE.md"
    licence = "ODbL" if name == "bangalore_krcircle" else "EPL-2.0"
    assert licence in (folder / "SOURCE.md").read_text()
    if licence == "EPL-2.0":
        assert "Eclipse Public License - v 2.0" in (folder / "LICENSE.EPL-2.0").read_text()
    assert sorted(t.getID() for t in sumolib.net.readNet(str(NETS / entry["net"])).getTrafficLights()) == entry["tls"]
    bundled = get_net(name)
    assert bundled.sumocfg == NETS / entry["sumocfg"] and bundled.scale == entry.get("scale", 1.0)


@pytest.mark.parametrize("name", sorted(BUILT))
def test_ego_routes_are_connected(name):
    net = _net(name)
    routes = BY_NAME[name]["ego_routes"]
    assert routes
    for rname, r in routes.items():
        edges = [net.getEdge(e) for e in r["edges"]]
        for a, b in zip(edges, edges[1:]):
            assert b in a.getOutgoing(), f"{name}/{rname}: {a.getID()} does not lead to {b.getID()}"
        assert r["depart_time"] >= 120


def test_required_ego_route_names():
    names = {n: set(e["ego_routes"]) for n, e in BUILT.items()}
    assert "traffic_light" in names["grid_town"]
    assert len([r for r in names["grid_town"] if r.startswith("town_")]) >= 3
    assert "left_turn" in names["unprotected_left"]
    assert "minor_to_major" in names["priority_junction"]
    assert {"corridor", "queue"} <= names["arterial"]


def test_traffic_light_route_approach_and_exit_lengths():
    net = _net("grid_town")
    edges = BY_NAME["grid_town"]["ego_routes"]["traffic_light"]["edges"]
    # west1A1 (184.0 m) + west1A1.bay (38.1 m) before A1, then A1B1 (98.1 m) after it
    assert edges == ["west1A1", "west1A1.bay", "A1B1"]
    assert net.getEdge("west1A1").getLength() + net.getEdge("west1A1.bay").getLength() >= 150
    assert net.getEdge("A1B1").getLength() + 12.0 >= 100  # + the junction crossing
    assert net.getEdge("west1A1.bay").getToNode().getType() == "traffic_light"


def test_rebuild_is_byte_identical(tmp_path):
    proc = subprocess.run([sys.executable, str(NETS / "build.py"), "--out-dir", str(tmp_path), "unprotected_left"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    built = (tmp_path / "unprotected_left.net.xml").read_bytes()
    assert built == (NETS / "unprotected_left" / "unprotected_left.net.xml").read_bytes()


_PERMISSIVE_CHECK = r"""
import libsumo as ts, sys
nets = sys.argv[1]
ts.start(["sumo", "-n", nets + "/unprotected_left/unprotected_left.net.xml", "-r",
          nets + "/unprotected_left/unprotected_left.rou.xml", "-a", nets + "/vtypes.add.xml",
          "--step-length", "0.1", "--seed", "1", "--no-step-log", "true", "--no-warnings", "true"])
links = ts.trafficlight.getControlledLinks("C")
left = [i for i, l in enumerate(links) if l and l[0][0] == "SC.bay_2" and l[0][1] == "CW_1"]
oncoming = [i for i, l in enumerate(links) if l and l[0][0].startswith("NC.bay_") and l[0][1].startswith("CS_")]
both = 0
for _ in range(300):
    ts.simulationStep()
    s = ts.trafficlight.getRedYellowGreenState("C")
    if all(s[i] == "g" for i in left) and all(s[i] == "G" for i in oncoming):
        both += 1
print(len(left), len(oncoming), both)
ts.close()
"""


def test_unprotected_left_is_permissive_while_oncoming_has_green():
    proc = subprocess.run([sys.executable, "-c", _PERMISSIVE_CHECK, str(NETS)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    n_left, n_oncoming, both = map(int, proc.stdout.split())
    assert (n_left, n_oncoming) == (1, 2)
    # phase 0 of C is the 42 s north-south green (left 'g', through 'G'): all 300 steps (30 s) are in it
    assert both == 300


def test_priority_junction_minor_road_yields():
    net = _net("priority_junction")
    c = net.getNode("C")
    assert c.getType() == "priority"
    root = ET.parse(NETS / "priority_junction" / "priority_junction.net.xml").getroot()
    states = {(x.get("from"), x.get("to")): x.get("state") for x in root.findall("connection")
              if x.get("from") in ("SC", "NC", "WC", "EC")}
    # minor-road movements are minor links ('m': yield), major-road through is major ('M')
    assert states[("SC", "CW")] == "m" and states[("SC", "CN")] == "m"
    assert states[("WC", "CE")] == "M"
    # the minor left turn SC->CW has foes (links it must yield to)
    req = {r.get("index"): r for r in root.find("junction[@id='C']").findall("request")}
    assert any("1" in r.get("response") for r in req.values())


def test_nets_are_found_in_the_checkout_and_the_env_var_overrides(monkeypatch, tmp_path):
    from nmp_sumo.sim.nets import _installed_nets, nets_root

    monkeypatch.delenv("NMP_SUMO_NETS", raising=False)
    assert _installed_nets() is None  # an editable install has no nets_data package
    assert nets_root() == NETS
    monkeypatch.setenv("NMP_SUMO_NETS", str(tmp_path))
    assert nets_root() == tmp_path
