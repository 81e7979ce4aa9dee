"""One closed-loop episode: a planner drives the ego in SUMO traffic.

On top of :func:`nmp_sumo.sim.episode.run_episode`'s controller hook: the SUMO driver drives the
ego for ``history`` seconds after its departure (the planner's first input has 1 s of past
sweeps and poses), then the ego switches to ``external`` mode and every ``1 / replan_hz``
seconds the planner's :class:`~nmp_sumo.planning.base.PlannedTrajectory` becomes a world-frame
:class:`~nmp_sumo.sim.tracker.Trajectory` for the bicycle-model tracker, whose pose is pushed into
SUMO (the other vehicles react to it).  Between replans the tracker keeps tracking the last plan.

A planner that raises, or returns a plan that is NaN / Inf, malformed, starts more than
``max_start_offset`` metres from the ego or implies a speed above ``max_plan_speed`` triggers the
fallback: the tracker brakes to a stop (``command_ego(None)``), the step is recorded as failed
with its reason (:class:`PlanRecord`), and the episode goes on.
"""

from __future__ import annotations

import time as _time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from nmp_sumo.config import DEFAULT_PRESET, Preset, TimeConfig, get_preset
from nmp_sumo.sim.episode import EpisodeResult, run_episode
from nmp_sumo.planning.base import Planner, PlannedTrajectory, PlannerInput
from nmp_sumo.planning.fallback import brake_to_stop
from nmp_sumo.sim.scenarios import EpisodeSpec
from nmp_sumo.sensors.renderer import InputRenderer
from nmp_sumo.sim.session import Session, SimConfig
from nmp_sumo.sim.state import WorldState
from nmp_sumo.sim.tracker import TrackerConfig, Trajectory


_CLOCK = get_preset(DEFAULT_PRESET).time  # the default preset's clock (nmp_sumo.config.TimeConfig)


@dataclass(frozen=True)
class LoopConfig:
    """Rates and checks of the closed loop.  The plan's horizon and step and the past poses'
    spacing and count are the preset's clock (:meth:`for_time`; the defaults: the default
    preset's), not numbers of their own."""

    replan_hz: float = 10.0  # [Hz] planner calls per simulated second (sim at 10 Hz)
    history: float = 1.0  # [s] SUMO drives the ego this long after its departure
    horizon: float = _CLOCK.horizon  # [s] plan length asked of the planner
    plan_dt: float = _CLOCK.plan_dt  # [s] spacing of the plan's waypoints
    history_dt: float = _CLOCK.sweep_dt  # [s] spacing of the past poses handed to the planner
    history_len: int = _CLOCK.num_sweeps  # past poses handed to the planner (the current one included)
    max_start_offset: float = 3.0  # [m] the plan's first point must be this close to the ego
    max_plan_speed: float = 40.0  # [m/s] above this between waypoints the plan is infeasible

    def __post_init__(self) -> None:
        for name in ("replan_hz", "horizon", "plan_dt", "history_dt", "max_start_offset", "max_plan_speed"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}: must be > 0, got {getattr(self, name)}")
        if self.history < 0:
            raise ValueError(f"history: must be >= 0 [s], got {self.history}")
        if self.history_len < 1:
            raise ValueError(f"history_len: must be >= 1, got {self.history_len}")

    @staticmethod
    def for_time(tc: TimeConfig, **fields) -> "LoopConfig":
        """The loop config on clock ``tc``: its horizon, plan step, sweep period and sweep count."""
        return LoopConfig(**{"horizon": tc.horizon, "plan_dt": tc.plan_dt, "history_dt": tc.sweep_dt,
                             "history_len": tc.num_sweeps, **fields})


@dataclass(frozen=True)
class PlanRecord:
    """One planner call."""

    time: float  # [s] simulation time
    fallback: bool
    reason: str  # why the fallback was taken ('' when the plan was used)
    latency: float  # [s] wall time of the planner call
    emergency: bool = False  # the plan used was an emergency brake (PlannedTrajectory.emergency)
    escape: bool = False  # the plan used was ranked by the standstill escape (PlannedTrajectory.escape)


def check_plan(plan: PlannedTrajectory, inp: PlannerInput, cfg: LoopConfig) -> str:
    """'' when ``plan`` can be tracked, else the reason it cannot (one line)."""
    if not isinstance(plan, PlannedTrajectory):
        return f"planner returned {type(plan).__name__}, not a PlannedTrajectory"
    t, xy = np.asarray(plan.t, dtype=np.float64), np.asarray(plan.xy, dtype=np.float64)
    if t.ndim != 1 or len(t) < 2 or xy.shape != (len(t), 2):
        return f"malformed plan: t {t.shape}, xy {xy.shape}"
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(xy))):
        return "plan contains NaN or Inf"
    if np.any(np.diff(t) <= 0):
        return "plan times do not increase"
    d0 = float(np.hypot(xy[0, 0] - inp.ego.x, xy[0, 1] - inp.ego.y))
    if d0 > cfg.max_start_offset:
        return f"plan starts {d0:.1f} m from the ego (> {cfg.max_start_offset:g} m)"
    v = np.hypot(*np.diff(xy, axis=0).T) / np.diff(t)
    if float(v.max()) > cfg.max_plan_speed:
        return f"plan implies {float(v.max()):.1f} m/s (> {cfg.max_plan_speed:g} m/s)"
    return ""


