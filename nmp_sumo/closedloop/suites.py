"""Suites of closed-loop episodes over many seeds, in worker processes or on Ray, aggregated.

One episode = one :class:`Job`, run by :func:`run_job` in its own process (libsumo allows one
simulation per process): a local pool keeps ``workers`` processes busy, one job each, so a
worker that crashes (a segfault in SUMO, an out-of-memory kill) marks only its episode failed,
with the exit code as its reason; ``--ray ADDRESS`` runs the same function as Ray tasks.

Every planner's episodes are compared with the SUMO driver on the same scenario and seed
("progress against the SUMO driver", and nuPlan's ego-progress term of the CLS): the reference
episodes are run with the planner's unless the planner is ``sumo`` itself.

Outputs in ``DIR`` (written atomically, merged with what an earlier run of another planner left
there): ``summary.json`` ``{planner: {suite: {episodes, failed, route_completion,
collisions_at_fault, red_light_violations, failures_to_yield, driving_score, cls, ...}}}``,
``results.md`` / ``results.csv`` (planners as rows, metrics as columns, one table per suite) and
``episodes/<planner>/<suite>.jsonl`` (one line per episode, with its reason when it failed).

Each episode line says which time window the scenario ran in (``window``: begin, end [s],
warm-up [s], vehicles in the net at the ego's departure) and how much traffic the ego met
(``vehicles_around``: :func:`nmp_sumo.closedloop.metrics.vehicles_around`, the mean number of
other vehicles within the cpu preset's BEV grid around the ego).  The suite table shows that mean
as its ``around`` column, and a warning line under a planner whose episodes had no other vehicle
around the ego for their whole length: an ego alone in an empty net is never a silent result.

Episodes run under the route time rule (:class:`nmp_sumo.sim.scenarios.TimeLimits`: a limit
from the ego's route, and an end when the ego is blocked) unless the job asks for the fixed
durations (``drive --fixed-durations``, for comparison with runs made before the route rule).
Each episode line says which (``time_rule``, ``time_limit`` [s], ``limit_terms``) and why the
episode ended (``end_reason``: arrived, blocked, left_network, time_limit or error); each
summary row names its ``time_rule`` and the table counts arrivals, blocked egos and the mean
episode length (``ep. [s]``).
"""

from __future__ import annotations

import csv
import io
import json
import math
import multiprocessing as mp
import os
import traceback
from dataclasses import dataclass
from multiprocessing.connection import wait
from pathlib import Path
from typing import Callable

from nmp_sumo.closedloop.stats import CI_METRICS, bootstrap_ci, stable_seed
from nmp_sumo.errors import UserError
from nmp_sumo.jsonio import dumps as json_dumps
from nmp_sumo.parallel import init_ray, worker_process
from nmp_sumo.fileio import atomic_write_text

SUITES = ("traffic_light", "unprotected_left", "priority_yield", "car_following", "town")
# names that stand for several scenarios in ``drive --suite``: the bundled real cities and the
# hard scenarios (:data:`nmp_sumo.sim.scenarios.REAL_CITY`, :data:`nmp_sumo.sim.scenarios.HARD`)
SUITE_GROUPS = ("real_city", "hard")


def expand_suites(names: list[str]) -> list[str]:
    """``names`` with each group of :data:`SUITE_GROUPS` replaced by its scenarios, in order."""
    from nmp_sumo.sim.scenarios import HARD, REAL_CITY

    groups = {"real_city": REAL_CITY, "hard": HARD}
    return [n for s in names for n in groups.get(s, (s,))]


# summary columns: (key, how the episodes are aggregated, table header)
COLUMNS = (
    ("episodes", "count", "episodes"), ("failed", "sum", "failed"),
    ("vehicles_around", "mean", "around"),
    ("route_completion", "mean", "RC"), ("arrived", "mean", "arrived"),
    ("blocked", "sum", "blocked"), ("duration", "mean", "ep. [s]"),
    ("collisions", "sum", "coll."), ("collisions_at_fault", "sum", "at-fault"),
    ("red_light_violations", "sum", "red"), ("failures_to_yield", "sum", "no-yield"),
    ("min_pet", "min", "min PET [s]"), ("max_drac", "max", "max DRAC"),
    ("off_road", "sum", "off-road"), ("left_network", "sum", "left net"),
    ("solid_yellow_violations", "sum", "yellow"),
    ("progress_vs_sumo", "mean", "prog/SUMO"), ("time_to_goal", "mean", "t goal [s]"),
    ("comfortable", "mean", "comfort"), ("planning_failures", "sum", "fallbacks"),
    ("emergency_brakes", "sum", "AEB"), ("escapes", "sum", "escapes"),
    ("plan_latency_ms", "mean", "plan [ms]"), ("driving_score", "mean", "DS"), ("cls", "mean", "CLS"),
)
# columns read from the episode line itself rather than from its metrics
RECORD_COLUMNS = frozenset({"vehicles_around", "blocked"})


