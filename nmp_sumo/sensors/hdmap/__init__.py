"""The HD map: a SUMO net read once into plain arrays, its M-channel BEV raster, and geometric
queries for the losses and metrics (paper section 3.1 "Access to a map...", section 4.1 Manual cost).

- :mod:`nmp_sumo.sensors.hdmap.vector`: :func:`load_vector_map` -> :class:`VectorMap` (the only sumolib reader);
- :mod:`nmp_sumo.sensors.hdmap.channels`: the channel table;
- :mod:`nmp_sumo.sensors.hdmap.raster`: :class:`MapRasterizer` (ego-centred crop + live signals + route);
- :mod:`nmp_sumo.sensors.hdmap.queries`: :class:`MapQueries` (drivable, solid yellow, red stop line, lanes);
- :mod:`nmp_sumo.sensors.hdmap.viz`: :func:`map_to_bgr`.
"""
