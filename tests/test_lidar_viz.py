"""The BEV picture of a sweep and its atomic PNG writer."""

import os

import cv2
import numpy as np

from nmp_sumo.config import GridConfig
from nmp_sumo.sensors.lidar.viz import COLOUR_EGO, draw_sweep_bev, save_png

# 8 x 4 m at 0.5 m per pixel -> a 16 x 8 picture
GRID = GridConfig(x_min=-4.0, x_max=4.0, y_min=-2.0, y_max=2.0, z_min=-2.0, z_max=2.0,
                  voxel=1.0, z_voxel=1.0)


def test_points_land_on_their_pixel_coloured_by_height():
    pts = np.array([[3.2, 1.7, 2.0],  # u = (2 - 1.7) / 0.5 -> 0, v = (4 - 3.2) / 0.5 -> 1: high
                    [3.2, -1.7, -2.0]])  # u -> 7, v -> 1: low
    img = draw_sweep_bev(pts, np.zeros((0, 5)), GRID, pixel_size=0.5, ego_size=(1.0, 1.0))
    assert img.shape == (16, 8, 3) and img.dtype == np.uint8
    high, low = img[1, 0].astype(int), img[1, 7].astype(int)
    assert high[2] > 100 and high[0] == 0  # red (BGR)
    assert low[0] > 100 and low[2] == 0  # blue
    assert img[8, 4].tolist() == list(COLOUR_EGO)  # the ego at the origin: row 8, column 4
    assert img[0].sum() == 0  # nothing drawn on the first row


def test_boxes_are_green_with_points_and_red_without():
    box = np.array([[-2.5, 0.0, 2.0, 3.0, 0.0]])
    seen = draw_sweep_bev(np.zeros((0, 3)), box, GRID, point_counts=np.array([5]),
                          pixel_size=0.5, ego_size=None).astype(int)
    unseen = draw_sweep_bev(np.zeros((0, 3)), box, GRID, point_counts=np.array([0]),
                            pixel_size=0.5, ego_size=None).astype(int)
    green = (seen[..., 1] > seen[..., 2] + 50).sum()
    red = (unseen[..., 2] > unseen[..., 1] + 50).sum()
    assert green > 10 and red > 10
    assert (seen[..., 2] > seen[..., 1] + 50).sum() == 0
    # the outline sits in rows (4 + 1.5) / 0.5 = 11 .. (4 + 3.5) / 0.5 = 15
    assert seen[:10].sum() == 0


def test_save_png_round_trips_and_leaves_no_temporary_file(tmp_path):
    img = np.zeros((5, 7, 3), np.uint8)
    img[2, 3] = (1, 2, 3)
    path = tmp_path / "sweep.png"
    save_png(path, img)
    assert os.listdir(tmp_path) == ["sweep.png"]
    assert np.array_equal(cv2.imread(str(path)), img)
