"""A failure to yield, from two surrogate safety measures at a junction conflict area.

The *conflict area* is where the paths of two vehicles through a junction cross or merge: the
stretch of each path whose centre line lies within the sum of the two half widths of the other
path's centre line (:func:`conflict_area`).  Each vehicle's passage is a :class:`ConflictTrack`:
time-stamped arclengths of its box centre along its own path, with the conflict area's start and
end on that path.

- **Post-encroachment time** (PET; Allen et al. 1978, the measure FHWA's SSAM reports for
  crossing and merging conflicts, Gettman & Head 2003, FHWA-RD-03-050; Gettman et al. 2008,
  FHWA-HRT-08-051): the time from the first vehicle's rear leaving the conflict area to the
  second vehicle's front entering it [s].  0 when the second enters before the first has left.
- **Deceleration rate to avoid the crash** (DRAC; Cooper & Ferguson 1976, Almqvist et al. 1991)
  that the priority vehicle needed [m/s^2]: the larger of

  - the *kinematic* DRAC ``v^2 / (2 d)`` at the moment the ego's front enters the conflict area,
    ``v`` the priority vehicle's speed and ``d`` its front's distance to the conflict area (the
    deceleration that stops it before the area the ego now occupies), and
  - the deceleration it *applied* (the logged ``-accel``) while the ego occupied the conflict
    area and before it reached it.

  Both, because they fail in opposite ways: a priority driver who anticipates the ego brakes
  before the ego enters, so at the entry the kinematic value is already small although the ego
  forced the brake; a priority driver who does not react at all (or a log without
  accelerations) shows only the kinematic value.

A **failure to yield** is an encounter in which the ego, on a link that must yield, entered the
conflict area first and then either the priority vehicle arrived within ``pet_threshold`` of the
ego leaving it (``pet < pet_threshold``) or needed a DRAC above ``drac_threshold``.  When the
priority vehicle entered the area first, the ego yielded: no failure, whatever the gap.

Thresholds (:class:`YieldRuleConfig`):

- ``pet_threshold`` = 1.5 s: the critical-conflict threshold of Peesapati et al. (2018, "Can
  post encroachment time substitute intersection characteristics in crash prediction models?",
  J. Safety Research), as listed in the criticality-metrics review (Westhofen et al. 2023,
  "Criticality metrics for automated driving", Arch. Comput. Methods Eng.), beside < 1 s
  (Varhelyi 1998) for serious and > 2 s for normal interactions; SSAM itself records every
  crossing conflict up to PET 5 s and leaves the severity cut to the analyst, and SUMO's SSM
  device logs PET below 2 s by default.
- ``drac_threshold`` = 3.35 m/s^2: the DRAC above which an encounter is a traffic conflict in
  the surrogate-safety literature (Archer 2005, "Indicators for traffic safety assessment and
  prediction", KTH, and the studies after it); SUMO's SSM device uses 3.0 m/s^2 by default and
  Huber et al. (2020) 3.4 m/s^2 for a required deceleration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nmp_sumo.sensors.hdmap.polyline import segments_intersect

PET_THRESHOLD = 1.5  # [s] critical post-encroachment time (Peesapati et al. 2018)
DRAC_THRESHOLD = 3.35  # [m/s^2] conflict deceleration rate to avoid the crash (Archer 2005)


@dataclass(frozen=True)
class YieldRuleConfig:
    """The two thresholds of the failure-to-yield decision (module doc)."""

    pet_threshold: float = PET_THRESHOLD  # [s] a failure when PET < this
    drac_threshold: float = DRAC_THRESHOLD  # [m/s^2] a failure when DRAC > this

    def __post_init__(self) -> None:
        if not (math.isfinite(self.pet_threshold) and self.pet_threshold > 0):
            raise ValueError(f"pet_threshold: must be a positive number of seconds, got {self.pet_threshold}")
        if not (math.isfinite(self.drac_threshold) and self.drac_threshold > 0):
            raise ValueError(f"drac_threshold: must be a positive deceleration [m/s^2], got {self.drac_threshold}")


@dataclass(frozen=True)
class ConflictTrack:
    """One vehicle's passage along its own path through a conflict area.

    Shapes: ``t``, ``s``, ``v``, ``accel`` are ``(N,)``, ``t`` strictly increasing."""

    t: np.ndarray  # (N,) [s]
    s: np.ndarray  # (N,) [m] arclength of the box centre along the vehicle's path
    v: np.ndarray  # (N,) [m/s]
    accel: np.ndarray  # (N,) [m/s^2] (negative: braking)
    length: float  # [m] box length
    area_in: float  # [m] arclength along this path where the conflict area begins
    area_out: float  # [m] and where it ends

    def __post_init__(self) -> None:
        n = len(self.t)
        for name in ("t", "s", "v", "accel"):
            a = getattr(self, name)
            if np.ndim(a) != 1 or len(a) != n:
                raise ValueError(f"{name}: must be a 1-d array of the same length as t ({n}), got shape {np.shape(a)}")
        if n == 0:
            raise ValueError("t: a track needs at least one sample")
        if n > 1 and not np.all(np.diff(self.t) > 0):
            raise ValueError("t: must be strictly increasing")
        if not self.length > 0:
            raise ValueError(f"length: must be positive [m], got {self.length}")
        if not self.area_in <= self.area_out:
            raise ValueError(f"area_in: must not lie after area_out, got {self.area_in} > {self.area_out}")

    def entry_time(self) -> float:
        """[s] when the front (``s + length / 2``) first reaches ``area_in``; NaN if never."""
        return _first_crossing(self.t, self.s + 0.5 * self.length, self.area_in)

    def exit_time(self) -> float:
        """[s] when the rear (``s - length / 2``) first passes ``area_out``; NaN if never."""
        return _first_crossing(self.t, self.s - 0.5 * self.length, self.area_out)


def _first_crossing(t: np.ndarray, x: np.ndarray, level: float) -> float:
    """The first time ``x(t) >= level``, linear between samples (``t[0]`` when already there)."""
    above = np.flatnonzero(x >= level)
    if len(above) == 0:
        return float("nan")
    i = int(above[0])
    if i == 0:
        return float(t[0])
    x0, x1 = float(x[i - 1]), float(x[i])
    f = (level - x0) / (x1 - x0) if x1 > x0 else 1.0
    return float(t[i - 1] + f * (t[i] - t[i - 1]))


@dataclass(frozen=True)
class Encounter:
    """The ego and one priority vehicle at one conflict area."""

    ego_entered_first: bool  # the ego's front reached the area no later than the other's
    pet: float  # [s] NaN when the other entered first or never arrived
    drac: float  # [m/s^2] max(drac_kinematic, drac_applied); NaN when the other entered first
    drac_kinematic: float  # [m/s^2] v^2 / (2 d) at the ego's entry
    drac_applied: float  # [m/s^2] the other's hardest braking while the ego held the area


def encounter(ego: ConflictTrack, other: ConflictTrack) -> Encounter:
    """PET and DRAC of the priority vehicle ``other`` after the ego's entry (module doc)."""
    nan = float("nan")
    e_in, e_out, o_in = ego.entry_time(), ego.exit_time(), other.entry_time()
    if math.isnan(e_in) or (not math.isnan(o_in) and o_in < e_in):
        return Encounter(False, nan, nan, nan, nan)
    pet = nan
    if not math.isnan(o_in):
        pet = 0.0 if math.isnan(e_out) else max(0.0, o_in - e_out)
    # kinematic: the stopping deceleration at the ego's entry, from the other's interpolated state
    kin = 0.0
    if other.t[0] <= e_in <= other.t[-1]:
        front = float(np.interp(e_in, other.t, other.s)) + 0.5 * other.length
        v = float(np.interp(e_in, other.t, other.v))
        d = other.area_in - front
        kin = v * v / (2.0 * d) if d > 1e-6 else (math.inf if v > 0 else 0.0)
    # applied: the hardest logged braking from the ego's entry until the other arrives or the
    # ego has left (whichever is first)
    end = min(x for x in (o_in, e_out, math.inf) if not math.isnan(x))
    during = (other.t >= e_in) & (other.t <= end)
    applied = float(max(0.0, -float(other.accel[during].min()))) if during.any() else 0.0
    return Encounter(True, pet, max(kin, applied), kin, applied)


