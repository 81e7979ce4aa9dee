"""The configuration a model is trained with, which its checkpoint carries (nanoGPT's habit): the
network's kind and input, the optimizer's schedule and the loss; ``--set key=value`` reaches every
field (:mod:`nmp_sumo.settings`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from nmp_sumo import settings
from nmp_sumo.config import get_preset
from nmp_sumo.model.losses import LossConfig
from nmp_sumo.model.precision import check_precision

MODELS = ("nmp", "ego-motion", "il")  # what ``TrainConfig.model`` may name


TRAINABLE = ("all", "perception_heads")
PERCEPTION_HEADS = ("cls_head", "reg_head")  # the NMP's modules that perception_heads trains

@dataclass(frozen=True)
class TrainConfig:
    """Everything about a training run except the sizes (those are the preset's)."""

    preset: str = "cpu"
    model: str = "nmp"  # "nmp", "ego-motion" or "il" (the learned baselines)
    seed: int = 0
    steps: int = 20_000  # optimizer steps
    batch_size: int = 8  # global batch (split over DDP processes)
    lr: float = 1e-3  # peak learning rate
    weight_decay: float = 1e-4
    warmup_steps: int = 200  # linear warm-up, then cosine decay to min_lr_ratio * lr
    min_lr_ratio: float = 0.05
    grad_clip: float = 10.0  # max global grad norm
    val_every: int = 1000  # steps (0 = never)
    val_batches: int = 10
    ckpt_every: int = 1000  # steps (last.pt is also written at the end)
    num_workers: int = 0  # DataLoader worker processes
    detection_only: bool = False  # ablation: no planning loss
    planning_only: bool = False  # ablation: no perception loss
    input_sweeps: int = 0  # 0 = the preset's T'; fewer = the "5 sweeps" ablation
    map_channels: int = 0  # M; 0 = take it from the dataset
    plan_samples: int = 1000  # candidates per validation plan
    init_from: str = ""  # checkpoint whose weights start this run (fine-tuning); "" = random init
    # what the optimizer updates: "all", or "perception_heads" (only the detection / forecast
    # heads; backbone and cost head frozen, their BatchNorm statistics too, so a fine-tune from
    # ``init_from`` leaves the cost volume -- the planner -- bit-identical; needs detection_only)
    trainable: str = "all"
    # the detector's operating point: detections at least this probable are the ones kept for
    # Table 1 (forecasting) and as the Manual-cost baseline's obstacles; it travels with the
    # checkpoint (``export_checkpoint(..., det_threshold=...)`` sets it from a validation eval)
    det_threshold: float = 0.5
    # turn balancing of the training batches: each sample is drawn with probability ~ (1 / the
    # count of its manoeuvre: left, right, straight, none) ** turn_balance (seeded per step);
    # 0 = every sample equally often (the paper), 1 = every manoeuvre equally often
    turn_balance: float = 0.0
    # with turn balancing (no effect at turn_balance 0), a demonstration that moves off from a
    # stand is a class of its own
    # ("start", :func:`nmp_sumo.dataset.maneuvers.classify_maneuver`): going at a green light or
    # into a gap at a yield line, otherwise a few per cent of the samples at a line
    start_class: bool = False
    # global rotation augmentation (:mod:`nmp_sumo.training.augment`): the share of training
    # samples whose raster and boxes turn by an angle uniform in +-rot_aug_deg about the ego;
    # those samples train perception only (their planning loss is dropped)
    rot_aug: float = 0.0
    rot_aug_deg: float = 45.0
    # "auto": bf16 mixed precision where the device has bf16 matrix units, else fp32
    # (:mod:`nmp_sumo.model.precision`); a checkpoint records the precision it was trained at
    precision: str = "auto"
    tensorboard: bool = True
    progress: bool = True
    loss: LossConfig = field(default_factory=LossConfig)

    def __post_init__(self) -> None:
        get_preset(self.preset)
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if isinstance(v, float) and not math.isfinite(v):
                raise ValueError(f"{f.name}: must be a finite number, got {v}")
        if self.model not in MODELS:
            raise ValueError(f"model: unknown model {self.model!r}, expected one of {', '.join(MODELS)}")
        if self.model != "nmp" and (self.detection_only or self.planning_only):
            raise ValueError(f"model: detection_only / planning_only are NMP ablations, not for "
                             f"{self.model!r}")
        for name in ("steps", "batch_size", "val_batches", "plan_samples"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name}: must be >= 1, got {getattr(self, name)}")
        for name in ("warmup_steps", "val_every", "ckpt_every", "num_workers", "input_sweeps",
                     "map_channels"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name}: must be >= 0, got {getattr(self, name)}")
        if self.lr <= 0:
            raise ValueError(f"lr: must be > 0, got {self.lr}")
        if not 0 <= self.det_threshold <= 1:
            raise ValueError(f"det_threshold: must be in [0, 1], got {self.det_threshold}")
        check_precision(self.precision)
        if not 0 <= self.turn_balance <= 1:
            raise ValueError(f"turn_balance: must be in [0, 1], got {self.turn_balance}")
        if not isinstance(self.start_class, bool):
            raise ValueError(f"start_class: must be true or false, got {self.start_class!r}")
        if not 0 <= self.rot_aug <= 1:
            raise ValueError(f"rot_aug: must be in [0, 1], got {self.rot_aug}")
        if not 0 < self.rot_aug_deg <= 180:
            raise ValueError(f"rot_aug_deg: must be in (0, 180] [deg], got {self.rot_aug_deg}")
        if self.rot_aug > 0 and self.model != "nmp":
            raise ValueError(f"rot_aug: trains the NMP's perception; {self.model!r} has none")
        if self.detection_only and self.planning_only:
            raise ValueError("detection_only: cannot be combined with planning_only")
        if self.trainable not in TRAINABLE:
            raise ValueError(f"trainable: expected one of {', '.join(TRAINABLE)}, got {self.trainable!r}")
        if self.trainable == "perception_heads" and (self.model != "nmp" or not self.detection_only):
            raise ValueError("trainable: perception_heads trains only the NMP's perception header; "
                             "it needs model=nmp and detection_only=true")
        if self.trainable == "perception_heads" and not self.init_from:
            raise ValueError("trainable: perception_heads fine-tunes a trained model; it needs init_from")

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    @staticmethod
    def from_dict(d: dict) -> "TrainConfig":
        d = dict(d)
        loss = dict(d.pop("loss"))
        loss["reg_weights"] = tuple(loss["reg_weights"])
        return TrainConfig(**d, loss=LossConfig(**loss))


def apply_overrides(cfg: TrainConfig, items: list[str]) -> TrainConfig:
    """``key=value`` items (``loss.key=value`` for the loss; ``train.`` may prefix either) -> a
    new config, checked as a whole; an unknown key or a bad value is a one-line UserError
    (:func:`nmp_sumo.settings.apply_overrides`)."""
    return settings.apply_overrides({"train": cfg}, items, default_section="train")["train"]
