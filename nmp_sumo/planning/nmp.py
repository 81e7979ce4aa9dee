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
from nmp_sumo.geometry import ego_to_world
from nmp_sumo.model.decode import DetectionConfig, decode_detections
from nmp_sumo.model.network import for_inference
from nmp_sumo.model.precision import autocast
from nmp_sumo.planning.base import PlannedTrajectory, PlannerInput
from nmp_sumo.planning.commitment import PlanCommitment
from nmp_sumo.planning.guard import CollisionGuard, GuardConfig
from nmp_sumo.planning.learned import _Learned
from nmp_sumo.model.sampler import SamplerConfig, plan as sample_and_plan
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
                 queries=None, precision: str = "auto", sampler: SamplerConfig = SamplerConfig()) -> None:
        super().__init__(model, preset, cfg, precision)
        if cfg.model != "nmp":
            raise UserError(f"nmp planner: the checkpoint holds a {cfg.model!r} model, not NMP")
        if cfg.detection_only:
            raise UserError("nmp planner: a detection-only checkpoint has no trained cost volume")
        self.num_samples, self.seed = int(num_samples), int(seed)
        self.sampler = sampler  # the candidates' distribution (speeds, accelerations, curvatures)
        self._calls = 0
        self.commitment = PlanCommitment(commitment)
        self._fast = for_inference(model)  # BN folded, channels-last: 1.6x faster on the CPU
        self.guard = guard
        self.queries = queries  # the net's MapQueries: the guard's red-stop-line rule (None: off)
        self.collision_guard = None if guard is None else CollisionGuard(
            guard, preset, float(model.cfg.cost_clip), queries, sampler)
        self.last_obstacles = 0  # obstacles the guard kept clear of in the last plan (coasted ones too)
        self.last_emergency = False  # the last plan is an emergency brake (GuardConfig.emergency_decel)
        # decode the detections without the guard too, so that every plan reports them
        # (PlannedTrajectory.detections; the episode video turns this on): costs the detection head
        self.report_detections = False
        self._detection = self.collision_guard.detection if self.collision_guard is not None else \
            DetectionConfig(score_threshold=min(max(DetectionConfig.score_threshold, cfg.det_threshold), 0.999))

    def reset(self) -> None:
        self._calls = 0
        self.commitment.reset()
        if self.collision_guard is not None:
            self.collision_guard.reset()

    def _forward(self, inp: PlannerInput):
        """The cost volume ``(T, H, W)``, when guarded the guard's step on the detections, and
        the detections ``(D, T, 5)`` (ego frame; None when neither the guard nor
        ``report_detections`` asked for them)."""
        with torch.no_grad():
            x = self._inputs(inp).contiguous(memory_format=torch.channels_last)
            cg = self.collision_guard
            detect = cg is not None or self.report_detections
            with autocast(self.precision, self.device):
                out = self._fast(x) if detect else self._fast.cost_volume(x)
            if not detect:
                return out[0].float().contiguous(), None, None
            out = out.float()
            boxes = decode_detections(out, self.preset.grid, self._detection)[0].boxes
            return out.cost[0].contiguous(), None if cg is None else cg.step(inp, boxes), boxes

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        self._check(inp)
        cost, step, boxes = self._forward(inp)
        self.last_obstacles = 0 if step is None else len(step.boxes)
        seed = int(np.random.SeedSequence([self.seed, self._calls]).generate_state(1)[0])
        self._calls += 1
        commit = self.commitment.for_input(inp, self.preset.time)

        def extra(cands):
            e = commit(cands)
            g = None if step is None else step.penalty(cands)
            if g is None:
                return e
            return g if e is None else g + e

        v0 = max(0.0, inp.ego.speed)
        p = sample_and_plan(cost, v0, inp.ego.curvature, self.preset.grid, self.preset.time,
                            self.num_samples, seed, self.sampler, extra_cost=extra)
        self.last_emergency = False
        if step is not None:
            p, self.last_emergency = step.emergency(p, lambda n, sampler: sample_and_plan(
                cost, v0, inp.ego.curvature, self.preset.grid, self.preset.time, n, seed ^ 0x5EED,
                sampler, extra_cost=extra))
        out = self._world(inp, p.xy, cost.cpu().numpy())
        if self.last_emergency:
            out = dataclasses.replace(out, emergency=True)
        if step is not None and step.escaping:
            out = dataclasses.replace(out, escape=True)
        if boxes is not None:
            world = boxes.copy()
            world[..., :2] = ego_to_world(boxes[..., :2], np.array([inp.ego.x, inp.ego.y]), inp.ego.heading)
            world[..., 4] = boxes[..., 4] + inp.ego.heading
            out = dataclasses.replace(out, detections=world)
        self.commitment.remember(inp.time, out.t, out.xy)
        return out


def nmp_planner_from_checkpoint(path: str | Path, num_samples: int = 10_000, seed: int = 0,
                                commitment: float = DEFAULT_COMMITMENT,
                                guard: bool = DEFAULT_GUARD, queries=None,
                                sampler: SamplerConfig = SamplerConfig()) -> NMPPlanner:
    """The NMP planner of a checkpoint; ``guard``: the guard on the checkpoint's detections, at
    its calibrated ``det_threshold``, and (given the net's ``queries``) on red stop lines."""
    model, preset, cfg, _ = load_checkpoint(path)
    g = GuardConfig(score_threshold=cfg.det_threshold) if guard else None
    return NMPPlanner(model, preset, cfg, num_samples, seed, commitment, g, queries, sampler=sampler)
