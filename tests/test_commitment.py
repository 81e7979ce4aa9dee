"""Plan commitment: the sideways-departure penalty and what it does to the sampler's argmin."""

import numpy as np
import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.planning.commitment import PlanCommitment
from nmp_sumo.model.sampler import plan

T = np.arange(7) * 0.5  # the presets' plan times [s]


def _straight(v: float, y: float = 0.0, t=T) -> np.ndarray:
    return np.stack([v * t, np.full_like(t, y)], -1)


def test_only_sideways_departure_is_charged():
    c = PlanCommitment(2.0)
    assert c.penalty(0.0, T, np.zeros(2), 0.0, _straight(10.0)[None]) is None  # nothing to commit to
    c.remember(0.0, T, _straight(10.0))  # the last plan: 10 m/s along +x from the origin
    # 0.1 s later, the ego 1 m along it: the same line at another speed (braking, speeding up,
    # stopping) costs nothing; 1 m to the side at all 7 waypoints costs 2 * 7 * 1^2
    cands = np.stack([_straight(10.0), _straight(3.0), _straight(0.0), _straight(10.0, 1.0),
                      _straight(10.0, -1.0)])
    pen = c.penalty(0.1, T, np.array([1.0, 0.0]), 0.0, cands)
    assert pen[:3] == pytest.approx([0.0, 0.0, 0.0], abs=1e-6)
    assert pen[3] == pytest.approx(2.0 * 7.0, rel=1e-4) and pen[4] == pytest.approx(pen[3], rel=1e-4)
    # in the ego frame of an ego turned 90 deg left, "forward" is the world's +y: a candidate
    # straight ahead leaves the old line sideways by v t
    pen = c.penalty(0.1, T, np.array([1.0, 0.0]), np.pi / 2, _straight(4.0)[None])
    assert pen[0] == pytest.approx(2.0 * np.sum((4.0 * T) ** 2), rel=1e-4)


def test_off_forgotten_and_expired_mean_no_penalty():
    off = PlanCommitment(0.0)
    off.remember(0.0, T, _straight(10.0))
    assert off.penalty(0.1, T, np.zeros(2), 0.0, _straight(10.0, 1.0)[None]) is None
    c = PlanCommitment(1.0)
    c.remember(0.0, T, _straight(10.0))
    assert c.penalty(3.5, T, np.zeros(2), 0.0, _straight(10.0, 1.0)[None]) is None  # plan expired
    c.reset()
    assert c.penalty(0.1, T, np.zeros(2), 0.0, _straight(10.0, 1.0)[None]) is None
    # a standing plan has no direction to depart from sideways
    c.remember(0.0, T, _straight(0.0))
    assert c.penalty(0.1, T, np.zeros(2), 0.0, _straight(10.0, 1.0)[None]) is None
    with pytest.raises(ValueError, match="commitment"):
        PlanCommitment(-1.0)


def _two_lanes(preset, left: float, right: float) -> torch.Tensor:
    """A cost volume with two straight valleys 3.2 m apart (lane centres at y = +1.6 and -1.6),
    of depths ``left`` and ``right``, on a plateau of 0."""
    g = preset.grid
    cols = (g.y_max - (torch.arange(g.W) + 0.5) * g.voxel)[None, :]
    rows = torch.zeros(g.H, 1)
    valley = lambda y0, depth: -depth * torch.clamp(1 - (cols - y0).abs() / 1.6, min=0) + rows  # noqa: E731
    c = torch.minimum(valley(1.6, left), valley(-1.6, right))
    return c.expand(preset.time.num_plan_steps, g.H, g.W).contiguous()


def test_commitment_breaks_the_tie_between_two_lanes_but_not_a_clear_preference():
    p = get_preset("cpu")
    times = np.asarray(p.time.plan_times)
    # the ego sits on the lane line (y = 0) at 10 m/s; its last plan went for the left lane
    prev = np.stack([10.0 * times, 1.6 * np.clip(times / 1.5, 0, 1)], -1)

    def argmin_end_y(cost, weight: float, seed: int) -> float:
        c = PlanCommitment(weight)
        c.remember(-0.1, times, prev - np.array([1.0, 0.0]))  # made 0.1 s ago, 1 m back
        extra = lambda cands: c.penalty(0.0, times, np.zeros(2), 0.0, cands.xy)  # noqa: E731
        return float(plan(cost, 10.0, 0.0, p.grid, p.time, 4000, seed, extra_cost=extra).xy[-1, 1])

    tie = _two_lanes(p, 10.0, 10.0)
    # without commitment each replan (a fresh sample set) picks either lane: the ego dithers
    free = {np.sign(argmin_end_y(tie, 0.0, s)) for s in range(12)}
    assert free == {-1.0, 1.0}
    # with it, every replan keeps the lane the last plan chose
    assert all(argmin_end_y(tie, 1.0, s) > 0.8 for s in range(12))
    # a lane the cost clearly prefers still wins: the penalty only breaks near-ties
    clear = _two_lanes(p, 10.0, 40.0)
    assert all(argmin_end_y(clear, 1.0, s) < -0.8 for s in range(4))
