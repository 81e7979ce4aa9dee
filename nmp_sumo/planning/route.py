"""The route reference path: one lane's centre line per route edge, joined through the junctions.

:func:`route_path` picks, for every edge of the route, a lane from which the rest of the route
can be driven (a backward pass over the connections), follows the internal (junction) lanes of
the connection to the next edge, and concatenates the centre lines into one polyline with arc
length ``s`` [m].  The path carries what the rule-based planners need along it:

- ``speed_limit`` per vertex [m/s]: the lane speed limit, capped in curves at
  ``sqrt(max_lateral_accel / |kappa|)`` (a bend is taken at a comfortable lateral acceleration);
- ``controls``: one :class:`PathControl` per junction entry (the stop line at the end of the
  lane before the junction, its traffic light and link index, or its unsignalised link state);
- the path goes on ``extension`` metres straight past the route's end, so that the ego drives
  through its arrival point instead of braking for it.

Everything is world frame (SUMO network x/y [m]); the reference point is the ego's box centre.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from nmp_sumo.sensors.hdmap.vector import YIELD_STATES, VectorMap, junction_of, via_chain


@dataclass(frozen=True)
class PathControl:
    """A junction entry along the path: the stop line at arc length ``s`` [m]."""

    s: float  # [m] arc length of the stop line (end of the lane before the junction)
    from_lane: str
    via_lane: str  # first internal lane ('' when the connection has none)
    junction: str  # junction id ('' when unknown)
    tls_id: str  # '' when unsignalised
    tls_index: int  # index into the light's state string, -1 when unsignalised
    link_state: str  # the net's static link state (M, m, s, w, =, O, o, ...)
    s_exit: float  # [m] arc length where the path leaves the junction

    @property
    def must_yield(self) -> bool:
        """Unsignalised minor link (yield / stop / all-way stop / right-before-left)."""
        return not self.tls_id and self.link_state in YIELD_STATES


@dataclass(frozen=True)
class RoutePath:
    """A reference polyline along the route.  ``K`` vertices."""

    xy: np.ndarray  # (K, 2) [m]
    s: np.ndarray  # (K,) [m] arc length, s[0] = 0
    heading: np.ndarray  # (K,) [rad] of the segment leaving each vertex
    speed_limit: np.ndarray  # (K,) [m/s] lane limit, capped in curves
    advisory: np.ndarray  # (K,) [m/s] speed_limit with the braking before each cap (comfort decel)
    lanes: tuple[str, ...]  # the lanes in order (normal and internal)
    lane_s: np.ndarray  # (len(lanes),) [m] arc length where each lane begins
    controls: tuple[PathControl, ...]
    route_end: float  # [m] arc length of the route's end (the path goes on straight after it)

    @property
    def length(self) -> float:
        return float(self.s[-1])

    def lane_at(self, s: float) -> str:
        k = int(np.clip(np.searchsorted(self.lane_s, s, side="right") - 1, 0, len(self.lanes) - 1))
        return self.lanes[k]

    def interp(self, s: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Positions ``(..., 2)`` [m] and headings ``(...)`` [rad] at arc lengths ``s``
        (clamped to the path)."""
        s = np.clip(np.asarray(s, dtype=np.float64), 0.0, self.s[-1])
        x = np.interp(s, self.s, self.xy[:, 0])
        y = np.interp(s, self.s, self.xy[:, 1])
        k = np.clip(np.searchsorted(self.s, s, side="right") - 1, 0, len(self.s) - 2)
        return np.stack([x, y], axis=-1), self.heading[k]

    def speed_limit_at(self, s: np.ndarray | float) -> np.ndarray:
        """The lane speed limit (capped in curves) [m/s] at arc lengths ``s``."""
        return self.speed_limit[self._index(s)]

    def advisory_at(self, s: np.ndarray | float) -> np.ndarray:
        """The desired speed [m/s] at ``s``: the limit, lowered ahead of curves so that a
        comfortable deceleration reaches each curve's cap."""
        return self.advisory[self._index(s)]

    def _index(self, s) -> np.ndarray:
        return np.clip(np.searchsorted(self.s, np.asarray(s, dtype=np.float64), side="right") - 1,
                       0, len(self.s) - 1)

    def project(self, pts: np.ndarray, s_hint: float | None = None, window: float = 60.0
                ) -> tuple[np.ndarray, np.ndarray]:
        """Points ``(N, 2)`` -> arc length ``(N,)`` [m] of the nearest path point and signed
        lateral offset ``(N,)`` [m] (+ left of the direction of travel).  With ``s_hint`` only the
        part ``[s_hint - window, s_hint + window]`` is searched (a path that passes a point twice
        projects it onto the nearer pass)."""
        p = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
        a, b = self.xy[:-1], self.xy[1:]
        if s_hint is not None:
            keep = (self.s[1:] >= s_hint - window) & (self.s[:-1] <= s_hint + window)
            idx = np.flatnonzero(keep)
            if len(idx) == 0:
                idx = np.arange(len(a))
        else:
            idx = np.arange(len(a))
        a, b = a[idx], b[idx]
        d = b - a
        L2 = np.maximum(np.sum(d * d, axis=1), 1e-12)
        rel = p[:, None, :] - a[None]  # (N, S, 2)
        u = np.clip(np.sum(rel * d[None], axis=2) / L2[None], 0.0, 1.0)
        foot = a[None] + u[..., None] * d[None]
        dist2 = np.sum((p[:, None, :] - foot) ** 2, axis=2)
        j = np.argmin(dist2, axis=1)
        n = np.arange(len(p))
        seg = idx[j]
        s = self.s[seg] + u[n, j] * np.sqrt(L2[j])
        cross = d[j, 0] * rel[n, j, 1] - d[j, 1] * rel[n, j, 0]
        lat = np.sign(cross) * np.sqrt(dist2[n, j])
        return s, lat


