"""Rotated IoU, anchor association and regression targets on hand-placed boxes."""

import numpy as np
import pytest

from nmp_sumo.model.anchors import anchor_shapes, associate, build_targets, decode, encode, \
    make_anchors, rotated_iou
from nmp_sumo.config import GridConfig

SQ = [0.0, 0.0, 2.0, 2.0, 0.0]


@pytest.mark.parametrize("b,expected", [
    (SQ, 1.0),  # identical
    ([5.0, 0.0, 2.0, 2.0, 0.0], 0.0),  # disjoint
    ([1.0, 0.0, 2.0, 2.0, 0.0], 1 / 3),  # shifted by half its side: 2 / (4 + 4 - 2)
    ([0.0, 0.0, 2.0, 2.0, np.pi / 2], 1.0),  # a square turned by 90 degrees is itself
    ([0.0, 0.0, 2.0, 2.0, np.pi / 4], 1 / np.sqrt(2)),  # octagon 8(sqrt2 - 1) over 8 - that
    ([2.0, 0.0, 2.0, 2.0, 0.0], 0.0),  # touching edges
    ([0.0, 0.0, 1.0, 1.0, 0.3], 0.25),  # contained
])
def test_rotated_iou_hand_cases(b, expected):
    assert rotated_iou(np.array([SQ]), np.array([b]))[0] == pytest.approx(expected, abs=1e-9)


def test_rotated_iou_is_symmetric_and_vectorised():
    rng = np.random.default_rng(0)
    a = np.c_[rng.uniform(-2, 2, (200, 2)), rng.uniform(1, 5, (200, 2)), rng.uniform(-3, 3, 200)]
    b = np.c_[rng.uniform(-2, 2, (200, 2)), rng.uniform(1, 5, (200, 2)), rng.uniform(-3, 3, 200)]
    np.testing.assert_allclose(rotated_iou(a, b), rotated_iou(b, a), atol=1e-9)
    # against a Monte-Carlo estimate on a few pairs
    for i in range(5):
        pts = rng.uniform(-6, 6, (200_000, 2))
        def inside(bx):
            c, s = np.cos(bx[4]), np.sin(bx[4])
            d = pts - bx[:2]
            return (np.abs(c * d[:, 0] + s * d[:, 1]) <= bx[2] / 2) & \
                (np.abs(-s * d[:, 0] + c * d[:, 1]) <= bx[3] / 2)
        ia, ib = inside(a[i]), inside(b[i])
        mc = (ia & ib).sum() / max(1, (ia | ib).sum())
        assert rotated_iou(a[i:i + 1], b[i:i + 1])[0] == pytest.approx(mc, abs=0.01)


def test_twelve_anchors():
    assert anchor_shapes().shape == (12, 3)
    g = GridConfig(x_min=-8, x_max=8, y_min=-4, y_max=4, voxel=1.0)
    an = make_anchors(g)
    assert an.shape == (4, 2, 12, 5)
    np.testing.assert_allclose(an[0, 0, 0, :2], [6.0, 2.0])  # row 0 = far front, col 0 = far left


def test_association_on_hand_placed_boxes():
    anchors = np.array([[0, 0, 4.5, 1.8, 0],  # 0: exactly box 0
                        [0.3, 0, 4.5, 1.8, 0],  # 1: IoU with box 0 ~ 0.875 -> box 0 as well
                        [0, 0, 4.5, 1.8, np.pi / 2],  # 2: crossing box 0, IoU ~ 0.17 -> background
                        [20, 0, 4.5, 1.8, 0],  # 3: nearest to box 1, no overlap
                        [22.5, 0, 4.5, 1.8, 0],  # 4: nearer to box 1 but already taken? no: free
                        [10, 10, 4.5, 1.8, 0]], float)  # 5: far from all -> background
    boxes = np.array([[0, 0, 4.5, 1.8, 0], [24.0, 0, 2.0, 1.0, 0]], float)
    idx, ignore = associate(anchors, boxes, np.array([True, True]))
    # box 1 (2 x 1 m at x = 24) overlaps anchor 4 with IoU 0.5 * 2 / (8.1 + 2 - 1) ... computed:
    iou4 = rotated_iou(anchors[4:5], boxes[1:2])[0]
    assert 0 < iou4 < 0.4  # so box 1 is not taken by threshold; it goes to its nearest anchor
    np.testing.assert_array_equal(idx, [0, 0, -1, -1, 1, -1])
    assert not ignore.any()


def test_every_box_gets_an_anchor_even_without_overlap_and_one_anchor_one_box():
    anchors = np.array([[0, 0, 4.5, 1.8, 0], [50, 0, 4.5, 1.8, 0]], float)
    boxes = np.array([[10, 0, 4.5, 1.8, 0], [11, 0, 4.5, 1.8, 0]], float)
    idx, _ = associate(anchors, boxes, np.array([True, True]))
    assert sorted(idx.tolist()) == [0, 1]  # both nearest to anchor 0; the second takes the next


def test_boxes_without_points_are_ignored_not_background():
    anchors = np.array([[0, 0, 4.5, 1.8, 0], [10, 0, 4.5, 1.8, 0]], float)
    boxes = np.array([[0, 0, 4.5, 1.8, 0]], float)
    idx, ignore = associate(anchors, boxes, np.array([False]))
    np.testing.assert_array_equal(idx, [-1, -1])
    np.testing.assert_array_equal(ignore, [True, False])


def test_encode_decode_round_trip_and_perfect_target_is_zero():
    a = np.array([[1.0, 2.0, 4.5, 1.8, 0.3]])
    b = np.array([[1.5, 1.0, 5.0, 2.0, -0.2]])
    np.testing.assert_allclose(decode(a, encode(a, b)), b, atol=1e-12)
    np.testing.assert_allclose(encode(a, a), [[0, 0, 0, 0, 0, 1]], atol=1e-12)
    # the paper's signs: l_x = (x_a - x_l) / w_a
    assert encode(a, b)[0, 0] == pytest.approx((1.0 - 1.5) / 4.5)


def test_targets_follow_the_box_over_time_and_mask_absent_steps():
    g = GridConfig(x_min=-16, x_max=16, y_min=-8, y_max=8, voxel=1.0)
    an = make_anchors(g)
    box = np.zeros((1, 3, 5))
    box[0, :, :] = [[2.0, 2.0, 4.5, 1.8, 0.0], [4.0, 2.0, 4.5, 1.8, 0.0], [6.0, 2.0, 4.5, 1.8, 0.0]]
    valid = np.array([[True, True, False]])
    tg = build_targets(an, box, valid, np.array([10]))
    pos = np.nonzero(tg.label == 1)[0]
    assert len(pos) >= 1
    flat = an.reshape(-1, 5)
    for i in pos:
        np.testing.assert_allclose(decode(flat[i][None], tg.reg[i, :2].astype(float)), box[0, :2],
                                   atol=1e-5)
    assert tg.reg_valid[pos].tolist() == [[True, True, False]] * len(pos)
