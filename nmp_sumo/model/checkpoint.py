"""Checkpoint IO: write a training checkpoint, read one back, rebuild the model from it alone.

A checkpoint is a dict saved with ``torch.save`` and read with ``torch.load(weights_only=True)``
(tensors, numbers, strings, lists and dicts only; no code runs from a file): ``preset``,
``train_cfg`` (:class:`nmp_sumo.model.config.TrainConfig` as a dict), ``step``, ``map_channels``,
``model_kind``, ``in_channels``, ``model`` (the state dict) and, in a training checkpoint,
``optimizer``, ``scheduler`` and ``rng``.
"""

from __future__ import annotations

import dataclasses
import os
import pickle
import re
import shutil
import warnings
from pathlib import Path

import torch

from nmp_sumo.config import Preset, get_preset
from nmp_sumo.dataset.sample import SampleDataset
from nmp_sumo.errors import UserError
from nmp_sumo.model.baselines.ego_motion import EgoMotionMLP
from nmp_sumo.model.baselines.il import ILPlanner
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.network import NMP

# --- sizes ------------------------------------------------------------------------------------

def run_preset(cfg: TrainConfig) -> Preset:
    """The preset with the run's input sweeps (the "5 sweeps" ablation changes T')."""
    base = get_preset(cfg.preset)
    if cfg.input_sweeps and cfg.input_sweeps != base.time.num_sweeps:
        return dataclasses.replace(base, time=dataclasses.replace(base.time,
                                                                  num_sweeps=cfg.input_sweeps))
    return base


def in_channels(preset: Preset, map_channels: int) -> int:
    return preset.grid.Z * preset.time.num_sweeps + map_channels


def select_channels(inputs: torch.Tensor, z: int, sweeps: int, map_channels: int) -> torch.Tensor:
    """Keep the first ``sweeps`` sweeps (the most recent) and the map: ``(B, C, H, W)``."""
    if inputs.shape[1] == z * sweeps + map_channels:
        return inputs
    return torch.cat([inputs[:, :z * sweeps], inputs[:, inputs.shape[1] - map_channels:]], 1)


def build_model(cfg: TrainConfig, preset: Preset, in_ch: int) -> torch.nn.Module:
    """The network that ``cfg.model`` names, freshly initialised (seed it before calling)."""
    if cfg.model == "ego-motion":
        return EgoMotionMLP(preset.time.num_sweeps, preset.time.num_plan_steps)
    m = in_ch - preset.grid.Z * preset.time.num_sweeps  # the map channels, after the LiDAR's
    if cfg.model == "il":
        return ILPlanner(preset, in_ch, map_channels=m)
    return NMP(preset, in_ch, map_channels=m)


def predict_positions(model: torch.nn.Module, kind: str, inputs: torch.Tensor,
                      ego_past: torch.Tensor | None) -> torch.Tensor:
    """Future ego positions ``(B, T, 2)`` [m] of a baseline network of ``kind`` "ego-motion" or
    "il" (``model`` may be wrapped in DDP)."""
    if ego_past is None:
        raise UserError("ego_past: the ego-motion and IL baselines need the ego's past positions "
                        "(Sample.ego_past), and this dataset's samples have none")
    if kind == "il":
        return model(inputs, ego_past)
    return model(ego_past)


def check_dataset(ds: SampleDataset, preset: Preset, name: str) -> None:
    base = get_preset(preset.name)
    if ds.grid != preset.grid:
        raise UserError(f"{name}: dataset grid {ds.grid.H}x{ds.grid.W}x{ds.grid.Z} "
                        f"({ds.grid}) differs from preset {preset.name!r} "
                        f"{preset.grid.H}x{preset.grid.W}x{preset.grid.Z}")
    if ds.time.num_plan_steps != preset.time.num_plan_steps or ds.time.plan_dt != preset.time.plan_dt:
        raise UserError(f"{name}: dataset has T={ds.time.num_plan_steps} at {ds.time.plan_dt} s, "
                        f"preset {preset.name!r} T={preset.time.num_plan_steps} at "
                        f"{preset.time.plan_dt} s")
    if ds.time.num_sweeps < preset.time.num_sweeps or ds.time.num_sweeps != base.time.num_sweeps:
        raise UserError(f"{name}: dataset has {ds.time.num_sweeps} sweeps, preset "
                        f"{preset.name!r} needs {base.time.num_sweeps}")


