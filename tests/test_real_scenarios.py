"""Scenario folders as users bring them: a demand window that starts at 3600 s, a .sumocfg with its
own begin, and vehicle types of their own (``bus``, ``passenger``, a ``DEFAULT_VEHTYPE`` override,
a ``vTypeDistribution``).  Built in the test with the wheel's netconvert; real libsumo."""

from __future__ import annotations

import gzip
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import netconvert
from nmp_sumo.apps.cli import main as cli
from nmp_sumo.errors import UserError
from nmp_sumo.sim.episode import run_episode
from nmp_sumo.sim.log import read_log
from nmp_sumo.sim.scenarios import spec_for_net, spec_for_scenario, spec_for_sumocfg
from nmp_sumo.sim.window import (TimeWindow, WarmupConfig, has_filled, parse_time, read_demand,
                                 routes_window, sumocfg_window)

EXE = str(Path(sys.executable).parent / "nmp-sumo")
BEGIN = 3600.0  # [s] the fixture's demand starts an hour in

NODES = """<nodes>
    <node id="C" x="0" y="0" type="traffic_light"/>
    <node id="W" x="-200" y="0" type="dead_end"/>
    <node id="E" x="200" y="0" type="dead_end"/>
    <node id="N" x="0" y="200" type="dead_end"/>
    <node id="S" x="0" y="-200" type="dead_end"/>
</nodes>
"""
EDGES = "<edges>\n" + "".join(
    f'    <edge id="{a}C" from="{a}" to="C" numLanes="1" speed="13.9"/>\n'
    f'    <edge id="C{a}" from="C" to="{a}" numLanes="1" speed="13.9"/>\n' for a in "WENS") + "</edges>\n"

# the user's own types: ids the bundled vtypes.add.xml used to define (bus) or SUMO's defaults
ROUTES = f"""<routes>
    <vType id="DEFAULT_VEHTYPE" length="6.5" width="2.0" sigma="0"/>
    <vType id="passenger" vClass="passenger" length="4.2" sigma="0"/>
    <vType id="bus" vClass="bus" length="12.0" width="2.5" sigma="0"/>
    <vTypeDistribution id="commuters">
        <vType id="commuter_small" length="3.9" probability="0.5" sigma="0"/>
        <vType id="commuter_big" length="5.2" probability="0.5" sigma="0"/>
    </vTypeDistribution>
    <flow id="we" type="passenger" begin="{BEGIN:g}" end="7200" period="3" from="WC" to="CE" departSpeed="max"/>
    <flow id="ew" type="commuters" begin="{BEGIN:g}" end="7200" period="3" from="EC" to="CW" departSpeed="max"/>
    <flow id="ns" type="bus" begin="{BEGIN:g}" end="7200" period="10" from="NC" to="CS" departSpeed="max"/>
    <flow id="sn" begin="{BEGIN:g}" end="7200" period="3" from="SC" to="CN" departSpeed="max"/>
</routes>
"""


def _sumocfg(d: Path, name: str, begin: float, end: float) -> Path:
    p = d / f"{name}.sumocfg"
    p.write_text(f"""<configuration>
    <input>
        <net-file value="cross.net.xml"/>
        <route-files value="cross.rou.xml"/>
    </input>
    <time>
        <begin value="{begin:g}"/>
        <end value="{end:g}"/>
        <step-length value="0.1"/>
    </time>
</configuration>
""")
    return p


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    """A user's scenario folder: a signalised cross, demand from 3600 s, its own types, a .sumocfg."""
    d = tmp_path_factory.mktemp("user_scenario")
    (d / "cross.nod.xml").write_text(NODES)
    (d / "cross.edg.xml").write_text(EDGES)
    subprocess.run([netconvert(), "-n", str(d / "cross.nod.xml"), "-e", str(d / "cross.edg.xml"),
                    "-o", str(d / "cross.net.xml"), "--no-turnarounds", "true", "--no-warnings", "true"],
                   check=True, capture_output=True)
    (d / "cross.rou.xml").write_text(ROUTES)
    _sumocfg(d, "cross", BEGIN, 4200.0)
    return d


