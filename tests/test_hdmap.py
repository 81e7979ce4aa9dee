"""HD map: vector map, raster channels, queries and bad input, on small nets built here with the
wheel's netconvert from the plain XML in tests/fixtures/hdmap/ (coordinates kept as written)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.config import GridConfig, get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.sensors.hdmap import channels as ch
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.raster import MapRasterizer, RasterConfig
from nmp_sumo.sensors.hdmap.vector import DASHED, SOLID, YELLOW, load_vector_map
from nmp_sumo.sensors.hdmap.viz import map_to_bgr
from nmp_sumo.sim.state import SignalLink

FIX = Path(__file__).parent / "fixtures" / "hdmap"
ROOT = Path(__file__).resolve().parent.parent
REAL = ROOT / "sumo_nets" / "real"  # the bundled real-city nets


def _netconvert(out: Path, nod: str, edg: str, *extra: str) -> Path:
    exe = Path(sys.executable).parent / "netconvert"
    exe = str(exe) if exe.exists() else shutil.which("netconvert")
    subprocess.run([exe, "-n", str(FIX / nod), "-e", str(FIX / edg), "-o", str(out),
                    "--offset.disable-normalization", "true", "--no-warnings", "true", *extra],
                   check=True, capture_output=True)
    return out


@pytest.fixture(scope="module")
def nets(tmp_path_factory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("hdmap_nets")
    out = {
        "straight": _netconvert(d / "straight.net.xml", "straight.nod.xml", "straight.edg.xml"),
        "twoway": _netconvert(d / "twoway.net.xml", "straight.nod.xml", "twoway.edg.xml",
                              "--no-turnarounds", "true"),
        "cross": _netconvert(d / "cross.net.xml", "cross.nod.xml", "cross.edg.xml",
                             "--no-turnarounds", "true"),
        "yield": _netconvert(d / "yield.net.xml", "yield.nod.xml", "yield.edg.xml",
                             "--no-turnarounds", "true"),
        "cross_nointernal": _netconvert(d / "cross_ni.net.xml", "cross.nod.xml", "cross.edg.xml",
                                        "--no-turnarounds", "true", "--no-internal-links", "true"),
    }
    return out


def _grid(half_x: float, half_y: float, voxel: float = 0.2) -> GridConfig:
    return GridConfig(x_min=-half_x, x_max=half_x, y_min=-half_y, y_max=half_y, voxel=voxel)


# --- vector map -------------------------------------------------------------------------------

def test_boundary_types_follow_lane_change_permissions(nets):
    vm = load_vector_map(nets["twoway"])
    kinds = {}
    for b in range(len(vm.bnd_type)):
        y = float(np.mean(vm.boundary_polyline(b)[:, 1]))
        kinds[round(y, 1)] = int(vm.bnd_type[b])
    # AB drives east on y = -4.8, -1.6; BA west on +4.8, +1.6 (right-hand traffic)
    assert kinds == {-6.4: SOLID, -3.2: DASHED, 0.0: YELLOW, 3.2: SOLID, 6.4: SOLID}


def test_cache_round_trip_is_identical(nets):
    a = load_vector_map(nets["cross"])
    b = load_vector_map(nets["cross"])  # from the npz cache
    c = load_vector_map(nets["cross"], use_cache=False)
    for name in ("lane_ids", "lane_pts", "bnd_type", "junction_pts", "stop_pts", "link_state"):
        assert np.array_equal(getattr(b, name), getattr(c, name))
        assert np.array_equal(getattr(a, name), getattr(c, name))


def test_stop_line_sits_at_the_lane_end(nets):
    vm = load_vector_map(nets["cross"])
    k = list(vm.lane_ids[vm.stop_lane]).index("SC_0")
    end = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1]
    seg = vm.stop_pts[k]
    np.testing.assert_allclose(seg.mean(axis=0), end, atol=1e-6)
    assert np.linalg.norm(seg[0] - seg[1]) == pytest.approx(3.2, abs=1e-6)
    # SC runs north on x = +1.6: the line across it is horizontal
    assert seg[0, 1] == pytest.approx(seg[1, 1], abs=1e-6)
    assert end[0] == pytest.approx(1.6, abs=1e-6)
    # and in the raster: lit at the lane end, dark 3 m before it (ego on the lane, facing north)
    grid = _grid(20.0, 10.0)
    r = MapRasterizer(vm, grid).render((1.6, end[1] - 10.0), np.pi / 2)
    row_end = int((grid.x_max - 10.0) / grid.voxel)  # 10 m ahead of the ego
    col = int((grid.y_max - 0.0) / grid.voxel)  # on the lane's centre line
    assert r[ch.STOP_LINE, row_end - 1:row_end + 1, col].max() == 255
    assert r[ch.STOP_LINE, row_end + 15, col] == 0


def test_yield_lane_is_the_side_road(nets):
    vm = load_vector_map(nets["yield"])
    assert list(vm.lane_ids[vm.lane_yield]) == ["SC_0"]


# --- raster -----------------------------------------------------------------------------------

def test_straight_road_pixel_count(nets):
    vm = load_vector_map(nets["straight"])
    grid = _grid(60.0, 10.0)  # 600 x 100 at 0.2 m: the whole 100 m road in view
    r = MapRasterizer(vm, grid).render((50.0, -3.2), 0.0)
    assert r.shape == (ch.NUM_CHANNELS, 600, 100) and r.dtype == np.uint8
    road = int((r[ch.DRIVABLE] > 0).sum())
    # 100 m x 6.4 m at 0.2 m: 500 rows x 32 columns; +- one pixel row per edge
    assert abs(road - 500 * 32) <= 2 * 32 + 2 * 500
    # the road is centred on the ego (ego on y = -3.2, the road's centre): columns 34..65
    cols = np.nonzero(r[ch.DRIVABLE].any(axis=0))[0]
    assert abs(cols.min() - 34) <= 1 and abs(cols.max() - 65) <= 1
    # speed limit 13.89 m/s normalised by 40 m/s
    assert r[ch.SPEED_LIMIT, 300, 50] == round(255 * 13.89 / 40.0)
    assert set(np.unique(r[:ch.SPEED_LIMIT])) <= {0, 255}


def test_rotated_crop_is_the_rotated_image(nets):
    vm = load_vector_map(nets["twoway"])
    grid = _grid(20.0, 20.0)  # square 200 x 200
    ras = MapRasterizer(vm, grid)
    ego = (92.0, -2.0)  # near the east end, so the picture is not symmetric
    east = ras.render(ego, 0.0)  # facing east: east is up
    north = ras.render(ego, np.pi / 2)  # facing north: east is to the right
    expected = np.rot90(east, k=-1, axes=(1, 2))
    for c in (ch.DRIVABLE, ch.SOLID_YELLOW, ch.DASHED_BOUNDARY, ch.INTERSECTION):
        lit = max(int((expected[c] > 0).sum()), 1)
        diff = int((north[c] != expected[c]).sum())
        assert diff <= 0.02 * lit + 4, (ch.CHANNELS[c].name, diff, lit)
    assert int((east[ch.DRIVABLE] > 0).sum()) > 3000


def test_lazy_tiles_match_the_whole_world_render(nets):
    vm = load_vector_map(nets["cross"])
    grid = _grid(30.0, 20.0)
    whole = MapRasterizer(vm, grid)
    tiled = MapRasterizer(vm, grid, RasterConfig(full_render_px=0, tile_px=64))
    assert whole._whole and not tiled._whole
    sig = _cross_signals(vm, {"SC_0"})
    for pose in [((0.0, 0.0), 0.3), ((40.0, -1.6), 0.0), ((-1.6, 70.0), -np.pi / 2)]:
        a = whole.render(*pose, sig, route_edges=["SC", "CE"])
        b = tiled.render(*pose, sig, route_edges=["SC", "CE"])
        assert np.array_equal(a, b), pose


def _cross_signals(vm, red_lanes: set[str]) -> list[SignalLink]:
    out = []
    for k in np.nonzero(vm.link_tls != "")[0]:
        lane = str(vm.lane_ids[vm.link_from[k]])
        out.append(SignalLink(str(vm.link_tls[k]), int(vm.link_tls_index[k]), lane,
                              str(vm.lane_ids[vm.link_to[k]]), str(vm.lane_ids[vm.link_via[k]]),
                              "r" if lane in red_lanes else "G"))
    return out


def test_red_phase_lights_exactly_the_controlled_lane(nets):
    vm = load_vector_map(nets["cross"])
    grid = _grid(40.0, 40.0)
    ras = MapRasterizer(vm, grid)
    sig = _cross_signals(vm, {"SC_0"})
    r = ras.render((0.0, 0.0), np.pi / 2, sig)
    red = np.argwhere(r[ch.TL_RED] > 0)
    # SC_0 ends at y = end_y on x = +1.6 (ego facing north at the centre: x_ego = y, y_ego = -x)
    end_y = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1, 1]
    rows = (grid.x_max - np.array([end_y, end_y - 6.0])) / grid.voxel  # the last 6 m
    cols = (grid.y_max - np.array([-1.6 + 1.6, -1.6 - 1.6])) / grid.voxel
    assert red[:, 0].min() >= rows[0] - 1 and red[:, 0].max() <= rows[1] + 1
    assert red[:, 1].min() >= cols[0] - 1 and red[:, 1].max() <= cols[1] + 1
    assert abs(len(red) - 30 * 16) <= 2 * 30 + 2 * 16  # 6 m x 3.2 m at 0.2 m
    green = r[ch.TL_GREEN] > 0
    assert not (green & (r[ch.TL_RED] > 0)).any()
    assert abs(int(green.sum()) - 3 * 30 * 16) <= 3 * (2 * 30 + 2 * 16)  # the other three arms
    assert not r[ch.TL_YELLOW].any()


def test_route_channel_follows_the_junction_lane(nets):
    vm = load_vector_map(nets["cross"])
    q = MapQueries(vm)
    lanes = q.route_lanes(["SC", "CE"])  # a right turn at C
    via = [i for i in range(len(vm.link_from)) if vm.lane_ids[vm.link_from[i]] == "SC_0"
           and vm.lane_ids[vm.link_to[i]] == "CE_0"][0]
    via_id = str(vm.lane_ids[vm.link_via[via]])
    assert lanes == ["SC_0", via_id, "CE_0"]
    grid = _grid(30.0, 30.0)
    ras = MapRasterizer(vm, grid)
    r = ras.render((0.0, 0.0), 0.0, route_edges=["SC", "CE"])

    def lit(world_xy) -> int:
        ex, ey = world_xy[0] - 0.0, world_xy[1] - 0.0  # heading 0: ego frame = world frame
        return int(r[ch.ROUTE, int((grid.x_max - ex) / grid.voxel), int((grid.y_max - ey) / grid.voxel)])
    pts = vm.lane_polyline(vm.lane_lookup[via_id])
    assert lit(pts[len(pts) // 2]) == 255  # on the turning path inside the junction
    assert lit((10.0, -1.6)) == 255  # on CE
    assert lit((-10.0, 1.6)) == 0  # CW (not taken)
    assert lit((-1.6, 10.0)) == 0  # CN's opposite, NC (not taken)
    # regression (parity holes): two junction lanes that overlap at their start, drawn together,
    # stay lit where they overlap (one fillPoly call for both left a hole there)
    straight = [i for i in range(len(vm.link_from)) if vm.lane_ids[vm.link_from[i]] == "SC_0"
                and vm.lane_ids[vm.link_to[i]] == "CN_0"][0]
    s_id = str(vm.lane_ids[vm.link_via[straight]])
    r3 = ras.render((0.0, 0.0), 0.0, route_lanes=[via_id, s_id])
    p0 = vm.lane_polyline(vm.lane_lookup[s_id])[0] + np.array([0.0, 0.6])
    assert int(r3[ch.ROUTE, int((grid.x_max - p0[0]) / grid.voxel), int((grid.y_max - p0[1]) / grid.voxel)]) == 255
    # route_lanes given directly draws the same lanes
    r2 = ras.render((0.0, 0.0), 0.0, route_lanes=lanes)
    assert np.array_equal(r[ch.ROUTE], r2[ch.ROUTE])


def test_route_leaves_out_the_turn_bay_that_leaves_it():
    """On the arterial, each junction's approach ends in a three-lane bay whose left lane only
    turns left: a route straight on is its two other lanes, a route turning left that lane alone."""
    vm = load_vector_map(ROOT / "sumo_nets" / "arterial" / "arterial.net.xml")
    q = MapQueries(vm)
    straight = q.route_lanes(["EJ5", "EJ5.bay", "J5J4"])
    assert {"EJ5_0", "EJ5_1", "EJ5.bay_0", "EJ5.bay_1", "J5J4_0", "J5J4_1"} <= set(straight)
    assert "EJ5.bay_2" not in straight
    # nor the junction lane into that bay (EJ5_1 forks into bay_1 and bay_2): only into bay_1
    fork = [c for c in range(len(vm.link_from)) if vm.lane_ids[vm.link_from[c]] == "EJ5_1"]
    into = {str(vm.lane_ids[vm.link_to[c]]): str(vm.lane_ids[vm.link_via[c]]) for c in fork}
    assert into["EJ5.bay_1"] in straight and into["EJ5.bay_2"] not in straight
    left = q.route_lanes(["EJ5.bay", "J5S5"])
    assert [k for k in left if k.startswith("EJ5.bay_")] == ["EJ5.bay_2"]
    # the last edge keeps every lane; a route that does not connect keeps every lane too
    assert {"J5J4_0", "J5J4_1"} <= set(q.route_lanes(["EJ5.bay", "J5J4"]))
    assert {"EJ5.bay_0", "EJ5.bay_1", "EJ5.bay_2"} <= set(q.route_lanes(["EJ5.bay", "J4J3"]))
    # the raster: the bay's middle is lit on the straight route, dark on the left one
    grid = _grid(30.0, 30.0)
    ras = MapRasterizer(vm, grid)
    mid = vm.lane_polyline(vm.lane_lookup["EJ5.bay_2"])
    p = mid[len(mid) // 2]

    def lit(route) -> int:
        r = ras.render(p, 0.0, route_edges=route)
        return int(r[ch.ROUTE, int(grid.x_max / grid.voxel), int(grid.y_max / grid.voxel)])
    assert lit(["EJ5", "EJ5.bay", "J5J4"]) == 0
    assert lit(["EJ5", "EJ5.bay", "J5S5"]) == 255


def test_viz_colours(nets):
    vm = load_vector_map(nets["twoway"])
    r = MapRasterizer(vm, _grid(20.0, 10.0)).render((50.0, 0.0), 0.0)
    img = map_to_bgr(r)
    assert img.shape == (200, 100, 3) and img.dtype == np.uint8
    yy, xx = np.argwhere(r[ch.SOLID_YELLOW] > 0)[0]
    assert tuple(img[yy, xx]) == (0, 215, 255)  # yellow in BGR
    assert tuple(img[0, 0]) == (24, 24, 24)  # off-road background


# --- queries ----------------------------------------------------------------------------------

def _boxes(path_xy: np.ndarray, length: float = 4.5, width: float = 1.8) -> np.ndarray:
    d = np.gradient(path_xy, axis=-2)
    h = np.arctan2(d[..., 1], d[..., 0])
    n = path_xy.shape[:-1]
    return np.concatenate([path_xy, np.full(n + (1,), length), np.full(n + (1,), width), h[..., None]],
                          axis=-1)


def test_solid_yellow_crossing_vs_same_direction_lane_change(nets):
    q = MapQueries(load_vector_map(nets["twoway"]))
    x = np.linspace(30.0, 60.0, 7)
    into_oncoming = np.stack([x, np.linspace(-1.6, 1.6, 7)], axis=1)  # lane 1 -> BA's lane
    lane_change = np.stack([x, np.linspace(-4.8, -1.6, 7)], axis=1)  # lane 0 -> lane 1, same way
    both = _boxes(np.stack([into_oncoming, lane_change]))  # (2, 7, 5)
    hit = q.touches_solid_yellow(both)
    assert hit.shape == (2, 7)
    assert hit[0].any() and not hit[0, 0]
    assert not hit[1].any()


def test_on_drivable_and_lanes_overlapping(nets):
    q = MapQueries(load_vector_map(nets["twoway"]))
    boxes = np.array([[50.0, -1.6, 4.5, 1.8, 0.0],  # in AB_1
                      [50.0, 5.0, 4.5, 1.8, 0.0],  # in BA_0, inside the road edge at 6.4
                      [50.0, 6.2, 4.5, 1.8, 0.0],  # half over the road edge
                      [50.0, 20.0, 4.5, 1.8, 0.0]])  # in the field
    assert q.on_drivable(boxes).tolist() == [True, True, False, False]
    assert q.lanes_overlapping(boxes[0]) == ["AB_1"]
    assert q.lanes_overlapping(np.array([50.0, -3.2, 4.5, 1.8, 0.0])) == ["AB_0", "AB_1"]
    assert q.lanes_overlapping(boxes[3]) == []


def test_crosses_red_stop_line(nets):
    vm = load_vector_map(nets["cross"])
    q = MapQueries(vm)
    end_y = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1, 1]
    through = np.stack([np.full(7, 1.6), np.linspace(end_y - 11, end_y + 13, 7)], axis=1)
    stops = np.stack([np.full(7, 1.6), np.linspace(end_y - 12, end_y - 1, 7)], axis=1)
    red = _cross_signals(vm, {"SC_0"})
    out = q.crosses_red_stop_line(np.stack([through, stops]), red)
    assert out.shape == (2, 7)
    assert out[0].tolist() == [False, False, False, True, False, False, False]  # -3 m -> +1 m
    assert not out[1].any()
    assert not q.crosses_red_stop_line(through, _cross_signals(vm, set())).any()
    # driving the wrong way over it does not count as running the light
    assert not q.crosses_red_stop_line(through[::-1], red).any()


def test_the_planner_guard_counts_front_bumper_crossings_of_a_red_line(nets):
    from nmp_sumo.planning.guard import red_line_crossings

    vm = load_vector_map(nets["cross"])
    q = MapQueries(vm)
    end_y = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1, 1]
    pose = (1.6, end_y - 11.0, np.pi / 2)  # on SC_0, 11 m before its stop line, heading north
    x = np.linspace(0.0, 1.0, 7)
    # ego-frame candidates: through the line; centre stopping 1.5 m short (the front bumper,
    # 2.25 m ahead of it, is over); stopping 3 m short (the bumper 0.75 m before it)
    cands = np.stack([np.stack([24.0 * x, 0 * x], 1), np.stack([9.5 * x, 0 * x], 1),
                      np.stack([8.0 * x, 0 * x], 1)])
    h = np.zeros(cands.shape[:2])
    red = _cross_signals(vm, {"SC_0"})
    assert red_line_crossings(cands, h, 4.5, pose, q, red).tolist() == [1, 1, 0]
    assert red_line_crossings(cands, h, 4.5, pose, q, _cross_signals(vm, set())).tolist() == [0, 0, 0]
    assert red_line_crossings(cands, h, 4.5, pose, q, ()).tolist() == [0, 0, 0]
    # the same candidates 200 m back cannot reach the line
    far = (pose[0], pose[1] - 200.0, pose[2])
    assert red_line_crossings(cands, h, 4.5, far, q, red).tolist() == [0, 0, 0]



def test_the_guard_charges_a_candidate_that_would_stop_past_a_yield_line():
    """priority_junction's side road SC_0 must yield: a candidate that carries the front bumper
    over its stop line and stands there is charged; one that goes through, or stops short, is not;
    nor is the same stop past the main road's line (EC_0), which has priority."""
    from nmp_sumo.planning.guard import yield_line_stops

    vm = load_vector_map(ROOT / "sumo_nets" / "priority_junction" / "priority_junction.net.xml")
    q = MapQueries(vm)
    yield_lanes = {str(vm.lane_ids[vm.stop_lane[k]]) for k in q.yield_stop_lines()}
    assert yield_lanes == {"SC_0", "NC_0"}
    end = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1]
    pose = (end[0], end[1] - 11.0, np.pi / 2)  # on SC_0, 11 m before its stop line, heading north
    s = np.array([0.0, 0.35, 0.6, 0.8, 0.93, 0.99, 1.0])  # braking to a stand at t = 3 s
    x = np.linspace(0.0, 1.0, 7)
    cands = np.stack([np.stack([24.0 * x, 0 * x], 1),  # through at 8 m/s
                      np.stack([9.5 * s, 0 * s], 1),  # stands with the bumper 0.75 m over
                      np.stack([8.0 * s, 0 * s], 1),  # stands with the bumper 0.75 m short
                      np.stack([4.0 + 8.0 * x, 0 * x], 1)])  # over it at 2.7 m/s, still going
    h = np.zeros(cands.shape[:2])
    assert yield_line_stops(cands, h, 4.5, pose, q, 1.0, 0.5).tolist() == [0, 1, 0, 0]
    assert yield_line_stops(cands, h, 4.5, pose, q, 0.0, 0.5).tolist() == [0, 0, 0, 0]  # off
    from nmp_sumo.planning.guard import yield_line_crossings

    crossings = yield_line_crossings(cands, h, 4.5, pose, q)  # all four cross; only one stands
    assert (crossings > 0).tolist() == [True, True, False, True]
    assert yield_line_stops(cands, h, 4.5, pose, q, 1.0, 0.5, crossings).tolist() == [0, 1, 0, 0]
    ec = vm.lane_polyline(vm.lane_lookup["EC_0"])
    d = ec[-1] - ec[-2]
    heading = float(np.arctan2(d[1], d[0]))
    back = ec[-1] - 11.0 * np.array([np.cos(heading), np.sin(heading)])
    assert yield_line_stops(cands, h, 4.5, (back[0], back[1], heading), q, 1.0, 0.5).tolist() == [0, 0, 0, 0]
    # the guard's penalty takes it: one hit's cost for the stop over the line, and off at 0
    from types import SimpleNamespace

    from nmp_sumo.config import get_preset
    from nmp_sumo.planning.guard import CollisionGuard, GuardConfig, GuardStep

    inp = SimpleNamespace(ego=SimpleNamespace(length=4.5, width=1.8), world=None)
    class _Cands(SimpleNamespace):
        def __len__(self):
            return len(self.xy)

    c = _Cands(xy=cands, heading=h)
    for cfg, want in ((GuardConfig(), [0, 1, 0, 0]), (GuardConfig(yield_exit_speed=0.0), None)):
        g = CollisionGuard(cfg, get_preset("cpu"), 1.0, q)
        pen = GuardStep(g, inp, pose, np.zeros((0, 7, 5)), None).penalty(c)
        assert (pen is None) if want is None else (pen / g.hit_cost).tolist() == want


