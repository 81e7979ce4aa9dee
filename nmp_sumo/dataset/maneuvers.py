"""The manoeuvre of a demonstration -- left, right, straight, or none (stopped) -- for the
training set's turn balancing (``TrainConfig.turn_balance``) and the open-loop junction table
(:mod:`nmp_sumo.evaluation.maneuvers`).

The manoeuvre is the demonstration's heading change over the horizon (the direction of its last
step, :func:`nmp_sumo.geometry.path_headings`): **left** above +``turn_angle`` (20 deg), **right**
below -``turn_angle``, **straight** otherwise; a demonstration that moves less than
``min_travel`` (2 m) has none.  With ``starts``, one that moves at least ``min_travel`` from a
stand (its first step, 0.5 s, shorter than ``START_STEP``) is a **start**, whatever its direction:
going at a green light or into a gap at a yield line, the rare moment of a demonstration set
where most samples at a line stand or drive on (the training set's start balancing,
``TrainConfig.start_class``).
"""

from __future__ import annotations

import math

import numpy as np

from nmp_sumo.geometry import path_headings

MANEUVERS = ("left", "right", "straight")
TURN_ANGLE = math.radians(20.0)  # [rad]
MIN_TRAVEL = 2.0  # [m]
START_STEP = 0.25  # [m] over the first step (0.5 s): below 0.5 m/s, stopped by nuPlan's measure x 10


def classify_maneuver(demo: np.ndarray, turn_angle: float = TURN_ANGLE,
                      min_travel: float = MIN_TRAVEL, starts: bool = False) -> str | None:
    """``"left"``, ``"right"``, ``"straight"`` or None (moves less than ``min_travel``) of a
    demonstration ``(T, 2)`` [m] in the ego frame; with ``starts``, ``"start"`` for one that
    moves off from a stand (module docstring)."""
    d = np.asarray(demo, np.float64)
    steps = np.linalg.norm(np.diff(d, axis=0), axis=-1)
    if steps.sum() < min_travel:
        return None
    if starts and steps[0] < START_STEP:
        return "start"
    h = float(path_headings(d)[-1])
    return "left" if h > turn_angle else "right" if h < -turn_angle else "straight"


def balance_weights(classes: list[str | None], strength: float) -> np.ndarray:
    """Sampling probabilities ``(N,)`` of samples whose manoeuvres are ``classes`` (None: no
    manoeuvre, a class of its own): each sample weighs ``(1 / its class's count) ** strength``,
    so ``strength`` 0 is uniform over samples and 1 gives every class the same share."""
    if not 0 <= strength <= 1:
        raise ValueError(f"strength: must be in [0, 1], got {strength}")
    keys = ["none" if c is None else c for c in classes]
    if not keys:
        return np.zeros(0)
    names, inv, counts = np.unique(np.array(keys), return_inverse=True, return_counts=True)
    w = (1.0 / counts[inv]) ** strength
    return w / w.sum()
