"""Who must yield to whom at a junction, from the vector map and logged world states: the conflict
finding that the closed-loop ``failures_to_yield`` metric (:mod:`nmp_sumo.closedloop.metrics`,
module doc "Yield rule") and the yield term of the planning loss's gamma
(:mod:`nmp_sumo.dataset.rules`) share.

- A junction entry is a step at which a vehicle's lane turns from a normal lane into an internal
  lane; its link is the connection from that normal lane through that internal lane
  (:func:`junction_entries`).
- A link *must yield* (:func:`must_yield`) when it is unsignalised ``m``/``s``/``w``/``=`` or
  shows a permissive green ``g``.
- A vehicle in the same junction has *priority* over it (:func:`priority_vehicles`) when it is on
  an internal lane of that junction at the reference step (already inside), or when the link it
  takes through the junction (the one of the first internal lane of its passage) is major at the
  reference step: unsignalised ``M``/``O``, or signalised protected green ``G``.  Vehicles from
  the yielding vehicle's own edge are not crossing traffic.
- A vehicle's passage along a connection's path (from lane, internal lanes, to lane) is a
  :class:`~nmp_sumo.dataset.yield_rule.ConflictTrack` (:func:`track`).

For a training sample (:func:`yield_contexts`, one episode at a time) the yielding link is the
demonstrator's next connection (:func:`sample_link`): inside a junction at the sample's
``t = 0``, the link of the passage it is in (from its logged entry), which must yield under the
signals of that entry, as in the closed loop; on a normal lane, the connection from that lane to
the next edge of its route (the one it is logged taking when there are several), when the lane's
end lies at most ``reach`` [m] ahead (the grid's forward extent: no negative is scored beyond
it), which must yield under the signals of ``t = 0`` (what the negatives see).  The route, not the
logged entry, names it: a demonstrator that waits at the stop line may not enter within the log.  The reference step of the priority test is ``t = 0``, and the
candidates are the vehicles in the junction from ``t = 0`` until ``ENCOUNTER_HORIZON`` after the
plan's horizon (the latest a negative can leave the conflict area).  Each priority vehicle
comes with its logged track from ``t = 0`` on: the log is the world in which the demonstrator
yielded, so that track is the one a negative that does not yield would have met.

Every position is world frame (SUMO network x/y [m]), box centres.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from nmp_sumo.config import TimeConfig
from nmp_sumo.dataset.yield_rule import ConflictTrack, arclength_on_path
from nmp_sumo.sensors.hdmap.polyline import polyline_length
from nmp_sumo.sensors.hdmap.vector import INTERNAL, YIELD_STATES, VectorMap, junction_of, via_chain
from nmp_sumo.sim.state import SignalLink

ENCOUNTER_HORIZON = 5.0  # [s] priority vehicles entering the junction up to this long after the ego left it


@functools.lru_cache(maxsize=65536)
def signal_states(signals: Iterable[SignalLink]) -> dict[tuple[str, int], str]:
    """``{(tls_id, link_index): state}`` of one step's signals."""
    return {(s.tls_id, s.link_index): s.state for s in signals}


def link_state(vm: VectorMap, c: int, sig: dict) -> str:
    """Link ``c``'s state now: its signal's (``sig``: ``{(tls_id, link_index): state}``, "" when
    absent) if it is signalled, else its fixed junction state from the net."""
    tls = str(vm.link_tls[c])
    return sig.get((tls, int(vm.link_tls_index[c])), "") if tls else str(vm.link_state[c])


def link_of(vm: VectorMap, from_lane: str, via_lane: str) -> int:
    """The connection from lane ``from_lane`` through internal lane ``via_lane``; -1 if none."""
    f, v = vm.lane_lookup.get(from_lane), vm.lane_lookup.get(via_lane)
    if f is None or v is None:
        return -1
    for c in vm.links_from.get(f, ()):
        if int(vm.link_via[c]) == v:
            return c
    return -1


def must_yield(vm: VectorMap, c: int, sig: dict) -> bool:
    """Link ``c`` must yield under the signal states ``sig``: unsignalised ``m``/``s``/``w``/``=``
    or a permissive green ``g``."""
    tls = str(vm.link_tls[c])
    state = link_state(vm, c, sig)
    return bool((tls and state == "g") or (not tls and state in YIELD_STATES))


