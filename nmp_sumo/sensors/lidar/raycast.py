"""The raycaster: actor boxes standing on a ground plane -> one LiDAR sweep.

The scene is made of vertical boxes (SUMO footprints extruded to their height) standing on the
plane ``z = 0`` of the world, and that plane.  Every ray returns its first hit, so occlusion is
exact.  The structure is what makes it fast (``nmp-sumo bench lidar`` compares it with Embree):

1. every box is transformed once into the sensor frame and culled to the azimuth columns its
   footprint covers (a box seen from outside spans less than pi of azimuth);
2. per column, the 2D ray-rectangle entry/exit ``[s_in, s_out]`` (horizontal distance [m]) is
   computed once for every box in that column, and the boxes are sorted by ``s_in``;
3. per beam of that column, ``z = s * tan(elevation)`` is linear in ``s``, so the box's 3D
   interval is ``[s_in, s_out]`` clipped by the slab ``z_bottom <= z <= z_top`` -- two divisions;
   the ground hit is analytic, ``s = mount_height / tan(-elevation)``; boxes are scanned nearest
   ``s_in`` first and the scan stops as soon as ``s_in`` passes the best hit.

A ray that starts inside a box (an actor overlapping the sensor) hits that box's far side, as a
triangle mesh of it would; the ego's own box (``exclude``) is never hit.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numba
import numpy as np
from numba import njit, prange

from nmp_sumo.sensors.lidar.sensor import LidarConfig
from nmp_sumo.sim.state import WorldState

NO_HIT = -2  # actor code of a ray that returned nothing (internal; never in a Sweep)
GROUND = -1  # actor code of ground / static-structure returns


@dataclass(frozen=True)
class Sweep:
    """One LiDAR sweep.

    ``points`` are in the sensor frame (see :mod:`nmp_sumo.sensors.lidar.sensor`), ordered by column
    (azimuth) then beam (top first).  ``actor[p]`` is the index into the scene's actor boxes of
    what point ``p`` hit, ``-1`` for the ground or a static structure.  ``point_counts[k]`` is the
    number of points on actor ``k`` (0 for the excluded ego).
    """

    points: np.ndarray  # (P, 3) float32 [m] sensor frame
    actor: np.ndarray  # (P,) int32
    point_counts: np.ndarray  # (N,) int32


# --- compiled kernels -------------------------------------------------------------------------

@njit(cache=True)
def _wrap(a):
    """Radians to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@njit(cache=True)
def _column_ranges(cx, cy, hl, hw, ch, sh, n_az, max_range):
    """First column ``j0[k]`` and number of columns ``nc[k]`` of each box (sensor frame)."""
    n = cx.shape[0]
    j0 = np.zeros(n, dtype=np.int64)
    nc = np.zeros(n, dtype=np.int64)
    dth = 2.0 * math.pi / n_az
    for k in range(n):
        # the sensor origin in the box's local frame
        ox = -(ch[k] * cx[k] + sh[k] * cy[k])
        oy = sh[k] * cx[k] - ch[k] * cy[k]
        dx = max(abs(ox) - hl[k], 0.0)
        dy = max(abs(oy) - hw[k], 0.0)
        if dx * dx + dy * dy > max_range * max_range:
            continue  # entirely out of range
        if abs(ox) <= hl[k] + 1e-9 and abs(oy) <= hw[k] + 1e-9:
            nc[k] = n_az  # the sensor is inside (or on) the footprint: every column
            continue
        phc = math.atan2(cy[k], cx[k])
        dmin = 0.0
        dmax = 0.0
        for a in (-1.0, 1.0):
            for b in (-1.0, 1.0):
                px = cx[k] + ch[k] * a * hl[k] - sh[k] * b * hw[k]
                py = cy[k] + sh[k] * a * hl[k] + ch[k] * b * hw[k]
                d = _wrap(math.atan2(py, px) - phc)
                dmin = min(dmin, d)
                dmax = max(dmax, d)
        lo = int(math.floor((phc + dmin) / dth)) - 1  # one column of margin either side
        hi = int(math.ceil((phc + dmax) / dth)) + 1
        j0[k] = lo % n_az
        nc[k] = min(hi - lo + 1, n_az)
    return j0, nc


