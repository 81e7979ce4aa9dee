"""Anchors, rotated-box IoU, anchor association and regression targets (paper sections 3.1, 3.3).

Anchors: ``A = 12`` per location of the 1/4-resolution feature map, centred on the cell centre:
three sizes times four orientations.  The sizes cover SUMO's vehicle classes -- passenger car
4.5 x 1.8 m (SUMO default ``passenger`` 5 x 1.8), van / delivery / SUV 6.5 x 2.2 m, truck / bus /
coach 12 x 2.5 m -- and the orientations are 0, 45, 90 and -45 degrees (a box at 180 degrees is
the same box; the regression target ``a_sin, a_cos`` carries the direction).

Association (paper 3.3): each anchor takes, among the ground-truth boxes at t = 0 with BEV IoU
> 0.4, the one of highest IoU; a ground-truth box that no anchor took goes to its nearest anchor
(the free anchor of highest IoU; with no overlap at all, the free anchor whose centre is closest
and whose shape, re-centred on the box, overlaps it most); an anchor takes at most one box.  The
rest are background.  Boxes with fewer than ``min_points`` LiDAR points are not learnt: the
anchors they would take are ignored (neither vehicle nor background).

Regression targets per timestep (paper 3.3, superscript a = anchor, l = label; "w" is the box
extent along its heading, our ``length``, "h" across it, our ``width``):
``l_x = (x_a - x_l) / w_a``, ``l_y = (y_a - y_l) / h_a``, ``s_w = log(w_l / w_a)``,
``s_h = log(h_l / h_a)``, ``a_sin = sin(theta_a - theta_l)``, ``a_cos = cos(theta_a - theta_l)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from nmp_sumo.config import GridConfig
from nmp_sumo.geometry import box_corners, box_corners_into

ANCHOR_SIZES = ((4.5, 1.8), (6.5, 2.2), (12.0, 2.5))  # (length, width) [m]
ANCHOR_HEADINGS = (0.0, np.pi / 4, np.pi / 2, -np.pi / 4)  # [rad]


def anchor_shapes() -> np.ndarray:
    """``(A, 3)`` ``[length, width, heading]`` of the 12 anchors, size-major."""
    return np.array([[l, w, h] for (l, w) in ANCHOR_SIZES for h in ANCHOR_HEADINGS], np.float64)


def make_anchors(grid: GridConfig, downsample: int = 4) -> np.ndarray:
    """Anchor boxes ``(h, w, A, 5)`` [x, y, length, width, heading] on the feature map's cells."""
    hh, ww = grid.H // downsample, grid.W // downsample
    step = grid.voxel * downsample
    x = grid.x_max - (np.arange(hh) + 0.5) * step  # row i centre
    y = grid.y_max - (np.arange(ww) + 0.5) * step  # column j centre
    shapes = anchor_shapes()
    a = len(shapes)
    out = np.zeros((hh, ww, a, 5))
    out[..., 0] = x[:, None, None]
    out[..., 1] = y[None, :, None]
    out[..., 2:] = shapes[None, None]
    return out


# --- rotated IoU ------------------------------------------------------------------------------

def _cross(o: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])


def _inside(p: np.ndarray, quad: np.ndarray, eps: float) -> np.ndarray:
    """points ``(P, k, 2)`` in CCW quads ``(P, 4, 2)`` (boundary included) -> ``(P, k)``."""
    a = quad[:, None, :, :]  # (P, 1, 4, 2)
    b = np.roll(quad, -1, axis=1)[:, None]
    return (_cross(a, b, p[:, :, None, :]) >= -eps[:, :, None]).all(axis=-1)


