"""The compiled kernels of the training step's targets and negatives give the answers of the
vectorised numpy they replaced (kept as references): IoU for anchor association, the collision
violation, and the drivable-area test of the rule violations."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from nmp_sumo.geometry import boxes_overlap, hits_over_time
from nmp_sumo.model.anchors import iou_matrix, rotated_iou
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.vector import load_vector_map

NETS = Path(__file__).resolve().parents[1] / "sumo_nets"


def _boxes(rng, n, spread=6.0):
    return np.column_stack([rng.uniform(-spread, spread, (n, 2)), rng.uniform(0.5, 5.0, n),
                            rng.uniform(0.5, 2.5, n), rng.uniform(-np.pi, np.pi, n)])


def test_iou_matrix_is_rotated_iou_of_every_pair():
    rng = np.random.default_rng(0)
    a, b = _boxes(rng, 300), _boxes(rng, 12)
    got = iou_matrix(a, b)
    i, j = np.meshgrid(np.arange(300), np.arange(12), indexing="ij")
    want = rotated_iou(a[i.ravel()], b[j.ravel()]).reshape(300, 12)
    assert (want > 0).sum() > 300  # the case exercises overlaps, not only the circle pre-filter
    np.testing.assert_allclose(got, want, atol=1e-9)


def test_iou_matrix_hand_cases():
    unit = np.array([[0.0, 0.0, 2.0, 2.0, 0.0]])
    half = np.array([[1.0, 0.0, 2.0, 2.0, 0.0]])  # overlap 1 x 2 of union 6
    turned = np.array([[0.0, 0.0, 2.0, 2.0, np.pi / 2]])  # the same square
    far = np.array([[10.0, 0.0, 2.0, 2.0, 0.3]])
    got = iou_matrix(unit, np.concatenate([half, turned, far]))
    np.testing.assert_allclose(got, [[1 / 3, 1.0, 0.0]], atol=1e-12)
    assert iou_matrix(unit, np.zeros((0, 5))).shape == (1, 0)


@pytest.mark.parametrize("margin", [0.0, 0.3])
def test_hits_over_time_is_boxes_overlap_any(margin):
    rng = np.random.default_rng(1)
    n, t, k = 64, 7, 9
    ego = _boxes(rng, n * t, spread=5.0).reshape(n, t, 5)
    boxes = _boxes(rng, k * t, spread=5.0).reshape(k, t, 5)
    valid = rng.random((k, t)) < 0.7
    got = hits_over_time(ego, boxes, valid, margin)
    pair = boxes_overlap(ego[:, None], boxes[None], margin) & valid[None]  # (N, K, T)
    want = pair.any(1)
    assert want.sum() > 20 and (~want).sum() > 20
    np.testing.assert_array_equal(got, want)


def test_hits_over_time_touching_edges_do_not_count():
    ego = np.array([[[0.0, 0.0, 2.0, 2.0, 0.0]]])
    touching = np.array([[[2.0, 0.0, 2.0, 2.0, 0.0]]])  # shares the edge x = 1
    inside = np.array([[[1.9, 0.0, 2.0, 2.0, 0.0]]])
    assert not hits_over_time(ego, touching, np.ones((1, 1), bool))[0, 0]
    assert hits_over_time(ego, inside, np.ones((1, 1), bool))[0, 0]
    assert not hits_over_time(ego, inside, np.zeros((1, 1), bool))[0, 0]  # absent at t
    with pytest.raises(ValueError, match="margin"):
        hits_over_time(ego, inside, np.ones((1, 1), bool), margin=-0.1)


@pytest.mark.parametrize("net", ["grid_town/grid_town.net.xml", "roundabout/roundabout.net.xml"])
def test_points_on_drivable_kernel_is_the_numpy_rule(net):
    vm = load_vector_map(NETS / net)
    q = MapQueries(vm)
    rng = np.random.default_rng(2)
    lo, hi = vm.lane_pts.min(0) - 20, vm.lane_pts.max(0) + 20
    pts = rng.uniform(lo, hi, (20_000, 2))
    # and points right at lane centres and junction corners, where the two tests decide
    pts = np.concatenate([pts, vm.lane_pts, vm.junction_pts + rng.normal(0, 0.05, vm.junction_pts.shape)])
    got = q.points_on_drivable(pts)
    want = q.points_on_drivable_reference(pts)
    assert want.sum() > 500 and (~want).sum() > 500
    np.testing.assert_array_equal(got, want)
