"""The sensor model: a spinning multi-beam LiDAR mounted on the ego.

Frames.  The *sensor frame* has its origin at the LiDAR's optical centre, +x forward, +y left,
+z up, axes parallel to the ego frame (the sensor is mounted level, facing forward).  It sits
``(mount_x, mount_y)`` from the ego box centre (ego frame) and ``mount_height`` above the ground,
so the ground is the plane ``z = -mount_height`` of the sensor frame.

Rays.  A sweep is ``num_azimuth`` columns x ``num_beams`` beams.  Column ``j`` looks along the
azimuth ``2*pi*j / num_azimuth`` [rad], counter-clockwise from +x (column 0 straight ahead);
beam ``i`` has elevation ``elevations()[i]`` [rad], beam 0 the highest.  The whole sweep is taken
at one instant (no rolling shutter).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np


def _check(cond: bool, name: str, msg: str) -> None:
    if not cond:
        raise ValueError(f"{name}: {msg}")


@dataclass(frozen=True)
class LidarConfig:
    """A spinning LiDAR.  Defaults are the 64-beam sensor of the paper's vehicle (HDL-64-like)."""

    num_beams: int = 64  # vertical channels
    elev_max_deg: float = 2.0  # [deg] elevation of the top beam (uniform spacing)
    elev_min_deg: float = -24.8  # [deg] elevation of the bottom beam
    # [deg] explicit beam elevations, top first; when non-empty it overrides elev_max/min_deg and
    # must have num_beams strictly decreasing entries.
    elevations_deg: tuple[float, ...] = ()
    num_azimuth: int = 1800  # columns per revolution (1800 = 0.2 deg)
    max_range: float = 120.0  # [m] returns beyond this range are lost
    mount_x: float = 0.0  # [m] sensor ahead of the ego box centre (ego frame)
    mount_y: float = 0.0  # [m] sensor left of the ego box centre
    mount_height: float = 1.73  # [m] sensor above the ground
    range_noise_std: float = 0.0  # [m] Gaussian noise added to each return's range
    dropout: float = 0.0  # probability that a return is lost, independently per ray

    def __post_init__(self) -> None:
        _check(isinstance(self.num_beams, int) and self.num_beams >= 1, "num_beams",
               f"must be an int >= 1, got {self.num_beams!r}")
        _check(isinstance(self.num_azimuth, int) and self.num_azimuth >= 1, "num_azimuth",
               f"must be an int >= 1, got {self.num_azimuth!r}")
        if self.elevations_deg:
            e = np.asarray(self.elevations_deg, dtype=np.float64)
            _check(len(e) == self.num_beams, "elevations_deg",
                   f"has {len(e)} entries, num_beams is {self.num_beams}")
            _check(bool(np.all(np.isfinite(e))), "elevations_deg", "must be finite")
            _check(bool(np.all(np.diff(e) < 0)), "elevations_deg",
                   "must be strictly decreasing (top beam first)")
            _check(bool(np.all(np.abs(e) < 90.0)), "elevations_deg", "must lie in (-90, 90) deg")
        else:
            _check(-90.0 < self.elev_max_deg < 90.0, "elev_max_deg",
                   f"must lie in (-90, 90) deg, got {self.elev_max_deg}")
            _check(-90.0 < self.elev_min_deg < 90.0, "elev_min_deg",
                   f"must lie in (-90, 90) deg, got {self.elev_min_deg}")
            if self.num_beams > 1:
                _check(self.elev_max_deg > self.elev_min_deg, "elev_max_deg",
                       f"field of view upside down: elev_max_deg {self.elev_max_deg} <= "
                       f"elev_min_deg {self.elev_min_deg}")
        _check(np.isfinite(self.max_range) and self.max_range > 0, "max_range",
               f"must be > 0 [m], got {self.max_range}")
        _check(np.isfinite(self.mount_height) and self.mount_height > 0, "mount_height",
               f"must be > 0 [m] (the sensor is above the ground), got {self.mount_height}")
        _check(np.isfinite(self.mount_x), "mount_x", "must be finite")
        _check(np.isfinite(self.mount_y), "mount_y", "must be finite")
        _check(np.isfinite(self.range_noise_std) and self.range_noise_std >= 0, "range_noise_std",
               f"must be >= 0 [m], got {self.range_noise_std}")
        _check(0.0 <= self.dropout < 1.0, "dropout", f"must lie in [0, 1), got {self.dropout}")

    @property
    def num_rays(self) -> int:
        """Rays per sweep."""
        return self.num_beams * self.num_azimuth

    def elevations(self) -> np.ndarray:
        """``(num_beams,)`` beam elevations [rad], top beam first."""
        if self.elevations_deg:
            return np.radians(np.asarray(self.elevations_deg, dtype=np.float64))
        if self.num_beams == 1:
            return np.radians(np.array([self.elev_max_deg], dtype=np.float64))
        return np.radians(np.linspace(self.elev_max_deg, self.elev_min_deg, self.num_beams))

    def azimuths(self) -> np.ndarray:
        """``(num_azimuth,)`` column azimuths [rad] in ``[0, 2*pi)``, CCW from +x."""
        return np.arange(self.num_azimuth, dtype=np.float64) * (2.0 * np.pi / self.num_azimuth)

    def ray_directions(self) -> np.ndarray:
        """``(num_azimuth, num_beams, 3)`` unit ray directions in the sensor frame."""
        az = self.azimuths()[:, None]
        el = self.elevations()[None, :]
        return np.stack(np.broadcast_arrays(np.cos(el) * np.cos(az), np.cos(el) * np.sin(az),
                                            np.sin(el)), axis=-1)

    def sensor_xy(self, ego_pose) -> np.ndarray:
        """World ``(2,)`` sensor position [m] for the ego box-centre pose ``(x, y, heading)``."""
        x, y, h = (float(v) for v in ego_pose)
        c, s = np.cos(h), np.sin(h)
        return np.array([x + c * self.mount_x - s * self.mount_y,
                         y + s * self.mount_x + c * self.mount_y])

    def replace(self, **changes) -> "LidarConfig":
        """A copy with ``changes`` applied (and checked)."""
        return dataclasses.replace(self, **changes)


# The paper's vehicle (HDL-64E-like): 64 beams over +2 .. -24.8 deg, 0.2 deg azimuth, 120 m,
# roof-mounted 1.73 m above the road (the KITTI rig's height), ~2 cm range accuracy.
HDL64 = LidarConfig(num_beams=64, elev_max_deg=2.0, elev_min_deg=-24.8, num_azimuth=1800,
                    max_range=120.0, mount_height=1.73, range_noise_std=0.02, dropout=0.0)

# A 32-beam sensor (VLP-32C-like, uniform spacing): +15 .. -25 deg, 0.2 deg, 100 m.
VLP32 = LidarConfig(num_beams=32, elev_max_deg=15.0, elev_min_deg=-25.0, num_azimuth=1800,
                    max_range=100.0, mount_height=1.73, range_noise_std=0.03, dropout=0.0)
