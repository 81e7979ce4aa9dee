"""``--video``: an MP4 (OpenCV ``mp4v``) of one closed-loop episode seen from above, ego-centred,
with a strip of the ego's speed, acceleration and running metrics beside it.

Each frame (one per simulation step after the ego's insertion, 10 fps = real time) is
``FRAME_H x FRAME_W`` = 768 x 900 px.  Left, the bird's-eye view (:data:`VIDEO_GRID`, 96 m x 60 m
at 0.125 m/px, the ego 32 m above the bottom edge; row 0 is the far front, as in the BEV
convention of :mod:`nmp_sumo.config`):

- the map raster (:func:`nmp_sumo.sensors.hdmap.viz.map_to_bgr`, the ego's route, the signal
  states on the lane ends) and over each signalised stop line a bar split into one segment per
  controlled link, coloured by that link's live state (red / yellow / green, grey when off);
- for cost-volume planners (``PlannedTrajectory.cost_volume``) the low-cost cells of each
  planned timestep: the lowest ``low_cost_fraction`` of the cells of ``c_t``, green at t = 0 to
  blue at the horizon (the earliest timestep on top);
- the LiDAR sweep of the step (ground returns grey, returns on vehicles cyan);
- the other vehicles' true boxes (green outlines) and the ego (white, filled);
- for planners that report them (``PlannedTrajectory.detections``, NMP) the model's detections
  (magenta, thick) and their motion forecasts (thin magenta boxes joined by their centres);
- the chosen plan (yellow; red when it was the brake-to-stop fallback, orange for an emergency
  brake) and a 10 m scale bar.

Right, the strip (:func:`draw_strip`): planner, suite and seed; the time, speed and acceleration;
the speed [m/s] and acceleration [m/s^2] curves of the episode so far (with nuPlan's comfort
bounds); the running counts of collisions, red lights, failures to yield, the net exit and the
route completion so far; the latest event for 3 s after its onset; the colour legend.

The strip needs the whole episode's events (a red light is known from the ego's next lanes), so
the BEV frames are kept PNG-compressed while the episode runs and composed when it is written.
``--video failures`` (:func:`record_failures`) writes one clip per event
(:mod:`nmp_sumo.closedloop.events`): :data:`CLIP_BEFORE` s before to :data:`CLIP_AFTER` s after
its onset, named ``<planner>_<suite>_<seed>_<event>_<t>.mp4`` with ``t`` the onset [s] since the
ego's first step, one decimal.
"""

from __future__ import annotations

import dataclasses
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from nmp_sumo.closedloop.events import (COLLISION, EVENT_KINDS, FAILURE_TO_YIELD, NET_EXIT, RED_LIGHT, Event,
                                        clip_window, episode_events, running_counts)
from nmp_sumo.closedloop.metrics import COMFORT, TraceRecorder, route_length
from nmp_sumo.config import GridConfig
from nmp_sumo.geometry import box_corners, boxes_world_to_ego, ego_to_pixel, ego_to_world, world_to_ego
from nmp_sumo.planning.base import PlannedTrajectory
from nmp_sumo.sensors.hdmap.raster import MapRasterizer
from nmp_sumo.sensors.hdmap.vector import VectorMap
from nmp_sumo.sensors.hdmap.viz import map_to_bgr
from nmp_sumo.sensors.lidar.raycast import cast_sweep
from nmp_sumo.sensors.lidar.sensor import HDL64, LidarConfig
from nmp_sumo.sensors.lidar.sweeps import points_in_ego_frame
from nmp_sumo.sim.state import WorldState

VIDEO_GRID = GridConfig(x_min=-32.0, x_max=64.0, y_min=-30.0, y_max=30.0, voxel=0.125)  # 768 x 480 px
STRIP_W = 420  # [px] width of the strip right of the BEV
FRAME_H, FRAME_W = VIDEO_GRID.H, VIDEO_GRID.W + STRIP_W
CLIP_BEFORE = 5.0  # [s] of a failure clip before the event's onset
CLIP_AFTER = 2.0  # [s] of a failure clip after it
BANNER_S = 3.0  # [s] the strip names the latest event this long after its onset

