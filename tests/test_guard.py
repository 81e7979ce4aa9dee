"""Collision guard: hit counts of candidates against forecast boxes, and the argmin it changes."""

import numpy as np
import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.geometry import boxes_overlap, sat_boxes
from nmp_sumo.planning.guard import GuardConfig, hit_counts
from nmp_sumo.model.sampler import SamplerConfig, plan, score

T = np.arange(7) * 0.5  # the presets' plan times [s]
EGO = (4.5, 1.8)
NO_MARGIN = GuardConfig(margin_lon=0.0, margin_lat=0.0)


def _straight(v: float, y: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    return np.stack([v * T, np.full_like(T, y)], -1), np.zeros_like(T)


def _parked(x: float, y: float, heading: float = 0.0) -> np.ndarray:
    """A standing 4.5 x 1.8 box at (x, y), the same at every t: (1, T, 5)."""
    return np.tile(np.array([x, y, 4.5, 1.8, heading]), (len(T), 1))[None]


def test_scalar_sat_agrees_with_the_vectorised_rule():
    rng = np.random.default_rng(3)
    a = np.column_stack([rng.uniform(-4, 4, (400, 2)), rng.uniform(1, 5, (400, 2)), rng.uniform(-3, 3, 400)])
    b = np.column_stack([rng.uniform(-4, 4, (400, 2)), rng.uniform(1, 5, (400, 2)), rng.uniform(-3, 3, 400)])
    want = boxes_overlap(a, b)
    got = np.array([sat_boxes(*a[i], *b[i], 0.0) for i in range(len(a))])
    np.testing.assert_array_equal(got, want)
    assert 0 < want.sum() < len(want)  # both outcomes are exercised


def test_hit_counts_count_the_waypoints_after_now_that_overlap():
    # 10 m/s straight ahead; a car standing with its centre 22 m ahead: the ego's box reaches it
    # (centres < 4.5 m apart) at t = 2.0 and 2.5; at 1.5 and 3.0 the centres are 7 and 8 m apart
    xy, h = _straight(10.0)
    n = hit_counts(xy[None], h[None], EGO, _parked(22.0, 0.0), NO_MARGIN)
    # centres at 15, 20, 25 m are within 4.5 m of 22 at t = 2.0 and 2.5 only
    assert n.tolist() == [2]
    # one lane over (3.2 m) it never overlaps; 1.5 m over (boxes 1.8 wide) it still does
    xy3, _ = _straight(10.0, 3.2)
    xy15, _ = _straight(10.0, 1.5)
    assert hit_counts(np.stack([xy3, xy15]), np.zeros((2, len(T))), EGO, _parked(22.0, 0.0), NO_MARGIN).tolist() == [0, 2]
    # the margins widen the ego box: 2.0 m over is clear without them and a hit with 0.3 m a side
    xy2, _ = _straight(10.0, 2.0)
    assert hit_counts(xy2[None], h[None], EGO, _parked(22.0, 0.0), NO_MARGIN).tolist() == [0]
    assert hit_counts(xy2[None], h[None], EGO, _parked(22.0, 0.0), GuardConfig(margin_lat=0.3)).tolist() == [2]
    # t = 0 is now and takes no part: an overlap there alone counts nothing
    far = _parked(0.0, 0.0)
    far[0, 1:, 0] = 80.0  # overlapping at t = 0, far ahead after
    assert hit_counts(xy[None], h[None], EGO, far, NO_MARGIN).tolist() == [0]
    assert hit_counts(xy[None], h[None], EGO, np.zeros((0, len(T), 5)), NO_MARGIN).tolist() == [0]


def test_a_standing_ego_and_a_follower_straight_behind_are_not_charged():
    stand, h = _straight(0.0)
    # a car forecast to drive into the standing ego from behind, and one standing on it: the ego
    # has not moved, so neither is its collision (nuPlan: a stopped ego is never at fault)
    closing = np.stack([np.column_stack([-20.0 + 10.0 * T, np.zeros_like(T), np.full((len(T), 2), [4.5, 1.8]),
                                         np.zeros_like(T)])])
    assert hit_counts(stand[None], h[None], EGO, np.concatenate([closing, _parked(3.0, 0.0)]), NO_MARGIN).tolist() == [0]
    # creeping forward at 1 m/s into the standing one is charged at every waypoint it overlaps
    creep, _ = _straight(1.0)
    assert hit_counts(creep[None], h[None], EGO, _parked(4.75, 0.0), NO_MARGIN).tolist() == [6]
    # driving at 5 m/s with a faster follower closing in straight behind: its contact is not
    # counted; the same car overtaking 2 m to the side, into which the ego drifts, is
    slow, _ = _straight(5.0)
    follower = np.stack([np.column_stack([-6.0 + 8.0 * T, np.zeros_like(T), np.full((len(T), 2), [4.5, 1.8]),
                                          np.zeros_like(T)])])
    beside = follower.copy()
    beside[..., 1] = 2.0  # clear of the ego now (widths 1.8)
    drift = slow.copy()
    drift[:, 1] = 0.3 * T  # 0.3 m/s sideways: within 1.8 m of it after 0.67 s
    dh = np.full_like(T, np.arctan2(0.3, 5.0))
    assert hit_counts(slow[None], h[None], EGO, follower, NO_MARGIN).tolist() == [0]
    assert hit_counts(slow[None], h[None], EGO, beside, NO_MARGIN).tolist() == [0]
    assert hit_counts(drift[None], dh[None], EGO, beside, NO_MARGIN).tolist()[0] >= 4
    with pytest.raises(ValueError, match="boxes"):
        hit_counts(slow[None], h[None], EGO, np.zeros((3, 5)))


def test_a_follower_is_one_on_the_path_the_ego_came_along():
    from nmp_sumo.planning.guard import EgoTrail, followers, path_distance

    rng = np.random.default_rng(5)
    boxes = np.zeros((300, len(T), 5))
    boxes[:, :, :2] = rng.uniform([-25.0, -6.0], [5.0, 6.0], (300, 2))[:, None]
    boxes[:, :, 2:4] = [4.5, 1.8]
    axis = followers(boxes, 1.8)
    assert 20 < axis.sum() < 280  # both outcomes
    # along a straight path behind (any spacing) the test is the axis rule's
    straight = np.column_stack([np.linspace(-30.0, 0.0, 13), np.zeros(13)])
    np.testing.assert_array_equal(followers(boxes, 1.8, straight), axis)
    np.testing.assert_array_equal(followers(boxes, 1.8, straight[-2:]), axis)
    np.testing.assert_array_equal(followers(boxes, 1.8, straight[-1:]), axis)  # one point: the axis
    # the distance to a polyline and its straight extension back from the oldest point
    np.testing.assert_allclose(path_distance(np.array([[-40.0, 3.0], [-15.0, -2.0], [1.0, 0.0]]), straight),
                               [3.0, 2.0, 1.0])
    # the ego has just turned left onto its lane (a 25 m radius, heading +x now): in its frame the
    # path it came along lies behind and to the left (y = x^2 / 50). A car 4 m behind and 1.79 m to
    # the right, in the lane it turned into, overlaps its axis sideways but not that path; a car
    # that followed it round the turn, 10 m back on the arc (2.0 m to the left), is the other way round
    phi = np.linspace(-0.8, 0.0, 17)
    arc = np.column_stack([25.0 * np.sin(phi), 25.0 * (1.0 - np.cos(phi))])
    two = np.zeros((2, len(T), 5))
    two[:, :, 2:4] = [4.5, 1.8]
    two[0, :, :2] = [-4.0, -1.79]
    a = -10.0 / 25.0
    two[1, :, :2] = [25.0 * np.sin(a), 25.0 * (1.0 - np.cos(a))]
    assert followers(two, 1.8).tolist() == [True, False]
    assert followers(two, 1.8, arc).tolist() == [False, True]
    # the guard's count: the car beside-behind is an obstacle only along the path; moving right
    # towards it at 0.5 m/s while it passes at 15 m/s is then charged
    closing = two[:1].copy()
    closing[0, :, 0] = -4.0 + 15.0 * T
    xy = np.column_stack([7.0 * T, -0.5 * T])
    hh = np.full_like(T, np.arctan2(-0.5, 7.0))
    assert hit_counts(xy[None], hh[None], EGO, closing, NO_MARGIN).tolist() == [0]
    assert hit_counts(xy[None], hh[None], EGO, closing, NO_MARGIN, arc).tolist()[0] >= 1
    # the trail: a point each spacing, the last length metres, in the ego's frame; off at 0
    trail = EgoTrail(10.0, 0.5)
    for x in np.arange(0.0, 30.01, 0.25):
        trail.update(100.0 + x, 50.0)
    p = trail.in_ego((130.0, 50.0, 0.0))
    assert p[-1].tolist() == [0.0, 0.0] and p[0, 0] == pytest.approx(-10.5) and np.allclose(p[:, 1], 0.0)
    assert np.all(np.diff(p[:, 0]) > 0)  # oldest first
    assert EgoTrail(0.0).in_ego((0.0, 0.0, 0.0)) is None
    fresh = EgoTrail(10.0)
    fresh.update(3.0, 4.0)
    assert fresh.in_ego((3.0, 4.0, 1.0)) is None  # nothing driven yet: the axis
    with pytest.raises(ValueError, match="follower_path"):
        GuardConfig(follower_path=-1.0)


def test_the_guard_keeps_the_trail_and_charges_a_car_beside_behind_after_a_turn():
    from types import SimpleNamespace

    from nmp_sumo.planning.guard import CollisionGuard

    class _Cands(SimpleNamespace):
        def __len__(self):
            return len(self.xy)

    car = np.zeros((1, len(T), 5))  # 4 m behind, 1.79 m to the right, passing at 15 m/s
    car[0, :, 0], car[0, :, 1], car[0, :, 2:4] = -4.0 + 15.0 * T, -1.79, [4.5, 1.8]
    c = _Cands(xy=np.column_stack([7.0 * T, -0.5 * T])[None], heading=np.full((1, len(T)), np.arctan2(-0.5, 7.0)))
    got = {}
    for path_m in (0.0, 30.0):
        g = CollisionGuard(GuardConfig(margin_lon=0.0, margin_lat=0.0, lidar_steps=0, follower_path=path_m),
                           get_preset("cpu"), 1.0)
        for k, phi in enumerate(np.linspace(-0.8, 0.0, 30)):  # a left turn at 7 m/s, R = 25 m
            ego = SimpleNamespace(x=25.0 * np.sin(phi), y=25.0 * (1.0 - np.cos(phi)), heading=phi,
                                  length=4.5, width=1.8, speed=7.0, lane="")
            st = g.step(SimpleNamespace(time=0.1 * k, ego=ego, world=None, inputs=None), car)
        pen = st.penalty(c)
        got[path_m] = (st.path, 0 if pen is None else int(pen[0] / g.hit_cost))
    assert got[0.0] == (None, 0)  # taken for a follower along the present axis
    path, hits = got[30.0]
    assert hits >= 1 and np.allclose(path[-1], 0.0, atol=1e-6) and path[0, 1] > 1.0  # the trail curves left


def test_the_guard_turns_the_argmin_away_from_a_forecast_box():
    p = get_preset("cpu")
    g = p.grid
    # a learned cost that wants the ego to keep 10 m/s straight on (a valley along y = 0, cheaper
    # the further it gets), and a car standing in that lane 25 m ahead
    cols = (g.y_max - (torch.arange(g.W) + 0.5) * g.voxel)[None, :]
    rows = (g.x_max - (torch.arange(g.H) + 0.5) * g.voxel)[:, None]
    c = (cols.abs() * 10.0 - rows * 0.5).expand(p.time.num_plan_steps, g.H, g.W).contiguous()
    car = _parked(25.0, 0.0)
    for seed in range(4):
        free = plan(c, 10.0, 0.0, g, p.time, 4000, seed)
        assert hit_counts(free.xy[None], free.heading[None], EGO, car).tolist() != [0]  # drives into it
        guard = lambda cands: 1e6 * hit_counts(cands.xy, cands.heading, EGO, car)  # noqa: E731
        safe = plan(c, 10.0, 0.0, g, p.time, 4000, seed, extra_cost=guard)
        assert hit_counts(safe.xy[None], safe.heading[None], EGO, car).tolist() == [0]
        # among the samples that miss it, the learned cost still decides: the cheapest of those
        hits = hit_counts(safe.candidates.xy, safe.candidates.heading, EGO, car)
        s = score(c, torch.from_numpy(safe.candidates.xy).float(), g).numpy()
        assert safe.cost == pytest.approx(float(s[hits == 0].min()), rel=1e-4, abs=1e-3)


def test_drive_builds_nmp_with_the_guard_at_the_checkpoint_threshold_and_no_guard_without():
    from nmp_sumo.closedloop.planners import make_planner
    from nmp_sumo.sensors.hdmap.vector import load_vector_map
    from nmp_sumo.sim.scenarios import spec_for_scenario
    from nmp_sumo.model.shipped import shipped_checkpoint
    from nmp_sumo.model.checkpoint import load_checkpoint

    vm = load_vector_map(spec_for_scenario("traffic_light", 0).inputs.net)
    on = make_planner("nmp", None, vm).planner
    off = make_planner("nmp", None, vm, guard=False).planner
    thr = load_checkpoint(shipped_checkpoint())[2].det_threshold
    assert on.guard is not None and on.guard.score_threshold == thr and on.queries is not None
    assert off.guard is None


def test_hit_counts_equal_a_plain_loop_over_every_candidate_waypoint_and_box():
    """The kernel's pruning (bounding circles, the candidates' bounding box per t) changes no count."""
    rng = np.random.default_rng(11)
    n, d = 300, 12
    v = rng.uniform(0, 15, n)
    curv = rng.uniform(-0.1, 0.1, n)
    h = curv[:, None] * v[:, None] * T[None]  # constant-curvature arcs from the origin
    xy = np.cumsum(np.stack([np.cos(h), np.sin(h)], -1) * (v[:, None, None] * 0.5), 1)
    xy = np.concatenate([np.zeros((n, 1, 2)), xy[:, :-1]], 1)
    boxes = np.zeros((d, len(T), 5))
    boxes[:, :, 0] = rng.uniform(-10, 50, (d, 1)) + rng.uniform(-8, 8, (d, 1)) * T
    boxes[:, :, 1] = rng.uniform(-12, 12, (d, 1)) + rng.uniform(-3, 3, (d, 1)) * T
    boxes[:, :, 2], boxes[:, :, 3] = 4.5, 1.8
    boxes[:, :, 4] = rng.uniform(-np.pi, np.pi, (d, 1))
    cfg = GuardConfig()
    got = hit_counts(xy, h, EGO, boxes, cfg)
    L, W = EGO[0] + 2 * cfg.margin_lon, EGO[1] + 2 * cfg.margin_lat
    follower = (boxes[:, 0, 0] < 0) & (np.abs(boxes[:, 0, 1]) < 0.5 * (EGO[1] + boxes[:, 0, 3]))
    want = np.zeros(n, np.int64)
    for i in range(n):
        for t in range(1, len(T)):
            if np.hypot(*(xy[i, t] - xy[i, t - 1])) < cfg.min_move:
                continue
            want[i] += any(sat_boxes(xy[i, t, 0], xy[i, t, 1], L, W, h[i, t], *boxes[k, t], 0.0)
                           for k in range(d) if not follower[k])
    np.testing.assert_array_equal(got, want)
    assert 0 < (got > 0).sum() < n  # hits and misses both exercised


def test_shift_forecast_moves_along_the_forecast_and_past_its_end():
    from nmp_sumo.planning.guard import shift_forecast

    w = np.zeros((1, len(T), 5))
    w[0, :, 0] = 4.0 * T  # 4 m/s along x
    w[0, :, 4] = np.arange(len(T)) * 0.1
    w[0, :, 2:4] = EGO
    out = shift_forecast(w, 0.25, 0.5)
    np.testing.assert_allclose(out[0, :, 0], 4.0 * (T + 0.25))  # the last one extrapolated
    np.testing.assert_allclose(out[0, :, 4], w[0, :, 4])  # the waypoint at or before each time
    np.testing.assert_array_equal(shift_forecast(w, 0.0, 0.5), w)
    # a whole step on (0.3 / 0.1 is 2.999... in floats): the next waypoint's heading, not this one's
    np.testing.assert_allclose(shift_forecast(w, 0.3, 0.1)[0, :, 4], w[0, np.minimum(np.arange(len(T)) + 3, len(T) - 1), 4])
    with pytest.raises(ValueError, match="dt"):
        shift_forecast(w, -0.1, 0.5)
    # one dt per box: each row as if shifted alone
    two = np.concatenate([w, w + 1.0])
    np.testing.assert_array_equal(shift_forecast(two, np.array([0.25, 0.1]), 0.5),
                                  np.concatenate([shift_forecast(w, 0.25, 0.5), shift_forecast(w + 1.0, 0.1, 0.5)]))
    with pytest.raises(ValueError, match="dt"):
        shift_forecast(two, np.array([0.1, -0.1]), 0.5)


def test_obstacle_memory_coasts_a_dropped_detection_then_forgets_it():
    from nmp_sumo.planning.guard import ObstacleMemory

    car = _parked(10.0, 0.0)  # ego frame, the ego at the world origin heading +x
    none = np.zeros((0, len(T), 5))
    m = ObstacleMemory(GuardConfig(coast_s=0.3), 0.5)
    assert m.update(5.0, (0.0, 0.0, 0.0), car).shape == (1, len(T), 5)
    # the detector drops it; the ego has moved 1 m on: it stays, where it stands, in the new frame
    for now in (5.1, 5.2, 5.3):
        kept = m.update(now, (1.0, 0.0, 0.0), none)
        assert kept.shape == (1, len(T), 5)
        np.testing.assert_allclose(kept[0, :, 0], 9.0)
    assert m.update(5.4, (1.0, 0.0, 0.0), none).shape == (0, len(T), 5)  # 0.4 s unseen: gone
    # a detection within coast_match of where the remembered one is now replaces it; one farther
    # away is another vehicle, and both are obstacles
    m.reset()
    m.update(5.0, (0.0, 0.0, 0.0), car)
    assert m.update(5.1, (0.0, 0.0, 0.0), _parked(11.5, 0.0)).shape == (1, len(T), 5)
    assert m.update(5.2, (0.0, 0.0, 0.0), _parked(20.0, 0.0)).shape == (2, len(T), 5)
    # a moving car is moved along its forecast: 8 m/s, dropped for 0.2 s -> 1.6 m further on
    mover = _parked(10.0, 3.2)
    mover[0, :, 0] += 8.0 * T
    m.reset()
    m.update(5.0, (0.0, 0.0, 0.0), mover)
    np.testing.assert_allclose(m.update(5.2, (0.0, 0.0, 0.0), none)[0, :, 0], 11.6 + 8.0 * T)
    # switched off, it is the detections alone
    off = ObstacleMemory(GuardConfig(coast_s=0.0), 0.5)
    off.update(5.0, (0.0, 0.0, 0.0), car)
    assert off.update(5.1, (0.0, 0.0, 0.0), none).shape == (0, len(T), 5)


def test_lidar_points_are_the_other_vehicles_surfaces_not_the_road():
    from nmp_sumo.sensors.lidar.raycast import cast_sweep
    from nmp_sumo.sensors.lidar.sweeps import voxelize
    from nmp_sumo.planning.guard import lidar_points
    from nmp_sumo.sensors.renderer import lidar_for_preset

    p = get_preset("cpu")
    g, cfg = p.grid, lidar_for_preset(p)
    pose = (100.0, 50.0, 0.4)  # the ego in the world; a car 12 m ahead of it, turned 0.3 rad
    ahead = np.array([100.0 + 12 * np.cos(0.4) - 0.5 * np.sin(0.4), 50.0 + 12 * np.sin(0.4) + 0.5 * np.cos(0.4)])
    boxes = np.array([[*pose[:2], 4.5, 1.8, pose[2]], [*ahead, 4.5, 1.8, 0.7]])
    sw = cast_sweep(boxes, np.array([1.5, 1.5]), pose, cfg, seed=0, exclude=0)
    occ = voxelize([(sw.points, pose)], pose, g, cfg, num_sweeps=1)
    pts = lidar_points(occ, g, cfg.mount_height, 0.3)
    assert len(pts) >= 5
    # every cell is on the car (ego frame: centre (12, 0.5), heading 0.3): within a cell's half
    # diagonal of its box
    d = pts - np.array([12.0, 0.5])
    lx, ly = np.cos(0.3) * d[:, 0] + np.sin(0.3) * d[:, 1], -np.sin(0.3) * d[:, 0] + np.cos(0.3) * d[:, 1]
    out = np.hypot(np.maximum(np.abs(lx) - 2.25, 0), np.maximum(np.abs(ly) - 0.9, 0))
    assert out.max() <= 0.5 * np.sqrt(2) * g.voxel + 0.05
    # the ground's returns fill the lowest bin (0.27 m below to 0.33 m above the ground) all
    # around; taken from below the ground up, they are points too
    assert occ[0].sum() > 20 * len(pts)
    assert len(lidar_points(occ, g, cfg.mount_height, -0.5)) >= occ[0].sum()
    with pytest.raises(ValueError, match="occupancy"):
        lidar_points(occ[:, :10], g, cfg.mount_height, 0.3)


def test_lidar_hits_charge_driving_into_a_return_not_standing_beside_one():
    from nmp_sumo.planning.guard import lidar_hits

    rear = np.array([[5.0, 0.0]])  # the rear of a car ahead; the inflated ego reaches x = 2.75
    cfg = GuardConfig()  # margins 0.5 / 0.3, the first waypoint (0.5 s) only
    cands = [_straight(v) for v in (0.0, 4.0, 5.0)]
    xy, h = np.stack([c[0] for c in cands]), np.stack([c[1] for c in cands])
    assert lidar_hits(xy, h, EGO, rear, cfg).tolist() == [0, 0, 1]  # 2.75 + 0.5 v >= 5 from v = 4.5
    # more waypoints: at 1 m/s the front reaches it at 2.5 and 3.0 s
    slow = _straight(1.0)
    assert lidar_hits(slow[0][None], slow[1][None], EGO, rear, GuardConfig(lidar_steps=6)).tolist() == [2]
    assert lidar_hits(slow[0][None], slow[1][None], EGO, rear, GuardConfig(lidar_steps=100)).tolist() == [2]
    assert lidar_hits(xy, h, EGO, rear, GuardConfig(lidar_steps=0)).tolist() == [0, 0, 0]
    assert lidar_hits(xy, h, EGO, np.zeros((0, 2)), cfg).tolist() == [0, 0, 0]
    # a car standing beside the ego within the side margin (1.1 m from the centre line, 0.2 m
    # from its side) does not hold it: driving on past it is free, only touching it counts
    side = np.array([[0.0, 1.1]])
    on, _ = _straight(1.0)
    drift = on.copy()
    drift[:, 1] = 0.6 * T  # 0.3 m towards it by t = 0.5: its side at 1.2 m
    assert lidar_hits(np.stack([on, drift]), np.zeros((2, len(T))), EGO, side, cfg).tolist() == [0, 1]
    # the same return 0.2 m clear of the margin is one the ego may not drive into
    assert lidar_hits(drift[None], np.zeros((1, len(T))), EGO, np.array([[0.0, 1.25]]), cfg).tolist() == [1]


def test_lidar_hits_equal_a_plain_loop_over_candidates_waypoints_and_points():
    from nmp_sumo.planning.guard import lidar_hits

    rng = np.random.default_rng(7)
    n, cfg = 300, GuardConfig(lidar_steps=3)
    v = rng.uniform(0, 12, n)
    v[:60] = rng.uniform(0, 0.1, 60)  # creeping and standing: the min_move rule decides
    yaw = rng.uniform(-0.3, 0.3, n)
    s_t = v[:, None] * T
    s_t[60:120] = np.minimum(s_t[60:120], rng.uniform(0, 4, (60, 1)))  # stopping within the horizon
    xy = np.stack([s_t * np.cos(yaw[:, None] * T), s_t * np.sin(yaw[:, None] * T)], -1)
    h = yaw[:, None] * T * 2
    pts = np.concatenate([rng.uniform([-8, -5], [25, 5], (60, 2)), rng.uniform([2.3, -1], [3.5, 1], (10, 2))])
    got = lidar_hits(xy, h, EGO, pts, cfg)
    hl, hw = EGO[0] / 2, EGO[1] / 2
    ml, mw = hl + cfg.margin_lon, hw + cfg.margin_lat

    def local(p, x, y, a):
        d = p - np.array([x, y])
        return np.cos(a) * d[0] + np.sin(a) * d[1], -np.sin(a) * d[0] + np.cos(a) * d[1]

    want = np.zeros(n, np.int64)
    for i in range(n):
        for t in range(1, 4):
            if np.hypot(*(xy[i, t] - xy[i, t - 1])) < cfg.min_move:
                continue
            for p in pts:
                near = abs(p[0]) <= ml and abs(p[1]) <= mw
                lx, ly = local(p, xy[i, t, 0], xy[i, t, 1], h[i, t])
                if (abs(lx) <= hl and abs(ly) <= hw) if near else (abs(lx) <= ml and abs(ly) <= mw):
                    want[i] += 1
                    break
    np.testing.assert_array_equal(got, want)
    assert 0 < (got > 0).sum() < n
    assert 0 < (got[:60] > 0).sum() < 60  # among the creeping ones, some move enough to be charged


def _wall_input(preset, x: float | None, speed: float, sweep: int = 0, height_bin: int = 1,
                pose=(0.0, 0.0, 0.0), world=None):
    """A PlannerInput for the tiny preset: the ego at ``pose`` at ``speed``, and LiDAR returns
    across its lane in the cell row whose centre is ``x`` m ahead, in sweep ``sweep`` (0: the
    current one) and height bin ``height_bin`` (1: above the ground; 0 takes in the road)."""
    from nmp_sumo.planning.base import PlannerInput
    from nmp_sumo.sensors.renderer import MAP_CHANNELS
    from nmp_sumo.sim.state import EgoState

    g = preset.grid
    inputs = np.zeros((g.Z * preset.time.num_sweeps + MAP_CHANNELS, g.H, g.W), np.uint8)
    if x is not None:
        r = int(round((g.x_max - x) / g.voxel - 0.5))
        assert abs(g.x_max - (r + 0.5) * g.voxel - x) < 1e-9
        c = np.abs(g.y_max - (np.arange(g.W) + 0.5) * g.voxel) < 2.0
        inputs[sweep * g.Z + height_bin, r, c] = 1
    ego = EgoState("ego", pose[0], pose[1], pose[2], speed, 0.0, 0.0, 0.0, 4.5, 1.8, "E_0", ("E",), 0, "external")
    back = speed * np.arange(-10, 1) * 0.1
    hist = np.column_stack([pose[0] + back * np.cos(pose[2]), pose[1] + back * np.sin(pose[2]),
                            np.full(11, pose[2])])
    return PlannerInput(time=10.0, ego=ego, world=world, route_edges=("E",), history=hist, inputs=inputs)


def _tiny_nmp(guard, queries=None):
    """An NMP planner of the tiny preset with random weights and no detections."""
    from nmp_sumo.model.network import NMP
    from nmp_sumo.planning.nmp import NMPPlanner
    from nmp_sumo.sensors.renderer import MAP_CHANNELS
    from nmp_sumo.model.config import TrainConfig

    preset = get_preset("tiny")
    torch.manual_seed(0)
    model = NMP(preset, preset.grid.Z * preset.time.num_sweeps + MAP_CHANNELS)
    with torch.no_grad():
        model.cls_head[-1].bias.fill_(-20.0)  # no detections: the LiDAR returns are the only obstacle
    return NMPPlanner(model, preset, TrainConfig(preset="tiny"), num_samples=300, guard=guard, queries=queries)


def test_nmp_brakes_harder_than_the_sampler_when_only_that_keeps_clear_of_a_return():
    from nmp_sumo.sim.tracker import TrackerConfig

    preset = get_preset("tiny")
    # at 10 m/s the sampler's -5 m/s^2 covers 4.375 m in 0.5 s and -8 m/s^2 4.0 m: the inflated
    # front (2.75 m ahead of the centre) reaches 7.125 / 6.75 m, and the returns are at 6.8 m
    reach5, reach8 = 10 * 0.5 - 2.5 * 0.25, 10 * 0.5 - 4.0 * 0.25

    def first_step(guard, x, **kw):
        pl = _tiny_nmp(guard)
        out = pl.plan(_wall_input(preset, x, 10.0, **kw))
        assert out.emergency == pl.last_emergency  # the loop counts it (PlanRecord.emergency)
        return float(np.hypot(*out.xy[1])), pl.last_emergency

    # the emergency candidates brake between the sampler's hardest and the tracker's limit
    cfg = _tiny_nmp(GuardConfig()).collision_guard.emergency_sampler
    assert (cfg.min_accel, cfg.max_accel) == (-GuardConfig().emergency_decel, -5.0)
    assert GuardConfig().emergency_decel <= TrackerConfig().max_decel
    d, emergency = first_step(GuardConfig(), 6.8)
    assert emergency and reach8 - 0.01 <= d < reach5 - 0.2  # harder than -5 m/s^2, no harder than -8 (a chord: 0.01)
    d, emergency = first_step(GuardConfig(emergency_decel=0.0), 6.8)  # off: the sampler's hardest is the best
    assert not emergency and d >= reach5 - 0.01
    d, emergency = first_step(GuardConfig(), None)  # nothing ahead: the sampler's plan, untouched
    assert not emergency and d > reach5
    # only the current sweep's returns above the ground are obstacles: the same wall in the
    # previous sweep (where the car was), or in the road's bin, leaves the plan what it is with
    # the LiDAR rule off (the model sees the returns either way)
    off = GuardConfig(lidar_steps=0)
    for kw in (dict(sweep=1), dict(height_bin=0)):
        assert first_step(GuardConfig(), 6.8, **kw) == first_step(off, 6.8, **kw)
    assert first_step(off, 6.8)[1] is False and first_step(GuardConfig(), 6.8)[1] is True
    # a wall no brake can clear: hitting less is not possible, so no emergency plan either
    d, emergency = first_step(GuardConfig(), 4.4)
    assert not emergency
    for bad in (dict(emergency_decel=-1.0), dict(emergency_samples=0), dict(lidar_steps=-1),
                dict(lidar_steps=1.5), dict(lidar_min_height=-0.1)):
        with pytest.raises(ValueError, match=next(iter(bad))):
            GuardConfig(**bad)
    # the emergency pass must brake harder than the planner's sampler, whatever that sampler is
    from nmp_sumo.planning.guard import emergency_sampler

    for decel in (5.0, 3.0):
        with pytest.raises(ValueError, match=r"guard.emergency_decel .* -sampler.min_accel = 5 m/s\^2"):
            emergency_sampler(decel, SamplerConfig())
    assert emergency_sampler(4.0, SamplerConfig(min_accel=-3.0)).min_accel == -4.0
    assert emergency_sampler(0.0, SamplerConfig()) is None


def test_a_red_line_only_a_harder_stop_would_keep_is_no_emergency_brake(monkeypatch):
    """The emergency brake is for obstacles. A red line across the whole road 9 m ahead of the
    front bumper (from 10 m/s, the sampler's -5 m/s^2 takes 10 m to stop, -8 m/s^2 6.25 m) is
    crossed, as with the brake off."""
    from types import SimpleNamespace

    import nmp_sumo.planning.guard as guard_mod

    def wide_red_line(xy, heading, ego_length, pose, queries, signals):
        return ((xy[:, :, 0] + 0.5 * ego_length) >= 2.25 + 9.0).any(1).astype(np.int64)

    monkeypatch.setattr(guard_mod, "red_line_crossings", wide_red_line)
    monkeypatch.setattr(guard_mod, "yield_line_stops", lambda xy, *a: np.zeros(len(xy), np.int64))
    preset = get_preset("tiny")
    world = SimpleNamespace(signals=())
    plans = []
    for guard in (GuardConfig(), GuardConfig(emergency_decel=0.0)):
        pl = _tiny_nmp(guard, queries=object())
        out = pl.plan(_wall_input(preset, None, 10.0, world=world))
        assert not out.emergency and not pl.last_emergency
        plans.append(out.xy)
    np.testing.assert_array_equal(plans[0], plans[1])
    assert plans[0][:, 0].max() >= 9.0  # it crosses
    # a wall of LiDAR returns is an obstacle: that one brakes hard
    assert _tiny_nmp(GuardConfig()).plan(_wall_input(preset, 6.8, 10.0)).emergency


def test_offroad_counts_charge_a_box_corner_off_the_drivable_channel_once():
    """A straight road 3.2 m wide along the ego's x axis (rows of the cpu grid, y in
    [-1.6, 1.6]): a candidate that keeps to it is free, one whose box (4.5 x 1.8 m) puts a corner
    over its edge at some waypoint counts one however many waypoints do, and a point beyond the
    grid is not charged."""
    from nmp_sumo.planning.guard import offroad_counts
    from nmp_sumo.sensors.hdmap.channels import DRIVABLE, NUM_CHANNELS
    from nmp_sumo.sensors.renderer import map_channel

    g = get_preset("cpu").grid
    inputs = np.zeros((g.Z * 2 + NUM_CHANNELS, g.H, g.W), np.uint8)
    cols = np.arange(g.W)
    y = g.y_max - (cols + 0.5) * g.voxel  # the cells' centres
    inputs[2 * g.Z + DRIVABLE][:, np.abs(y) < 1.6] = 255
    drv = map_channel(inputs, DRIVABLE)
    assert drv.shape == (g.H, g.W) and drv.any()
    t = np.arange(7)
    straight = np.stack([5.0 * t, np.zeros(7)], -1)
    # 0.45 m left at every waypoint: the left corners at y = 1.35 stay on; 0.8 m: 1.7 > 1.6 is off
    inside = straight + [0.0, 0.45]
    drift = straight + np.stack([np.zeros(7), np.where(t >= 3, 0.8, 0.0)], -1)
    away = np.stack([10.0 * t, np.zeros(7)], -1)  # beyond x_max = 48 m from t = 5: not charged
    xy = np.stack([straight, inside, drift, away])
    heading = np.zeros(xy.shape[:2])
    got = offroad_counts(xy, heading, (4.5, 1.8), drv, g, steps=6)
    assert got.tolist() == [0, 0, 1, 0]
    # only t = 1..2 looked at: the drift (from t = 3) is not seen
    assert offroad_counts(xy, heading, (4.5, 1.8), drv, g, steps=2).tolist() == [0, 0, 0, 0]
    # turned 90 degrees on the road the box is 4.5 m across it: its corners are off
    assert offroad_counts(straight[None], np.full((1, 7), np.pi / 2), (4.5, 1.8), drv, g, 6).tolist() == [1]
    with pytest.raises(ValueError, match="offroad_steps"):
        GuardConfig(offroad_steps=-1)


def _standing_cost(pl, sign: float = 1.0):
    """Wrap ``pl``'s forward so that its cost volume rises with the distance ahead (within the
    model's clip): the learned cost's argmin stands still, as traced at a yield line.  ``sign``
    -1: it falls instead, and the argmin drives on as fast as it can."""
    import torch

    g, clip = pl.preset.grid, float(pl.model.cfg.cost_clip)
    forward = pl._forward
    x = g.x_max - (np.arange(g.H) + 0.5) * g.voxel  # the rows' centres [m] ahead of the ego

    def fwd(inp):
        cost, step, boxes = forward(inp)
        ramp = torch.as_tensor(sign * np.clip(x, 0.0, None) / g.x_max * clip, dtype=cost.dtype)
        return ramp[None, :, None].expand_as(cost).contiguous(), step, boxes

    pl._forward = fwd
    return pl


def test_the_standstill_escape_moves_a_standing_ego_only_where_no_mover_is_charged():
    """A learned cost that prices every move above standing: with the escape off the ego stands
    for good; with it on, after ``escape_after`` s standing the cheapest hit-free candidate that
    moves ``escape_move`` along the route wins.  A wall of LiDAR returns 6.8 m ahead across the
    road, which a start from rest reaches only after the first waypoint, charges every mover
    while escaping (the returns count at every waypoint), so the ego keeps standing there; and
    with no route ahead (the route channel lit only beside the ego's lane) no mover goes."""
    import dataclasses as dc

    from nmp_sumo.sensors.hdmap.channels import ROUTE
    from nmp_sumo.sensors.renderer import MAP_CHANNELS

    preset = get_preset("tiny")
    g = preset.grid
    y = g.y_max - (np.arange(g.W) + 0.5) * g.voxel  # the columns' centres [m], left positive

    def ends(guard, x, times, route=np.abs(y) < 1.6):
        pl = _standing_cost(_tiny_nmp(guard))
        inp = _wall_input(preset, x, 0.0)
        inp.inputs[inp.inputs.shape[0] - MAP_CHANNELS + ROUTE][:, route] = 255  # the route: a lane along +x
        if x is not None:  # the wall across the whole grid: no swerve around it
            inp.inputs[1, int(round((g.x_max - x) / g.voxel - 0.5)), :] = 1
        plans = [pl.plan(dc.replace(inp, time=t)) for t in times]
        return [float(np.hypot(*p.xy[-1])) for p in plans], sum(p.escape for p in plans)

    times = [10.0, 10.5, 11.0, 11.5]
    off, _ = ends(GuardConfig(escape_after=0.0), None, times)
    assert max(off) < 1.0  # the learned cost alone stands
    on, escapes = ends(GuardConfig(escape_after=1.0), None, times)
    assert max(on[:2]) < 1.0 and min(on[2:]) >= GuardConfig().escape_move
    assert escapes == 2
    walled, escapes = ends(GuardConfig(escape_after=1.0), 6.8, times)
    assert max(walled) < 1.0 and escapes == 2
    aside, escapes = ends(GuardConfig(escape_after=1.0), None, times, route=(y > 2.0) & (y < 5.2))
    assert max(aside) < 1.0 and escapes == 2
    for bad in ("escape_after", "escape_speed", "escape_move", "escape_distance"):
        with pytest.raises(ValueError, match=bad):
            GuardConfig(**{bad: -1.0})


def test_the_standstill_escape_lasts_until_the_ego_has_driven_its_distance():
    from types import SimpleNamespace

    from nmp_sumo.planning.guard import StandstillEscape

    esc = StandstillEscape(GuardConfig(escape_after=2.0, escape_distance=10.0))
    ego = lambda x, v: SimpleNamespace(x=x, y=0.0, speed=v)
    assert [esc.update(t, ego(0.0, 0.0)) for t in (0.0, 1.0, 1.9)] == [False] * 3
    assert esc.update(2.0, ego(0.0, 0.0))  # stood 2 s
    assert esc.update(2.5, ego(4.0, 6.0)) and esc.update(3.0, ego(9.9, 8.0))  # still within 10 m
    assert not esc.update(3.5, ego(10.1, 8.0))  # driven its distance: over, and moving
    assert not esc.update(4.0, ego(12.0, 0.0)) and not esc.update(5.9, ego(12.0, 0.0))
    assert esc.update(6.0, ego(12.0, 0.0))  # stood 2 s again
    esc.reset()
    assert not esc.update(6.5, ego(12.0, 0.0))
    # a light that is not green holds it: no escape, and the count starts again after it
    assert not esc.update(8.5, ego(12.0, 0.0), hold=True)
    assert not esc.update(8.6, ego(12.0, 0.0)) and not esc.update(10.5, ego(12.0, 0.0))
    assert esc.update(10.6, ego(12.0, 0.0))
    from nmp_sumo.planning.guard import signal_holds
    from nmp_sumo.sim.state import SignalLink

    link = lambda lane, st: SignalLink("J", 0, lane, "out", "via", st)
    inp = lambda lane, *links: SimpleNamespace(ego=SimpleNamespace(lane=lane), world=SimpleNamespace(signals=links))
    assert signal_holds(inp("A_0", link("A_0", "r"), link("B_0", "G")))
    assert signal_holds(inp("A_0", link("A_0", "G"), link("A_0", "y")))  # one of its links turns
    assert not signal_holds(inp("A_0", link("A_0", "g"), link("B_0", "r")))  # a permissive green
    assert not signal_holds(inp("", link("A_0", "r"))) and not signal_holds(SimpleNamespace(ego=ego(0, 0), world=None))
    assert not StandstillEscape(GuardConfig()).update(100.0, ego(0.0, 0.0))  # off by default
    # a stand interrupted by moving starts the count again
    esc = StandstillEscape(GuardConfig(escape_after=2.0))
    assert not esc.update(0.0, ego(0.0, 0.0)) and not esc.update(1.5, ego(0.5, 1.0))
    assert not esc.update(2.0, ego(1.0, 0.0)) and not esc.update(3.9, ego(1.0, 0.0))
    assert esc.update(4.0, ego(1.0, 0.0))


def test_lead_hits_charge_closing_in_on_a_leader_not_following_it_or_another_lane():
    from nmp_sumo.planning.guard import Lead, lead_hits

    t = np.arange(7) * 0.5

    def cand(v, y=0.0):
        xy = np.stack([v * t, np.full_like(t, y)], 1)
        return xy[None], np.zeros((1, 7)), np.full((1, 7), float(v))

    lead, cfg = Lead(rear=20.0, y=0.0, speed=10.0), GuardConfig()
    count = lambda v, y=0.0, ld=lead: int(lead_hits(*cand(v, y), (4.5, 1.8), ld, 0.5, cfg)[0])
    # at the leader's 10 m/s: braking at 4 m/s^2 takes 12.5 m, the leader at 6 m/s^2 8.33 m, so
    # the front (2.25 + 0.5 m ahead of the centre) reaches 4.17 m further: 6.92 m < 20 m
    assert count(10.0) == 0
    # at 20 m/s the reach is 50 - 8.33 = 41.7 m: every waypoint counts
    assert count(20.0) == 6
    # 14 m/s: reach 24.5 - 8.33 = 16.2 m, front at 14 t + 18.9 against the rear at 20 + 10 t:
    # from t = 0.5 s on (19.0 + 7 >= 25)
    assert count(14.0) == 6
    # 13 m/s: the front at 13 t + 15.54 is past the rear at 20 + 10 t from t = 1.5 s on
    assert count(13.0) == sum(13 * s + 2.75 + 169 / 8 - 100 / 12 >= 20 + 10 * s for s in t[1:]) == 4
    assert count(20.0, y=3.5) == 0  # the next lane: no sideways overlap
    assert count(0.0, ld=Lead(3.0, 0.0, 0.0)) == 0  # standing behind a stopped leader
    # against a stopped leader 30 m ahead: 10 m/s needs 12.5 m to stop, so the front (at
    # 5 t + 2.75 + 12.5 after t) is past 30 m only from where it has driven 14.75 m on
    assert count(10.0, ld=Lead(30.0, 0.0, 0.0)) == sum(10 * s + 15.25 >= 30 for s in t[1:])
    for bad in (dict(lead_range=-1.0), dict(lead_ego_decel=0.0), dict(lead_decel=-1.0)):
        with pytest.raises(ValueError, match=next(iter(bad))):
            GuardConfig(**bad)


def test_lidar_lead_finds_the_rear_ahead_and_its_speed_from_the_oldest_sweep():
    from nmp_sumo.planning.guard import lidar_lead
    from nmp_sumo.sensors.renderer import lidar_for_preset

    preset = get_preset("tiny")
    g, tm = preset.grid, preset.time
    cfg = GuardConfig(lead_range=40.0)
    mount = lidar_for_preset(preset).mount_height
    row = lambda x: int(round((g.x_max - x) / g.voxel - 0.5))
    inp = _wall_input(preset, 10.0, 8.0)  # the current sweep: returns across the lane 10 m ahead
    a = inp.inputs
    lead = lidar_lead(a, g, tm.num_sweeps, tm.sweep_dt, mount, cfg, (4.5, 1.8))
    assert lead.rear == pytest.approx(10.0) and abs(lead.y) < 0.5 and lead.speed == 0.0  # not seen before: held still
    k = tm.num_sweeps - 1
    cols = np.abs(g.y_max - (np.arange(g.W) + 0.5) * g.voxel) < 2.0
    a[k * g.Z + 1, row(8.4), cols] = 1  # 1.6 m behind, k * 0.1 s ago
    lead = lidar_lead(a, g, tm.num_sweeps, tm.sweep_dt, mount, cfg, (4.5, 1.8))
    assert lead.speed == pytest.approx(1.6 / (k * tm.sweep_dt))
    from nmp_sumo.planning.guard import lidar_points

    cur = lidar_points(a[:g.Z], g, mount, cfg.lidar_min_height)  # the caller's points: the same leader
    assert lidar_lead(a, g, tm.num_sweeps, tm.sweep_dt, mount, cfg, (4.5, 1.8), current=cur) == lead
    assert lidar_lead(a, g, tm.num_sweeps, tm.sweep_dt, mount, GuardConfig(lead_range=9.0), (4.5, 1.8)) is None
    assert lidar_lead(_wall_input(preset, None, 8.0).inputs, g, tm.num_sweeps, tm.sweep_dt, mount, cfg,
                      (4.5, 1.8)) is None


def test_the_lead_rule_brakes_for_a_stopped_car_the_detector_misses_before_the_lidar_rule_would():
    """10 m/s towards returns 15.6 m ahead (beyond what the first waypoint's LiDAR rule sees):
    with the lead rule the plan stops short of them, without it a cost that prices driving on
    below braking takes the ego into them."""
    preset = get_preset("tiny")
    inp = _wall_input(preset, 15.6, 10.0)
    g = preset.grid
    inp.inputs[1, int(round((g.x_max - 15.6) / g.voxel - 0.5)), :] = 1  # across the grid: no way round
    free = _standing_cost(_tiny_nmp(GuardConfig(lead_range=0.0)), -1.0).plan(inp)
    out = _standing_cost(_tiny_nmp(GuardConfig(lead_range=40.0)), -1.0).plan(inp)
    front = lambda plan: float(np.asarray(plan.xy)[-1, 0]) + 2.25  # the world is the ego frame here
    assert front(free) > 15.6 - 0.4
    assert front(out) < 15.6 - 0.4 and not out.emergency


def _lane_change(v: float, y1: float = -3.2, dur: float = 1.5) -> np.ndarray:
    """(T, 2): at v [m/s] along +x, moving sideways to y1 over the first dur seconds."""
    return np.stack([v * T, np.where(T < dur, y1 * T / dur, y1)], -1)


def _driving(x0: float, y0: float, v: float, heading: float = 0.0) -> np.ndarray:
    """A 4.5 x 1.8 box driving straight at v [m/s] from (x0, y0): (1, T, 5)."""
    b = np.zeros((1, len(T), 5))
    b[0, :, 0], b[0, :, 1] = x0 + v * np.cos(heading) * T, y0 + v * np.sin(heading) * T
    b[0, :, 2:4], b[0, :, 4] = [4.5, 1.8], heading
    return b


def test_the_merge_rule_charges_cutting_in_front_of_a_faster_car_too_close_for_it():
    from nmp_sumo.planning.guard import merge_entries, merge_kernel

    cfg = GuardConfig(margin_lon=0.0, margin_lat=0.0, merge_drac=3.35)

    def count(xy, v, boxes, c=cfg):
        return int(merge_entries(np.asarray(xy)[None], np.zeros((1, len(T))), np.full((1, len(T)), float(v)),
                                 EGO, boxes, 0.5, c)[0])

    keep = np.stack([8.0 * T, np.zeros_like(T)], -1)
    near, far = _driving(-10.0, -3.2, 15.0), _driving(-40.0, -3.2, 15.0)  # the lane to the right
    assert count(keep, 8.0, near) == 0  # keeping its lane: never in that car's lane
    # into the lane at 8 m/s, 10 m ahead of a car at 15 m/s: at t = 1 s the ego (x 8, y -2.13)
    # is 3 m ahead of it centre to centre, less than a car length: no gap
    assert count(_lane_change(8.0), 8.0, near) == 1
    # 40 m ahead of it: in its lane from t = 1 s on; the gap is smallest at t = 3 s, 24 - 5 -
    # 4.5 = 14.5 m, and closing at 7 m/s needs 49 / 29 = 1.69 m/s^2: charged above, not below
    assert count(_lane_change(8.0), 8.0, far) == 0
    assert count(_lane_change(8.0), 8.0, far, GuardConfig(margin_lon=0.0, margin_lat=0.0, merge_drac=1.6)) == 1
    assert count(_lane_change(8.0), 8.0, far, GuardConfig(margin_lon=0.0, margin_lat=0.0, merge_drac=1.7)) == 0
    # at the car's own speed the gap (10 - 4.5 m) stays: nothing to brake for
    assert count(_lane_change(15.0), 15.0, near) == 0
    # crossing traffic is not the rule's; 0 turns it off
    assert count(_lane_change(8.0), 8.0, _driving(10.0, -20.0, 15.0, np.pi / 2)) == 0
    assert count(_lane_change(8.0), 8.0, near, GuardConfig(margin_lon=0.0, margin_lat=0.0)) == 0
    # a follower (1.2 m to the side behind, bearing off to the right on a path that passes 2.8 m
    # from the ego, so only the follower test leaves it out) is not the rule's, though the lane
    # change puts the ego in front of it; the same box counts where the ego's driven path (from
    # the left) does not make it a follower
    follower = _driving(-8.0, -1.2, 12.0, np.radians(-12.0))
    assert count(_lane_change(8.0), 8.0, follower) == 0
    assert merge_entries(_lane_change(8.0)[None], np.zeros((1, len(T))), np.full((1, len(T)), 8.0), EGO, follower,
                         0.5, cfg, path=np.array([[-30.0, 5.0], [0.0, 0.0]])).tolist() == [1]
    # a car whose path runs through where the ego is now has the ego in its lane already (on a
    # curve, or coming at it): the kernel alone would charge it, merge_entries leaves it out
    onto = _driving(-8.0, -3.0, 10.0, np.radians(20.0))
    slow = np.stack([3.0 * T, np.zeros_like(T)], -1)
    assert count(slow, 3.0, onto) == 0
    kernel = lambda xy, v, min_move=0.025: merge_kernel(xy[None], np.zeros((1, len(T))), np.full((1, len(T)), v),
                                                       4.5, 1.8, onto, 0.5, 3.35, np.cos(np.radians(45.0)),
                                                       min_move).tolist()
    assert kernel(slow, 3.0) == [1]
    # a standing ego is never charged, even with that car driving into it
    assert kernel(np.zeros((len(T), 2)), 0.0) == [0] and kernel(np.zeros((len(T), 2)), 0.0, 0.0) == [1]
    for bad in (dict(merge_drac=-1.0), dict(merge_max_angle=0.0), dict(merge_max_angle=90.0)):
        with pytest.raises(ValueError, match=next(iter(bad))):
            GuardConfig(**bad)


def test_the_guard_adds_the_merge_rule_to_the_count_only_when_it_is_on():
    from types import SimpleNamespace

    from nmp_sumo.planning.guard import CollisionGuard

    class _Cands(SimpleNamespace):
        def __len__(self):
            return len(self.xy)

    xy = np.stack([np.stack([8.0 * T, np.zeros_like(T)], -1), _lane_change(8.0)])
    c = _Cands(xy=xy, heading=np.zeros((2, len(T))), speed=np.full((2, len(T)), 8.0))
    car = _driving(-30.0, -3.2, 15.0)
    got = {}
    for drac in (0.0, 3.35):
        g = CollisionGuard(GuardConfig(margin_lon=0.0, margin_lat=0.0, lidar_steps=0, merge_drac=drac),
                           get_preset("cpu"), 1.0)
        ego = SimpleNamespace(x=0.0, y=0.0, heading=0.0, length=4.5, width=1.8, speed=8.0, lane="")
        st = g.step(SimpleNamespace(time=0.0, ego=ego, world=None, inputs=None), car)
        pen = st.penalty(c)
        got[drac] = None if pen is None else (pen / g.hit_cost).round().astype(int).tolist()
        if drac:  # a distance rule: no emergency brake for it
            assert st.obstacle_hits.tolist() == [0, 0]
    # the lane change puts the ego 30 m ahead of a car closing at 7 m/s; the boxes never touch
    # within the horizon, but at t = 3 s the gap is 24 - 15 - 4.5 = 4.5 m and the car would need
    # 49 / 9 = 5.4 m/s^2 (at 2.5 s: 49 / 16 = 3.06, under 3.35); without the rule nothing counts
    assert got == {0.0: None, 3.35: [0, 1]}
