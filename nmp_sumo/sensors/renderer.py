"""The model's input, rendered the same way at training time and in closed loop.

:class:`InputRenderer` keeps, for each vehicle that serves as an ego, the last T' LiDAR sweeps
(cast from the world state with :func:`nmp_sumo.sensors.lidar.raycast.cast_world_state`) and draws the
map raster (:class:`nmp_sumo.sensors.hdmap.raster.MapRasterizer`) with that frame's signals and the
ego's route.  :meth:`InputRenderer.inputs` returns the ``(Z*T' + M, H, W)`` uint8 tensor in the
layout of :mod:`nmp_sumo.dataset.sample`: LiDAR sweep-major with sweep 0 the *current* one, then the M
map channels (occupancy 0/1, map channels 0..255).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from nmp_sumo.config import Preset
from nmp_sumo.sensors.hdmap.channels import NUM_CHANNELS
from nmp_sumo.sensors.hdmap.queries import MapQueries
from nmp_sumo.sensors.hdmap.raster import MapRasterizer
from nmp_sumo.sensors.hdmap.vector import VectorMap, load_vector_map
from nmp_sumo.sensors.lidar.raycast import Sweep, cast_sweep
from nmp_sumo.sensors.lidar.sensor import HDL64, LidarConfig
from nmp_sumo.sensors.lidar.sweeps import SweepBuffer
from nmp_sumo.sim.state import WorldState

MAP_CHANNELS = NUM_CHANNELS


def map_channel(inputs: np.ndarray, index: int) -> np.ndarray:
    """The ``(H, W)`` map channel ``index`` (:mod:`nmp_sumo.sensors.hdmap.channels`) of a model
    input ``(Z*T' + M, H, W)``: the map's M channels are the last ones."""
    a = np.asarray(inputs)
    return a[a.shape[0] - MAP_CHANNELS + index]


def lidar_for_preset(preset: Preset) -> LidarConfig:
    """The sensor each preset is rendered with.

    ``paper``: the HDL-64-like sensor at 0.2 deg (1800 columns), as on the paper's vehicle.
    ``cpu``: the same field of view with 32 beams at 0.4 deg (900 columns) and 70 m range — its
    0.4 m x 0.6 m voxels cannot resolve finer steps inside the 49 m grid, and a quarter of the
    rays keeps dataset generation and the closed loop fast on a CPU.  ``tiny``: 32 beams x 360
    columns, 40 m, for tests.
    """
    if preset.name == "paper":
        return HDL64
    if preset.name == "tiny":
        return HDL64.replace(num_beams=32, num_azimuth=360, max_range=40.0)
    return HDL64.replace(num_beams=32, num_azimuth=900, max_range=70.0)


@dataclass
class _EgoSensor:
    buffer: SweepBuffer
    last_step: int = -1


class InputRenderer:
    """LiDAR sweeps + map raster -> the model input, for any number of egos of one net."""

    def __init__(self, preset: Preset, net: Path | str | VectorMap, lidar: LidarConfig | None = None,
                 seed: int = 0) -> None:
        self.preset = preset
        self.grid = preset.grid
        self.num_sweeps = preset.time.num_sweeps
        self.lidar = lidar or lidar_for_preset(preset)
        self.vm = net if isinstance(net, VectorMap) else load_vector_map(net)
        self.raster = MapRasterizer(self.vm, self.grid)
        self._queries: MapQueries | None = None
        self.seed = int(seed)
        self._egos: dict[str, _EgoSensor] = {}

    @property
    def queries(self) -> MapQueries:
        if self._queries is None:
            self._queries = MapQueries(self.vm)
        return self._queries

    @property
    def channels(self) -> int:
        return self.grid.Z * self.num_sweeps + MAP_CHANNELS

    def reset(self) -> None:
        """Forget every ego's sweeps (a new episode)."""
        self._egos.clear()

    def sweep(self, world: WorldState, ego_index: int) -> Sweep:
        """Cast this step's sweep from actor ``ego_index`` and remember it for that ego.

        The noise seed is derived from (renderer seed, step, ego id), so a re-rendered frame
        gives the same bytes.
        """
        a = world.actors
        vid = str(a.ids[ego_index])
        pose = (float(a.x[ego_index]), float(a.y[ego_index]), float(a.heading[ego_index]))
        seed = int(np.random.SeedSequence([self.seed, world.step, _stable_hash(vid)]).generate_state(1)[0])
        sw = cast_sweep(a.boxes(), np.asarray(a.height, dtype=np.float64), pose, self.lidar, seed,
                        exclude=ego_index)
        es = self._egos.get(vid)
        if es is None:
            es = self._egos[vid] = _EgoSensor(SweepBuffer(self.num_sweeps, self.lidar))
        es.buffer.push(sw.points, pose)
        es.last_step = world.step
        return sw

    def lidar_occupancy(self, ego_id: str) -> np.ndarray:
        """``(T'*Z, H, W)`` uint8, sweep 0 = the newest (sample layout)."""
        g = self.grid
        es = self._egos.get(ego_id)
        if es is None:
            return np.zeros((self.num_sweeps * g.Z, g.H, g.W), np.uint8)
        occ = es.buffer.occupancy(g)  # oldest first
        return np.ascontiguousarray(occ.reshape(self.num_sweeps, g.Z, g.H, g.W)[::-1]
                                    .reshape(self.num_sweeps * g.Z, g.H, g.W))

    def map_raster(self, world: WorldState, ego_index: int, route_edges: Sequence[str] | None) -> np.ndarray:
        a = world.actors
        return self.raster.render((float(a.x[ego_index]), float(a.y[ego_index])),
                                  float(a.heading[ego_index]), world.signals, None,
                                  list(route_edges) if route_edges else None)

    def inputs(self, world: WorldState, ego_index: int, route_edges: Sequence[str] | None) -> np.ndarray:
        """The model input ``(Z*T' + M, H, W)`` uint8 for actor ``ego_index`` at this step
        (call :meth:`sweep` for this step first)."""
        vid = str(world.actors.ids[ego_index])
        return np.concatenate([self.lidar_occupancy(vid), self.map_raster(world, ego_index, route_edges)])


def _stable_hash(s: str) -> int:
    """A process-independent 32-bit hash of a string (Python's hash() is salted)."""
    h = 2166136261
    for ch in s.encode():
        h = ((h ^ ch) * 16777619) & 0xFFFFFFFF
    return h