# BGR colours
TRUE_BOX = (80, 220, 80)
EGO = (255, 255, 255)
DETECTION = (255, 0, 255)
FORECAST = (200, 60, 200)
PLAN = (0, 230, 255)
PLAN_FALLBACK = (60, 60, 255)
PLAN_EMERGENCY = (0, 130, 255)
LIDAR_GROUND = (120, 120, 120)
LIDAR_VEHICLE = (255, 255, 0)
SPEED_CURVE = (255, 255, 255)
ACCEL_CURVE = (0, 200, 255)
SIGNAL_COLOURS = {"r": (40, 40, 230), "u": (40, 40, 230), "y": (0, 215, 255), "Y": (0, 215, 255),
                  "g": (60, 200, 60), "G": (60, 200, 60), "s": (60, 200, 60)}
SIGNAL_OFF = (150, 150, 150)
EVENT_NAMES = {COLLISION: "collision", RED_LIGHT: "red light", FAILURE_TO_YIELD: "failure to yield",
               NET_EXIT: "net exit"}
_FONT = cv2.FONT_HERSHEY_SIMPLEX
_SHIFT = 4  # sub-pixel bits of the polygons drawn


def _put(img: np.ndarray, text: str, org: tuple[int, int], scale: float = 0.55, colour=(235, 235, 235),
         thickness: int = 1) -> None:
    cv2.putText(img, text, org, _FONT, scale, colour, thickness, cv2.LINE_AA)


@dataclass(frozen=True)
class StripSeries:
    """What the strip shows, per step of the episode (``n`` steps, the ego in each)."""

    time: np.ndarray  # (n,) [s] since the ego's first step
    speed: np.ndarray  # (n,) [m/s]
    accel: np.ndarray  # (n,) [m/s^2]
    route_completion: np.ndarray  # (n,) [0, 1] so far
    counts: dict  # {event kind: (n,) int} events so far (events.running_counts)
    events: tuple[Event, ...] = ()
    title: str = ""

    def __post_init__(self) -> None:
        n = len(self.time)
        for name in ("speed", "accel", "route_completion"):
            if len(getattr(self, name)) != n:
                raise ValueError(f"{name}: {len(getattr(self, name))} steps, time has {n}")
        for kind in EVENT_KINDS:
            if len(self.counts.get(kind, ())) != n:
                raise ValueError(f"counts: {kind!r} needs {n} steps")


class _Panel:
    """A time-series plot inside the strip: ``rows`` [top, bottom), value range [lo, hi]."""

    def __init__(self, top: int, bottom: int, left: int, right: int, lo: float, hi: float, t_end: float) -> None:
        self.top, self.bottom, self.left, self.right = top, bottom, left, right
        self.lo, self.hi, self.t_end = lo, hi, max(t_end, 1e-6)

    def row(self, v: np.ndarray) -> np.ndarray:
        f = (np.clip(v, self.lo, self.hi) - self.lo) / (self.hi - self.lo)
        return self.bottom - f * (self.bottom - self.top)

    def col(self, t: np.ndarray) -> np.ndarray:
        return self.left + np.clip(t / self.t_end, 0, 1) * (self.right - self.left)

    def axes(self, img: np.ndarray, label: str, ticks: tuple[float, ...]) -> None:
        cv2.rectangle(img, (self.left, self.top), (self.right, self.bottom), (90, 90, 90), 1)
        for v in ticks:
            r = int(round(float(self.row(np.array(v)))))
            cv2.line(img, (self.left, r), (self.right, r), (55, 55, 55), 1)
            _put(img, f"{v:g}", (self.left - 34, r + 5), 0.45, (170, 170, 170))
        _put(img, label, (self.left, self.top - 8), 0.55)

    def curve(self, img: np.ndarray, t: np.ndarray, v: np.ndarray, colour, thickness: int = 2) -> None:
        if len(t) == 0:
            return
        pts = np.stack([self.col(t), self.row(v)], -1)
        poly = np.round(pts * (1 << _SHIFT)).astype(np.int32)
        if len(poly) == 1:
            cv2.circle(img, tuple(int(p) >> _SHIFT for p in poly[0]), 2, colour, -1)
        else:
            cv2.polylines(img, [poly], False, colour, thickness, cv2.LINE_AA, _SHIFT)

    def hline(self, img: np.ndarray, v: float, colour) -> None:
        r = int(round(float(self.row(np.array(v)))))
        for c in range(self.left, self.right, 8):
            cv2.line(img, (c, r), (min(c + 4, self.right), r), colour, 1)