@dataclass(frozen=True)
class Job:
    """One episode to run."""

    planner: str
    checkpoint: str | None
    suite: str  # scenario name, or the net's / .sumocfg's stem for a --net / --sumocfg run
    seed: int
    net: str | None = None  # --net FILE runs: the net (the suite is its stem)
    routes: str | None = None
    steps: int | None = None  # None: the scenario's duration
    commitment: float | None = None  # sampling planners' plan commitment (None: their default)
    guard: bool | None = None  # nmp's collision guard (None: its default, on)
    sumocfg: str | None = None  # --sumocfg FILE runs: the configuration (the suite is its stem)
    fixed_durations: bool = False  # the fixed time rule (the scenario's duration), not the route rule
    # drive --set items of the sections this planner reads, one per key, sorted
    # (:func:`nmp_sumo.closedloop.drive_settings.job_items`; empty: every default)
    overrides: tuple[str, ...] = ()

    @property
    def time_rule(self) -> str:
        return "fixed" if self.fixed_durations else "route"


def job_spec(job: Job):
    """The episode of ``job``: a shipped scenario, a user's net (``--net``) or a user's
    ``.sumocfg`` (its own window, demand and types), under the job's time rule."""
    from nmp_sumo.sim.scenarios import with_route_limits

    spec = _job_spec(job)
    return spec if job.fixed_durations else with_route_limits(spec)


def _job_spec(job: Job):
    from dataclasses import replace

    from nmp_sumo.sim.nets import sumocfg_inputs
    from nmp_sumo.sim.scenarios import spec_for_net, spec_for_scenario, spec_for_sumocfg

    if job.sumocfg is not None:
        spec = spec_for_sumocfg(job.sumocfg, job.seed)
        # the closed loop reads the net (vector map, map raster): name the configuration's own
        # net file, which SUMO loads either way (-n repeats the config's net-file)
        net = sumocfg_inputs(spec.inputs.sumocfg)[0]
        return replace(spec, inputs=replace(spec.inputs, net=net))
    if job.net is not None:
        return spec_for_net(job.net, job.routes, job.seed)
    return spec_for_scenario(job.suite, job.seed)


def run_job(job: Job) -> dict:
    """Run one episode and measure it; never raises (a failure is ``status: failed``)."""
    try:
        return _run_job(job)
    except Exception as e:  # one failed episode never kills the others
        reason = " ".join(str(e).split())[:300] or type(e).__name__
        return {"planner": job.planner, "suite": job.suite, "seed": job.seed, "status": "failed",
                "reason": f"{type(e).__name__}: {reason}", "traceback": traceback.format_exc()[-2000:]}