def rotated_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """BEV IoU of paired boxes ``a``, ``b`` ``(P, 5)`` -> ``(P,)``.

    The intersection of two convex quadrilaterals is the convex hull of the corners of each inside
    the other and the crossings of their edges; its area is the shoelace formula over those points
    sorted by angle about their mean.
    """
    a = np.asarray(a, np.float64).reshape(-1, 5)
    b = np.asarray(b, np.float64).reshape(-1, 5)
    if len(a) == 0:
        return np.zeros(0)
    ca = box_corners(a)  # counter-clockwise
    cb = box_corners(b)
    scale = np.maximum(np.maximum(a[:, 2], a[:, 3]), np.maximum(b[:, 2], b[:, 3]))[:, None]
    eps = 1e-9 * scale * scale
    in_a = _inside(ca, cb, eps)  # corners of a inside b
    in_b = _inside(cb, ca, eps)
    # edge crossings: a's edge i (p -> p + r) against b's edge j (q -> q + s)
    p, r = ca[:, :, None, :], (np.roll(ca, -1, 1) - ca)[:, :, None, :]
    q, s = cb[:, None, :, :], (np.roll(cb, -1, 1) - cb)[:, None, :, :]
    rxs = r[..., 0] * s[..., 1] - r[..., 1] * s[..., 0]  # (P, 4, 4)
    qp = q - p
    parallel = np.abs(rxs) < 1e-12 * scale[:, :, None] ** 2
    den = np.where(parallel, 1.0, rxs)
    t = (qp[..., 0] * s[..., 1] - qp[..., 1] * s[..., 0]) / den
    u = (qp[..., 0] * r[..., 1] - qp[..., 1] * r[..., 0]) / den
    hit = ~parallel & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
    x = p + t[..., None] * r  # (P, 4, 4, 2)
    pts = np.concatenate([ca, cb, x.reshape(-1, 16, 2)], axis=1)  # (P, 24, 2)
    mask = np.concatenate([in_a, in_b, hit.reshape(-1, 16)], axis=1)
    cnt = mask.sum(1)
    centre = (pts * mask[..., None]).sum(1) / np.maximum(cnt, 1)[:, None]
    ang = np.arctan2(pts[..., 1] - centre[:, None, 1], pts[..., 0] - centre[:, None, 0])
    ang = np.where(mask, ang, np.inf)  # invalid points sort last
    order = np.argsort(ang, axis=1)
    pts = np.take_along_axis(pts, order[..., None], axis=1)
    mask = np.take_along_axis(mask, order, axis=1)
    # replace invalid trailing points by the first valid one: they add zero area
    pts = np.where(mask[..., None], pts, pts[:, :1])
    nxt = np.roll(pts, -1, axis=1)
    inter = 0.5 * np.abs((pts[..., 0] * nxt[..., 1] - pts[..., 1] * nxt[..., 0]).sum(1))
    inter = np.where(cnt >= 3, inter, 0.0)
    union = a[:, 2] * a[:, 3] + b[:, 2] * b[:, 3] - inter
    return np.clip(inter / np.maximum(union, 1e-12), 0.0, 1.0)


@njit(cache=True)
def _clipped_area(pa, pb, buf, tmp):
    """Area of the convex polygon ``pa (4, 2)`` clipped by the convex CCW ``pb (4, 2)``
    (Sutherland-Hodgman; ``buf``, ``tmp`` scratch of >= 16 rows)."""
    n = 4
    for k in range(4):
        buf[k, 0], buf[k, 1] = pa[k, 0], pa[k, 1]
    for e in range(4):
        ex0, ey0 = pb[e, 0], pb[e, 1]
        ex1, ey1 = pb[(e + 1) % 4, 0], pb[(e + 1) % 4, 1]
        m = 0
        for k in range(n):
            px, py = buf[k, 0], buf[k, 1]
            qx, qy = buf[(k + 1) % n, 0], buf[(k + 1) % n, 1]
            sp = (ex1 - ex0) * (py - ey0) - (ey1 - ey0) * (px - ex0)  # >= 0: inside (left)
            sq = (ex1 - ex0) * (qy - ey0) - (ey1 - ey0) * (qx - ex0)
            if sp >= 0:
                tmp[m, 0], tmp[m, 1] = px, py
                m += 1
            if (sp >= 0) != (sq >= 0):
                f = sp / (sp - sq)
                tmp[m, 0], tmp[m, 1] = px + f * (qx - px), py + f * (qy - py)
                m += 1
        n = m
        if n < 3:
            return 0.0
        for k in range(n):
            buf[k, 0], buf[k, 1] = tmp[k, 0], tmp[k, 1]
    area = 0.0
    for k in range(n):
        area += buf[k, 0] * buf[(k + 1) % n, 1] - buf[(k + 1) % n, 0] * buf[k, 1]
    return 0.5 * abs(area)


