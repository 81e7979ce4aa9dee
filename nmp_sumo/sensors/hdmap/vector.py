"""The vector map: a SUMO net read once with sumolib (``withInternal=True``) into plain arrays.

This is the only module of the project that reads a net with sumolib.  Ragged polylines are stored
CSR-style: ``*_pts`` ``(P, 2)`` [m] (world frame) with ``*_off`` ``(n + 1,)`` so that element ``i``
is ``pts[off[i]:off[i + 1]]``.  The result is cached as an ``.npz`` (no pickle) keyed by the net
file's sha256 under ``$NMP_SUMO_CACHE`` (default ``~/.cache/nmp_sumo``), written atomically.

Boundary types follow road-marking logic:

- between two lanes of one edge: ``DASHED`` where a passenger car may change lanes in at least one
  direction (both lanes allow ``passenger``; SUMO's ``changeLeft`` of the lower-index lane or
  ``changeRight`` of the higher-index lane permits it), ``SOLID`` otherwise;
- the inner side of an edge's innermost drivable lane: ``YELLOW`` (the opposite-direction divider)
  where an oncoming edge runs alongside (its inner boundary within 1 m at two of three sample
  points of ours) or the lane has an opposite ``<neigh>``, ``SOLID`` (road edge / median) otherwise;
- the outer side of the outermost drivable lane: ``SOLID`` (road edge).

"Inner" is the left in right-hand nets and the right in ``lefthand="true"`` nets.
"""

from __future__ import annotations

import gzip
import os
import tempfile
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, fields
from functools import cached_property
from pathlib import Path

import cv2
import numpy as np

from nmp_sumo.errors import UserError
from nmp_sumo.fileio import sha256_file
from nmp_sumo.sensors.hdmap.polyline import offset_polyline, point_polyline_distance, polyline_length

CACHE_VERSION = 2  # bump when the arrays below change meaning

# lane kinds
NORMAL, INTERNAL, CROSSING, WALKINGAREA = 0, 1, 2, 3
# boundary types
DASHED, SOLID, YELLOW = 0, 1, 2
# SUMO link states that mean "must yield" at an unsignalised junction:
# m = minor link, s = stop sign, w = all-way stop, '=' = equal rank (right before left)
YIELD_STATES = frozenset("msw=")
# vehicle classes that do not make a lane part of the road a car can drive on
_NON_ROAD = frozenset({"pedestrian", "bicycle", "rail", "rail_urban", "rail_electric", "rail_fast",
                       "tram", "subway", "cable_car", "ship", "aircraft", "wheelchair", "scooter",
                       "drone", "container"})