def _run_job(job: Job) -> dict:
    import numpy as np

    from nmp_sumo.closedloop.drive_settings import job_sections
    from nmp_sumo.closedloop.loop import run_closed_loop
    from nmp_sumo.closedloop.metrics import TraceRecorder, episode_metrics, route_length, vehicles_around
    from nmp_sumo.closedloop.planners import make_planner
    from nmp_sumo.sim.episode import BLOCKED, LEFT_NETWORK, NOT_INSERTED
    from nmp_sumo.sensors.hdmap.queries import MapQueries
    from nmp_sumo.sensors.hdmap.vector import load_vector_map

    spec = job_spec(job)
    vm = load_vector_map(spec.inputs.net)
    loaded = make_planner(job.planner, job.checkpoint, vm, job.commitment, job.guard, job.overrides)
    sections = job_sections(job.overrides)
    rec = TraceRecorder()
    res = run_closed_loop(spec, job.seed, loaded.planner, sections["loop"], steps=job.steps,
                          preset=loaded.preset, on_step=rec, sim_cfg=sections["sim"],
                          tracker_cfg=sections["tracker"])
    ep = res.episode
    out = {"planner": job.planner, "suite": job.suite, "seed": job.seed, "status": ep.status,
           "reason": ep.reason, "wall_s": round(res.wall_time, 3), "staged": ep.staged, "steps": job.steps,
           "terminated": ep.terminated, "checkpoint": job.checkpoint, "commitment": job.commitment,
           "guard": job.guard, "window": ep.window, "route_junctions": list(ep.route_junctions),
           "ego_route": list(ep.ego_route), "end_reason": ep.end_reason, "time_rule": job.time_rule,
           "time_limit": round(ep.time_limit, 3), "limit_terms": dict(ep.limit_terms),
           "blocked": ep.end_reason == BLOCKED}
    if job.overrides:
        out["set"] = list(job.overrides)
    if ep.status != "ok":
        out["status"] = "failed"
        return out
    if ep.end_reason == NOT_INSERTED:  # nothing driven: no score for the planner, nor a zero
        out["status"] = "failed"
        first = ep.ego_route[0] if ep.ego_route else "?"
        out["reason"] = (f"the ego was never inserted: SUMO found no room on its departure lane "
                         f"({first}) within the {ep.time_limit:.1f} s limit")
        return out
    around = vehicles_around(rec.states)
    out["vehicles_around"] = None if around is None else round(around, 4)
    trace = rec.trace(ep.ego_route, route_length(vm, ep.ego_route), ep.ego_arrived)
    m = episode_metrics(trace, vm, MapQueries(vm))
    m.planning_failures = res.planning_failures
    m.emergency_brakes = res.emergency_brakes
    m.escapes = res.escapes
    m.left_network = ep.terminated == LEFT_NETWORK
    if res.records:
        m.plan_latency_ms = float(np.mean([r.latency for r in res.records]) * 1e3)
    out["metrics"] = m.to_dict()
    out["fallback_reasons"] = sorted({r.reason for r in res.records if r.fallback})[:5]
    return out


# --- running many -------------------------------------------------------------------------------

def _child(job: Job, conn) -> None:
    conn.send(run_job(job))
    conn.close()


def run_local(jobs: list[Job], workers: int, progress: Callable[[dict], None] | None = None) -> list[dict]:
    """Run ``jobs`` in at most ``workers`` processes at a time, one process per job (a crash
    fails only its job).  Results come back in the order of ``jobs``."""
    # spawn, not fork: a parent that touched torch (checking a checkpoint) would hand the child
    # a copied OpenMP pool that deadlocks on first use
    ctx = mp.get_context("spawn")
    results: list[dict | None] = [None] * len(jobs)
    pending = list(enumerate(jobs))[::-1]
    running: dict = {}  # conn -> (index, process)
    while pending or running:
        while pending and len(running) < max(1, workers):
            i, job = pending.pop()
            r, w = ctx.Pipe(duplex=False)
            p = worker_process(ctx, _child, (job,), extra=(w,))  # dies with this process
            p.start()
            w.close()
            running[r] = (i, p)
        for conn in wait(list(running)):
            i, p = running.pop(conn)
            try:
                res = conn.recv()
            except (EOFError, OSError):
                p.join()
                job = jobs[i]
                res = {"planner": job.planner, "suite": job.suite, "seed": job.seed, "status": "failed",
                       "reason": f"worker process died (exit code {p.exitcode})"}
            p.join()
            conn.close()
            results[i] = res
            if progress is not None:
                progress(res)
    return [r for r in results if r is not None]


def run_ray(jobs: list[Job], address: str, progress: Callable[[dict], None] | None = None) -> list[dict]:
    """Run ``jobs`` as Ray tasks on the cluster at ``address`` (one CPU each, no retries);
    ``local`` starts a cluster on this machine that listens on loopback only."""
    ray = init_ray(address)
    task = ray.remote(num_cpus=1, max_retries=0)(run_job)
    refs = [task.remote(j) for j in jobs]
    out = []
    for job, ref in zip(jobs, refs):
        try:
            res = ray.get(ref)
        except Exception as e:  # a crashed Ray worker fails only its episode
            res = {"planner": job.planner, "suite": job.suite, "seed": job.seed, "status": "failed",
                   "reason": f"ray task failed: {type(e).__name__}: {' '.join(str(e).split())[:200]}"}
        out.append(res)
        if progress is not None:
            progress(res)
    return out


# --- aggregation --------------------------------------------------------------------------------

