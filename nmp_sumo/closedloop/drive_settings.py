"""``nmp-sumo drive --set section.key=value``: the closed loop's configs by section, which planner
reads which, and the settings a :class:`~nmp_sumo.closedloop.suites.Job` carries.

Sections (:func:`drive_sections`): ``sampler`` (:class:`~nmp_sumo.model.sampler.SamplerConfig`),
``guard`` (:class:`~nmp_sumo.planning.guard.GuardConfig`), ``pdm``
(:class:`~nmp_sumo.planning.pdm.PDMConfig`), ``idm`` (:class:`~nmp_sumo.planning.acc.IDMConfig`,
the ACC planner's and the PDM planner's speed profile), ``tracker``
(:class:`~nmp_sumo.sim.tracker.TrackerConfig`), ``sim`` (:class:`~nmp_sumo.sim.session.SimConfig`)
and ``loop`` (:class:`~nmp_sumo.closedloop.loop.LoopConfig`).  Every key is parsed and checked by
its dataclass (:func:`nmp_sumo.settings.apply_overrides`); a key of a section the chosen planner
does not read is refused, never silently ignored.

A job carries its settings as plain text (:func:`job_items`: one ``section.key=value`` per key
set, sorted, the value written back from the checked one), so that it pickles to a worker
process or a Ray task and two command lines that set the same values make the same job.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from nmp_sumo.closedloop.loop import LoopConfig
from nmp_sumo.config import DEFAULT_PRESET, TimeConfig, get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.model.sampler import SamplerConfig
from nmp_sumo.planning.acc import IDMConfig
from nmp_sumo.planning.guard import GuardConfig, emergency_sampler
from nmp_sumo.planning.pdm import PDMConfig
from nmp_sumo.settings import apply_overrides, canonical_items, item_key
from nmp_sumo.sim.session import SimConfig
from nmp_sumo.sim.tracker import TrackerConfig

# the sections each planner reads (the SUMO driver: only how SUMO is started)
READS = {
    "sumo": ("sim",),
    "acc": ("idm", "tracker", "sim", "loop"),
    "pdm": ("pdm", "idm", "tracker", "sim", "loop"),
    "nmp": ("sampler", "guard", "tracker", "sim", "loop"),
    "manual": ("sampler", "tracker", "sim", "loop"),
    "il": ("tracker", "sim", "loop"),
    "ego-motion": ("tracker", "sim", "loop"),
}
# the learned planners: their checkpoint's preset owns the clock (the sim step included)
PRESET_CLOCK = ("nmp", "manual", "il", "ego-motion")


def drive_sections() -> dict[str, Any]:
    """The default config of every section ``drive --set`` reaches, by section name."""
    return {"sampler": SamplerConfig(), "guard": GuardConfig(), "pdm": PDMConfig(), "idm": IDMConfig(),
            "tracker": TrackerConfig(), "sim": SimConfig(), "loop": LoopConfig()}


def run_clock(sim: SimConfig) -> TimeConfig:
    """The default preset's clock stepped at ``sim.step_length`` [s]: the rule-based planners'
    roll-out step (``ValueError`` when the plan step or the sweep period is not a whole number
    of sim steps)."""
    return dataclasses.replace(get_preset(DEFAULT_PRESET).time, sim_dt=sim.step_length)


def resolve(planner: str, items: list[str], guard: bool | None = None) -> dict[str, Any]:
    """:func:`drive_sections` with ``items`` applied, checked for ``planner``: a one-line
    :class:`UserError` naming the item for a bad section, key or value, a section the planner
    does not read, guard settings with ``--no-guard`` (``guard`` False) and a sim step that the
    clock cannot run at."""
    sections = apply_overrides(drive_sections(), items)
    reads = READS.get(planner, ())
    for item in items:
        section = item_key(item).split(".")[0]
        if section not in reads:
            raise UserError(f"--set {item}: --planner {planner} does not read the {section} section "
                            f"(it reads: {', '.join(reads)})")
        if section == "guard" and guard is False:
            raise UserError(f"--set {item}: --no-guard turns the guard off; drop one of them")
        if item_key(item) == "sim.step_length":
            if planner in PRESET_CLOCK:
                raise UserError(f"--set {item}: --planner {planner} steps SUMO at its checkpoint's "
                                f"preset time.sim_dt; drop it")
            try:
                run_clock(sections["sim"])
            except ValueError as e:
                raise UserError(f"--set {item}: {' '.join(str(e).split())} (the default preset's clock)"
                                ) from None
    if planner == "nmp" and guard is not False:
        try:
            emergency_sampler(sections["guard"].emergency_decel, sections["sampler"])
        except ValueError as e:
            raise UserError(f"--set: {e}") from None
    return sections


def job_items(sections: dict[str, Any], items: list[str], only: tuple[str, ...] | None = None
              ) -> tuple[str, ...]:
    """What a job carries: :func:`nmp_sumo.settings.canonical_items` of ``items`` (resolved to
    ``sections``), only those of the sections ``only`` when given."""
    keep = [it for it in items if only is None or item_key(it).split(".")[0] in only]
    return canonical_items(sections, keep)


def job_sections(items: tuple[str, ...] | list[str]) -> dict[str, Any]:
    """The sections a job with settings ``items`` (:func:`job_items`) runs with."""
    return apply_overrides(drive_sections(), list(items))
