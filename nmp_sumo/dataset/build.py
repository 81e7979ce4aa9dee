"""One episode -> its samples: run SUMO with human drivers, then render inputs and labels from the log.

Any vehicle with T' sweeps of history and the 3 s future in the log can serve as an ego (the
sensor moves to it); an episode uses the scenario's ego plus up to ``egos - 1`` other vehicles
of the allowed classes, picked with the episode's seed.  Everything is in the current ego frame
(``nmp_sumo.config``): the demonstration is the ego's own future at t = 0, 0.5, ..., 3 s, the
labels every other vehicle's box at the same times (with track validity) and its LiDAR point
count at t = 0.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Protocol

import numpy as np

from nmp_sumo.config import Preset
from nmp_sumo.sim.episode import run_episode
from nmp_sumo.geometry import boxes_world_to_ego, world_to_ego, wrap_angle
from nmp_sumo.sim.log import EpisodeLog, read_log
from nmp_sumo.sim.scenarios import EpisodeSpec, spec_for_net, spec_for_scenario, spec_for_sumocfg
from nmp_sumo.sensors.renderer import InputRenderer
from nmp_sumo.sim.state import WorldState


@dataclass(frozen=True)
class DatasetConfig:
    """How demonstrations are turned into samples."""

    duration: float = 120.0  # [s] logged after the scenario's ego departs
    stride: int = 1  # [steps] between sample frames of one ego: every 10 Hz frame, as the paper
    egos: int = 10  # vehicles per episode serving as egos (the scenario's ego first)
    ego_classes: tuple[str, ...] = ("passenger",)  # SUMO vehicle classes that may serve as egos
    box_margin: float = 2.0  # [m] labels: boxes whose centre is within the grid + this margin

    def __post_init__(self) -> None:
        if not self.duration > 0:
            raise ValueError(f"duration: must be > 0 [s], got {self.duration}")
        if self.stride < 1:
            raise ValueError(f"stride: must be >= 1 step, got {self.stride}")
        if self.egos < 1:
            raise ValueError(f"egos: must be >= 1, got {self.egos}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ego_classes"] = list(self.ego_classes)
        return d


def resolve_source(source: str, seed: int, routes: str | None = None) -> EpisodeSpec:
    """``scenario:NAME`` | ``net:PATH`` | ``sumocfg:PATH`` -> the episode spec for ``seed``."""
    kind, _, value = source.partition(":")
    if kind == "scenario":
        return spec_for_scenario(value, seed)
    if kind == "net":
        return spec_for_net(value, routes, seed)
    if kind == "sumocfg":
        return spec_for_sumocfg(value, seed)
    raise ValueError(f"source: expected scenario:NAME, net:PATH or sumocfg:PATH, got {source!r}")


class SampleSink(Protocol):
    """Where :func:`make_samples` puts each sample's tensors as it renders them (a
    :class:`nmp_sumo.dataset.store.ShardWriter`)."""

    def add(self, occupancy: np.ndarray, map_raster: np.ndarray) -> None: ...


def _frames(log: EpisodeLog) -> tuple[list[WorldState], list[dict[str, int]]]:
    frames = [log.world_state(int(s)) for s in log.steps]
    index = [{str(v): i for i, v in enumerate(f.actors.ids)} for f in frames]
    return frames, index


def _runs(present: np.ndarray) -> list[tuple[int, int]]:
    """Inclusive (start, end) frame ranges where ``present`` is True."""
    out, start = [], None
    for f, p in enumerate(present.tolist() + [False]):
        if p and start is None:
            start = f
        elif not p and start is not None:
            out.append((start, f - 1))
            start = None
    return out


def _route_ahead(route: list[str], lane: str, last: int) -> tuple[list[str], int]:
    """The route from the vehicle's current edge on (internal lanes keep the last index)."""
    if lane and not lane.startswith(":"):
        edge = lane.rsplit("_", 1)[0]
        if edge in route[last:]:
            last = route.index(edge, last)
    return route[last:], last


