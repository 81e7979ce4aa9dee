"""The M-channel BEV map raster: static channels rendered once per net in world pixels, then per
frame one ``cv2.warpAffine`` (nearest) of the static stack into the ego-centred, rotated crop and
the dynamic channels (traffic-light state, route) drawn with ``cv2.fillPoly``.

World pixels: the net's bounding box at the grid's resolution ``res = grid.voxel``; world pixel
``(u, v)`` (column, row) has its centre at ``x = x0 + (u + 0.5) res``, ``y = y1 - (v + 0.5) res``
(row 0 = north).  The eight binary static channels are bit-packed into one ``uint8`` plane and the
speed limit is a second plane; both live in lazily rendered ``tile_px``-square tiles, so a
4 km city at 0.2 m costs only the tiles the ego visits.

Output: ``(M, H, W)`` uint8, channels of :mod:`nmp_sumo.sensors.hdmap.channels`, rows/columns per the BEV
convention of :mod:`nmp_sumo.config` (row 0 = far front, column 0 = far left).
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from nmp_sumo.config import GridConfig
from nmp_sumo.sensors.hdmap import channels as ch
from nmp_sumo.sensors.hdmap.polyline import lane_polygon, polyline_tail, vertex_normals
from nmp_sumo.sensors.hdmap.queries import route_lane_indices
from nmp_sumo.sensors.hdmap.vector import DASHED, NORMAL, SOLID, YELLOW, VectorMap
from nmp_sumo.sim.state import SignalLink

_SHIFT = 4  # fixed-point bits of the points handed to OpenCV
_ONE = 1 << _SHIFT


@dataclass(frozen=True)
class RasterConfig:
    """How the map is drawn."""

    signal_tail: float = 6.0  # [m] length of a lane's end lit by its signal / yield state
    speed_norm: float = 40.0  # [m/s] speed limit drawn as 255
    full_render_px: int = 40_000_000  # [px] nets up to this world size are rendered whole at once
    tile_px: int = 512  # [px] side of a lazily rendered world tile (larger nets)
    max_tiles: int = 256  # tiles kept in memory (LRU)

    def __post_init__(self) -> None:
        if not self.signal_tail > 0:
            raise ValueError(f"signal_tail: must be > 0 [m], got {self.signal_tail}")
        if not self.speed_norm > 0:
            raise ValueError(f"speed_norm: must be > 0 [m/s], got {self.speed_norm}")
        if self.tile_px < 16:
            raise ValueError(f"tile_px: must be >= 16 [px], got {self.tile_px}")
        if self.full_render_px < 0:
            raise ValueError(f"full_render_px: must be >= 0 [px], got {self.full_render_px}")
        if self.max_tiles < 4:
            raise ValueError(f"max_tiles: must be >= 4, got {self.max_tiles}")


class _Layer:
    """Polylines/polygons (CSR, world metres) drawn into one bit (or the speed plane)."""

    def __init__(self, polys: list[np.ndarray], fill: bool, bit: int = -1,
                 values: np.ndarray | None = None):
        self.fill = fill
        self.bit = bit
        polys = [p for p in polys if len(p) >= 2]
        self.off = np.concatenate([[0], np.cumsum([len(p) for p in polys])]).astype(np.int64)
        self.pts = np.concatenate(polys) if polys else np.zeros((0, 2))
        self.bbox = np.array([[p[:, 0].min(), p[:, 1].min(), p[:, 0].max(), p[:, 1].max()]
                              for p in polys]).reshape(-1, 4)
        self.values = values

    def select(self, box: np.ndarray) -> np.ndarray:
        b = self.bbox
        return np.nonzero((b[:, 2] >= box[0]) & (b[:, 0] <= box[2]) &
                          (b[:, 3] >= box[1]) & (b[:, 1] <= box[3]))[0]


class _Polys:
    """Per-lane polygons (world metres, CSR) with a bounding circle each, for per-frame drawing."""

    def __init__(self, polys: list[np.ndarray]):
        self.off = np.concatenate([[0], np.cumsum([len(p) for p in polys])]).astype(np.int64)
        self.pts = np.concatenate(polys) if polys else np.zeros((0, 2))
        lo = np.array([p.min(axis=0) if len(p) else (0.0, 0.0) for p in polys]).reshape(-1, 2)
        hi = np.array([p.max(axis=0) if len(p) else (0.0, 0.0) for p in polys]).reshape(-1, 2)
        self.centre = 0.5 * (lo + hi)
        self.radius = 0.5 * np.linalg.norm(hi - lo, axis=1)

    def gather(self, idx: np.ndarray, ego_xy: np.ndarray, reach: float) -> list[tuple[int, int]]:
        """(start, stop) point ranges of the polygons ``idx`` within ``reach`` [m] of the ego."""
        idx = np.asarray(idx, dtype=np.int64)
        if len(idx) == 0:
            return []
        near = np.linalg.norm(self.centre[idx] - ego_xy, axis=1) <= reach + self.radius[idx]
        idx = idx[near]
        return list(zip(self.off[idx].tolist(), self.off[idx + 1].tolist()))


class MapRasterizer:
    """Renders the map of one net for one grid.  ``render`` is the per-frame call."""

    def __init__(self, vector_map: VectorMap, grid: GridConfig, config: RasterConfig = RasterConfig()):
        self.vm = vm = vector_map
        self.grid = grid
        self.config = config
        self.res = grid.voxel
        margin = 2.0
        self.x0 = float(vm.bounds[0]) - margin
        self.y1 = float(vm.bounds[3]) + margin
        self.reach = 0.5 * np.hypot(grid.x_max - grid.x_min, grid.y_max - grid.y_min) + \
            np.hypot(0.5 * (grid.x_max + grid.x_min), 0.5 * (grid.y_max + grid.y_min))
        self._tiles: OrderedDict[tuple[int, int], np.ndarray] = OrderedDict()
        self._window_key: tuple[int, int, int, int] | None = None
        self._window: tuple[np.ndarray, np.ndarray] | None = None
        self._packed = np.empty((grid.H, grid.W), dtype=np.uint8)  # per-frame scratch

        drv = np.nonzero(vm.lane_drivable)[0]
        normal = [i for i in drv if vm.lane_kind[i] == NORMAL]
        lane_poly = {int(i): lane_polygon(vm.lane_polyline(i), vm.lane_width[i]) for i in drv}
        junctions = [vm.junction_polygon(j) for j in range(len(vm.junction_ids))]
        tail = config.signal_tail

        def tail_poly(i: int) -> np.ndarray:
            return lane_polygon(polyline_tail(vm.lane_polyline(i), tail), vm.lane_width[i])

        def bnds(kind: int) -> list[np.ndarray]:
            return [vm.boundary_polyline(b) for b in np.nonzero(vm.bnd_type == kind)[0]]

        order = sorted(drv.tolist(), key=lambda i: vm.lane_speed[i])  # faster lanes drawn last
        speed_val = np.round(255.0 * np.minimum(vm.lane_speed[order] / config.speed_norm, 1.0))
        self._layers = [
            _Layer([lane_poly[i] for i in drv.tolist()] + junctions, True, ch.DRIVABLE),
            _Layer(junctions, True, ch.INTERSECTION),
            _Layer([vm.lane_polyline(i) for i in normal], False, ch.LANE_CENTRE),
            _Layer(bnds(DASHED), False, ch.DASHED_BOUNDARY),
            _Layer(bnds(SOLID), False, ch.SOLID_BOUNDARY),
            _Layer(bnds(YELLOW), False, ch.SOLID_YELLOW),
            _Layer(list(vm.stop_pts), False, ch.STOP_LINE),
            _Layer([tail_poly(i) for i in np.nonzero(vm.lane_yield & vm.lane_drivable)[0]], True,
                   ch.YIELD),
        ]
        self._speed = _Layer([lane_poly[i] for i in order], True, -1, speed_val.astype(np.uint8))

        # dynamic: per-lane polygons in world metres, indexed by lane (empty for non-drivable)
        L = vm.num_lanes
        self._lane_polys = _Polys([lane_poly.get(i, np.zeros((0, 2))) for i in range(L)])
        signalled = set(vm.link_from[vm.link_tls != ""].tolist()) if len(vm.link_tls) else set()
        self._tail_polys = _Polys([tail_poly(i) if i in signalled else np.zeros((0, 2))
                                   for i in range(L)])
        self._route_cache: dict[tuple[str, ...], np.ndarray] = {}
        self._connector_links, self._connector_quads = connector_quads(vm)
        # small nets: the whole world raster at once (one window, never re-assembled)
        self.world_shape = (int(np.ceil((self.y1 - float(vm.bounds[1]) + margin) / self.res)),
                            int(np.ceil((float(vm.bounds[2]) + margin - self.x0) / self.res)))
        self._whole = self.world_shape[0] * self.world_shape[1] <= config.full_render_px
        if self._whole:
            world = self._render_region(0, 0, self.world_shape[1], self.world_shape[0])
            self._window = (np.ascontiguousarray(world[..., 0]), np.ascontiguousarray(world[..., 1]))

    # --- world tiles ------------------------------------------------------------------------
    def _to_world_px(self, pts: np.ndarray, origin_u: float, origin_v: float) -> np.ndarray:
        u = (pts[:, 0] - self.x0) / self.res - 0.5 - origin_u
        v = (self.y1 - pts[:, 1]) / self.res - 0.5 - origin_v
        return np.round(np.stack([u, v], axis=1) * _ONE).astype(np.int32)

    def _render_tile(self, tu: int, tv: int) -> np.ndarray:
        """Tile ``(T, T, 2)`` uint8: plane 0 the bit-packed binary channels, plane 1 the speed."""
        T = self.config.tile_px
        return self._render_region(tu * T, tv * T, T, T)

    def _render_region(self, ou: int, ov: int, w: int, h: int) -> np.ndarray:
        """World pixels ``[ov, ov + h) x [ou, ou + w)`` as ``(h, w, 2)`` uint8 (packed, speed)."""
        out = np.zeros((h, w, 2), dtype=np.uint8)
        packed = np.zeros((h, w), dtype=np.uint8)
        tmp = np.zeros((h, w), dtype=np.uint8)
        pad = 2 * self.res
        box = np.array([self.x0 + ou * self.res - pad, self.y1 - (ov + h) * self.res - pad,
                        self.x0 + (ou + w) * self.res + pad, self.y1 - ov * self.res + pad])
        for layer in self._layers:
            sel = layer.select(box)
            if len(sel) == 0:
                continue
            polys = [self._to_world_px(layer.pts[layer.off[i]:layer.off[i + 1]], ou, ov) for i in sel]
            tmp[:] = 0
            if layer.fill:
                # one call per polygon: a single call fills overlaps by parity (holes)
                for poly in polys:
                    cv2.fillPoly(tmp, [poly], 255, cv2.LINE_8, _SHIFT)
            else:
                cv2.polylines(tmp, polys, False, 255, 1, cv2.LINE_8, _SHIFT)
            packed[tmp > 0] |= np.uint8(1 << layer.bit)
        out[..., 0] = packed
        sp = self._speed
        sel = sp.select(box)
        speed = np.zeros((h, w), dtype=np.uint8)
        for i in sel:  # ascending speed: the faster lane wins where lanes overlap
            poly = self._to_world_px(sp.pts[sp.off[i]:sp.off[i + 1]], ou, ov)
            cv2.fillPoly(speed, [poly], int(sp.values[i]), cv2.LINE_8, _SHIFT)
        out[..., 1] = speed
        return out

    def _tile(self, tu: int, tv: int) -> np.ndarray:
        key = (tu, tv)
        t = self._tiles.get(key)
        if t is None:
            t = self._render_tile(tu, tv)
            self._tiles[key] = t
            if len(self._tiles) > self.config.max_tiles:
                self._tiles.popitem(last=False)
        else:
            self._tiles.move_to_end(key)
        return t

    def _window_for(self, u0: int, v0: int, u1: int, v1: int) -> tuple[np.ndarray, np.ndarray]:
        """The tiles ``u0..u1 x v0..v1`` side by side: (packed plane, speed plane), contiguous."""
        key = (u0, v0, u1, v1)
        if key != self._window_key:
            T = self.config.tile_px
            shape = ((v1 - v0 + 1) * T, (u1 - u0 + 1) * T)
            packed, speed = np.empty(shape, dtype=np.uint8), np.empty(shape, dtype=np.uint8)
            for tv in range(v0, v1 + 1):
                for tu in range(u0, u1 + 1):
                    tile = self._tile(tu, tv)
                    sl = np.s_[(tv - v0) * T:(tv - v0 + 1) * T, (tu - u0) * T:(tu - u0 + 1) * T]
                    packed[sl] = tile[..., 0]
                    speed[sl] = tile[..., 1]
            self._window, self._window_key = (packed, speed), key
        return self._window

    # --- per frame --------------------------------------------------------------------------
    def crop_affine(self, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
        """``(2, 3)`` map from output pixel ``(col, row)`` to world pixel ``(u, v)``."""
        g, vox, r = self.grid, self.grid.voxel, self.res
        c, s = np.cos(ego_heading), np.sin(ego_heading)
        a = g.x_max - 0.5 * vox  # ego x of row 0's centre
        b = g.y_max - 0.5 * vox  # ego y of column 0's centre
        px, py = float(ego_xy[0]), float(ego_xy[1])
        return np.array([
            [s * vox / r, -c * vox / r, (px + c * a - s * b - self.x0) / r - 0.5],
            [c * vox / r, s * vox / r, (self.y1 - py - s * a - c * b) / r - 0.5],
        ])

    def _ego_px_affine(self, ego_xy: np.ndarray, ego_heading: float) -> tuple[np.ndarray, np.ndarray]:
        """``A (2, 2), t (2,)``: world ``(x, y)`` [m] -> output pixel ``(col, row)`` (OpenCV)."""
        g, vox = self.grid, self.grid.voxel
        c, s = np.cos(ego_heading), np.sin(ego_heading)
        # ex = c dx + s dy, ey = -s dx + c dy; col = (y_max - ey)/vox - .5, row = (x_max - ex)/vox - .5
        A = np.array([[s, -c], [-c, -s]]) / vox
        d = np.asarray(ego_xy, dtype=np.float64)
        t = np.array([g.y_max / vox - 0.5, g.x_max / vox - 0.5]) - A @ d
        return A, t

    def route_indices(self, route_lanes: Sequence[str] | None,
                      route_edges: Sequence[str] | None) -> np.ndarray:
        """Lane indices drawn in the route channel (``route_lanes`` ids and/or the lanes of
        ``route_edges`` from which the route goes on, through their junctions:
        :func:`~nmp_sumo.sensors.hdmap.queries.route_lane_indices`); unknown lane ids are ignored."""
        idx: list[int] = []
        if route_edges:
            key = tuple(route_edges)
            if key not in self._route_cache:
                self._route_cache[key] = np.array(route_lane_indices(self.vm, key), dtype=np.int64)
            idx += self._route_cache[key].tolist()
        if route_lanes:
            look = self.vm.lane_lookup
            idx += [look[k] for k in route_lanes if k in look]
        return np.array(sorted(set(idx)), dtype=np.int64)

    def _fill(self, img: np.ndarray, polys: _Polys, ranges: list[tuple[int, int]],
              A: np.ndarray, t: np.ndarray) -> None:
        if not ranges:
            return
        sl = np.concatenate([np.arange(a, b) for a, b in ranges])
        px = np.round((polys.pts[sl] @ A.T + t) * _ONE).astype(np.int32)
        splits = np.cumsum([b - a for a, b in ranges])[:-1]
        for poly in np.split(px, splits):  # one call each: one call fills overlaps by parity
            cv2.fillPoly(img, [poly], 255, cv2.LINE_8, _SHIFT)

    def render(self, ego_xy: Sequence[float], ego_heading: float,
               signals: Sequence[SignalLink] = (), route_lanes: Sequence[str] | None = None,
               route_edges: Sequence[str] | None = None) -> np.ndarray:
        """The ego-centred map ``(M, H, W)`` uint8 at ``ego_xy`` [m] (box centre, world frame)
        heading ``ego_heading`` [rad], with the live ``signals`` and the ego's route."""
        g = self.grid
        H, W = g.H, g.W
        ego = np.asarray(ego_xy, dtype=np.float64)[:2]
        M = self.crop_affine(ego, ego_heading)
        if self._whole:
            win_packed, win_speed = self._window
        else:
            corners = np.array([[0, 0, 1], [W, 0, 1], [0, H, 1], [W, H, 1]], dtype=np.float64) @ M.T
            T = self.config.tile_px
            u0, v0 = np.floor((corners.min(axis=0) - 1) / T).astype(int)
            u1, v1 = np.floor((corners.max(axis=0) + 1) / T).astype(int)
            win_packed, win_speed = self._window_for(int(u0), int(v0), int(u1), int(v1))
            M[:, 2] -= (u0 * T, v0 * T)
        out = np.empty((ch.NUM_CHANNELS, H, W), dtype=np.uint8)
        flags = cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP
        packed = cv2.warpAffine(win_packed, M, (W, H), dst=self._packed, flags=flags,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        cv2.warpAffine(win_speed, M, (W, H), dst=out[ch.SPEED_LIMIT], flags=flags,
                       borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        for bit in ch.STATIC_BINARY:
            cv2.compare(cv2.bitwise_and(packed, 1 << bit), 0, cv2.CMP_NE, dst=out[bit])
        out[ch.TL_RED:ch.ROUTE + 1] = 0

        A, t = self._ego_px_affine(ego, ego_heading)
        if signals:
            look = self.vm.lane_lookup
            per_channel: dict[int, set[int]] = {}
            for s in signals:
                c = ch.SIGNAL_CHANNEL.get(s.state)
                i = look.get(s.in_lane)
                if c is not None and i is not None:
                    per_channel.setdefault(c, set()).add(i)
            for c, lanes in per_channel.items():
                self._fill(out[c], self._tail_polys,
                           self._tail_polys.gather(np.fromiter(lanes, np.int64), ego, self.reach), A, t)
        if route_lanes or route_edges:
            idx = self.route_indices(route_lanes, route_edges)
            self._fill(out[ch.ROUTE], self._lane_polys, self._lane_polys.gather(idx, ego, self.reach),
                       A, t)
            conn = self._connector_quads[self._connectors_on(idx)]
            if len(conn):
                px = np.round((conn.reshape(-1, 2) @ A.T + t) * _ONE).astype(np.int32)
                for quad in px.reshape(-1, 4, 2):
                    cv2.fillPoly(out[ch.ROUTE], [quad], 255, cv2.LINE_8, _SHIFT)
        return out

    def _connectors_on(self, idx: np.ndarray) -> np.ndarray:
        """Indices into ``_connector_quads`` of connectors whose two lanes are both in ``idx``."""
        if len(idx) == 0 or len(self._connector_links) == 0:
            return np.zeros(0, dtype=np.int64)
        on = np.zeros(self.vm.num_lanes, dtype=bool)
        on[idx] = True
        k = self._connector_links
        return np.nonzero(on[self.vm.link_from[k]] & on[self.vm.link_to[k]])[0]


def connector_quads(vm: VectorMap, min_gap: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Links with no internal lane across a gap of at least ``min_gap`` [m] (nets built with
    ``--no-internal-links``) and the quads ``(K, 4, 2)`` [m] bridging each: from the end of the
    incoming lane to the start of the outgoing one."""
    k_all = np.nonzero(vm.link_via < 0)[0] if len(vm.link_via) else np.zeros(0, np.int64)
    keep, quads = [], []
    for c in k_all:
        a, b = int(vm.link_from[c]), int(vm.link_to[c])
        pa, pb = vm.lane_polyline(a)[-2:], vm.lane_polyline(b)[:2]
        if np.linalg.norm(pa[-1] - pb[0]) < min_gap:
            continue
        na = vertex_normals(pa)[-1] * 0.5 * vm.lane_width[a]
        nb = vertex_normals(pb)[0] * 0.5 * vm.lane_width[b]
        keep.append(c)
        quads.append([pa[-1] + na, pb[0] + nb, pb[0] - nb, pa[-1] - na])
    return np.asarray(keep, dtype=np.int64), np.asarray(quads, dtype=np.float64).reshape(-1, 4, 2)