def junction_entries(vm: VectorMap, lanes: Sequence[str]) -> list[tuple[int, int]]:
    """``(index, link)`` of every junction entry in one vehicle's lane sequence ``lanes`` (one lane
    id per step): its lane turns from a normal lane into an internal lane through a known link."""
    out = []
    for k in range(1, len(lanes)):
        if not (lanes[k].startswith(":") and lanes[k - 1] and not lanes[k - 1].startswith(":")):
            continue
        c = link_of(vm, lanes[k - 1], lanes[k])
        if c >= 0:
            out.append((k, c))
    return out


def connection_path(vm: VectorMap, c: int) -> tuple[np.ndarray, float, list[int]]:
    """(from lane + internal lanes + to lane polyline ``(P, 2)`` [m], length [m] of the from
    lane's polyline, the internal lanes) of connection ``c``."""
    via = via_chain(vm, c)
    frm = vm.lane_polyline(int(vm.link_from[c]))
    parts = [frm] + [vm.lane_polyline(v) for v in via]
    if int(vm.link_to[c]) >= 0:
        parts.append(vm.lane_polyline(int(vm.link_to[c])))
    return np.concatenate(parts), polyline_length(frm), via


def connection_lanes(vm: VectorMap, c: int, via: Sequence[int]) -> set[str]:
    """The lane ids of connection ``c``'s path: its internal lanes ``via``, from and to lane."""
    return {str(vm.lane_ids[v]) for v in via} | {str(vm.lane_ids[vm.link_from[c]]),
                                                  str(vm.lane_ids[vm.link_to[c]])}


def junction_links(vm: VectorMap, junction: str) -> dict[str, int]:
    """``{internal lane id: link}`` of every connection through ``junction``."""
    out: dict[str, int] = {}
    for c in range(len(vm.link_via)):
        v = int(vm.link_via[c])
        if v >= 0 and junction_of(str(vm.lane_ids[v])) == junction and vm.lane_kind[int(vm.link_from[c])] != INTERNAL:
            for w in via_chain(vm, c):
                out.setdefault(str(vm.lane_ids[w]), c)
    return out


def first_link(states, index, vid: str, i: int, lane_link: dict[str, int]) -> int:
    """The connection of ``vid``'s passage through the junction it is inside at step ``i``:
    the link of the first internal lane of that passage (looking back from ``i``).
    ``states[k]`` are world states, ``index[k]`` their ``{vehicle id: row}``."""
    first = ""
    for k in range(i, -1, -1):
        j = index[k].get(vid)
        if j is None:
            break
        lane = str(states[k].actors.lane[j])
        if lane not in lane_link:
            if first:
                break
            continue
        first = lane
    return lane_link.get(first, -1)


def has_priority(vm: VectorMap, oc: int, sig: dict, inside: bool) -> bool:
    """A vehicle taking link ``oc`` has priority over a yielding entry: it is already ``inside``
    the junction, or ``oc`` is major under ``sig`` (unsignalised ``M``/``O``, signalised ``G``)."""
    tls = str(vm.link_tls[oc])
    st_c = link_state(vm, oc, sig)
    return bool(inside or (tls and st_c == "G") or (not tls and st_c in "MO"))


def junction_occupancy(states, steps: Iterable[int]) -> dict[str, dict[str, list[int]]]:
    """``{junction: {vehicle id: the step indices, ascending, of ``steps`` on which it is on an
    internal lane of that junction}}``."""
    occ: dict[str, dict[str, list[int]]] = {}
    for i in steps:
        a = states[i].actors
        for j, lane in enumerate(a.lane):
            lane = str(lane)
            if lane.startswith(":"):
                occ.setdefault(junction_of(lane), {}).setdefault(str(a.ids[j]), []).append(i)
    return occ


def priority_vehicles(states, index, vm: VectorMap, ego_id: str, c: int, k: int, steps: range,
                      occupancy: dict[str, dict[str, list[int]]] | None = None) -> list[tuple[int, int, str, int]]:
    """``(step, row, vehicle id, its link)`` of every vehicle that has priority over ``ego_id``'s
    yielding link ``c`` at reference step ``k`` (the signals and who is inside are those of
    ``states[k]``), taken at the first of the contiguous ``steps`` on which it is inside ``c``'s
    junction, in the order of that step and row.  ``occupancy``: :func:`junction_occupancy` over
    at least ``steps`` (built here when not given)."""
    junction = junction_of(str(vm.lane_ids[vm.link_via[c]]))
    if len(steps) == 0:
        return []
    lo, hi = steps[0], steps[-1]
    occ = (junction_occupancy(states, steps) if occupancy is None else occupancy).get(junction, {})
    first = []
    for vid, at in occ.items():
        n = int(np.searchsorted(at, lo))
        if vid != ego_id and n < len(at) and at[n] <= hi:
            first.append((at[n], index[at[n]][vid], vid))
    first.sort()
    sig = signal_states(states[k].signals)
    lane_link = junction_links(vm, junction)
    from_edge = str(vm.lane_edge[vm.link_from[c]])
    out = []
    for i, j, vid in first:
        oc = first_link(states, index, vid, i, lane_link)
        if oc < 0 or str(vm.lane_edge[vm.link_from[oc]]) == from_edge:
            continue
        inside = vid in index[k] and junction_of(str(states[k].actors.lane[index[k][vid]])) == junction
        if has_priority(vm, oc, sig, inside):
            out.append((i, j, vid, oc))
    return out


