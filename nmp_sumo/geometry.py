"""Pure, vectorised geometry: SUMO conventions, frames, oriented boxes, BEV pixels.

Headings are radians, counter-clockwise from +x (east).  Boxes are ``(..., 5)`` arrays
``[x, y, length, width, heading]`` with ``(x, y)`` the box centre [m].
"""

from __future__ import annotations

import numpy as np
from numba import njit

from nmp_sumo.config import GridConfig


# --- SUMO conventions -------------------------------------------------------------------------

def sumo_angle_to_heading(angle_deg: np.ndarray | float) -> np.ndarray | float:
    """SUMO navigation angle [deg, 0 = north, clockwise] -> heading [rad, CCW from +x], in (-pi, pi]."""
    h = np.radians(90.0 - np.asarray(angle_deg, dtype=np.float64))
    return wrap_angle(h)


def heading_to_sumo_angle(heading: np.ndarray | float) -> np.ndarray | float:
    """Heading [rad, CCW from +x] -> SUMO navigation angle [deg, 0 = north, clockwise] in [0, 360)."""
    return np.mod(90.0 - np.degrees(np.asarray(heading, dtype=np.float64)), 360.0)


def front_bumper_to_centre(x, y, heading, length):
    """SUMO's position is the front-bumper centre; the box centre is length/2 behind it [m]."""
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    half = 0.5 * np.asarray(length, dtype=np.float64)
    return x - half * np.cos(heading), y - half * np.sin(heading)


def centre_to_front_bumper(x, y, heading, length):
    """Inverse of :func:`front_bumper_to_centre` [m]."""
    half = 0.5 * np.asarray(length, dtype=np.float64)
    return np.asarray(x) + half * np.cos(heading), np.asarray(y) + half * np.sin(heading)


def wrap_angle(a):
    """Wrap radians to (-pi, pi]."""
    a = np.asarray(a, dtype=np.float64)
    w = np.mod(a + np.pi, 2.0 * np.pi) - np.pi
    return np.where(w <= -np.pi, w + 2.0 * np.pi, w)


# --- frames -----------------------------------------------------------------------------------

