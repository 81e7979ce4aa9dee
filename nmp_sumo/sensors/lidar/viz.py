"""A BEV picture of a sweep, so a person can see that occlusion looks right.

Image convention: the BEV grid's (row 0 = far front, column 0 = far left), drawn at
``pixel_size`` metres per pixel; BGR uint8 for OpenCV.
"""

from __future__ import annotations

import os
import tempfile

import cv2
import numpy as np

from nmp_sumo.config import GridConfig
from nmp_sumo.geometry import box_corners

COLOUR_SEEN = (80, 220, 80)  # BGR: an actor box with at least one point
COLOUR_UNSEEN = (60, 60, 230)  # an actor box with no point (occluded / out of range)
COLOUR_BOX = (200, 200, 200)  # an actor box when no point counts are given
COLOUR_EGO = (255, 255, 255)


def _to_px(xy: np.ndarray, grid: GridConfig, pixel_size: float) -> np.ndarray:
    """Ego ``(..., 2)`` [m] -> image ``(..., 2)`` as OpenCV ``(u = column, v = row)`` floats."""
    xy = np.asarray(xy, dtype=np.float64)
    return np.stack([(grid.y_max - xy[..., 1]) / pixel_size,
                     (grid.x_max - xy[..., 0]) / pixel_size], axis=-1)


def draw_sweep_bev(points_ego: np.ndarray, boxes_ego: np.ndarray, grid: GridConfig,
                   point_counts: np.ndarray | None = None, pixel_size: float | None = None,
                   ego_size: tuple[float, float] | None = (4.5, 1.8)) -> np.ndarray:
    """Draw a sweep from above.

    Args:
        points_ego: ``(P, 3)`` points, x/y in the ego frame [m], z in the sensor frame [m]
            (coloured by z over the grid's z range, blue low -> red high).
        boxes_ego: ``(N, 5)`` actor boxes in the ego frame ``[x, y, l, w, heading]``.
        grid: the region drawn.
        point_counts: ``(N,)`` points per actor; boxes with points are green, without red.
        pixel_size: [m] per pixel; default ``min(voxel, 0.1)``.
        ego_size: ``(length, width)`` [m] of the ego box drawn at the origin; None: not drawn.

    Returns:
        ``(H_img, W_img, 3)`` uint8 BGR, ``H_img = (x_max - x_min) / pixel_size``.
    """
    ps = float(pixel_size) if pixel_size is not None else min(grid.voxel, 0.1)
    if not ps > 0:
        raise ValueError(f"pixel_size: must be > 0 [m], got {pixel_size}")
    h_img = int(round((grid.x_max - grid.x_min) / ps))
    w_img = int(round((grid.y_max - grid.y_min) / ps))
    img = np.zeros((h_img, w_img, 3), dtype=np.uint8)

    boxes = np.asarray(boxes_ego, dtype=np.float64).reshape(-1, 5)
    counts = None if point_counts is None else np.asarray(point_counts).reshape(-1)
    if counts is not None and len(counts) != len(boxes):
        raise ValueError(f"point_counts: {len(counts)} entries for {len(boxes)} boxes")
    shift = 4  # sub-pixel precision of the outlines
    for k, corners in enumerate(box_corners(boxes)):
        colour = COLOUR_BOX if counts is None else (COLOUR_SEEN if counts[k] > 0
                                                    else COLOUR_UNSEEN)
        poly = np.round(_to_px(corners, grid, ps) * (1 << shift)).astype(np.int32)
        cv2.polylines(img, [poly], True, colour, 1, cv2.LINE_AA, shift)
    # points over the outlines, so that the returns on a box face stay visible
    pts = np.asarray(points_ego, dtype=np.float64).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    uv = np.floor(_to_px(pts[:, :2], grid, ps)).astype(np.int64)
    ok = (uv[:, 0] >= 0) & (uv[:, 0] < w_img) & (uv[:, 1] >= 0) & (uv[:, 1] < h_img)
    z = np.clip((pts[ok, 2] - grid.z_min) / (grid.z_max - grid.z_min), 0.0, 1.0)
    lut = cv2.applyColorMap(np.arange(256, dtype=np.uint8)[:, None], cv2.COLORMAP_JET)[:, 0]
    img[uv[ok, 1], uv[ok, 0]] = lut[(z * 255).astype(np.int64)]

    if ego_size is not None:
        ego = box_corners(np.array([[0.0, 0.0, ego_size[0], ego_size[1], 0.0]]))[0]
        poly = np.round(_to_px(ego, grid, ps) * (1 << shift)).astype(np.int32)
        cv2.fillPoly(img, [poly], COLOUR_EGO, cv2.LINE_AA, shift)
    return img


def save_png(path: str | os.PathLike, img: np.ndarray) -> None:
    """Write ``img`` as a PNG atomically (a temporary file beside it, then ``os.replace``)."""
    path = os.fspath(path)
    ok, buf = cv2.imencode(".png", np.asarray(img))
    if not ok:
        raise ValueError(f"img: OpenCV could not encode an image of shape {np.shape(img)}")
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".png", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(buf.tobytes())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
