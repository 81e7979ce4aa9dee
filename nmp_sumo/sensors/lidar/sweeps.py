"""The multi-sweep input of the paper (section 3.1): the last T' sweeps, corrected for ego motion
into the current ego frame, as one binary occupancy tensor.

Layout of the tensor (torch channels-first): ``(T' * Z, H, W)`` uint8 in {0, 1}; channel
``t * Z + z`` holds sweep ``t`` (``t = 0`` the OLDEST, ``t = T' - 1`` the current sweep) at height
bin ``z`` (``z = 0`` the lowest bin, ``[z_min, z_min + z_voxel)`` of the sensor frame).  Rows and
columns follow :func:`nmp_sumo.geometry.ego_to_pixel` (row 0 = far front, column 0 = far left);
row ``r`` covers ego x in ``(x_max - (r + 1) voxel, x_max - r voxel]``, and likewise for columns.
The grid's z is in the sensor frame, which stays at ``mount_height`` above the flat ground, so
the motion correction is planar: a rigid 2D transform of x, y per sweep.
"""

from __future__ import annotations

from collections import deque
from typing import Sequence

import numpy as np
from numba import njit

from nmp_sumo.config import GridConfig, TimeConfig
from nmp_sumo.sensors.lidar.sensor import LidarConfig


def sensor_to_ego_transform(sensor_pose, current_pose, cfg: LidarConfig) -> tuple[np.ndarray,
                                                                                  np.ndarray]:
    """Rigid 2D map from the sensor frame of the ego at ``sensor_pose`` to the current ego frame.

    Poses are ego box-centre poses ``(x, y, heading)`` in the world [m, rad].  Returns ``R (2, 2)``
    and ``t (2,)`` with ``xy_current_ego = R @ xy_sensor + t``.
    """
    x0, y0, h0 = (float(v) for v in sensor_pose)
    x1, y1, h1 = (float(v) for v in current_pose)
    sxy = cfg.sensor_xy((x0, y0, h0))  # sensor origin in the world
    c1, s1 = np.cos(h1), np.sin(h1)
    dh = h0 - h1
    rot = np.array([[np.cos(dh), -np.sin(dh)], [np.sin(dh), np.cos(dh)]])
    d = sxy - np.array([x1, y1])
    t = np.array([c1 * d[0] + s1 * d[1], -s1 * d[0] + c1 * d[1]])
    return rot, t


def points_in_ego_frame(points: np.ndarray, cfg: LidarConfig) -> np.ndarray:
    """Sensor-frame points ``(P, 3)`` -> x, y in the ego frame (mounting offset added), z kept in
    the sensor frame (the grid's z convention); float32."""
    out = np.array(points, dtype=np.float32).reshape(-1, 3)
    out[:, 0] += np.float32(cfg.mount_x)
    out[:, 1] += np.float32(cfg.mount_y)
    return out


@njit(cache=True)
def _scatter(out, pts, rot, t, ch0, nz, x_max, y_max, z_min, voxel, z_voxel):
    """Mark the voxels of ``pts (P, 3)`` (sensor frame; x, y mapped by ``rot``, ``t`` into the
    current ego frame) in channels ``ch0 .. ch0 + nz - 1`` of ``out (C, H, W)``."""
    h = out.shape[1]
    w = out.shape[2]
    for p in range(pts.shape[0]):
        sx = np.float64(pts[p, 0])
        sy = np.float64(pts[p, 1])
        x = rot[0, 0] * sx + rot[0, 1] * sy + t[0]
        y = rot[1, 0] * sx + rot[1, 1] * sy + t[1]
        fr = (x_max - x) / voxel
        fc = (y_max - y) / voxel
        fz = (np.float64(pts[p, 2]) - z_min) / z_voxel
        if not (fr >= 0.0 and fc >= 0.0 and fz >= 0.0):  # also rejects NaN
            continue
        r = int(fr)
        c = int(fc)
        z = int(fz)
        if r < h and c < w and z < nz:
            out[ch0 + z, r, c] = 1


def voxelize(sweeps: Sequence[tuple[np.ndarray, tuple[float, float, float]]], current_pose,
             grid: GridConfig, cfg: LidarConfig,
             num_sweeps: int = TimeConfig.num_sweeps) -> np.ndarray:
    """The binary occupancy input ``(num_sweeps * Z, H, W)`` uint8 (layout: module docstring).

    Args:
        sweeps: ``(points, pose)`` pairs, OLDEST FIRST, the current sweep last: ``points (P, 3)``
            in that sweep's sensor frame [m], ``pose`` the ego box-centre pose ``(x, y, heading)``
            in the world when it was taken.  Fewer than ``num_sweeps`` (the start of an episode):
            they fill the last channels and the older channels stay empty.
        current_pose: the ego box-centre pose now; every sweep is mapped into this ego frame.
        grid: extents and voxel sizes (z in the sensor frame).
        cfg: the sensor (its mounting offset places the sensor on the ego).
        num_sweeps: T' (pass ``preset.time.num_sweeps``; the paper's 10 by default).
    """
    if num_sweeps < 1:
        raise ValueError(f"num_sweeps: must be >= 1, got {num_sweeps}")
    if len(sweeps) > num_sweeps:
        raise ValueError(f"sweeps: {len(sweeps)} sweeps given, num_sweeps is {num_sweeps}")
    nz = grid.Z
    out = np.zeros((num_sweeps * nz, grid.H, grid.W), dtype=np.uint8)
    first = num_sweeps - len(sweeps)
    for k, (points, pose) in enumerate(sweeps):  # over <= T' sweeps, never over points
        pts = np.asarray(points)
        if pts.ndim != 2 or pts.shape[1] != 3:
            raise ValueError(f"sweeps: points of sweep {k} have shape {pts.shape}, expected (P, 3)")
        rot, t = sensor_to_ego_transform(pose, current_pose, cfg)
        _scatter(out, np.ascontiguousarray(pts, dtype=np.float32), rot, t, (first + k) * nz, nz,
                 grid.x_max, grid.y_max, grid.z_min, grid.voxel, grid.z_voxel)
    return out


class SweepBuffer:
    """The last ``num_sweeps`` sweeps of an episode with the ego pose of each.

    ``push`` one sweep per LiDAR period; ``occupancy`` gives the input tensor for the newest.
    """

    def __init__(self, num_sweeps: int, cfg: LidarConfig):
        if num_sweeps < 1:
            raise ValueError(f"num_sweeps: must be >= 1, got {num_sweeps}")
        self.num_sweeps = num_sweeps
        self.cfg = cfg
        self._items: deque = deque(maxlen=num_sweeps)

    def __len__(self) -> int:
        return len(self._items)

    def clear(self) -> None:
        """Forget every sweep (a new episode)."""
        self._items.clear()

    def push(self, points: np.ndarray, ego_pose) -> None:
        """Add the newest sweep: ``points (P, 3)`` sensor frame, ``ego_pose (x, y, heading)``."""
        self._items.append((np.asarray(points, dtype=np.float32),
                            tuple(float(v) for v in ego_pose)))

    def occupancy(self, grid: GridConfig) -> np.ndarray:
        """``(num_sweeps * Z, H, W)`` uint8 in the ego frame of the newest sweep."""
        if not self._items:
            return np.zeros((self.num_sweeps * grid.Z, grid.H, grid.W), dtype=np.uint8)
        return voxelize(list(self._items), self._items[-1][1], grid, self.cfg, self.num_sweeps)