@njit(cache=True)
def _bucket_by_column(j0, nc, n_az):
    """CSR of boxes per column: ``ids[off[j]:off[j+1]]`` are the boxes that column j may hit."""
    counts = np.zeros(n_az + 1, dtype=np.int64)
    for k in range(j0.shape[0]):
        for m in range(nc[k]):
            counts[(j0[k] + m) % n_az + 1] += 1
    off = np.cumsum(counts)
    fill = off[:-1].copy()
    ids = np.empty(off[-1], dtype=np.int64)
    for k in range(j0.shape[0]):
        for m in range(nc[k]):
            j = (j0[k] + m) % n_az
            ids[fill[j]] = k
            fill[j] += 1
    return off, ids


@njit(cache=True)
def _cast_column(j, cx, cy, hl, hw, ch, sh, ztop, zbot, zground, off, ids, tan_el, smax, n_az,
                 e_in, e_out, e_id, s_arr, hit_arr):
    """Cast every beam of column ``j``: fills ``s_arr[j]`` (horizontal hit distance [m], inf: no
    return) and ``hit_arr[j]`` (scene box, ``GROUND`` or ``NO_HIT``).  ``zground`` is the
    ground's z in the sensor frame (``-mount_height``) [m]; ``e_in``, ``e_out``, ``e_id`` are
    scratch indexed like ``ids`` (each column only touches its own CSR segment)."""
    th = 2.0 * math.pi * j / n_az
    dcx = math.cos(th)
    dcy = math.sin(th)
    a = off[j]
    b = off[j + 1]
    # 2D ray-rectangle slab for every box of this column
    for e in range(a, b):
        k = ids[e]
        e_id[e] = k
        ox = -(ch[k] * cx[k] + sh[k] * cy[k])
        oy = sh[k] * cx[k] - ch[k] * cy[k]
        ux = ch[k] * dcx + sh[k] * dcy
        uy = -sh[k] * dcx + ch[k] * dcy
        t0 = -np.inf
        t1 = np.inf
        if abs(ux) < 1e-12:
            if abs(ox) > hl[k]:
                t0 = np.inf
        else:
            p0 = (-hl[k] - ox) / ux
            p1 = (hl[k] - ox) / ux
            t0 = max(t0, min(p0, p1))
            t1 = min(t1, max(p0, p1))
        if abs(uy) < 1e-12:
            if abs(oy) > hw[k]:
                t0 = np.inf
        else:
            p0 = (-hw[k] - oy) / uy
            p1 = (hw[k] - oy) / uy
            t0 = max(t0, min(p0, p1))
            t1 = min(t1, max(p0, p1))
        if t1 < 0.0 or t0 > t1:
            t0 = np.inf  # missed, or behind the sensor
        e_in[e] = t0
        e_out[e] = t1
    # insertion sort of this column's boxes by entry distance (a handful of boxes)
    for e in range(a + 1, b):
        vi = e_in[e]
        vo = e_out[e]
        vk = e_id[e]
        q = e - 1
        while q >= a and e_in[q] > vi:
            e_in[q + 1] = e_in[q]
            e_out[q + 1] = e_out[q]
            e_id[q + 1] = e_id[q]
            q -= 1
        e_in[q + 1] = vi
        e_out[q + 1] = vo
        e_id[q + 1] = vk
    # every beam: the ground analytically, then the boxes nearest-first with early exit
    for i in range(tan_el.shape[0]):
        t = tan_el[i]
        best = np.inf
        what = NO_HIT
        if t < 0.0:
            sg = zground / t
            if sg <= smax[i]:
                best = sg
                what = GROUND
        for e in range(a, b):
            s_in = e_in[e]
            if max(s_in, 0.0) >= best or s_in > smax[i]:
                break
            k = e_id[e]
            lo = s_in
            hi = e_out[e]
            # z = s * t is linear in s: clip [s_in, s_out] by zbot <= z <= ztop
            if t > 0.0:
                hi = min(hi, ztop[k] / t)
                lo = max(lo, zbot[k] / t)
            elif t < 0.0:
                hi = min(hi, zbot[k] / t)
                lo = max(lo, ztop[k] / t)
            elif zbot[k] > 0.0 or ztop[k] < 0.0:
                continue
            if lo > hi or hi < 0.0:
                continue
            s_hit = lo if lo >= 0.0 else hi  # from inside a box: its far side
            if s_hit < best and s_hit <= smax[i]:
                best = s_hit
                what = k
        s_arr[j, i] = best
        hit_arr[j, i] = what