# --- the window, parsed (no SUMO) ------------------------------------------------------------------

def test_sumo_time_values_parse_in_seconds_and_clock_notation():
    assert parse_time("3600") == 3600.0 and parse_time("25200.5") == 25200.5
    assert parse_time("7:00:00") == 25200.0 and parse_time("1:00:00:00") == 86400.0
    assert parse_time("triggered") is None and parse_time(None) is None


def test_demand_window_from_vehicles_trips_and_flows_gz_included(tmp_path):
    gz = tmp_path / "d.rou.xml.gz"
    with gzip.open(gz, "wt") as f:
        f.write('<routes><vehicle id="a" depart="25300"><route edges="x"/></vehicle>'
                '<trip id="b" depart="triggered" from="x" to="y"/>'
                '<flow id="f" begin="25200" number="10" period="30" from="x" to="y"/></routes>')
    plain = tmp_path / "p.rou.xml"
    plain.write_text('<routes><trip id="c" depart="7:30:00" from="x" to="y"/></routes>')
    d = read_demand([gz, plain])
    assert sorted(d.intervals) == [(25200.0, 25500.0), (25300.0, 25300.0), (27000.0, 27000.0)]
    assert routes_window((gz, plain)) == TimeWindow(25200.0, 27000.0)
    assert d.departs_within(25400.0, 25450.0) and not d.departs_within(25501.0, 26000.0)


def test_sumocfg_window_is_its_begin_and_end(folder):
    routes = (folder / "cross.rou.xml",)
    assert sumocfg_window(folder / "cross.sumocfg", routes) == TimeWindow(3600.0, 4200.0)


def test_warmup_stops_when_the_count_stops_rising():
    rising = [float(k) for k in range(40)]  # +10 vehicles per 10-step window: still filling
    assert not has_filled(rising, 10, 0.05)
    flat = [0.0] * 10 + [50.0] * 10 + [51.0] * 10  # +2 %: filled
    assert has_filled(flat, 10, 0.05)
    assert not has_filled([0.0] * 20, 10, 0.05)  # an empty net has not filled
    assert not has_filled([50.0] * 15, 10, 0.05)  # fewer than two windows yet
    with pytest.raises(ValueError, match="max_warmup"):
        WarmupConfig(max_warmup=-1.0)
    with pytest.raises(ValueError, match="end"):
        TimeWindow(3600.0, 3600.0)


# --- a user's scenario, run ------------------------------------------------------------------------

def test_net_and_routes_with_the_users_types_start_and_log_them(folder, tmp_path):
    """Regression: the bundled vtypes.add.xml defined ``bus``; SUMO refused the user's routes."""
    log = tmp_path / "net.parquet"
    rc = cli(["simulate", "--net", str(folder / "cross.net.xml"), "--routes", str(folder / "cross.rou.xml"),
              "--seed", "0", "--steps", "100", "--log", str(log)])
    assert rc == 0
    lg = read_log(log)
    w = lg.meta["episode"]["window"]
    assert w["begin"] == BEGIN and w["end"] == 7200.0 and 0.0 < w["warmup"] <= 300.0
    df = lg.df[lg.df["kind"] == "vehicle"]
    assert df["time"].min() > BEGIN
    others = df[~df["is_ego"]]
    types = set(others["vtype"])
    assert types == {"bus", "passenger", "DEFAULT_VEHTYPE", "commuter_small", "commuter_big"}
    # the user's types are theirs, not redefined: DEFAULT_VEHTYPE is the file's 6.5 m
    lengths = others.groupby("vtype")["length"].unique().map(lambda a: sorted(a.tolist())).to_dict()
    assert lengths == {"DEFAULT_VEHTYPE": [6.5], "passenger": [4.2], "bus": [12.0],
                       "commuter_small": [3.9], "commuter_big": [5.2]}
    ego = df[df["is_ego"]]
    assert set(ego["vtype"]) == {"nmp_ego"} and set(ego["length"]) == {4.5}


