"""Planner-interface adapters of the learned baselines: Ego-motion, IL and Manual cost.

Each implements only :meth:`nmp_sumo.planning.base.Planner.plan`, from what a learned planner may
see: ``PlannerInput.history`` (past ego poses in the world, every ``sweep_dt``, newest last),
``PlannerInput.inputs`` (the ``(Z*T' + M, H, W)`` sensor + map tensor of :mod:`nmp_sumo.sensors.renderer`)
and the ego's own speed / curvature.  Plans come back in the world frame at ``0, dt, ...,
horizon``.  Build them from a checkpoint alone with :func:`planner_from_checkpoint`.

- :class:`EgoMotionPlanner`: the ego-motion MLP on the last ``T'`` history positions;
- :class:`ILBaselinePlanner`: the IL network on the inputs + those positions;
- :class:`ManualCostPlanner`: an NMP checkpoint's detections and forecasts + the route / drivable
  map channels -> the hand-made cost volume -> the NMP sampler (``cost_volume`` is returned).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from nmp_sumo.model.baselines.manual_cost import ManualCostConfig, plan_manual, road_mask
from nmp_sumo.config import Preset
from nmp_sumo.errors import UserError
from nmp_sumo.model.decode import DetectionConfig, decode_detections
from nmp_sumo.geometry import ego_to_world, world_to_ego
from nmp_sumo.model.network import for_inference
from nmp_sumo.model.sampler import SamplerConfig
from nmp_sumo.model.precision import autocast, resolve_precision
from nmp_sumo.planning.base import Planner, PlannerInput, PlannedTrajectory
from nmp_sumo.planning.commitment import PlanCommitment
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.checkpoint import load_checkpoint, select_channels


def ego_past_from_history(history: np.ndarray, num_past: int) -> np.ndarray:
    """``(T_hist, 3)`` world poses, oldest first, newest = now -> ``(T', 2)`` positions in the
    current ego frame (the last = (0, 0)); a short history is padded with its oldest pose."""
    h = np.asarray(history, np.float64).reshape(-1, 3)
    if len(h) == 0:
        raise ValueError("history: needs at least the current pose")
    if len(h) < num_past:
        h = np.concatenate([np.repeat(h[:1], num_past - len(h), 0), h])
    h = h[-num_past:]
    return world_to_ego(h[:, :2], h[-1, :2], float(h[-1, 2])).astype(np.float32)


class _Learned(Planner):
    """A planner around a trained network.  ``precision`` (:mod:`nmp_sumo.model.precision`):
    "auto" runs the network in bf16 where the device has bf16 matrix units, else fp32."""

    def __init__(self, model: torch.nn.Module, preset: Preset, cfg: TrainConfig,
                 precision: str = "auto") -> None:
        self.model, self.preset, self.cfg = model.eval(), preset, cfg
        self.device = next(model.parameters()).device
        self.precision = resolve_precision(precision, self.device)

    def _check(self, inp: PlannerInput) -> None:
        tc = self.preset.time
        if abs(inp.horizon - tc.horizon) > 1e-6 or abs(inp.dt - tc.plan_dt) > 1e-6:
            raise ValueError(f"horizon: the model plans {tc.horizon} s at {tc.plan_dt} s, asked "
                             f"for {inp.horizon} s at {inp.dt} s")

    def _inputs(self, inp: PlannerInput) -> torch.Tensor:
        if inp.inputs is None:
            raise ValueError(f"inputs: the {self.name} planner needs the sensor + map tensor")
        x = torch.from_numpy(np.asarray(inp.inputs, np.float32))[None].to(self.device)
        m = x.shape[1] - self.preset.grid.Z * get_base_sweeps(self.cfg, self.preset)
        return select_channels(x, self.preset.grid.Z, self.preset.time.num_sweeps, m)

    def _world(self, inp: PlannerInput, xy_ego: np.ndarray, cost=None) -> PlannedTrajectory:
        xy = ego_to_world(np.asarray(xy_ego, np.float64), np.array([inp.ego.x, inp.ego.y]),
                          inp.ego.heading)
        t = np.asarray(self.preset.time.plan_times, np.float64)
        return PlannedTrajectory(t, xy, cost_volume=cost)


def get_base_sweeps(cfg: TrainConfig, preset: Preset) -> int:
    """T' of the rendered input (the dataset's / closed loop's), which the 5-sweep ablation cuts."""
    from nmp_sumo.config import get_preset

    return get_preset(cfg.preset).time.num_sweeps


class EgoMotionPlanner(_Learned):
    """The ego-motion MLP (paper section 4.1) as a planner."""

    name = "ego-motion"

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        self._check(inp)
        past = torch.from_numpy(ego_past_from_history(inp.history, self.preset.time.num_sweeps))
        with torch.no_grad():
            xy = self.model(past[None].to(self.device))[0].cpu().numpy()
        return self._world(inp, xy)


class ILBaselinePlanner(_Learned):
    """The imitation-learning network (paper section 4.1) as a planner."""

    name = "il"

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        self._check(inp)
        past = torch.from_numpy(ego_past_from_history(inp.history, self.preset.time.num_sweeps))
        with torch.no_grad(), autocast(self.precision, self.device):
            xy = self.model(self._inputs(inp), past[None].to(self.device))[0].float().cpu().numpy()
        return self._world(inp, xy)


# [cost / m^2] the Manual-cost planner's plan commitment (its costs: road 0, off road 100, objects
# 255 per step); 0 = the paper's baseline exactly.
MANUAL_COMMITMENT = 0.0


class ManualCostPlanner(_Learned):
    """Plan w/ Manual Cost (paper section 4.1) on an NMP checkpoint's detections."""

    name = "manual"

    def __init__(self, model, preset, cfg, num_samples: int = 10_000, seed: int = 0,
                 cost_cfg: ManualCostConfig = ManualCostConfig(),
                 commitment: float = MANUAL_COMMITMENT, precision: str = "auto",
                 sampler: SamplerConfig = SamplerConfig()) -> None:
        super().__init__(model, preset, cfg, precision)
        self.num_samples, self.seed, self.cost_cfg = num_samples, seed, cost_cfg
        self.sampler = sampler
        self._calls = 0
        self.commitment = PlanCommitment(commitment)
        self._fast = for_inference(model)  # BN folded, channels-last
        # Only detections at least score_threshold probable become obstacles, so only those enter
        # NMS: greedy NMS suppresses a box only by higher-scored ones, so the obstacles are the
        # same as after a full decode (which spent most of the plan's time in rotated IoUs).
        self._det_cfg = DetectionConfig(score_threshold=min(max(DetectionConfig.score_threshold,
                                                                cost_cfg.score_threshold), 0.999))

    def reset(self) -> None:
        self._calls = 0
        self.commitment.reset()

    def obstacles(self, x: torch.Tensor):
        """The detections (with forecasts) of input ``(1, C, H, W)`` that become obstacles: those
        at least ``cost_cfg.score_threshold`` probable."""
        with torch.no_grad(), autocast(self.precision, self.device):
            out = self._fast.perception(x.contiguous(memory_format=torch.channels_last))
        return decode_detections(out.float(), self.preset.grid, self._det_cfg)[0]

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        self._check(inp)
        det = self.obstacles(self._inputs(inp))
        m = inp.inputs.shape[0] - self.preset.grid.Z * get_base_sweeps(self.cfg, self.preset)
        road = road_mask(np.asarray(inp.inputs)[inp.inputs.shape[0] - m:])
        seed = int(np.random.SeedSequence([self.seed, self._calls]).generate_state(1)[0])
        self._calls += 1
        pl, cost = plan_manual(road, det.boxes, det.scores, inp.ego.speed, inp.ego.curvature,
                               self.preset.grid, self.preset.time, self.num_samples, seed,
                               self.cost_cfg, extra_cost=self.commitment.for_input(inp, self.preset.time),
                               sampler=self.sampler)
        out = self._world(inp, pl.xy, cost)
        self.commitment.remember(inp.time, out.t, out.xy)
        return out


def planner_from_checkpoint(path: str | Path, manual: bool = False, num_samples: int = 10_000,
                            seed: int = 0, device: str | torch.device = "cpu",
                            commitment: float = MANUAL_COMMITMENT,
                            sampler: SamplerConfig = SamplerConfig()) -> Planner:
    """The baseline planner of a checkpoint: an ego-motion or IL run -> its planner; an NMP run
    with ``manual=True`` -> :class:`ManualCostPlanner` on its detections."""
    model, preset, cfg, _ = load_checkpoint(path)
    model = model.to(device)
    if cfg.model == "ego-motion":
        return EgoMotionPlanner(model, preset, cfg)
    if cfg.model == "il":
        return ILBaselinePlanner(model, preset, cfg)
    if manual:
        if cfg.planning_only:
            raise UserError(f"checkpoint {path}: a planning-only NMP has no detections for Manual cost")
        return ManualCostPlanner(model, preset, cfg, num_samples, seed,
                                 ManualCostConfig(score_threshold=cfg.det_threshold), commitment,
                                 sampler=sampler)
    raise UserError(f"checkpoint {path}: an NMP checkpoint; pass manual=True for the Manual-cost "
                    "baseline (the NMP planner itself is not a baseline)")
