"""The training contract: one :class:`Sample` per frame, a :class:`Batch` of them, and a synthetic source.

The dataset module produces :class:`Sample` objects; training only ever sees these.  Everything is
in the *current ego frame* (``nmp_sumo.config``: +x forward, +y left, origin at the ego box centre).

Input channel layout of ``Sample.inputs`` ``(C, H, W)`` with ``C = Z * T' + M``:
sweep-major LiDAR occupancy first -- channels ``[s * Z, (s + 1) * Z)`` are the ``Z`` height bins of
sweep ``s``, ``s = 0`` being the *current* sweep and ``s = T' - 1`` the oldest -- then the ``M`` map
channels.  With this order the "5 sweeps" ablation keeps the first ``5 * Z`` channels and the map.

:class:`SyntheticDataset` is **synthetic**: random boxes driving straight, a random occupancy
splat under each, and a demonstration that keeps its lane.  It exists for tests and benchmarks
only; it says nothing about driving.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import torch

from nmp_sumo.config import GridConfig, Preset, TimeConfig
from nmp_sumo.geometry import ego_to_pixel


@dataclass(frozen=True)
class Sample:
    """One training frame.  ``K`` = number of other vehicles, ``T`` = output timesteps."""

    inputs: np.ndarray  # (C, H, W) uint8 or float32; C = Z*T' + M (layout: module docstring)
    gt_boxes: np.ndarray  # (K, T, 5) float32 [x, y, length, width, heading] [m, rad], ego frame
    gt_valid: np.ndarray  # (K, T) bool: box k exists at output time t
    gt_points: np.ndarray  # (K,) int32 LiDAR points inside box k at t = 0
    demo: np.ndarray  # (T, 2) float32 ego trajectory [m] in the current ego frame, demo[0] = (0, 0)
    init_speed: float  # [m/s] ego speed at t = 0
    init_accel: float  # [m/s^2] ego acceleration at t = 0
    init_curvature: float  # [1/m] ego path curvature at t = 0 (+ = turning left)
    ego_size: tuple[float, float] = (4.5, 1.8)  # (length, width) [m] of the ego box
    violation_context: Any = None  # opaque to training; handed to a caller's violation function
    ego_past: np.ndarray | None = None  # (T', 2) float32 ego positions [m] at the T' sweep times,
    #   oldest first, the last = (0, 0), in the current ego frame (the ego-motion / IL baselines)
    key: tuple = ()  # (episode, step, ego id): where the sample comes from (open-loop evaluation)

    def check(self, grid: GridConfig, time: TimeConfig, map_channels: int) -> None:
        """``ValueError`` naming the field whose shape disagrees with the preset."""
        c = grid.Z * time.num_sweeps + map_channels
        if self.inputs.shape != (c, grid.H, grid.W):
            raise ValueError(f"inputs: shape {self.inputs.shape}, expected {(c, grid.H, grid.W)} "
                             f"(Z*T'+M with Z={grid.Z}, T'={time.num_sweeps}, M={map_channels})")
        k = self.gt_boxes.shape[0]
        t = time.num_plan_steps
        if self.gt_boxes.shape != (k, t, 5):
            raise ValueError(f"gt_boxes: shape {self.gt_boxes.shape}, expected (K, {t}, 5)")
        if self.gt_valid.shape != (k, t):
            raise ValueError(f"gt_valid: shape {self.gt_valid.shape}, expected ({k}, {t})")
        if self.gt_points.shape != (k,):
            raise ValueError(f"gt_points: shape {self.gt_points.shape}, expected ({k},)")
        if self.demo.shape != (t, 2):
            raise ValueError(f"demo: shape {self.demo.shape}, expected ({t}, 2)")


@dataclass(frozen=True)
class Batch:
    """``B`` samples; boxes padded to ``K = max K_b`` with ``gt_valid = False``."""

    inputs: torch.Tensor  # (B, C, H, W) float32 (uint8 from collate(..., float_inputs=False))
    gt_boxes: torch.Tensor  # (B, K, T, 5) float32
    gt_valid: torch.Tensor  # (B, K, T) bool
    gt_points: torch.Tensor  # (B, K) int64 (0 for padding)
    demo: torch.Tensor  # (B, T, 2) float32 [m]
    init_speed: torch.Tensor  # (B,) [m/s]
    init_accel: torch.Tensor  # (B,) [m/s^2]
    init_curvature: torch.Tensor  # (B,) [1/m]
    ego_size: torch.Tensor  # (B, 2) [m]
    index: torch.Tensor  # (B,) int64 dataset index of each sample
    violation_context: tuple  # (B,) opaque, see Sample
    ego_past: torch.Tensor | None = None  # (B, T', 2) [m], when every sample has it
    keys: tuple = ()  # (B,) Sample.key

    def __len__(self) -> int:
        return int(self.inputs.shape[0])

    def to(self, device: torch.device) -> "Batch":
        """The tensors moved to ``device`` (non-blocking where possible)."""
        mv = lambda x: x.to(device, non_blocking=True)  # noqa: E731
        return Batch(mv(self.inputs), mv(self.gt_boxes), mv(self.gt_valid), mv(self.gt_points),
                     mv(self.demo), mv(self.init_speed), mv(self.init_accel),
                     mv(self.init_curvature), mv(self.ego_size), mv(self.index),
                     self.violation_context,
                     None if self.ego_past is None else mv(self.ego_past), self.keys)


def _stack_inputs(arrays: list[np.ndarray], to_float: bool = True) -> torch.Tensor:
    """``(B, C, H, W)`` from per-sample arrays, stacked in their own dtype (uint8 from a
    dataset: a quarter of the bytes) and, with ``to_float``, converted once, by torch."""
    first = np.asarray(arrays[0])
    out = np.empty((len(arrays),) + first.shape, first.dtype)
    for i, a in enumerate(arrays):
        out[i] = a
    x = torch.from_numpy(out)
    return x.to(torch.float32) if to_float else x


def collate(items: list[tuple[int, Sample]] | list[Sample], float_inputs: bool = True) -> Batch:
    """Stack samples (or ``(index, sample)`` pairs) into a :class:`Batch`, padding boxes.
    ``float_inputs=False`` keeps the inputs in the samples' dtype (the training loader's choice:
    uint8 passes between processes in a quarter of the bytes)."""
    pairs = [it if isinstance(it, tuple) else (-1, it) for it in items]
    samples = [s for _, s in pairs]
    b = len(samples)
    t = samples[0].demo.shape[0]
    k = max(1, max(s.gt_boxes.shape[0] for s in samples))
    boxes = np.zeros((b, k, t, 5), np.float32)
    valid = np.zeros((b, k, t), bool)
    points = np.zeros((b, k), np.int64)
    for i, s in enumerate(samples):
        n = s.gt_boxes.shape[0]
        boxes[i, :n] = s.gt_boxes
        valid[i, :n] = s.gt_valid
        points[i, :n] = s.gt_points
    f32 = lambda v: torch.tensor(np.asarray(v, np.float32))  # noqa: E731
    return Batch(
        inputs=_stack_inputs([s.inputs for s in samples], float_inputs),
        gt_boxes=torch.from_numpy(boxes), gt_valid=torch.from_numpy(valid),
        gt_points=torch.from_numpy(points),
        demo=torch.from_numpy(np.stack([np.asarray(s.demo, np.float32) for s in samples])),
        init_speed=f32([s.init_speed for s in samples]),
        init_accel=f32([s.init_accel for s in samples]),
        init_curvature=f32([s.init_curvature for s in samples]),
        ego_size=f32([s.ego_size for s in samples]),
        index=torch.tensor([i for i, _ in pairs], dtype=torch.int64),
        violation_context=tuple(s.violation_context for s in samples),
        ego_past=(torch.from_numpy(np.stack([np.asarray(s.ego_past, np.float32) for s in samples]))
                  if all(s.ego_past is not None for s in samples) else None),
        keys=tuple(s.key for s in samples),
    )


class SampleDataset(Protocol):
    """What training needs from a dataset: indexable samples plus the sizes they were made with."""

    grid: GridConfig
    time: TimeConfig
    map_channels: int  # M

    def __len__(self) -> int: ...

    def __getitem__(self, i: int) -> Sample: ...


class SyntheticDataset:
    """SYNTHETIC samples for tests and benchmarks (seeded: same ``seed`` -> same bytes).

    Sample ``i`` is drawn from ``numpy.random.default_rng((seed, i))``: 2-6 vehicles of car, van or
    bus size on two lanes (y = +-3.5 m) driving straight at 0-12 m/s, their boxes splatted as
    occupancy into every sweep (moved back in time by their speed), a map channel marking the two
    lanes, and an ego demonstration with constant acceleration along x (curvature 0) that stays in the
    grid.
    """

    SIZES = ((4.5, 1.8), (5.5, 2.1), (12.0, 2.5))  # (length, width) [m]

    def __init__(self, preset: Preset, length: int, map_channels: int = 2, seed: int = 0) -> None:
        if length < 1:
            raise ValueError(f"length: must be >= 1, got {length}")
        if map_channels < 1:
            raise ValueError(f"map_channels: must be >= 1, got {map_channels}")
        self.grid = preset.grid
        self.time = preset.time
        self.map_channels = map_channels
        self.length = length
        self.seed = seed

    def __len__(self) -> int:
        return self.length

    def __getitem__(self, i: int) -> Sample:
        if not 0 <= i < self.length:
            raise IndexError(i)
        g, tc = self.grid, self.time
        rng = np.random.default_rng((self.seed, i))
        times = np.asarray(tc.plan_times)
        k = int(rng.integers(2, 7))
        lane = rng.choice([-3.5, 3.5], size=k)
        x0 = rng.uniform(g.x_min + 6, g.x_max - 6, size=k)
        v = rng.uniform(0.0, 12.0, size=k)
        size = np.asarray(self.SIZES)[rng.integers(0, 3, size=k)]
        boxes = np.zeros((k, len(times), 5), np.float32)
        boxes[:, :, 0] = x0[:, None] + v[:, None] * times[None]
        boxes[:, :, 1] = lane[:, None]
        boxes[:, :, 2] = size[:, None, 0]
        boxes[:, :, 3] = size[:, None, 1]
        valid = (boxes[:, :, 0] > g.x_min) & (boxes[:, :, 0] < g.x_max)
        inputs = np.zeros((g.Z * tc.num_sweeps + self.map_channels, g.H, g.W), np.uint8)
        rows = (np.arange(g.H) + 0.5)[:, None]
        cols = (np.arange(g.W) + 0.5)[None, :]
        for s in range(tc.num_sweeps):
            for j in range(k):
                xc = x0[j] - v[j] * s * tc.sweep_dt
                (r0, c0), = ego_to_pixel(np.array([[xc + size[j, 0] / 2, lane[j] + size[j, 1] / 2]]), g)
                (r1, c1), = ego_to_pixel(np.array([[xc - size[j, 0] / 2, lane[j] - size[j, 1] / 2]]), g)
                m = (rows >= r0) & (rows <= r1) & (cols >= c0) & (cols <= c1)
                z = int(rng.integers(0, g.Z))
                inputs[s * g.Z + z][m] = 1
        lane_cols = ego_to_pixel(np.array([[0.0, 3.5], [0.0, -3.5]]), g)[:, 1].astype(int)
        for c in lane_cols:
            if 0 <= c < g.W:
                inputs[g.Z * tc.num_sweeps, :, c] = 1
        # keep the demonstration inside the grid: v0 * horizon + 2/2 * horizon^2 <= 0.8 x_max
        v_top = max(0.5, min(10.0, (0.8 * g.x_max - tc.horizon ** 2) / tc.horizon))
        v0 = float(rng.uniform(0.0, v_top))
        a0 = float(rng.uniform(-2.0, 2.0))
        tstop = np.inf if a0 >= 0 or v0 == 0 else v0 / -a0
        tt = np.minimum(times, tstop)
        demo = np.stack([v0 * tt + 0.5 * a0 * tt ** 2, np.zeros_like(tt)], -1).astype(np.float32)
        points = rng.integers(0, 200, size=k).astype(np.int32)
        tp = -tc.sweep_dt * np.arange(tc.num_sweeps - 1, -1, -1)  # oldest first, 0 last
        past = np.stack([v0 * tp, np.zeros_like(tp)], -1).astype(np.float32)
        return Sample(inputs=inputs, gt_boxes=boxes, gt_valid=valid, gt_points=points, demo=demo,
                      init_speed=v0, init_accel=a0, init_curvature=0.0, ego_past=past,
                      key=("synthetic", i, "ego"))