def track(states, index, vid: str, steps: range, path: np.ndarray, on_path: set[str],
          length: float, area_in: float, area_out: float) -> ConflictTrack | None:
    """``vid``'s passage along ``path`` over ``steps``: the box centre's arclength by
    projection on the steps when it is on one of the ``on_path`` lanes, and by the distance
    driven (trapezoid of the speed) from the nearest such step on the others.  None when it is
    on fewer than 2 of ``steps`` or never on ``on_path``."""
    ks = [k for k in steps if vid in index[k]]
    if len(ks) < 2:
        return None
    rows = [(states[k].time, states[k].actors, index[k][vid]) for k in ks]
    t = np.array([r[0] for r in rows])
    xy = np.array([[a.x[j], a.y[j]] for _, a, j in rows])
    v = np.array([a.speed[j] for _, a, j in rows])
    acc = np.array([a.accel[j] for _, a, j in rows])
    on = np.array([str(a.lane[j]) in on_path for _, a, j in rows])
    if not on.any():
        return None
    driven = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    s = np.empty(len(t))
    s[on] = arclength_on_path(xy[on], path)
    on_idx = np.flatnonzero(on)
    for i in np.flatnonzero(~on):
        n = on_idx[np.argmin(np.abs(on_idx - i))]
        s[i] = s[n] + driven[i] - driven[n]
    return ConflictTrack(t, s, v, acc, float(length), float(area_in), float(area_out))


# --- the yield situation of a training sample ----------------------------------------------------

@dataclass(frozen=True, eq=False)
class PriorityVehicle:
    """A vehicle with priority over one of the demonstrator's yielding links, with its logged
    passage from the sample's ``t = 0`` on.  ``K`` track samples, ``P`` path points."""

    id: str
    link: int  # its connection through the junction (VectorMap link index)
    internal: np.ndarray  # (P, 2) [m] world: centre line of the connection's internal lanes
    from_len: float  # [m] arclength along its path (from lane, internal lanes, to lane) where ``internal`` begins
    t: np.ndarray  # (K,) [s] after the sample's t = 0, strictly increasing
    s: np.ndarray  # (K,) [m] arclength of its box centre along its path
    v: np.ndarray  # (K,) [m/s]
    accel: np.ndarray  # (K,) [m/s^2]
    length: float  # [m]
    width: float  # [m]

    def conflict_track(self, b_in: float, b_out: float) -> ConflictTrack:
        """Its track with the conflict area ``[b_in, b_out]`` [m] given as arclengths along
        ``internal`` (as :func:`~nmp_sumo.dataset.yield_rule.conflict_area` returns them)."""
        return ConflictTrack(self.t, self.s, self.v, self.accel, self.length,
                             self.from_len + b_in, self.from_len + b_out)


@dataclass(frozen=True, eq=False)
class YieldContext:
    """What the yield term of gamma needs for one sample: the vehicles with priority over the
    demonstrator's yielding links ahead (empty: no yield situation), and the plan's clock."""

    plan_dt: float = TimeConfig().plan_dt  # [s] plan step k is at k * plan_dt after t = 0
    vehicles: tuple[PriorityVehicle, ...] = ()


NO_YIELD = YieldContext()


