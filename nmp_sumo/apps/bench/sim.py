"""``nmp-sumo bench sim [--json]``: the session's overhead over bare libsumo stepping.

Steps/s of :class:`~nmp_sumo.sim.session.Session` (full typed state read-out with subscriptions
and the oriented-box collision check) against bare ``libsumo.simulationStep()`` with the same
subscriptions, on the same net, demand and seed, measured alternately in one run (A/B/A/B, the
median of each).  Target: ratio (bare / session steps/s) <= 1.3 at 200+ vehicles.
"""

from __future__ import annotations

import json
import statistics
import time

from nmp_sumo.errors import ArgumentParser
from nmp_sumo.sim.nets import get_net
from nmp_sumo.sim.scenarios import bundled_inputs
from nmp_sumo.sim.session import Session, SimConfig, SumoInputs, bare_stepping


def _session_run(inputs: SumoInputs, seed: int, warmup: int, steps: int) -> tuple[float, float]:
    with Session(inputs, seed) as s:
        for _ in range(warmup):
            s.step()
        n = 0
        t0 = time.perf_counter()
        for _ in range(steps):
            n += len(s.step().actors)
        return time.perf_counter() - t0, n / steps


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo bench sim", description=__doc__.splitlines()[0])
    p.add_argument("--net", default="grid_town", help="bundled net (default grid_town)")
    p.add_argument("--warmup", type=float, default=400.0, help="simulated warm-up [s] before timing")
    p.add_argument("--steps", type=int, default=600, help="timed steps per repetition")
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--json", action="store_true", help="print only the JSON line")
    a = p.parse_args(argv)
    net = get_net(a.net)
    inputs = bundled_inputs(net)
    cfg = SimConfig()
    warm = int(round(a.warmup / cfg.step_length))
    bare, sess, veh = [], [], []
    for _ in range(a.repeats):
        t, _n = bare_stepping(inputs, a.seed, cfg, warm, a.steps)
        bare.append(a.steps / t)
        t, n = _session_run(inputs, a.seed, warm, a.steps)
        sess.append(a.steps / t)
        veh.append(n)
    res = {"steps_per_s": round(statistics.median(sess), 1),
           "bare_steps_per_s": round(statistics.median(bare), 1),
           "ratio": round(statistics.median(bare) / statistics.median(sess), 3),
           "vehicles": round(statistics.mean(veh), 1), "net": a.net, "steps": a.steps,
           "repeats": a.repeats}
    if not a.json:
        print(f"bench sim on {a.net}: {res['vehicles']:.0f} vehicles, {a.steps} steps x {a.repeats} "
              f"(after {a.warmup:g} s warm-up), one core")
        print(f"{'':24s}{'steps/s':>10s}")
        print(f"{'bare libsumo':24s}{res['bare_steps_per_s']:>10.1f}")
        print(f"{'Session (state+coll.)':24s}{res['steps_per_s']:>10.1f}")
        print(f"{'overhead ratio':24s}{res['ratio']:>10.3f}   (target <= 1.3)")
    print(json.dumps(res))
    return 0
