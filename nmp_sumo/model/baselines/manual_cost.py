"""Plan w/ Manual Cost (paper section 4.1): the NMP sampler on a hand-made cost volume.

"We rasterize all possible roads the SDV can take going forward and set it to a low cost of 0;
all detected objects' bounding boxes define area of a high cost set to 255; cost of any other
area is set to a default value 100."

- Roads going forward: the map raster's ``ROUTE`` channel (the lanes of the ego's route ahead
  from which it goes on, through the junction lanes connecting them); when a frame has no route lit, the ``DRIVABLE``
  channel instead (:func:`road_mask`).
- Detected boxes: the model's own detections (:func:`nmp_sumo.model.decode.decode_detections`
  above ``score_threshold``), each filled at timestep ``t`` with its *forecast* box at ``t`` -- so
  the cost volume is time-dependent like the learned one.  Boxes take precedence over roads.
- Then exactly the NMP's planner: :func:`nmp_sumo.model.sampler.plan` (same candidates, same bilinear
  indexing of the waypoint centre, argmin of the sum over t).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from nmp_sumo.config import GridConfig, TimeConfig
from nmp_sumo.geometry import box_corners, ego_to_pixel
from nmp_sumo.sensors.hdmap import channels as ch
from nmp_sumo.model.sampler import Plan, SamplerConfig, plan


@dataclass(frozen=True)
class ManualCostConfig:
    """The hand-made costs (the paper's values) and which detections count."""

    road_cost: float = 0.0
    object_cost: float = 255.0
    default_cost: float = 100.0
    score_threshold: float = 0.5  # detections at least this probable are obstacles

    def __post_init__(self) -> None:
        if not 0 <= self.score_threshold <= 1:
            raise ValueError(f"score_threshold: must be in [0, 1], got {self.score_threshold}")


def road_mask(map_raster: np.ndarray) -> np.ndarray:
    """``(M, H, W)`` map channels (:mod:`nmp_sumo.sensors.hdmap.channels`) -> ``(H, W)`` bool: the
    route ahead, or the drivable area when no route pixel is lit (or the raster has no route
    channel, e.g. the 2-channel synthetic maps)."""
    m = np.asarray(map_raster)
    if m.ndim != 3:
        raise ValueError(f"map_raster: expected (M, H, W), got {m.shape}")
    if m.shape[0] > ch.ROUTE and (m[ch.ROUTE] > 0).any():
        return m[ch.ROUTE] > 0
    return m[ch.DRIVABLE] > 0


def fill_boxes(mask: np.ndarray, boxes: np.ndarray, grid: GridConfig) -> np.ndarray:
    """A copy of the ``(H, W)`` bool image with every pixel whose centre lies in one of the boxes
    ``(D, 5)`` (ego frame, boundary included) set to True."""
    out = np.array(mask, bool)
    h, w = out.shape
    for b in np.asarray(boxes, np.float64).reshape(-1, 5):
        rc = ego_to_pixel(box_corners(b[None])[0], grid)  # continuous (row, col)
        r0, r1 = max(0, int(np.floor(rc[:, 0].min()))), min(h, int(np.ceil(rc[:, 0].max())) + 1)
        c0, c1 = max(0, int(np.floor(rc[:, 1].min()))), min(w, int(np.ceil(rc[:, 1].max())) + 1)
        if r0 >= r1 or c0 >= c1:
            continue
        rr, cc = np.meshgrid(np.arange(r0, r1) + 0.5, np.arange(c0, c1) + 0.5, indexing="ij")
        x = grid.x_max - rr * grid.voxel - b[0]
        y = grid.y_max - cc * grid.voxel - b[1]
        ca, sa = np.cos(b[4]), np.sin(b[4])
        lx, ly = ca * x + sa * y, -sa * x + ca * y
        eps = 1e-9
        out[r0:r1, c0:c1] |= (np.abs(lx) <= 0.5 * b[2] + eps) & (np.abs(ly) <= 0.5 * b[3] + eps)
    return out


def manual_cost_volume(road: np.ndarray, det_boxes: np.ndarray, grid: GridConfig,
                       cfg: ManualCostConfig = ManualCostConfig()) -> np.ndarray:
    """``(T, H, W)`` float32: ``road_cost`` on ``road (H, W)``, ``object_cost`` inside the boxes
    ``(D, T, 5)`` at each t, ``default_cost`` elsewhere."""
    det_boxes = np.asarray(det_boxes, np.float64)
    if det_boxes.ndim != 3 or det_boxes.shape[-1] != 5:
        raise ValueError("det_boxes: expected (D, T, 5); pass np.zeros((0, T, 5)) for none")
    t = det_boxes.shape[1]
    base = np.where(road, cfg.road_cost, cfg.default_cost).astype(np.float32)
    out = np.repeat(base[None], t, 0)
    for k in range(t):
        out[k][fill_boxes(np.zeros(road.shape, bool), det_boxes[:, k], grid)] = cfg.object_cost
    return out


def plan_manual(road: np.ndarray, det_boxes: np.ndarray, det_scores: np.ndarray,
                init_speed: float, init_curvature: float, grid: GridConfig, time: TimeConfig,
                num_samples: int = 10_000, seed: int = 0,
                cfg: ManualCostConfig = ManualCostConfig(),
                extra_cost=None, sampler: SamplerConfig = SamplerConfig()) -> tuple[Plan, np.ndarray]:
    """The Manual-cost plan and its cost volume ``(T, H, W)``: detections ``(D, T, 5)`` with
    scores ``(D,)``; the candidates are the NMP sampler's (``sampler``) for the same seed
    (``extra_cost``: as :func:`nmp_sumo.model.sampler.plan`'s)."""
    det_boxes = np.asarray(det_boxes, np.float64).reshape(-1, time.num_plan_steps, 5)
    keep = np.asarray(det_scores).reshape(-1) >= cfg.score_threshold
    cost = manual_cost_volume(road, det_boxes[keep], grid, cfg)
    return plan(torch.from_numpy(cost), init_speed, init_curvature, grid, time, num_samples,
                seed, sampler, extra_cost=extra_cost), cost