def sample_link(vm: VectorMap, lanes: Sequence[str], k0: int, xy: np.ndarray, route: Sequence[str],
                reach: float) -> tuple[int, int]:
    """``(link, step index whose signals decide whether it must yield)`` of a vehicle's next
    junction passage at step index ``k0`` (module doc); ``(-1, k0)`` when there is none in reach.
    ``lanes``: its lane per step ("" where absent), ``xy``: its box centre at ``k0`` [m],
    ``route``: its route edges."""
    lane = lanes[k0]
    if lane.startswith(":"):
        k = k0
        while k > 0 and lanes[k - 1].startswith(":"):
            k -= 1
        if k == 0 or not lanes[k - 1]:
            return -1, k0
        return link_of(vm, lanes[k - 1], lanes[k]), k
    li = vm.lane_lookup.get(lane)
    edge = str(vm.lane_edge[li]) if li is not None else ""
    if edge not in route or route.index(edge) + 1 >= len(route):
        return -1, k0
    nxt = route[route.index(edge) + 1]
    links = [c for c in vm.links_from.get(li, ()) if int(vm.link_via[c]) >= 0 and int(vm.link_to[c]) >= 0
             and str(vm.lane_edge[vm.link_to[c]]) == nxt]
    if not links:
        return -1, k0
    taken = next((c for k, c in junction_entries(vm, lanes[k0:]) if c in links), links[0])
    poly = vm.lane_polyline(li)
    ahead = polyline_length(poly) - float(arclength_on_path(np.asarray(xy, np.float64)[None], poly)[0])
    return (taken, k0) if ahead <= reach else (-1, k0)


def yield_contexts(states, vm: VectorMap, samples: Iterable[tuple[int, str]], routes: dict,
                   time: TimeConfig, reach: float,
                   horizon: float = ENCOUNTER_HORIZON) -> dict[tuple[int, str], YieldContext]:
    """The :class:`YieldContext` of each sample ``(step, ego id)`` of one episode whose logged world
    states are ``states`` (every step, in order) and whose vehicles' route edges are ``routes``
    (``{vehicle id: edges}``): module doc.  Samples without a priority vehicle are left out
    (their context is :data:`NO_YIELD`)."""
    states = list(states)
    if not states:
        return {}
    index = [dict(zip(st.actors.ids.tolist(), range(len(st.actors)))) for st in states]
    pos = {int(st.step): k for k, st in enumerate(states)}
    times = np.array([st.time for st in states])
    dt = float(np.median(np.diff(times))) if len(states) > 1 else time.sim_dt
    pad = int(round(horizon / dt))
    n_plan = int(round(time.horizon / dt))
    occupancy = junction_occupancy(states, range(len(states)))
    egos: dict[str, list[str]] = {}
    paths: dict[int, tuple] = {}
    tracks: dict[tuple[str, int], ConflictTrack | None] = {}
    out: dict[tuple[int, str], YieldContext] = {}
    for step, vid in samples:
        k0 = pos.get(int(step))
        if k0 is None or vid not in index[k0]:
            continue
        if vid not in egos:
            egos[vid] = [str(st.actors.lane[index[k][vid]]) if vid in index[k] else "" for k, st in enumerate(states)]
        a0, j0 = states[k0].actors, index[k0][vid]
        c, k_sig = sample_link(vm, egos[vid], k0, np.array([a0.x[j0], a0.y[j0]]), routes.get(vid, ()), reach)
        if c < 0 or not via_chain(vm, c) or not must_yield(vm, c, signal_states(states[k_sig].signals)):
            continue
        vehicles = []
        steps = range(k0, min(len(states), k0 + n_plan + pad))
        for i, j, oid, oc in priority_vehicles(states, index, vm, vid, c, k0, steps, occupancy):
            if oc not in paths:
                o_path, o_from_len, o_via = connection_path(vm, oc)
                internal = np.concatenate([vm.lane_polyline(v) for v in o_via]) if o_via else None
                paths[oc] = (o_path, o_from_len, internal, connection_lanes(vm, oc, o_via))
            o_path, o_from_len, internal, o_on = paths[oc]
            a = states[i].actors
            if (oid, oc) not in tracks:  # its whole logged presence, sliced per sample below
                tracks[(oid, oc)] = track(states, index, oid, range(len(states)), o_path, o_on,
                                          float(a.length[j]), 0.0, 0.0)
            tr = tracks[(oid, oc)]
            if tr is None or internal is None:
                continue
            # from t = 0 to 3 x the encounter horizon after it is first seen inside (the closed loop's window)
            w = slice(int(np.searchsorted(tr.t, times[k0] - 1e-6)),
                      int(np.searchsorted(tr.t, times[min(len(states), i + 3 * pad) - 1] + 1e-6)))
            if w.stop - w.start < 2:
                continue
            vehicles.append(PriorityVehicle(oid, int(oc), internal, float(o_from_len), tr.t[w] - times[k0],
                                            tr.s[w], tr.v[w], tr.accel[w], float(a.length[j]), float(a.width[j])))
        if vehicles:
            out[(int(step), vid)] = YieldContext(time.plan_dt, tuple(vehicles))
    return out