def strip_panels(series: StripSeries, height: int = FRAME_H, width: int = STRIP_W) -> tuple[_Panel, _Panel]:
    """The speed and acceleration panels of the strip (their pixel layout)."""
    t_end = float(series.time[-1]) if len(series.time) else 1.0
    v_hi = float(max(15.0, 5.0 * np.ceil(1.1 * float(np.max(series.speed, initial=0.0)) / 5.0)))
    left, right = 46, width - 14
    speed = _Panel(110, 110 + int(0.2 * height), left, right, 0.0, v_hi, t_end)
    top = speed.bottom + 44
    accel = _Panel(top, top + int(0.17 * height), left, right, -6.0, 4.0, t_end)
    return speed, accel


def draw_strip(series: StripSeries, k: int, height: int = FRAME_H, width: int = STRIP_W) -> np.ndarray:
    """The strip ``(height, width, 3)`` uint8 BGR at step ``k`` of ``series``."""
    img = np.full((height, width, 3), 18, np.uint8)
    t = series.time
    _put(img, series.title, (10, 28), 0.6, (255, 255, 255), 1)
    _put(img, f"t = {t[k]:6.1f} s", (10, 58), 0.6)
    _put(img, f"v = {series.speed[k]:5.1f} m/s   a = {series.accel[k]:+5.1f} m/s^2", (10, 84), 0.55)
    sp, ac = strip_panels(series, height, width)
    sp.axes(img, "speed [m/s]", tuple(np.arange(0.0, sp.hi + 1e-9, 5.0)))
    sp.curve(img, t[:k + 1], series.speed[:k + 1], SPEED_CURVE)
    ac.axes(img, "acceleration [m/s^2]", (-6.0, -4.0, -2.0, 0.0, 2.0, 4.0))
    ac.hline(img, COMFORT["min_lon_accel"], (0, 0, 200))
    ac.hline(img, COMFORT["max_lon_accel"], (0, 0, 200))
    ac.curve(img, t[:k + 1], series.accel[:k + 1], ACCEL_CURVE)
    for e in series.events:  # event ticks on the time axis of both panels
        if e.step <= k:
            for p in (sp, ac):
                c = int(round(float(p.col(np.array(e.time)))))
                cv2.line(img, (c, p.top), (c, p.bottom), (0, 0, 255), 1)
    y = ac.bottom + 36
    rows = [("collisions", f"{series.counts[COLLISION][k]}"),
            ("red lights", f"{series.counts[RED_LIGHT][k]}"),
            ("failures to yield", f"{series.counts[FAILURE_TO_YIELD][k]}"),
            ("net exit", "yes" if series.counts[NET_EXIT][k] else "no"),
            ("route completion", f"{100 * series.route_completion[k]:5.1f} %"),
            ("time", f"{t[k]:.1f} / {t[-1]:.1f} s")]
    for name, value in rows:
        bad = name in ("collisions", "red lights", "failures to yield", "net exit") and value not in ("0", "no")
        _put(img, name, (10, y), 0.55)
        _put(img, value, (220, y), 0.55, (80, 80, 255) if bad else (235, 235, 235), 2 if bad else 1)
        y += 26
    recent = [e for e in series.events if e.step <= k and t[k] - e.time <= BANNER_S]
    if recent:
        e = recent[-1]
        cv2.rectangle(img, (6, y - 4), (width - 6, y + 26), (0, 0, 160), -1)
        _put(img, f"{EVENT_NAMES[e.kind].upper()} at {e.time:.1f} s", (12, y + 18), 0.6, (255, 255, 255), 2)
    y += 40
    legend = [(TRUE_BOX, "true boxes"), (DETECTION, "detections (t = 0)"), (FORECAST, "forecasts"),
              (PLAN, "plan (red: fallback)"), ((0, 200, 0), "low-cost cells t = 0"),
              ((255, 0, 0), "low-cost cells horizon"), (LIDAR_VEHICLE, "LiDAR on vehicles")]
    for i, (colour, name) in enumerate(legend):
        yy = y + 22 * (i // 2)
        x = 10 + 205 * (i % 2)
        if yy + 4 > height:
            break
        cv2.rectangle(img, (x, yy - 10), (x + 14, yy + 2), colour, -1)
        _put(img, name, (x + 20, yy), 0.42, (210, 210, 210))
    return img


def _halves(grid: GridConfig) -> bool:
    """Whether ``grid``'s extent is a whole number of cells twice its cell size."""
    try:
        dataclasses.replace(grid, voxel=2 * grid.voxel)
    except ValueError:
        return False
    return True


class BEVVideo:
    """Collects the BEV frames of an episode (``on_step`` / ``on_plan`` hooks of
    :func:`~nmp_sumo.closedloop.loop.run_closed_loop`); :meth:`write` composes them with the
    strip and encodes them (``mp4v``) atomically."""

    def __init__(self, vm: VectorMap, grid: GridConfig = VIDEO_GRID, lidar: LidarConfig | None = None,
                 low_cost_fraction: float = 0.05, model_grid: GridConfig | None = None) -> None:
        if not 0 < low_cost_fraction < 1:
            raise ValueError(f"low_cost_fraction: must be in (0, 1), got {low_cost_fraction}")
        self.vm = vm
        self.grid = grid
        # the map at twice the BEV's cell size, upscaled: a quarter of the rasterising and colouring
        self.map_grid = dataclasses.replace(grid, voxel=2 * grid.voxel) if _halves(grid) else grid
        self.raster = MapRasterizer(vm, self.map_grid)
        self.lidar = lidar or HDL64.replace(num_beams=32, num_azimuth=720, max_range=60.0)
        self.low_cost_fraction = low_cost_fraction
        self.model_grid = model_grid
        self.frames: list[np.ndarray] = []  # PNG bytes of each step's BEV
        self.times: list[float] = []  # [s] simulation time of each frame
        self.speed: list[float] = []  # [m/s]
        self.accel: list[float] = []  # [m/s^2]
        self._plan: PlannedTrajectory | None = None
        self._low_cost: tuple[np.ndarray, tuple[float, float, float]] | None = None

    # --- hooks ----------------------------------------------------------------------------------

    def on_plan(self, st: WorldState, plan: PlannedTrajectory) -> None:
        self._plan = plan
        self._low_cost = None
        if plan.cost_volume is not None and self.model_grid is not None and st.ego is not None:
            self._low_cost = (self._low_cost_index(np.asarray(plan.cost_volume)), (st.ego.x, st.ego.y, st.ego.heading))

    def on_step(self, st: WorldState) -> None:
        if st.ego is None:
            return
        ok, png = cv2.imencode(".png", self.frame(st), [cv2.IMWRITE_PNG_COMPRESSION, 1])
        if not ok:
            raise RuntimeError("video: PNG encoding of a frame failed")
        self.frames.append(png)
        self.times.append(float(st.time))
        self.speed.append(float(st.ego.speed))
        self.accel.append(float(st.ego.accel))

    # --- the BEV ------------------------------------------------------------------------------

    def frame(self, st: WorldState) -> np.ndarray:
        """The BEV ``(grid.H, grid.W, 3)`` uint8 BGR of ``st`` with the latest plan."""
        e, a, g = st.ego, st.actors, self.grid
        exy = np.array([e.x, e.y])
        img = map_to_bgr(self.raster.render(exy, e.heading, st.signals, None, list(e.route_edges[e.route_index:])))
        if img.shape[:2] != (g.H, g.W):
            img = cv2.resize(img, (g.W, g.H), interpolation=cv2.INTER_NEAREST)
        img = np.ascontiguousarray(img)
        self._draw_signals(img, st, exy, e.heading)
        if self._low_cost is not None:
            self._draw_low_cost(img, exy, e.heading)
        sw = cast_sweep(a.boxes(), np.asarray(a.height, dtype=np.float64), (e.x, e.y, e.heading),
                        self.lidar, seed=st.step, exclude=st.ego_index)
        pts = points_in_ego_frame(sw.points, self.lidar)
        rc = np.floor(ego_to_pixel(pts[:, :2], g)).astype(np.int64)
        ok = (rc[:, 0] >= 0) & (rc[:, 0] < g.H) & (rc[:, 1] >= 0) & (rc[:, 1] < g.W)
        hit = sw.actor >= 0
        img[rc[ok & ~hit, 0], rc[ok & ~hit, 1]] = LIDAR_GROUND
        img[rc[ok & hit, 0], rc[ok & hit, 1]] = LIDAR_VEHICLE
        boxes = boxes_world_to_ego(a.boxes(), exy, e.heading)
        for k, corners in enumerate(box_corners(boxes)):
            poly = self._poly(corners)
            if k == st.ego_index:
                cv2.fillPoly(img, [poly], EGO, cv2.LINE_AA, _SHIFT)
            else:
                cv2.polylines(img, [poly], True, TRUE_BOX, 2, cv2.LINE_AA, _SHIFT)
        plan = self._plan
        if plan is not None and plan.detections is not None and len(plan.detections):
            self._draw_detections(img, np.asarray(plan.detections, np.float64), exy, e.heading)
        if plan is not None:
            xy = world_to_ego(np.asarray(plan.xy, dtype=np.float64), exy, e.heading)
            poly = self._poly(xy)
            colour = PLAN_FALLBACK if plan.fallback else (PLAN_EMERGENCY if plan.emergency else PLAN)
            cv2.polylines(img, [poly], False, colour, 3, cv2.LINE_AA, _SHIFT)
            for p in poly:
                cv2.circle(img, (int(p[0]) >> _SHIFT, int(p[1]) >> _SHIFT), 4, colour, -1, cv2.LINE_AA)
        bar = int(round(10.0 / g.voxel))  # 10 m scale bar, bottom left
        cv2.line(img, (12, g.H - 14), (12 + bar, g.H - 14), (255, 255, 255), 2)
        _put(img, "10 m", (12, g.H - 22), 0.5)
        return img

    def _poly(self, xy_ego: np.ndarray) -> np.ndarray:
        return np.round(ego_to_pixel(xy_ego, self.grid)[..., ::-1] * (1 << _SHIFT)).astype(np.int32)

    def _draw_signals(self, img: np.ndarray, st: WorldState, exy: np.ndarray, heading: float) -> None:
        """A bar over each signalised stop line in view, one segment per controlled link of its
        lane (by link index), in the link's state colour."""
        vm = self.vm
        if not st.signals or len(vm.stop_pts) == 0:
            return
        per_lane: dict[int, list[tuple[int, str]]] = {}
        for s in st.signals:
            i = vm.lane_lookup.get(s.in_lane)
            if i is not None:
                per_lane.setdefault(int(i), []).append((s.link_index, s.state))
        reach = float(np.hypot(self.grid.x_max - self.grid.x_min, self.grid.y_max - self.grid.y_min))
        mid = vm.stop_pts.mean(axis=1)
        near = np.flatnonzero(np.hypot(*(mid - exy).T) < reach)
        for si in near:
            links = per_lane.get(int(vm.stop_lane[si]))
            if not links:
                continue
            links = sorted(set(links))
            p0, p1 = world_to_ego(vm.stop_pts[si].astype(np.float64), exy, heading)
            n = len(links)
            for j, (_, state) in enumerate(links):
                a, b = p0 + (p1 - p0) * (j / n), p0 + (p1 - p0) * ((j + 1) / n)
                pa, pb = self._poly(np.stack([a, b]))
                cv2.line(img, tuple(int(v) for v in pa), tuple(int(v) for v in pb),
                         SIGNAL_COLOURS.get(state, SIGNAL_OFF), 6, cv2.LINE_AA, _SHIFT)

    def _low_cost_index(self, cv: np.ndarray) -> np.ndarray:
        """``(H_m, W_m)`` uint8 on the model grid: ``t + 1`` of the earliest planned timestep at
        which the cell is among the lowest ``low_cost_fraction`` of ``c_t``, 0 for none."""
        cv = np.asarray(cv, dtype=np.float64)
        idx = np.zeros(cv.shape[1:], np.uint8)
        for t in range(len(cv) - 1, -1, -1):
            idx[cv[t] <= np.quantile(cv[t], self.low_cost_fraction)] = t + 1
        return idx

    def _draw_low_cost(self, img: np.ndarray, exy: np.ndarray, heading: float) -> None:
        """Shade the low-cost cells (model grid, in the ego frame *at planning time*, warped into
        the current frame, which moved a little since)."""
        idx, pose = self._low_cost
        mg, g = self.model_grid, self.grid
        # three BEV pixels (col, row) -> the model grid's pixel coordinates (col, row)
        dst = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
        ego_now = np.stack([g.x_max - (dst[:, 1] + 0.5) * g.voxel, g.y_max - (dst[:, 0] + 0.5) * g.voxel], -1)
        ego_then = world_to_ego(ego_to_world(ego_now, exy, heading), np.array(pose[:2]), float(pose[2]))
        rc = ego_to_pixel(ego_then, mg) - 0.5
        src = rc[:, ::-1]
        m = cv2.getAffineTransform(dst.astype(np.float32), src.astype(np.float32))
        warped = cv2.warpAffine(idx, m, (g.W, g.H), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=0)
        T = int(idx.max()) if idx.size else 0
        if T == 0:
            return
        n = max(len(self._plan.cost_volume) - 1, 1) if self._plan is not None else max(T - 1, 1)
        lut = np.zeros((256, 3), np.float64)
        for t in range(1, 256):
            f = min((t - 1) / n, 1.0)
            lut[t] = (255 * f, 200 * (1 - f), 0)
        on = warped > 0
        img[on] = (0.5 * img[on] + 0.5 * lut[warped[on]]).astype(np.uint8)

    def _draw_detections(self, img: np.ndarray, det: np.ndarray, exy: np.ndarray, heading: float) -> None:
        """Detections ``(D, T, 5)`` world frame: t = 0 thick, forecasts thin, centres joined."""
        D, T = det.shape[:2]
        ego = boxes_world_to_ego(det.reshape(-1, 5), exy, heading).reshape(D, T, 5)
        for d in range(D):
            centres = self._poly(ego[d, :, :2])
            cv2.polylines(img, [centres], False, FORECAST, 1, cv2.LINE_AA, _SHIFT)
            for t in range(T - 1, 0, -1):
                cv2.polylines(img, [self._poly(box_corners(ego[d, t])[0])], True, FORECAST, 1, cv2.LINE_AA, _SHIFT)
            cv2.polylines(img, [self._poly(box_corners(ego[d, 0])[0])], True, DETECTION, 2, cv2.LINE_AA, _SHIFT)

    # --- composing and writing -----------------------------------------------------------------

    def series(self, events: list[Event] = (), route_length_m: float = float("inf"), arrived: bool = False,
               title: str = "") -> StripSeries:
        """The strip's data of the frames collected (``route_length_m`` [m]: the ego's route)."""
        t = np.asarray(self.times, np.float64)
        t = t - t[0] if len(t) else t
        v = np.asarray(self.speed, np.float64)
        dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.1
        rc = np.minimum(1.0, np.cumsum(v) * dt / max(route_length_m, 1e-6))
        if arrived and len(rc):
            rc[-1] = 1.0
        return StripSeries(t, v, np.asarray(self.accel, np.float64), rc, running_counts(list(events), len(t)),
                           tuple(events), title)

    def composed(self, k: int, series: StripSeries) -> np.ndarray:
        """Frame ``k``: the BEV and the strip side by side, ``(H, W + STRIP_W, 3)``."""
        bev = cv2.imdecode(self.frames[k], cv2.IMREAD_COLOR)
        return np.concatenate([bev, draw_strip(series, k, bev.shape[0])], axis=1)

    def write(self, path: str | os.PathLike, series: StripSeries | None = None, steps: range | None = None,
              fps: float = 10.0) -> Path:
        """Encode frames ``steps`` (default: all) to ``path`` atomically; ``series``: the strip's
        data (default: :meth:`series` without events or route)."""
        if not self.frames:
            raise ValueError("video: no frames (the ego never appeared)")
        series = series if series is not None else self.series()
        steps = steps if steps is not None else range(len(self.frames))
        if len(steps) == 0:
            raise ValueError("video: no frames in the window")
        return _encode(path, (self.composed(k, series) for k in steps), fps)


def _encode(path: str | os.PathLike, frames, fps: float) -> Path:
    """Write ``frames`` (BGR uint8, all one size) as an ``mp4v`` MP4: a temporary file beside
    ``path``, renamed onto it when complete."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".mp4", dir=path.parent)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # the mode of a file opened for writing, not mkstemp's 0600
    try:
        vw = None
        for f in frames:
            if vw is None:
                h, w = f.shape[:2]
                vw = cv2.VideoWriter(tmp, cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
                if not vw.isOpened():
                    raise RuntimeError(f"{path}: OpenCV cannot open an mp4v writer")
            vw.write(f)
        if vw is None:
            raise ValueError("video: no frames")
        vw.release()
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def write_event_clips(video: BEVVideo, series: StripSeries, out_dir: str | os.PathLike, stem: str,
                      before: float = CLIP_BEFORE, after: float = CLIP_AFTER) -> list[Path]:
    """One clip per event of ``series``: frames from ``before`` [s] before to ``after`` [s]
    after its onset, named ``<stem>_<event>_<t>.mp4`` in ``out_dir``."""
    t = series.time
    out = []
    for e in series.events:
        out.append(video.write(Path(out_dir) / f"{stem}_{e.kind}_{e.time:.1f}.mp4", series,
                               clip_window(e, t, before, after)))
    return out


def record_run(spec, seed: int, planner, vm: VectorMap, preset=None, steps: int | None = None,
               title: str = "", sections: dict | None = None) -> tuple[BEVVideo, StripSeries]:
    """Run one closed-loop episode (:func:`~nmp_sumo.closedloop.loop.run_closed_loop` of
    ``spec``, ``seed``, ``planner`` on the net of ``vm``) in this process with the video's hooks:
    the BEV frames and the strip's data, its events found from the episode's trace.
    ``sections``: the run's ``loop`` / ``sim`` / ``tracker`` configs
    (:func:`~nmp_sumo.closedloop.drive_settings.job_sections`; None: the defaults)."""
    from nmp_sumo.closedloop.loop import run_closed_loop
    from nmp_sumo.sensors.hdmap.queries import MapQueries
    from nmp_sumo.sim.episode import LEFT_NETWORK

    if hasattr(planner, "report_detections"):
        planner.report_detections = True  # the model's detections on every plan, guard or not
    video = BEVVideo(vm, model_grid=preset.grid if preset is not None else None)
    rec = TraceRecorder()

    def on_step(st: WorldState) -> None:
        rec(st)
        video.on_step(st)

    kw = {} if sections is None else {"cfg": sections["loop"], "sim_cfg": sections["sim"],
                                      "tracker_cfg": sections["tracker"]}
    res = run_closed_loop(spec, seed, planner, steps=steps, preset=preset, on_step=on_step,
                          on_plan=video.on_plan, **kw)
    ep = res.episode
    length = route_length(vm, ep.ego_route)
    trace = rec.trace(ep.ego_route, length, ep.ego_arrived)
    events = episode_events(trace, vm, MapQueries(vm), left_network=ep.terminated == LEFT_NETWORK)
    return video, video.series(events, length, ep.ego_arrived, title)


def _record(job) -> tuple[BEVVideo, StripSeries]:
    """:func:`record_run` of ``job`` (:class:`nmp_sumo.closedloop.suites.Job`)."""
    from nmp_sumo.closedloop.drive_settings import job_sections
    from nmp_sumo.closedloop.planners import make_planner
    from nmp_sumo.closedloop.suites import job_spec
    from nmp_sumo.sensors.hdmap.vector import load_vector_map

    spec = job_spec(job)
    vm = load_vector_map(spec.inputs.net)
    loaded = make_planner(job.planner, job.checkpoint, vm, job.commitment, job.guard, job.overrides)
    return record_run(spec, job.seed, loaded.planner, vm, loaded.preset, job.steps,
                      f"{job.planner}  {job.suite}  seed {job.seed}", job_sections(job.overrides))


def record_episode(job, path: str | os.PathLike) -> Path:
    """Run ``job`` (:class:`nmp_sumo.closedloop.suites.Job`) in this process and write its MP4."""
    video, series = _record(job)
    return video.write(path, series)


def record_failures(job, out_dir: str | os.PathLike, before: float = CLIP_BEFORE,
                    after: float = CLIP_AFTER) -> list[Path]:
    """Run ``job`` in this process and write one clip per event (:func:`write_event_clips`) into
    ``out_dir``, named ``<planner>_<suite>_<seed>_<event>_<t>.mp4``; [] when none happened."""
    video, series = _record(job)
    if not video.frames:
        return []
    return write_event_clips(video, series, out_dir, f"{job.planner}_{job.suite}_{job.seed}", before, after)