def is_failure(enc: Encounter, cfg: YieldRuleConfig = YieldRuleConfig()) -> bool:
    """A failure to yield: the ego entered first and PET < ``pet_threshold`` or DRAC >
    ``drac_threshold`` (module doc)."""
    if not enc.ego_entered_first:
        return False
    pet_bad = not math.isnan(enc.pet) and enc.pet < cfg.pet_threshold
    drac_bad = not math.isnan(enc.drac) and enc.drac > cfg.drac_threshold
    return pet_bad or drac_bad


# --- geometry of a conflict area -----------------------------------------------------------------

def arclength_on_path(pts: np.ndarray, path: np.ndarray) -> np.ndarray:
    """Arclength [m] along the polyline ``path`` ``(P, 2)`` of the nearest point to each of
    ``pts`` ``(K, 2)``: ``(K,)``."""
    pts = np.asarray(pts, dtype=np.float64).reshape(-1, 2)
    path = np.asarray(path, dtype=np.float64).reshape(-1, 2)
    if len(path) < 2:
        raise ValueError(f"path: needs at least 2 points, got {len(path)}")
    a, b = path[:-1], path[1:]
    ab = b - a
    seg = np.linalg.norm(ab, axis=1)
    start = np.concatenate([[0.0], np.cumsum(seg)[:-1]])
    u = np.clip(np.einsum("kpi,pi->kp", pts[:, None, :] - a[None], ab) / np.maximum(seg * seg, 1e-12), 0.0, 1.0)
    foot = a[None] + u[..., None] * ab[None]
    d2 = np.sum((pts[:, None, :] - foot) ** 2, axis=-1)
    k = np.argmin(d2, axis=1)
    return start[k] + u[np.arange(len(pts)), k] * seg[k]


