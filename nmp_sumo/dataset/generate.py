"""``nmp-sumo generate``: demonstration datasets from SUMO, resumable, in parallel, on Ray if asked.

    nmp-sumo generate --scenario town --episodes 8 --seed 0 --out data/town --workers 2
    nmp-sumo generate --net my.net.xml --episodes 4 --seed 1 --out data/mine --ray local

Each episode is one job: SUMO runs with human drivers, the log is written, the samples are
rendered and written as a shard (both atomically), then the parent records the files with their
checksums, and the time window the episode ran in, in the manifest.  Locally every job runs in
its own process (libsumo allows one simulation per process), so a crashed or killed worker fails
only its episode; with ``--ray`` each episode is a Ray task whose files come back to the driver.
Re-running the same command skips finished episodes, redoes failed or partial ones, and changes
no byte when everything is done; the workers die with the command, and a re-run after a kill
removes what the killed run left.

Exit code 0 when every episode succeeded; 3 when some failed (one line ``error: F of N episodes
failed; see OUT/manifest.json`` on stderr, the manifest still written); 2 for a user's mistake.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import re
import shlex
import shutil
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nmp_sumo.config import get_preset
from nmp_sumo.dataset.build import DatasetConfig, resolve_source, run_and_sample
from nmp_sumo.dataset.store import (FORMAT_VERSION, episode_name, file_record, read_manifest, sha256_file,
                                    write_manifest)
from nmp_sumo.errors import ArgumentParser, MAX_EPISODES, SEED_MAX, UserError, int_in
from nmp_sumo.jsonio import dumps as json_dumps
from nmp_sumo.parallel import init_ray, worker_process
from nmp_sumo.sensors.lidar.sensor import LidarConfig
from nmp_sumo.fileio import atomic_write_bytes
from nmp_sumo.sim.log import read_log
from nmp_sumo.sim.nets import nets_root
from nmp_sumo.sensors.hdmap.channels import ROUTE_LANES, ROUTE_LANES_BEFORE
from nmp_sumo.sensors.renderer import MAP_CHANNELS, lidar_for_preset

SPLITS = ("train", "val", "test")


@dataclass(frozen=True)
class Job:
    index: int
    source: str
    routes: str | None
    seed: int
    preset: str
    cfg: dict
    out: str


def episode_seed(seed: int, index: int) -> int:
    """The episode's own seed, from the command's seed and the episode index."""
    return int(np.random.SeedSequence([int(seed), int(index)]).generate_state(1)[0] % (2 ** 31 - 1))


def episode_split(split: str, seed: int, index: int) -> str:
    """``auto``: 80 / 10 / 10 % train / val / test by a hash of (seed, episode); else the name."""
    if split != "auto":
        return split
    u = np.random.default_rng(np.random.SeedSequence([int(seed), int(index), 99])).random()
    return "train" if u < 0.8 else ("val" if u < 0.9 else "test")


def _portable(p: Path) -> str:
    """A net path as the manifest stores it: relative to the bundled nets when it is one."""
    p = Path(p).resolve()
    try:
        return "sumo_nets/" + str(p.relative_to(nets_root().resolve()))
    except ValueError:
        return str(p)


def run_job(job: Job) -> dict:
    """Do one episode; write its files under ``job.out``; return its manifest record."""
    out = Path(job.out)
    name = episode_name(job.index)
    ep_dir = out / "episodes"
    ep_dir.mkdir(parents=True, exist_ok=True)
    log_path = ep_dir / f"{name}.log.parquet"
    shard_path = ep_dir / f"{name}.shard.zip"
    preset = get_preset(job.preset)
    cfg = DatasetConfig(**{**job.cfg, "ego_classes": tuple(job.cfg["ego_classes"])})
    rec = {"source": job.source, "seed": job.seed, "status": "error", "reason": "", "samples": 0}
    try:
        status, reason, count, net = run_and_sample(job.source, job.seed, preset, cfg, log_path, shard_path,
                                                    job.routes)
        if status != "ok":
            rec["reason"] = reason
            return rec
        rec.update(status="ok", samples=count, net=_portable(net),
                   files={"log": file_record(log_path, out), "shard": file_record(shard_path, out)})
        # the time window the episode ran in: begin, end [s], warm-up [s], vehicles at the ego's departure
        rec["window"] = read_log(log_path).meta["episode"]["window"]
    except UserError as e:
        rec["reason"] = str(e)
    except Exception as e:  # any other failure of this episode ends only this episode
        rec["reason"] = f"{type(e).__name__}: {' '.join(str(e).split())[:300]}"
        traceback.print_exc(file=sys.stderr)
    return rec


def _worker(job: Job, result_path: str) -> None:
    rec = run_job(job)
    data = json_dumps(rec, sort_keys=True).encode()
    atomic_write_bytes(Path(result_path), lambda tmp: Path(tmp).write_bytes(data))


def _ray_job(job: Job) -> tuple[dict, dict[str, bytes]]:
    """On a Ray worker: run the episode in a scratch folder and send its files back."""
    with tempfile.TemporaryDirectory() as d:
        local = Job(**{**job.__dict__, "out": d})
        rec = run_job(local)
        files = {}
        for r in (rec.get("files") or {}).values():
            files[r["name"]] = (Path(d) / r["name"]).read_bytes()
        return rec, files


class _Progress:
    def __init__(self, total: int, done: int, samples: int) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=total, initial=done, unit="episode", desc="generate", dynamic_ncols=True,
                        disable=None)
        self.samples = samples
        self.t0 = time.time()
        self.new = 0

    def update(self, rec: dict) -> None:
        self.samples += rec.get("samples", 0)
        self.new += rec.get("samples", 0)
        rate = self.new / max(time.time() - self.t0, 1e-9)
        self.bar.set_postfix(samples=self.samples, samples_per_s=f"{rate:.1f}")
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


def _manifest_header(args, preset_name: str, cfg: DatasetConfig, lidar: LidarConfig, command: str) -> dict:
    preset = get_preset(preset_name)
    return {
        "format_version": FORMAT_VERSION,
        "command": command,
        "preset": preset.to_dict(),
        "config": cfg.to_dict(),
        "lidar": {k: (list(v) if isinstance(v, tuple) else v) for k, v in lidar.__dict__.items()},
        "map_channels": MAP_CHANNELS,
        "route_lanes": ROUTE_LANES,
        "sources": args.sources,
        "seed": args.seed,
    }


def _is_done(out: Path, rec: dict | None) -> bool:
    if not rec or rec.get("status") != "ok":
        return False
    for r in rec.get("files", {}).values():
        p = out / r["name"]
        if not p.is_file() or p.stat().st_size != r["size"] or sha256_file(p) != r["sha256"]:
            return False
    return True


def generate(args: argparse.Namespace, command: str) -> dict:
    out = Path(args.out)
    preset = get_preset(args.preset)
    cfg = DatasetConfig(duration=args.duration, stride=args.stride, egos=args.egos)
    header = json.loads(json_dumps(_manifest_header(args, preset.name, cfg, lidar_for_preset(preset), command)))
    manifest = {**header, "episodes": {}}
    if (out / "manifest.json").is_file():
        old = read_manifest(out)
        for k in ("preset", "config", "lidar", "map_channels", "route_lanes", "sources", "seed"):
            if old.get(k, ROUTE_LANES_BEFORE if k == "route_lanes" else None) != header[k]:
                raise UserError(f"{out}: made by a different command (its {k} differs); use another "
                                f"--out, or the original command: {old.get('command')}")
        manifest["episodes"] = dict(old.get("episodes", {}))
    out.mkdir(parents=True, exist_ok=True)
    remove_leftovers(out)
    jobs = []
    for i in range(args.episodes):
        name = episode_name(i)
        if _is_done(out, manifest["episodes"].get(name)):
            continue
        src = args.sources[i % len(args.sources)]
        jobs.append(Job(i, src, args.routes, episode_seed(args.seed, i), preset.name, cfg.to_dict(), str(out)))
    done = args.episodes - len(jobs)
    prog = _Progress(args.episodes, done, sum(r.get("samples", 0) for r in manifest["episodes"].values()))

    def record(job: Job, rec: dict) -> None:
        rec["split"] = episode_split(args.split, args.seed, job.index)
        manifest["episodes"][episode_name(job.index)] = rec
        write_manifest(out, manifest)
        prog.update(rec)
        if rec["status"] != "ok":
            prog.bar.write(f"episode {episode_name(job.index)} failed: {rec['reason']}")

    if jobs:
        if args.ray:
            _run_ray(jobs, args.ray, out, record)
        else:
            _run_local(jobs, max(1, args.workers), out, record)
    elif not (out / "manifest.json").is_file():
        write_manifest(out, manifest)
    prog.close()
    return manifest


_RESULTS = re.compile(r"\.results-(\d+)-")


def remove_leftovers(out: Path) -> None:
    """Remove what a killed run into ``out`` left: half-written files (``.*.tmp``) and the
    ``.results-<pid>-*/`` folder of a run whose process is gone (a live run's is kept)."""
    for d in (out, out / "episodes"):
        for tmp in d.glob(".*.tmp") if d.is_dir() else []:
            tmp.unlink(missing_ok=True)
    for d in out.glob(".results-*"):
        m = _RESULTS.match(d.name)
        if m and int(m.group(1)) != os.getpid() and _alive(int(m.group(1))):
            continue
        shutil.rmtree(d, ignore_errors=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def _run_local(jobs: list[Job], workers: int, out: Path, record) -> None:
    ctx = mp.get_context("spawn")
    res_dir = Path(tempfile.mkdtemp(prefix=f".results-{os.getpid()}-", dir=out))
    pending = list(jobs)
    running: dict[int, tuple[Job, mp.Process, Path]] = {}
    try:
        while pending or running:
            while pending and len(running) < workers:
                job = pending.pop(0)
                rp = res_dir / f"{job.index}.json"
                p = worker_process(ctx, _worker, (job, str(rp)))  # dies with this process
                p.start()
                running[job.index] = (job, p, rp)
            time.sleep(0.05)
            for idx in list(running):
                job, p, rp = running[idx]
                if p.is_alive():
                    continue
                p.join()
                del running[idx]
                if p.exitcode == 0 and rp.is_file():
                    rec = json.loads(rp.read_text())
                else:
                    how = f"killed by signal {-p.exitcode}" if (p.exitcode or 0) < 0 else f"exit code {p.exitcode}"
                    rec = {"source": job.source, "seed": job.seed, "status": "error", "samples": 0,
                           "reason": f"worker process died ({how})"}
                record(job, rec)
    finally:
        for job, p, _ in running.values():
            p.kill()
        for job, p, _ in running.values():
            p.join()
        shutil.rmtree(res_dir, ignore_errors=True)


def _run_ray(jobs: list[Job], address: str, out: Path, record) -> None:
    ray = init_ray(address)
    task = ray.remote(num_cpus=1, max_retries=0)(_ray_job)
    refs = {task.remote(j): j for j in jobs}
    while refs:
        ready, _ = ray.wait(list(refs), num_returns=1)
        job = refs.pop(ready[0])
        try:
            rec, files = ray.get(ready[0])
            for name, data in files.items():
                atomic_write_bytes(out / name, lambda tmp, d=data: Path(tmp).write_bytes(d))
        except Exception as e:  # the task's worker died: that episode failed
            rec = {"source": job.source, "seed": job.seed, "status": "error", "samples": 0,
                   "reason": f"Ray task failed: {type(e).__name__}"}
        record(job, rec)


def build_parser() -> argparse.ArgumentParser:
    p = ArgumentParser(prog="nmp-sumo generate", description=__doc__.splitlines()[0])
    p.add_argument("--scenario", action="append", default=[], help="a shipped scenario (repeatable)")
    p.add_argument("--net", action="append", default=[], help="any SUMO net (repeatable)")
    p.add_argument("--sumocfg", action="append", default=[], help="a .sumocfg (repeatable)")
    p.add_argument("--routes", default=None, help="demand for --net (default: random trips)")
    p.add_argument("--episodes", type=int_in(1, MAX_EPISODES), required=True, help="episodes in all, dealt round-robin over the sources")
    p.add_argument("--seed", type=int_in(0, SEED_MAX), required=True)
    p.add_argument("--out", required=True, help="dataset directory")
    p.add_argument("--preset", default="cpu", help="paper | cpu | tiny (grid, sweeps, sensor)")
    p.add_argument("--split", default="auto", choices=("auto",) + SPLITS,
                   help="auto: 80/10/10 by episode; or put every episode in one split")
    p.add_argument("--duration", type=float, default=DatasetConfig.duration, help="[s] per episode")
    p.add_argument("--stride", type=int_in(1, 10**6), default=DatasetConfig.stride, help="[steps] between samples of an ego")
    p.add_argument("--egos", type=int_in(1, 1000), default=DatasetConfig.egos, help="egos per episode")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int_in(1, 1024), default=max(1, (os.cpu_count() or 2) // 1),
                   help="local processes (one SUMO each)")
    g.add_argument("--ray", default=None, metavar="ADDRESS", help="'local', 'auto' or a Ray address")
    return p


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)
    args.sources = ([f"scenario:{s}" for s in args.scenario] + [f"net:{Path(n).resolve()}" for n in args.net]
                    + [f"sumocfg:{Path(c).resolve()}" for c in args.sumocfg])
    if not args.sources:
        raise UserError("generate: give at least one --scenario, --net or --sumocfg")
    if args.episodes < 1:
        raise UserError(f"--episodes: must be >= 1, got {args.episodes}")
    for src in args.sources:  # fail fast, in the parent, on a bad source
        resolve_source(src, episode_seed(args.seed, 0), args.routes)
    command = "nmp-sumo generate " + " ".join(shlex.quote(a) for a in argv)
    manifest = generate(args, command)
    eps = manifest["episodes"]
    ok = [e for e in eps.values() if e["status"] == "ok"]
    failed = {k: e["reason"] for k, e in sorted(eps.items()) if e["status"] != "ok"}
    print(f"{len(ok)}/{args.episodes} episodes, {sum(e['samples'] for e in ok)} samples in {args.out}")
    for k, r in failed.items():
        print(f"  episode {k} failed: {r}")
    if failed:
        print(f"error: {len(failed)} of {len(eps)} episodes failed; see {Path(args.out) / 'manifest.json'}",
              file=sys.stderr)
        return 3
    return 0
