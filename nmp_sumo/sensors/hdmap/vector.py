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
    import sumolib  # the one reader of nets with sumolib

    lefthand, change, tl_logics = _scan_attrs(path)
    try:
        net = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
    except Exception as e:  # sumolib raises anything from KeyError to lxml errors
        raise UserError(f"{path}: not a readable SUMO network ({type(e).__name__}: {e})") from None
    edges = net.getEdges(withInternal=True)
    if not edges:
        raise UserError(f"{path}: not a SUMO network (no edges)")

    bad_short, bad_zero = [], []
    lane_rows = []  # (lane obj, kind, pts)
    kinds = {"": NORMAL, "internal": INTERNAL, "crossing": CROSSING, "walkingarea": WALKINGAREA}
    for e in edges:
        kind = kinds.get(e.getFunction(), None)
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
            lane_rows.append((ln, kind, pts))
    _warn("lanes with fewer than 2 shape points skipped", bad_short, path)
    _warn("zero-length lanes skipped", bad_zero, path)

    lookup = {ln.getID(): i for i, (ln, _, _) in enumerate(lane_rows)}
    n = len(lane_rows)
    lane_ids = np.array([ln.getID() for ln, _, _ in lane_rows], dtype=str)
    lane_edge = np.array([ln.getEdge().getID() for ln, _, _ in lane_rows], dtype=str)
    lane_index = np.array([ln.getIndex() for ln, _, _ in lane_rows], dtype=np.int64)
    lane_kind = np.array([k for _, k, _ in lane_rows], dtype=np.int8)
    perms = [set(ln.getPermissions()) for ln, _, _ in lane_rows]
    lane_drivable = np.array([bool(p - _NON_ROAD) for p in perms], dtype=bool) & (lane_kind <= 1)
    lane_sidewalk = np.array([p == {"pedestrian"} or p <= {"pedestrian", "wheelchair"} and bool(p)
                              for p in perms], dtype=bool)
    lane_width = np.array([ln.getWidth() for ln, _, _ in lane_rows], dtype=np.float64)
    lane_speed = np.array([ln.getSpeed() for ln, _, _ in lane_rows], dtype=np.float64)
    lane_length = np.array([ln.getLength() for ln, _, _ in lane_rows], dtype=np.float64)
    lane_off = np.concatenate([[0], np.cumsum([len(p) for _, _, p in lane_rows])]).astype(np.int64)
    lane_pts = np.concatenate([p for _, _, p in lane_rows]) if n else np.zeros((0, 2))

    # --- links ------------------------------------------------------------------------------
    links, link_dirs = [], []
    for ln, _, _ in lane_rows:
        for c in ln.getOutgoing():
            to = lookup.get(c.getToLane().getID())
            if to is None:
                continue
            via = lookup.get(c.getViaLaneID() or "", -1)
            tls = c.getTLSID() or ""
            links.append((lookup[ln.getID()], to, via, tls,
                          int(c.getTLLinkIndex()) if tls else -1, c.getState() or ""))
            link_dirs.append(c.getDirection() or "")
    no_via = sorted({lane_rows[f][0].getID() for f, t, v, _, _, _ in links
                     if v < 0 and lane_rows[f][1] == NORMAL
                     and np.linalg.norm(lane_rows[f][2][-1] - lane_rows[t][2][0]) >= 0.5})
    _warn("no internal (junction) lanes behind these lanes' connections; routes through the "
          "junction are drawn as straight connectors", no_via, path)
    link_arr = list(zip(*links)) if links else [[], [], [], [], [], []]
    link_from = np.array(link_arr[0], dtype=np.int64)
    link_to = np.array(link_arr[1], dtype=np.int64)
    link_via = np.array(link_arr[2], dtype=np.int64)
    link_tls = np.array(link_arr[3], dtype=str) if links else np.zeros(0, dtype="<U1")
    link_tls_index = np.array(link_arr[4], dtype=np.int64)
    link_state = np.array(link_arr[5], dtype=str) if links else np.zeros(0, dtype="<U1")

    # a lane must yield when every one of its links (turnarounds aside) is unsignalised and of a
    # yielding state: the side road of a priority junction, not the main road's left turn
    states: dict[int, list[str]] = {}
    for (f, _, _, tls, _, st), c in zip(links, link_dirs):
        if lane_kind[f] == NORMAL and c != "t":
            states.setdefault(f, []).append(st if not tls else "T")
    lane_yield = np.zeros(n, dtype=bool)
    for f, st in states.items():
        lane_yield[f] = all(x in YIELD_STATES for x in st)

    empty_tls = sorted(tl_logics - set(link_tls.tolist()))
    _warn("traffic lights controlling no lane", empty_tls, path)

    # --- boundaries -------------------------------------------------------------------------
    inner = -1.0 if lefthand else 1.0  # offset sign of the inner side
    normal_edges = [e for e in edges if e.getFunction() == ""]
    edge_drv: dict[str, list[int]] = {}
    for e in normal_edges:
        idx = sorted((lookup[ln.getID()] for ln in e.getLanes() if ln.getID() in lookup),
                     key=lambda i: lane_index[i])
        edge_drv[e.getID()] = [i for i in idx if lane_drivable[i]]
    neigh = {ln.getID() for ln, _, _ in lane_rows if ln.getNeigh()}

    def inner_line(eid: str) -> np.ndarray | None:
        lanes = edge_drv.get(eid) or []
        if not lanes:
            return None
        i = lanes[-1]
        pts = lane_pts[lane_off[i]:lane_off[i + 1]]
        return offset_polyline(pts, inner * 0.5 * lane_width[i])

    # inner lines of every edge, to find the opposite direction running alongside (any edge, so
    # that split edges -- turn bays, lane-count changes -- still find their partner)
    inner_of = {e.getID(): inner_line(e.getID()) for e in normal_edges}
    inner_ids = [k for k, v in inner_of.items() if v is not None and len(v) >= 2]
    boxes = np.array([[inner_of[k][:, 0].min(), inner_of[k][:, 1].min(),
                       inner_of[k][:, 0].max(), inner_of[k][:, 1].max()] for k in inner_ids]).reshape(-1, 4)

    def has_opposite(eid: str) -> bool:
        mine = inner_of[eid]
        d = mine[-1] - mine[0]
        samples = np.stack([mine[0] + f * d for f in (0.25, 0.5, 0.75)]) if len(mine) == 2 else \
            mine[[len(mine) // 4, len(mine) // 2, (3 * len(mine)) // 4]]
        lo, hi = samples.min(axis=0) - 1.0, samples.max(axis=0) + 1.0
        cand = np.nonzero((boxes[:, 2] >= lo[0]) & (boxes[:, 0] <= hi[0]) &
                          (boxes[:, 3] >= lo[1]) & (boxes[:, 1] <= hi[1]))[0]
        for c in cand:
            other = inner_of[inner_ids[c]]
            if inner_ids[c] == eid:
                continue
            od = other[-1] - other[0]
            if np.dot(d, od) >= 0:  # same direction: a parallel edge, not the oncoming one
                continue
            if np.count_nonzero(point_polyline_distance(samples, other) < 1.0) >= 2:
                return True
        return False

    bnds: list[tuple[int, int, np.ndarray]] = []
    for e in normal_edges:
        lanes = edge_drv[e.getID()]
        if not lanes:
            continue
        for a, b in zip(lanes[:-1], lanes[1:]):
            pa = lane_pts[lane_off[a]:lane_off[a + 1]]
            ca = change.get(str(lane_ids[a]), (None, None))[0]
            cb = change.get(str(lane_ids[b]), (None, None))[1]
            both = "passenger" in perms[a] and "passenger" in perms[b]
            dashed = both and (_change_allowed(ca) or _change_allowed(cb))
            bnds.append((DASHED if dashed else SOLID, a, offset_polyline(pa, inner * 0.5 * lane_width[a])))
        o = lanes[0]
        po = lane_pts[lane_off[o]:lane_off[o + 1]]
        bnds.append((SOLID, o, offset_polyline(po, -inner * 0.5 * lane_width[o])))
        top = lanes[-1]
        yellow = str(lane_ids[top]) in neigh or has_opposite(e.getID())
        bnds.append((YELLOW if yellow else SOLID, top, inner_of[e.getID()]))
    bnd_type = np.array([t for t, _, _ in bnds], dtype=np.int8)
    bnd_lane = np.array([i for _, i, _ in bnds], dtype=np.int64)
    bnd_off = np.concatenate([[0], np.cumsum([len(p) for _, _, p in bnds])]).astype(np.int64)
    bnd_pts = np.concatenate([p for _, _, p in bnds]) if bnds else np.zeros((0, 2))

    # --- junctions --------------------------------------------------------------------------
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
            ends = []
            for e in node.getIncoming():
                for ln in e.getLanes():
                    if ln.getID() in lookup:
                        i = lookup[ln.getID()]
                        p = lane_pts[lane_off[i + 1] - 2:lane_off[i + 1]]
                        ends += list(offset_polyline(p, 0.5 * lane_width[i])[-1:])
                        ends += list(offset_polyline(p, -0.5 * lane_width[i])[-1:])
            for e in node.getOutgoing():
                for ln in e.getLanes():
                    if ln.getID() in lookup:
                        i = lookup[ln.getID()]
                        p = lane_pts[lane_off[i]:lane_off[i] + 2]
                        ends += list(offset_polyline(p, 0.5 * lane_width[i])[:1])
                        ends += list(offset_polyline(p, -0.5 * lane_width[i])[:1])
            if len(ends) < 3:
                continue
            shape = cv2.convexHull(np.asarray(ends, dtype=np.float32)).reshape(-1, 2).astype(np.float64)
            if len(shape) < 3:
                continue
        jrows.append((node.getID(), node.getType(), shape))
    _warn("junctions without a shape (drawn as the hull of their lane ends)", no_shape, path)
    junction_ids = np.array([j for j, _, _ in jrows], dtype=str)
    junction_type = np.array([t for _, t, _ in jrows], dtype=str)
    junction_off = np.concatenate([[0], np.cumsum([len(p) for _, _, p in jrows])]).astype(np.int64)
    junction_pts = np.concatenate([p for _, _, p in jrows]) if jrows else np.zeros((0, 2))

    # --- stop lines -------------------------------------------------------------------------
    controlled = set(link_from[link_tls != ""].tolist()) if len(link_tls) else set()
    has_links = set(link_from.tolist())
    stops = []
    for e in normal_edges:
        node = e.getToNode()
        if node.getType() == "dead_end":
            continue
        crossing = len({x.getID() for x in node.getNeighboringNodes()}) >= 3
        for i in edge_drv[e.getID()]:
            if i in has_links and (crossing or i in controlled or lane_yield[i]):
                p = lane_pts[lane_off[i + 1] - 2:lane_off[i + 1]]
                stops.append((i, np.stack([offset_polyline(p, 0.5 * lane_width[i])[-1],
                                           offset_polyline(p, -0.5 * lane_width[i])[-1]])))
    stop_lane = np.array([i for i, _ in stops], dtype=np.int64)
    stop_pts = np.stack([s for _, s in stops]) if stops else np.zeros((0, 2, 2))

    allpts = [a for a in (lane_pts, junction_pts) if len(a)]
    cat = np.concatenate(allpts) if allpts else np.zeros((1, 2))
    bounds = np.array([cat[:, 0].min(), cat[:, 1].min(), cat[:, 0].max(), cat[:, 1].max()])

    return VectorMap(
        net_path=str(path), sha256=digest, lefthand=lefthand, bounds=bounds,
        lane_ids=lane_ids, lane_edge=lane_edge, lane_index=lane_index, lane_kind=lane_kind,
        lane_drivable=lane_drivable, lane_sidewalk=lane_sidewalk, lane_width=lane_width,
        lane_speed=lane_speed, lane_length=lane_length, lane_yield=lane_yield,
        lane_off=lane_off, lane_pts=lane_pts,
        bnd_type=bnd_type, bnd_lane=bnd_lane, bnd_off=bnd_off, bnd_pts=bnd_pts,
        junction_ids=junction_ids, junction_type=junction_type, junction_off=junction_off,
        junction_pts=junction_pts, stop_lane=stop_lane, stop_pts=stop_pts,
        link_from=link_from, link_to=link_to, link_via=link_via, link_tls=link_tls,
        link_tls_index=link_tls_index, link_state=link_state,
        edge_ids=np.array([e.getID() for e in normal_edges], dtype=str),
        edge_from=np.array([e.getFromNode().getID() for e in normal_edges], dtype=str),
        edge_to=np.array([e.getToNode().getID() for e in normal_edges], dtype=str),
    )
