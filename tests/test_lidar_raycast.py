"""The raycaster against hand-computed geometry: ranges, occlusion, ground, counts, noise."""

import math

import numpy as np
import pytest

from nmp_sumo.sensors.lidar.raycast import cast_ranges, cast_sweep
from nmp_sumo.sensors.lidar.scenes import random_scene
from nmp_sumo.sensors.lidar.sensor import LidarConfig

# six beams, 1 deg columns, 2 m above the ground, no noise
ELEV = (10.0, 5.0, 0.0, -5.0, -10.0, -15.0)
CFG = LidarConfig(num_beams=6, elevations_deg=ELEV, num_azimuth=360, max_range=120.0,
                  mount_height=2.0)
# one box straight ahead: centre 12 m, 4 x 2 x 3 m -> front face at x = 10 m, z in [-2, 1] m
BOX = np.array([[12.0, 0.0, 4.0, 2.0, 0.0]])
BOX_H = np.array([3.0])


def test_box_straight_ahead_is_hit_at_its_range_on_the_beams_that_meet_it():
    rng, hit = cast_ranges(BOX, BOX_H, (0.0, 0.0, 0.0), CFG)
    c = lambda deg: math.cos(math.radians(deg))  # noqa: E731
    # +10 deg: z = 10 tan 10 = 1.76 > 1 at the face -> over the box, upwards: nothing.
    # +5, 0, -5, -10 deg: z = 0.87, 0, -0.87, -1.76 in [-2, 1] -> the face, range 10 / cos(e).
    # -15 deg: z = -2.68 < -2 at the face -> the ground first, at s = 2 / tan 15 = 7.46 m.
    expected = [np.inf, 10 / c(5), 10.0, 10 / c(5), 10 / c(10), 2.0 / math.sin(math.radians(15))]
    assert rng[0] == pytest.approx(expected, abs=1e-9)
    assert hit[0].tolist() == [-2, 0, 0, 0, 0, -1]


def test_box_points_lie_on_its_face_and_are_counted():
    sweep = cast_sweep(BOX, BOX_H, (0.0, 0.0, 0.0), CFG, seed=0)
    on_box = sweep.points[sweep.actor == 0]
    # the face spans |azimuth| <= atan(1 / 10) = 5.71 deg -> columns -5..5 (11); the side faces
    # hide behind it; 4 beams meet it on every one of those columns (z <= 1 up to s = 11.4 m)
    assert sweep.point_counts.tolist() == [44]
    assert len(on_box) == 44
    assert on_box[:, 0] == pytest.approx(np.full(44, 10.0), abs=1e-5)
    assert np.abs(on_box[:, 1]).max() == pytest.approx(10 * math.tan(math.radians(5)), abs=1e-5)
    assert sweep.points.dtype == np.float32 and sweep.actor.dtype == np.int32
    assert sweep.point_counts.dtype == np.int32


def test_box_fully_behind_another_gets_no_points():
    # small low car 20 m ahead (|azimuth| <= 1.5 deg, top z = -0.5) behind the 3 m high box
    boxes = np.concatenate([BOX, [[20.0, 0.0, 2.0, 1.0, 0.0]]])
    sweep = cast_sweep(boxes, np.array([3.0, 1.5]), (0.0, 0.0, 0.0), CFG, seed=0)
    assert sweep.point_counts.tolist() == [44, 0]
    # the same car alone is seen: 3 columns (-1, 0, 1 deg: |y| = 19 tan 1 = 0.33 <= 0.5 m) x the
    # beams that meet its face x = 19 m, z in [-2, -0.5]: only -5 deg (z = -1.66); 0 deg passes
    # over its roof, -10 deg meets the ground at 2 / tan 10 = 11.3 m first
    alone = cast_sweep(boxes[1:], np.array([1.5]), (0.0, 0.0, 0.0), CFG, seed=0)
    assert alone.point_counts.tolist() == [3]


def test_ground_returns_at_h_over_tan_elevation():
    cfg = LidarConfig(num_beams=4, elevations_deg=(1.0, -0.5, -5.0, -30.0), num_azimuth=8,
                      max_range=120.0, mount_height=1.73)
    sweep = cast_sweep(np.zeros((0, 5)), np.zeros(0), (3.0, -7.0, 0.4), cfg, seed=0)
    # +1 deg never meets the ground; -0.5 deg meets it at 1.73 / tan 0.5 = 198 m > 120 m
    assert len(sweep.points) == 8 * 2
    assert sweep.actor.tolist() == [-1] * 16
    assert sweep.point_counts.shape == (0,)
    s = np.hypot(sweep.points[:, 0], sweep.points[:, 1])
    expected = [1.73 / math.tan(math.radians(5)), 1.73 / math.tan(math.radians(30))] * 8
    assert s == pytest.approx(expected, rel=1e-6)  # 19.774 m and 2.996 m
    assert sweep.points[:, 2] == pytest.approx(np.full(16, -1.73), abs=1e-6)