def attach_reference(results: list[dict], reference: list[dict]) -> None:
    """Fill ``progress_vs_sumo`` and recompute ``cls`` of ``results`` from the SUMO driver's
    episodes on the same (suite, seed)."""
    from nmp_sumo.closedloop.scores import cls_score

    ref = {(r["suite"], r["seed"]): r["metrics"]["progress"] for r in reference
           if r.get("status") == "ok" and "metrics" in r}
    for r in results:
        m = r.get("metrics")
        if m is None:
            continue
        p = ref.get((r["suite"], r["seed"]))
        if p is not None and p > 0:
            m["progress_vs_sumo"] = round(m["progress"] / p, 6)
        m["cls"] = round(cls_score(m["collisions_at_fault"], m["off_road"] > 0, m["driving_direction"],
                                   m["progress_vs_sumo"], m["ttc_violations"] == 0,
                                   m["speed_limit_compliance"], m["comfortable"]), 6)


def aggregate(results: list[dict]) -> dict:
    """``{planner: {suite: {column: value}}}`` over the episodes of ``results``."""
    groups: dict[tuple[str, str], list[dict]] = {}
    for r in results:
        groups.setdefault((r["planner"], r["suite"]), []).append(r)
    out: dict = {}
    for (planner, suite), rs in sorted(groups.items()):
        ok_rs = [r for r in rs if r.get("status") == "ok" and "metrics" in r]
        ok = [r["metrics"] for r in ok_rs]
        row: dict = {}
        for key, how, _ in COLUMNS:
            if key == "episodes":
                row[key] = len(rs)
            elif key == "failed":
                row[key] = len(rs) - len(ok)
            else:
                src = ok_rs if key in RECORD_COLUMNS else ok
                vals = [float(m[key]) for m in src if m.get(key) is not None and not _nan(m[key])]
                if how == "sum":
                    row[key] = int(sum(vals))
                elif how in ("min", "max"):  # over the episodes that had a value
                    row[key] = round((min if how == "min" else max)(vals), 4) if vals else None
                else:
                    row[key] = round(sum(vals) / len(vals), 4) if vals else None
        for key in CI_METRICS:  # the 95 % bootstrap interval of the mean per episode
            vals = [float(m[key]) for m in ok if m.get(key) is not None and not _nan(m[key])]
            ci = bootstrap_ci(vals, stable_seed(planner, suite, key))
            row[f"{key}_ci95"] = None if ci is None else [round(ci[0], 4), round(ci[1], 4)]
        # which time rule the episodes ran under (episode lines that predate the rule: fixed)
        rules = sorted({r.get("time_rule", "fixed") for r in rs})
        row["time_rule"] = rules[0] if len(rules) == 1 else "mixed: " + ", ".join(rules)
        row["failure_reasons"] = sorted({r.get("reason", "") for r in rs if r.get("status") != "ok"})[:5]
        # episodes with no other vehicle around the ego at any step (episode lines that predate
        # the count are not counted)
        row["alone_seeds"] = sorted(int(r["seed"]) for r in ok_rs if r.get("vehicles_around") == 0)
        out.setdefault(planner, {})[suite] = row
    return out


def _nan(v) -> bool:
    return isinstance(v, float) and math.isnan(v)


def read_summary(path: Path) -> dict:
    """What ``summary.json`` at ``path`` holds (``{}`` when there is none).

    Raises :class:`UserError` when it is unreadable: it holds other planners' results, which a
    rewrite would lose."""
    path = Path(path)
    if not path.exists():
        return {}
    try:
        old = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        where = f" at line {e.lineno}" if isinstance(e, json.JSONDecodeError) else ""
        raise UserError(f"{path}: unreadable summary{where} ({type(e).__name__}); it holds the other "
                        f"planners' results, so nothing was written: repair it, or move it away to "
                        f"start a new summary, then run again") from None
    if not isinstance(old, dict) or not all(isinstance(v, dict) for v in old.values()):
        raise UserError(f"{path}: not a summary ({{planner: {{suite: row}}}}); nothing was written: "
                        f"repair it, or move it away to start a new summary, then run again")
    return old


def merge_summary(path: Path, new: dict) -> dict:
    """``new`` over what ``path`` holds (other planners' rows are kept); an unreadable file is a
    :class:`UserError`, never replaced."""
    old = read_summary(path)
    for planner, suites in new.items():
        old.setdefault(planner, {}).update(suites)
    return old


