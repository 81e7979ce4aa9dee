"""Random ego routes (a user's net, the real cities) go through what the suites test: no
turnaround anywhere, a signalised or priority junction crossed within the episode where the net
has one, long enough for the episode.  Regression: a drawn route ``E, -E`` ran into a dead end and
turned around on SUMO's turnaround connection, which the tracker cannot follow (pdm left the net,
the SUMO driver counted off-road).  Real libsumo, in subprocesses (one simulation per process)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sumolib

from conftest import netconvert

NETS = Path(__file__).resolve().parent.parent / "sumo_nets"
SPEED = 13.9  # [m/s] every edge of the fixture

# a signalised junction J1 and a priority junction J2 (main road W-E, side roads yield) on a
# 900 m road, side arms at both, and a 150 m cul-de-sac N2; netconvert's turnarounds are kept
NODES = """<nodes>
    <node id="W" x="-300" y="0" type="dead_end"/>
    <node id="J1" x="0" y="0" type="traffic_light"/>
    <node id="J2" x="300" y="0" type="priority"/>
    <node id="E" x="600" y="0" type="dead_end"/>
    <node id="N1" x="0" y="300" type="dead_end"/>
    <node id="S1" x="0" y="-300" type="dead_end"/>
    <node id="N2" x="300" y="150" type="dead_end"/>
    <node id="S2" x="300" y="-300" type="dead_end"/>
</nodes>
"""
_PAIRS = (("W", "J1", 2), ("J1", "J2", 2), ("J2", "E", 2), ("J1", "N1", 1), ("J1", "S1", 1),
          ("J2", "N2", 1), ("J2", "S2", 1))
EDGES = "<edges>\n" + "".join(
    f'    <edge id="{a}{b}" from="{a}" to="{b}" numLanes="1" speed="{SPEED}" priority="{p}"/>\n'
    f'    <edge id="{b}{a}" from="{b}" to="{a}" numLanes="1" speed="{SPEED}" priority="{p}"/>\n'
    for a, b, p in _PAIRS) + "</edges>\n"


@pytest.fixture(scope="module")
def uturn_net(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("uturn_net")
    (d / "t.nod.xml").write_text(NODES)
    (d / "t.edg.xml").write_text(EDGES)
    out = d / "t.net.xml"
    subprocess.run([netconvert(), "-n", str(d / "t.nod.xml"), "-e", str(d / "t.edg.xml"), "-o", str(out),
                    "--no-warnings", "true"], check=True, capture_output=True)
    return out


_DRAW = r"""
import json, sys
import numpy as np
from nmp_sumo.sim.scenarios import vtypes_file
from nmp_sumo.sim.session import Session, SumoInputs
net, duration, seeds = sys.argv[1], float(sys.argv[2]), [int(s) for s in sys.argv[3].split(",")]
with Session(SumoInputs(net=net, additional=(vtypes_file(),)), 0) as s:
    out = {"uturn_route": s.find_route(*sys.argv[4].split(",")) if len(sys.argv) > 4 else [], "draws": []}
    for seed in seeds:
        r = s.random_route(np.random.default_rng(seed), duration=duration)
        out["draws"].append({"seed": seed, "route": r, "time": s.route_time(r),
                             "junctions": s.route_junctions(r, duration)})
