"""The LiDAR of the testbed (paper section 3.1, "Input representation").

One concept to a module; import what you need from it (nothing is re-exported here, so that
importing the sensor config does not pull in numba kernels or OpenCV):

- :mod:`nmp_sumo.sensors.lidar.sensor`    -- :class:`LidarConfig` and the presets ``HDL64``, ``VLP32``;
- :mod:`nmp_sumo.sensors.lidar.raycast`   -- :func:`cast_sweep`: boxes + ground -> one sweep of points;
- :mod:`nmp_sumo.sensors.lidar.reference` -- the brute-force reference (Open3D ``RaycastingScene``);
- :mod:`nmp_sumo.sensors.lidar.sweeps`    -- :func:`voxelize` and :class:`SweepBuffer`: the last T'
  sweeps, ego-motion compensated, as the binary occupancy input ``(T'*Z, H, W)``;
- :mod:`nmp_sumo.sensors.lidar.viz`       -- :func:`draw_sweep_bev`, :func:`save_png`.
"""
