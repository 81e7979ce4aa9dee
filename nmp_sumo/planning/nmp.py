"""The Neural Motion Planner as a planner: inputs -> backbone -> cost volume -> sampler -> argmin.

Paper Eq. (1): ``s* = argmin_s sum_t c^t(s^t)`` over ``num_samples`` physically valid candidates
(straight lines, circles, clothoids x constant accelerations) drawn from the ego's speed and
curvature; the plan comes back in the world frame with the cost volume for pictures.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from nmp_sumo.config import Preset
from nmp_sumo.errors import UserError
from nmp_sumo.model import for_inference
from nmp_sumo.planning.base import PlannedTrajectory, PlannerInput
from nmp_sumo.planning.commitment import PlanCommitment
from nmp_sumo.planning.learned import _Learned
from nmp_sumo.sampler import plan as sample_and_plan
from nmp_sumo.train import TrainConfig, load_checkpoint


# [cost / m^2] closed-loop plan commitment (:mod:`nmp_sumo.planning.commitment`); 0 = the paper's
# planner exactly, the default: w = 1 halved the time spent on a lane line on calibration seeds
# but did not raise the driving score over the 20-seed suites (README, closed loop).
DEFAULT_COMMITMENT = 0.0


class NMPPlanner(_Learned):
    """NMP from a trained model."""

    name = "nmp"

    def __init__(self, model: torch.nn.Module, preset: Preset, cfg: TrainConfig, num_samples: int = 10_000,
                 seed: int = 0, commitment: float = DEFAULT_COMMITMENT) -> None:
        super().__init__(model, preset, cfg)
        if cfg.model != "nmp":
            raise UserError(f"nmp planner: the checkpoint holds a {cfg.model!r} model, not NMP")
        if cfg.detection_only:
            raise UserError("nmp planner: a detection-only checkpoint has no trained cost volume")
        self.num_samples, self.seed = int(num_samples), int(seed)
        self._calls = 0
        self.commitment = PlanCommitment(commitment)
        self._fast = for_inference(model)  # BN folded, channels-last: 1.6x faster on the CPU

    def reset(self) -> None:
        self._calls = 0
        self.commitment.reset()

    def plan(self, inp: PlannerInput) -> PlannedTrajectory:
        self._check(inp)
        with torch.no_grad():
            x = self._inputs(inp).contiguous(memory_format=torch.channels_last)
            cost = self._fast.cost_volume(x)[0].contiguous()
        seed = int(np.random.SeedSequence([self.seed, self._calls]).generate_state(1)[0])
        self._calls += 1
        p = sample_and_plan(cost, max(0.0, inp.ego.speed), inp.ego.curvature, self.preset.grid,
                            self.preset.time, self.num_samples, seed,
                            extra_cost=self.commitment.for_input(inp, self.preset.time))
        out = self._world(inp, p.xy, cost.cpu().numpy())
        self.commitment.remember(inp.time, out.t, out.xy)
        return out


def nmp_planner_from_checkpoint(path: str | Path, num_samples: int = 10_000, seed: int = 0,
                                commitment: float = DEFAULT_COMMITMENT) -> NMPPlanner:
    model, preset, cfg, _ = load_checkpoint(path)
    return NMPPlanner(model, preset, cfg, num_samples, seed, commitment)
