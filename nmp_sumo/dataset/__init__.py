"""Datasets of SUMO demonstrations: generation (``generate``), the on-disk format (``store``),
the torch view (``loader``), the rule term of the loss (``rules``) and ``dataset info`` (``info``)."""

from nmp_sumo.dataset.loader import DatasetUnion, NMPDataset, RuleContext, open_dataset

__all__ = ["DatasetUnion", "NMPDataset", "RuleContext", "open_dataset"]
