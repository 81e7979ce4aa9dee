"""The apps: the command line, the demo, rendering, benchmarks and the Gymnasium environment."""