def test_sumocfg_runs_from_its_begin_with_traffic_at_every_step(folder, tmp_path):
    log = tmp_path / "cfg.parquet"
    rc = cli(["simulate", "--sumocfg", str(folder / "cross.sumocfg"), "--seed", "1", "--steps", "200",
              "--log", str(log)])
    assert rc == 0
    lg = read_log(log)
    w = lg.meta["episode"]["window"]
    assert (w["begin"], w["end"]) == (BEGIN, 4200.0)
    assert 30.0 <= w["warmup"] <= 300.0 and w["vehicles_at_depart"] >= 5
    veh = lg.df[lg.df["kind"] == "vehicle"]
    per_step = veh[~veh["is_ego"]].groupby("step").size().reindex(sorted(veh["step"].unique()), fill_value=0)
    assert len(per_step) == 200 and per_step.min() >= 1  # never an ego alone
    assert veh["time"].min() == pytest.approx(BEGIN + w["warmup"] + 0.1, abs=1e-6)
    assert veh["is_ego"].any()  # the ego drove in that traffic


def test_the_episode_ends_by_the_windows_end(folder, tmp_path):
    cfg = _sumocfg(folder, "short", BEGIN, BEGIN + 40.0)
    spec = spec_for_sumocfg(cfg, seed=0, duration=60.0)  # 60 s asked, the window has 40 s
    res = run_episode(spec, 0, tmp_path / "short.parquet")
    assert res.status == "ok", res.reason
    assert res.window["warmup"] == 0.0  # the cap leaves the duration room first
    assert read_log(res.log).df["time"].max() <= BEGIN + 40.0 + 1e-6
    assert res.steps == 400


def test_bundled_scenarios_keep_their_window_from_zero():
    spec = spec_for_scenario("traffic_light", 1)
    assert spec.window == TimeWindow(0.0, 3600.0) and spec.inputs.begin == 0.0
    assert spec.depart_time == 180.0  # the catalog's, not the adaptive warm-up


@pytest.mark.parametrize("begin, end, expect", [
    (4200.0, 3600.0, r"<begin> 4200 s is not before <end> 3600 s"),
    (3600.0, 3600.0, r"<begin> 3600 s is not before <end> 3600 s"),
    (0.0, 1800.0, r"no vehicle departs in its window \[0, 1800\) s; its demand departs 3600-7200 s"),
])
def test_a_window_that_cannot_run_is_one_line_and_exit_2(folder, tmp_path, capsys, begin, end, expect):
    cfg = _sumocfg(folder, f"bad_{int(begin)}_{int(end)}", begin, end)
    rc = cli(["simulate", "--sumocfg", str(cfg), "--seed", "0", "--steps", "5",
              "--log", str(tmp_path / "x.parquet")])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1
    assert err.startswith(f"error: {cfg.resolve()}: ") and re.search(expect, err), err
    assert not (tmp_path / "x.parquet").exists()


def test_routes_without_any_departure_are_a_user_error(folder, tmp_path):
    empty = tmp_path / "types_only.rou.xml"
    empty.write_text('<routes><vType id="bus" vClass="bus"/></routes>')
    with pytest.raises(UserError, match="no vehicle, trip or flow departs"):
        spec_for_net(folder / "cross.net.xml", empty, seed=0)


def test_generate_from_the_sumocfg_makes_samples_with_other_vehicles(folder, tmp_path):
    from nmp_sumo.config import get_preset
    from nmp_sumo.dataset import open_dataset

    out = tmp_path / "ds"
    proc = subprocess.run([EXE, "generate", "--sumocfg", str(folder / "cross.sumocfg"), "--seed", "0",
                           "--episodes", "1", "--out", str(out), "--preset", "tiny", "--duration", "6",
                           "--egos", "1", "--stride", "3", "--workers", "1"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    ds = open_dataset(out, "all", get_preset("tiny"))
    assert len(ds) >= 3
    others = np.array([int(ds[i].gt_valid[:, 0].sum()) for i in range(len(ds))])
    print("other vehicles per sample:", others.tolist())
    assert (others >= 1).mean() >= 0.25, others.tolist()  # an ego alone in an empty net: all 0