@dataclass(frozen=True)
class VectorMap:
    """A SUMO net as arrays.  ``L`` lanes, ``B`` boundaries, ``J`` junctions, ``S`` stop lines,
    ``C`` connections (links).  Lane polylines run in the direction of travel."""

    net_path: str
    sha256: str
    lefthand: bool
    bounds: np.ndarray  # (4,) [m] x_min, y_min, x_max, y_max of all geometry
    # lanes
    lane_ids: np.ndarray  # (L,) str
    lane_edge: np.ndarray  # (L,) str edge id
    lane_index: np.ndarray  # (L,) int index within the edge (0 = outermost)
    lane_kind: np.ndarray  # (L,) int8 NORMAL / INTERNAL / CROSSING / WALKINGAREA
    lane_drivable: np.ndarray  # (L,) bool allows a motor vehicle
    lane_sidewalk: np.ndarray  # (L,) bool allows pedestrians only
    lane_width: np.ndarray  # (L,) [m]
    lane_speed: np.ndarray  # (L,) [m/s] speed limit
    lane_length: np.ndarray  # (L,) [m]
    lane_yield: np.ndarray  # (L,) bool must yield at an unsignalised junction (YIELD_STATES)
    lane_off: np.ndarray  # (L+1,) int
    lane_pts: np.ndarray  # (P, 2) [m] centre lines
    # lane boundaries
    bnd_type: np.ndarray  # (B,) int8 DASHED / SOLID / YELLOW
    bnd_lane: np.ndarray  # (B,) int lane it belongs to
    bnd_off: np.ndarray  # (B+1,) int
    bnd_pts: np.ndarray  # (Q, 2) [m]
    # junction areas
    junction_ids: np.ndarray  # (J,) str
    junction_type: np.ndarray  # (J,) str SUMO junction type
    junction_off: np.ndarray  # (J+1,) int
    junction_pts: np.ndarray  # (R, 2) [m] polygon outlines
    # stop lines: the end of each lane entering an intersection, across its width
    stop_lane: np.ndarray  # (S,) int lane index
    stop_pts: np.ndarray  # (S, 2, 2) [m] endpoints
    # connections (links) from normal and internal lanes
    link_from: np.ndarray  # (C,) int lane index
    link_to: np.ndarray  # (C,) int lane index
    link_via: np.ndarray  # (C,) int internal lane index, -1 when none
    link_tls: np.ndarray  # (C,) str traffic light id, '' when unsignalised
    link_tls_index: np.ndarray  # (C,) int index into that light's state string, -1 when none
    link_state: np.ndarray  # (C,) str SUMO link state char
    # edges
    edge_ids: np.ndarray  # (E,) str normal edges
    edge_from: np.ndarray  # (E,) str node id
    edge_to: np.ndarray  # (E,) str node id

    # --- lookups ---------------------------------------------------------------------------
    @cached_property
    def lane_lookup(self) -> dict[str, int]:
        """Lane id -> index into the lane arrays."""
        return {str(k): i for i, k in enumerate(self.lane_ids)}

    @cached_property
    def edge_lanes(self) -> dict[str, list[int]]:
        """Edge id -> its lane indices by lane index (normal and internal edges)."""
        out: dict[str, list[int]] = {}
        order = np.lexsort((self.lane_index, self.lane_edge))
        for i in order:
            out.setdefault(str(self.lane_edge[i]), []).append(int(i))
        return out

    @cached_property
    def links_from(self) -> dict[int, list[int]]:
        """Lane index -> indices of the links (connections) leaving it."""
        out: dict[int, list[int]] = {}
        for k, f in enumerate(self.link_from.tolist()):
            out.setdefault(f, []).append(k)
        return out

    def lane_polyline(self, i: int) -> np.ndarray:
        """Centre line ``(P_i, 2)`` [m] of lane ``i``."""
        return self.lane_pts[self.lane_off[i]:self.lane_off[i + 1]]

    def boundary_polyline(self, i: int) -> np.ndarray:
        """Boundary ``i`` as ``(Q_i, 2)`` [m]."""
        return self.bnd_pts[self.bnd_off[i]:self.bnd_off[i + 1]]

    def junction_polygon(self, i: int) -> np.ndarray:
        """Outline ``(R_i, 2)`` [m] of junction ``i``."""
        return self.junction_pts[self.junction_off[i]:self.junction_off[i + 1]]

    @property
    def num_lanes(self) -> int:
        return len(self.lane_ids)


# --- reading ----------------------------------------------------------------------------------




def junction_of(lane_id: str) -> str:
    """``':C_9_0'`` -> ``'C'`` (internal lane ids are ``:<junction>_<link>_<k>``)."""
    if not lane_id.startswith(":"):
        return ""
    parts = lane_id[1:].rsplit("_", 2)
    return parts[0] if len(parts) == 3 else ""


def via_chain(vm: VectorMap, c: int) -> list[int]:
    """The internal lanes of connection ``c`` up to its target lane, in order."""
    out: list[int] = []
    v = int(vm.link_via[c])
    guard = 0
    while v >= 0 and vm.lane_kind[v] == INTERNAL and guard < 16:
        out.append(v)
        guard += 1
        nxt = -1
        for c2 in vm.links_from.get(v, ()):
            via2, to2 = int(vm.link_via[c2]), int(vm.link_to[c2])
            if via2 >= 0 and vm.lane_kind[via2] == INTERNAL:
                nxt = via2
                break
            if to2 >= 0 and vm.lane_kind[to2] == INTERNAL:
                nxt = to2
                break
        v = nxt
    return out


def cache_dir() -> Path:
    """``$NMP_SUMO_CACHE`` or ``~/.cache/nmp_sumo``."""
    return Path(os.environ.get("NMP_SUMO_CACHE") or Path.home() / ".cache" / "nmp_sumo")