def _good_lanes(vm: VectorMap, route_edges: Sequence[str]) -> list[list[int]]:
    """Per edge, the drivable lanes from which the next edge's usable lanes are reached without
    a lane change; where no lane of an edge reaches them, every lane that reaches the next edge
    at all (a lane change on the next edge follows)."""
    lanes_of = []
    for e in route_edges:
        if e not in vm.edge_lanes:
            raise ValueError(f"route_edges: unknown edge {e!r} in {vm.net_path}")
        lanes_of.append([i for i in vm.edge_lanes[e] if vm.lane_drivable[i]])
    good: list[list[int]] = [[] for _ in lanes_of]
    good[-1] = list(lanes_of[-1])
    for k in range(len(lanes_of) - 2, -1, -1):
        for target in (set(good[k + 1]), set(lanes_of[k + 1])):
            good[k] = [i for i in lanes_of[k]
                       if any(int(vm.link_to[c]) in target for c in vm.links_from.get(i, ()))]
            if good[k]:
                break
        if not good[k]:
            raise ValueError(f"route_edges: no lane of {route_edges[k]!r} connects to {route_edges[k + 1]!r}")
    return good


def _lane_change(a: np.ndarray, b: np.ndarray, start: float = 0.1, end: float = 0.6) -> np.ndarray:
    """Centre line that starts on polyline ``a`` and ends on ``b`` (two lanes of one edge),
    blending over the fraction ``[start, end]`` of the length with a smoothstep."""
    def resample(p: np.ndarray, u: np.ndarray) -> np.ndarray:
        d = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])
        d = d / max(d[-1], 1e-9)
        return np.stack([np.interp(u, d, p[:, 0]), np.interp(u, d, p[:, 1])], axis=1)
    length = max(np.hypot(*np.diff(a, axis=0).T).sum(), 1.0)
    u = np.linspace(0.0, 1.0, max(int(np.ceil(length / 2.0)), 2) + 1)
    w = np.clip((u - start) / (end - start), 0.0, 1.0)
    w = w * w * (3 - 2 * w)
    return (1 - w)[:, None] * resample(a, u) + w[:, None] * resample(b, u)