def world_to_ego(xy: np.ndarray, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
    """World points ``(..., 2)`` -> ego frame (+x forward, +y left, origin at the ego centre)."""
    xy = np.asarray(xy, dtype=np.float64)
    c, s = np.cos(ego_heading), np.sin(ego_heading)
    d = xy - np.asarray(ego_xy, dtype=np.float64)
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def ego_to_world(xy: np.ndarray, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
    """Ego-frame points ``(..., 2)`` -> world frame."""
    xy = np.asarray(xy, dtype=np.float64)
    c, s = np.cos(ego_heading), np.sin(ego_heading)
    return np.stack([c * xy[..., 0] - s * xy[..., 1] + ego_xy[0],
                     s * xy[..., 0] + c * xy[..., 1] + ego_xy[1]], axis=-1)


def boxes_world_to_ego(boxes: np.ndarray, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
    """Boxes ``(N, 5)`` from the world frame to the ego frame (centre and heading transformed)."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    out = boxes.copy()
    out[:, :2] = world_to_ego(boxes[:, :2], ego_xy, ego_heading)
    out[:, 4] = wrap_angle(boxes[:, 4] - ego_heading)
    return out


# --- BEV pixels (row 0 = far front, column 0 = far left) --------------------------------------

def ego_to_pixel(xy: np.ndarray, grid: GridConfig) -> np.ndarray:
    """Ego-frame points ``(..., 2)`` [m] -> continuous ``(row, col)`` pixel coordinates.

    Pixel centres sit at integer + 0.5: the cell of row r covers x in
    ``(x_max - (r+1)·voxel, x_max - r·voxel]``.
    """
    xy = np.asarray(xy, dtype=np.float64)
    row = (grid.x_max - xy[..., 0]) / grid.voxel
    col = (grid.y_max - xy[..., 1]) / grid.voxel
    return np.stack([row, col], axis=-1)


def pixel_to_ego(rc: np.ndarray, grid: GridConfig) -> np.ndarray:
    """Continuous ``(row, col)`` -> ego-frame ``(x, y)`` [m]; inverse of :func:`ego_to_pixel`."""
    rc = np.asarray(rc, dtype=np.float64)
    return np.stack([grid.x_max - rc[..., 0] * grid.voxel, grid.y_max - rc[..., 1] * grid.voxel],
                    axis=-1)


def path_headings(xy: np.ndarray, min_step: float = 1e-3) -> np.ndarray:
    """Heading ``(T,)`` [rad] along a path ``(T, 2)`` given in the frame of its start: 0 at t = 0,
    then the direction of the last step ``xy[t] - xy[t-1]``, held when the step is shorter than
    ``min_step`` [m] (a stopped path keeps its heading)."""
    xy = np.asarray(xy, np.float64)
    h = np.zeros(len(xy))
    for t in range(1, len(xy)):
        d = xy[t] - xy[t - 1]
        h[t] = np.arctan2(d[1], d[0]) if np.hypot(d[0], d[1]) >= min_step else h[t - 1]
    return h


# --- oriented boxes ---------------------------------------------------------------------------

def box_corners(boxes: np.ndarray) -> np.ndarray:
    """Boxes ``(N, 5)`` -> corners ``(N, 4, 2)``, counter-clockwise from front-left... order:
    front-left, rear-left, rear-right, front-right."""
    b = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    c, s = np.cos(b[:, 4]), np.sin(b[:, 4])
    hl, hw = 0.5 * b[:, 2], 0.5 * b[:, 3]
    local = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]], dtype=np.float64)  # (4, 2)
    lx = local[None, :, 0] * hl[:, None]
    ly = local[None, :, 1] * hw[:, None]
    x = b[:, None, 0] + c[:, None] * lx - s[:, None] * ly
    y = b[:, None, 1] + s[:, None] * lx + c[:, None] * ly
    return np.stack([x, y], axis=-1)


def _project(corners: np.ndarray, axes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """corners (..., 4, 2), axes (..., K, 2) -> min, max of the projections (..., K)."""
    p = np.einsum("...cd,...kd->...kc", corners, axes)
    return p.min(axis=-1), p.max(axis=-1)


def boxes_overlap(a: np.ndarray, b: np.ndarray, margin: float = 0.0) -> np.ndarray:
    """Separating-axis test of oriented boxes, broadcast over leading dims.

    ``a`` ``(..., 5)`` and ``b`` ``(..., 5)`` broadcast against each other; returns a bool array:
    True where the boxes' interiors overlap by more than ``margin`` [m] along every axis
    (touching edges, ``margin = 0``, do not count as overlap).
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    shape = np.broadcast_shapes(a.shape, b.shape)
    a = np.broadcast_to(a, shape).reshape(-1, 5)
    b = np.broadcast_to(b, shape).reshape(-1, 5)
    ca, cb = box_corners(a), box_corners(b)
    def axes_of(bx):
        c, s = np.cos(bx[:, 4]), np.sin(bx[:, 4])
        return np.stack([np.stack([c, s], -1), np.stack([-s, c], -1)], axis=1)  # (N, 2, 2)
    axes = np.concatenate([axes_of(a), axes_of(b)], axis=1)  # (N, 4, 2)
    amin, amax = _project(ca, axes)
    bmin, bmax = _project(cb, axes)
    sep = (amax - margin <= bmin) | (bmax - margin <= amin)
    return (~sep.any(axis=-1)).reshape(shape[:-1])


@njit(cache=True)
def box_corners_into(x, y, length, width, heading, out):
    """:func:`box_corners` of one box, compiled, into ``out (4, 2)`` (the same order)."""
    c, s = np.cos(heading), np.sin(heading)
    hl, hw = 0.5 * length, 0.5 * width
    for m in range(4):
        lx = hl if (m == 0 or m == 3) else -hl
        ly = hw if (m == 0 or m == 1) else -hw
        out[m, 0] = x + c * lx - s * ly
        out[m, 1] = y + s * lx + c * ly


@njit(cache=True)
def sat_boxes(ax, ay, al, aw, ah, bx, by, bl, bw, bh, margin):
    """Scalar separating-axis test of box a ``(x, y, length, width, heading)`` against box b
    (same rule as :func:`boxes_overlap`: they overlap by more than ``margin``); compiled."""
    ci = np.empty((4, 2))
    cj = np.empty((4, 2))
    box_corners_into(ax, ay, al, aw, ah, ci)
    box_corners_into(bx, by, bl, bw, bh, cj)
    return sat_corners(ci, np.cos(ah), np.sin(ah), cj, np.cos(bh), np.sin(bh), margin)


@njit(cache=True)
def sat_corners(ci, ca, sa, cj, cb, sb, margin):
    """:func:`sat_boxes` of two boxes given as their corners ``(4, 2)`` (:func:`box_corners_into`)
    and the cosine and sine of their headings, for callers that test one box against many."""
    for k in range(4):
        c, s = (ca, sa) if k < 2 else (cb, sb)
        ux, uy = (c, s) if k % 2 == 0 else (-s, c)
        amin = bmin = np.inf
        amax = bmax = -np.inf
        for m in range(4):
            pa = ci[m, 0] * ux + ci[m, 1] * uy
            pb = cj[m, 0] * ux + cj[m, 1] * uy
            amin, amax = min(amin, pa), max(amax, pa)
            bmin, bmax = min(bmin, pb), max(bmax, pb)
        if amax - margin <= bmin or bmax - margin <= amin:
            return False
    return True


@njit(cache=True)
def _sat_pair(b, i, j, margin):
    """Scalar separating-axis test of boxes i and j of ``b (N, 5)`` (same rule as boxes_overlap)."""
    return sat_boxes(b[i, 0], b[i, 1], b[i, 2], b[i, 3], b[i, 4],
                     b[j, 0], b[j, 1], b[j, 2], b[j, 3], b[j, 4], margin)


@njit(cache=True)
def _pairwise_kernel(b, margin):
    n = b.shape[0]
    r = 0.5 * np.sqrt(b[:, 2] ** 2 + b[:, 3] ** 2)
    order = np.argsort(b[:, 0])
    rmax = r.max()
    cap = 64
    out = np.empty((cap, 2), np.int64)
    k = 0
    for a in range(n):
        i = order[a]
        for c in range(a + 1, n):
            j = order[c]
            if b[j, 0] - b[i, 0] >= r[i] + rmax:
                break
            dx = b[j, 0] - b[i, 0]
            dy = b[j, 1] - b[i, 1]
            rr = r[i] + r[j]
            if dx * dx + dy * dy >= rr * rr:
                continue
            if _sat_pair(b, i, j, margin):
                if k == cap:
                    cap *= 2
                    grown = np.empty((cap, 2), np.int64)
                    grown[:k] = out[:k]
                    out = grown
                out[k, 0] = min(i, j)
                out[k, 1] = max(i, j)
                k += 1
    return out[:k]


def pairwise_overlaps(boxes: np.ndarray, margin: float = 0.0) -> np.ndarray:
    """Index pairs ``(K, 2)`` with i < j of overlapping boxes among ``(N, 5)``, sorted.

    Sort-and-sweep along x with a circle pre-filter, then the separating-axis test of
    :func:`boxes_overlap` (same rule), compiled: ~tens of microseconds for 300 boxes.
    """
    boxes = np.ascontiguousarray(np.asarray(boxes, dtype=np.float64).reshape(-1, 5))
    if len(boxes) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    pairs = _pairwise_kernel(boxes, float(margin))
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))] if len(pairs) else pairs


