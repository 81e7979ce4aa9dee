"""The CLI's one-line errors are for users' mistakes only: a bug's ValueError keeps its traceback,
and bench drive never swaps in random weights for a shipped checkpoint that fails its check."""

from __future__ import annotations

import shutil
from dataclasses import dataclass

import pytest

from nmp_sumo.apps import cli
from nmp_sumo.errors import UserError


@dataclass(frozen=True)
class _Cfg:
    n: int

    def __post_init__(self) -> None:
        if self.n < 0:
            raise ValueError(f"n: must be >= 0, got {self.n}")


def test_a_config_check_is_one_line_and_a_bug_is_a_traceback(monkeypatch, capsys):
    monkeypatch.setattr(cli, "_cmd_nets", lambda args: _Cfg(-1))
    assert cli.main(["nets"]) == 2
    assert capsys.readouterr().err.strip() == "error: n: must be >= 0, got -1"

    def bug(args):
        return int("not a number")  # an internal ValueError, not from a config check

    monkeypatch.setattr(cli, "_cmd_nets", bug)
    with pytest.raises(ValueError, match="invalid literal"):
        cli.main(["nets"])


def test_bench_drive_refuses_a_modified_shipped_checkpoint(monkeypatch, tmp_path):
    from nmp_sumo.apps.bench import drive as bench_drive
    from nmp_sumo.model import shipped

    d = tmp_path / "weights"
    shutil.copytree(shipped.DATA, d)
    with open(d / shipped.NAME, "r+b") as f:  # flip one byte
        f.seek(1000)
        b = f.read(1)
        f.seek(1000)
        f.write(bytes([b[0] ^ 0xFF]))
    monkeypatch.setattr(shipped, "DATA", d)
    with pytest.raises(UserError, match="checksum"):
        bench_drive.main(["--planners", "nmp", "--steps", "2"])
