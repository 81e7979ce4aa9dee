"""Open-loop metrics against hand-computed cases (Tables 1, 3 and 4)."""

import numpy as np
import pytest
import torch

from nmp_sumo.model.anchors import build_targets, make_anchors
from nmp_sumo.config import get_preset
from nmp_sumo.evaluation.detection import DetectionAccumulator
from nmp_sumo.model.decode import decode_detections, nms
from nmp_sumo.evaluation.forecasting import ForecastAccumulator, centre_errors
from nmp_sumo.evaluation.planning_metrics import PlanningAccumulator, ego_footprints, plan_headings
from nmp_sumo.geometry import box_corners
from nmp_sumo.model.network import NMPOutput

TIMES = tuple(0.5 * i for i in range(7))
EGO = (4.5, 1.8)


def straight(speed: float, y: float = 0.0) -> np.ndarray:
    return np.stack([speed * np.asarray(TIMES), np.full(7, y)], -1)


def parked(x: float, y: float = 0.0, n: int = 7) -> tuple[np.ndarray, np.ndarray]:
    boxes = np.tile(np.array([x, y, 4.5, 1.8, 0.0]), (1, n, 1))
    return boxes, np.ones((1, n), bool)


# --- Table 3 ----------------------------------------------------------------------------------

def test_collision_counts_from_the_step_it_drives_through_a_box_on():
    acc = PlanningAccumulator(TIMES)
    boxes, valid = parked(15.0)  # the plan's centre is at x = 15 at t = 1.5 s (10 m/s)
    acc.add(straight(10.0), straight(10.0), boxes, valid, EGO)
    col = acc.result()["collision"]
    # at 1.0 s the ego (front 12.25 m) has not reached the box (rear 12.75 m); at 2.0 s it is past
    # it (rear 17.75 > front 17.25) -- the rate is "up to t", so it stays
    assert col == {0.5: 0.0, 1.0: 0.0, 1.5: 100.0, 2.0: 100.0, 2.5: 100.0, 3.0: 100.0}
    acc.add(straight(10.0, y=5.0), straight(10.0), boxes, valid, EGO)  # one lane over: clear
    assert acc.result()["collision"][1.5] == 50.0 and acc.result()["collision"][1.0] == 0.0


def test_absent_boxes_and_step_zero_do_not_collide():
    acc = PlanningAccumulator(TIMES)
    boxes, valid = parked(15.0)
    valid[0, 3] = False  # the vehicle is not there at 1.5 s
    acc.add(straight(10.0), straight(10.0), boxes, valid, EGO)
    boxes0, valid0 = parked(0.0)  # overlapping the ego's recorded pose only at t = 0
    valid0[0, 1:] = False
    acc.add(straight(10.0), straight(10.0), boxes0, valid0, EGO)
    assert all(v == 0.0 for v in acc.result()["collision"].values())


def test_l2_to_the_demonstration():
    acc = PlanningAccumulator(TIMES)
    acc.add(straight(8.0), straight(10.0), np.zeros((0, 7, 5)), np.zeros((0, 7), bool), EGO)
    acc.add(straight(10.0), straight(10.0), np.zeros((0, 7, 5)), np.zeros((0, 7), bool), EGO)
    assert acc.result()["l2"] == pytest.approx({1.0: 1.0, 2.0: 2.0, 3.0: 3.0})  # (2+0)/2, ...


def _yellow_at_y2(fp: np.ndarray) -> np.ndarray:
    """A hand-made solid yellow line along y = 2 m: touched when a corner reaches it."""
    return box_corners(fp)[:, :, 1].max(1) >= 2.0 - 1e-9


def test_lane_violation_hugging_is_none_touching_is_one():
    acc = PlanningAccumulator(TIMES)
    hug = straight(10.0, y=2.0 - 0.9 - 0.05)  # left edge 5 cm short of the line
    acc.add(hug, hug, np.zeros((0, 7, 5)), np.zeros((0, 7), bool), EGO, _yellow_at_y2)
    assert acc.result()["lane"] == {1.0: 0.0, 2.0: 0.0, 3.0: 0.0}
    touch = straight(10.0, y=2.0 - 0.9)  # left edge on the line
    acc.add(touch, touch, np.zeros((0, 7, 5)), np.zeros((0, 7), bool), EGO, _yellow_at_y2)
    assert acc.result()["lane"] == {1.0: 50.0, 2.0: 50.0, 3.0: 50.0}