@njit(cache=True)
def _hits_over_time_kernel(ego, boxes, valid, margin):
    n, t = ego.shape[0], ego.shape[1]
    k = boxes.shape[0]
    out = np.zeros((n, t), np.bool_)
    ci = np.empty((4, 2))
    cj = np.empty((4, 2))
    for tt in range(t):
        for kk in range(k):
            if not valid[kk, tt]:
                continue
            b = boxes[kk, tt]
            box_corners_into(b[0], b[1], b[2], b[3], b[4], cj)
            cb, sb = np.cos(b[4]), np.sin(b[4])
            rb = 0.5 * np.sqrt(b[2] * b[2] + b[3] * b[3])
            for i in range(n):
                if out[i, tt]:
                    continue
                a = ego[i, tt]
                dx, dy = a[0] - b[0], a[1] - b[1]
                rr = 0.5 * np.sqrt(a[2] * a[2] + a[3] * a[3]) + rb
                if dx * dx + dy * dy >= rr * rr:  # bounding circles apart: no overlap
                    continue
                box_corners_into(a[0], a[1], a[2], a[3], a[4], ci)
                if sat_corners(ci, np.cos(a[4]), np.sin(a[4]), cj, cb, sb, margin):
                    out[i, tt] = True
    return out


def hits_over_time(ego: np.ndarray, boxes: np.ndarray, valid: np.ndarray,
                   margin: float = 0.0) -> np.ndarray:
    """``(N, T)`` bool: ego box ``ego (N, T, 5)`` overlaps, by more than ``margin`` [m] (the rule of
    :func:`boxes_overlap`), one of the boxes ``(K, T, 5)`` that exist at ``t`` (``valid (K, T)``).

    Compiled, with a bounding-circle pre-filter; a non-negative ``margin`` only shrinks overlaps,
    so the circles stay a safe pre-filter."""
    ego = np.ascontiguousarray(np.asarray(ego, dtype=np.float64))
    boxes = np.ascontiguousarray(np.asarray(boxes, dtype=np.float64)).reshape(-1, ego.shape[1], 5)
    valid = np.ascontiguousarray(np.asarray(valid, dtype=bool)).reshape(len(boxes), ego.shape[1])
    if margin < 0:
        raise ValueError(f"margin: must be >= 0, got {margin}")
    return _hits_over_time_kernel(ego, boxes, valid, float(margin))
