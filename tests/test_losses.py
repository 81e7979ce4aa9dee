"""Perception and max-margin planning losses: hand-computed values."""

import numpy as np
import pytest
import torch

from nmp_sumo.config import GridConfig, get_preset
from nmp_sumo.model.losses import LossConfig, Negatives, classification_loss, collision_violations, \
    located_violation_loss, max_margin_loss, planning_loss, regression_loss, sample_negatives
from nmp_sumo.dataset.sample import SyntheticDataset, collate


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


def test_located_violation_term_charges_each_violating_waypoint_by_gamma():
    gt = torch.tensor([[0.0, 1.0, 1.0], [0.0, 0.0, 0.0]])
    neg = torch.tensor([[[0.0, 4.0, 20.0], [0.0, 0.0, 3.0], [0.0, 0.0, 0.0]],
                        [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]])
    viol = torch.zeros(2, 3, 3, dtype=torch.bool)
    viol[0, 0, 1:] = True  # negative 0: [1 - 4 + 5]_+ + [1 - 20 + 5]_+ = 2 + 0
    viol[0, 1, 2] = True  # negative 1: [1 - 3 + 5]_+ = 3; negative 2 abides: left out of the mean
    viol[1, :, 0] = True  # sample 1 violates only at t = 0, which takes no part -> 0
    got = located_violation_loss(gt, neg, viol, 5.0)
    assert got.tolist() == pytest.approx([(2.0 + 3.0) / 2, 0.0])


def test_the_located_violation_term_pushes_up_the_cost_where_the_negative_collides():
    """The paper's max picks the far, rule-abiding negative; only the located term reaches the
    cell where the other negative collides, and violation_weight = 0 is the paper's loss."""
    g = GridConfig(x_min=-4.0, x_max=4.0, y_min=-4.0, y_max=4.0, voxel=1.0)
    demo = torch.tensor([[[0.0, 0.0], [0.5, 0.5]]])
    xy = torch.tensor([[[[0.0, 0.0], [3.5, 3.5]],  # far away, abides: d = 4.24 dominates the max
                        [[0.0, 0.0], [1.5, 0.5]]]])  # 1 m off, collides at t = 1
    viol = torch.zeros(1, 2, 2, dtype=torch.bool)
    viol[0, 1, 1] = True
    neg = Negatives(xy=xy, heading=torch.zeros(1, 2, 2), violation=viol)
    cells = {}
    for w in (0.0, 1.0):
        cost = torch.zeros(1, 2, 8, 8, requires_grad=True)
        cfg = LossConfig(gamma=2.0, violation_weight=w)
        planning_loss(cost, demo, neg, g, cfg).backward()
        cells[w] = cost.grad[0, 1]
    # the colliding waypoint (1.5, 0.5) is cell (row 2, col 3) (rows run along -x, columns along
    # -y); its cost only moves with the term
    assert cells[0.0][2, 3].item() == 0.0
    assert cells[1.0][2, 3].item() == pytest.approx(-1.0)
    assert cells[1.0][0, 0].item() == cells[0.0][0, 0].item() == pytest.approx(-1.0)
    assert cells[1.0][3, 3].item() == pytest.approx(2.0)  # the demo: pulled down by both terms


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


def _two_samples_and_a_rule():
    """A batch of two synthetic samples, and a rule (a red stop line 5 m ahead) that records the
    shape of every call."""
    p = get_preset("tiny")
    batch = collate([(i, s) for i, s in enumerate([SyntheticDataset(p, 2)[0], SyntheticDataset(p, 2)[1]])])
    calls = []

    def rule(ctx, xy, heading):
        calls.append(xy.shape)
        return xy[..., 0] > 5.0

    return p, batch, rule, calls


def test_negatives_deterministic_and_mostly_random_initial_speed():
    p, batch, rule, calls = _two_samples_and_a_rule()
    cfg = LossConfig(num_negatives=500)
    a = sample_negatives(batch, p.time, cfg, [1, 2], rule)
    b = sample_negatives(batch, p.time, cfg, [1, 2], rule)
    assert a.xy.numpy().tobytes() == b.xy.numpy().tobytes()
    assert calls == [(500, 7, 2)] * 4
    assert torch.equal(a.violation | (a.xy[..., 0] > 5.0), a.violation)
    v1 = (a.xy[:, :, 1] - a.xy[:, :, 0]).norm(dim=-1) / 0.5  # rough initial speed
    own = (v1 - batch.init_speed[:, None]).abs() < 2.6  # |a| <= 5 m/s^2 over 0.5 s
    assert 0.1 < own.float().mean().item() < 0.5  # ~0.2 obey the ego's speed (+ chance hits)


def test_skipped_samples_draw_the_same_negatives_without_their_violations():
    """A rotated sample (planning loss masked) skips the rule and collision checks; the other
    samples' negatives keep their bytes."""
    p, batch, rule, calls = _two_samples_and_a_rule()
    cfg = LossConfig(num_negatives=300)
    full = sample_negatives(batch, p.time, cfg, [1, 2], rule)
    calls.clear()
    part = sample_negatives(batch, p.time, cfg, [1, 2], rule, skip=[True, False])
    assert calls == [(300, 7, 2)]  # the rule ran for the second sample only
    assert part.xy.numpy().tobytes() == full.xy.numpy().tobytes()
    assert part.heading.numpy().tobytes() == full.heading.numpy().tobytes()
    assert not part.violation[0].any() and full.violation[0].any()
    assert torch.equal(part.violation[1], full.violation[1])


def test_focal_loss_by_hand_ignores_ignored_anchors_and_divides_by_the_positives():
    import math

    from nmp_sumo.model.losses import focal_loss

    cfg = LossConfig(cls_loss="focal", focal_alpha=0.25, focal_gamma=2.0)
    label = torch.tensor([[1, 0, -1, 0]])
    logits = torch.tensor([[0.0, 3.0, 5.0, -20.0]])
    s3 = 1 / (1 + math.exp(-3.0))
    pos = 0.25 * 0.5 ** 2 * math.log(2.0)  # p = 0.5 on the positive
    neg = 0.75 * s3 ** 2 * -math.log(1 - s3)  # an easy negative at -20 adds ~0
    assert focal_loss(logits, label, cfg).item() == pytest.approx(pos + neg, rel=1e-5)
    with pytest.raises(ValueError, match="cls_loss"):
        LossConfig(cls_loss="hinge")