def load_vector_map(net_path: str | os.PathLike, use_cache: bool = True) -> VectorMap:
    """The vector map of a SUMO ``.net.xml`` (or ``.net.xml.gz``), cached by the file's sha256.

    Raises :class:`UserError` naming the file when it is missing, not XML, or not a SUMO net.
    Defects (missing junction shapes, zero-length lanes, lanes with < 2 shape points, no internal
    lanes, a traffic light controlling no lane) are reported with ``warnings.warn`` naming the
    elements; the map is built from what remains.
    """
    path = Path(net_path)
    if not path.is_file():
        raise UserError(f"{path}: no such network file")
    digest = sha256_file(path)
    cfile = cache_dir() / "hdmap" / f"{digest}-v{CACHE_VERSION}.npz"
    if use_cache and cfile.is_file():
        try:
            return _from_npz(cfile, str(path))
        except Exception:  # a stale or truncated cache entry is rebuilt, never trusted
            pass
    vm = _read_net(path, digest)
    if use_cache:
        _to_npz(vm, cfile)
    return vm


def _to_npz(vm: VectorMap, cfile: Path) -> None:
    cfile.parent.mkdir(parents=True, exist_ok=True)
    arrays = {f.name: np.asarray(getattr(vm, f.name)) for f in fields(vm)}
    fd, tmp = tempfile.mkstemp(dir=cfile.parent, suffix=".tmp.npz")
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **arrays)
        os.replace(tmp, cfile)
    except OSError:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _from_npz(cfile: Path, net_path: str) -> VectorMap:
    with np.load(cfile, allow_pickle=False) as z:
        kw = {f.name: z[f.name] for f in fields(VectorMap)}
    kw["net_path"] = net_path
    kw["sha256"] = str(kw["sha256"])
    kw["lefthand"] = bool(kw["lefthand"])
    return VectorMap(**kw)


def _open(path: Path):
    with open(path, "rb") as f:
        magic = f.read(2)
    return gzip.open(path, "rb") if magic == b"\x1f\x8b" else open(path, "rb")


def _scan_attrs(path: Path) -> tuple[bool, dict[str, tuple[str | None, str | None]], set[str]]:
    """One light pass for what sumolib does not keep: ``lefthand``, each lane's
    ``changeLeft``/``changeRight`` and the ``tlLogic`` ids.  Raises UserError for non-XML or a
    root other than ``<net>``."""
    lefthand = False
    tl_logics: set[str] = set()
    change: dict[str, tuple[str | None, str | None]] = {}
    try:
        with _open(path) as f:
            root_seen = False
            for event, el in ET.iterparse(f, events=("start",)):
                if not root_seen:
                    root_seen = True
                    if el.tag != "net":
                        raise UserError(f"{path}: not a SUMO network (root element <{el.tag}>, "
                                        f"expected <net>)")
                    lefthand = el.get("lefthand", "false").lower() in ("true", "1")
                elif el.tag == "lane":
                    cl, cr = el.get("changeLeft"), el.get("changeRight")
                    if cl is not None or cr is not None:
                        change[el.get("id", "")] = (cl, cr)
                elif el.tag == "tlLogic":
                    tl_logics.add(el.get("id", ""))
            if not root_seen:
                raise UserError(f"{path}: empty XML, not a SUMO network")
    except ET.ParseError as e:
        raise UserError(f"{path}: not a readable SUMO network (XML error: {e})") from None
    except (OSError, EOFError) as e:
        raise UserError(f"{path}: cannot read network ({e})") from None
    return lefthand, change, tl_logics


def _change_allowed(spec: str | None) -> bool:
    """Does a ``changeLeft``/``changeRight`` value permit the passenger class?"""
    if spec is None:
        return True
    words = set(spec.split())
    return "all" in words or "passenger" in words


def _warn(what: str, ids: list[str], path: Path) -> None:
    if ids:
        shown = ", ".join(ids[:5]) + (f" (+{len(ids) - 5} more)" if len(ids) > 5 else "")
        warnings.warn(f"{path.name}: {what}: {shown}", stacklevel=4)


