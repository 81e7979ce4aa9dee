"""The trained planner that ships inside the package: ``nmp_sumo/model/weights/nmp_cpu.pt``.

It is loaded only through :func:`shipped_checkpoint`, which checks the file against the sha256
recorded beside it (``nmp_cpu.pt.sha256``); a mismatched or missing file is a one-line error.
How it was made (command, data seeds, time) is in docs/results.md and in ``nmp_cpu.json``.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from nmp_sumo.errors import UserError

DATA = Path(__file__).resolve().parent / "weights"
NAME = "nmp_cpu.pt"


def shipped_checkpoint() -> Path:
    """The verified path of the shipped cpu-preset NMP checkpoint."""
    path = DATA / NAME
    want_file = DATA / f"{NAME}.sha256"
    if not path.is_file() or not want_file.is_file():
        raise UserError(f"{path}: the shipped checkpoint is missing (reinstall nmp-sumo, or pass --checkpoint)")
    want = want_file.read_text().split()[0]
    got = hashlib.sha256(path.read_bytes()).hexdigest()
    if got != want:
        raise UserError(f"{path}: checksum {got[:12]}... does not match the shipped {want[:12]}... "
                        "(a modified or corrupt file; reinstall nmp-sumo, or pass --checkpoint)")
    return path
