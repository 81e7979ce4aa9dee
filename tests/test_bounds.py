"""Counts and seeds out of range are one-line usage errors (exit 2) before any work starts: a
typo of --episodes cannot fill memory, a seed SUMO cannot take is not passed to it, a negative
--steps is not accepted, and --workers 0 means nothing in generate as in drive."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
from cli_checks import assert_one_line_error

EXE = str(Path(sys.executable).parent / "nmp-sumo")
GEN = ["generate", "--scenario", "priority_yield", "--preset", "tiny", "--out", "{tmp}/d"]
DRIVE = ["drive", "--planner", "acc", "--scenario", "priority_yield", "--out", "{tmp}/r"]
SIM = ["simulate", "--scenario", "priority_yield", "--log", "{tmp}/a.parquet"]
CASES = [
    (GEN + ["--episodes", "100000000000", "--seed", "0"], "--episodes"),
    (GEN + ["--episodes", "1", "--seed", "0", "--workers", "0"], "--workers"),
    (GEN + ["--episodes", "1", "--seed", "-1"], "--seed"),
    (DRIVE + ["--episodes", "100000000000", "--seed", "0"], "--episodes"),
    (DRIVE + ["--episodes", "1", "--seed", "0", "--steps", "-5"], "--steps"),
    (DRIVE + ["--episodes", "1", "--seed", "99999999999"], "--seed"),
    (DRIVE + ["--episodes", "3", "--seed", "2147483646"], "beyond SUMO"),
    (SIM + ["--seed", "99999999999"], "--seed"),
    (SIM + ["--seed", "0", "--steps", "-5"], "--steps"),
]


@pytest.mark.parametrize("args,word", CASES, ids=[f"{c[0][0]}-{w}-{i}" for i, (c, w) in enumerate(CASES)])
def test_out_of_range_is_one_line_before_any_work(tmp_path, args, word):
    t0 = time.perf_counter()
    proc = subprocess.run([EXE, *[a.format(tmp=tmp_path) for a in args]], capture_output=True, text=True,
                          timeout=120)
    assert_one_line_error(proc, word)
    assert time.perf_counter() - t0 < 60  # refused up front, not after a run
    assert not any(tmp_path.iterdir())  # nothing written
