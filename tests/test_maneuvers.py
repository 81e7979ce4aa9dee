"""The junction-manoeuvre table: hand-made demonstrations turn left, right or go straight, a plan
off the route mask counts as leaving it, and a real open-loop eval writes the table."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nmp_sumo.config import get_preset
from nmp_sumo.dataset.maneuvers import balance_weights, classify_maneuver
from nmp_sumo.evaluation.maneuvers import ManeuverAccumulator, leaves_route

T = np.arange(7) * 0.5


def _arc(curvature: float, speed: float = 8.0) -> np.ndarray:
    s = speed * T
    if curvature == 0:
        return np.stack([s, 0 * s], -1)
    return np.stack([np.sin(curvature * s) / curvature, (1 - np.cos(curvature * s)) / curvature], -1)


def test_turns_and_straight_by_hand():
    assert classify_maneuver(_arc(0.0)) == "straight"
    assert classify_maneuver(_arc(0.05)) == "left"  # 24 m at 0.05 / m: 69 deg
    assert classify_maneuver(_arc(-0.05)) == "right"
    assert classify_maneuver(_arc(0.01)) == "straight"  # 14 deg: under 20
    assert classify_maneuver(_arc(0.05, speed=0.5)) is None  # 1.5 m: no manoeuvre
    # from a stand at 2 m/s^2: 0.25 m in the first 0.5 s is still standing; 9 m in all
    go = np.stack([0.5 * 2.0 * T ** 2 * 0.99, 0 * T], -1)
    assert classify_maneuver(go) == "straight"
    assert classify_maneuver(go, starts=True) == "start"
    assert classify_maneuver(_arc(0.0), starts=True) == "straight"  # 4 m in its first step
    assert classify_maneuver(_arc(0.05, speed=0.5), starts=True) is None


def test_leaving_the_route_mask():
    g = get_preset("cpu").grid
    route = np.zeros((g.H, g.W), np.uint8)
    cols = slice(int(g.y_max / g.voxel) - 4, int(g.y_max / g.voxel) + 4)  # a lane along the ego's x axis
    route[:, cols] = 255
    assert leaves_route(_arc(0.0), route, g) is False
    assert leaves_route(_arc(0.05), route, g) is True  # turns off the straight lane
    assert leaves_route(_arc(0.0), np.zeros_like(route), g) is None  # no route known


def test_accumulator_means():
    acc = ManeuverAccumulator()
    demo = _arc(0.05)
    acc.add("left", demo, demo, False)
    acc.add("left", demo + [0.0, 2.0], demo, True)
    r = acc.result()
    assert r["left"] == {"n": 2, "l2_end": pytest.approx(1.0), "left_route": pytest.approx(50.0)}
    assert r["right"] == {"n": 0, "l2_end": None, "left_route": None}
    with pytest.raises(ValueError, match="maneuver"):
        acc.add("u-turn", demo, demo, None)
    assert math.isclose(r["left"]["l2_end"], 1.0)


def test_balance_weights_by_hand():
    classes = ["straight"] * 8 + ["left"] * 2 + [None] * 2
    np.testing.assert_allclose(balance_weights(classes, 0.0), np.full(12, 1 / 12))
    w = balance_weights(classes, 1.0)  # every class a third
    assert w[:8].sum() == pytest.approx(1 / 3) and w[8:10].sum() == pytest.approx(1 / 3)
    with pytest.raises(ValueError, match="strength"):
        balance_weights(classes, 1.5)


def test_turn_balanced_batches_are_seeded_and_balanced():
    from nmp_sumo.model.config import TrainConfig
    from nmp_sumo.training.batches import StepBatches

    classes = ["straight"] * 90 + ["left"] * 5 + ["right"] * 5
    cfg = TrainConfig(batch_size=8, turn_balance=1.0)
    w = balance_weights(classes, cfg.turn_balance)
    a = StepBatches(100, cfg, 0, 300, 0, 1, w)
    b = StepBatches(100, cfg, 150, 300, 0, 1, w)  # a resumed run draws the same batches
    np.testing.assert_array_equal(a.global_indices(200), b.global_indices(200))
    drawn = np.concatenate([a.global_indices(s) for s in range(300)])
    turns = np.isin(drawn, np.arange(90, 100)).mean()
    assert 0.6 < turns < 0.73  # 2/3 expected, against 0.1 unbalanced
    with pytest.raises(ValueError, match="turn_balance"):
        TrainConfig(turn_balance=-0.1)


def test_start_class_gives_moving_off_from_a_stand_its_own_share():
    from types import SimpleNamespace

    from nmp_sumo.model.config import TrainConfig
    from nmp_sumo.training.batches import turn_weights

    go = np.stack([0.99 * T ** 2, 0 * T], -1)  # from a stand at 2 m/s^2
    demos = np.stack([_arc(0.0)] * 6 + [go] * 2)
    ds = SimpleNamespace(demos=lambda: demos)
    plain = turn_weights(ds, TrainConfig(turn_balance=1.0))
    np.testing.assert_allclose(plain, np.full(8, 1 / 8))  # all straight: one class
    w = turn_weights(ds, TrainConfig(turn_balance=1.0, start_class=True))
    assert w[6:].sum() == pytest.approx(0.5)  # two classes, half each
    assert turn_weights(ds, TrainConfig(start_class=True)) is None  # turn_balance 0: uniform epochs