print(json.dumps(out))
"""


def _draw(net: Path, duration: float, seeds, uturn: str = "") -> dict:
    args = [sys.executable, "-c", _DRAW, str(net), str(duration), ",".join(map(str, seeds))]
    proc = subprocess.run(args + ([uturn] if uturn else []), capture_output=True, text=True, timeout=180)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _turnarounds(net, route) -> list[tuple[str, str]]:
    """Consecutive edges of ``route`` joined only by a dir="t" connection, or an edge and its
    reverse (read with sumolib, independently of the session's own check)."""
    bad = []
    for a, b in zip(route, route[1:]):
        ea, eb = net.getEdge(a), net.getEdge(b)
        dirs = {c.getDirection() for c in ea.getConnections(eb)}
        reverse = eb.getFromNode() == ea.getToNode() and eb.getToNode() == ea.getFromNode()
        if reverse or (dirs and dirs <= {"t", "T"}):
            bad.append((a, b))
    return bad


def _leads_on(net, edge: str) -> bool:
    """Whether ``edge`` continues other than by turning around (not a dead end that forces one)."""
    e = net.getEdge(edge)
    return any(not _turnarounds(net, [edge, nxt.getID()]) for nxt in e.getOutgoing())


def _time(net, route) -> float:
    return sum(net.getEdge(e).getLength() / net.getEdge(e).getSpeed() for e in route)


def test_random_routes_on_a_net_with_turnarounds_never_turn_and_cross_a_junction(uturn_net):
    duration = 40.0  # [s]: 556 m at 13.9 m/s, the road W-E is 900 m
    out = _draw(uturn_net, duration, range(12), "WJ1,J1W")
    net = sumolib.net.readNet(str(uturn_net))
    # SUMO's own router takes the turnaround at J1 here: what the draw must refuse
    assert out["uturn_route"] == ["WJ1", "J1W"] and _turnarounds(net, out["uturn_route"])
    kinds = set()
    for d in out["draws"]:
        r = d["route"]
        assert r and not _turnarounds(net, r), d
        for a, b in zip(r, r[1:]):  # connected
            assert net.getEdge(b) in net.getEdge(a).getOutgoing(), d
        assert _time(net, r) >= duration and d["time"] == pytest.approx(_time(net, r), rel=1e-3), d
        assert d["junctions"], d  # J1 or J2 within the first 40 s
        assert {j for j, _ in d["junctions"]} <= {"J1", "J2"}
        kinds |= {k for _, k in d["junctions"]}
        assert _leads_on(net, r[-1]), d  # never into a dead end (N2, or the boundary's turnarounds)
    assert kinds == {"traffic_light", "priority"}
    assert len({tuple(d["route"]) for d in out["draws"]}) > 3  # the seed varies the route


def test_a_route_that_cannot_be_long_enough_is_the_longest_one(uturn_net):
    out = _draw(uturn_net, 600.0, [0, 1])  # 600 s: no route of the net is that long
    net = sumolib.net.readNet(str(uturn_net))
    for d in out["draws"]:
        assert not _turnarounds(net, d["route"]) and _leads_on(net, d["route"][-1]), d
        # the longest that ends where the road leads on: two 300 m edges into J1 or J2 (an
        # edge to the boundary ends in netconvert's turnaround there)
        assert _time(net, d["route"]) == pytest.approx(600.0 / SPEED, rel=0.05), d


def test_random_routes_on_a_real_city_cross_a_junction_without_turning(tmp_path):
    """bologna_acosta keeps SUMO's turnarounds: the drawn routes avoid them and cross a signal
    or a priority junction within 60 s."""
    netp = NETS / "real" / "bologna_acosta" / "acosta_buslanes.net.xml"
    out = _draw(netp, 60.0, range(6))
    net = sumolib.net.readNet(str(netp))
    assert any(c.getDirection() == "t" for e in net.getEdges() for cs in e.getOutgoing().values() for c in cs)
    for d in out["draws"]:
        r = d["route"]
        assert r and not _turnarounds(net, r), d
        assert d["junctions"] and _time(net, r) >= 60.0, d
        tls = {t.getID() for t in net.getTrafficLights()}
        for j, kind in d["junctions"]:
            node = net.getNode(j)
            assert (kind == "traffic_light") == (node.getType() == "traffic_light" or j in tls), (j, kind)


def test_the_episode_record_and_the_log_say_which_junctions_the_route_crosses(uturn_net, tmp_path):
    from nmp_sumo.sim.episode import run_episode
    from nmp_sumo.sim.log import read_log
    from nmp_sumo.sim.scenarios import spec_for_net

    spec = spec_for_net(uturn_net, None, seed=3, duration=40.0, warmup=5.0)
    res = run_episode(spec, 3, tmp_path / "log.parquet", steps=20)
    assert res.status == "ok", res.reason
    assert res.route_junctions and {r["kind"] for r in res.route_junctions} <= {"traffic_light", "priority"}
    assert read_log(res.log).meta["episode"]["route_junctions"] == res.route_junctions
    assert res.summary()["route_junctions"] == res.route_junctions
