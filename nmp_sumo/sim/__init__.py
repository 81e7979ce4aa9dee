"""The simulation stage: libsumo sessions, world state, the ego's tracker, nets, scenarios, episodes and their logs."""