def _read_net(path: Path, digest: str) -> VectorMap:
    """Read the net in steps: lanes, links (with each lane's yield), boundaries, junction areas,
    stop lines.  Each step lists its defects; they are warned about in that order at the end."""
    lefthand, change, tl_logics, net, edges = _load_net(path)
    defects: list[tuple[str, list[str]]] = []
    lanes = _read_lanes(edges, defects)
    links = _read_links(lanes, defects)
    lane_yield = _lane_yield(lanes, links)
    defects.append(("traffic lights controlling no lane", sorted(tl_logics - set(links.tls.tolist()))))
    normal_edges = [e for e in edges if e.getFunction() == ""]
    edge_drv = _drivable_lanes_by_edge(normal_edges, lanes)
    bnd_type, bnd_lane, bnd_off, bnd_pts = _boundaries(normal_edges, edge_drv, lanes, change, lefthand)
    junction_ids, junction_type, junction_off, junction_pts = _junctions(net, lanes, defects)
    stop_lane, stop_pts = _stop_lines(normal_edges, edge_drv, lanes, links, lane_yield)
    for what, ids in defects:
        _warn(what, ids, path)
    return VectorMap(
        net_path=str(path), sha256=digest, lefthand=lefthand,
        bounds=_bounds(lanes.pts, junction_pts),
        lane_ids=lanes.ids, lane_edge=lanes.edge, lane_index=lanes.index, lane_kind=lanes.kind,
        lane_drivable=lanes.drivable, lane_sidewalk=lanes.sidewalk, lane_width=lanes.width,
        lane_speed=lanes.speed, lane_length=lanes.length, lane_yield=lane_yield,
        lane_off=lanes.off, lane_pts=lanes.pts,
        bnd_type=bnd_type, bnd_lane=bnd_lane, bnd_off=bnd_off, bnd_pts=bnd_pts,
        junction_ids=junction_ids, junction_type=junction_type, junction_off=junction_off,
        junction_pts=junction_pts, stop_lane=stop_lane, stop_pts=stop_pts,
        link_from=links.from_lane, link_to=links.to_lane, link_via=links.via, link_tls=links.tls,
        link_tls_index=links.tls_index, link_state=links.state,
        edge_ids=np.array([e.getID() for e in normal_edges], dtype=str),
        edge_from=np.array([e.getFromNode().getID() for e in normal_edges], dtype=str),
        edge_to=np.array([e.getToNode().getID() for e in normal_edges], dtype=str),
    )


def _load_net(path: Path):
    """(lefthand, lane-change permissions, tlLogic ids, the sumolib net, all its edges with the
    internal ones); UserError when it is not a readable net with edges."""
    import sumolib  # the one reader of nets with sumolib

    lefthand, change, tl_logics = _scan_attrs(path)
    try:
        net = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
    except Exception as e:  # sumolib raises anything from KeyError to lxml errors
        raise UserError(f"{path}: not a readable SUMO network ({type(e).__name__}: {e})") from None
    edges = net.getEdges(withInternal=True)
    if not edges:
        raise UserError(f"{path}: not a SUMO network (no edges)")
    return lefthand, change, tl_logics, net, edges


def _csr(polys: list[np.ndarray], empty_shape: tuple[int, ...] = (0, 2)) -> tuple[np.ndarray, np.ndarray]:
    """Ragged polylines as (offsets ``(n + 1,)``, stacked points)."""
    off = np.concatenate([[0], np.cumsum([len(p) for p in polys])]).astype(np.int64)
    return off, (np.concatenate(polys) if polys else np.zeros(empty_shape))


@dataclass
class _Lanes:
    """The lanes kept (normal, internal, crossing, walking-area lanes with a real shape), with the
    lane arrays of :class:`VectorMap`."""

    rows: list  # (sumolib lane, kind, centre line (P, 2) [m])
    lookup: dict[str, int]  # lane id -> index
    perms: list[set[str]]  # allowed vehicle classes
    ids: np.ndarray
    edge: np.ndarray
    index: np.ndarray
    kind: np.ndarray
    drivable: np.ndarray
    sidewalk: np.ndarray
    width: np.ndarray
    speed: np.ndarray
    length: np.ndarray
    off: np.ndarray
    pts: np.ndarray

    def polyline(self, i: int) -> np.ndarray:
        return self.pts[self.off[i]:self.off[i + 1]]


_KINDS = {"": NORMAL, "internal": INTERNAL, "crossing": CROSSING, "walkingarea": WALKINGAREA}


