"""docs/reliability.md cannot drift from the fault tests: every test it names exists, and every
test of the fault suites is named in it."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "reliability.md"
SUITES = ("test_security.py", "test_faults_kill.py", "test_faults_ray.py", "test_faults_results.py",
          "test_faults_disk.py", "test_faults_sumo.py", "test_train_errors.py", "test_bounds.py",
          "test_cli_internal_errors.py", "test_checkpoint_format.py")


def _tests_in(path: Path) -> set[str]:
    return {n.name for n in ast.parse(path.read_text()).body
            if isinstance(n, ast.FunctionDef) and n.name.startswith("test_")}


def named_tests() -> set[tuple[str, str]]:
    return set(re.findall(r"`tests/(test_\w+\.py)::(test_\w+)`", DOC.read_text()))


def test_every_named_test_exists():
    named = named_tests()
    assert len(named) >= 25
    missing = [f"{f}::{t}" for f, t in sorted(named) if t not in _tests_in(ROOT / "tests" / f)]
    assert not missing, f"docs/reliability.md names tests that do not exist: {missing}"


def test_every_fault_test_is_in_the_table():
    named = named_tests()
    absent = [f"{f}::{t}" for f in SUITES for t in sorted(_tests_in(ROOT / "tests" / f)) if (f, t) not in named]
    assert not absent, f"fault tests missing from docs/reliability.md: {absent}"