def make_samples(log: EpisodeLog, renderer: InputRenderer, preset: Preset, cfg: DatasetConfig,
                 seed: int, sink: SampleSink) -> dict[str, np.ndarray]:
    """Every sample of one logged episode (deterministic for a seed): the tensors go to ``sink``
    one sample at a time, in order; the labels (one array per field) are returned."""
    tc, g = preset.time, preset.grid
    sweep_k = max(1, int(round(tc.sweep_dt / tc.sim_dt)))
    plan_k = int(round(tc.plan_dt / tc.sim_dt))
    T, Tp = tc.num_plan_steps, tc.num_sweeps
    hist, fut = (Tp - 1) * sweep_k, (T - 1) * plan_k
    frames, index = _frames(log)
    routes = {k: list(v) for k, v in log.meta.get("routes", {}).items()}
    # who may be an ego, and where
    classes = {}
    for f in frames:
        for v, c in zip(f.actors.ids, f.actors.vclass):
            classes.setdefault(str(v), str(c))
    ego_id = (log.meta.get("ego") or {}).get("id")
    rng = np.random.default_rng(np.random.SeedSequence([seed, 17]))

    def sample_frames(vid: str) -> list[int]:
        present = np.array([vid in ix for ix in index])
        out = []
        for a, b in _runs(present):
            out.extend(range(a + hist, b - fut + 1, cfg.stride))
        return out

    chosen: list[tuple[str, list[int]]] = []
    if ego_id is not None:
        fr = sample_frames(ego_id)
        if fr:
            chosen.append((ego_id, fr))
    others = sorted(v for v, c in classes.items() if v != ego_id and c in cfg.ego_classes)
    for v in rng.permutation(np.array(others, dtype=object)) if others else []:
        if len(chosen) >= cfg.egos:
            break
        fr = sample_frames(str(v))
        if len(fr) >= 2:
            chosen.append((str(v), fr))

    lab: dict[str, list] = {k: [] for k in ("boxes", "valid", "points", "demo", "ego_past", "init",
                                              "ego_size", "pose", "step", "ego_id")}
    nz = g.Z * Tp
    for vid, sframes in chosen:
        wanted = set(sframes)
        route, ridx = routes.get(vid, []), 0
        for f in range(sframes[0] - hist, sframes[-1] + 1):
            ws = frames[f]
            i = index[f].get(vid)
            if i is None:  # cannot happen inside a run; guards against a gap
                continue
            sw = renderer.sweep(ws, i)
            ahead, ridx = _route_ahead(route, str(ws.actors.lane[i]), ridx)
            if f not in wanted:
                continue
            x = renderer.inputs(ws, i, ahead)
            sink.add(x[:nz], x[nz:])
            a = ws.actors
            pose = np.array([a.x[i], a.y[i], a.heading[i]])
            # labels: every other vehicle near the grid at t = 0, tracked over the T output times
            others_i = np.array([j for j in range(len(a)) if j != i], dtype=np.int64)
            be = boxes_world_to_ego(a.boxes()[others_i], pose[:2], pose[2]) if len(others_i) else np.zeros((0, 5))
            m = cfg.box_margin
            keep = ((be[:, 0] > g.x_min - m) & (be[:, 0] < g.x_max + m) &
                    (be[:, 1] > g.y_min - m) & (be[:, 1] < g.y_max + m))
            sel = others_i[keep]
            ids_sel = [str(a.ids[j]) for j in sel]
            boxes = np.zeros((len(sel), T, 5), np.float32)
            valid = np.zeros((len(sel), T), bool)
            demo = np.zeros((T, 2), np.float32)
            for t in range(T):
                ft = frames[f + t * plan_k]
                idx = np.array([index[f + t * plan_k].get(v, -1) for v in ids_sel], dtype=np.int64)
                ok = idx >= 0
                if ok.any():
                    boxes[ok, t] = boxes_world_to_ego(ft.actors.boxes()[idx[ok]], pose[:2], pose[2])
                    valid[ok, t] = True
                e = index[f + t * plan_k][vid]
                demo[t] = world_to_ego(np.array([ft.actors.x[e], ft.actors.y[e]]), pose[:2], pose[2])
            past = np.zeros((Tp, 2), np.float32)
            for s in range(Tp):
                fp = frames[f - (Tp - 1 - s) * sweep_k]
                e = index[f - (Tp - 1 - s) * sweep_k][vid]
                past[s] = world_to_ego(np.array([fp.actors.x[e], fp.actors.y[e]]), pose[:2], pose[2])
            # curvature from the heading change over the last 0.5 s of path
            fb = frames[f - min(plan_k, hist)]
            eb = index[f - min(plan_k, hist)][vid]
            dist = float(np.sum(np.linalg.norm(np.diff(past[-(min(plan_k, hist) // sweep_k + 1):], axis=0), axis=1)))
            curv = float(wrap_angle(a.heading[i] - fb.actors.heading[eb]) / dist) if dist > 1.0 else 0.0
            lab["boxes"].append(boxes)
            lab["valid"].append(valid)
            lab["points"].append(sw.point_counts[sel].astype(np.int32))
            lab["demo"].append(demo)
            lab["ego_past"].append(past)
            lab["init"].append(np.array([a.speed[i], a.accel[i], curv], np.float32))
            lab["ego_size"].append(np.array([a.length[i], a.width[i]], np.float32))
            lab["pose"].append(pose)
            lab["step"].append(ws.step)
            lab["ego_id"].append(vid)
    s = len(lab["step"])
    kmax = max([len(b) for b in lab["boxes"]], default=0)
    boxes = np.zeros((s, kmax, T, 5), np.float32)
    valid = np.zeros((s, kmax, T), bool)
    points = np.zeros((s, kmax), np.int32)
    for k in range(s):
        n = len(lab["boxes"][k])
        boxes[k, :n], valid[k, :n], points[k, :n] = lab["boxes"][k], lab["valid"][k], lab["points"][k]
    labels = {
        "boxes": boxes, "valid": valid, "points": points,
        "num_boxes": np.array([len(b) for b in lab["boxes"]], np.int32),
        "demo": np.array(lab["demo"], np.float32).reshape(s, T, 2),
        "ego_past": np.array(lab["ego_past"], np.float32).reshape(s, Tp, 2),
        "init": np.array(lab["init"], np.float32).reshape(s, 3),
        "ego_size": np.array(lab["ego_size"], np.float32).reshape(s, 2),
        "pose": np.array(lab["pose"], np.float64).reshape(s, 3),
        "step": np.array(lab["step"], np.int32),
        "ego_id": np.array(lab["ego_id"], dtype=str) if s else np.zeros(0, dtype="<U1"),
    }
    return labels


def run_and_sample(source: str, seed: int, preset: Preset, cfg: DatasetConfig, log_path: Path,
                   shard_path: Path, routes: str | None = None) -> tuple[str, str, int, Path | None]:
    """Run the episode (human driver), write its log, stream its samples into the shard at
    ``shard_path`` (published atomically when complete).

    Returns (status, reason, number of samples, net path); a SUMO failure is
    ('error', reason, 0, None).
    """
    from nmp_sumo.dataset.store import ShardWriter

    spec = replace(resolve_source(source, seed, routes), duration=cfg.duration)
    res = run_episode(spec, seed, log_path, ego_mode="human")
    if res.status != "ok":
        return "error", res.reason, 0, None
    log = read_log(log_path)
    net = spec.inputs.net
    if net is None:  # a sumocfg: its net file
        from nmp_sumo.sim.nets import sumocfg_inputs
        net = sumocfg_inputs(spec.inputs.sumocfg)[0]
    renderer = InputRenderer(preset, net, seed=seed)
    with ShardWriter(shard_path) as writer:
        labels = make_samples(log, renderer, preset, cfg, seed, writer)
        writer.finish(labels)
    return "ok", "", writer.count, Path(net)
