"""The real-city scenarios (sumo_nets/real/): each runs its own .sumocfg in its own window, with
its own types and demand share, and a seeded ego route that crosses a signalised or priority
junction without turning around.  Real libsumo; warm-ups are cut short to keep the tests fast
(the scenarios themselves warm up until the net has filled)."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sumolib

from nmp_sumo.apps.cli import main as cli
from nmp_sumo.sim.episode import run_episode
from nmp_sumo.sim.log import read_log
from nmp_sumo.sim.nets import get_net
from nmp_sumo.sim.scenarios import REAL_CITY, SCENARIOS, spec_for_scenario
from nmp_sumo.sim.session import SimConfig, sumo_args
from nmp_sumo.sim.window import WarmupConfig

CITY_NET = {"real_bologna": "bologna_acosta", "real_hamburg": "hamburg_tavf",
            "real_bangalore": "bangalore_krcircle"}


def test_each_city_is_a_scenario_listed_by_the_cli(capsys):
    assert REAL_CITY == tuple(CITY_NET) and all(SCENARIOS[n].net == CITY_NET[n] for n in REAL_CITY)
    assert cli(["scenarios"]) == 0
    lines = {ln.split()[0]: ln for ln in capsys.readouterr().out.splitlines() if ln.strip()}
    for name in REAL_CITY:
        assert name in lines and f"net {CITY_NET[name]}" in lines[name]
    assert "LEFT-hand" in lines["real_bangalore"]


@pytest.mark.parametrize("name", REAL_CITY)
def test_city_spec_runs_its_sumocfg_in_its_window_with_its_share_of_demand(name):
    net = get_net(CITY_NET[name])
    spec = spec_for_scenario(name, 4)
    assert spec.name == name and spec.ego_route is None and spec.depart_time is None
    assert spec.inputs.sumocfg == net.sumocfg and spec.inputs.net == net.net
    assert (spec.window.begin, spec.window.end) == (0.0, 3600.0)  # the .sumocfg's <time>
    args = sumo_args(spec.inputs, 4, SimConfig())
    assert args[args.index("-c") + 1] == str(net.sumocfg)
    # the configuration's own additional files first, the bundled nmp_ types after them
    adds = args[args.index("-a") + 1].split(",")
    assert adds[-1].endswith("vtypes.add.xml") and [a for a in adds[:-1]] == [str(p) for p in net.additional]
    if name == "real_hamburg":  # ~1,100 vehicles at once in full: half of the demand
        assert args[args.index("--scale") + 1] == "0.5" and spec.describe()["scale"] == 0.5
    else:
        assert "--scale" not in args and "scale" not in spec.describe()


@pytest.mark.parametrize("name", REAL_CITY)
def test_city_episode_has_traffic_and_a_route_through_a_junction(name, tmp_path):
    spec = replace(spec_for_scenario(name, 1), warmup=WarmupConfig(max_warmup=30.0))
    res = run_episode(spec, 1, tmp_path / "log.parquet", steps=40)
    assert res.status == "ok", res.reason
    assert res.window["warmup"] <= 30.0 + 1e-6 and res.window["vehicles_at_depart"] >= 3
    assert res.route_junctions and {r["kind"] for r in res.route_junctions} <= {"traffic_light", "priority"}
    net = sumolib.net.readNet(str(get_net(CITY_NET[name]).net))
    route = [net.getEdge(e) for e in res.ego_route]
    for a, b in zip(route, route[1:]):
        assert b in a.getOutgoing()
        assert not (b.getFromNode() == a.getToNode() and b.getToNode() == a.getFromNode()), (a, b)
        assert {c.getDirection() for c in a.getConnections(b)} - {"t", "T"}
    assert sum(e.getLength() / e.getSpeed() for e in route) >= spec.duration  # long enough
    log = read_log(res.log)
    assert log.meta["episode"]["route_junctions"] == res.route_junctions
    others = (log.df["kind"] == "vehicle") & ~log.df["is_ego"]
    assert others.sum() > 2 * log.df["is_ego"].sum()  # real traffic around the ego
    if name == "real_bologna":  # the city's own types run, not the bundled mix
        assert set(log.df.loc[others, "vtype"]) - {"nmp_car", "nmp_van", "nmp_truck", "nmp_bus"}


def test_bundled_inputs_of_a_city_are_its_sumocfg_at_its_scale_and_of_a_drawn_net_its_files():
    from nmp_sumo.sim.scenarios import bundled_inputs

    h = get_net("hamburg_tavf")
    i = bundled_inputs(h)
    assert (i.sumocfg, i.net, i.scale, i.routes) == (h.sumocfg, h.net, 0.5, ())
    assert i.additional[:-1] == h.additional and i.additional[-1].name == "vtypes.add.xml"
    g = get_net("grid_town")
    assert bundled_inputs(g) == type(i)(net=g.net, routes=g.routes, additional=g.additional)
