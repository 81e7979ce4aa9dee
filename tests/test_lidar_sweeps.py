"""Multi-sweep occupancy: voxel indices, channel layout, ego-motion compensation."""

import math

import numpy as np
import pytest

from nmp_sumo.config import GridConfig, get_preset
from nmp_sumo.sensors.lidar.raycast import cast_sweep
from nmp_sumo.sensors.lidar.sensor import HDL64, LidarConfig
from nmp_sumo.sensors.lidar.sweeps import (SweepBuffer, points_in_ego_frame, sensor_to_ego_transform,
                                   voxelize)

# 8 x 4 cells of 1 m over x in [-4, 4], y in [-2, 2]; 4 z bins of 1 m over [-2, 2]
SMALL = GridConfig(x_min=-4.0, x_max=4.0, y_min=-2.0, y_max=2.0, z_min=-2.0, z_max=2.0,
                   voxel=1.0, z_voxel=1.0)
FLAT = LidarConfig()  # mounted over the ego box centre
HERE = (0.0, 0.0, 0.0)


def occupied(grid_tensor):
    return sorted(map(tuple, np.argwhere(grid_tensor).tolist()))


def test_voxel_index_of_a_point_and_the_channel_layout():
    pts = np.array([[0.5, 1.5, -1.5]], dtype=np.float32)
    out = voxelize([(pts, HERE), (pts, HERE)], HERE, SMALL, FLAT, num_sweeps=3)
    assert out.shape == (3 * 4, 8, 4) and out.dtype == np.uint8
    # row (4 - 0.5) / 1 -> 3, column (2 - 1.5) / 1 -> 0, z bin (-1.5 + 2) / 1 -> 0; the two
    # sweeps given are the newest two: t = 1, 2 -> channels 4 and 8; t = 0 stays empty
    assert occupied(out) == [(4, 3, 0), (8, 3, 0)]


def test_cell_edges_follow_ego_to_pixel():
    pts = np.array([[4.0, 2.0, 0.0],  # x = x_max, y = y_max: row 0, column 0 (included)
                    [-4.0, 0.0, 0.0],  # x = x_min: outside
                    [0.0, -2.0, 0.0],  # y = y_min: outside
                    [0.0, 0.0, 2.0],  # z = z_max: outside
                    [1.0, 1.0, 10.0], [np.nan, 0.0, 0.0], [50.0, 0.0, 0.0]], dtype=np.float32)
    out = voxelize([(pts, HERE)], HERE, SMALL, FLAT, num_sweeps=1)
    assert occupied(out) == [(2, 0, 0)]


def test_an_older_sweep_is_moved_into_the_current_ego_frame():
    # taken 1 m behind: sensor x = 2.5 is x = 1.5 now -> row floor(4 - 1.5) = 2
    pts = np.array([[2.5, 0.5, 0.5]], dtype=np.float32)
    out = voxelize([(pts, (-1.0, 0.0, 0.0))], HERE, SMALL, FLAT, num_sweeps=1)
    assert occupied(out) == [(2, 2, 1)]
    # taken facing north: its x = 1 m ahead is y = 1 m left now -> row 4, column 1
    out = voxelize([(np.array([[1.0, 0.0, 0.5]], np.float32), (0.0, 0.0, math.pi / 2))], HERE,
                   SMALL, FLAT, num_sweeps=1)
    assert occupied(out) == [(2, 4, 1)]
    # a sensor mounted 1 m ahead of the ego centre: sensor x = 0.5 is ego x = 1.5
    out = voxelize([(np.array([[0.5, 0.5, 0.5]], np.float32), HERE)], HERE, SMALL,
                   FLAT.replace(mount_x=1.0), num_sweeps=1)
    assert occupied(out) == [(2, 2, 1)]
    rot, t = sensor_to_ego_transform((5.0, 5.0, 0.3), (5.0, 5.0, 0.3), FLAT)
    assert rot == pytest.approx(np.eye(2)) and t == pytest.approx([0.0, 0.0])


def test_points_in_ego_frame_add_the_mounting_offset_only_in_xy():
    pts = np.array([[1.0, 2.0, -1.0]], np.float32)
    out = points_in_ego_frame(pts, FLAT.replace(mount_x=1.5, mount_y=-0.5))
    assert out.tolist() == [[2.5, 1.5, -1.0]] and pts.tolist() == [[1.0, 2.0, -1.0]]


