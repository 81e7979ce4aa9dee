"""The map raster in readable colours: the picture a person looks at to trust the raster.

``map_to_bgr(raster)`` gives an ``(H, W, 3)`` uint8 BGR image (OpenCV order) of the same
``(H, W)`` and orientation as the raster (row 0 = far front); blend it with a LiDAR picture of the
same grid, e.g. ``cv2.addWeighted(map_bgr, 0.6, lidar_bgr, 0.4, 0)`` or paint points over it.
"""

from __future__ import annotations

import numpy as np

from nmp_sumo.sensors.hdmap import channels as ch

BACKGROUND = (24, 24, 24)
# (channel, BGR colour, opacity) painted in this order over the background
_PAINT = (
    (ch.DRIVABLE, (90, 90, 90), 1.0),
    (ch.INTERSECTION, (120, 110, 100), 1.0),
    (ch.YIELD, (0, 140, 255), 0.45),
    (ch.ROUTE, (255, 120, 40), 0.40),
    (ch.TL_RED, (40, 40, 230), 0.85),
    (ch.TL_YELLOW, (0, 210, 240), 0.85),
    (ch.TL_GREEN, (60, 200, 60), 0.85),
    (ch.LANE_CENTRE, (150, 150, 150), 1.0),
    (ch.DASHED_BOUNDARY, (235, 235, 235), 1.0),
    (ch.SOLID_BOUNDARY, (255, 255, 255), 1.0),
    (ch.SOLID_YELLOW, (0, 215, 255), 1.0),
    (ch.STOP_LINE, (255, 255, 255), 1.0),
)


def map_to_bgr(raster: np.ndarray) -> np.ndarray:
    """Raster ``(M, H, W)`` uint8 (channels of :mod:`nmp_sumo.sensors.hdmap.channels`) -> ``(H, W, 3)``
    uint8 BGR: road grey, junctions warm grey, lane centres light grey, boundaries white, the
    opposite-direction divider yellow, stop lines white, signal states red / yellow / green,
    yield orange, the route translucent blue."""
    r = np.asarray(raster)
    if r.ndim != 3 or r.shape[0] != ch.NUM_CHANNELS:
        raise ValueError(f"raster: expected shape ({ch.NUM_CHANNELS}, H, W), got {r.shape}")
    img = np.empty(r.shape[1:] + (3,), dtype=np.float32)
    img[:] = BACKGROUND
    for c, colour, alpha in _PAINT:
        m = r[c] > 0
        if m.any():
            img[m] = (1.0 - alpha) * img[m] + alpha * np.asarray(colour, dtype=np.float32)
    return np.clip(np.round(img), 0, 255).astype(np.uint8)
