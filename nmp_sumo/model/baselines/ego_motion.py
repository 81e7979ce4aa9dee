"""Ego-motion forecasting baseline (paper section 4.1): a 4-layer MLP on the SDV's past positions.

Input: the ego's ``T'`` past positions ``(T', 2)`` [m] in the current ego frame (oldest first, the
last = (0, 0); :attr:`nmp_sumo.dataset.sample.Sample.ego_past`), divided by ``POSITION_SCALE``.  Output:
the ``T`` future positions ``(T, 2)`` [m] in the same frame; ``t = 0`` is the origin by definition,
so the network regresses the ``T - 1`` others.

Four linear layers (``2T' -> h -> h -> h -> 2(T-1)``, ReLU between them).  The features after the
third layer (``h`` values) are what the IL baseline concatenates with the backbone's
(:meth:`EgoMotionMLP.features`).  Trained with :func:`imitation_loss` by
``nmp-sumo train --model ego-motion``.
"""

from __future__ import annotations

import torch
from torch import nn

POSITION_SCALE = 10.0  # [m] inputs and outputs are in units of 10 m inside the network


class EgoMotionMLP(nn.Module):
    """``(B, T', 2)`` past positions -> ``(B, T, 2)`` future positions [m], ego frame."""

    def __init__(self, num_past: int, num_future: int, hidden: int = 128) -> None:
        super().__init__()
        if num_past < 1:
            raise ValueError(f"num_past: must be >= 1, got {num_past}")
        if num_future < 2:
            raise ValueError(f"num_future: must be >= 2, got {num_future}")
        if hidden < 1:
            raise ValueError(f"hidden: must be >= 1, got {hidden}")
        self.num_past, self.num_future, self.hidden = num_past, num_future, hidden
        self.trunk = nn.Sequential(nn.Linear(2 * num_past, hidden), nn.ReLU(),
                                   nn.Linear(hidden, hidden), nn.ReLU(),
                                   nn.Linear(hidden, hidden), nn.ReLU())
        self.out = nn.Linear(hidden, 2 * (num_future - 1))

    def features(self, past: torch.Tensor) -> torch.Tensor:
        """``(B, T', 2)`` [m] -> ``(B, hidden)``: the output of the first three layers."""
        if past.dim() != 3 or past.shape[1:] != (self.num_past, 2):
            raise ValueError(f"ego_past: expected (B, {self.num_past}, 2), got {tuple(past.shape)}")
        return self.trunk(past.reshape(len(past), -1) / POSITION_SCALE)

    def forward(self, past: torch.Tensor) -> torch.Tensor:
        return future_from_offsets(self.out(self.features(past)), self.num_future)


def future_from_offsets(raw: torch.Tensor, num_future: int) -> torch.Tensor:
    """Network output ``(B, 2(T-1))`` in units of ``POSITION_SCALE`` -> ``(B, T, 2)`` [m] with
    the origin prepended at ``t = 0``."""
    xy = raw.view(len(raw), num_future - 1, 2) * POSITION_SCALE
    return torch.cat([xy.new_zeros(len(raw), 1, 2), xy], 1)


def imitation_loss(pred: torch.Tensor, demo: torch.Tensor) -> torch.Tensor:
    """Mean squared position error [m^2] over ``t = 1..T-1``, per sample: ``(B, T, 2)`` twice ->
    ``(B,)`` (summed over x and y, averaged over timesteps)."""
    return ((pred[:, 1:] - demo[:, 1:]) ** 2).sum(-1).mean(-1)
