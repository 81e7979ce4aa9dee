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

Every position is world frame (SUMO network x/y [m]), box centres.
"""

from __future__ import annotations

from typing import Iterable, Sequence

import numpy as np

from nmp_sumo.dataset.yield_rule import ConflictTrack, arclength_on_path
from nmp_sumo.sensors.hdmap.polyline import polyline_length
from nmp_sumo.sensors.hdmap.vector import INTERNAL, YIELD_STATES, VectorMap
from nmp_sumo.sim.state import SignalLink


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


def priority_vehicles(states, index, vm: VectorMap, ego_id: str, c: int, k: int,
                      steps: Iterable[int]) -> list[tuple[int, int, str, int]]:
    """``(step, row, vehicle id, its link)`` of every vehicle that has priority over ``ego_id``'s
    yielding link ``c`` at reference step ``k`` (the signals and who is inside are those of
    ``states[k]``), taken at the first of ``steps`` on which it is inside ``c``'s junction."""
    junction = junction_of(str(vm.lane_ids[vm.link_via[c]]))
    sig = signal_states(states[k].signals)
    lane_link = junction_links(vm, junction)
    from_edge = str(vm.lane_edge[vm.link_from[c]])
    seen: set[str] = set()
    out = []
    for i in steps:
        a = states[i].actors
        for j in range(len(a)):
            vid = str(a.ids[j])
            lane = str(a.lane[j])
            if vid == ego_id or vid in seen or junction_of(lane) != junction:
                continue
            seen.add(vid)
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
