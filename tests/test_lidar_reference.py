"""Exactness against the brute-force reference, Open3D's RaycastingScene (Embree)."""

import numpy as np
import pytest

from nmp_sumo.sensors.lidar.raycast import cast_ranges
from nmp_sumo.sensors.lidar.reference import ReferenceScene, agreement, box_mesh
from nmp_sumo.sensors.lidar.scenes import random_scene
from nmp_sumo.sensors.lidar.sensor import HDL64

# fewer rays than the real sensor to keep the test fast: 64 beams x 360 columns
CFG = HDL64.replace(num_azimuth=360, range_noise_std=0.0)


@pytest.mark.parametrize("num_boxes, seed, pose", [
    (1, 0, (0.0, 0.0, 0.0)),
    (30, 1, (1250.0, -830.0, 2.1)),  # far from the world origin: frames must stay exact
    (120, 2, (-40.0, 15.0, -0.7)),
    (300, 3, (0.0, 0.0, 0.0)),
])
def test_agrees_with_open3d_on_random_scenes(num_boxes, seed, pose):
    boxes, heights = random_scene(num_boxes, seed=seed, radius=100.0, ego_pose=pose,
                                  allow_overlap=num_boxes == 300)
    ours, _ = cast_ranges(boxes, heights, pose, CFG, exclude=0)
    ref = ReferenceScene(boxes, heights, pose, CFG, exclude=0).ranges()
    a = agreement(ours, ref, tol=0.01)
    assert a.hit_agreement >= 0.999
    assert a.agreement >= 0.999  # both miss, or both hit within 1 cm
    assert a.within_tol >= 0.999
    assert a.median_error < 1e-4
    assert np.isfinite(ours).sum() > 0.5 * ours.size  # the scene was not empty


def test_agrees_with_open3d_from_inside_a_box():
    # an actor overlapping the sensor: both answer with its far side
    boxes = np.array([[0.0, 0.0, 4.5, 1.8, 0.0], [0.5, 0.3, 6.0, 2.5, 0.4],
                      [15.0, 2.0, 4.5, 1.8, 1.0]])
    heights = np.array([1.5, 3.0, 1.6])
    ours, _ = cast_ranges(boxes, heights, (0.0, 0.0, 0.0), CFG, exclude=0)
    ref = ReferenceScene(boxes, heights, (0.0, 0.0, 0.0), CFG, exclude=0).ranges()
    # the far side is at most |centre| + half diagonal = 0.58 + 3.25 m away, / cos(24.8 deg)
    assert np.all(np.isfinite(ours)) and np.all(ours < 4.23)
    assert agreement(ours, ref).agreement >= 0.999


def test_agreement_metric_catches_a_1cm_bias_and_a_missed_box():
    ref = np.array([10.0, 20.0, np.inf, 5.0])
    assert agreement(ref, ref).agreement == 1.0
    a = agreement(ref + np.array([0.02, 0.0, 0.0, 0.0]), ref)
    assert a.agreement == 0.75 and a.hit_agreement == 1.0 and a.within_tol == pytest.approx(2 / 3)
    b = agreement(np.array([10.0, np.inf, np.inf, 5.0]), ref)
    assert b.hit_agreement == 0.75 and b.agreement == 0.75


def test_box_mesh_has_the_box_corners():
    v, t = box_mesh(np.array([[2.0, 1.0, 4.0, 2.0, 0.0]]), np.array([1.5]))
    assert v.shape == (8, 3) and t.shape == (12, 3)
    assert v.min(axis=0) == pytest.approx([0.0, 0.0, 0.0])
    assert v.max(axis=0) == pytest.approx([4.0, 2.0, 1.5])