# --- checkpoints ------------------------------------------------------------------------------

# The checkpoint format this version writes and reads (the dict's ``format_version``).  A file
# without one is of format 1, which had the same keys; it is read when it holds them all.
FORMAT_VERSION = 2

def _atomic_save(obj: dict, path: Path) -> None:
    tmp = path.with_name(path.name + ".tmp")
    torch.save(obj, tmp)
    os.replace(tmp, path)


def save_checkpoint(out_dir: Path, step: int, model: torch.nn.Module, opt, sched,
                    cfg: TrainConfig, map_channels: int, numbered: bool) -> Path:
    """Write ``last.pt`` (and ``step_XXXXXX.pt`` if ``numbered``) atomically."""
    ck = {"format_version": FORMAT_VERSION, "preset": get_preset(cfg.preset).to_dict(),
          "train_cfg": cfg.to_dict(), "step": step,
          "map_channels": map_channels, "model_kind": cfg.model,
          "in_channels": in_channels(run_preset(cfg), map_channels),
          "model": model.state_dict(), "optimizer": opt.state_dict(),
          "scheduler": sched.state_dict(), "rng": {"torch": torch.get_rng_state()}}
    last = out_dir / "last.pt"
    if numbered:
        p = out_dir / f"step_{step:06d}.pt"
        _atomic_save(ck, p)
        tmp = last.with_name("last.pt.tmp")
        shutil.copyfile(p, tmp)
        os.replace(tmp, last)
        return p
    _atomic_save(ck, last)
    return last


def export_checkpoint(src: str | Path, dst: str | Path, half: bool = True,
                      det_threshold: float | None = None) -> Path:
    """A weights-only copy of a checkpoint (no optimizer / scheduler / RNG state; float16
    weights when ``half``) that :func:`load_checkpoint` reads like the original: what ships
    inside the package.  ``det_threshold`` replaces the detector's operating point."""
    ck = read_checkpoint(Path(src))
    out = {"format_version": FORMAT_VERSION,
           **{k: ck[k] for k in ("preset", "train_cfg", "step", "map_channels", "model_kind", "in_channels")}}
    if det_threshold is not None:
        out["train_cfg"] = {**ck["train_cfg"], "det_threshold": float(det_threshold)}
        TrainConfig.from_dict(out["train_cfg"])  # checks it
    out["model"] = {k: (v.half() if half and v.is_floating_point() else v) for k, v in ck["model"].items()}
    _atomic_save(out, Path(dst))
    return Path(dst)


def checkpoint_kind(path: str | Path) -> str:
    """Which model a checkpoint holds (``nmp``, ``ego-motion``, ``il``), without building it."""
    return str(read_checkpoint(Path(path))["model_kind"])


# what every checkpoint holds; a training checkpoint adds optimizer, scheduler and rng
REQUIRED_KEYS = ("preset", "train_cfg", "step", "map_channels", "model_kind", "in_channels", "model")


