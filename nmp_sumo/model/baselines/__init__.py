"""The paper's baselines (section 4.1) that are not the NMP itself.

- :mod:`nmp_sumo.model.baselines.ego_motion`: Ego-motion forecasting, a 4-layer MLP on the ego's past
  positions;
- :mod:`nmp_sumo.model.baselines.il`: Imitation learning, the NMP backbone + the ego-motion MLP's
  features -> a 3-layer MLP regressing the future positions;
- :mod:`nmp_sumo.model.baselines.manual_cost`: Plan w/ Manual Cost, the NMP sampler on a hand-made
  cost volume from the map and the model's own detections.

ACC lives with the rule-based planners (:mod:`nmp_sumo.planning.acc`).
"""