def test_the_yield_gap_charges_an_entry_in_front_of_a_crossing_car_by_its_pet_and_drac():
    """priority_junction's side road SC_0 must yield.  A candidate through its stop line meets
    the path of a car crossing 14 m ahead; that car's post-encroachment time after the ego (PET)
    and its stopping deceleration at the ego's entry (DRAC) decide, as in the closed-loop yield
    rule.  Hand numbers: at a crossing at angle a the conflict area reaches (w_ego + w_car) / 2 /
    sin(a) either side of it on each path; the ego's front enters it when its centre is that plus
    half its length short of the crossing, its rear leaves as far past it, each along the path's
    own clock."""
    from nmp_sumo.planning.guard import GuardConfig, yield_gap_entries

    vm = load_vector_map(ROOT / "sumo_nets" / "priority_junction" / "priority_junction.net.xml")
    q = MapQueries(vm)
    end = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1]
    pose = (end[0], end[1] - 11.0, np.pi / 2)  # on SC_0, 11 m before its stop line, heading north
    t = np.arange(7) * 0.5
    x = np.linspace(0.0, 1.0, 7)
    s = np.array([0.0, 0.35, 0.6, 0.8, 0.93, 0.99, 1.0])
    line = lambda px: np.stack([np.asarray(px, float), np.zeros(7)], 1)
    through = line(24.0 * x)  # 8 m/s: at the crossing x = 14 at 1.75 s
    short = line(8.0 * s)  # stands with the bumper short of the line
    into = line([0, 4, 8, 12, 14.5, 15.5, 15.5])  # enters, stands with its rear in the area
    slow = line(12.0 * x)  # 4 m/s: over the line at 2.2 s, at the crossing at 3.5 s (extension)
    cands = np.stack([through, short, into, slow])
    h = np.zeros(cands.shape[:2])
    e_in, e_out = 1.75 - 4.05 / 8.0, 1.75 + 4.05 / 8.0  # through, a car 1.8 m wide at 90 deg
    on = GuardConfig()  # on by default (yield_pet 1.5)
    assert on.yield_pet == 1.5

    def car(o_in: float, v: float = 13.9, angle: float = 90.0, length: float = 4.5, width: float = 1.8):
        """A car crossing x = 14 at ``angle`` [deg] to the ego's heading, from the ego's right,
        whose front reaches the conflict area (with a 1.8 m wide ego) at ``o_in``."""
        a = np.radians(angle)
        half = 0.5 * (1.8 + width) / np.sin(a)
        cross = o_in + (half + 0.5 * length) / v  # when its centre is at the crossing
        xy = np.array([14.0, 0.0]) + np.outer(t - cross, v * np.array([np.cos(a), np.sin(a)]))
        return np.column_stack([xy, np.full(7, length), np.full(7, width), np.full(7, a)])[None]

    def charged(boxes, cfg=on, at=pose, c=cands):
        return yield_gap_entries(c, np.zeros(c.shape[:2]), (4.5, 1.8), at, q, boxes, 0.5, cfg).tolist()

    # PET 1.4 s (DRAC 13.9 / (2 * 2.41) = 2.9): the through candidate is charged; PET 1.6 s
    # (DRAC 2.7): not.  The one that stands in the area never leaves it, and the slow one is
    # still in it when the car comes: PET 0 against both
    assert charged(car(e_out + 1.4)) == [1, 0, 1, 1]
    assert charged(car(e_out + 1.6)) == [0, 0, 1, 1]
    from nmp_sumo.planning.guard import yield_line_crossings

    crossings = yield_line_crossings(cands, h, 4.5, pose, q)  # the penalty counts them once
    assert yield_gap_entries(cands, h, (4.5, 1.8), pose, q, car(e_out + 1.4), 0.5, on,
                             crossings).tolist() == [1, 0, 1, 1]
    # PET 1.6 s at 20 m/s: DRAC 20 / (2 * 2.61) = 3.8 > 3.35, charged by the deceleration alone
    assert charged(car(e_out + 1.6, v=20.0))[0] == 1
    # a 10 x 2.5 m truck at 10 m/s, 45 deg: the area reaches 2.15 / sin(45) = 3.04 m either side,
    # so the ego's front enters at 1.75 - 5.29 / 8 s and its rear leaves at 1.75 + 5.29 / 8 s
    out45 = 1.75 + (2.15 / np.sin(np.radians(45)) + 2.25) / 8.0
    assert charged(car(out45 + 1.45, 10.0, 45.0, 10.0, 2.5))[0] == 1
    assert charged(car(out45 + 1.55, 10.0, 45.0, 10.0, 2.5))[0] == 0
    # the same truck at 20 m/s 2.9 s after the ego's front is in (PET 1.58 s): DRAC 20 / 5.8 =
    # 3.45, charged; 3.1 s after (DRAC 3.23, PET 1.78 s): not
    in45 = 1.75 - (2.15 / np.sin(np.radians(45)) + 2.25) / 8.0
    assert charged(car(in45 + 2.9, 20.0, 45.0, 10.0, 2.5))[0] == 1
    assert charged(car(in45 + 3.1, 20.0, 45.0, 10.0, 2.5))[0] == 0
    # paths 10 deg apart (a merge, under yield_min_angle) are not a crossing for this rule
    out10 = 1.75 + (1.8 / np.sin(np.radians(10)) + 2.25) / 8.0
    assert charged(car(out10 + 0.5, angle=10.0))[0] == 0
    # the slow candidate reaches the crossing only on its extension: front in at 2.49 s, rear out
    # at 4.51 s; a car 1.0 s after that is charged, one 2.0 s after (DRAC 13.9 / 8.05) is not
    assert charged(car(4.5125 + 1.0))[3] == 1
    assert charged(car(4.5125 + 2.0))[3] == 0
    # the car enters the area before the ego does: the ego comes second, not charged here
    assert charged(car(e_in - 0.2))[0] == 0
    # a car that drives away from the ego's path, and one beyond the horizon plus extension
    away = car(e_out + 0.5)
    away[..., 1] += 60.0  # the same car 60 m on: past the ego's path, driving on away from it
    assert charged(away) == [0, 0, 0, 0]
    assert charged(car(6.5)) == [0, 0, 0, 0]
    # a standing car on the path is the hit count's, not this rule's
    assert charged(np.tile(np.array([14.0, -3.0, 4.5, 1.8, np.pi / 2]), (7, 1))[None]) == [0, 0, 0, 0]
    # off at yield_pet 0; and the same candidates on the main road (EC_0, priority) are not entries
    assert charged(car(e_out + 0.5), GuardConfig(yield_pet=0.0)) == [0, 0, 0, 0]
    ec = vm.lane_polyline(vm.lane_lookup["EC_0"])
    d = ec[-1] - ec[-2]
    heading = float(np.arctan2(d[1], d[0]))
    back = ec[-1] - 11.0 * np.array([np.cos(heading), np.sin(heading)])
    assert charged(car(e_out + 0.5), on, (back[0], back[1], heading)) == [0, 0, 0, 0]
    with pytest.raises(ValueError, match="boxes"):
        charged(car(e_out + 0.5)[:, :6])
    with pytest.raises(ValueError, match="yield_drac"):
        GuardConfig(yield_drac=0.0)
    with pytest.raises(ValueError, match="yield_min_angle"):
        GuardConfig(yield_min_angle=0.0)


