"""Training's bad inputs are one-line errors with exit 2: no silent default for --steps 0, no
checkpoint of non-finite weights, no traceback for an empty train split."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from cli_checks import assert_one_line_error

EXE = str(Path(sys.executable).parent / "nmp-sumo")
TINY = ["--data", "synthetic:8", "--preset", "tiny", "--set", "tensorboard=false",
        "--set", "progress=false", "--set", "val_every=0", "--set", "batch_size=2"]


def _train(tmp_path, *args):
    return subprocess.run([EXE, "train", *TINY, "--out", str(tmp_path / "run"), *args],
                          capture_output=True, text=True, timeout=600)


def test_steps_zero_is_an_error_not_the_default(tmp_path):
    assert_one_line_error(_train(tmp_path, "--steps", "0"), "steps")
    assert not (tmp_path / "run" / "last.pt").exists()


def test_non_finite_settings_are_refused(tmp_path):
    assert_one_line_error(_train(tmp_path, "--steps", "1", "--set", "lr=inf"), "lr", "finite")
    assert_one_line_error(_train(tmp_path, "--steps", "1", "--set", "loss.gamma=nan"), "gamma", "finite")


def test_weights_that_overflow_are_not_saved(tmp_path):
    """lr = 1e39 is finite in Python but the first AdamW step overflows float32 weights."""
    proc = _train(tmp_path, "--steps", "2", "--set", "lr=1e39", "--set", "warmup_steps=0",
                  "--set", "ckpt_every=0")
    assert_one_line_error(proc, "non-finite", "step 1")
    assert not (tmp_path / "run" / "last.pt").exists()


def test_an_empty_train_split_is_one_line(tmp_path):
    data = tmp_path / "data"
    subprocess.run([EXE, "generate", "--scenario", "priority_yield", "--seed", "0", "--preset", "tiny",
                    "--duration", "3", "--egos", "1", "--episodes", "1", "--split", "test",
                    "--out", str(data), "--workers", "1"], check=True, capture_output=True, timeout=600)
    proc = subprocess.run([EXE, "train", "--data", str(data), "--preset", "tiny", "--steps", "1",
                           "--out", str(tmp_path / "run")], capture_output=True, text=True, timeout=600)
    assert_one_line_error(proc, "no training samples")