@njit(cache=True)
def _cast_serial(cx, cy, hl, hw, ch, sh, ztop, zbot, zground, off, ids, tan_el, smax, n_az,
                 stride):
    """All columns on one thread; returns ``s (n_az, n_beams)`` [m] and ``hit`` (int32).
    (``stride`` is unused: the signature is :func:`_cast_parallel`'s.)"""
    s_arr = np.full((n_az, tan_el.shape[0]), np.inf)
    hit_arr = np.full((n_az, tan_el.shape[0]), NO_HIT, dtype=np.int32)
    e_in = np.empty(ids.shape[0])
    e_out = np.empty(ids.shape[0])
    e_id = np.empty(ids.shape[0], dtype=np.int64)
    for j in range(n_az):
        _cast_column(j, cx, cy, hl, hw, ch, sh, ztop, zbot, zground, off, ids, tan_el, smax,
                     n_az, e_in, e_out, e_id, s_arr, hit_arr)
    return s_arr, hit_arr


@njit(cache=True, parallel=True)
def _cast_parallel(cx, cy, hl, hw, ch, sh, ztop, zbot, zground, off, ids, tan_el, smax, n_az,
                   stride):
    """As :func:`_cast_serial`, columns spread over numba's threads.

    ``stride`` (coprime with ``n_az``) scatters neighbouring columns across threads: the static
    schedule of ``prange`` then balances columns that see near boxes with those that see none.
    """
    s_arr = np.full((n_az, tan_el.shape[0]), np.inf)
    hit_arr = np.full((n_az, tan_el.shape[0]), NO_HIT, dtype=np.int32)
    e_in = np.empty(ids.shape[0])
    e_out = np.empty(ids.shape[0])
    e_id = np.empty(ids.shape[0], dtype=np.int64)
    for p in prange(n_az):
        _cast_column((p * stride) % n_az, cx, cy, hl, hw, ch, sh, ztop, zbot, zground, off, ids,
                     tan_el, smax, n_az, e_in, e_out, e_id, s_arr, hit_arr)
    return s_arr, hit_arr


@njit(cache=True)
def _compact(s, hit, tan_el, n_az, code):
    """Hits -> points ``(P, 3)`` float32 in the sensor frame and what each hit ``(P,)`` int32:
    ``code[box]`` for a scene box, ``GROUND`` for the ground."""
    nb = tan_el.shape[0]
    n = 0
    for j in range(n_az):
        for i in range(nb):
            if hit[j, i] != NO_HIT:
                n += 1
    pts = np.empty((n, 3), dtype=np.float32)
    what = np.empty(n, dtype=np.int32)
    p = 0
    for j in range(n_az):
        th = 2.0 * math.pi * j / n_az
        c = math.cos(th)
        sn = math.sin(th)
        for i in range(nb):
            if hit[j, i] != NO_HIT:
                d = s[j, i]
                pts[p, 0] = d * c
                pts[p, 1] = d * sn
                pts[p, 2] = d * tan_el[i]
                k = hit[j, i]
                what[p] = code[k] if k >= 0 else GROUND
                p += 1
    return pts, what


# --- Python API -------------------------------------------------------------------------------

