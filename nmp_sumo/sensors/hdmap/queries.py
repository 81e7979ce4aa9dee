"""Geometric queries on the vector map, for the losses and metrics (not from pixels).

Footprints are boxes ``(..., 5)`` ``[x, y, length, width, heading]`` [m, rad] in the world frame.
Every batched query builds candidate (query, segment) pairs from a uniform grid index over the
map's segments and decides them with vectorised numpy, so ~100 trajectories x 7 timesteps cost a
few milliseconds.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numba import njit

from nmp_sumo.geometry import box_corners
from nmp_sumo.sensors.hdmap.polyline import (point_segment_distance, polyline_tail, segment_rect_distance,
                                     segments_intersect)
from nmp_sumo.sensors.hdmap.vector import INTERNAL, YELLOW, VectorMap
from nmp_sumo.sim.state import SignalLink

RED_STATES = frozenset("ru")


def route_lane_indices(vm: VectorMap, route_edges: Sequence[str]) -> list[int]:
    """Lane indices of a route, in route order: the drivable lanes of each edge from which the
    route goes on (a connection to the next edge; every lane of the last edge), plus the junction
    (internal) lanes of those connections.  A turn lane that leaves the route -- the left-turn
    bay beside the lanes that go straight on -- is not the route's: a car in it cannot follow
    the route through the junction.  An edge none of whose lanes connects to the next (a route
    SUMO would not drive) keeps all of them.  ``ValueError`` names an unknown edge."""
    out: list[int] = []
    seen: set[int] = set()

    def add(i: int) -> None:
        if i not in seen:
            seen.add(i)
            out.append(i)

    lanes_of = []
    for e in route_edges:
        if e not in vm.edge_lanes:
            raise ValueError(f"route_edges: unknown edge {e!r} in {vm.net_path}")
        lanes_of.append([i for i in vm.edge_lanes[e] if vm.lane_drivable[i]])
    # the lanes of each edge from which the route goes on: every lane of the last edge; before
    # it, those with a connection to the next edge (all of them when none has one)
    kept = [list(lanes) for lanes in lanes_of]
    for k in range(len(lanes_of) - 1):
        target = set(lanes_of[k + 1])
        going_on = [i for i in lanes_of[k]
                    if any(int(vm.link_to[c]) in target for c in vm.links_from.get(i, ()))]
        kept[k] = going_on or lanes_of[k]
    for k, lanes in enumerate(kept):
        for i in lanes:
            add(i)
        if k + 1 == len(kept):
            break
        # the junction lanes from those lanes into the next edge's kept lanes (into any of its
        # lanes when none leads there): not the mouth of a turn bay that leaves the route
        links = [c for i in lanes for c in vm.links_from.get(i, ()) if vm.link_via[c] >= 0]
        kept_next, next_lanes = set(kept[k + 1]), set(lanes_of[k + 1])
        into = ([c for c in links if int(vm.link_to[c]) in kept_next]
                or [c for c in links if int(vm.link_to[c]) in next_lanes])
        frontier = [int(vm.link_via[c]) for c in into]
        while frontier:
            v = frontier.pop()
            if v in seen:
                continue
            add(v)
            for c in vm.links_from.get(v, ()):
                nxt = [int(vm.link_via[c]), int(vm.link_to[c])]
                frontier += [j for j in nxt if j >= 0 and vm.lane_kind[j] == INTERNAL]
    return out


class _SegmentGrid:
    """Uniform grid index over segments ``(S, 2, 2)`` [m] with ``cell`` [m] cells.

    ``pairs(centres, radii)`` returns candidate ``(query, segment)`` index arrays for queries
    whose disc of radius ``radii`` may touch a segment (every cell the disc's bbox covers)."""

    def __init__(self, segs: np.ndarray, cell: float = 8.0, pad: np.ndarray | float = 0.0):
        self.segs = np.asarray(segs, dtype=np.float64).reshape(-1, 2, 2)
        self.cell = cell
        s = self.segs
        pad = np.broadcast_to(np.asarray(pad, dtype=np.float64), (len(s),))
        lo = np.floor((s.min(axis=1) - pad[:, None]) / cell).astype(np.int64)  # (S, 2)
        hi = np.floor((s.max(axis=1) + pad[:, None]) / cell).astype(np.int64)
        self.origin = lo.min(axis=0) if len(s) else np.zeros(2, np.int64)
        lo -= self.origin
        hi -= self.origin
        self.nx = int(hi[:, 0].max() + 1) if len(s) else 1
        self.ny = int(hi[:, 1].max() + 1) if len(s) else 1
        nxs = hi[:, 0] - lo[:, 0] + 1
        nys = hi[:, 1] - lo[:, 1] + 1
        cnt = nxs * nys
        seg = np.repeat(np.arange(len(s)), cnt)
        k = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        cx = lo[seg, 0] + k % nxs[seg]
        cy = lo[seg, 1] + k // nxs[seg]
        cid = cx * self.ny + cy
        order = np.argsort(cid, kind="stable")
        self.cell_seg = seg[order]
        self.cell_start = np.searchsorted(cid[order], np.arange(self.nx * self.ny + 1))

    def pairs(self, centres: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        c = np.asarray(centres, dtype=np.float64).reshape(-1, 2)
        r = np.broadcast_to(np.asarray(radii, dtype=np.float64), (len(c),))
        if len(self.segs) == 0 or len(c) == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        lo = np.floor((c - r[:, None]) / self.cell).astype(np.int64) - self.origin
        hi = np.floor((c + r[:, None]) / self.cell).astype(np.int64) - self.origin
        outside = (hi[:, 0] < 0) | (hi[:, 1] < 0) | (lo[:, 0] > self.nx - 1) | \
                  (lo[:, 1] > self.ny - 1)
        lo = np.clip(lo, 0, [self.nx - 1, self.ny - 1])
        hi_c = np.clip(hi, 0, [self.nx - 1, self.ny - 1])
        nxs = np.where(outside, 0, hi_c[:, 0] - lo[:, 0] + 1)
        nys = np.where(outside, 0, hi_c[:, 1] - lo[:, 1] + 1)
        cnt = nxs * nys
        q = np.repeat(np.arange(len(c)), cnt)
        k = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        cid = (lo[q, 0] + k % np.maximum(nxs[q], 1)) * self.ny + lo[q, 1] + k // np.maximum(nxs[q], 1)
        n_in = self.cell_start[cid + 1] - self.cell_start[cid]
        qq = np.repeat(q, n_in)
        j = np.arange(n_in.sum()) - np.repeat(np.cumsum(n_in) - n_in, n_in)
        ss = self.cell_seg[np.repeat(self.cell_start[cid], n_in) + j]
        if len(qq) == 0:
            return qq, ss
        key = np.unique(qq * len(self.segs) + ss)  # a segment in several cells counts once
        return key // len(self.segs), key % len(self.segs)


def _segments_of(off: np.ndarray, pts: np.ndarray, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segments ``(S, 2, 2)`` of the polylines ``ids`` (CSR ``off``/``pts``) and the owner of each."""
    segs, owner = [], []
    for i in ids:
        p = pts[off[i]:off[i + 1]]
        if len(p) >= 2:
            segs.append(np.stack([p[:-1], p[1:]], axis=1))
            owner.append(np.full(len(p) - 1, i))
    if not segs:
        return np.zeros((0, 2, 2)), np.zeros(0, np.int64)
    return np.concatenate(segs), np.concatenate(owner)


def _footprint_pairs_distance(boxes: np.ndarray, segs: np.ndarray, qi: np.ndarray,
                              si: np.ndarray) -> np.ndarray:
    """Distance [m] between boxes ``(K, 5)`` and segments, for the pairs ``(qi, si)``."""
    b = boxes[qi]
    c, s = np.cos(b[:, 4]), np.sin(b[:, 4])
    def to_box(p):
        d = p - b[:, :2]
        return np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=-1)
    return segment_rect_distance(to_box(segs[si, 0]), to_box(segs[si, 1]), 0.5 * b[:, 2], 0.5 * b[:, 3])


@njit(cache=True)
def _cell_of(x, y, cell, origin, nx, ny):
    """The grid cell id of point ``(x, y)`` (``_SegmentGrid``'s layout), -1 outside the grid."""
    cx = int(np.floor(x / cell)) - origin[0]
    cy = int(np.floor(y / cell)) - origin[1]
    if cx < 0 or cy < 0 or cx > nx - 1 or cy > ny - 1:
        return -1
    return cx * ny + cy


@njit(cache=True)
def _points_on_drivable_kernel(p, lcell, lorigin, lnx, lny, lstart, lseg, lane_segs, bound,
                               jcell, jorigin, jnx, jny, jstart, jseg, jbox, joff, jsegs):
    """:meth:`MapQueries.points_on_drivable`, compiled: per point, the lane segments of its grid
    cell (distance to the centre line <= half the lane width, as :func:`point_segment_distance`),
    then the junctions whose bbox holds it (crossing-number test of the polygon)."""
    n = p.shape[0]
    out = np.zeros(n, np.bool_)
    for q in range(n):
        x, y = p[q, 0], p[q, 1]
        c = _cell_of(x, y, lcell, lorigin, lnx, lny)
        if c >= 0:
            for k in range(lstart[c], lstart[c + 1]):
                s = lseg[k]
                ax, ay = lane_segs[s, 0, 0], lane_segs[s, 0, 1]
                abx, aby = lane_segs[s, 1, 0] - ax, lane_segs[s, 1, 1] - ay
                den = max(abx * abx + aby * aby, 1e-12)
                t = min(max(((x - ax) * abx + (y - ay) * aby) / den, 0.0), 1.0)
                dx, dy = x - (ax + t * abx), y - (ay + t * aby)
                if np.sqrt(dx * dx + dy * dy) <= bound[s]:
                    out[q] = True
                    break
        if out[q]:
            continue
        c = _cell_of(x, y, jcell, jorigin, jnx, jny)
        if c < 0:
            continue
        for k in range(jstart[c], jstart[c + 1]):
            j = jseg[k]
            if x < jbox[j, 0] or x > jbox[j, 2] or y < jbox[j, 1] or y > jbox[j, 3]:
                continue
            crossings = 0
            for e in range(joff[j], joff[j + 1]):
                ax, ay = jsegs[e, 0, 0], jsegs[e, 0, 1]
                bx, by = jsegs[e, 1, 0], jsegs[e, 1, 1]
                if (ay > y) != (by > y):
                    if x < ax + (y - ay) * (bx - ax) / (by - ay):
                        crossings += 1
            if crossings % 2 == 1:
                out[q] = True
                break
    return out


class MapQueries:
    """Queries on one :class:`VectorMap` (indexes built once)."""

    def __init__(self, vm: VectorMap, cell: float = 8.0):
        self.vm = vm
        drv = np.nonzero(vm.lane_drivable)[0]
        self._lane_segs, self._lane_owner = _segments_of(vm.lane_off, vm.lane_pts, drv)
        half = 0.5 * vm.lane_width[self._lane_owner]
        self._lane_grid = _SegmentGrid(self._lane_segs, cell, pad=half)
        self._lane_half_width = np.ascontiguousarray(half + 1e-9)  # the test's bound per segment [m]
        yel = np.nonzero(vm.bnd_type == YELLOW)[0]
        self._yellow_segs, _ = _segments_of(vm.bnd_off, vm.bnd_pts, yel)
        self._yellow_grid = _SegmentGrid(self._yellow_segs, cell)
        jid = np.arange(len(vm.junction_ids))
        closed_off = vm.junction_off
        jsegs, jowner = [], []
        for j in jid:
            p = vm.junction_pts[closed_off[j]:closed_off[j + 1]]
            q = np.concatenate([p, p[:1]])
            jsegs.append(np.stack([q[:-1], q[1:]], axis=1))
            jowner.append(np.full(len(p), j))
        self._junction_segs = np.concatenate(jsegs) if jsegs else np.zeros((0, 2, 2))
        self._junction_owner = np.concatenate(jowner) if jowner else np.zeros(0, np.int64)
        jl = [vm.junction_pts[closed_off[j]:closed_off[j + 1]] for j in jid]
        self._junction_box = np.array([[p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()]
                                       for p in jl]).reshape(-1, 4)
        # the junction bboxes as degenerate "segments" (diagonals) for the grid index
        self._junction_grid = _SegmentGrid(self._junction_box.reshape(-1, 2, 2), cell)
        st = vm.stop_pts
        self._stop_grid = _SegmentGrid(st, cell)
        # each stop line's direction of travel: its lane's last centre-line segment
        end = vm.lane_off[vm.stop_lane + 1]
        self.stop_direction = (vm.lane_pts[end - 1] - vm.lane_pts[end - 2]).reshape(-1, 2)  # (S, 2)
        self._stops_of_lane: dict[int, list[int]] = {}  # lane index -> its stop lines
        for k, i in enumerate(vm.stop_lane.tolist()):
            self._stops_of_lane.setdefault(int(i), []).append(k)
        # the stop lines of lanes that must yield (static: found once, read at every plan)
        self._yield_stops = np.nonzero(vm.lane_yield[vm.stop_lane])[0].astype(np.int64)

    # --- drivable ---------------------------------------------------------------------------
    def points_on_drivable(self, pts: np.ndarray) -> np.ndarray:
        """Points ``(K, 2)`` [m] -> ``(K,)`` bool: within half a lane width of a drivable lane's
        centre line, or inside a junction polygon.  One compiled pass over the points
        (:func:`_points_on_drivable_kernel`); :meth:`points_on_drivable_reference` is the same
        rule in vectorised numpy."""
        p = np.ascontiguousarray(np.asarray(pts, dtype=np.float64).reshape(-1, 2))
        lg, jg = self._lane_grid, self._junction_grid
        return _points_on_drivable_kernel(
            p, float(lg.cell), lg.origin.astype(np.int64), lg.nx, lg.ny, lg.cell_start, lg.cell_seg,
            np.ascontiguousarray(self._lane_segs), self._lane_half_width,
            float(jg.cell), jg.origin.astype(np.int64), jg.nx, jg.ny, jg.cell_start, jg.cell_seg,
            np.ascontiguousarray(self._junction_box), self.vm.junction_off.astype(np.int64),
            np.ascontiguousarray(self._junction_segs))

    def points_on_drivable_reference(self, pts: np.ndarray) -> np.ndarray:
        """:meth:`points_on_drivable` in vectorised numpy (the reference the kernel is tested on)."""
        p = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        out = np.zeros(len(p), dtype=bool)
        qi, si = self._lane_grid.pairs(p, 0.0)
        if len(qi):
            d = point_segment_distance(p[qi], self._lane_segs[si, 0], self._lane_segs[si, 1])
            ok = d <= 0.5 * self.vm.lane_width[self._lane_owner[si]] + 1e-9
            out[qi[ok]] = True
        rest = np.nonzero(~out)[0]
        if len(rest):
            out[rest] = self.points_in_junction(p[rest])
        return out

    def points_in_junction(self, pts: np.ndarray) -> np.ndarray:
        """Points ``(K, 2)`` [m] -> ``(K,)`` bool: inside a junction polygon (the junction half of
        :meth:`points_on_drivable`)."""
        p = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        out = np.zeros(len(p), dtype=bool)
        qi, ji = self._junction_grid.pairs(p, 0.0)
        bx = self._junction_box[ji]
        q = p[qi]
        inb = (q[:, 0] >= bx[:, 0]) & (q[:, 0] <= bx[:, 2]) & (q[:, 1] >= bx[:, 1]) & (q[:, 1] <= bx[:, 3])
        qi, ji = qi[inb], ji[inb]
        if len(qi):
            out[qi[self._inside_junction(p[qi], ji)]] = True
        return out

    def _inside_junction(self, q: np.ndarray, ji: np.ndarray) -> np.ndarray:
        """Crossing-number test of points ``q`` ``(K, 2)`` against junction polygons ``ji`` ``(K,)``."""
        off = self.vm.junction_off
        n = off[ji + 1] - off[ji]
        k = np.repeat(np.arange(len(q)), n)
        e = np.repeat(off[ji], n) + np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
        a, b = self._junction_segs[e, 0], self._junction_segs[e, 1]
        y, x = q[k, 1], q[k, 0]
        straddle = (a[:, 1] > y) != (b[:, 1] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = a[:, 0] + (y - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        hit = straddle & (x < xc)
        return (np.bincount(k, weights=hit, minlength=len(q)) % 2) == 1

    def on_drivable(self, footprints: np.ndarray) -> np.ndarray:
        """Footprints ``(..., 5)`` -> ``(...)`` bool: the centre and all four corners are on the
        drivable area (lanes allowing a motor vehicle, or a junction)."""
        b = np.asarray(footprints, dtype=np.float64)
        lead = b.shape[:-1]
        b = b.reshape(-1, 5)
        pts = np.concatenate([box_corners(b), b[:, None, :2]], axis=1)  # (K, 5, 2)
        ok = self.points_on_drivable(pts.reshape(-1, 2)).reshape(-1, 5).all(axis=1)
        return ok.reshape(lead)

    # --- solid yellow -----------------------------------------------------------------------
    def touches_solid_yellow(self, footprints: np.ndarray) -> np.ndarray:
        """Footprints ``(..., 5)`` (e.g. ``(K, 5)`` or trajectories ``(N, T, 5)``) -> ``(...)``
        bool: the box touches or crosses a solid-yellow (opposite-direction) line."""
        b = np.asarray(footprints, dtype=np.float64)
        lead = b.shape[:-1]
        b = b.reshape(-1, 5)
        out = np.zeros(len(b), dtype=bool)
        qi, si = self._yellow_grid.pairs(b[:, :2], 0.5 * np.hypot(b[:, 2], b[:, 3]))
        if len(qi):
            d = _footprint_pairs_distance(b, self._yellow_segs, qi, si)
            out[qi[d <= 0.0]] = True
        return out.reshape(lead)

    # --- lanes ------------------------------------------------------------------------------
    def lanes_overlapping(self, footprint: np.ndarray) -> list[str]:
        """Ids of the drivable lanes (junction lanes included) whose area ``footprint`` ``(5,)``
        overlaps, sorted."""
        b = np.asarray(footprint, dtype=np.float64).reshape(1, 5)
        qi, si = self._lane_grid.pairs(b[:, :2], 0.5 * np.hypot(b[0, 2], b[0, 3]))
        if not len(qi):
            return []
        d = _footprint_pairs_distance(b, self._lane_segs, qi, si)
        owner = self._lane_owner[si]
        hit = d < 0.5 * self.vm.lane_width[owner] - 1e-6
        return sorted({str(self.vm.lane_ids[i]) for i in owner[hit]})

    def lane_directions_near(self, pts: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The drivable lanes' centre-line segments (junction lanes included) within ``radius``
        [m] of points ``(K, 2)``: ``(query, direction, distance)``, one entry per (point,
        segment) pair, ``direction`` the segment's heading [rad] in the direction of travel."""
        p = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        qi, si = self._lane_grid.pairs(p, float(radius))
        if not len(qi):
            return qi, np.zeros(0), np.zeros(0)
        a, b = self._lane_segs[si, 0], self._lane_segs[si, 1]
        d = point_segment_distance(p[qi], a, b)
        ab = b - a
        ok = (d <= radius) & (np.hypot(ab[:, 0], ab[:, 1]) > 1e-6)  # a zero-length one has no direction
        return qi[ok], np.arctan2(ab[ok, 1], ab[ok, 0]), d[ok]

    def route_lanes(self, route_edges: Sequence[str]) -> list[str]:
        """Lane ids of the route (every lane of each edge and the junction lanes between them)."""
        return [str(self.vm.lane_ids[i]) for i in route_lane_indices(self.vm, route_edges)]

    # --- red stop lines ---------------------------------------------------------------------
    def red_stop_lines(self, signals: Sequence[SignalLink]) -> np.ndarray:
        """Indices into ``vm.stop_lane`` of stop lines whose every signalled link is red
        (``r`` or ``u``) in ``signals``."""
        vm = self.vm
        state: dict[int, set[str]] = {}
        for s in signals:
            i = vm.lane_lookup.get(s.in_lane)
            if i is not None:
                state.setdefault(i, set()).add(s.state)
        stops = [k for i, st in state.items() if st and st <= RED_STATES for k in self._stops_of_lane.get(i, ())]
        return np.array(sorted(stops), dtype=np.int64)

    def yield_stop_lines(self) -> np.ndarray:
        """Indices into ``vm.stop_lane`` of the stop lines of lanes that must yield at an
        unsignalised junction (``vm.lane_yield``: the side road of a priority junction)."""
        return self._yield_stops

    def crosses_red_stop_line(self, path_xy: np.ndarray, signals: Sequence[SignalLink]) -> np.ndarray:
        """Paths ``(T, 2)`` or ``(N, T, 2)`` [m] -> ``(T,)`` / ``(N, T)`` bool: element ``t`` is True
        when the step ``path[t-1] -> path[t]`` crosses, in the lane's direction of travel, the stop
        line of a lane whose signal is red (every link of that lane ``r``/``u``); ``t = 0`` is False.
        ``.any(-1)`` gives one answer per path."""
        p = np.asarray(path_xy, dtype=np.float64)
        single = p.ndim == 2
        p = p.reshape((-1,) + p.shape[-2:])
        n, t = p.shape[:2]
        out = np.zeros((n, t), dtype=bool)
        red = self.red_stop_lines(signals)
        if len(red) == 0 or t < 2:
            return out[0] if single else out
        a = p[:, :-1].reshape(-1, 2)
        b = p[:, 1:].reshape(-1, 2)
        mid = 0.5 * (a + b)
        rad = 0.5 * np.linalg.norm(b - a, axis=1)
        qi, si = self._stop_grid.pairs(mid, rad)
        keep = np.isin(si, red)
        qi, si = qi[keep], si[keep]
        if len(qi):
            st = self.vm.stop_pts[si]
            hit = segments_intersect(a[qi], b[qi], st[:, 0], st[:, 1])
            hit &= np.sum((b[qi] - a[qi]) * self.stop_direction[si], axis=1) > 0
            flat = np.zeros(len(a), dtype=bool)
            flat[qi[hit]] = True
            out[:, 1:] = flat.reshape(n, t - 1)
        return out[0] if single else out


def lane_tail(vm: VectorMap, i: int, length: float) -> np.ndarray:
    """The last ``length`` [m] of lane ``i``'s centre line, ``(Q, 2)`` [m]."""
    return polyline_tail(vm.lane_polyline(i), length)