def test_headings_follow_the_motion_and_hold_when_stopped():
    xy = np.array([[0, 0], [1, 1], [1, 1], [1, 3]], float)
    np.testing.assert_allclose(plan_headings(xy), [0, np.pi / 4, np.pi / 4, np.pi / 2])
    assert ego_footprints(xy, EGO)[1].tolist() == [1, 1, 4.5, 1.8, pytest.approx(np.pi / 4)]


def test_empty_split_gives_none_not_nan():
    res = PlanningAccumulator(TIMES).result()
    assert all(v is None for group in res.values() for v in group.values())


# --- Table 4 ----------------------------------------------------------------------------------

def _gt(*xs, points=None):
    boxes = np.stack([np.tile([x, 0.0, 4.0, 2.0, 0.0], (7, 1)) for x in xs])
    pts = np.full(len(xs), 50) if points is None else np.asarray(points)
    return boxes, np.ones((len(xs), 7), bool), pts


def test_map_of_perfect_detections_is_100_at_every_iou():
    acc = DetectionAccumulator()
    for xs in ((0.0, 10.0), (5.0,)):
        b, v, p = _gt(*xs)
        acc.add(b[:, 0], np.linspace(0.9, 0.8, len(xs)), b, v, p)
    assert acc.mean_ap() == {0.5: 100.0, 0.6: 100.0, 0.7: 100.0, 0.8: 100.0, 0.9: 100.0}


def test_map_of_shifted_detections_falls_as_computed_by_hand():
    b, v, p = _gt(0.0, 20.0)
    shifted = b[:, 0].copy()
    shifted[1, 0] += 1.0  # 4 x 2 box moved 1 m along its length: IoU = 3/5 = 0.6
    acc = DetectionAccumulator()
    acc.add(shifted, np.array([0.9, 0.8]), b, v, p)  # the good one first
    ap = acc.mean_ap((0.5, 0.7, 0.9))
    # 0.5: two TPs -> 100; 0.7: TP (P=1 at R=1/2) then FP -> 50
    assert ap == pytest.approx({0.5: 100.0, 0.7: 50.0, 0.9: 50.0})
    acc = DetectionAccumulator()
    acc.add(shifted, np.array([0.8, 0.9]), b, v, p)  # the shifted one ranked first
    # 0.7: FP then TP: precision 1/2 at recall 1/2 -> 25
    assert acc.mean_ap((0.7,)) == pytest.approx({0.7: 25.0})


def test_vehicles_without_points_and_their_detections_are_ignored():
    b, v, p = _gt(0.0, 20.0, points=[30, 0])
    acc = DetectionAccumulator()
    acc.add(b[:, 0], np.array([0.7, 0.9]), b, v, p)  # the best-scored is on the pointless one
    assert acc.mean_ap((0.5,)) == {0.5: 100.0}
    b1, v1, p1 = _gt(0.0)
    acc.add(np.zeros((0, 5)), np.zeros(0), b1, v1, p1)  # a missed vehicle elsewhere
    assert acc.mean_ap((0.5,)) == pytest.approx({0.5: 50.0})  # recall 1/2 at precision 1


def test_no_vehicles_gives_none():
    acc = DetectionAccumulator()
    acc.add(np.zeros((0, 5)), np.zeros(0), np.zeros((0, 7, 5)), np.zeros((0, 7), bool),
            np.zeros(0, int))
    assert acc.mean_ap((0.5,)) == {0.5: None}


def test_nms_keeps_the_best_of_overlapping_boxes():
    boxes = np.array([[0, 0, 4, 2, 0], [0.5, 0, 4, 2, 0], [10, 0, 4, 2, 0]], float)
    assert nms(boxes, np.array([0.5, 0.9, 0.7]), 0.1).tolist() == [1, 2]