def test_red_line_crossings_equal_the_map_query_on_the_world_frame_front_bumper_path(nets):
    """The guard's compiled count is MapQueries.crosses_red_stop_line of the front-bumper steps."""
    from nmp_sumo.geometry import ego_to_world
    from nmp_sumo.planning.guard import red_line_crossings

    vm = load_vector_map(nets["cross"])
    q = MapQueries(vm)
    end_y = vm.lane_polyline(vm.lane_lookup["SC_0"])[-1, 1]
    pose = (1.6, end_y - 11.0, np.pi / 2)
    rng = np.random.default_rng(5)
    n, t = 400, 7
    for vmax, red_lanes in ((12, {"SC_0"}), (12, {"SC_0", "WC_0", "EC_0", "NC_0"}),
                            (5, {"SC_0", "WC_0", "EC_0", "NC_0"})):  # slow: the far lines out of reach
        v, curv = rng.uniform(0, vmax, n), rng.uniform(-0.15, 0.15, n)
        h = curv[:, None] * v[:, None] * np.arange(t)[None] * 0.5
        xy = np.concatenate([np.zeros((n, 1, 2)), np.cumsum(np.stack([np.cos(h), np.sin(h)], -1)
                                                            * 0.5 * v[:, None, None], 1)[:, :-1]], 1)
        signals = _cross_signals(vm, red_lanes)
        front = xy + 2.25 * np.stack([np.cos(h), np.sin(h)], -1)
        world = ego_to_world(front.reshape(-1, 2), np.array(pose[:2]), pose[2]).reshape(n, t, 2)
        want = q.crosses_red_stop_line(world, signals).sum(1)
        got = red_line_crossings(xy, h, 4.5, pose, q, signals)
        np.testing.assert_array_equal(got, want)
        assert 0 < (got > 0).sum() < n