def tables(summary: dict) -> tuple[str, str]:
    """(Markdown, CSV): one table per suite, planners as rows, metrics as columns."""
    suites = sorted({s for p in summary.values() for s in p}, key=lambda s: (s not in SUITES, SUITES.index(s) if s in SUITES else 0, s))
    md = []
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["suite", "planner"] + [k for k, _, _ in COLUMNS]
               + [f"{k}_ci95_{e}" for k in CI_METRICS for e in ("lo", "hi")])
    for suite in suites:
        md.append(f"### {suite}\n")
        md.append("| planner | " + " | ".join(h for _, _, h in COLUMNS) + " |")
        md.append("|---|" + "---:|" * len(COLUMNS))
        for planner in sorted(summary):
            row = summary[planner].get(suite)
            if row is None:
                continue
            cells = [_fmt(row.get(k)) + _fmt_ci(row.get(f"{k}_ci95"), k) for k, _, _ in COLUMNS]
            md.append(f"| {planner} | " + " | ".join(cells) + " |")
            w.writerow([suite, planner] + [row.get(k) for k, _, _ in COLUMNS]
                       + [v for k in CI_METRICS for v in (row.get(f"{k}_ci95") or [None, None])])
        rules = sorted({str(summary[p][suite].get("time_rule", "fixed")) for p in summary if suite in summary[p]})
        md.append("")
        md.append(f"time rule: {', '.join(rules)} (route: a limit from the ego's route and an end "
                  f"when it is blocked; fixed: the scenario's duration)")
        warnings = [_alone_warning(planner, summary[planner][suite]) for planner in sorted(summary)
                    if summary[planner].get(suite, {}).get("alone_seeds")]
        if warnings:
            md.append("")
            md.extend(warnings)
        md.append("")
    return "\n".join(md), buf.getvalue()


def _alone_warning(planner: str, row: dict) -> str:
    """One Markdown list item: the planner's episodes with no other vehicle around the ego."""
    seeds = row["alone_seeds"]
    shown = ", ".join(str(s) for s in seeds[:10]) + (", ..." if len(seeds) > 10 else "")
    return (f"- **warning**: {planner}: {len(seeds)} of {row.get('episodes')} episodes had no other "
            f"vehicle within the BEV grid around the ego for their whole length "
            f"({'seed' if len(seeds) == 1 else 'seeds'} {shown}): an ego alone, scored without "
            f"traffic; check the scenario's time window and demand")


def _fmt_ci(ci, key: str) -> str:
    """`` [lo, hi]`` after a suite mean (the per-episode mean for a summed count), or nothing."""
    if not ci:
        return ""
    return f" [{_fmt(float(ci[0]))}, {_fmt(float(ci[1]))}]" + ("/ep" if key in ("collisions", "collisions_at_fault") else "")


def _fmt(v) -> str:
    if v is None:
        return "–"
    if isinstance(v, float):
        return f"{v:.3f}" if abs(v) < 10 else f"{v:.1f}"
    return str(v)


# --- resuming an interrupted run --------------------------------------------------------------

def partial_path(out_dir: Path, planner: str, suite: str) -> Path:
    """Where a running ``drive`` appends each finished episode (removed once the run's outputs
    are written): what an interrupted run leaves for the next identical command to reuse."""
    return Path(out_dir) / "episodes" / planner / f"{suite}.partial.jsonl"


def _episode_line(r: dict) -> str:
    """One episode as the line stored in ``episodes/`` (tracebacks stay out of the files; NaN
    and inf are ``null``)."""
    return json_dumps({k: v for k, v in r.items() if k != "traceback"}, sort_keys=True) + "\n"


def _read_episode_lines(path: Path, strict: bool = True) -> list[dict]:
    """The episode lines of ``path`` (none when it does not exist).

    ``strict``: a line that is not an episode is a :class:`UserError` naming the file and the
    line (a rewrite would drop it); else it is skipped (a partial file's last line cut short by
    an interruption: that episode runs again)."""
    out: list[dict] = []
    if not path.exists():
        return out
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as e:
        raise UserError(f"{path}: unreadable episode file ({type(e).__name__}); move it away, then "
                        f"run again") from None
    for n, line in enumerate(text.splitlines(), 1):
        try:
            r = json.loads(line)  # a NaN token is read too, and written back as null
            int(r["seed"])
            r["planner"], r["suite"]  # noqa: B018 - an episode line names both
        except (ValueError, KeyError, TypeError) as e:
            if not strict:
                continue
            raise UserError(f"{path} line {n}: not an episode line ({type(e).__name__}: "
                            f"{' '.join(str(e).split())[:60]}); nothing was written: repair or delete "
                            f"that line (its episode then runs again), then run again") from None
        out.append(r)
    return out


def append_partial(out_dir: Path, r: dict) -> None:
    """Append episode line ``r`` to its partial file (one short write per line)."""
    p = partial_path(out_dir, r["planner"], r["suite"])
    p.parent.mkdir(parents=True, exist_ok=True)
    with open(p, "a") as f:
        f.write(_episode_line(r))


