"""Checks shared by the tests of the command line's error contract."""

from __future__ import annotations


def assert_one_line_error(proc, *words: str) -> str:
    """The finished command exited 2 with exactly one ``error: ...`` line on stderr that holds
    every one of ``words``; returns that line."""
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]
