"""The torch-side view of a dataset directory: :func:`open_dataset` -> :class:`NMPDataset` of
:class:`nmp_sumo.dataset.sample.Sample` (the training contract), split by episode.

Each sample's :class:`RuleContext` carries its yield situation
(:class:`~nmp_sumo.dataset.conflicts.YieldContext`), found from the episode's log and the net's
vector map the first time a sample of that episode is read, then kept for the process (a few
arrays per sample near a junction, none elsewhere).

Every shard is checked against the manifest (size + sha256) the first time it is opened; a
mismatch is a :class:`UserError` naming the file and how to regenerate it — never a silently
skipped episode, never a wrong tensor.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from nmp_sumo.config import Preset
from nmp_sumo.dataset.conflicts import NO_YIELD, YieldContext, yield_contexts
from nmp_sumo.dataset.store import Shard, read_manifest, verify_file
from nmp_sumo.errors import UserError
from nmp_sumo.sim.log import EpisodeLog, read_log
from nmp_sumo.sim.nets import nets_root
from nmp_sumo.dataset.sample import Sample
from nmp_sumo.sensors.hdmap.channels import ROUTE_LANES_BEFORE
from nmp_sumo.sensors.hdmap.vector import VectorMap, load_vector_map
from nmp_sumo.sim.state import SignalLink, WorldState

_VECTOR_MAPS: dict[str, VectorMap] = {}  # per process: one vector map per net


@dataclass(frozen=True)
class RuleContext:
    """What the traffic-rule term gamma needs for one sample (see :mod:`nmp_sumo.dataset.rules`)."""

    net: str  # path of the SUMO net
    pose: tuple[float, float, float]  # ego pose [x, y, heading] in the world at t = 0
    ego_size: tuple[float, float]  # (length, width) [m]
    signals: tuple[SignalLink, ...]  # the signal states at t = 0
    yield_context: YieldContext = NO_YIELD  # vehicles with priority over the yielding links ahead

    def without_yield(self) -> "RuleContext":
        """The same context with no yield situation (the yield term of gamma switched off)."""
        return replace(self, yield_context=NO_YIELD)


def resolve_net(stored: str) -> Path:
    if stored.startswith("sumo_nets/"):
        return nets_root() / stored[len("sumo_nets/"):]
    return Path(stored)


def vector_map_for(net: str) -> VectorMap:
    """The vector map of a stored net path (read once per process)."""
    vm = _VECTOR_MAPS.get(net)
    if vm is None:
        vm = _VECTOR_MAPS[net] = load_vector_map(resolve_net(net))
    return vm


def _locate(offsets: np.ndarray, i: int) -> tuple[int, int]:
    """Index ``i`` over blocks starting at ``offsets`` (``(n + 1,)``, the last one the total)
    -> (block, index within it); an empty block is never chosen."""
    if not 0 <= i < int(offsets[-1]):
        raise IndexError(i)
    k = int(np.searchsorted(offsets, i, side="right") - 1)
    return k, int(i - offsets[k])


class NMPDataset:
    """The samples of one split (``train``, ``val``, ``test`` or ``all``) of a dataset directory."""

    def __init__(self, root: str | Path, split: str = "train", preset: Preset | None = None,
                 max_open: int = 8) -> None:
        self.root = Path(root)
        m = read_manifest(self.root)
        self.manifest = m
        self.preset = Preset.from_dict(m["preset"])
        if preset is not None and (preset.grid != self.preset.grid or
                                   preset.time.num_sweeps < 1):
            raise UserError(f"{self.root}: made with the {self.preset.name!r} preset's grid "
                            f"{self.preset.grid.H}x{self.preset.grid.W} at {self.preset.grid.voxel} m; "
                            f"the {preset.name!r} preset has {preset.grid.H}x{preset.grid.W} at "
                            f"{preset.grid.voxel} m")
        if preset is not None and preset.time.num_sweeps > self.preset.time.num_sweeps:
            raise UserError(f"{self.root}: has {self.preset.time.num_sweeps} sweeps, the {preset.name!r} "
                            f"preset wants {preset.time.num_sweeps}")
        self.grid = self.preset.grid
        self.time = self.preset.time
        self.map_channels = int(m["map_channels"])
        # what its route channel draws (channels.ROUTE_LANES; older datasets drew every lane)
        self.route_lanes = str(m.get("route_lanes", ROUTE_LANES_BEFORE))
        if split not in ("train", "val", "test", "all"):
            raise UserError(f"split: expected train, val, test or all, got {split!r}")
        self.split = split
        eps = sorted((k, e) for k, e in m["episodes"].items()
                     if e["status"] == "ok" and (split == "all" or e.get("split") == split))
        self.episodes = [k for k, _ in eps]
        self._records = dict(eps)
        counts = np.array([e["samples"] for _, e in eps], dtype=np.int64)
        self._offsets = np.concatenate([[0], np.cumsum(counts)])
        self._open: OrderedDict[str, Shard] = OrderedDict()
        self._logs: OrderedDict[str, EpisodeLog] = OrderedDict()
        self._max_open = max_open
        self._signal_steps: dict[str, dict[int, tuple[SignalLink, ...]]] = {}
        self._yield: dict[str, dict[tuple[int, str], YieldContext]] = {}

    def __len__(self) -> int:
        return int(self._offsets[-1])

    def locate(self, i: int) -> tuple[str, int]:
        """Dataset index -> (episode, sample index within its shard)."""
        e, j = _locate(self._offsets, i)
        return self.episodes[e], j

    def shard(self, episode: str) -> Shard:
        sh = self._open.get(episode)
        if sh is None:
            rec = self._records[episode]
            path = verify_file(self.root, rec["files"]["shard"], self.manifest.get("command", "nmp-sumo generate"))
            c = self.grid.Z * self.preset.time.num_sweeps
            sh = Shard(path, (c, self.grid.H, self.grid.W))
            if len(sh) != rec["samples"]:
                raise UserError(f"{path}: {len(sh)} samples, the manifest says {rec['samples']}")
            self._open[episode] = sh
            while len(self._open) > self._max_open:
                self._open.popitem(last=False)[1].close()
        else:
            self._open.move_to_end(episode)
        return sh

    def log(self, episode: str) -> EpisodeLog:
        lg = self._logs.get(episode)
        if lg is None:
            rec = self._records[episode]
            lg = read_log(verify_file(self.root, rec["files"]["log"], self.manifest.get("command", "")))
            self._logs[episode] = lg
            while len(self._logs) > 2:
                self._logs.popitem(last=False)
        return lg

    def signals(self, episode: str, step: int) -> tuple[SignalLink, ...]:
        """The signal states of ``step`` (every step of the episode decoded once, then kept:
        a few kB per episode, so random access never re-reads a log)."""
        per_step = self._signal_steps.get(episode)
        if per_step is None:
            lg = self.log(episode)
            c = lg._cols
            tls_rows = np.flatnonzero(c["kind"] == "tls")
            per_step = {}
            for r in tls_rows:
                per_step.setdefault(int(c["step"][r]), []).extend(lg._signals(c["id"][r], c["state"][r]))
            per_step = {k: tuple(v) for k, v in per_step.items()}
            self._signal_steps[episode] = per_step
        return per_step.get(int(step), ())

    def yield_context(self, episode: str, step: int, ego_id: str) -> YieldContext:
        """The yield situation of the sample of ``ego_id`` at ``step``
        (:func:`nmp_sumo.dataset.conflicts.yield_contexts`; every sample of the episode is done at
        once from its log, then kept)."""
        per = self._yield.get(episode)
        if per is None:
            lg = self.log(episode)
            labels = self.shard(episode).labels
            samples = sorted(set(zip(np.asarray(labels["step"]).tolist(), map(str, labels["ego_id"]))))
            states = [lg.world_state(int(s)) for s in lg.steps]
            routes = dict(lg.meta.get("routes", {}))
            ego = lg.meta.get("ego") or {}
            if ego.get("id"):
                routes.setdefault(ego["id"], ego.get("route_edges", []))
            per = yield_contexts(states, vector_map_for(self._records[episode]["net"]), samples, routes,
                                 self.time, self.grid.x_max)
            self._yield[episode] = per
        return per.get((int(step), str(ego_id)), NO_YIELD)

    def net(self, key: tuple) -> Path:
        return resolve_net(self._records[key[0]]["net"])

    def world_state(self, key: tuple) -> WorldState:
        """The simulator's ground truth at the sample's frame (for ACC / manual-cost baselines)."""
        episode, step, _ = key
        return self.log(episode).world_state(int(step))

    def __getitem__(self, i: int) -> Sample:
        episode, s = self.locate(int(i))
        sh = self.shard(episode)
        L = sh.labels
        k = int(L["num_boxes"][s])
        pose = tuple(float(v) for v in L["pose"][s])
        size = (float(L["ego_size"][s][0]), float(L["ego_size"][s][1]))
        step = int(L["step"][s])
        key = (episode, step, str(L["ego_id"][s]))
        ctx = RuleContext(self._records[episode]["net"], pose, size, self.signals(episode, step),
                          self.yield_context(episode, step, key[2]))
        return Sample(
            inputs=sh.inputs(s),
            gt_boxes=L["boxes"][s, :k], gt_valid=L["valid"][s, :k], gt_points=L["points"][s, :k],
            demo=L["demo"][s], init_speed=float(L["init"][s, 0]), init_accel=float(L["init"][s, 1]),
            init_curvature=float(L["init"][s, 2]), ego_size=size, violation_context=ctx,
            ego_past=L["ego_past"][s], key=key)

    def demos(self) -> np.ndarray:
        """Every sample's demonstration ``(N, T, 2)`` [m], in dataset order, from the shards'
        labels alone (no input is decoded)."""
        out = [np.asarray(self.shard(e).labels["demo"]) for e in self.episodes]
        t = self.time.num_plan_steps
        return np.concatenate(out) if out else np.zeros((0, t, 2), np.float32)

    def __getstate__(self):  # DataLoader workers: reopen files in the worker
        d = dict(self.__dict__)
        d["_open"], d["_logs"], d["_signal_steps"], d["_yield"] = OrderedDict(), OrderedDict(), {}, {}
        return d


class DatasetUnion:
    """The ``split`` of several dataset directories made with one grid, sweep timing and map
    channels, as one dataset: the samples of ``parts[0]``, then of ``parts[1]``, ...

    Datasets generated apart (another seed, other scenarios, another day) train together without
    being regenerated into one directory.  A sample's key names its part, ``("1:000004", step,
    ego)``, so :meth:`net` and :meth:`world_state` find the episode in the right directory."""

    def __init__(self, parts: list[NMPDataset]) -> None:
        if not parts:
            raise ValueError("DatasetUnion needs at least one dataset")
        first = parts[0]
        for p in parts[1:]:
            if p.grid != first.grid or p.time != first.time or p.map_channels != first.map_channels:
                raise UserError(
                    f"{p.root}: made with the {p.preset.name!r} preset ({p.grid.H}x{p.grid.W} at "
                    f"{p.grid.voxel} m, {p.time.num_sweeps} sweeps, {p.map_channels} map channels); "
                    f"{first.root} with the {first.preset.name!r} preset ({first.grid.H}x{first.grid.W} "
                    f"at {first.grid.voxel} m, {first.time.num_sweeps} sweeps, {first.map_channels} map "
                    f"channels): datasets that train together must match")
            if p.route_lanes != first.route_lanes:
                raise UserError(
                    f"{p.root}: its route channel draws {p.route_lanes!r} lanes of the route, {first.root} "
                    f"{first.route_lanes!r} ones (the channel changed between nmp-sumo versions): "
                    f"datasets that train together must match; regenerate the older one")
        self.parts = list(parts)
        self.preset, self.grid, self.time = first.preset, first.grid, first.time
        self.map_channels = first.map_channels
        self.route_lanes = first.route_lanes
        self.split = first.split
        self._offsets = np.concatenate([[0], np.cumsum([len(p) for p in self.parts])])

    def __len__(self) -> int:
        return int(self._offsets[-1])

    def _split_key(self, key: tuple) -> tuple[NMPDataset, tuple]:
        k, episode = str(key[0]).split(":", 1)
        return self.parts[int(k)], (episode, *key[1:])

    def __getitem__(self, i: int) -> Sample:
        k, j = _locate(self._offsets, int(i))
        s = self.parts[k][j]
        return replace(s, key=(f"{k}:{s.key[0]}", *s.key[1:]))

    def net(self, key: tuple) -> Path:
        part, key = self._split_key(key)
        return part.net(key)

    def world_state(self, key: tuple) -> WorldState:
        part, key = self._split_key(key)
        return part.world_state(key)

    def demos(self) -> np.ndarray:
        """Every sample's demonstration ``(N, T, 2)`` [m], in the union's order."""
        return np.concatenate([p.demos() for p in self.parts])


def open_dataset(root: str | Path | list, split: str = "train",
                 preset: Preset | None = None) -> NMPDataset | DatasetUnion:
    """The ``split`` of the dataset at ``root``, or of the datasets at every path of a list of
    them (:class:`DatasetUnion`); ``preset`` (optional) must match each one's grid."""
    if isinstance(root, (list, tuple)):
        parts = [NMPDataset(r, split, preset) for r in root]
        return parts[0] if len(parts) == 1 else DatasetUnion(parts)
    return NMPDataset(root, split, preset)
