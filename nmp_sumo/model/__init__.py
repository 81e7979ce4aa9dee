"""The model stage: the NMP network, anchors, losses, the trajectory sampler, decoding, checkpoints, the learned baselines."""