def test_decoding_the_targets_of_planted_boxes_gives_them_back():
    tiny = get_preset("tiny")
    anchors = make_anchors(tiny.grid)
    h, w, a, _ = anchors.shape
    gt = np.zeros((2, 7, 5))
    gt[0, :] = [4.0, 2.0, 4.5, 1.8, 0.3]
    gt[1, :] = [-6.0, -3.0, 5.0, 2.0, -1.2]
    gt[1, :, 0] += np.arange(7)  # it moves 2 m/s forward
    valid, pts = np.ones((2, 7), bool), np.array([40, 40])
    tg = build_targets(anchors, gt, valid, pts)
    logits = np.where(tg.label == 1, 8.0, -8.0).reshape(h, w, a).transpose(2, 0, 1)
    reg = tg.reg.reshape(h, w, a, 7, 6).transpose(2, 3, 4, 0, 1)
    out = NMPOutput(torch.tensor(logits[None], dtype=torch.float32),
                    torch.tensor(reg[None], dtype=torch.float32), torch.zeros(1, 7, tiny.grid.H, tiny.grid.W))
    det, = decode_detections(out, tiny.grid)
    assert len(det) == 2
    order = np.argsort(det.boxes[:, 0, 0])[::-1]
    np.testing.assert_allclose(det.boxes[order][..., :4], gt[..., :4], atol=1e-4)
    acc = DetectionAccumulator()
    acc.add(det.boxes[:, 0], det.scores, gt, valid, pts)
    assert acc.mean_ap() == pytest.approx({t: 100.0 for t in (0.5, 0.6, 0.7, 0.8, 0.9)})


# --- Table 1 ----------------------------------------------------------------------------------

def test_lateral_offset_has_zero_along_error():
    h = np.radians(30)
    gt = np.zeros((1, 7, 5))
    gt[0, :, 0] = np.cos(h) * np.arange(7)
    gt[0, :, 1] = np.sin(h) * np.arange(7)
    gt[0, :, 2:] = [4.5, 1.8, h]
    n = np.array([-np.sin(h), np.cos(h)])
    det = gt.copy()
    det[0, 1:, :2] += 0.5 * n  # exact at t = 0 (matched), 0.5 m to the left afterwards
    acc = ForecastAccumulator(7)
    assert acc.add(det, np.array([0.9]), gt, np.ones((1, 7), bool), np.array([10])) == 1
    res = acc.result(TIMES)
    assert res["along"] == pytest.approx({0.0: 0.0, 1.0: 0.0, 2.0: 0.0, 3.0: 0.0}, abs=1e-12)
    assert res["across"] == pytest.approx({0.0: 0.0, 1.0: 0.5, 2.0: 0.5, 3.0: 0.5})
    assert res["l2"][3.0] == pytest.approx(0.5)
    assert res["l1"][3.0] == pytest.approx(0.5 * (np.sin(h) + np.cos(h)))
    e = centre_errors(np.array([[3.0, 0.0]]), np.array([[0.0, 0.0, 4, 2, 0.0]]))  # pure along
    assert (e["along"][0], e["across"][0]) == (3.0, 0.0)


def test_forecast_ignores_unmatched_and_reports_none_without_pairs():
    b, v, p = _gt(0.0)
    far = b.copy()
    far[..., 0] += 30.0
    acc = ForecastAccumulator(7)
    assert acc.add(far, np.array([0.9]), b, v, p) == 0
    assert acc.add(b, np.array([0.2]), b, v, p) == 0  # under the score threshold
    assert all(x is None for x in acc.result(TIMES)["l2"].values())


def test_operating_point_is_the_threshold_of_highest_f1_by_hand():
    """3 vehicles; detections by score: TP 0.9, FP 0.8, TP 0.6, FP 0.4, FP 0.3.  F1 after each:
    2/4, 2/5, 4/6, 4/7, 4/8 -> keep p >= 0.6: precision 2/3, recall 2/3."""
    b, v, p = _gt(0.0, 20.0, 40.0)
    far = np.array([[0, 30.0, 4, 2, 0], [0, -30.0, 4, 2, 0], [0, 60.0, 4, 2, 0]])
    det = np.concatenate([b[:1, 0], far[:1], b[1:2, 0], far[1:]])
    acc = DetectionAccumulator()
    acc.add(det, np.array([0.9, 0.8, 0.6, 0.4, 0.3]), b, v, p)
    op = acc.operating_point(0.5)
    assert op == pytest.approx({"threshold": 0.6, "precision": 2 / 3, "recall": 2 / 3, "f1": 2 / 3})
    empty = DetectionAccumulator()
    empty.add(np.zeros((0, 5)), np.zeros(0), b, v, p)
    assert empty.operating_point(0.5) is None


