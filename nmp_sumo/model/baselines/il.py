"""Imitation-learning baseline (paper section 4.1).

"The same backbone (section 3.1) and the same input parameterization (section 3.1) as our
approach.  In addition, the same MLP from Ego-motion forecasting is used to extract features from
ego-motion.  These two features are then concatenated and fed into a 3 layer MLP to compute the
final prediction."

- Backbone: :class:`nmp_sumo.model.network.Backbone`, the very module the NMP is built on (``{2, 2, 3, 6,
  5}`` 3x3 convs, ``{32, 64, 128, 256, 256} x width`` filters, multi-scale concatenation at 1/4).
- The backbone map ``(f5, H/4, W/4)`` becomes a vector by a 1x1 conv to ``reduce_channels``
  followed by adaptive average pooling to ``pool_hw`` cells, flattened (the paper does not say how
  its feature map is turned into the MLP's input; a global average would drop *where* things are,
  a full flatten would be a 10^7-weight layer at the cpu preset).
- Ego-motion features: :meth:`nmp_sumo.model.baselines.ego_motion.EgoMotionMLP.features` (128).
- Head: 3 linear layers ``-> 256 -> 256 -> 2(T-1)`` regressing the future positions [m].

Trained end to end with :func:`nmp_sumo.model.baselines.ego_motion.imitation_loss` by
``nmp-sumo train --model il``.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from nmp_sumo.model.baselines.ego_motion import EgoMotionMLP, future_from_offsets
from nmp_sumo.config import Preset
from nmp_sumo.model.network import Backbone


class ILPlanner(nn.Module):
    """``(inputs (B, C, H, W), ego_past (B, T', 2))`` -> future positions ``(B, T, 2)`` [m]."""

    def __init__(self, preset: Preset, in_channels: int, hidden: int = 256,
                 reduce_channels: int = 16, pool_hw: tuple[int, int] = (8, 4),
                 map_channels: int = 0) -> None:
        super().__init__()
        self.in_channels = in_channels
        self.num_future = preset.time.num_plan_steps
        self.backbone = Backbone(preset.model, in_channels, map_channels)
        self.reduce = nn.Conv2d(self.backbone.out_channels, reduce_channels, 1)
        self.pool_hw = tuple(pool_hw)
        self.ego_motion = EgoMotionMLP(preset.time.num_sweeps, self.num_future)
        n_in = reduce_channels * pool_hw[0] * pool_hw[1] + self.ego_motion.hidden
        self.head = nn.Sequential(nn.Linear(n_in, hidden), nn.ReLU(), nn.Linear(hidden, hidden),
                                  nn.ReLU(), nn.Linear(hidden, 2 * (self.num_future - 1)))

    def forward(self, inputs: torch.Tensor, ego_past: torch.Tensor) -> torch.Tensor:
        f = F.relu(self.reduce(self.backbone(inputs)))
        f = F.adaptive_avg_pool2d(f, self.pool_hw).flatten(1)
        z = torch.cat([f, self.ego_motion.features(ego_past)], 1)
        return future_from_offsets(self.head(z), self.num_future)