def test_pose_and_mounting_offset_move_the_sensor():
    # ego at (100, 50) facing north, sensor 1.5 m ahead of its centre: the box 12 m north of
    # the ego centre has its face 10 m north of the ego centre, 8.5 m ahead of the sensor
    cfg = CFG.replace(mount_x=1.5)
    box = np.array([[100.0, 62.0, 4.0, 2.0, math.pi / 2]])
    rng, hit = cast_ranges(box, BOX_H, (100.0, 50.0, math.pi / 2), cfg)
    assert rng[0, 2] == pytest.approx(8.5, abs=1e-9) and hit[0, 2] == 0
    assert rng[180, 2] == np.inf  # looking backwards: nothing at elevation 0


def test_point_counts_add_up_to_the_actor_points():
    boxes, heights = random_scene(40, seed=3, radius=60.0)
    cfg = CFG.replace(num_azimuth=720, dropout=0.2, range_noise_std=0.05)
    sweep = cast_sweep(boxes, heights, (0.0, 0.0, 0.0), cfg, seed=11, exclude=0)
    assert sweep.point_counts.shape == (41,)
    assert sweep.point_counts.sum() == np.count_nonzero(sweep.actor >= 0) > 0
    assert sweep.point_counts.tolist() == np.bincount(sweep.actor[sweep.actor >= 0],
                                                      minlength=41).tolist()
    assert sweep.point_counts[0] == 0  # the ego


def test_ego_box_is_never_hit_but_would_be_without_exclude():
    # the ego 4.5 x 1.8 x 1.5 m under a sensor 1.73 m up: its roof is 0.23 m below the sensor
    cfg = LidarConfig(num_beams=1, elevations_deg=(-24.8,), num_azimuth=4, mount_height=1.73)
    ego = np.array([[0.0, 0.0, 4.5, 1.8, 0.0]])
    rng, hit = cast_ranges(ego, np.array([1.5]), (0.0, 0.0, 0.0), cfg)
    assert rng[0, 0] == pytest.approx(0.23 / math.sin(math.radians(24.8)), abs=1e-9)  # 0.548 m
    assert hit[0, 0] == 0
    rng, hit = cast_ranges(ego, np.array([1.5]), (0.0, 0.0, 0.0), cfg, exclude=0)
    assert rng[0, 0] == pytest.approx(1.73 / math.sin(math.radians(24.8)), abs=1e-9)  # ground
    assert hit[:, 0].tolist() == [-1] * 4


def test_actor_overlapping_the_sensor_is_hit_from_inside_without_nans():
    # a 4 x 2 x 3 m box centred on the sensor: every ray leaves through its far side
    cfg = LidarConfig(num_beams=2, elevations_deg=(0.0, -24.8), num_azimuth=4, mount_height=1.73)
    box = np.array([[0.0, 0.0, 4.0, 2.0, 0.0]])
    rng, hit = cast_ranges(box, BOX_H, (0.0, 0.0, 0.0), cfg)
    assert np.all(np.isfinite(rng)) and np.all(hit == 0)
    assert rng[0, 0] == pytest.approx(2.0) and rng[1, 0] == pytest.approx(1.0)
    assert rng[0, 1] == pytest.approx(2.0 / math.cos(math.radians(24.8)))
    sweep = cast_sweep(box, BOX_H, (0.0, 0.0, 0.0), cfg.replace(range_noise_std=0.02), seed=1)
    assert np.all(np.isfinite(sweep.points)) and sweep.point_counts.tolist() == [8]


def test_zero_width_and_zero_size_boxes_give_no_nans():
    boxes = np.array([[10.0, 0.0, 4.0, 0.0, math.pi / 2],  # a 4 m wall across the ray, 0 thick
                      [0.0, 10.0, 0.0, 0.0, 0.3],  # a point
                      [0.0, -10.0, 4.0, 0.0, 0.0]])  # a wall seen edge-on
    rng, hit = cast_ranges(boxes, np.array([3.0, 3.0, 3.0]), (0.0, 0.0, 0.0), CFG)
    assert not np.any(np.isnan(rng))
    assert rng[0, 2] == pytest.approx(10.0) and hit[0, 2] == 0
    sweep = cast_sweep(boxes, np.array([3.0, 3.0, 0.0]), (0.0, 0.0, 0.0),
                       CFG.replace(range_noise_std=0.05, dropout=0.1), seed=2)
    assert np.all(np.isfinite(sweep.points))


