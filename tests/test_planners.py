"""Planner units: the route reference path, and the NMP planner (tiny preset, random weights)
driving one closed-loop episode end to end."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from nmp_sumo.closedloop.loop import LoopConfig, run_closed_loop
from nmp_sumo.config import get_preset
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.vector import load_vector_map
from nmp_sumo.model.network import NMP
from nmp_sumo.sim.nets import get_net
from nmp_sumo.planning.guard import GuardConfig
from nmp_sumo.planning.nmp import NMPPlanner
from nmp_sumo.planning.route import route_path
from nmp_sumo.sim.scenarios import spec_for_scenario
from nmp_sumo.sensors.renderer import InputRenderer
from nmp_sumo.model.config import TrainConfig


def test_route_path_on_the_straight_road(straight_net):
    vm = load_vector_map(straight_net)
    p = route_path(vm, ["E"], start_lane="E_1", extension=40.0)
    lane_len = float(vm.lane_length[vm.lane_lookup["E_1"]])
    assert p.route_end == pytest.approx(lane_len) and p.length == pytest.approx(lane_len + 40.0)
    assert p.lanes == ("E_1",) and p.controls == ()
    assert np.allclose(p.heading, 0.0) and np.allclose(p.speed_limit, 13.89)
    y1 = float(vm.lane_polyline(vm.lane_lookup["E_1"])[0, 1])
    s, lat = p.project(np.array([[100.0, y1 + 1.0], [250.0, y1 - 0.5]]))
    x0 = float(vm.lane_polyline(vm.lane_lookup["E_1"])[0, 0])
    assert s == pytest.approx([100.0 - x0, 250.0 - x0]) and lat == pytest.approx([1.0, -0.5])
    with pytest.raises(ValueError, match="unknown edge 'Q'"):
        route_path(vm, ["E", "Q"])


def test_route_path_through_a_signalised_junction_with_a_lane_change():
    net = get_net("grid_town")
    vm = load_vector_map(net.net)
    r = net.ego_routes["town_eastbound_turns"]
    p = route_path(vm, r.edges, start_lane=r.edges[0] + "_0")
    tls = [c for c in p.controls if c.tls_id]
    assert [c.tls_id for c in tls] == ["A1", "B1", "C1", "C2", "D2", "D3"]
    assert all(c.s < c.s_exit for c in p.controls)
    step = np.hypot(*np.diff(p.xy, axis=0).T)[:-1]  # the last one is the straight extension
    assert step.max() < 1.5  # continuous: lane changes are blended, junction lanes joined
    assert p.advisory.max() <= p.speed_limit.max() and p.speed_limit.min() < 6.0  # slower in the turns


@pytest.mark.parametrize("commitment,guard", [(0.0, False), (1.0, True)])
def test_nmp_planner_tiny_random_weights_drives_one_episode(commitment, guard):
    preset = get_preset("tiny")
    spec = spec_for_scenario("priority_yield", 1)
    vm = load_vector_map(spec.inputs.net)
    renderer = InputRenderer(preset, vm, seed=1)
    torch.manual_seed(0)
    model = NMP(preset, renderer.channels)
    if guard:  # every anchor a confident detection: the guard has random boxes to keep clear of
        with torch.no_grad():
            model.cls_head[-1].bias.fill_(3.0)
    planner = NMPPlanner(model, preset, TrainConfig(preset="tiny"), num_samples=200,
                         commitment=commitment, guard=GuardConfig() if guard else None,
                         queries=MapQueries(vm) if guard else None)  # the lane alignment too
    res = run_closed_loop(spec, 1, planner, LoopConfig(replan_hz=5.0), steps=40, renderer=renderer)
    assert res.episode.status == "ok" and res.episode.steps == 40
    assert len(res.records) == 15  # 5 Hz over the 3 s after 1 s of history
    assert res.planning_failures == 0, [r.reason for r in res.records if r.fallback][:2]
    assert (planner.last_obstacles > 0) == guard  # the guard saw the boxes (none when off)
    # with commitment on, the planner holds the episode's last plan, and a new episode forgets it
    t = np.asarray(preset.time.plan_times)
    held = planner.commitment._prev is not None
    assert held == (commitment > 0)
    if guard:  # the guard remembers the last plan's obstacles (coasting)
        assert planner.collision_guard.memory._boxes is not None and len(planner.collision_guard.memory._boxes) > 0
    planner.reset()
    assert planner.commitment.penalty(0.0, t, np.zeros(2), 0.0, np.zeros((1, len(t), 2))) is None
    if guard:  # ... and a new episode starts with none
        assert planner.collision_guard.memory._boxes is None and len(planner.collision_guard.memory._seen) == 0