def resume_partial(out_dir: Path, jobs: list[Job]) -> dict[int, dict]:
    """{index into ``jobs``: episode line} of the jobs an interrupted run into ``out_dir``
    finished: same planner, suite, seed, steps, time rule, checkpoint, commitment, guard and
    ``--set`` items, status ok."""
    stored: dict[tuple[str, str], dict[tuple, dict]] = {}
    done: dict[int, dict] = {}
    for k, job in enumerate(jobs):
        key = (job.planner, job.suite)
        if key not in stored:
            stored[key] = {(int(r["seed"]), r.get("steps"), r.get("time_rule", "fixed"), r.get("checkpoint"),
                            r.get("commitment"), r.get("guard"), tuple(r.get("set", ()))): r
                           for r in _read_episode_lines(partial_path(out_dir, *key), strict=False)}
        r = stored[key].get((job.seed, job.steps, job.time_rule, job.checkpoint, job.commitment, job.guard,
                             job.overrides))
        if r is not None and r.get("status") == "ok":
            done[k] = r
    return done


def check_outputs(out_dir: Path, keys: list[tuple[str, str]]) -> None:
    """Fail (:class:`UserError`) before any episode runs when ``out_dir`` holds a summary or an
    episode file of ``keys`` ((planner, suite)) that a run would have to rewrite and cannot read."""
    out_dir = Path(out_dir)
    read_summary(out_dir / "summary.json")
    for planner, suite in keys:
        _read_episode_lines(out_dir / "episodes" / planner / f"{suite}.jsonl")


def write_outputs(out_dir: Path, results: list[dict]) -> dict:
    """Write the episode lines, the merged summary and the tables; returns the summary.

    Everything is read and checked before the first write: an unreadable summary or episode file
    is a :class:`UserError` and leaves ``out_dir`` as it was."""
    out_dir = Path(out_dir)
    by: dict[tuple[str, str], list[dict]] = {}
    for r in results:
        by.setdefault((r["planner"], r["suite"]), []).append(r)
    for (planner, suite), rs in list(by.items()):
        # Keep the stored seeds this run did not touch when they ran the same way (run_kind; the
        # SUMO driver's reference episodes depend only on reference_kind and are reused across
        # runs into one folder): a run of seeds 10-19 after one of seeds 0-9 makes a 20-seed row,
        # and a 10-seed run after a 20-seed one neither drops ten of them nor shrinks the row.
        seeds = {r["seed"] for r in rs}
        kind = reference_kind if planner == "sumo" else run_kind
        kinds = {kind(r) for r in rs}
        kept = [r for s, r in load_episodes(out_dir, planner, suite).items()
                if s not in seeds and kind(r) in kinds]
        by[(planner, suite)] = rs = rs + kept
        results = results + kept
    check_outputs(out_dir, list(by))
    summary = merge_summary(out_dir / "summary.json", aggregate(results))
    for (planner, suite), rs in by.items():
        text = "".join(_episode_line(r) for r in sorted(rs, key=lambda r: r["seed"]))
        atomic_write_text(out_dir / "episodes" / planner / f"{suite}.jsonl", text)
    atomic_write_text(out_dir / "summary.json", json_dumps(summary, indent=1, sort_keys=True) + "\n")
    md, table_csv = tables(summary)
    atomic_write_text(out_dir / "results.md", md)
    atomic_write_text(out_dir / "results.csv", table_csv)
    return summary


def reference_kind(r: dict) -> tuple:
    """What a SUMO-driver episode line depends on besides its scenario and seed: (steps, time
    rule, ``--set`` items); a line that predates the time rule ran the fixed one."""
    return r.get("steps"), r.get("time_rule", "fixed"), tuple(r.get("set", ()))


def run_kind(r: dict) -> tuple:
    """What a planner's episode line depends on besides its scenario and seed: reference_kind's
    and the checkpoint, commitment and guard it ran with."""
    return reference_kind(r) + (r.get("checkpoint"), r.get("commitment"), r.get("guard"))


def load_episodes(out_dir: Path, planner: str, suite: str) -> dict[int, dict]:
    """{seed: episode line} of an earlier run in ``out_dir`` (empty when there is none)."""
    path = Path(out_dir) / "episodes" / planner / f"{suite}.jsonl"
    return {int(r["seed"]): r for r in _read_episode_lines(path)}


def default_workers() -> int:
    return max(1, (os.cpu_count() or 2))
