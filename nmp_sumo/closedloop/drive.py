"""``nmp-sumo drive``: a planner drives the ego through SUMO traffic, episodes scored.

    nmp-sumo drive --planner pdm --suite all --episodes 20 --seed 0 --out runs/drive --workers 2
    nmp-sumo drive --planner acc --scenario traffic_light --episodes 3 --seed 1 --out runs/tl --video
    nmp-sumo drive --planner sumo --net my.net.xml --episodes 5 --seed 0 --out runs/mynet
    nmp-sumo drive --planner pdm --sumocfg city/a.sumocfg --sumocfg city/b.sumocfg --episodes 8 --seed 0 --out runs/city
    nmp-sumo drive --planner pdm --scenario traffic_light --episodes 5 --seed 0 --out runs/ttc --set pdm.weight_ttc=10

Seeds ``S, S+1, ..., S+N-1`` per suite.  ``--suite all`` is every shipped suite
(:data:`nmp_sumo.closedloop.suites.SUITES`), or name some with commas; ``--scenario NAME`` is one
suite; ``--net FILE`` is the suite named after the net file (random demand unless ``--routes``,
a random ego route per seed); ``--sumocfg FILE`` (repeatable) is one suite per configuration,
named after its file without ``.sumocfg``: its own time window, demand, signal programs and
vehicle types, a random ego route per seed.  Outputs in ``--out``: see :mod:`nmp_sumo.closedloop.suites`;
``--video`` (or ``--video first``) also writes ``videos/<planner>_<suite>_<seed>.mp4`` of each
suite's first episode; ``--video failures`` writes a clip of each collision, red light, failure
to yield or net exit of every episode, 5 s before to 2 s after its onset,
``videos/<planner>_<suite>_<seed>_<event>_<t>.mp4`` (:mod:`nmp_sumo.closedloop.video`).

Each episode's time limit follows from its route (:class:`nmp_sumo.sim.scenarios.TimeLimits`:
route length / 2.5 m/s + each signal's red time + 10 s per priority junction + 10 s), and it
ends early on arrival or when the ego is blocked (standing 60 s without a signal, a leader or
cross traffic to wait for).  ``--fixed-durations`` runs the scenarios' fixed durations instead
(as runs made before the route rule did); the summary's ``time_rule`` says which.

``--set section.key=value`` (repeatable) sets a field of a closed-loop config the planner reads:
``pdm``, ``idm`` (the ACC and PDM planners' speed profile), ``guard`` (nmp's collision guard; its
``score_threshold`` defaults to the checkpoint's calibrated one), ``sim`` (how SUMO is started;
also the reference episodes') and ``loop`` (:mod:`nmp_sumo.closedloop.drive_settings`);
``OUT/config.json`` records every section, written before the first episode.  A run into a folder
whose ``config.json`` records other settings is refused (the key named): its episodes would mix
two configurations.

Exit code 0 when every episode succeeded; 3 when some failed (one line ``error: F of N episodes
failed; see DIR/episodes`` on stderr, the summary and tables still written); 2 for a user's
mistake.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

from nmp_sumo.closedloop.drive_settings import READS, drive_sections, job_items, resolve
from nmp_sumo.closedloop.planners import KNOWN, check_commitment, check_guard, check_planner
from nmp_sumo.closedloop.suites import (SUITES, Job, append_partial, attach_reference, check_outputs,
                                       default_workers, load_episodes, partial_path, reference_kind,
                                       resume_partial, run_local, run_ray, write_outputs)
from nmp_sumo.errors import ArgumentParser as _Parser, MAX_EPISODES, SEED_MAX, UserError, int_in
from nmp_sumo.jsonio import dumps as json_dumps
from nmp_sumo.settings import CONFIG_FILE, differing_keys, read_config, resolved_config, to_text, write_config
from nmp_sumo.sim.scenarios import HARD

# exit code when the run finished but some episode failed (its summary and tables are written)
EXIT_EPISODES_FAILED = 3

VIDEO_FIRST, VIDEO_FAILURES = "first", "failures"  # the values of --video
VIDEO_MODES = (VIDEO_FIRST, VIDEO_FAILURES)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="nmp-sumo drive", description=__doc__.splitlines()[0])
    p.add_argument("--planner", required=True, help=f"one of {', '.join(KNOWN)}")
    p.add_argument("--checkpoint", help="trained checkpoint (learned planners)")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--scenario", help="one shipped scenario")
    src.add_argument("--suite", help=f"'all', 'real_city' (the bundled real-city scenarios), 'hard' (the staged hard cases: {', '.join(HARD)}) or "
                                     f"comma-separated names among {', '.join(SUITES)} and the scenarios")
    src.add_argument("--net", help="any SUMO .net.xml[.gz] (the suite is named after the file)")
    src.add_argument("--sumocfg", action="append",
                     help="a .sumocfg with its own window, demand and types (repeatable; each is a suite "
                          "named after its file)")
    p.add_argument("--routes", help="demand for --net (default: random demand)")
    p.add_argument("--episodes", type=int_in(1, MAX_EPISODES), required=True, help="episodes (seeds) per suite")
    p.add_argument("--seed", type=int_in(0, SEED_MAX), required=True, help="first seed")
    p.add_argument("--out", required=True, help="output folder")
    par = p.add_mutually_exclusive_group()
    par.add_argument("--workers", type=int_in(1, 1024), default=None, help="local worker processes (default: CPU count)")
    par.add_argument("--ray", metavar="ADDRESS", help="run the episodes on this Ray cluster ('auto' for the local one)")
    p.add_argument("--video", nargs="?", const=VIDEO_FIRST, choices=VIDEO_MODES, default=None,
                   help="'first' (the default value): an MP4 of each suite's first episode; 'failures': "
                        "a clip of each collision, red light, failure to yield or net exit")
    p.add_argument("--commitment", type=float, default=None, metavar="W",
                   help="plan commitment of the sampling planners (nmp, manual): W [cost/m^2] per m^2 "
                        "of sideways departure from the previous plan; 0 = the paper's planner exactly "
                        "(default: the planner's own)")
    p.add_argument("--no-guard", action="store_true",
                   help="nmp without its collision guard: the argmin of the learned cost alone, as in the "
                        "paper (default: samples that hit the model's own forecast detections lose)")
    p.add_argument("--steps", type=int_in(1, 10**7), default=None,
                   help="steps per episode (default: the time limit from the ego's route)")
    p.add_argument("--fixed-durations", action="store_true",
                   help="each scenario's fixed duration (traffic_light 100 s, town 90 s, the others 60 s) "
                        "instead of a limit from the route, and no end for a blocked ego: for "
                        "comparison with runs made before the route rule")
    p.add_argument("--no-reference", action="store_true",
                   help="skip the SUMO-driver reference episodes (progress_vs_sumo stays empty)")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE",
                   help=f"a field of a closed-loop config (repeatable): sections "
                        f"{', '.join(drive_sections())}; e.g. pdm.weight_ttc=3, idm.headway=2, "
                        f"sim.collision_margin=0.1, loop.replan_hz=5 (only the sections the planner reads)")
    return p


@dataclass(frozen=True)
class Suite:
    """One suite of the command: a shipped scenario, a user's net or a user's ``.sumocfg``."""

    name: str
    net: str | None = None
    sumocfg: str | None = None

    def job(self, planner: str, checkpoint: str | None, seed: int, a: argparse.Namespace,
            commitment: float | None = None, guard: bool | None = None,
            overrides: tuple[str, ...] = ()) -> Job:
        return Job(planner, checkpoint, self.name, seed, self.net, a.routes, a.steps, commitment, guard,
                   self.sumocfg, a.fixed_durations, overrides)


def _sumocfg_suites(paths: list[str], seed: int) -> list[Suite]:
    """One suite per ``.sumocfg``, named after its file; each is read now (a missing or malformed
    file, or a window that cannot run, is a one-line error before any episode)."""
    from nmp_sumo.sim.scenarios import spec_for_sumocfg

    out: dict[str, Suite] = {}
    for p in paths:
        spec = spec_for_sumocfg(p, seed)
        cfg = spec.inputs.sumocfg
        name = cfg.name[:-len(".sumocfg")] if cfg.name.endswith(".sumocfg") else cfg.stem
        if name in out and out[name].sumocfg != str(cfg):
            raise UserError(f"--sumocfg: {out[name].sumocfg} and {cfg} would both be suite {name!r}; "
                            f"rename one")
        out[name] = Suite(name, sumocfg=str(cfg))
    return list(out.values())


def _suites(a: argparse.Namespace) -> list[Suite]:
    if a.sumocfg:
        return _sumocfg_suites(a.sumocfg, a.seed)
    if a.net:
        from nmp_sumo.sim.nets import check_sumo_file

        net = check_sumo_file(a.net, "net")
        return [Suite(net.name.split(".")[0], net=str(net))]
    if a.scenario:
        names = [a.scenario]
    else:
        names = list(SUITES) if a.suite == "all" else [s.strip() for s in a.suite.split(",") if s.strip()]
    from nmp_sumo.closedloop.suites import expand_suites
    from nmp_sumo.sim.scenarios import get_scenario

    names = expand_suites(names)

    for n in names:
        get_scenario(n)  # a one-line UserError for an unknown name
    return [Suite(n) for n in names]


def has_events(r: dict) -> bool:
    """Whether episode result ``r`` had a collision, red light, failure to yield or net exit."""
    m = r.get("metrics") or {}
    return r.get("status") == "ok" and bool(m.get("collisions") or m.get("red_light_violations")
                                            or m.get("failures_to_yield") or m.get("left_network"))


def _failure_clips(a: argparse.Namespace, suites: list[Suite], mine: list[dict], out: Path, guard) -> None:
    """``--video failures``: re-run each episode with an event in this process, with the video's
    hooks, and write a clip of each event."""
    from nmp_sumo.closedloop.video import record_failures

    by_name = {su.name: su for su in suites}
    for r in mine:
        if not has_events(r):
            continue
        job = by_name[r["suite"]].job(a.planner, a.checkpoint, r["seed"], a, a.commitment, guard)
        paths = record_failures(job, out / "videos")
        for p in paths:
            print(f"video: {p}", file=sys.stderr)
        if not paths:
            print(f"video: {a.planner} {r['suite']} seed {r['seed']}: the re-run had no event to clip",
                  file=sys.stderr)


def check_config(out: Path, sections: dict) -> None:
    """Refuse (one-line :class:`UserError`) to run into ``out`` when its ``config.json`` records
    other settings than ``sections`` (its episodes and summary would mix two configurations) or
    is not a drive config; a folder without one (or with the same settings) is accepted."""
    path = out / CONFIG_FILE
    if not path.exists():
        return
    try:
        old = read_config(path)
    except (OSError, ValueError) as e:
        raise UserError(f"{path}: unreadable ({type(e).__name__}); it records the settings of the "
                        f"episodes in {out}: repair it or use another --out") from None
    if not isinstance(old, dict) or not set(old) <= set(sections):
        names = ", ".join(old) if isinstance(old, dict) else type(old).__name__
        raise UserError(f"{path}: not a drive config (sections {names}); use another --out")
    diff = differing_keys(old, resolved_config(sections))
    if diff:
        key, was, now = diff[0]
        more = f" ({len(diff) - 1} more keys differ)" if len(diff) > 1 else ""
        raise UserError(f"--set {key}: {out} holds episodes run with {key}={_text(was)} (its {CONFIG_FILE}), "
                        f"this run has {key}={_text(now)}{more}; pass the same --set, or another --out")


def _text(v) -> str:
    return to_text(tuple(v) if isinstance(v, list) else v)


def main(argv: list[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    try:
        return _main(a)
    except UserError as e:
        print(f"error: {' '.join(str(e).split())}", file=sys.stderr)
        return 2


def _main(a: argparse.Namespace) -> int:
    check_planner(a.planner, a.checkpoint)
    check_commitment(a.planner, a.commitment)
    guard = False if a.no_guard else None
    check_guard(a.planner, guard)
    sections = resolve(a.planner, a.overrides, guard)
    mine_items = job_items(sections, a.overrides)
    ref_items = job_items(sections, a.overrides, only=READS["sumo"])  # what the SUMO driver reads
    if a.episodes < 1:
        raise UserError(f"--episodes: must be >= 1, got {a.episodes}")
    if a.workers is not None and a.workers < 1:
        raise UserError(f"--workers: must be >= 1, got {a.workers}")
    if a.routes and not a.net:
        raise UserError("--routes goes with --net")
    suites = _suites(a)
    out = Path(a.out)
    if a.seed + a.episodes - 1 > SEED_MAX:
        raise UserError(f"--seed: the last seed {a.seed} + {a.episodes} - 1 is beyond SUMO's {SEED_MAX}")
    seeds = [a.seed + k for k in range(a.episodes)]
    jobs = [su.job(a.planner, a.checkpoint, s, a, a.commitment, guard, mine_items)
            for su in suites for s in seeds]
    # an unreadable summary or episode file fails now, not after the episodes have run
    planners = {a.planner} | ({"sumo"} if not a.no_reference else set())
    check_outputs(out, [(p, su.name) for p in sorted(planners) for su in suites])
    check_config(out, sections)
    write_config(out, sections)  # before the first episode: an interrupted run records it too
    reused: list[dict] = []  # SUMO-driver episodes of an earlier run in --out (same seed and steps)
    ref_jobs: list[Job] = []
    if a.planner != "sumo" and not a.no_reference:
        for su in suites:
            old = load_episodes(out, "sumo", su.name)
            for s in seeds:
                ref_job = su.job("sumo", None, s, a, overrides=ref_items)
                r = old.get(s)
                if (r is not None and r.get("status") == "ok"
                        and reference_kind(r) == (a.steps, ref_job.time_rule, ref_items)):
                    reused.append(r)
                else:
                    ref_jobs.append(ref_job)

    def progress(r: dict) -> None:
        m = r.get("metrics", {})
        tail = (f"RC {m.get('route_completion', 0):.2f} DS {m.get('driving_score', 0):.1f} "
                f"{r.get('end_reason', '')} after {m.get('duration', 0):.0f} s"
                if r.get("status") == "ok" else f"FAILED: {r.get('reason', '')}")
        print(f"  {r['planner']:8s} {r['suite']:16s} seed {r['seed']:4d}  {tail}", file=sys.stderr, flush=True)

    all_jobs = jobs + ref_jobs
    resumed = resume_partial(out, all_jobs)  # what an interrupted run of this command finished
    if resumed:
        print(f"resuming: {len(resumed)} of {len(all_jobs)} episodes finished by an interrupted run "
              f"into {out}", file=sys.stderr)
    todo = [j for k, j in enumerate(all_jobs) if k not in resumed]

    def progress_and_keep(r: dict) -> None:
        append_partial(out, r)
        progress(r)

    if a.ray:
        fresh = run_ray(todo, a.ray, progress_and_keep)
    else:
        fresh = run_local(todo, a.workers or default_workers(), progress_and_keep)
    it = iter(fresh)
    results = [resumed[k] if k in resumed else next(it) for k in range(len(all_jobs))]
    mine, ref = results[:len(jobs)], results[len(jobs):] + reused
    if a.planner == "sumo":
        ref = mine
    attach_reference(mine, ref)
    if ref is not mine:
        attach_reference(ref, ref)
    summary = write_outputs(out, mine + (ref if a.planner != "sumo" and ref else []))
    for planner, suite in {(j.planner, j.suite) for j in all_jobs}:
        partial_path(out, planner, suite).unlink(missing_ok=True)
    if a.video == VIDEO_FIRST:
        from nmp_sumo.closedloop.video import record_episode

        for su in suites:
            job = su.job(a.planner, a.checkpoint, seeds[0], a, a.commitment, guard)
            path = out / "videos" / f"{a.planner}_{su.name}_{seeds[0]}.mp4"
            record_episode(job, path)
            print(f"video: {path}", file=sys.stderr)
    elif a.video == VIDEO_FAILURES:
        _failure_clips(a, suites, mine, out, guard)
    mine_summary = {a.planner: summary.get(a.planner, {})}
    if a.json:
        print(json_dumps(mine_summary, sort_keys=True))
    else:
        print((out / "results.md").read_text())
    ran = mine + (ref if ref is not mine else [])
    failed = sum(1 for r in ran if r.get("status") != "ok")
    if failed:
        print(f"error: {failed} of {len(ran)} episodes failed; see {out / 'episodes'}", file=sys.stderr)
        return EXIT_EPISODES_FAILED
    return 0


if __name__ == "__main__":
    sys.exit(main())
