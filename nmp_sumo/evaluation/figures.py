"""Figure-4-like pictures: map, LiDAR, detections with forecasts, plan, demonstration and the
low-cost region of every timestep's cost volume, each in its own colour, with a legend.

Layout: the BEV grid (row 0 = far front, so the ego drives *up*), magnified ``scale`` times,
and a legend panel on the right.  Colours (BGR): the plan red, the demonstration blue, detections
and their forecast centres cyan, the current sweep's LiDAR returns above the ground bin white,
the ego white; the low-cost region of timestep t -- the ``low_cost_fraction`` cheapest pixels of
``c_t`` -- in the t-th colour of a viridis-like ramp (legend: "0.5 s" ... "3.0 s").
"""

from __future__ import annotations

import cv2
import numpy as np

from nmp_sumo.config import GridConfig
from nmp_sumo.geometry import box_corners
from nmp_sumo.sensors.hdmap.channels import NUM_CHANNELS
from nmp_sumo.sensors.hdmap.viz import map_to_bgr

RED, BLUE, CYAN, WHITE = (40, 40, 235), (235, 120, 30), (230, 230, 0), (255, 255, 255)


def timestep_colours(n: int) -> list[tuple[int, int, int]]:
    """``n`` distinct BGR colours, early timesteps purple, late ones yellow (viridis)."""
    ramp = cv2.applyColorMap(np.linspace(0, 255, max(n, 2)).astype(np.uint8)[:, None],
                             cv2.COLORMAP_VIRIDIS)[:, 0]
    return [tuple(int(c) for c in ramp[i]) for i in range(n)]


def low_cost_masks(cost: np.ndarray, fraction: float = 0.02) -> np.ndarray:
    """``(T, H, W)`` -> ``(T, H, W)`` bool: the ``fraction`` cheapest pixels of each timestep."""
    c = np.asarray(cost, np.float64)
    q = np.quantile(c.reshape(len(c), -1), fraction, axis=1)
    return c <= q[:, None, None]


def _uv(xy: np.ndarray, grid: GridConfig, scale: int) -> np.ndarray:
    """Ego ``(..., 2)`` [m] -> image ``(u, v)`` float pixels of the magnified picture."""
    xy = np.asarray(xy, np.float64)
    return np.stack([(grid.y_max - xy[..., 1]) / grid.voxel * scale,
                     (grid.x_max - xy[..., 0]) / grid.voxel * scale], -1)


def _poly(img, pts_uv, colour, closed, thickness=1):
    p = np.round(pts_uv * 16).astype(np.int32)
    cv2.polylines(img, [p], closed, colour, thickness, cv2.LINE_AA, 4)


