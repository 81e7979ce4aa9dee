"""Planner names -> planners: the one place that knows which class each ``--planner`` means.

``acc``, ``pdm`` and ``sumo`` (the SUMO driver: no planner object, the ego stays in ``human``
mode) are rule-based.  The learned planners — ``nmp``, ``manual``, ``il``, ``ego-motion`` — are
built from a checkpoint (``nmp`` and ``manual`` default to the shipped cpu-preset NMP); they
come with the ``preset`` whose model input the loop renders.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nmp_sumo.closedloop.drive_settings import job_sections
from nmp_sumo.config import Preset
from nmp_sumo.errors import UserError
from nmp_sumo.sensors.hdmap.vector import VectorMap
from nmp_sumo.planning.acc import ACCPlanner
from nmp_sumo.planning.base import Planner
from nmp_sumo.planning.pdm import PDMPlanner

RULE_BASED = ("acc", "pdm", "sumo")
LEARNED = ("nmp", "manual", "il", "ego-motion")
KNOWN = LEARNED + RULE_BASED
SAMPLING = ("nmp", "manual")  # the paper's sampler + argmin: these commit to a plan in closed loop


@dataclass(frozen=True)
class LoadedPlanner:
    """A planner ready for one episode: ``planner`` None means the SUMO driver drives;
    ``preset`` set means the loop renders the model input (LiDAR + map) at that preset."""

    name: str
    planner: Planner | None
    preset: Preset | None = None


def check_planner(name: str, checkpoint: str | Path | None) -> None:
    """Fail early, with one line, on an unknown planner or a learned one without a checkpoint."""
    if name not in KNOWN:
        raise UserError(f"--planner: unknown planner {name!r}, expected one of {', '.join(KNOWN)}")
    if name in LEARNED:
        if checkpoint is None:
            if name in ("nmp", "manual"):
                return  # the shipped cpu-preset NMP (checked when it is loaded)
            raise UserError(f"--planner {name}: needs --checkpoint CKPT (a trained {name} checkpoint; "
                            f"'nmp-sumo train --model {name}' makes one)")
        if not Path(checkpoint).is_file():
            raise UserError(f"--checkpoint: {checkpoint}: no such checkpoint file")
        from nmp_sumo.model.checkpoint import checkpoint_kind

        kind = checkpoint_kind(checkpoint)  # a foreign or truncated file: one line, here
        want = {"nmp": "nmp", "manual": "nmp", "il": "il", "ego-motion": "ego-motion"}[name]
        if kind != want:
            raise UserError(f"--checkpoint: {checkpoint} holds a {kind!r} model; --planner {name} "
                            f"needs a {want!r} checkpoint")


def check_commitment(name: str, commitment: float | None) -> None:
    """``--commitment`` is a weight >= 0 and only for the sampling planners."""
    if commitment is None:
        return
    if name not in SAMPLING:
        raise UserError(f"--commitment: only the sampling planners ({', '.join(SAMPLING)}) commit to a "
                        f"plan; --planner {name} does not take it")
    if not (np.isfinite(commitment) and commitment >= 0):
        raise UserError(f"--commitment: must be a finite weight >= 0, got {commitment}")


def check_guard(name: str, guard: bool | None) -> None:
    """``--no-guard`` is only for ``nmp`` (the only planner with a collision guard)."""
    if guard is not None and name != "nmp":
        raise UserError(f"--no-guard: only the nmp planner has a collision guard; --planner {name} "
                        "does not take it")


def make_planner(name: str, checkpoint: str | Path | None, vm: VectorMap,
                 commitment: float | None = None, guard: bool | None = None,
                 overrides: tuple[str, ...] = ()) -> LoadedPlanner:
    """The planner ``name`` for an episode on the net of ``vm`` (``commitment``: the sampling
    planners' plan-commitment weight, None for their default; ``guard``: nmp's collision guard,
    None for its default; ``overrides``: ``drive --set`` items, :mod:`nmp_sumo.closedloop.drive_settings`:
    the ``pdm`` / ``idm`` sections, the ``sampler`` section for nmp's and manual's candidates,
    the ``guard`` section over the checkpoint's calibrated ``score_threshold``, and the ``sim``
    step as the rule-based planners' roll-out step)."""
    check_planner(name, checkpoint)
    check_commitment(name, commitment)
    check_guard(name, guard)
    sections = job_sections(overrides)
    rollout_dt = sections["sim"].step_length  # [s] the run's sim step (TimeConfig.sim_dt)
    if name == "acc":
        return LoadedPlanner(name, ACCPlanner(vm, sections["idm"], rollout_dt))
    if name == "pdm":
        return LoadedPlanner(name, PDMPlanner(vm, sections["pdm"], sections["idm"], rollout_dt=rollout_dt))
    if name in LEARNED:
        import torch

        from nmp_sumo.planning.learned import planner_from_checkpoint
        from nmp_sumo.planning.nmp import nmp_planner_from_checkpoint
        from nmp_sumo.model.shipped import shipped_checkpoint

        torch.set_num_threads(1)  # one simulation per process: planners parallelise over processes
        ckpt = Path(checkpoint) if checkpoint is not None else shipped_checkpoint()
        kw = {} if commitment is None else {"commitment": commitment}
        if name in ("nmp", "manual"):
            kw["sampler"] = sections["sampler"]
        guard_items = [it for it in overrides if it.startswith("guard.")]
        if name == "nmp" and guard_items and guard is not False:
            planner = _guarded_nmp(ckpt, vm, guard_items, commitment, sections["sampler"])
        elif name == "nmp":
            from nmp_sumo.sensors.hdmap.queries import MapQueries

            planner = nmp_planner_from_checkpoint(ckpt, **kw, **({} if guard is None else {"guard": guard}),
                                                  queries=MapQueries(vm))
        else:
            planner = planner_from_checkpoint(ckpt, manual=(name == "manual"), **kw)
        return LoadedPlanner(name, planner, planner.preset)
    return LoadedPlanner(name, None)  # sumo


def _guarded_nmp(ckpt: Path, vm: VectorMap, guard_items: list[str], commitment: float | None, sampler):
    """:func:`~nmp_sumo.planning.nmp.nmp_planner_from_checkpoint` with its guard's config set by
    ``guard_items`` (``guard.key=value``) over the checkpoint's calibrated ``score_threshold``."""
    from nmp_sumo.model.checkpoint import load_checkpoint
    from nmp_sumo.planning.guard import GuardConfig
    from nmp_sumo.planning.nmp import DEFAULT_COMMITMENT, NMPPlanner
    from nmp_sumo.sensors.hdmap.queries import MapQueries
    from nmp_sumo.settings import apply_overrides

    model, preset, cfg, _ = load_checkpoint(ckpt)
    g = apply_overrides({"guard": GuardConfig(score_threshold=cfg.det_threshold)}, guard_items)["guard"]
    return NMPPlanner(model, preset, cfg, commitment=DEFAULT_COMMITMENT if commitment is None else commitment,
                      guard=g, queries=MapQueries(vm), sampler=sampler)
