"""OS faults are one line naming the path, exit 2, and leave no partial file: an output path under
a file, an output path that is a folder, a full disk (a small tmpfs; skipped where mounting is
not allowed)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from cli_checks import assert_one_line_error

EXE = str(Path(sys.executable).parent / "nmp-sumo")
SIM = [EXE, "simulate", "--scenario", "priority_yield", "--seed", "0", "--steps", "30"]


def test_an_output_path_under_a_file_or_that_is_a_folder(tmp_path):
    f = tmp_path / "file"
    f.write_text("x")
    assert_one_line_error(subprocess.run([*SIM, "--log", str(f / "a.parquet")], capture_output=True, text=True),
              str(f))
    d = tmp_path / "log.parquet"
    d.mkdir()
    assert_one_line_error(subprocess.run([*SIM, "--log", str(d)], capture_output=True, text=True), str(d), "directory")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "log.parquet"]  # no temp left


@pytest.fixture
def full_disk(tmp_path):
    mnt = tmp_path / "small"
    mnt.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({r.stderr.strip() or r.returncode})")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


def test_a_full_disk_is_one_line_and_leaves_nothing(full_disk):
    (full_disk / "filler").write_bytes(b"\0" * 60_000)  # leave a few kB
    proc = subprocess.run([*SIM, "--log", str(full_disk / "a.parquet")], capture_output=True, text=True)
    assert_one_line_error(proc, "No space left on device")
    assert sorted(p.name for p in full_disk.iterdir()) == ["filler"]