def _read_lanes(edges, defects: list[tuple[str, list[str]]]) -> _Lanes:
    bad_short, bad_zero = [], []
    rows = []  # (lane obj, kind, pts)
    for e in edges:
        kind = _KINDS.get(e.getFunction(), None)
        if kind is None:
            continue
        for ln in e.getLanes():
            pts = np.asarray([p[:2] for p in ln.getShape()], dtype=np.float64).reshape(-1, 2)
            if len(pts) < 2:
                bad_short.append(ln.getID())
                continue
            if polyline_length(pts) < 1e-3 or ln.getLength() <= 0.0:
                bad_zero.append(ln.getID())
                continue
            rows.append((ln, kind, pts))
    defects.append(("lanes with fewer than 2 shape points skipped", bad_short))
    defects.append(("zero-length lanes skipped", bad_zero))

    kind = np.array([k for _, k, _ in rows], dtype=np.int8)
    perms = [set(ln.getPermissions()) for ln, _, _ in rows]
    off, pts = _csr([p for _, _, p in rows])
    return _Lanes(
        rows=rows,
        lookup={ln.getID(): i for i, (ln, _, _) in enumerate(rows)},
        perms=perms,
        ids=np.array([ln.getID() for ln, _, _ in rows], dtype=str),
        edge=np.array([ln.getEdge().getID() for ln, _, _ in rows], dtype=str),
        index=np.array([ln.getIndex() for ln, _, _ in rows], dtype=np.int64),
        kind=kind,
        drivable=np.array([bool(p - _NON_ROAD) for p in perms], dtype=bool) & (kind <= 1),
        sidewalk=np.array([p == {"pedestrian"} or p <= {"pedestrian", "wheelchair"} and bool(p)
                           for p in perms], dtype=bool),
        width=np.array([ln.getWidth() for ln, _, _ in rows], dtype=np.float64),
        speed=np.array([ln.getSpeed() for ln, _, _ in rows], dtype=np.float64),
        length=np.array([ln.getLength() for ln, _, _ in rows], dtype=np.float64),
        off=off, pts=pts)


@dataclass
class _Links:
    """The connections between kept lanes, with the link arrays of :class:`VectorMap`."""

    rows: list  # (from lane, to lane, via lane or -1, tls id or '', tls index or -1, state)
    dirs: list[str]  # SUMO direction of each ('s', 'l', 'r', 't', ...)
    from_lane: np.ndarray
    to_lane: np.ndarray
    via: np.ndarray
    tls: np.ndarray
    tls_index: np.ndarray
    state: np.ndarray


def _read_links(lanes: _Lanes, defects: list[tuple[str, list[str]]]) -> _Links:
    rows, dirs = [], []
    for ln, _, _ in lanes.rows:
        for c in ln.getOutgoing():
            to = lanes.lookup.get(c.getToLane().getID())
            if to is None:
                continue
            via = lanes.lookup.get(c.getViaLaneID() or "", -1)
            tls = c.getTLSID() or ""
            rows.append((lanes.lookup[ln.getID()], to, via, tls,
                         int(c.getTLLinkIndex()) if tls else -1, c.getState() or ""))
            dirs.append(c.getDirection() or "")
    lr = lanes.rows
    no_via = sorted({lr[f][0].getID() for f, t, v, _, _, _ in rows
                     if v < 0 and lr[f][1] == NORMAL and np.linalg.norm(lr[f][2][-1] - lr[t][2][0]) >= 0.5})
    defects.append(("no internal (junction) lanes behind these lanes' connections; routes through "
                    "the junction are drawn as straight connectors", no_via))
    cols = list(zip(*rows)) if rows else [[], [], [], [], [], []]
    return _Links(
        rows=rows, dirs=dirs,
        from_lane=np.array(cols[0], dtype=np.int64),
        to_lane=np.array(cols[1], dtype=np.int64),
        via=np.array(cols[2], dtype=np.int64),
        tls=np.array(cols[3], dtype=str) if rows else np.zeros(0, dtype="<U1"),
        tls_index=np.array(cols[4], dtype=np.int64),
        state=np.array(cols[5], dtype=str) if rows else np.zeros(0, dtype="<U1"))


def _lane_yield(lanes: _Lanes, links: _Links) -> np.ndarray:
    """A lane must yield when every one of its links (turnarounds aside) is unsignalised and of a
    yielding state: the side road of a priority junction, not the main road's left turn."""
    states: dict[int, list[str]] = {}
    for (f, _, _, tls, _, st), c in zip(links.rows, links.dirs):
        if lanes.kind[f] == NORMAL and c != "t":
            states.setdefault(f, []).append(st if not tls else "T")
    out = np.zeros(len(lanes.rows), dtype=bool)
    for f, st in states.items():
        out[f] = all(x in YIELD_STATES for x in st)
    return out