def test_cost_contrast_is_the_cost_in_the_other_boxes_minus_on_the_free_road():
    from nmp_sumo.config import get_preset
    from nmp_sumo.evaluation.openloop import CostContrast

    g = get_preset("cpu").grid
    times = (0.0, 0.5, 1.0)
    road = np.zeros((g.H, g.W), bool)
    road[:, g.W // 2 - 10:g.W // 2 + 10] = True  # an 8 m wide road along x
    box = np.array([[10.0, 0.0, 4.5, 1.8, 0.0]] * 3)  # one car 10 m ahead at every time
    cost = np.zeros((3, g.H, g.W), np.float32)
    cost[:] = -5.0  # the road
    r0, r1 = int((g.x_max - 12.25) / g.voxel), int((g.x_max - 7.75) / g.voxel)
    c0, c1 = int((g.y_max - 0.9) / g.voxel), int((g.y_max + 0.9) / g.voxel)
    cost[1, r0:r1, c0:c1] = 20.0  # expensive where the car is at 0.5 s, not at 1.0 s
    cc = CostContrast(times)
    cc.add(cost, box[None], np.ones((1, 3), bool), road, g)
    cc.add(cost, np.zeros((0, 3, 5)), np.zeros((0, 3), bool), road, g)  # no car: nothing to say
    res = cc.result()
    assert res[0.5][2] == 1 and res[0.5][1] == 1.0 and res[0.5][0] > 15.0
    assert res[1.0] == (0.0, 0.0, 1)
    assert 0.0 not in res  # t = 0 is where every trajectory is at the ego


def test_orientation_matches_by_centre_distance_and_bins_by_heading():
    from nmp_sumo.evaluation.detection import OrientationAccumulator

    def gt(*boxes):
        b = np.array(boxes, np.float64)[:, None, :].repeat(2, 1)  # (K, T=2, 5)
        return b, np.ones((len(b), 2), bool)

    acc = OrientationAccumulator(score_threshold=0.3)
    d20 = np.radians(20.0)
    # a car at 20 deg found parallel to the ego 1 m off; a crossing car found at 92 deg; one
    # car at 3 deg whose only detection is 3 m away (missed); a car at 50 deg seen only below
    # the threshold (missed); a car at 170 deg found at -10 deg (the same footprint: error 0)
    boxes, valid = gt([10, 0, 4.5, 1.8, d20], [0, 10, 4.5, 1.8, np.pi / 2], [-10, 0, 4.5, 1.8, np.radians(3)],
                      [20, 5, 4.5, 1.8, np.radians(50)], [0, -10, 4.5, 1.8, np.radians(170)])
    dets = np.array([[11, 0, 4.5, 1.8, 0.0], [0, 10.5, 4.5, 1.8, np.radians(92)], [-13, 0, 4.5, 1.8, 0.0],
                     [20, 5, 4.5, 1.8, np.radians(50)], [0, -10, 4.5, 1.8, np.radians(-10)]])
    scores = np.array([0.9, 0.8, 0.7, 0.2, 0.6])
    assert acc.add(dets, scores, boxes, valid, np.array([10, 10, 10, 10, 10])) == 3
    res = {(b["lo"], b["hi"]): b for b in acc.result()}
    assert res[(15.0, 35.0)]["vehicles"] == 1 and res[(15.0, 35.0)]["median_error"] == pytest.approx(20.0)
    assert res[(60.0, 90.0)]["matched"] == 1.0 and res[(60.0, 90.0)]["median_error"] == pytest.approx(2.0)
    assert res[(0.0, 5.0)]["vehicles"] == 1 and res[(0.0, 5.0)]["matched"] == 0.0
    assert res[(0.0, 5.0)]["median_error"] is None
    assert res[(35.0, 60.0)]["matched"] == 0.0
    assert res[(5.0, 15.0)]["vehicles"] == 1 and res[(5.0, 15.0)]["median_error"] == pytest.approx(0.0, abs=1e-9)


def test_orientation_takes_each_vehicle_once_by_score_and_skips_vehicles_without_points():
    from nmp_sumo.evaluation.detection import OrientationAccumulator

    acc = OrientationAccumulator(score_threshold=0.1)
    boxes = np.array([[[0, 5, 4.5, 1.8, 0.0]], [[0, -5, 4.5, 1.8, 0.3]]], np.float64)
    valid = np.ones((2, 1), bool)
    # two detections on the first car: the better-scored one (10 deg off) is its match, the other
    # (exact) finds no free vehicle within 2 m; the second car has no LiDAR point: not counted
    dets = np.array([[0.5, 5, 4.5, 1.8, np.radians(10)], [0, 5, 4.5, 1.8, 0.0], [0, -5, 4.5, 1.8, 0.3]])
    assert acc.add(dets, np.array([0.9, 0.5, 0.9]), boxes, valid, np.array([3, 0])) == 1
    res = acc.result()
    assert sum(b["vehicles"] for b in res) == 1
    assert res[0]["median_error"] == pytest.approx(10.0)


def test_vehicles_ahead_are_banded_by_distance_in_the_ego_corridor():
    from nmp_sumo.evaluation.detection import OrientationAccumulator

    acc = OrientationAccumulator(score_threshold=0.3)
    # ahead in the corridor: 5 m (found), 15 m (found only below the threshold), 15 m 2 m to the
    # side (found 1.5 m off), 25 m (missed); 12 m ahead 4 m to the side and 10 m behind: elsewhere
    # (the first found, the second not); a car without a LiDAR point is not counted
    gt = np.array([[5, 0.5], [15, -1], [15, 2], [25, 0], [12, 4], [-10, 0], [8, 0]], np.float64)
    boxes = np.zeros((len(gt), 1, 5))
    boxes[:, 0, :2], boxes[:, 0, 2:4] = gt, (4.5, 1.8)
    dets = np.array([[5, 0.5, 4.5, 1.8, 0], [15, -1, 4.5, 1.8, 0], [16.5, 2, 4.5, 1.8, 0],
                     [12, 4, 4.5, 1.8, 0]], np.float64)
    acc.add(dets, np.array([0.9, 0.2, 0.6, 0.5]), boxes, np.ones((len(gt), 1), bool),
            np.array([50, 50, 50, 20, 20, 5, 0]))
    res = acc.ahead_result()
    assert [(b["lo"], b["hi"], b["vehicles"]) for b in res] == [
        (0.0, 10.0, 1), (10.0, 20.0, 2), (20.0, 30.0, 1), (None, None, 2)]
    assert [b["matched"] for b in res] == [1.0, 0.5, 0.0, 0.5]
    assert OrientationAccumulator().ahead_result()[0] == {"lo": 0.0, "hi": 10.0, "vehicles": 0, "matched": None}


def test_compiled_nms_equals_greedy_nms_over_the_rotated_iou_matrix():
    """nms (compiled polygon clipping) keeps exactly what the greedy loop over iou_matrix keeps."""
    from nmp_sumo.model.anchors import iou_matrix

    def reference(boxes, scores, iou):
        order = np.argsort(-scores, kind="stable")
        ious = iou_matrix(boxes[order], boxes[order])
        removed, keep = np.zeros(len(order), bool), []
        for i in range(len(order)):
            if not removed[i]:
                keep.append(order[i])
                removed |= ious[i] > iou
        return keep

    rng = np.random.default_rng(3)
    for _ in range(60):
        n = int(rng.integers(1, 60))
        b = np.c_[rng.uniform(-15, 15, (n, 2)), rng.uniform(3, 6, (n, 1)), rng.uniform(1.5, 2.2, (n, 1)),
                  rng.uniform(-np.pi, np.pi, n)]
        b = np.concatenate([b, b + rng.normal(0, 0.4, b.shape), b[: n // 2]])  # near and exact duplicates
        s = rng.uniform(0, 1, len(b))
        for thr in (0.1, 0.5, 1.0):
            assert nms(b, s, thr).tolist() == reference(b, s, thr)
