"""The Neural Motion Planner as a planner: inputs -> backbone -> cost volume -> sampler -> argmin.

Paper Eq. (1): ``s* = argmin_s sum_t c^t(s^t)`` over ``num_samples`` physically valid candidates
(straight lines, circles, clothoids x constant accelerations) drawn from the ego's speed and
curvature; the plan comes back in the world frame with the cost volume for pictures.

In closed loop two terms may join the argmin: plan commitment (:mod:`nmp_sumo.planning.commitment`,
off by default) and the collision guard (:mod:`nmp_sumo.planning.guard`, on by default: samples
that drive into the model's own forecast detections lose; ``guard=None`` is the paper's planner).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import torch

from nmp_sumo.config import Preset
from nmp_sumo.errors import UserError
from nmp_sumo.model.decode import DetectionConfig, decode_detections
from nmp_sumo.model.network import for_inference
from nmp_sumo.model.precision import autocast
from nmp_sumo.planning.base import PlannedTrajectory, PlannerInput
from nmp_sumo.planning.commitment import PlanCommitment
from nmp_sumo.planning.guard import (GuardConfig, ObstacleMemory, align_to_lanes, hit_counts,
                                     lidar_hits, lidar_points, red_line_crossings)
from nmp_sumo.planning.learned import _Learned
from nmp_sumo.model.sampler import SamplerConfig
from nmp_sumo.model.sampler import plan as sample_and_plan
from nmp_sumo.sensors.renderer import lidar_for_preset
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.checkpoint import load_checkpoint


# [cost / m^2] closed-loop plan commitment (:mod:`nmp_sumo.planning.commitment`); 0 = the paper's
# planner exactly, the default: w = 1 halved the time spent on a lane line on calibration seeds
# but did not raise the driving score over the 20-seed suites (README, closed loop).
DEFAULT_COMMITMENT = 0.0

# The collision guard (:mod:`nmp_sumo.planning.guard`) is on by default in closed loop; False (the
# ``--no-guard`` flag) is the paper's argmin of the learned cost alone.
DEFAULT_GUARD = True


class NMPPlanner(_Learned):
    """NMP from a trained model."""

    name = "nmp"

    def __init__(self, model: torch.nn.Module, preset: Preset, cfg: TrainConfig, num_samples: int = 10_000,
                 seed: int = 0, commitment: float = DEFAULT_COMMITMENT,
                 guard: GuardConfig | None = GuardConfig() if DEFAULT_GUARD else None,
                 queries=None, precision: str = "auto") -> None:
        super().__init__(model, preset, cfg, precision)
        if cfg.model != "nmp":
            raise UserError(f"nmp planner: the checkpoint holds a {cfg.model!r} model, not NMP")
        if cfg.detection_only:
            raise UserError("nmp planner: a detection-only checkpoint has no trained cost volume")
        self.num_samples, self.seed = int(num_samples), int(seed)
        self._calls = 0
        self.commitment = PlanCommitment(commitment)
        self._fast = for_inference(model)  # BN folded, channels-last: 1.6x faster on the CPU
        self.guard = guard
        self.queries = queries  # the net's MapQueries: the guard's red-stop-line rule (None: off)
        self.last_obstacles = 0  # obstacles the guard kept clear of in the last plan (coasted ones too)
        if guard is not None:
            # as the Manual-cost planner: only detections the guard keeps enter NMS
            self._det_cfg = DetectionConfig(score_threshold=min(max(DetectionConfig.score_threshold,
                                                                    guard.score_threshold), 0.999))
            # larger than any difference of two learned cost sums (each within +-clip per step)
            self._hit_cost = 2.0 * preset.time.num_plan_steps * float(model.cfg.cost_clip) + 1.0
            self._memory = ObstacleMemory(guard, preset.time.plan_dt)
            self._mount_height = lidar_for_preset(preset).mount_height  # the inputs' sensor
            base = SamplerConfig()  # GuardConfig checks emergency_decel against its min_accel
            self._emergency_cfg = None if not guard.emergency_decel else dataclasses.replace(
                base, min_accel=-guard.emergency_decel, max_accel=base.min_accel)
        self.last_emergency = False  # the last plan is an emergency brake (GuardConfig.emergency_decel)

    def reset(self) -> None:
        self._calls = 0
        self.commitment.reset()
        if self.guard is not None:
            self._memory.reset()

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        self._check(inp)
        pose = (inp.ego.x, inp.ego.y, inp.ego.heading)
        with torch.no_grad():
            x = self._inputs(inp).contiguous(memory_format=torch.channels_last)
            if self.guard is None:
                with autocast(self.precision, self.device):
                    cost = self._fast.cost_volume(x)
                cost, boxes = cost[0].float().contiguous(), None
            else:
                with autocast(self.precision, self.device):
                    out = self._fast(x)
                out = out.float()
                cost = out.cost[0].contiguous()
                boxes = decode_detections(out, self.preset.grid, self._det_cfg)[0].boxes
                if self.queries is not None:
                    boxes = align_to_lanes(boxes, pose, self.queries, self.guard)
                boxes = self._memory.update(inp.time, pose, boxes)
        points = None
        if self.guard is not None and self.guard.lidar_steps > 0:
            g = self.preset.grid  # the current sweep: the input's first Z channels
            points = lidar_points(np.asarray(inp.inputs)[:g.Z], g, self._mount_height,
                                  self.guard.lidar_min_height)
        self.last_obstacles = 0 if boxes is None else len(boxes)
        seed = int(np.random.SeedSequence([self.seed, self._calls]).generate_state(1)[0])
        self._calls += 1
        commit = self.commitment.for_input(inp, self.preset.time)

        last_hits = {}

        def extra(cands):
            e = commit(cands)
            if self.guard is None:
                return e
            hits = np.zeros(len(cands), np.int64)
            if len(boxes):
                hits += hit_counts(cands.xy, cands.heading, (inp.ego.length, inp.ego.width), boxes, self.guard)
            if points is not None and len(points):
                hits += lidar_hits(cands.xy, cands.heading, (inp.ego.length, inp.ego.width), points, self.guard)
            last_hits["obstacle"] = hits.copy()  # the emergency brake is for obstacles, not red lines
            if self.queries is not None and inp.world is not None:
                hits += red_line_crossings(cands.xy, cands.heading, inp.ego.length, pose, self.queries,
                                           inp.world.signals)
            if not hits.any():
                return e
            g = (self._hit_cost * hits).astype(np.float32)
            return g if e is None else g + e

        v0 = max(0.0, inp.ego.speed)
        p = sample_and_plan(cost, v0, inp.ego.curvature, self.preset.grid, self.preset.time,
                            self.num_samples, seed, extra_cost=extra)
        self.last_emergency = False
        if self.guard is not None and self.guard.emergency_decel > 0 and last_hits["obstacle"][p.index] > 0:
            # no candidate in the sampler's envelope keeps clear of an obstacle: brake harder than
            # it samples (down to the tracker's limit), if that hits fewer (a red line that only a
            # harder stop would keep is crossed: no emergency brake for a light)
            first = int(last_hits["obstacle"][p.index])
            hard = sample_and_plan(cost, v0, inp.ego.curvature, self.preset.grid, self.preset.time,
                                   self.guard.emergency_samples, seed ^ 0x5EED, self._emergency_cfg,
                                   extra_cost=extra)
            if int(last_hits["obstacle"][hard.index]) < first:
                p, self.last_emergency = hard, True
        out = self._world(inp, p.xy, cost.cpu().numpy())
        if self.last_emergency:
            out = dataclasses.replace(out, emergency=True)
        self.commitment.remember(inp.time, out.t, out.xy)
        return out


def nmp_planner_from_checkpoint(path: str | Path, num_samples: int = 10_000, seed: int = 0,
                                commitment: float = DEFAULT_COMMITMENT,
                                guard: bool = DEFAULT_GUARD, queries=None) -> NMPPlanner:
    """The NMP planner of a checkpoint; ``guard``: the guard on the checkpoint's detections, at
    its calibrated ``det_threshold``, and (given the net's ``queries``) on red stop lines."""
    model, preset, cfg, _ = load_checkpoint(path)
    g = GuardConfig(score_threshold=cfg.det_threshold) if guard else None
    return NMPPlanner(model, preset, cfg, num_samples, seed, commitment, g, queries)