def _resample(path: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    s = np.linspace(0.0, cum[-1], max(int(np.ceil(cum[-1] / spacing)), 1) + 1)
    return s, np.stack([np.interp(s, cum, path[:, 0]), np.interp(s, cum, path[:, 1])], axis=1)


def _near(path: np.ndarray, other: np.ndarray, reach: float, spacing: float) -> tuple[float, float] | None:
    s, p = _resample(path, spacing)
    a, b = other[:-1], other[1:]
    ab = b - a
    u = np.clip(np.einsum("kpi,pi->kp", p[:, None, :] - a[None], ab)
                / np.maximum(np.sum(ab * ab, axis=1), 1e-12), 0.0, 1.0)
    d = np.sqrt(np.sum((p[:, None, :] - (a[None] + u[..., None] * ab[None])) ** 2, axis=-1)).min(axis=1)
    idx = np.flatnonzero(d <= reach)
    return None if len(idx) == 0 else (float(s[idx[0]]), float(s[idx[-1]]))


def conflict_area(path_a: np.ndarray, path_b: np.ndarray, half_widths: float,
                  spacing: float = 0.25) -> tuple[float, float, float, float] | None:
    """The conflict area of two paths ``(P, 2)`` [m] through a junction: ``(a_in, a_out, b_in,
    b_out)``, the first and last arclength [m] along each path whose centre line lies within
    ``half_widths`` [m] (the sum of the two vehicles' half widths) of the other path; None when
    the paths never come that close.  Sampled every ``spacing`` [m]."""
    if not half_widths > 0:
        raise ValueError(f"half_widths: must be positive [m], got {half_widths}")
    pa = np.asarray(path_a, dtype=np.float64).reshape(-1, 2)
    pb = np.asarray(path_b, dtype=np.float64).reshape(-1, 2)
    ra, rb = _near(pa, pb, half_widths, spacing), _near(pb, pa, half_widths, spacing)
    if ra is None or rb is None:
        return None
    return ra[0], ra[1], rb[0], rb[1]


def conflict_areas(paths: np.ndarray, other: np.ndarray, half_widths: float,
                   spacing: float = 0.25) -> np.ndarray:
    """:func:`conflict_area` of each of ``N`` paths ``(N, K, 2)`` [m] with one path ``other``
    ``(P, 2)``, vectorised: ``(N, 4)`` rows ``(a_in, a_out, b_in, b_out)`` [m] (``a`` on
    ``paths[n]``, ``b`` on ``other``), NaN where the paths never come within ``half_widths``."""
    if not half_widths > 0:
        raise ValueError(f"half_widths: must be positive [m], got {half_widths}")
    pa = np.asarray(paths, dtype=np.float64)
    pb = np.asarray(other, dtype=np.float64).reshape(-1, 2)
    if pa.ndim != 3 or pa.shape[2] != 2 or pa.shape[1] < 2:
        raise ValueError(f"paths: must be (N, K >= 2, 2), got shape {pa.shape}")
    n, k = pa.shape[:2]
    out = np.full((n, 4), np.nan)
    if n == 0:
        return out
    # only paths whose polyline comes within reach of other's can conflict (exact: the samples
    # lie on the polylines)
    rows = np.flatnonzero(_polyline_distance(pa, pb) <= half_widths)
    if len(rows) == 0:
        return out
    pa = pa[rows]
    # b -> a: other resampled once, against every path's segments
    sb, qb = _resample(pb, spacing)
    near_b = _dist_to_polyline(np.broadcast_to(qb, (len(rows),) + qb.shape), pa) <= half_widths  # (m, Q)
    m = len(rows)
    # a -> b: each path resampled as _resample does (its own count of points), padded
    seg = np.linalg.norm(np.diff(pa, axis=1), axis=2)  # (m, K-1)
    cum = np.concatenate([np.zeros((m, 1)), np.cumsum(seg, axis=1)], axis=1)  # (m, K)
    total = cum[:, -1]
    cnt = np.maximum(np.ceil(total / spacing).astype(np.int64), 1) + 1  # (m,)
    j = np.arange(int(cnt.max()))
    valid = j[None] < cnt[:, None]
    s = np.where(valid, total[:, None] * (j[None] / np.maximum(cnt[:, None] - 1, 1)), 0.0)
    s = np.minimum(s, total[:, None])
    seg_i = np.clip((s[:, :, None] >= cum[:, None, 1:-1]).sum(-1), 0, k - 2)  # (m, M)
    r = np.arange(m)[:, None]
    c0, sl = cum[r, seg_i], seg[r, seg_i]
    f = np.where(sl > 0, (s - c0) / np.where(sl > 0, sl, 1.0), 0.0)
    p0, p1 = pa[r, seg_i], pa[r, seg_i + 1]
    pts = p0 + f[..., None] * (p1 - p0)  # (m, M, 2)
    # only points inside other's box + reach can be near it
    cand = valid & np.all((pts >= pb.min(axis=0) - half_widths) & (pts <= pb.max(axis=0) + half_widths), axis=-1)
    near_a = np.zeros_like(cand)
    if cand.any():
        near_a[cand] = _dist_to_polyline(pts[cand][None], pb[None])[0] <= half_widths
    hit = near_a.any(1)
    if not hit.any():
        return out
    first_a = np.argmax(near_a, axis=1)
    last_a = near_a.shape[1] - 1 - np.argmax(near_a[:, ::-1], axis=1)
    first_b = np.argmax(near_b, axis=1)
    last_b = near_b.shape[1] - 1 - np.argmax(near_b[:, ::-1], axis=1)
    rr = np.arange(m)
    res = np.stack([s[rr, first_a], s[rr, last_a], sb[first_b], sb[last_b]], axis=1)
    out[rows[hit]] = res[hit]
    return out


def _polyline_distance(pa: np.ndarray, pb: np.ndarray) -> np.ndarray:
    """Distance [m] between each polyline ``pa (N, K, 2)`` and the polyline ``pb (P, 2)``: ``(N,)``
    (0 where they cross; else the least endpoint-to-segment distance)."""
    a0, a1 = pa[:, :-1, None], pa[:, 1:, None]  # (N, K-1, 1, 2)
    b0, b1 = pb[None, None, :-1], pb[None, None, 1:]  # (1, 1, P-1, 2)
    cross = segments_intersect(a0, a1, b0, b1).any(axis=(1, 2))

    def point_seg(q, s0, s1):
        d = s1 - s0
        u = np.clip(np.sum((q - s0) * d, axis=-1) / np.maximum(np.sum(d * d, axis=-1), 1e-12), 0.0, 1.0)
        return np.sqrt(np.sum((q - (s0 + u[..., None] * d)) ** 2, axis=-1))
    d = np.minimum(np.minimum(point_seg(a0, b0, b1), point_seg(a1, b0, b1)),
                   np.minimum(point_seg(b0, a0, a1), point_seg(b1, a0, a1))).min(axis=(1, 2))
    return np.where(cross, 0.0, d)


def _dist_to_polyline(pts: np.ndarray, lines: np.ndarray) -> np.ndarray:
    """Distance [m] of points ``(N, M, 2)`` to polylines ``(N or 1, P, 2)``: ``(N, M)``."""
    a, b = lines[:, None, :-1], lines[:, None, 1:]  # (N, 1, P-1, 2)
    ab = b - a
    q = pts[:, :, None, :]
    u = np.clip(np.sum((q - a) * ab, axis=-1) / np.maximum(np.sum(ab * ab, axis=-1), 1e-12), 0.0, 1.0)
    return np.sqrt(np.sum((q - (a + u[..., None] * ab)) ** 2, axis=-1)).min(axis=-1)


@dataclass(frozen=True)
class Encounters:
    """:class:`Encounter` of each of ``N`` ego tracks with one other vehicle, as ``(N,)`` arrays,
    with the ego's entry time (:func:`encounters`)."""

    ego_entered_first: np.ndarray  # (N,) bool
    pet: np.ndarray  # (N,) [s]
    drac: np.ndarray  # (N,) [m/s^2]
    drac_kinematic: np.ndarray  # (N,) [m/s^2]
    drac_applied: np.ndarray  # (N,) [m/s^2]
    entry_time: np.ndarray  # (N,) [s] the ego's front reaching its area; NaN if never


def _first_crossings(t: np.ndarray, x: np.ndarray, level: np.ndarray) -> np.ndarray:
    """:func:`_first_crossing` of each row: ``t (K,)``, ``x (N, K)``, ``level (N,)`` -> ``(N,)``."""
    above = x >= level[:, None]
    has = above.any(axis=1)
    i = np.argmax(above, axis=1)
    rows = np.arange(len(x))
    x0, x1 = x[rows, np.maximum(i - 1, 0)], x[rows, i]
    f = np.where(x1 > x0, (level - x0) / np.where(x1 > x0, x1 - x0, 1.0), 1.0)
    t0, t1 = t[np.maximum(i - 1, 0)], t[i]
    out = np.where(i == 0, t[0], t0 + f * (t1 - t0))
    return np.where(has, out, np.nan)


def encounters(t: np.ndarray, s: np.ndarray, length: float, area_in: np.ndarray, area_out: np.ndarray,
               other: ConflictTrack, other_in: np.ndarray, other_out: np.ndarray) -> Encounters:
    """:func:`encounter` of ``N`` ego tracks at the times ``t (T,)`` [s] (arclengths ``s (N, T)`` [m]
    along their own paths, box length ``length`` [m], conflict areas ``[area_in, area_out] (N,)``)
    with ``other`` (its own ``area_in``/``area_out`` replaced by ``other_in``, ``other_out (N,)``:
    the conflict area differs per ego track), vectorised.  Row ``n`` equals ``encounter`` of the
    tracks built from row ``n``."""
    t = np.asarray(t, np.float64)
    s = np.asarray(s, np.float64).reshape(-1, len(t))
    n = len(s)
    e_in = _first_crossings(t, s + 0.5 * length, np.asarray(area_in, np.float64))
    e_out = _first_crossings(t, s - 0.5 * length, np.asarray(area_out, np.float64))
    front = other.s + 0.5 * other.length
    o_in = _first_crossings(other.t, np.broadcast_to(front, (n, len(front))), np.asarray(other_in, np.float64))
    first = ~np.isnan(e_in) & (np.isnan(o_in) | ~(o_in < e_in))
    pet = np.where(np.isnan(o_in), np.nan, np.where(np.isnan(e_out), 0.0, np.maximum(0.0, o_in - e_out)))
    # kinematic: the stopping deceleration at the ego's entry, from the other's interpolated state
    within = (other.t[0] <= e_in) & (e_in <= other.t[-1])
    e_at = np.where(within, e_in, other.t[0])
    d = np.asarray(other_in, np.float64) - (np.interp(e_at, other.t, other.s) + 0.5 * other.length)
    v = np.interp(e_at, other.t, other.v)
    with np.errstate(divide="ignore", invalid="ignore"):
        kin = np.where(d > 1e-6, v * v / (2.0 * np.where(d > 1e-6, d, 1.0)), np.where(v > 0, np.inf, 0.0))
    kin = np.where(within, kin, 0.0)
    # applied: the hardest logged braking from the ego's entry until the other arrives or the ego
    # has left (whichever is first)
    end = np.fmin(np.where(np.isnan(o_in), np.inf, o_in), np.where(np.isnan(e_out), np.inf, e_out))
    during = (other.t[None] >= e_in[:, None]) & (other.t[None] <= end[:, None])
    hardest = np.where(during, other.accel[None], np.inf).min(axis=1)
    applied = np.where(during.any(axis=1), np.maximum(0.0, -hardest), 0.0)
    nan = np.full(n, np.nan)
    return Encounters(first, np.where(first, pet, nan), np.where(first, np.maximum(kin, applied), nan),
                      np.where(first, kin, nan), np.where(first, applied, nan), e_in)


def failures(enc: Encounters, cfg: YieldRuleConfig = YieldRuleConfig()) -> np.ndarray:
    """:func:`is_failure` of each row of ``enc``: ``(N,)`` bool."""
    with np.errstate(invalid="ignore"):
        pet_bad = ~np.isnan(enc.pet) & (enc.pet < cfg.pet_threshold)
        drac_bad = ~np.isnan(enc.drac) & (enc.drac > cfg.drac_threshold)
    return enc.ego_entered_first & (pet_bad | drac_bad)
