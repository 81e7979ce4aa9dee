"""SIGKILL of ``generate`` / ``drive``: no worker survives its parent, and a re-run of generate
cleans up what the killed run left (its ``.results-*/`` folder), so the dataset equals an
uninterrupted run's; a killed worker fails its episode and generate exits 3 with the count."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from nmp_sumo.dataset.store import read_manifest

psutil = pytest.importorskip("psutil")

EXE = str(Path(sys.executable).parent / "nmp-sumo")
GEN = ["generate", "--scenario", "priority_yield", "--seed", "0", "--preset", "tiny", "--duration", "4",
       "--egos", "1", "--episodes", "2"]


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)


def _workers(parent: psutil.Process) -> list[psutil.Process]:
    """The parent's multiprocessing workers (spawned children, not the resource tracker)."""
    out = []
    for c in parent.children(recursive=True):
        try:
            cmd = " ".join(c.cmdline())
        except psutil.Error:
            continue
        if "spawn_main" in cmd and "resource_tracker" not in cmd:
            out.append(c)
    return out


def _wait_for_workers(proc: subprocess.Popen, n: int, timeout: float = 180.0) -> list[psutil.Process]:
    parent = psutil.Process(proc.pid)
    deadline = time.time() + timeout
    while time.time() < deadline and proc.poll() is None:
        ws = _workers(parent)
        if len(ws) >= n:
            return ws
        time.sleep(0.1)
    raise AssertionError(f"fewer than {n} workers started")


def _alive(p: psutil.Process) -> bool:
    try:
        return p.is_running() and p.status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False


def _kill_parent_and_wait(proc: subprocess.Popen, watched: list[psutil.Process], within: float = 5.0) -> list:
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    deadline = time.time() + within
    while time.time() < deadline and any(_alive(p) for p in watched):
        time.sleep(0.1)
    return [p.pid for p in watched if _alive(p)]


def _tree(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


@pytest.mark.slow
def test_sigkill_of_generate_leaves_no_worker_and_a_rerun_equals_an_uninterrupted_run(tmp_path):
    ref = tmp_path / "ref"
    assert _run(*GEN, "--out", str(ref), "--workers", "2").returncode == 0
    out = tmp_path / "killed"
    proc = subprocess.Popen([EXE, *GEN, "--out", str(out), "--workers", "2"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    workers = _wait_for_workers(proc, 2)
    watched = [w for w in psutil.Process(proc.pid).children(recursive=True)]  # the tracker too
    time.sleep(2.0)  # into the episodes
    survivors = _kill_parent_and_wait(proc, watched)
    assert not survivors, f"workers outlived their parent: {survivors}"
    assert {w.pid for w in workers} <= {p.pid for p in watched}
    assert list(out.glob(".results-*")), "the killed run left no .results-* folder: nothing to clean up"
    # a re-run in which one worker is killed: its episode fails, the run says so and exits 3
    proc = subprocess.Popen([EXE, *GEN, "--out", str(out), "--workers", "1"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    first = _wait_for_workers(proc, 1)[0]
    time.sleep(1.0)
    first.kill()
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 3, err[-2000:]
    assert err.strip().splitlines()[-1] == f"error: 1 of 2 episodes failed; see {out / 'manifest.json'}"
    reasons = [e["reason"] for e in read_manifest(out)["episodes"].values() if e["status"] != "ok"]
    assert len(reasons) == 1 and "killed by signal 9" in reasons[0]
    assert not list(out.glob(".results-*"))  # the stale folder of the SIGKILLed run is gone
    # and once more: the failed episode is redone, the tree is the uninterrupted run's
    assert _run(*GEN, "--out", str(out), "--workers", "2").returncode == 0
    got, want = _tree(out), _tree(ref)
    # the manifest records the command, whose --out differs
    got["manifest.json"] = got["manifest.json"].replace(str(out).encode(), str(ref).encode())
    assert got == want


def test_sigkill_of_drive_leaves_no_worker(tmp_path):
    proc = subprocess.Popen([EXE, "drive", "--planner", "sumo", "--scenario", "priority_yield", "--episodes",
                             "2", "--seed", "0", "--out", str(tmp_path / "run"), "--workers", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers = _wait_for_workers(proc, 2)
    watched = psutil.Process(proc.pid).children(recursive=True)
    time.sleep(1.0)
    survivors = _kill_parent_and_wait(proc, watched)
    assert not survivors, f"workers outlived their parent: {survivors}"
    assert {w.pid for w in workers} <= {p.pid for p in watched}
