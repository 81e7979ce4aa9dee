"""``nmp-sumo bench drive [--json]``: closed-loop real-time factor per planner.

Real-time factor = simulated seconds / wall seconds of a whole closed-loop episode step (SUMO
step + state read-out + the planner at 10 Hz + tracking), measured on ``--scenario`` (default
``traffic_light``, seed 1) after the ego's insertion (the traffic warm-up is not timed).  The
planners timed: ``acc``, ``pdm``, the SUMO driver ``sumo`` (no planner: the simulation's own
cost), ``nmp`` exactly as ``nmp-sumo drive --planner nmp`` runs it: the shipped cpu-preset
checkpoint (a missing or modified one is a one-line error; ``--random-weights`` times random
cpu-preset weights instead: the network's time does not depend on them, though the collision
guard's does a little, as random weights detect almost nothing),
10,000 candidates per plan, one thread, the collision guard on; and ``nmp_no_guard``, the same
with ``--no-guard`` (the paper's argmin alone), so the guard's cost is read off side by side.  The
LiDAR sweep and map raster of every step are part of the cost.  JSON field ``realtime_factor``:
``{planner: factor}``.
"""

from __future__ import annotations

import argparse
import json
import time

from nmp_sumo.closedloop.loop import LoopConfig, run_closed_loop
from nmp_sumo.closedloop.planners import LoadedPlanner, make_planner
from nmp_sumo.sensors.hdmap.vector import load_vector_map
from nmp_sumo.sim.scenarios import spec_for_scenario

PLANNERS = ("sumo", "acc", "pdm", "nmp", "nmp_no_guard")


def _time_one(name: str, scenario: str, seed: int, steps: int, replan_hz: float,
              random_weights: bool = False) -> dict:
    spec = spec_for_scenario(scenario, seed)
    vm = load_vector_map(spec.inputs.net)
    guard = None if name != "nmp_no_guard" else False
    if name.startswith("nmp") and random_weights:  # random cpu-preset weights, asked for
        import torch

        from nmp_sumo.config import get_preset
        from nmp_sumo.model.network import NMP
        from nmp_sumo.planning.nmp import NMPPlanner
        from nmp_sumo.sensors.renderer import InputRenderer
        from nmp_sumo.model.config import TrainConfig

        preset = get_preset("cpu")
        torch.manual_seed(0)
        torch.set_num_threads(1)
        channels = InputRenderer(preset, vm).channels
        kw = {} if guard is None else {"guard": None}
        loaded = LoadedPlanner("nmp", NMPPlanner(NMP(preset, channels), preset, TrainConfig(preset="cpu"), **kw),
                               preset)
    else:  # what ``nmp-sumo drive --planner NAME`` runs (nmp: the shipped checkpoint)
        loaded = make_planner("nmp" if name.startswith("nmp") else name, None, vm, guard=guard)
    marks: list[float] = []

    def on_step(st) -> None:
        if st.ego is not None:
            marks.append(time.perf_counter())

    res = run_closed_loop(spec, seed, loaded.planner, LoopConfig(replan_hz=replan_hz), steps=steps,
                          preset=loaded.preset, on_step=on_step)
    if len(marks) < 2:
        raise RuntimeError(f"bench drive: the ego never drove in {scenario} seed {seed}")
    wall = marks[-1] - marks[0]
    sim = (len(marks) - 1) * 0.1
    lat = [r.latency for r in res.records]
    return {"realtime_factor": sim / wall, "sim_s": round(sim, 1), "wall_s": round(wall, 3),
            "plan_ms": round(1e3 * sum(lat) / len(lat), 2) if lat else None}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="nmp-sumo bench drive", description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="traffic_light")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--steps", type=int, default=600, help="steps after the ego's insertion")
    p.add_argument("--replan-hz", type=float, default=10.0)
    p.add_argument("--planners", default=",".join(PLANNERS), help="comma-separated")
    p.add_argument("--json", action="store_true", help="print only the JSON line")
    p.add_argument("--random-weights", action="store_true",
                   help="time nmp with random cpu-preset weights instead of the shipped checkpoint")
    a = p.parse_args(argv)
    for name in a.planners.split(","):
        if name not in PLANNERS:
            p.error(f"--planners: unknown planner {name!r}, expected some of {', '.join(PLANNERS)}")
    rows = {name: _time_one(name, a.scenario, a.seed, a.steps, a.replan_hz, a.random_weights)
            for name in a.planners.split(",")}
    res = {"realtime_factor": {k: round(v["realtime_factor"], 2) for k, v in rows.items()},
           "plan_ms": {k: v["plan_ms"] for k, v in rows.items()},
           "scenario": a.scenario, "seed": a.seed, "steps": a.steps, "replan_hz": a.replan_hz}
    if not a.json:
        print(f"bench drive on {a.scenario} seed {a.seed}: {a.steps} steps after the ego's insertion, "
              f"replanning at {a.replan_hz:g} Hz, one core")
        print(f"{'planner':14s}{'RT factor':>12s}{'plan [ms]':>12s}{'wall [s]':>10s}")
        for k, v in rows.items():
            pm = "-" if v["plan_ms"] is None else f"{v['plan_ms']:.2f}"
            print(f"{k:14s}{v['realtime_factor']:>12.2f}{pm:>12s}{v['wall_s']:>10.2f}")
    print(json.dumps(res))
    return 0