def _scene_in_sensor_frame(boxes, heights, sensor_pose, cfg: LidarConfig, exclude: int,
                           static_boxes):
    """Checked boxes ``(N+M, ...)`` in the sensor frame: centre, half sizes, cos/sin, z slab."""
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 5)
    heights = np.asarray(heights, dtype=np.float64).reshape(-1)
    if len(heights) != len(boxes):
        raise ValueError(f"heights: {len(heights)} entries for {len(boxes)} boxes")
    if static_boxes is None:
        static_boxes = np.zeros((0, 6))
    static_boxes = np.asarray(static_boxes, dtype=np.float64).reshape(-1, 6)
    allb = np.concatenate([boxes, static_boxes[:, :5]], axis=0)
    allh = np.concatenate([heights, static_boxes[:, 5]])
    for name, arr in (("boxes", boxes), ("heights", heights), ("static_boxes", static_boxes)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name}: must be finite")
    if np.any(allb[:, 2:4] < 0) or np.any(allh < 0):
        raise ValueError("boxes: length, width and height must be >= 0 [m]")
    if not -1 <= int(exclude) < len(boxes):
        raise ValueError(f"exclude: must be -1 (none) or an actor index < {len(boxes)}, "
                         f"got {exclude}")
    keep = np.ones(len(allb), dtype=bool)
    if exclude >= 0:
        keep[exclude] = False
    idx = np.flatnonzero(keep)
    b = allb[idx]
    x, y, heading = (float(v) for v in sensor_pose)
    sxy = cfg.sensor_xy((x, y, heading))
    c, s = np.cos(heading), np.sin(heading)
    dx, dy = b[:, 0] - sxy[0], b[:, 1] - sxy[1]
    rel = b[:, 4] - heading
    scene = dict(cx=c * dx + s * dy, cy=-s * dx + c * dy, hl=0.5 * b[:, 2], hw=0.5 * b[:, 3],
                 ch=np.cos(rel), sh=np.sin(rel), ztop=allh[idx] - cfg.mount_height,
                 zbot=np.full(len(b), -cfg.mount_height))
    # hit code of each scene box: its actor index, or GROUND for static structures
    code = np.where(idx < len(boxes), idx, GROUND).astype(np.int32)
    return scene, code, len(boxes)


def _stride(n: int) -> int:
    """An odd stride coprime with ``n`` near ``0.618 n`` (a golden-ratio scatter of columns)."""
    k = max(1, int(0.618 * n)) | 1
    while math.gcd(k, n) != 1:
        k += 2
    return k


def cast_ranges(boxes: np.ndarray, heights: np.ndarray, sensor_pose, cfg: LidarConfig,
                exclude: int = -1, static_boxes=None, threads: int = 1
                ) -> tuple[np.ndarray, np.ndarray]:
    """Every ray of one sweep, noise-free: range and what was hit.

    Returns ``rng (num_azimuth, num_beams)`` float64 [m] along the ray (``inf``: no return within
    ``max_range``) and ``hit (num_azimuth, num_beams)`` int32 (actor index, ``-1`` ground/static,
    ``-2`` nothing).  Arguments as :func:`cast_sweep`.
    """
    scene, code, _ = _scene_in_sensor_frame(boxes, heights, sensor_pose, cfg, exclude,
                                            static_boxes)
    s, hit = _cast(scene, cfg, threads)
    box = hit >= 0
    hit[box] = code[hit[box]]  # scene box -> actor index (ground stays -1, nothing -2)
    return s / np.cos(cfg.elevations())[None, :], hit


def _cast(scene, cfg: LidarConfig, threads: int):
    """Horizontal hit distance ``s`` and hit scene box ``hit``, both (num_azimuth, num_beams)."""
    if not (isinstance(threads, int) and 0 <= threads <= numba.config.NUMBA_NUM_THREADS):
        raise ValueError(f"threads: must be an int in [0, {numba.config.NUMBA_NUM_THREADS}], "
                         f"got {threads!r}")
    el = cfg.elevations()
    tan_el = np.tan(el)
    smax = cfg.max_range * np.cos(el)  # horizontal reach of each beam [m]
    n_az = cfg.num_azimuth
    j0, nc = _column_ranges(scene["cx"], scene["cy"], scene["hl"], scene["hw"], scene["ch"],
                            scene["sh"], n_az, cfg.max_range)
    off, ids = _bucket_by_column(j0, nc, n_az)
    args = (scene["cx"], scene["cy"], scene["hl"], scene["hw"], scene["ch"], scene["sh"],
            scene["ztop"], scene["zbot"], -cfg.mount_height, off, ids, tan_el, smax, n_az,
            _stride(n_az))
    if threads == 1:
        return _cast_serial(*args)
    with warnings.catch_warnings():
        # numba probes TBB first when it starts its threads; an old TBB only means OpenMP is used
        warnings.filterwarnings("ignore", message="The TBB threading layer requires")
        before = numba.get_num_threads()
        numba.set_num_threads(threads if threads > 0 else numba.config.NUMBA_NUM_THREADS)
        try:
            s, hit = _cast_parallel(*args)
        finally:
            numba.set_num_threads(before)
    return s, hit


