"""``nmp-sumo compare DIR PLANNER_A PLANNER_B``: two planners' closed-loop runs, paired by seed.

    nmp-sumo compare results/drive nmp pdm [--metric driving_score] [--suite traffic_light]
    nmp-sumo compare runs/new_ckpt nmp nmp --against runs/shipped   # two checkpoints of one planner

For each suite that both planners ran in ``DIR`` (``nmp-sumo drive --out DIR``), over the seeds
both ran successfully (for ``min_pet`` / ``max_drac``, the seeds where both met a priority
vehicle after a yielding entry: an episode without one has no value): the mean of each, the
paired difference ``A - B`` with its 95 % bootstrap interval, the seeds where A is better /
worse / equal, and the two-sided sign test (:mod:`nmp_sumo.closedloop.stats`).  Prints a table, then one JSON line.
``--against DIR_B`` reads planner B's episodes from another drive folder: two checkpoints (or
two settings) of the same planner, each driven into its own folder, compare the same way.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

from nmp_sumo.closedloop.stats import paired, stable_seed
from nmp_sumo.closedloop.suites import load_episodes
from nmp_sumo.errors import ArgumentParser, UserError
from nmp_sumo.jsonio import dumps

METRICS = ("driving_score", "route_completion", "cls", "collisions", "collisions_at_fault",
           "red_light_violations", "failures_to_yield", "min_pet", "max_drac", "progress")


def per_seed(out_dir: Path, planner: str, suite: str, metric: str) -> dict[int, float]:
    """``{seed: metric}`` of the planner's successful episodes of ``suite`` in ``out_dir``."""
    out = {}
    for seed, r in load_episodes(out_dir, planner, suite).items():
        v = r.get("metrics", {}).get(metric) if r.get("status") == "ok" else None
        if v is not None and math.isfinite(float(v)):  # null / NaN: not measured in that episode
            out[seed] = float(v)
    return out


def compare(out_dir: Path, a: str, b: str, metric: str, suites: list[str] | None = None,
            out_dir_b: Path | None = None) -> dict:
    """``{suite: Paired as a dict}`` for every suite both planners ran (``suites``: only those);
    planner ``b``'s episodes from ``out_dir_b`` when given (else ``out_dir``)."""
    dir_b = out_dir if out_dir_b is None else Path(out_dir_b)
    have = lambda d, p: {f.stem for f in (d / "episodes" / p).glob("*.jsonl")}  # noqa: E731
    for d, p in ((out_dir, a), (dir_b, b)):
        if not (d / "episodes" / p).is_dir():
            raise UserError(f"{d}: no episodes of planner {p!r} (episodes/{p}/ is missing)")
    common = sorted(have(out_dir, a) & have(dir_b, b))
    if suites:
        missing = [s for s in suites if s not in common]
        if missing:
            where = out_dir if dir_b == out_dir else f"{out_dir} and {dir_b}"
            raise UserError(f"--suite: {', '.join(missing)} not run by both {a} and {b} in {where}")
        common = suites
    res = {}
    for s in common:
        pr = paired(per_seed(out_dir, a, s, metric), per_seed(dir_b, b, s, metric),
                    stable_seed(a, b, s, metric))
        res[s] = None if pr is None else {**pr.__dict__, "ci95": list(pr.ci95)}
    return res


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo compare", description=__doc__.splitlines()[0])
    p.add_argument("dir", help="a drive --out folder")
    p.add_argument("planner_a")
    p.add_argument("planner_b")
    p.add_argument("--metric", default="driving_score", choices=METRICS)
    p.add_argument("--suite", action="append", default=[], help="only this suite (repeatable)")
    p.add_argument("--against", metavar="DIR_B", default=None,
                   help="read planner B's episodes from this drive --out folder (e.g. another "
                        "checkpoint of the same planner)")
    a = p.parse_args(argv)
    out_dir = Path(a.dir)
    dir_b = out_dir if a.against is None else Path(a.against)
    for d in dict.fromkeys((out_dir, dir_b)):
        if not (d / "episodes").is_dir():
            raise UserError(f"{d}: not a drive output folder (no episodes/)")
    res = compare(out_dir, a.planner_a, a.planner_b, a.metric, a.suite or None, dir_b)
    if not res:
        raise UserError(f"{out_dir}: {a.planner_a} and {a.planner_b} share no suite")
    print(f"{a.metric}: {a.planner_a} - {a.planner_b}, paired by seed (95 % bootstrap interval, sign test)")
    print(f"{'suite':18s}{'seeds':>6s}{a.planner_a[:10]:>11s}{a.planner_b[:10]:>11s}{'diff':>9s}"
          f"{'95 % CI':>20s}{'W/L/T':>10s}{'p':>8s}")
    for s, r in res.items():
        if r is None:
            print(f"{s:18s}{0:6d}  (no shared successful seed)")
            continue
        ci = f"[{r['ci95'][0]:+.3f}, {r['ci95'][1]:+.3f}]"
        print(f"{s:18s}{r['seeds']:6d}{r['mean_a']:11.3f}{r['mean_b']:11.3f}{r['diff']:+9.3f}{ci:>20s}"
              f"{r['wins']:>4d}/{r['losses']}/{r['ties']:<3d}{r['p_sign']:8.3f}")
    print(dumps({"metric": a.metric, "a": a.planner_a, "b": a.planner_b, "dir_a": str(out_dir),
                 "dir_b": str(dir_b), "suites": res}, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
