"""The sensor model: presets, ray geometry, and configs that make no sense."""

import math

import numpy as np
import pytest

from nmp_sumo.config import GridConfig
from nmp_sumo.sensors.lidar.sensor import HDL64, VLP32, LidarConfig


def test_hdl64_preset_matches_the_paper_vehicle():
    el = np.degrees(HDL64.elevations())
    assert el.shape == (64,)
    assert el[0] == pytest.approx(2.0) and el[-1] == pytest.approx(-24.8)
    assert np.diff(el) == pytest.approx(np.full(63, -26.8 / 63))
    assert HDL64.num_azimuth == 1800  # 0.2 deg
    assert HDL64.num_rays == 64 * 1800
    assert HDL64.max_range == 120.0 and HDL64.mount_height == 1.73
    assert VLP32.num_beams == 32 and np.degrees(VLP32.elevations())[0] == pytest.approx(15.0)


def test_rays_are_unit_and_column_zero_looks_forward():
    cfg = LidarConfig(num_beams=3, elevations_deg=(10.0, 0.0, -30.0), num_azimuth=4)
    d = cfg.ray_directions()
    assert d.shape == (4, 3, 3)
    assert np.linalg.norm(d, axis=-1) == pytest.approx(np.ones((4, 3)))
    assert d[0, 1] == pytest.approx([1.0, 0.0, 0.0])  # azimuth 0, elevation 0: +x
    assert d[1, 1] == pytest.approx([0.0, 1.0, 0.0], abs=1e-12)  # azimuth 90 deg: +y (left)
    assert d[0, 2] == pytest.approx([math.cos(math.radians(30)), 0.0, -0.5])
    assert cfg.azimuths() == pytest.approx([0.0, math.pi / 2, math.pi, 1.5 * math.pi])


def test_sensor_position_follows_the_mounting_offset_and_heading():
    cfg = LidarConfig(mount_x=1.0, mount_y=0.5)
    # ego facing north (+y): 1 m forward is +y, 0.5 m left is -x
    assert cfg.sensor_xy((10.0, 5.0, math.pi / 2)) == pytest.approx([9.5, 6.0])


@pytest.mark.parametrize("changes, field", [
    (dict(num_beams=0), "num_beams"),
    (dict(num_azimuth=0), "num_azimuth"),
    (dict(max_range=0.0), "max_range"),
    (dict(max_range=-5.0), "max_range"),
    (dict(elev_max_deg=-30.0, elev_min_deg=2.0), "elev_max_deg"),  # FOV upside down
    (dict(elev_max_deg=95.0), "elev_max_deg"),
    (dict(num_beams=2, elevations_deg=(1.0, 2.0)), "elevations_deg"),  # not decreasing
    (dict(num_beams=3, elevations_deg=(1.0, 0.0)), "elevations_deg"),  # wrong length
    (dict(mount_height=0.0), "mount_height"),
    (dict(range_noise_std=-0.1), "range_noise_std"),
    (dict(dropout=1.0), "dropout"),
])
def test_bad_sensor_config_names_the_field(changes, field):
    with pytest.raises(ValueError, match=f"^{field}:"):
        LidarConfig(**changes)


def test_voxel_larger_than_the_grid_names_the_field():
    with pytest.raises(ValueError, match="^voxel:"):
        GridConfig(x_min=-1.0, x_max=1.0, y_min=-1.0, y_max=1.0, voxel=4.0)