def cast_sweep(boxes: np.ndarray, heights: np.ndarray, sensor_pose, cfg: LidarConfig, seed: int,
               exclude: int = -1, static_boxes=None, threads: int = 1) -> Sweep:
    """One sweep of the LiDAR mounted on the ego.

    Args:
        boxes: ``(N, 5)`` actor boxes in the world ``[x, y, length, width, heading]`` [m, rad],
            ``(x, y)`` the box centre; each stands on the ground (``z = 0``).
        heights: ``(N,)`` actor heights [m].
        sensor_pose: ``(x, y, heading)`` of the *ego box centre* in the world [m, rad]; the
            sensor sits at ``cfg``'s mounting offset and height from it.
        cfg: the sensor.
        seed: seeds the range noise and the dropout (same seed -> same bytes).
        exclude: index of an actor never hit (the ego); ``-1``: none.
        static_boxes: ``(M, 6)`` static structures ``[x, y, length, width, heading, height]``
            (buildings, ...); their returns are labelled ``-1`` like the ground.
        threads: 1 (default) casts on the calling thread -- the project parallelises over
            processes (one simulation each); ``n > 1`` spreads the columns over ``n`` numba
            threads, ``0`` over all of numba's threads.  The result does not depend on it.  On
            a loaded machine prefer ``NUMBA_THREADING_LAYER=workqueue``: OpenMP's sleeping
            workers cost ~8 ms per sweep when every core is busy (measured on 2 cores).

    Returns:
        :class:`Sweep`: points in the sensor frame, the actor each hit, points per actor.
    """
    scene, code, n_actors = _scene_in_sensor_frame(boxes, heights, sensor_pose, cfg, exclude,
                                                   static_boxes)
    s, hit = _cast(scene, cfg, threads)
    pts, actor = _compact(s, hit, np.tan(cfg.elevations()), cfg.num_azimuth, code)
    if cfg.dropout > 0 or cfg.range_noise_std > 0:
        rng = np.random.default_rng(seed)
        keep = rng.random(len(pts)) >= cfg.dropout
        pts, actor = pts[keep], actor[keep]
        if cfg.range_noise_std > 0:
            r = np.linalg.norm(pts.astype(np.float64), axis=1)
            noisy = np.maximum(r + cfg.range_noise_std * rng.standard_normal(len(r)), 0.0)
            pts = (pts * (noisy / np.maximum(r, 1e-9))[:, None]).astype(np.float32)
    counts = np.bincount(actor[actor >= 0], minlength=n_actors).astype(np.int32)
    return Sweep(points=np.ascontiguousarray(pts, dtype=np.float32),
                 actor=np.ascontiguousarray(actor, dtype=np.int32), point_counts=counts)



def cast_world_state(state: WorldState, cfg: LidarConfig, seed: int, static_boxes=None,
                     threads: int = 1) -> Sweep:
    """One sweep from the ego of a simulation step: every actor of ``state`` is a box of its
    footprint and height, the ego (``state.ego_index``) carries the sensor and is never hit."""
    if state.ego_index < 0:
        raise ValueError("state: has no ego (ego_index is -1), nothing carries the LiDAR")
    a = state.actors
    k = state.ego_index
    pose = (float(a.x[k]), float(a.y[k]), float(a.heading[k]))
    return cast_sweep(a.boxes(), np.asarray(a.height, dtype=np.float64), pose, cfg, seed,
                      exclude=k, static_boxes=static_boxes, threads=threads)
