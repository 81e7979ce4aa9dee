"""Pure, vectorised polyline geometry used by the map: offsets, tails, lane polygons, and
segment-vs-rectangle distances.  Points are ``(..., 2)`` arrays [m] in the world frame."""

from __future__ import annotations

import numpy as np


def vertex_normals(pts: np.ndarray) -> np.ndarray:
    """Left unit normals ``(P, 2)`` at the vertices of a polyline ``(P, 2)``, P >= 2.

    Interior vertices get the miter direction scaled by ``1 / cos(half turn)`` (clipped at 4x), so
    an offset by ``d`` keeps a constant distance ``d`` from both adjacent segments.
    """
    d = np.diff(pts, axis=0)
    n = np.linalg.norm(d, axis=1, keepdims=True)
    d = d / np.maximum(n, 1e-12)
    seg_left = np.stack([-d[:, 1], d[:, 0]], axis=1)  # (P-1, 2)
    out = np.empty_like(pts, dtype=np.float64)
    out[0] = seg_left[0]
    out[-1] = seg_left[-1]
    if len(pts) > 2:
        m = seg_left[:-1] + seg_left[1:]
        mn = np.linalg.norm(m, axis=1, keepdims=True)
        m = np.where(mn > 1e-9, m / np.maximum(mn, 1e-12), seg_left[:-1])
        cos_half = np.sum(m * seg_left[:-1], axis=1, keepdims=True)
        out[1:-1] = m / np.clip(cos_half, 0.25, None)
    return out


def offset_polyline(pts: np.ndarray, d: float) -> np.ndarray:
    """The polyline ``(P, 2)`` offset by ``d`` [m] to its left (negative: right)."""
    return pts + d * vertex_normals(pts)


def lane_polygon(pts: np.ndarray, width: float) -> np.ndarray:
    """Closed outline ``(2P, 2)`` of a lane of ``width`` [m] around its centre line ``(P, 2)``."""
    left = offset_polyline(pts, 0.5 * width)
    right = offset_polyline(pts, -0.5 * width)
    return np.concatenate([left, right[::-1]], axis=0)


def polyline_length(pts: np.ndarray) -> float:
    """Length [m] of a polyline ``(P, 2)``."""
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) if len(pts) > 1 else 0.0


def polyline_tail(pts: np.ndarray, length: float) -> np.ndarray:
    """The last ``length`` [m] of a polyline ``(P, 2)`` (all of it when shorter), ``(Q, 2)``."""
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    from_end = np.concatenate([np.cumsum(seg[::-1])[::-1], [0.0]])  # distance of vertex to the end
    if from_end[0] <= length:
        return pts.copy()
    k = int(np.nonzero(from_end > length)[0][-1])  # last vertex farther than `length`
    t = (from_end[k] - length) / max(seg[k], 1e-12)
    start = pts[k] + t * (pts[k + 1] - pts[k])
    return np.concatenate([start[None], pts[k + 1:]], axis=0)


def point_polyline_distance(p: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Distance [m] of points ``(K, 2)`` to a polyline ``(P, 2)``: ``(K,)``."""
    a, b = pts[:-1], pts[1:]
    return point_segment_distance(p[:, None, :], a[None], b[None]).min(axis=1)


def point_segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance [m] of points ``p`` to segments ``a``-``b``, all ``(..., 2)``, broadcast: ``(...)``."""
    ab = b - a
    denom = np.maximum(np.sum(ab * ab, axis=-1), 1e-12)
    t = np.clip(np.sum((p - a) * ab, axis=-1) / denom, 0.0, 1.0)
    q = a + t[..., None] * ab
    return np.linalg.norm(p - q, axis=-1)


def segments_intersect(p0, p1, q0, q1) -> np.ndarray:
    """Proper-or-touching intersection of segments ``p0-p1`` and ``q0-q1``, ``(..., 2)`` each."""
    def cross(o, a, b):
        return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - \
               (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])
    d1, d2 = cross(q0, q1, p0), cross(q0, q1, p1)
    d3, d4 = cross(p0, p1, q0), cross(p0, p1, q1)
    return (d1 * d2 <= 0) & (d3 * d4 <= 0) & ~((d1 == 0) & (d2 == 0) & (d3 == 0) & (d4 == 0))


def segment_rect_distance(a: np.ndarray, b: np.ndarray, hl: np.ndarray, hw: np.ndarray) -> np.ndarray:
    """Distance [m] between segments ``a``-``b`` ``(..., 2)`` given in a box's own frame and the
    axis-aligned rectangle ``|x| <= hl, |y| <= hw`` ``(...)``; 0 where they intersect."""
    # segment endpoints to the rectangle
    def pr(p):
        dx = np.maximum(np.abs(p[..., 0]) - hl, 0.0)
        dy = np.maximum(np.abs(p[..., 1]) - hw, 0.0)
        return np.hypot(dx, dy)
    d = np.minimum(pr(a), pr(b))
    # rectangle corners to the segment
    for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
        c = np.stack([sx * hl, sy * hw], axis=-1)
        d = np.minimum(d, point_segment_distance(np.broadcast_to(c, a.shape), a, b))
    # crossing: Liang-Barsky clip of the segment against the rectangle
    dxy = b - a
    t0 = np.zeros(a.shape[:-1])
    t1 = np.ones(a.shape[:-1])
    ok = np.ones(a.shape[:-1], dtype=bool)
    for k, h in ((0, hl), (1, hw)):
        for sign in (-1.0, 1.0):
            p = sign * dxy[..., k]
            q = h - sign * a[..., k]
            par = np.abs(p) < 1e-12
            ok &= ~(par & (q < 0))
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.where(par, 0.0, q / np.where(par, 1.0, p))
            t0 = np.where(~par & (p < 0), np.maximum(t0, r), t0)
            t1 = np.where(~par & (p > 0), np.minimum(t1, r), t1)
    hit = ok & (t0 <= t1)
    return np.where(hit, 0.0, d)
