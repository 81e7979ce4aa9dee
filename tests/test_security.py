"""No code runs from a checkpoint: every load is ``torch.load(weights_only=True)``, a crafted
pickle is refused with one line naming the file, and a structurally wrong checkpoint is a one-line
:class:`UserError` naming the missing key, not a ``KeyError``."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import torch

from nmp_sumo.apps.cli import main as cli_main
from nmp_sumo.config import get_preset
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.errors import UserError
from nmp_sumo.model.checkpoint import REQUIRED_KEYS, checkpoint_kind, load_checkpoint, read_checkpoint
from nmp_sumo.model.config import TrainConfig, apply_overrides
from nmp_sumo.model.shipped import shipped_checkpoint
from nmp_sumo.training.train import train

torch.set_num_threads(1)


class _Payload:
    """Unpickling this calls ``os.system(cmd)``: what a malicious checkpoint does."""

    def __init__(self, cmd: str) -> None:
        self.cmd = cmd

    def __reduce__(self):
        return (os.system, (self.cmd,))


def _malicious(tmp_path: Path) -> tuple[Path, Path]:
    """(a .pt whose unpickling would create ``marker``, marker)."""
    marker = tmp_path / "PAYLOAD_RAN"
    ck = tmp_path / "evil.pt"
    torch.save({"preset": {}, "train_cfg": {}, "step": 0, "map_channels": 0, "in_channels": 0,
                "model": _Payload(f"touch {marker}")}, ck)
    return ck, marker


def test_the_payload_is_real(tmp_path):
    """Guards the test below: the crafted file does run its payload when code is allowed."""
    ck, marker = _malicious(tmp_path)
    torch.load(ck, weights_only=False)
    assert marker.exists()


def test_a_malicious_checkpoint_is_refused_and_its_payload_does_not_run(tmp_path):
    ck, marker = _malicious(tmp_path)
    for load in (read_checkpoint, load_checkpoint, checkpoint_kind):
        with pytest.raises(UserError) as e:
            load(ck)
        msg = str(e.value)
        assert str(ck) in msg and "refused" in msg and "posix.system" in msg and "\n" not in msg
    assert not marker.exists()


@pytest.mark.parametrize("command", ["eval", "drive"])
def test_eval_and_drive_refuse_a_malicious_checkpoint_with_exit_2(tmp_path, capsys, command):
    ck, marker = _malicious(tmp_path)
    if command == "eval":
        argv = ["eval", "--checkpoint", str(ck), "--data", "synthetic:2", "--out", str(tmp_path / "o")]
    else:
        argv = ["drive", "--planner", "nmp", "--checkpoint", str(ck), "--scenario", "traffic_light",
                "--episodes", "1", "--seed", "0", "--out", str(tmp_path / "o"), "--workers", "1"]
    assert cli_main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and str(ck) in err and "refused" in err
    assert not marker.exists()
    assert not (tmp_path / "o").exists()  # refused before anything ran


def test_the_shipped_checkpoint_loads_weights_only():
    ck = torch.load(shipped_checkpoint(), map_location="cpu", weights_only=True)
    assert set(REQUIRED_KEYS) <= set(ck)
    assert checkpoint_kind(shipped_checkpoint()) == "nmp"


def test_a_training_checkpoint_with_optimizer_scheduler_and_rng_loads_weights_only(tmp_path):
    cfg = TrainConfig(preset="tiny", batch_size=2, steps=2, lr=1e-3, warmup_steps=1, val_every=0,
                      ckpt_every=0, progress=False, tensorboard=False)
    cfg = apply_overrides(cfg, ["loss.num_negatives=16"])
    train(cfg, SyntheticDataset(get_preset("tiny"), 4, seed=0), None, tmp_path / "run")
    ck = torch.load(tmp_path / "run" / "last.pt", map_location="cpu", weights_only=True)
    assert ck["step"] == 2
    assert ck["optimizer"]["state"] and ck["scheduler"]["last_epoch"] == 2
    assert isinstance(ck["rng"]["torch"], torch.Tensor)
    assert load_checkpoint(tmp_path / "run" / "last.pt")[3] == 2


def _shipped_dict() -> dict:
    return torch.load(shipped_checkpoint(), map_location="cpu", weights_only=True)


@pytest.mark.parametrize("case, missing", [
    ("bare state_dict", "train_cfg"),
    ("no train_cfg", "train_cfg"),
    ("no model", "model"),
])
def test_a_structurally_wrong_checkpoint_names_the_file_and_the_missing_key(tmp_path, case, missing):
    ck = _shipped_dict()
    obj = ck["model"] if case == "bare state_dict" else {k: v for k, v in ck.items() if k != missing}
    path = tmp_path / "wrong.pt"
    torch.save(obj, path)
    for load in (load_checkpoint, checkpoint_kind):
        with pytest.raises(UserError) as e:
            load(path)
        msg = str(e.value)
        assert str(path) in msg and repr(missing) in msg and "\n" not in msg
    if case == "bare state_dict":
        assert "bare state_dict" in msg


def test_weights_that_do_not_fit_the_model_are_one_line(tmp_path):
    ck = _shipped_dict()
    ck["model"] = {k: v for k, v in ck["model"].items() if not k.startswith("block1.")}
    path = tmp_path / "cut.pt"
    torch.save(ck, path)
    with pytest.raises(UserError) as e:
        load_checkpoint(path)
    assert str(path) in str(e.value) and "block1." in str(e.value) and "\n" not in str(e.value)


def test_eval_of_a_bare_state_dict_is_exit_2_not_a_keyerror(tmp_path, capsys):
    path = tmp_path / "bare.pt"
    torch.save(_shipped_dict()["model"], path)
    assert cli_main(["eval", "--checkpoint", str(path), "--data", "synthetic:2", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(path) in err and "'train_cfg'" in err
