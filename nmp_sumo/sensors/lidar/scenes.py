"""Seeded random scenes of vehicle boxes around an ego, for the raycaster's tests and benchmark."""

from __future__ import annotations

import numpy as np

from nmp_sumo.geometry import boxes_overlap


def random_scene(num_boxes: int, seed: int, radius: float = 100.0, min_distance: float = 4.0,
                 ego_pose=(0.0, 0.0, 0.0), ego_size=(4.5, 1.8, 1.5),
                 allow_overlap: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``num_boxes`` vehicles within ``radius`` [m] of the ego, plus the ego itself at index 0.

    85 % cars (4-5 x 1.7-2.0 x 1.4-1.8 m), 15 % trucks/buses (6-12 x 2.3-2.6 x 2.5-3.8 m), centres
    uniform over the disc between ``min_distance`` and ``radius`` [m], headings uniform.  Unless
    ``allow_overlap``, boxes that would overlap an earlier one are redrawn.  Returns world boxes
    ``(num_boxes + 1, 5)`` ``[x, y, l, w, heading]`` and heights ``(num_boxes + 1,)`` [m].
    """
    if num_boxes < 0:
        raise ValueError(f"num_boxes: must be >= 0, got {num_boxes}")
    if not 0 <= min_distance < radius:
        raise ValueError(f"min_distance: must lie in [0, radius), got {min_distance}")
    rng = np.random.default_rng(seed)
    ex, ey, eh = (float(v) for v in ego_pose)
    boxes = [np.array([ex, ey, ego_size[0], ego_size[1], eh])]
    heights = [float(ego_size[2])]
    tries = 0
    while len(boxes) < num_boxes + 1:
        tries += 1
        if tries > 100 * (num_boxes + 1):
            raise ValueError(f"num_boxes: could not place {num_boxes} boxes without overlap "
                             f"within {radius} m")
        r = np.sqrt(rng.uniform(min_distance ** 2, radius ** 2))
        a = rng.uniform(-np.pi, np.pi)
        if rng.random() < 0.85:
            l, w, h = rng.uniform(4.0, 5.0), rng.uniform(1.7, 2.0), rng.uniform(1.4, 1.8)
        else:
            l, w, h = rng.uniform(6.0, 12.0), rng.uniform(2.3, 2.6), rng.uniform(2.5, 3.8)
        box = np.array([ex + r * np.cos(a), ey + r * np.sin(a), l, w, rng.uniform(-np.pi, np.pi)])
        if not allow_overlap and np.any(boxes_overlap(np.stack(boxes), box[None])):
            continue
        boxes.append(box)
        heights.append(h)
    return np.stack(boxes), np.array(heights)