def route_path(vm: VectorMap, route_edges: Sequence[str], start_lane: str | None = None,
               start_edge_index: int = 0, max_lateral_accel: float = 2.5, extension: float = 40.0,
               spacing: float = 1.0, comfort_decel: float = 1.5) -> RoutePath:
    """The reference path of ``route_edges[start_edge_index:]``, starting on ``start_lane`` when
    it can drive the rest of the route (else on the usable lane nearest to it by lane index).
    ``max_lateral_accel`` [m/s^2] caps the speed in curves, ``comfort_decel`` [m/s^2] is the
    braking assumed before each cap, ``extension`` [m] the straight run past the route's end,
    ``spacing`` [m] the vertex spacing.

    ``ValueError`` names an unknown edge or a route whose edges do not connect.
    """
    route_edges = list(route_edges)[start_edge_index:]
    if not route_edges:
        raise ValueError("route_edges: empty route")
    good = _good_lanes(vm, route_edges)
    lane = good[0][0]
    if start_lane is not None and start_lane in vm.lane_lookup:
        li = vm.lane_lookup[start_lane]
        if str(vm.lane_edge[li]) == route_edges[0] and vm.lane_drivable[li]:
            lane = li  # a lane change along the first edge follows when it cannot go on

    def nearest(options: list[int], li: int) -> int:
        return min(options, key=lambda i: abs(int(vm.lane_index[i]) - int(vm.lane_index[li])))

    seq: list[int] = []
    change_from: dict[int, int] = {}  # position in seq -> lane it changes from along its edge
    entries: list[tuple[int, int, int]] = []  # (position in seq of from-lane, connection, #via)
    for k in range(len(route_edges)):
        if lane not in good[k]:
            change_from[len(seq)] = lane
            lane = nearest(good[k], lane)
        seq.append(lane)
        if k + 1 == len(route_edges):
            break
        target = set(good[k + 1])
        cands = [c for c in vm.links_from.get(lane, ()) if int(vm.link_to[c]) in target] or \
                [c for c in vm.links_from.get(lane, ()) if str(vm.lane_edge[int(vm.link_to[c])]) == route_edges[k + 1]]
        c = min(cands, key=lambda c: abs(int(vm.lane_index[int(vm.link_to[c])]) - int(vm.lane_index[lane])))
        vias = via_chain(vm, c)
        entries.append((len(seq) - 1, c, len(vias)))
        seq += vias
        lane = int(vm.link_to[c])
    pts, lane_start, lane_speed = [], [], []
    n = 0
    last = np.zeros(2)
    for pos, i in enumerate(seq):
        p = vm.lane_polyline(i)
        if pos in change_from:
            p = _lane_change(vm.lane_polyline(change_from[pos]), p)
        if n and len(p) and np.hypot(*(p[0] - last)) < 1e-3:
            p = p[1:]
            lane_start.append(n - 1)  # the shared vertex
        else:
            lane_start.append(n)
        if len(p):
            last = p[-1]
        pts.append(p if len(p) else np.zeros((0, 2)))
        lane_speed.append(np.full(len(p), float(vm.lane_speed[i])))
        n += len(p)
    xy = np.concatenate(pts)
    spd = np.concatenate(lane_speed)
    # drop repeated vertices
    keep = np.ones(len(xy), dtype=bool)
    keep[1:] = np.hypot(*np.diff(xy, axis=0).T) > 1e-3
    idx_map = np.cumsum(keep) - 1
    xy, spd = xy[keep], spd[keep]
    lane_start = [int(idx_map[min(v, len(idx_map) - 1)]) for v in lane_start]
    seg = np.diff(xy, axis=0)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
    route_end = float(s[-1])
    lane_s_raw = s[np.array(lane_start)]
    # resample every `spacing` metres (the vertices of straight lanes can be 100 m apart)
    s_new = np.unique(np.concatenate([np.arange(0.0, route_end, spacing), lane_s_raw, [route_end]]))
    k = np.clip(np.searchsorted(s, s_new, side="right") - 1, 0, len(s) - 1)
    spd = spd[k]
    xy = np.stack([np.interp(s_new, s, xy[:, 0]), np.interp(s_new, s, xy[:, 1])], axis=1)
    s = s_new
    lane_start = [int(np.searchsorted(s, v)) for v in lane_s_raw]
    seg = np.diff(xy, axis=0)
    # straight extension past the route's end
    if extension > 0 and len(xy) >= 2:
        d = seg[-1] / max(np.hypot(*seg[-1]), 1e-9)
        xy = np.concatenate([xy, xy[-1:] + extension * d[None]])
        spd = np.concatenate([spd, spd[-1:]])
        s = np.concatenate([s, [route_end + extension]])
    seg = np.diff(xy, axis=0)
    heading = np.arctan2(seg[:, 1], seg[:, 0])
    heading = np.concatenate([heading, heading[-1:]])
    limit = _curve_limited(s, heading, spd, max_lateral_accel)
    advisory = limit.copy()
    ds = np.diff(s)
    for k in range(len(s) - 2, -1, -1):
        advisory[k] = min(advisory[k], np.sqrt(advisory[k + 1] ** 2 + 2.0 * comfort_decel * ds[k]))
    lane_s = s[np.array(lane_start)]
    lanes = tuple(str(vm.lane_ids[i]) for i in seq)
    controls = []
    for pos, c, nvia in entries:
        from_lane = seq[pos]
        via = seq[pos + 1] if nvia else -1
        s_stop = float(lane_s[pos + 1]) if pos + 1 < len(lane_s) else float(s[-1])
        s_exit = float(lane_s[pos + 1 + nvia]) if pos + 1 + nvia < len(lane_s) else float(s[-1])
        via_id = str(vm.lane_ids[via]) if via >= 0 else ""
        controls.append(PathControl(s_stop, str(vm.lane_ids[from_lane]), via_id, junction_of(via_id),
                                    str(vm.link_tls[c]), int(vm.link_tls_index[c]),
                                    str(vm.link_state[c]), s_exit))
    return RoutePath(xy, s, heading, limit, advisory, lanes, lane_s, tuple(controls), route_end)


