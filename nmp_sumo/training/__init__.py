"""The training stage: the training loop and its command line."""