# --- bad input --------------------------------------------------------------------------------

def test_corrupt_and_non_sumo_xml_raise_user_error(tmp_path):
    bad = tmp_path / "broken.net.xml"
    bad.write_text('<net version="1.20"><edge id="a"')
    with pytest.raises(UserError, match="broken.net.xml"):
        load_vector_map(bad)
    routes = tmp_path / "routes.xml"
    routes.write_text("<routes><vehicle id='v' depart='0'/></routes>")
    with pytest.raises(UserError, match="routes.xml.*not a SUMO network"):
        load_vector_map(routes)
    with pytest.raises(UserError, match="missing.net.xml"):
        load_vector_map(tmp_path / "missing.net.xml")


def test_bad_elements_warn_and_still_rasterize(nets, tmp_path):
    text = nets["cross"].read_text()
    text = re.sub(r'(<junction id="C"[^>]*?) shape="[^"]*"', r"\1", text, count=1)
    text = re.sub(r'(<lane id="NC_0"[^>]*?)shape="[^"]*"', r'\1shape="0.00,50.00"', text, count=1)
    text = re.sub(r'(<lane id="EC_0"[^>]*?)length="[^"]*"', r'\1length="0.00"', text, count=1)
    text = text.replace("</net>", '    <tlLogic id="ghost" type="static" programID="0" offset="0">\n'
                        '        <phase duration="30" state="G"/>\n    </tlLogic>\n</net>')
    bad = tmp_path / "bad.net.xml"
    bad.write_text(text)
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        vm = load_vector_map(bad, use_cache=False)
    msgs = " | ".join(str(x.message) for x in w)
    assert "fewer than 2 shape points" in msgs and "NC_0" in msgs
    assert "zero-length" in msgs and "EC_0" in msgs
    assert "without a shape" in msgs and "C" in msgs
    assert "controlling no lane" in msgs and "ghost" in msgs
    assert "C" in set(vm.junction_ids.tolist())  # a hull stands in for the missing shape
    r = MapRasterizer(vm, _grid(30.0, 30.0)).render((0.0, 0.0), 0.0, _cross_signals(vm, {"SC_0"}),
                                                     route_edges=["SC", "CE"])
    assert r[ch.INTERSECTION].any() and r[ch.TL_RED].any() and r[ch.ROUTE].any()

    with pytest.warns(UserWarning, match="no internal"):
        vm2 = load_vector_map(nets["cross_nointernal"], use_cache=False)
    assert MapQueries(vm2).route_lanes(["SC", "CE"]) == ["SC_0", "CE_0"]
    grid = _grid(30.0, 30.0)
    r = MapRasterizer(vm2, grid).render((0.0, 0.0), 0.0, route_edges=["SC", "CE"])
    assert r[ch.DRIVABLE].any()
    # a straight connector bridges SC_0's end and CE_0's start: lit at the junction's centre-ish
    a = vm2.lane_polyline(vm2.lane_lookup["SC_0"])[-1]
    b = vm2.lane_polyline(vm2.lane_lookup["CE_0"])[0]
    m = 0.5 * (a + b)
    assert r[ch.ROUTE, int((grid.x_max - m[0]) / grid.voxel), int((grid.y_max - m[1]) / grid.voxel)] == 255