def _curve_limited(s: np.ndarray, heading: np.ndarray, lane_speed: np.ndarray,
                   max_lateral_accel: float, window: float = 4.0) -> np.ndarray:
    """Lane speed capped at ``sqrt(a_lat / |kappa|)``, the curvature averaged over ``window`` [m]."""
    unwrapped = np.unwrap(heading)
    lo = np.interp(s - 0.5 * window, s, unwrapped)
    hi = np.interp(s + 0.5 * window, s, unwrapped)
    kappa = np.abs(hi - lo) / window
    cap = np.sqrt(max_lateral_accel / np.maximum(kappa, 1e-6))
    return np.minimum(lane_speed, cap)


class RouteFollower:
    """Keeps one ego's :class:`RoutePath` across replanning steps and locates the ego on it.

    The path is rebuilt from the ego's lane only when the ego is more than ``rebuild_offset``
    [m] off it or past its end (a lane change that the path itself contains is not a reason).
    """

    def __init__(self, vm: VectorMap, rebuild_offset: float = 2.5) -> None:
        self.vm = vm
        self.rebuild_offset = rebuild_offset
        self.path: RoutePath | None = None
        self._route: tuple[str, ...] = ()
        self._s = 0.0

    def reset(self) -> None:
        self.path, self._route, self._s = None, (), 0.0

    def locate(self, x: float, y: float, lane: str, route_edges: Sequence[str],
               route_index: int) -> tuple[RoutePath, float, float]:
        """(path, arc length [m], signed lateral offset [m]) of the ego box centre ``(x, y)``."""
        route_edges = tuple(route_edges)
        p = self.path
        if p is not None and route_edges == self._route:
            s, lat = p.project(np.array([[x, y]]), s_hint=self._s)
            if abs(lat[0]) <= self.rebuild_offset and s[0] < p.length - 1.0:
                self._s = float(s[0])
                return p, float(s[0]), float(lat[0])
        idx = int(np.clip(route_index, 0, max(len(route_edges) - 1, 0)))
        edge = lane.rsplit("_", 1)[0] if lane and not lane.startswith(":") else ""
        if edge and edge in route_edges[idx:]:
            idx = route_edges.index(edge, idx)
        self.path = p = route_path(self.vm, route_edges, lane or None, idx)
        self._route = route_edges
        s, lat = p.project(np.array([[x, y]]), s_hint=None)
        self._s = float(s[0])
        return p, float(s[0]), float(lat[0])
