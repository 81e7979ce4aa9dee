"""The brute-force reference for the raycaster: Open3D's ``RaycastingScene`` (Embree).

The same boxes are triangulated (12 triangles each) and a ground square of two triangles is
added; every ray of the sweep is cast through Embree's BVH.  The scene is built in the sensor
frame (origin at the LiDAR) so that float32 stays accurate to micrometres whatever the world
coordinates are.  Used by the agreement test and by ``nmp-sumo bench lidar``; Open3D is a
test/bench extra (``open3d-cpu``), imported only when a function here is called.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nmp_sumo.sensors.lidar.sensor import LidarConfig

# the 12 triangles of a box from its 8 corners: bottom 0-3, top 4-7 (counter-clockwise)
_BOX_TRIANGLES = np.array([
    [0, 2, 1], [0, 3, 2],  # bottom
    [4, 5, 6], [4, 6, 7],  # top
    [0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5],
    [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7],  # sides
], dtype=np.uint32)


def box_mesh(boxes: np.ndarray, heights: np.ndarray, origin_xyz=(0.0, 0.0, 0.0),
             frame_heading: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate boxes standing on ``z = 0``.

    ``boxes (N, 5)`` world ``[x, y, l, w, heading]``, ``heights (N,)``; the mesh is expressed in
    the frame at ``origin_xyz`` rotated by ``frame_heading`` [rad].  Returns vertices
    ``(8N, 3)`` float32 and triangles ``(12N, 3)`` uint32.
    """
    b = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    h = np.asarray(heights, dtype=np.float64).reshape(-1)
    n = len(b)
    c, s = np.cos(b[:, 4]), np.sin(b[:, 4])
    sx = np.array([1, -1, -1, 1], dtype=np.float64)
    sy = np.array([1, 1, -1, -1], dtype=np.float64)
    lx = sx[None] * 0.5 * b[:, 2:3]
    ly = sy[None] * 0.5 * b[:, 3:4]
    wx = b[:, 0:1] + c[:, None] * lx - s[:, None] * ly - origin_xyz[0]
    wy = b[:, 1:2] + s[:, None] * lx + c[:, None] * ly - origin_xyz[1]
    fc, fs = np.cos(frame_heading), np.sin(frame_heading)
    x = fc * wx + fs * wy
    y = -fs * wx + fc * wy
    z0 = np.zeros((n, 4)) - origin_xyz[2]
    z1 = np.repeat(h[:, None], 4, axis=1) - origin_xyz[2]
    v = np.concatenate([np.stack([x, y, z0], -1), np.stack([x, y, z1], -1)], axis=1)  # (N,8,3)
    tri = (_BOX_TRIANGLES[None] + (8 * np.arange(n, dtype=np.uint32))[:, None, None])
    return v.reshape(-1, 3).astype(np.float32), tri.reshape(-1, 3).astype(np.uint32)


class ReferenceScene:
    """An Open3D ``RaycastingScene`` of the boxes (minus ``exclude``) and the ground, in the sensor
    frame of the ego pose ``sensor_pose``; geometry id 0 is the ground, ``1 + k`` the k-th box."""

    def __init__(self, boxes, heights, sensor_pose, cfg: LidarConfig, exclude: int = -1,
                 ground_half_size: float = 1.0e4):
        import open3d as o3d  # test/bench extra

        boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
        heights = np.asarray(heights, dtype=np.float64).reshape(-1)
        keep = np.ones(len(boxes), dtype=bool)
        if 0 <= exclude < len(boxes):
            keep[exclude] = False
        self.box_index = np.flatnonzero(keep)  # scene box -> actor index
        self.cfg = cfg
        sxy = cfg.sensor_xy(sensor_pose)
        origin = (sxy[0], sxy[1], cfg.mount_height)
        self.scene = o3d.t.geometry.RaycastingScene()
        g = ground_half_size
        gv = np.array([[-g, -g, 0], [g, -g, 0], [g, g, 0], [-g, g, 0]], dtype=np.float32)
        gv[:, 2] = -cfg.mount_height
        gt = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32)
        self.scene.add_triangles(o3d.core.Tensor(gv), o3d.core.Tensor(gt))
        if len(self.box_index):
            v, t = box_mesh(boxes[keep], heights[keep], origin, float(sensor_pose[2]))
            self.scene.add_triangles(o3d.core.Tensor(v), o3d.core.Tensor(t))
        self.rays = self.ray_tensor(cfg)

    @staticmethod
    def ray_tensor(cfg: LidarConfig):
        """``(num_azimuth, num_beams, 6)`` Open3D rays from the sensor origin."""
        import open3d as o3d

        d = cfg.ray_directions().astype(np.float32)
        rays = np.concatenate([np.zeros_like(d), d], axis=-1)
        return o3d.core.Tensor(np.ascontiguousarray(rays))

    def cast(self, nthreads: int = 0) -> dict:
        """Open3D's raw answer (``t_hit``, ``geometry_ids``, ...) for every ray of the sweep."""
        return self.scene.cast_rays(self.rays, nthreads=nthreads)

    def ranges(self, nthreads: int = 0) -> np.ndarray:
        """``(num_azimuth, num_beams)`` first-hit range [m] (``inf``: none within max_range)."""
        t = self.cast(nthreads)["t_hit"].numpy().astype(np.float64)
        t[~(t <= self.cfg.max_range)] = np.inf
        return t


@dataclass(frozen=True)
class Agreement:
    """How two sweeps of per-ray ranges compare (fractions of all rays unless said)."""

    agreement: float  # rays where both miss, or both hit within tol
    hit_agreement: float  # rays where both hit or both miss
    within_tol: float  # of the rays both hit, the fraction within tol
    max_error: float  # [m] worst range difference among the rays both hit within tol
    median_error: float  # [m] median range difference among the rays both hit


def agreement(ours: np.ndarray, ref: np.ndarray, tol: float = 0.01) -> Agreement:
    """Compare per-ray ranges ``ours`` and ``ref`` (same shape, ``inf`` = no return) [m]."""
    ours = np.asarray(ours, dtype=np.float64)
    ref = np.asarray(ref, dtype=np.float64)
    hit_o, hit_r = np.isfinite(ours), np.isfinite(ref)
    both = hit_o & hit_r
    err = np.abs(ours[both] - ref[both])
    close = err <= tol
    n = max(ours.size, 1)
    return Agreement(
        agreement=float(((~hit_o & ~hit_r).sum() + close.sum()) / n),
        hit_agreement=float((hit_o == hit_r).mean()) if ours.size else 1.0,
        within_tol=float(close.mean()) if err.size else 1.0,
        max_error=float(err[close].max()) if close.any() else 0.0,
        median_error=float(np.median(err)) if err.size else 0.0,
    )