def _static_box_sweeps(poses, cfg):
    """Sweeps of the points on a static box at (30.1, 4.1), 4 x 2 x 1.6 m, from each pose."""
    boxes = np.array([[0.0, 0.0, 4.5, 1.8, 0.0], [30.1, 4.1, 4.0, 2.0, 0.0]])
    heights = np.array([1.5, 1.6])
    out = []
    for k, pose in enumerate(poses):
        boxes[0, [0, 1, 4]] = pose  # the ego drives; the box stays
        sweep = cast_sweep(boxes, heights, pose, cfg, seed=k, exclude=0)
        assert sweep.point_counts[1] > 50
        out.append((sweep.points[sweep.actor == 1], pose))
    return out


# The box in the final ego frame (9, 0, 0): x in [19.1, 23.1], y in [3.1, 5.1] -> rows
# floor((70.4 - x) / 0.2) = 236..256, columns floor((40 - y) / 0.2) = 174..184.  The sensor sees
# its front face (row 256, columns 174..184) and its right side (column 184, rows 236..256).
FRONT = {(256, c) for c in range(174, 185)}
VISIBLE_FACES = FRONT | {(r, 184) for r in range(236, 257)}


@pytest.mark.parametrize("cfg, poses", [
    (HDL64.replace(range_noise_std=0.0), [(float(t), 0.0, 0.0) for t in range(10)]),
    # a swerving ego, its sensor 1.2 m ahead of its centre
    (HDL64.replace(range_noise_std=0.0, mount_x=1.2),
     [(float(t), 0.2 * (9 - t), 0.03 * (9 - t)) for t in range(10)]),
])
def test_ego_motion_compensation_keeps_a_static_box_in_the_same_voxels(cfg, poses):
    grid = get_preset("paper").grid
    sweeps = _static_box_sweeps(poses, cfg)
    out = voxelize(sweeps, poses[-1], grid, cfg, num_sweeps=10).reshape(10, grid.Z, grid.H,
                                                                           grid.W)
    assert len(VISIBLE_FACES) == 31
    for t in range(10):
        cells = {tuple(rc) for rc in np.argwhere(out[t].any(axis=0)).tolist()}
        assert FRONT <= cells <= VISIBLE_FACES, f"sweep {t}"
        # the box spans z in [-1.73, -0.13] m of the sensor frame: bins 1..9 of [-2, 3.4]
        zs = np.flatnonzero(out[t].any(axis=(1, 2)))
        assert zs.min() >= 1 and zs.max() <= 9


def test_without_compensation_the_box_smears_over_rows():
    # the regression this guards: sweeps voxelized in their own frame, not the current one
    poses = [(float(t), 0.0, 0.0) for t in range(10)]
    cfg = HDL64.replace(range_noise_std=0.0)
    grid = get_preset("paper").grid
    sweeps = _static_box_sweeps(poses, cfg)
    rows = set()
    for t, (pts, pose) in enumerate(sweeps):
        own = voxelize([(pts, pose)], pose, grid, cfg, num_sweeps=1)
        rows.add(int(np.argwhere(own.any(axis=0))[:, 0].max()))  # the front face's row
    assert rows == {211 + 5 * t for t in range(10)}  # floor((70.4 - (28.1 - t)) / 0.2)


def test_paper_grid_shape_and_empty_start():
    grid = get_preset("paper").grid
    out = voxelize([], HERE, grid, FLAT)
    assert out.shape == (270, 704, 400) and not out.any()


def test_sweep_buffer_keeps_the_last_sweeps():
    buf = SweepBuffer(3, FLAT)
    assert buf.occupancy(SMALL).shape == (12, 8, 4) and not buf.occupancy(SMALL).any()
    for k in range(5):  # sweep k has one point at x = 3.5 - k: row k; y 0.5: col 1; z 0.5: bin 2
        buf.push(np.array([[3.5 - k, 0.5, 0.5]], np.float32), HERE)
    assert len(buf) == 3
    # sweeps 2, 3, 4 remain as t = 0, 1, 2: channels 0*4 + 2, 1*4 + 2, 2*4 + 2
    assert occupied(buf.occupancy(SMALL)) == [(2, 2, 1), (6, 3, 1), (10, 4, 1)]
    buf.clear()
    assert len(buf) == 0


def test_bad_sweeps_name_the_field():
    pts = np.zeros((1, 3), np.float32)
    with pytest.raises(ValueError, match="^sweeps:"):
        voxelize([(pts, HERE)] * 4, HERE, SMALL, FLAT, num_sweeps=3)
    with pytest.raises(ValueError, match="^sweeps:"):
        voxelize([(np.zeros((1, 2)), HERE)], HERE, SMALL, FLAT, num_sweeps=3)
    with pytest.raises(ValueError, match="^num_sweeps:"):
        voxelize([], HERE, SMALL, FLAT, num_sweeps=0)