class ClosedLoop:
    """The controller that :func:`run_episode` calls after every step (see the module doc)."""

    def __init__(self, planner: Planner, cfg: LoopConfig = LoopConfig(),
                 renderer: InputRenderer | None = None,
                 on_plan: Callable[[WorldState, PlannedTrajectory], None] | None = None) -> None:
        self.planner = planner
        self.cfg = cfg
        self.renderer = renderer
        self.on_plan = on_plan
        self.records: list[PlanRecord] = []
        self._poses: deque[tuple[float, float, float]] = deque(maxlen=1)
        self._t_depart: float | None = None
        self._external = False
        self._next_plan = -np.inf
        self._sub = 1
        planner.reset()
        if renderer is not None:
            renderer.reset()

    def __call__(self, session: Session, st: WorldState) -> None:
        ego = st.ego
        if ego is None:
            return
        cfg = self.cfg
        if self._t_depart is None:
            self._t_depart = st.time
            self._sub = max(1, int(round(cfg.history_dt / session.dt)))
            self._poses = deque(maxlen=cfg.history_len * self._sub)
        self._poses.append((ego.x, ego.y, ego.heading))
        if self.renderer is not None:
            self.renderer.sweep(st, st.ego_index)
        if not self._external:
            if st.time - self._t_depart + 1e-9 < cfg.history:
                return
            session.set_ego_mode("external")
            self._external = True
        if st.time + 1e-9 < self._next_plan:
            return
        self._next_plan = st.time + 1.0 / cfg.replan_hz
        inp = self._input(st)
        t0 = _time.perf_counter()
        try:
            plan = self.planner.plan(inp)
            reason = check_plan(plan, inp, cfg)
        except Exception as e:  # any planner failure is a failed step, never a crashed episode
            plan, reason = None, f"planner raised {type(e).__name__}: {' '.join(str(e).split())[:160]}"
        latency = _time.perf_counter() - t0
        if reason:
            plan = brake_to_stop(inp, reason)
            session.command_ego(None)
        else:
            session.command_ego(Trajectory(st.time + np.asarray(plan.t, dtype=np.float64),
                                           np.asarray(plan.xy, dtype=np.float64)))
        self.records.append(PlanRecord(st.time, bool(reason), reason, latency,
                                       not reason and plan.emergency, not reason and plan.escape))
        if self.on_plan is not None:
            self.on_plan(st, plan)

    def _input(self, st: WorldState) -> PlannerInput:
        cfg, ego = self.cfg, st.ego
        poses = list(self._poses)[::-1][::self._sub][::-1]  # every history_dt, newest last
        hist = np.array(poses, dtype=np.float64).reshape(-1, 3)
        if len(hist) < cfg.history_len:  # pad with the oldest pose
            hist = np.concatenate([np.repeat(hist[:1], cfg.history_len - len(hist), axis=0), hist])
        inputs = None
        if self.renderer is not None:
            inputs = self.renderer.inputs(st, st.ego_index, ego.route_edges[ego.route_index:])
        return PlannerInput(st.time, ego, st, ego.route_edges, hist, inputs, cfg.horizon, cfg.plan_dt)


@dataclass
class LoopResult:
    """A closed-loop episode: what :func:`run_episode` reports plus the planner's calls."""

    episode: EpisodeResult
    records: list[PlanRecord] = field(default_factory=list)
    wall_time: float = 0.0  # [s]

    @property
    def planning_failures(self) -> int:
        return sum(r.fallback for r in self.records)

    @property
    def emergency_brakes(self) -> int:
        """Planner calls whose plan, used, was an emergency brake."""
        return sum(r.emergency for r in self.records)

    @property
    def escapes(self) -> int:
        """Planner calls whose plan, used, was ranked by the standstill escape."""
        return sum(r.escape for r in self.records)


def run_closed_loop(spec: EpisodeSpec, seed: int, planner: Planner | None, cfg: LoopConfig = LoopConfig(),
                    log_path: Path | None = None, steps: int | None = None,
                    preset: Preset | None = None,
                    on_step: Callable[[WorldState], None] | None = None,
                    on_plan: Callable[[WorldState, PlannedTrajectory], None] | None = None,
                    renderer: InputRenderer | None = None, sim_cfg: SimConfig | None = None,
                    tracker_cfg: TrackerConfig | None = None) -> LoopResult:
    """Run one episode of ``spec`` with ``planner`` driving the ego (``None``: the SUMO driver
    drives it the whole episode).  ``preset``: render the model input with it for the planner
    (learned planners; ``sim_cfg``'s step must be its ``time.sim_dt``); ``renderer`` overrides
    that.  ``sim_cfg``: how SUMO is started (None: :class:`SimConfig`'s defaults);
    ``tracker_cfg``: how the planned ego follows its plan (None: :class:`TrackerConfig`'s)."""
    t0 = _time.perf_counter()
    if planner is None:
        res = run_episode(spec, seed, log_path, ego_mode="human", steps=steps, sim_cfg=sim_cfg,
                          on_step=on_step, tracker_cfg=tracker_cfg)
        return LoopResult(res, [], _time.perf_counter() - t0)
    if preset is not None and sim_cfg is not None:
        sim_cfg.check_time(preset.time)
    if renderer is None and preset is not None:
        net = spec.inputs.net
        if net is None:
            raise ValueError("preset: a learned planner needs the episode's net for its map input")
        renderer = InputRenderer(preset, net, seed=seed)
    loop = ClosedLoop(planner, cfg, renderer, on_plan)
    res = run_episode(spec, seed, log_path, ego_mode="human", steps=steps, controller=loop,
                      sim_cfg=sim_cfg, on_step=on_step, tracker_cfg=tracker_cfg)
    return LoopResult(res, loop.records, _time.perf_counter() - t0)