def figure4(inputs: np.ndarray, grid: GridConfig, num_sweeps: int, map_channels: int,
            plan_xy: np.ndarray, demo: np.ndarray, cost: np.ndarray | None,
            det_boxes: np.ndarray | None = None, plan_times=None, title: str = "",
            ego_size: tuple[float, float] = (4.5, 1.8), scale: int | None = None,
            low_cost_fraction: float = 0.02) -> np.ndarray:
    """The picture of one sample: ``inputs (Z*T' + M, H, W)`` (sample layout), the plan and the
    demonstration ``(T, 2)`` [m], the cost volume ``(T, H, W)`` (None: not drawn), detections with
    forecasts ``(D, T, 5)``.  Returns BGR ``uint8``."""
    h, w = grid.H, grid.W
    s = scale or max(2, int(720 // h))
    mp = np.asarray(inputs[inputs.shape[0] - map_channels:])
    if map_channels == NUM_CHANNELS:
        base = map_to_bgr(mp)
    else:  # not our map layout (synthetic data): its first channel in grey
        base = np.repeat(np.where(mp[0] > 0, 90, 24).astype(np.uint8)[..., None], 3, -1)
    img = base.astype(np.float32)
    t_n = 0 if cost is None else len(cost)
    colours = timestep_colours(max(t_n - 1, 1))
    if cost is not None:
        masks = low_cost_masks(cost, low_cost_fraction)
        for t in range(t_n - 1, 0, -1):  # t = 0 is the ego's own pose: not drawn
            m = masks[t]
            img[m] = 0.45 * img[m] + 0.55 * np.asarray(colours[t - 1], np.float32)
    # the current sweep (sweep 0) above its lowest height bin: the ground returns fall in bin 0
    # (the sensor sits ~1.7 m up and z_min is -2 m), and drawn they would cover the map
    occ = np.asarray(inputs[min(1, grid.Z - 1):grid.Z]).max(0) > 0
    img[occ] = 0.35 * img[occ] + 0.65 * np.asarray(WHITE, np.float32)
    img = cv2.resize(np.clip(img, 0, 255).astype(np.uint8), (w * s, h * s),
                     interpolation=cv2.INTER_NEAREST)
    ego = box_corners(np.array([[0.0, 0.0, ego_size[0], ego_size[1], 0.0]]))[0]
    cv2.fillPoly(img, [np.round(_uv(ego, grid, s) * 16).astype(np.int32)], WHITE, cv2.LINE_AA, 4)
    if det_boxes is not None and len(det_boxes):
        for d in np.asarray(det_boxes, np.float64):
            _poly(img, _uv(box_corners(d[:1])[0], grid, s), CYAN, True, 2)
            _poly(img, _uv(d[:, :2], grid, s), CYAN, False, 1)
            for p in _uv(d[1:, :2], grid, s):
                cv2.circle(img, tuple(int(v) for v in np.round(p)), 2, CYAN, -1, cv2.LINE_AA)
    for path, colour in ((demo, BLUE), (plan_xy, RED)):
        uv = _uv(np.asarray(path, np.float64), grid, s)
        _poly(img, uv, colour, False, 2)
        for p in uv[1:]:
            cv2.circle(img, tuple(int(v) for v in np.round(p)), 3, colour, -1, cv2.LINE_AA)
    # legend panel
    panel = np.full((img.shape[0], 150, 3), 32, np.uint8)
    y = 22
    font = cv2.FONT_HERSHEY_SIMPLEX
    entries = [("plan", RED), ("demonstration", BLUE), ("detections", CYAN), ("LiDAR", WHITE)]
    if cost is not None:
        times = plan_times or [None] * t_n
        entries += [(f"low cost {times[t]:.1f} s" if times[t] is not None else f"low cost t={t}",
                     colours[t - 1]) for t in range(1, t_n)]
    for label, colour in entries:
        cv2.rectangle(panel, (8, y - 10), (22, y + 2), colour, -1)
        cv2.putText(panel, label, (28, y), font, 0.4, (230, 230, 230), 1, cv2.LINE_AA)
        y += 20
    out = np.concatenate([img, panel], 1)
    if title:
        bar = np.full((24, out.shape[1], 3), 16, np.uint8)
        cv2.putText(bar, title[:90], (6, 16), font, 0.45, (240, 240, 240), 1, cv2.LINE_AA)
        out = np.concatenate([bar, out], 0)
    return out


def tags(sample_inputs: np.ndarray, gt_boxes: np.ndarray, gt_valid: np.ndarray, demo: np.ndarray,
         map_channels: int, grid: GridConfig) -> set[str]:
    """What makes a sample worth a picture: ``red_light`` (a red signal lit within 30 m ahead in
    the ego's lane), ``queue`` (2+ vehicles ahead in the ego's lane within 30 m, at t = 0),
    ``left_turn`` (the demonstration ends > 4 m to the left, heading left)."""
    from nmp_sumo.sensors.hdmap import channels as ch

    out: set[str] = set()
    if map_channels == NUM_CHANNELS:
        red = np.asarray(sample_inputs[sample_inputs.shape[0] - map_channels + ch.TL_RED]) > 0
        r1 = int(np.clip((grid.x_max - 0.0) / grid.voxel, 0, grid.H))
        r0 = int(np.clip((grid.x_max - 30.0) / grid.voxel, 0, grid.H))
        c0 = int(np.clip((grid.y_max - 2.0) / grid.voxel, 0, grid.W))
        c1 = int(np.clip((grid.y_max + 2.0) / grid.voxel, 0, grid.W))
        if red[r0:r1, c0:c1].any():
            out.add("red_light")
    if len(gt_boxes):
        b = np.asarray(gt_boxes)[:, 0]
        ahead = np.asarray(gt_valid)[:, 0] & (b[:, 0] > 0) & (b[:, 0] < 30) & (np.abs(b[:, 1]) < 2.0)
        if ahead.sum() >= 2:
            out.add("queue")
    d = np.asarray(demo)
    if d[-1, 1] > 4.0 and d[-1, 1] > 0.3 * max(d[-1, 0], 1e-6):
        out.add("left_turn")
    return out
