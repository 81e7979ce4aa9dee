"""Perception and max-margin planning losses: hand-computed values."""

import numpy as np
import pytest
import torch

from nmp_sumo.config import GridConfig, get_preset
from nmp_sumo.losses import LossConfig, Negatives, classification_loss, collision_violations, \
    max_margin_loss, planning_loss, regression_loss, sample_negatives
from nmp_sumo.sample import SyntheticDataset, collate


def test_max_margin_is_zero_when_gt_is_cheaper_by_the_margin():
    gt = torch.zeros(1, 3)
    neg = torch.tensor([[[0.0, 2.0, 3.0], [0.0, 5.0, 5.0]]])
    dist = torch.tensor([[[0.0, 2.0, 3.0], [0.0, 1.0, 4.0]]])  # c_i - c_hat >= d_i everywhere
    viol = torch.zeros(1, 2, 3, dtype=torch.bool)
    assert max_margin_loss(gt, neg, dist, viol, 10.0).item() == 0.0


def test_max_margin_positive_otherwise_and_gamma_adds_exactly_the_constant():
    gt = torch.tensor([[0.0, 1.0, 1.0]])
    neg = torch.tensor([[[0.0, 0.5, 0.0], [0.0, 1.0, 3.0]]])
    dist = torch.tensor([[[0.0, 1.0, 2.0], [0.0, 0.5, 0.5]]])
    none = torch.zeros(1, 2, 3, dtype=torch.bool)
    # negative 0: [1 - .5 + 1]_+ + [1 - 0 + 2]_+ = 1.5 + 3 = 4.5; negative 1: 0.5 + 0 = 0.5
    assert max_margin_loss(gt, neg, dist, none, 7.0).item() == pytest.approx(4.5)
    viol = none.clone()
    viol[0, 0, 2] = True  # negative 0 violates at t = 2: its term rises by gamma = 7
    assert max_margin_loss(gt, neg, dist, viol, 7.0).item() == pytest.approx(11.5)
    viol0 = none.clone()
    viol0[0, 0, 0] = True  # t = 0 takes no part (every trajectory starts at the ego pose)
    assert max_margin_loss(gt, neg, dist, viol0, 7.0).item() == pytest.approx(4.5)


def test_planning_loss_indexes_the_cost_volume():
    g = GridConfig(x_min=-2.0, x_max=2.0, y_min=-2.0, y_max=2.0, voxel=1.0)
    cost = torch.zeros(1, 2, 4, 4)
    cost[0, 1, 1, 2] = -3.0  # the demo's waypoint at t = 1: x = 0.5, y = -0.5
    demo = torch.tensor([[[0.0, 0.0], [0.5, -0.5]]])
    neg = Negatives(xy=torch.tensor([[[[0.0, 0.0], [1.5, 1.5]]]]), heading=torch.zeros(1, 1, 2),
                    violation=torch.zeros(1, 1, 2, dtype=torch.bool))
    # [-3 - 0 + d]_+ with d = |(1, 2)| = sqrt 5 -> 0;  then a cheaper demo cell gives 0
    assert planning_loss(cost, demo, neg, g, LossConfig()).item() == 0.0
    cost[0, 1, 1, 2] = 0.0
    assert planning_loss(cost, demo, neg, g, LossConfig()).item() == pytest.approx(np.sqrt(5))


def test_perfect_regression_is_zero_and_one_unit_error_is_hand_computed():
    t = torch.zeros(1, 2, 3, 6)
    label = torch.tensor([[1, 0]])
    valid = torch.tensor([[[True, True, False], [False] * 3]])
    cfg = LossConfig()
    assert regression_loss(t.clone(), t, valid, label, cfg).item() == 0.0
    p = t.clone()
    p[0, 0, 0, 0] = 1.0  # smooth-L1 with beta 1/9: 1 - 0.5/9
    p[0, 0, 2, 0] = 5.0  # absent timestep: no loss
    p[0, 1, 0, 0] = 5.0  # background anchor: no loss
    assert regression_loss(p, t, valid, label, cfg).item() == pytest.approx(1 - 0.5 / 9)


def test_hard_negative_mining_keeps_the_hardest():
    cfg = LossConfig(neg_ratio=1.0, min_negatives=1)
    label = torch.tensor([[1, 0, 0, 0, -1]])
    logits = torch.tensor([[0.0, 3.0, -3.0, -5.0, 9.0]])  # hardest negative: anchor 1
    bce = lambda x, y: torch.nn.functional.binary_cross_entropy_with_logits(  # noqa: E731
        torch.tensor(x), torch.tensor(y)).item()
    expected = bce(0.0, 1.0) + bce(3.0, 0.0)  # one positive, one hard negative, ignored skipped
    assert classification_loss(logits, label, cfg).item() == pytest.approx(expected)


def test_collision_violation_with_future_boxes():
    xy = np.array([[[0, 0], [5, 0], [10, 0]], [[0, 0], [5, 5], [10, 10]]], float)
    heading = np.zeros((2, 3))
    boxes = np.array([[[30, 0, 4.5, 1.8, 0], [20, 0, 4.5, 1.8, 0], [11, 0, 4.5, 1.8, 0]]])
    valid = np.array([[True, True, True]])
    v = collision_violations(xy, heading, (4.5, 1.8), boxes, valid)
    np.testing.assert_array_equal(v, [[False, False, True], [False, False, False]])
    valid[0, 2] = False  # a box that no longer exists collides with nothing
    assert not collision_violations(xy, heading, (4.5, 1.8), boxes, valid).any()


def test_negatives_deterministic_and_mostly_random_initial_speed():
    p = get_preset("tiny")
    batch = collate([(i, s) for i, s in enumerate([SyntheticDataset(p, 2)[0], SyntheticDataset(p, 2)[1]])])
    cfg = LossConfig(num_negatives=500)
    calls = []
    def rule(ctx, xy, heading):
        calls.append(xy.shape)
        return xy[..., 0] > 5.0  # e.g. a red stop line 5 m ahead
    a = sample_negatives(batch, p.time, cfg, [1, 2], rule)
    b = sample_negatives(batch, p.time, cfg, [1, 2], rule)
    assert a.xy.numpy().tobytes() == b.xy.numpy().tobytes()
    assert calls == [(500, 7, 2)] * 4
    assert torch.equal(a.violation | (a.xy[..., 0] > 5.0), a.violation)
    v1 = (a.xy[:, :, 1] - a.xy[:, :, 0]).norm(dim=-1) / 0.5  # rough initial speed
    own = (v1 - batch.init_speed[:, None]).abs() < 2.6  # |a| <= 5 m/s^2 over 0.5 s
    assert 0.1 < own.float().mean().item() < 0.5  # ~0.2 obey the ego's speed (+ chance hits)


def test_focal_loss_by_hand_ignores_ignored_anchors_and_divides_by_the_positives():
    import math

    from nmp_sumo.losses import focal_loss

    cfg = LossConfig(cls_loss="focal", focal_alpha=0.25, focal_gamma=2.0)
    label = torch.tensor([[1, 0, -1, 0]])
    logits = torch.tensor([[0.0, 3.0, 5.0, -20.0]])
    s3 = 1 / (1 + math.exp(-3.0))
    pos = 0.25 * 0.5 ** 2 * math.log(2.0)  # p = 0.5 on the positive
    neg = 0.75 * s3 ** 2 * -math.log(1 - s3)  # an easy negative at -20 adds ~0
    assert focal_loss(logits, label, cfg).item() == pytest.approx(pos + neg, rel=1e-5)
    with pytest.raises(ValueError, match="cls_loss"):
        LossConfig(cls_loss="hinge")
