"""``--video``: an MP4 (OpenCV) of one closed-loop episode seen from above, ego-centred.

Each frame (one per simulation step after the ego's insertion, 10 fps = real time): the map raster
(:func:`nmp_sumo.sensors.hdmap.viz.map_to_bgr`, with the live signal states and the ego's route), the
LiDAR sweep of that step (points, coloured by height), every vehicle's box (the ego white), the
latest plan (yellow; red when it was the brake-to-stop fallback) and, for cost-volume planners
(``PlannedTrajectory.cost_volume`` set), the low-cost regions of each planned timestep (the
lowest ``low_cost_fraction`` of the cells of ``c_t``, shaded from green at t = 0 to blue at the
horizon).  Row 0 of the image is the far front, as in the BEV convention of :mod:`nmp_sumo.config`.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import cv2
import numpy as np

from nmp_sumo.config import GridConfig
from nmp_sumo.geometry import box_corners, boxes_world_to_ego, ego_to_pixel, world_to_ego
from nmp_sumo.sensors.hdmap.raster import MapRasterizer
from nmp_sumo.sensors.hdmap.vector import VectorMap
from nmp_sumo.sensors.hdmap.viz import map_to_bgr
from nmp_sumo.sensors.lidar.raycast import cast_sweep
from nmp_sumo.sensors.lidar.sensor import HDL64, LidarConfig
from nmp_sumo.sensors.lidar.sweeps import points_in_ego_frame
from nmp_sumo.planning.base import PlannedTrajectory
from nmp_sumo.sim.state import WorldState

VIDEO_GRID = GridConfig(x_min=-24.0, x_max=56.0, y_min=-28.0, y_max=28.0, voxel=0.2)  # 400 x 280 px


class BEVVideo:
    """Collects frames; :meth:`write` encodes them (``mp4v``) atomically."""

    def __init__(self, vm: VectorMap, grid: GridConfig = VIDEO_GRID, lidar: LidarConfig | None = None,
                 low_cost_fraction: float = 0.05, model_grid: GridConfig | None = None) -> None:
        self.vm = vm
        self.grid = grid
        self.raster = MapRasterizer(vm, grid)
        self.lidar = lidar or HDL64.replace(num_beams=32, num_azimuth=720, max_range=60.0)
        self.low_cost_fraction = low_cost_fraction
        self.model_grid = model_grid
        self.frames: list[np.ndarray] = []
        self._plan: PlannedTrajectory | None = None
        self._plan_time = 0.0

    def on_plan(self, st: WorldState, plan: PlannedTrajectory) -> None:
        self._plan, self._plan_time = plan, st.time

    def on_step(self, st: WorldState) -> None:
        if st.ego is None:
            return
        self.frames.append(self.frame(st))

    def frame(self, st: WorldState) -> np.ndarray:
        e, a, g = st.ego, st.actors, self.grid
        exy = np.array([e.x, e.y])
        img = map_to_bgr(self.raster.render(exy, e.heading, st.signals, None, list(e.route_edges[e.route_index:])))
        img = np.ascontiguousarray(img)
        plan = self._plan
        if plan is not None and plan.cost_volume is not None and self.model_grid is not None:
            self._draw_low_cost(img, plan, exy, e.heading)
        sw = cast_sweep(a.boxes(), np.asarray(a.height, dtype=np.float64), (e.x, e.y, e.heading),
                        self.lidar, seed=st.step, exclude=st.ego_index)
        pts = points_in_ego_frame(sw.points, self.lidar)
        rc = np.floor(ego_to_pixel(pts[:, :2], g)).astype(np.int64)
        ok = (rc[:, 0] >= 0) & (rc[:, 0] < g.H) & (rc[:, 1] >= 0) & (rc[:, 1] < g.W)
        hit = sw.actor >= 0
        img[rc[ok & ~hit, 0], rc[ok & ~hit, 1]] = (90, 90, 90)  # ground returns, dim
        img[rc[ok & hit, 0], rc[ok & hit, 1]] = (0, 200, 255)  # returns on vehicles
        boxes = boxes_world_to_ego(a.boxes(), exy, e.heading)
        for k, corners in enumerate(box_corners(boxes)):
            rcs = ego_to_pixel(corners, g)
            poly = np.round(rcs[:, ::-1] * 16).astype(np.int32)
            if k == st.ego_index:
                cv2.fillPoly(img, [poly], (255, 255, 255), cv2.LINE_AA, 4)
            else:
                cv2.polylines(img, [poly], True, (80, 220, 80), 1, cv2.LINE_AA, 4)
        if plan is not None:
            xy = world_to_ego(np.asarray(plan.xy, dtype=np.float64), exy, e.heading)
            poly = np.round(ego_to_pixel(xy, g)[:, ::-1] * 16).astype(np.int32)
            colour = (60, 60, 255) if plan.fallback else (0, 230, 255)
            cv2.polylines(img, [poly], False, colour, 2, cv2.LINE_AA, 4)
            for p in poly:
                cv2.circle(img, (int(p[0]) >> 4, int(p[1]) >> 4), 2, colour, -1)
        cv2.putText(img, f"t={st.time:6.1f}s v={e.speed:4.1f}m/s", (4, 14), cv2.FONT_HERSHEY_SIMPLEX, 0.4,
                    (255, 255, 255), 1, cv2.LINE_AA)
        return img

    def _draw_low_cost(self, img: np.ndarray, plan: PlannedTrajectory, exy: np.ndarray, heading: float) -> None:
        """Shade each timestep's cheapest cells (cost volume in the ego frame *at planning time*;
        drawn in the current frame, which moved a little since)."""
        cv = np.asarray(plan.cost_volume, dtype=np.float64)
        mg, g = self.model_grid, self.grid
        T = len(cv)
        rows, cols = np.meshgrid(np.arange(mg.H) + 0.5, np.arange(mg.W) + 0.5, indexing="ij")
        ex = mg.x_max - rows * mg.voxel
        ey = mg.y_max - cols * mg.voxel
        for t in range(T):
            thr = np.quantile(cv[t], self.low_cost_fraction)
            m = cv[t] <= thr
            rc = np.floor(ego_to_pixel(np.stack([ex[m], ey[m]], -1), g)).astype(np.int64)
            ok = (rc[:, 0] >= 0) & (rc[:, 0] < g.H) & (rc[:, 1] >= 0) & (rc[:, 1] < g.W)
            f = t / max(T - 1, 1)
            colour = np.array([255 * f, 200 * (1 - f), 0], dtype=np.float64)
            sel = img[rc[ok, 0], rc[ok, 1]].astype(np.float64)
            img[rc[ok, 0], rc[ok, 1]] = (0.5 * sel + 0.5 * colour).astype(np.uint8)

    def write(self, path: str | os.PathLike, fps: float = 10.0) -> Path:
        path = Path(path)
        if not self.frames:
            raise ValueError("video: no frames (the ego never appeared)")
        path.parent.mkdir(parents=True, exist_ok=True)
        h, w = self.frames[0].shape[:2]
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".mp4", dir=path.parent)
        os.close(fd)
        try:
            vw = cv2.VideoWriter(tmp, cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
            if not vw.isOpened():
                raise RuntimeError(f"{path}: OpenCV cannot open an mp4v writer")
            for f in self.frames:
                vw.write(f)
            vw.release()
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        return path


def record_episode(job, path: str | os.PathLike) -> Path:
    """Run ``job`` (:class:`nmp_sumo.closedloop.suites.Job`) in this process and write its MP4."""
    from nmp_sumo.closedloop.loop import run_closed_loop
    from nmp_sumo.closedloop.planners import make_planner
    from nmp_sumo.closedloop.suites import job_spec
    from nmp_sumo.sensors.hdmap.vector import load_vector_map

    spec = job_spec(job)
    vm = load_vector_map(spec.inputs.net)
    loaded = make_planner(job.planner, job.checkpoint, vm, job.commitment, job.guard)
    video = BEVVideo(vm, model_grid=loaded.preset.grid if loaded.preset is not None else None)
    run_closed_loop(spec, job.seed, loaded.planner, steps=job.steps, preset=loaded.preset,
                    on_step=video.on_step, on_plan=video.on_plan)
    return video.write(path)