def test_a_defect_warning_points_at_the_caller_of_load_vector_map(nets):
    """Guards the warnings' stacklevel: the reader's steps collect defects, load_vector_map warns."""
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        load_vector_map(nets["cross_nointernal"], use_cache=False)
    assert [Path(x.filename).name for x in w] == [Path(__file__).name]
    assert "no internal" in str(w[0].message)

# --- shipped and real nets --------------------------------------------------------------------

def _shipped_nets() -> list[Path]:
    found = set(ROOT.glob("sumo_nets/*/*.net.xml"))
    cat = ROOT / "sumo_nets" / "catalog.json"
    if cat.is_file():
        def walk(o):
            if isinstance(o, dict):
                for v in o.values():
                    yield from walk(v)
            elif isinstance(o, list):
                for v in o:
                    yield from walk(v)
            elif isinstance(o, str) and (o.endswith(".net.xml") or o.endswith(".net.xml.gz")):
                yield o
        for s in walk(json.loads(cat.read_text())):
            p = Path(s) if Path(s).is_absolute() else ROOT / "sumo_nets" / s
            found.add(p if p.is_file() else ROOT / s)
    return sorted(found)


def _render_everywhere(net: Path, preset: str = "cpu") -> MapRasterizer:
    vm = load_vector_map(net)
    ras = MapRasterizer(vm, get_preset(preset).grid)
    drv = np.nonzero(vm.lane_drivable & (vm.lane_kind == 0))[0]
    for i in drv[:: max(1, len(drv) // 5)][:5]:  # five lanes spread over the net
        pts = vm.lane_polyline(i)
        d = pts[-1] - pts[0]
        r = ras.render(pts[len(pts) // 2], float(np.arctan2(d[1], d[0])), route_lanes=[vm.lane_ids[i]])
        assert r[ch.DRIVABLE].any() and r[ch.ROUTE].any(), (net, vm.lane_ids[i])
    return ras


def test_all_shipped_nets_rasterize():
    nets = _shipped_nets()
    assert nets, "the catalog names no nets"
    for net in nets:
        assert net.is_file(), net
        _render_everywhere(net)


def test_real_lefthand_net_rasterizes_with_divider_on_the_right():
    net = REAL / "bangalore_krcircle" / "bangalore_krcircle.net.xml.gz"
    ras = _render_everywhere(net)
    vm = ras.vm
    assert vm.lefthand and (vm.bnd_type == YELLOW).sum() > 10
    # in left-hand traffic the opposite-direction divider is on each lane's right
    for b in np.nonzero(vm.bnd_type == YELLOW)[0][:20]:
        lane = vm.lane_polyline(vm.bnd_lane[b])
        d = lane[1] - lane[0]
        off = vm.boundary_polyline(b)[0] - lane[0]
        assert d[0] * off[1] - d[1] * off[0] < 0


def test_lane_directions_near_lists_the_centre_line_segments_within_reach(nets):
    q = MapQueries(load_vector_map(nets["twoway"]))
    qi, direction, dist = q.lane_directions_near(np.array([[50.0, -1.0], [50.0, 0.0], [50.0, 20.0]]), 1.0)
    # the first point is 0.6 m from AB_1's centre line (y = -1.6, heading +x); the second is 1.6 m
    # from AB_1 and from BA_0 (y = +1.6), the third in the field: neither within 1 m
    assert set(qi.tolist()) == {0}
    np.testing.assert_allclose(dist, 0.6, atol=1e-6)
    np.testing.assert_allclose(direction, 0.0, atol=1e-6)
    qi, direction, _ = q.lane_directions_near(np.array([[50.0, 0.0]]), 1.7)
    assert sorted(np.round(np.abs(direction), 6).tolist()) == [0.0, round(np.pi, 6)]  # both ways


def test_the_guard_turns_detections_onto_the_lane_under_them(nets):
    from nmp_sumo.planning.guard import GuardConfig, align_to_lanes

    q = MapQueries(load_vector_map(nets["twoway"]))
    pose = (40.0, -1.6, 0.3)  # the ego on AB_1, turned 0.3 rad to its left
    t = np.arange(7) * 0.5

    def det(x, y, heading, speed=5.0):
        """A box on the world point (x, y), heading ``heading`` [world rad], forecast to drive
        straight on along it: (T, 5) in the ego frame."""
        c, s = np.cos(pose[2]), np.sin(pose[2])
        px, py = x + speed * t * np.cos(heading), y + speed * t * np.sin(heading)
        ex, ey = c * (px - pose[0]) + s * (py - pose[1]), -s * (px - pose[0]) + c * (py - pose[1])
        return np.column_stack([ex, ey, np.full_like(t, 4.5), np.full_like(t, 1.8), np.full_like(t, heading - pose[2])])

    d20 = np.radians(20.0)
    boxes = np.stack([det(50.0, -1.6, d20),  # on AB_1, 20 deg off it: turned onto +x
                      det(50.0, -1.4, np.pi + np.radians(15.0)),  # reversed sense, 15 deg off: turned to pi
                      det(50.0, -1.6, np.radians(2.0)),  # 2 deg off: the detector is right
                      det(50.0, -1.6, np.radians(60.0)),  # 60 deg off: not driving along it
                      det(50.0, 0.0, d20)])  # on the centre line: 1.6 m from either lane's
    out = align_to_lanes(boxes, pose, q)
    world_heading = out[:, :, 4] + pose[2]
    np.testing.assert_allclose(world_heading[0], 0.0, atol=1e-9)
    np.testing.assert_allclose(world_heading[1], np.pi, atol=1e-9)
    np.testing.assert_allclose(world_heading[2:], (boxes[2:, :, 4] + pose[2]), atol=1e-12)
    np.testing.assert_array_equal(out[2:], boxes[2:])
    # the forecast path turns with the box, about its present centre: still 5 m/s, now along +x
    step = np.diff(out[0, :, :2], axis=0)
    np.testing.assert_allclose(np.hypot(step[:, 0], step[:, 1]), 2.5, atol=1e-9)
    np.testing.assert_allclose(np.arctan2(step[:, 1], step[:, 0]) + pose[2], 0.0, atol=1e-9)
    np.testing.assert_array_equal(out[:, 0, :2], boxes[:, 0, :2])
    assert not np.shares_memory(out, boxes)
    # switched off, and wider angle limits
    np.testing.assert_array_equal(align_to_lanes(boxes, pose, q, GuardConfig(lane_offset=0.0)), boxes)
    wide = align_to_lanes(boxes, pose, q, GuardConfig(lane_max_angle=70.0))
    np.testing.assert_allclose(wide[3, :, 4] + pose[2], 0.0, atol=1e-9)
    with pytest.raises(ValueError, match="lane_min_angle"):
        GuardConfig(lane_min_angle=50.0)