def test_static_boxes_occlude_and_are_labelled_static():
    building = np.array([[8.0, 0.0, 2.0, 6.0, 0.0, 10.0]])  # 10 m high, face at x = 7 m
    sweep = cast_sweep(BOX, BOX_H, (0.0, 0.0, 0.0), CFG, seed=0, static_boxes=building)
    assert sweep.point_counts.tolist() == [0]
    # column 0: all six beams meet the face x = 7 m (z = 7 tan e from 1.23 down to -1.88 >= -2)
    front = sweep.points[:6]
    assert front[:, 0] == pytest.approx(np.full(6, 7.0), abs=1e-5)
    assert front[:, 1] == pytest.approx(np.zeros(6), abs=1e-6)
    assert sweep.actor[:6].tolist() == [-1] * 6


def test_same_seed_same_bytes_different_seed_different_noise():
    cfg = CFG.replace(num_azimuth=720, range_noise_std=0.05, dropout=0.1)
    boxes, heights = random_scene(20, seed=5, radius=50.0)
    a = cast_sweep(boxes, heights, (0.0, 0.0, 0.0), cfg, seed=7, exclude=0)
    b = cast_sweep(boxes, heights, (0.0, 0.0, 0.0), cfg, seed=7, exclude=0)
    c = cast_sweep(boxes, heights, (0.0, 0.0, 0.0), cfg, seed=8, exclude=0)
    assert a.points.tobytes() == b.points.tobytes() and a.actor.tobytes() == b.actor.tobytes()
    assert a.points.tobytes() != c.points.tobytes()


def test_noise_and_dropout_have_the_configured_statistics():
    cfg = LidarConfig(num_beams=1, elevations_deg=(-10.0,), num_azimuth=20000, mount_height=2.0,
                      range_noise_std=0.05, dropout=0.25)
    sweep = cast_sweep(np.zeros((0, 5)), np.zeros(0), (0.0, 0.0, 0.0), cfg, seed=0)
    assert len(sweep.points) / 20000 == pytest.approx(0.75, abs=0.01)
    err = np.linalg.norm(sweep.points.astype(np.float64), axis=1) - 2.0 / math.sin(
        math.radians(10))
    assert err.mean() == pytest.approx(0.0, abs=0.002)
    assert err.std() == pytest.approx(0.05, rel=0.03)


def test_threads_do_not_change_the_result():
    boxes, heights = random_scene(30, seed=9, radius=80.0)
    one = cast_ranges(boxes, heights, (0.0, 0.0, 0.0), CFG, exclude=0, threads=1)
    two = cast_ranges(boxes, heights, (0.0, 0.0, 0.0), CFG, exclude=0, threads=2)
    assert one[0].tobytes() == two[0].tobytes() and one[1].tobytes() == two[1].tobytes()


@pytest.mark.parametrize("kwargs, field", [
    (dict(heights=np.array([1.0, 2.0])), "heights"),
    (dict(boxes=np.array([[1.0, 0.0, -4.0, 2.0, 0.0]])), "boxes"),
    (dict(boxes=np.array([[np.nan, 0.0, 4.0, 2.0, 0.0]])), "boxes"),
    (dict(threads=-1), "threads"),
    (dict(exclude=1), "exclude"),  # one actor: only -1 or 0 make sense
])
def test_bad_scene_input_names_the_field(kwargs, field):
    args = dict(boxes=BOX, heights=BOX_H, sensor_pose=(0.0, 0.0, 0.0), cfg=CFG, seed=0) | kwargs
    with pytest.raises(ValueError, match=f"^{field}:"):
        cast_sweep(**args)


def _state(ego_index):
    from nmp_sumo.sim.state import Actors, WorldState

    f = lambda *v: np.array(v, dtype=np.float64)  # noqa: E731
    s = np.array(["ego", "car"], dtype=object)
    actors = Actors(ids=s, vtype=s, vclass=s, x=f(100.0, 100.0), y=f(50.0, 62.0),
                    heading=f(math.pi / 2, 0.0), length=f(4.5, 2.0), width=f(1.8, 4.0),
                    height=f(1.5, 3.0), speed=f(0, 0), accel=f(0, 0), yaw_rate=f(0, 0), lane=s)
    return WorldState(step=0, time=0.0, actors=actors, ego_index=ego_index)


def test_cast_world_state_puts_the_sensor_on_the_ego():
    from nmp_sumo.sensors.lidar.raycast import cast_world_state

    # the ego faces north; the box 12 m north spans world y in [60, 64] (its 4 m width): its face
    # is 10 m ahead.  Column 0: +10 deg passes over it (1.76 > 1 m), +5 deg is the first point.
    sweep = cast_world_state(_state(0), CFG, seed=0)
    assert sweep.point_counts[0] == 0 and sweep.point_counts[1] > 0
    assert sweep.points[0] == pytest.approx([10.0, 0.0, 10 * math.tan(math.radians(5))],
                                            abs=1e-5)
    assert sweep.actor[0] == 1
    with pytest.raises(ValueError, match="^state:"):
        cast_world_state(_state(-1), CFG, seed=0)