@njit(cache=True)
def nms_sorted(boxes, iou):
    """Greedy NMS over BEV boxes ``(D, 5)`` already sorted best first: the positions kept.  A box
    is dropped when its IoU with a kept one exceeds ``iou`` (the IoU of :func:`rotated_iou`, to
    float rounding, clipped to 1; only pairs whose bounding circles meet are computed).  A box of
    zero area overlaps nothing here (:func:`rotated_iou` counts every point inside it)."""
    d = boxes.shape[0]
    removed = np.zeros(d, np.bool_)
    keep = np.empty(d, np.int64)
    nk = 0
    ca = np.empty((4, 2))
    cb = np.empty((4, 2))
    buf = np.empty((16, 2))
    tmp = np.empty((16, 2))
    for i in range(d):
        if removed[i]:
            continue
        keep[nk] = i
        nk += 1
        box_corners_into(boxes[i, 0], boxes[i, 1], boxes[i, 2], boxes[i, 3], boxes[i, 4], ca)
        ri = 0.5 * np.sqrt(boxes[i, 2] ** 2 + boxes[i, 3] ** 2)
        for j in range(i + 1, d):
            if removed[j]:
                continue
            rj = 0.5 * np.sqrt(boxes[j, 2] ** 2 + boxes[j, 3] ** 2)
            dx, dy = boxes[j, 0] - boxes[i, 0], boxes[j, 1] - boxes[i, 1]
            if dx * dx + dy * dy >= (ri + rj) ** 2:
                continue
            box_corners_into(boxes[j, 0], boxes[j, 1], boxes[j, 2], boxes[j, 3], boxes[j, 4], cb)
            inter = _clipped_area(ca, cb, buf, tmp)
            union = boxes[i, 2] * boxes[i, 3] + boxes[j, 2] * boxes[j, 3] - inter
            if min(inter / max(union, 1e-12), 1.0) > iou:  # clipped as rotated_iou
                removed[j] = True
    return keep[:nk]


@njit(cache=True)
def _iou_matrix_kernel(anchors, boxes):
    n, k = anchors.shape[0], boxes.shape[0]
    out = np.zeros((n, k))
    ca = np.empty((4, 2))
    cb = np.empty((4, 2))
    buf = np.empty((16, 2))
    tmp = np.empty((16, 2))
    rb = 0.5 * np.sqrt(boxes[:, 2] ** 2 + boxes[:, 3] ** 2)
    for i in range(n):
        ra = 0.5 * np.sqrt(anchors[i, 2] ** 2 + anchors[i, 3] ** 2)
        made = False
        for j in range(k):
            dx, dy = anchors[i, 0] - boxes[j, 0], anchors[i, 1] - boxes[j, 1]
            if np.sqrt(dx * dx + dy * dy) >= ra + rb[j]:
                continue
            if not made:
                box_corners_into(anchors[i, 0], anchors[i, 1], anchors[i, 2], anchors[i, 3], anchors[i, 4], ca)
                made = True
            box_corners_into(boxes[j, 0], boxes[j, 1], boxes[j, 2], boxes[j, 3], boxes[j, 4], cb)
            inter = _clipped_area(ca, cb, buf, tmp)
            union = anchors[i, 2] * anchors[i, 3] + boxes[j, 2] * boxes[j, 3] - inter
            out[i, j] = min(max(inter / max(union, 1e-12), 0.0), 1.0)
    return out