def read_checkpoint(path: Path) -> dict:
    """The checkpoint dict at ``path``, unpickled with ``weights_only=True``: a file whose pickle
    names any other global (``os.system``, a class) is refused before anything in it runs.

    Raises :class:`UserError` (one line naming the file) when the file is missing, unreadable,
    refused, or lacks a key of :data:`REQUIRED_KEYS`."""
    path = Path(path)
    try:
        with warnings.catch_warnings():  # "pickle protocol 4" of a foreign file: the error says it
            warnings.simplefilter("ignore", UserWarning)
            ck = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise UserError(f"checkpoint: {path} does not exist") from None
    except IsADirectoryError:
        raise UserError(f"checkpoint: {path} is a folder, not a checkpoint file") from None
    except pickle.UnpicklingError as e:
        text = " ".join(str(e).split()).split(" Check the documentation")[0]
        if "GLOBAL" not in text and "Can only" not in text:  # not a pickle: garbage, a foreign file
            raise UserError(f"checkpoint: {path} is not a readable checkpoint "
                            f"({text[text.rfind('error:') + 7:][:80] if 'error:' in text else text[:80]})") from None
        m = re.search(r"GLOBAL (\S+?)(?: whose| was|\s|$)", text)
        what = f" (it names {m.group(1)})" if m else ""
        raise UserError(f"checkpoint: {path} refused: it holds more than tensors, numbers, strings, "
                        f"lists and dicts{what}, and loading it could run code; nmp-sumo loads only "
                        f"checkpoints written by 'nmp-sumo train' or its export") from None
    except Exception as e:  # a truncated or foreign file
        raise UserError(f"checkpoint: {path} is not a readable checkpoint ({' '.join(str(e).split())[:120]})") from None
    if not isinstance(ck, dict):
        raise UserError(f"checkpoint: {path} holds a {type(ck).__name__}, not an nmp-sumo checkpoint "
                        f"(a dict with {', '.join(REQUIRED_KEYS)})")
    version = ck.get("format_version", 1)
    if not isinstance(version, int) or not 1 <= version <= FORMAT_VERSION:
        raise UserError(f"checkpoint: {path} has format version {version!r}; this nmp-sumo reads "
                        f"formats 1 to {FORMAT_VERSION} (a newer nmp-sumo wrote it?)")
    missing = [k for k in REQUIRED_KEYS if k not in ck]
    if missing:
        hint = " (it looks like a bare state_dict)" if all(isinstance(v, torch.Tensor) for v in ck.values()) else ""
        raise UserError(f"checkpoint: {path} lacks the key{'s' if len(missing) > 1 else ''} "
                        f"{', '.join(repr(k) for k in missing)}{hint}; not an nmp-sumo checkpoint")
    for key, kind in (("train_cfg", dict), ("preset", dict), ("model", dict)):
        if not isinstance(ck[key], kind):
            raise UserError(f"checkpoint: {path}: {key!r} is a {type(ck[key]).__name__}, expected a dict")
    return ck


def rescaled_init(state: dict, model: torch.nn.Module) -> dict:
    """Initial weights ``state`` for ``model`` with the model's own input normalization: where
    the two scale an input channel differently, the first convolution's filters of that channel
    are rescaled so that the network computes the same function."""
    out = dict(state)
    for key, new in model.state_dict().items():
        if not key.endswith("input_norm.scale"):
            continue
        conv = key[: -len("input_norm.scale")] + "block1.0.weight"
        ratio = (out[key] / new).to(out[conv].dtype)
        out[conv] = out[conv] * ratio[None, :, None, None]
        out[key] = new.clone()
    return out


def load_checkpoint(path: str | Path) -> tuple[torch.nn.Module, Preset, TrainConfig, int]:
    """Rebuild the model from a checkpoint alone: ``(model in eval mode, preset, cfg, step)``.

    The model is the one ``cfg.model`` names (:class:`NMP`, :class:`EgoMotionMLP` or
    :class:`ILPlanner`); the preset is the run's (its ``num_sweeps`` is the run's input sweeps)."""
    ck = read_checkpoint(Path(path))
    try:
        cfg = TrainConfig.from_dict(ck["train_cfg"])
        stored = Preset.from_dict(ck["preset"])
    except (KeyError, TypeError, ValueError) as e:
        raise UserError(f"checkpoint: {path}: its train_cfg or preset does not fit this version "
                        f"({type(e).__name__}: {' '.join(str(e).split())[:120]})") from None
    if stored != get_preset(cfg.preset):
        raise UserError(f"checkpoint: {path} was written with a preset {stored.name!r} that "
                        f"differs from this version's {cfg.preset!r}")
    preset = run_preset(cfg)
    model = build_model(cfg, preset, ck["in_channels"])
    if not all(isinstance(v, torch.Tensor) for v in ck["model"].values()):
        raise UserError(f"checkpoint: {path}: 'model' is not a state dict of tensors")
    state = {k: (v.float() if v.is_floating_point() else v) for k, v in ck["model"].items()}
    try:
        model.load_state_dict(state)
    except (KeyError, RuntimeError) as e:  # missing / unexpected keys, wrong shapes
        raise UserError(f"checkpoint: {path}: its weights do not fit a {cfg.model!r} model of preset "
                        f"{cfg.preset!r} ({' '.join(str(e).split())[:160]})") from None
    model.eval()
    return model, preset, cfg, int(ck["step"])