def _drivable_lanes_by_edge(normal_edges, lanes: _Lanes) -> dict[str, list[int]]:
    """Normal edge id -> its drivable lanes, outermost first."""
    out: dict[str, list[int]] = {}
    for e in normal_edges:
        idx = sorted((lanes.lookup[ln.getID()] for ln in e.getLanes() if ln.getID() in lanes.lookup),
                     key=lambda i: lanes.index[i])
        out[e.getID()] = [i for i in idx if lanes.drivable[i]]
    return out


class _Oncoming:
    """Finds the opposite direction running alongside an edge, from every edge's inner line (any
    edge, so that split edges -- turn bays, lane-count changes -- still find their partner)."""

    def __init__(self, inner_of: dict[str, np.ndarray | None]) -> None:
        self.inner_of = inner_of
        self.ids = [k for k, v in inner_of.items() if v is not None and len(v) >= 2]
        self.boxes = np.array([[inner_of[k][:, 0].min(), inner_of[k][:, 1].min(),
                                inner_of[k][:, 0].max(), inner_of[k][:, 1].max()]
                               for k in self.ids]).reshape(-1, 4)

    def alongside(self, eid: str) -> bool:
        """An oncoming edge's inner line lies within 1 m of two of three sample points of ours."""
        mine = self.inner_of[eid]
        d = mine[-1] - mine[0]
        samples = np.stack([mine[0] + f * d for f in (0.25, 0.5, 0.75)]) if len(mine) == 2 else \
            mine[[len(mine) // 4, len(mine) // 2, (3 * len(mine)) // 4]]
        lo, hi = samples.min(axis=0) - 1.0, samples.max(axis=0) + 1.0
        boxes = self.boxes
        cand = np.nonzero((boxes[:, 2] >= lo[0]) & (boxes[:, 0] <= hi[0]) &
                          (boxes[:, 3] >= lo[1]) & (boxes[:, 1] <= hi[1]))[0]
        for c in cand:
            other = self.inner_of[self.ids[c]]
            if self.ids[c] == eid:
                continue
            od = other[-1] - other[0]
            if np.dot(d, od) >= 0:  # same direction: a parallel edge, not the oncoming one
                continue
            if np.count_nonzero(point_polyline_distance(samples, other) < 1.0) >= 2:
                return True
        return False


def _boundaries(normal_edges, edge_drv: dict[str, list[int]], lanes: _Lanes,
                change: dict[str, tuple[str | None, str | None]], lefthand: bool):
    """The boundary arrays (type, lane, offsets, points) by the road-marking rules of the module
    docstring."""
    inner = -1.0 if lefthand else 1.0  # offset sign of the inner side

    def inner_line(eid: str) -> np.ndarray | None:
        drv = edge_drv.get(eid) or []
        if not drv:
            return None
        i = drv[-1]
        return offset_polyline(lanes.polyline(i), inner * 0.5 * lanes.width[i])

    oncoming = _Oncoming({e.getID(): inner_line(e.getID()) for e in normal_edges})
    neigh = {ln.getID() for ln, _, _ in lanes.rows if ln.getNeigh()}
    bnds: list[tuple[int, int, np.ndarray]] = []
    for e in normal_edges:
        drv = edge_drv[e.getID()]
        if not drv:
            continue
        for a, b in zip(drv[:-1], drv[1:]):
            ca = change.get(str(lanes.ids[a]), (None, None))[0]
            cb = change.get(str(lanes.ids[b]), (None, None))[1]
            both = "passenger" in lanes.perms[a] and "passenger" in lanes.perms[b]
            dashed = both and (_change_allowed(ca) or _change_allowed(cb))
            bnds.append((DASHED if dashed else SOLID, a,
                         offset_polyline(lanes.polyline(a), inner * 0.5 * lanes.width[a])))
        o = drv[0]
        bnds.append((SOLID, o, offset_polyline(lanes.polyline(o), -inner * 0.5 * lanes.width[o])))
        top = drv[-1]
        yellow = str(lanes.ids[top]) in neigh or oncoming.alongside(e.getID())
        bnds.append((YELLOW if yellow else SOLID, top, oncoming.inner_of[e.getID()]))
    off, pts = _csr([p for _, _, p in bnds])
    return (np.array([t for t, _, _ in bnds], dtype=np.int8),
            np.array([i for _, i, _ in bnds], dtype=np.int64), off, pts)


def _junctions(net, lanes: _Lanes, defects: list[tuple[str, list[str]]]):
    """The junction arrays (ids, types, offsets, outline points); a junction without a shape is
    drawn as the hull of its lane ends, a dead end's 2-point line is no area."""
    jrows, no_shape = [], []
    for node in net.getNodes():
        if node.getType() == "internal":
            continue
        shape = np.asarray([p[:2] for p in node.getShape()], dtype=np.float64).reshape(-1, 2)
        if len(shape) < 3:
            # a dead end's 2-point shape is a line across the road end: legitimately no area
            if len(shape) == 2 or not (node.getIncoming() or node.getOutgoing()):
                continue
            no_shape.append(node.getID())
            shape = _lane_end_hull(node, lanes)
            if shape is None:
                continue
        jrows.append((node.getID(), node.getType(), shape))
    defects.append(("junctions without a shape (drawn as the hull of their lane ends)", no_shape))
    off, pts = _csr([p for _, _, p in jrows])
    return (np.array([j for j, _, _ in jrows], dtype=str), np.array([t for _, t, _ in jrows], dtype=str),
            off, pts)


def _lane_end_hull(node, lanes: _Lanes) -> np.ndarray | None:
    """Convex hull ``(R, 2)`` [m] of the corners of the lane ends at ``node`` (None with fewer
    than 3)."""
    ends = []
    for e in node.getIncoming():
        for ln in e.getLanes():
            if ln.getID() in lanes.lookup:
                i = lanes.lookup[ln.getID()]
                p = lanes.pts[lanes.off[i + 1] - 2:lanes.off[i + 1]]
                ends += list(offset_polyline(p, 0.5 * lanes.width[i])[-1:])
                ends += list(offset_polyline(p, -0.5 * lanes.width[i])[-1:])
    for e in node.getOutgoing():
        for ln in e.getLanes():
            if ln.getID() in lanes.lookup:
                i = lanes.lookup[ln.getID()]
                p = lanes.pts[lanes.off[i]:lanes.off[i] + 2]
                ends += list(offset_polyline(p, 0.5 * lanes.width[i])[:1])
                ends += list(offset_polyline(p, -0.5 * lanes.width[i])[:1])
    if len(ends) < 3:
        return None
    shape = cv2.convexHull(np.asarray(ends, dtype=np.float32)).reshape(-1, 2).astype(np.float64)
    return shape if len(shape) >= 3 else None


def _stop_lines(normal_edges, edge_drv: dict[str, list[int]], lanes: _Lanes, links: _Links,
                lane_yield: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lane index ``(S,)``, endpoints ``(S, 2, 2)`` [m]): across the end of each drivable lane
    with links that enters a crossing (3+ neighbouring nodes), a signal or a yield."""
    controlled = set(links.from_lane[links.tls != ""].tolist()) if len(links.tls) else set()
    has_links = set(links.from_lane.tolist())
    stops = []
    for e in normal_edges:
        node = e.getToNode()
        if node.getType() == "dead_end":
            continue
        crossing = len({x.getID() for x in node.getNeighboringNodes()}) >= 3
        for i in edge_drv[e.getID()]:
            if i in has_links and (crossing or i in controlled or lane_yield[i]):
                p = lanes.pts[lanes.off[i + 1] - 2:lanes.off[i + 1]]
                stops.append((i, np.stack([offset_polyline(p, 0.5 * lanes.width[i])[-1],
                                           offset_polyline(p, -0.5 * lanes.width[i])[-1]])))
    return (np.array([i for i, _ in stops], dtype=np.int64),
            np.stack([s for _, s in stops]) if stops else np.zeros((0, 2, 2)))


def _bounds(lane_pts: np.ndarray, junction_pts: np.ndarray) -> np.ndarray:
    """(4,) [m] x_min, y_min, x_max, y_max of the lanes and junction outlines."""
    allpts = [a for a in (lane_pts, junction_pts) if len(a)]
    cat = np.concatenate(allpts) if allpts else np.zeros((1, 2))
    return np.array([cat[:, 0].min(), cat[:, 1].min(), cat[:, 0].max(), cat[:, 1].max()])