def iou_matrix(anchors: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """IoU ``(N, K)`` of anchors ``(N, 5)`` and boxes ``(K, 5)``; only pairs whose bounding
    circles meet are computed (the rest are 0).  Compiled polygon clipping
    (:func:`_clipped_area`): the IoU of :func:`rotated_iou` to float rounding."""
    anchors = np.ascontiguousarray(np.asarray(anchors, np.float64).reshape(-1, 5))
    boxes = np.ascontiguousarray(np.asarray(boxes, np.float64).reshape(-1, 5))
    if len(anchors) == 0 or len(boxes) == 0:
        return np.zeros((len(anchors), len(boxes)))
    return _iou_matrix_kernel(anchors, boxes)


# --- association and targets ------------------------------------------------------------------

@dataclass(frozen=True)
class AnchorTargets:
    """Training targets of one sample over ``N = h*w*A`` anchors (flattened in (h, w, A) order)."""

    label: np.ndarray  # (N,) int8: 1 vehicle, 0 background, -1 ignored
    box_index: np.ndarray  # (N,) int64: associated ground-truth box, -1 for none
    reg: np.ndarray  # (N, T, 6) float32 regression targets (zeros where not associated)
    reg_valid: np.ndarray  # (N, T) bool: associated and the box exists at t


def associate(anchors: np.ndarray, boxes0: np.ndarray, learnable: np.ndarray,
              iou_threshold: float = 0.4) -> tuple[np.ndarray, np.ndarray]:
    """Anchors ``(N, 5)``, ground-truth boxes at t = 0 ``(K, 5)``, ``learnable`` ``(K,)`` bool ->
    ``box_index (N,)`` (-1 = background) and ``ignore (N,)`` bool (rules: module docstring)."""
    n, k = len(anchors), len(boxes0)
    box_index = np.full(n, -1, np.int64)
    ignore = np.zeros(n, bool)
    if k == 0:
        return box_index, ignore
    iou = iou_matrix(anchors, boxes0)  # (N, K)
    iou_l = np.where(learnable[None, :], iou, 0.0)
    best = iou_l.argmax(1)
    take = iou_l[np.arange(n), best] > iou_threshold
    box_index[take] = best[take]
    ignore = ~take & (np.where(~learnable[None, :], iou, 0.0) > iou_threshold).any(1)
    taken = set(box_index[take].tolist())
    for j in np.argsort(-boxes0[:, 2] * boxes0[:, 3], kind="stable"):  # big boxes choose first
        if not learnable[j] or j in taken:
            continue
        free = box_index < 0
        cand = np.where(free, iou[:, j], -1.0)
        i = int(cand.argmax())
        if cand[i] <= 0:  # no overlap: the closest free cell, the best-fitting shape there
            d = np.hypot(anchors[:, 0] - boxes0[j, 0], anchors[:, 1] - boxes0[j, 1])
            d = np.where(free, d, np.inf)
            i_near = int(d.argmin())
            if not np.isfinite(d[i_near]):
                continue
            cell = np.nonzero(np.isclose(d, d[i_near]) & free)[0]
            recentred = np.repeat(boxes0[j:j + 1], len(cell), 0)
            recentred[:, :2] = anchors[cell, :2]
            i = int(cell[rotated_iou(anchors[cell], recentred).argmax()])
        box_index[i] = j
        ignore[i] = False
        taken.add(int(j))
    return box_index, ignore


def encode(anchors: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """Regression targets ``(..., 6)`` of boxes ``(..., 5)`` w.r.t. anchors ``(..., 5)``."""
    a, b = np.asarray(anchors, np.float64), np.asarray(boxes, np.float64)
    d = a[..., 4] - b[..., 4]
    return np.stack([(a[..., 0] - b[..., 0]) / a[..., 2], (a[..., 1] - b[..., 1]) / a[..., 3],
                     np.log(b[..., 2] / a[..., 2]), np.log(b[..., 3] / a[..., 3]),
                     np.sin(d), np.cos(d)], -1)


def decode(anchors, reg):
    """Boxes ``(..., 5)`` from regression outputs ``(..., 6)``; numpy or torch (inverse of encode)."""
    if isinstance(reg, np.ndarray):
        lib, atan2 = np, np.arctan2
    else:
        import torch
        lib, atan2 = torch, torch.atan2
        anchors = torch.as_tensor(anchors, dtype=reg.dtype, device=reg.device)
    x = anchors[..., 0] - reg[..., 0] * anchors[..., 2]
    y = anchors[..., 1] - reg[..., 1] * anchors[..., 3]
    length = anchors[..., 2] * lib.exp(reg[..., 2])
    width = anchors[..., 3] * lib.exp(reg[..., 3])
    heading = anchors[..., 4] - atan2(reg[..., 4], reg[..., 5])
    return lib.stack([x, y, length, width, heading], -1)


def build_targets(anchors: np.ndarray, gt_boxes: np.ndarray, gt_valid: np.ndarray,
                  gt_points: np.ndarray, min_points: int = 1,
                  iou_threshold: float = 0.4) -> AnchorTargets:
    """Targets of one sample: anchors ``(h, w, A, 5)``, boxes ``(K, T, 5)``, valid ``(K, T)``,
    points ``(K,)``.  Boxes absent at t = 0 take no part."""
    flat = anchors.reshape(-1, 5)
    n = len(flat)
    t = gt_boxes.shape[1]
    present = gt_valid[:, 0] if len(gt_boxes) else np.zeros(0, bool)
    keep = np.nonzero(present)[0]
    learnable = np.asarray(gt_points)[keep] >= min_points
    idx, ignore = associate(flat, gt_boxes[keep, 0], learnable, iou_threshold)
    box_index = np.where(idx >= 0, keep[np.maximum(idx, 0)] if len(keep) else -1, -1)
    label = np.where(box_index >= 0, 1, np.where(ignore, -1, 0)).astype(np.int8)
    reg = np.zeros((n, t, 6), np.float32)
    reg_valid = np.zeros((n, t), bool)
    pos = np.nonzero(box_index >= 0)[0]
    if len(pos):
        b = gt_boxes[box_index[pos]]  # (P, T, 5)
        v = gt_valid[box_index[pos]]
        safe = np.where(v[..., None], b, flat[pos][:, None, :])  # avoid log(0) on absent steps
        reg[pos] = encode(np.repeat(flat[pos][:, None], t, 1), safe)
        reg_valid[pos] = v
    return AnchorTargets(label=label, box_index=box_index, reg=reg, reg_valid=reg_valid)
