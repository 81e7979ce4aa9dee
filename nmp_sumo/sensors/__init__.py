"""The sensors stage: synthesized LiDAR, the HD map raster and the model-input renderer."""
