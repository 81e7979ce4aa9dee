"""Checkpoints carry a format version: this version writes FORMAT_VERSION, reads format 1 files
that hold every key, and refuses a newer format or a file without model_kind in one line."""

from __future__ import annotations

import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.errors import UserError
from nmp_sumo.model.checkpoint import FORMAT_VERSION, export_checkpoint, load_checkpoint, read_checkpoint
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.shipped import shipped_checkpoint
from nmp_sumo.training.train import train


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmt")
    cfg = TrainConfig(preset="tiny", steps=1, batch_size=2, val_every=0, ckpt_every=0,
                      tensorboard=False, progress=False)
    train(cfg, SyntheticDataset(get_preset("tiny"), 4), None, d / "run")
    return d


def test_written_and_shipped_checkpoints_carry_the_format(run):
    assert read_checkpoint(run / "run" / "last.pt")["format_version"] == FORMAT_VERSION
    out = export_checkpoint(run / "run" / "last.pt", run / "exported.pt")
    assert read_checkpoint(out)["format_version"] == FORMAT_VERSION
    assert read_checkpoint(shipped_checkpoint())["format_version"] == FORMAT_VERSION


def test_a_format_1_file_with_every_key_loads_and_others_are_refused(run):
    ck = read_checkpoint(run / "run" / "last.pt")
    v1 = {k: v for k, v in ck.items() if k != "format_version"}
    torch.save(v1, run / "v1.pt")
    assert load_checkpoint(run / "v1.pt")[3] == 1
    torch.save({**ck, "format_version": FORMAT_VERSION + 1}, run / "future.pt")
    with pytest.raises(UserError, match=r"future\.pt has format version 3"):
        read_checkpoint(run / "future.pt")
    torch.save({k: v for k, v in v1.items() if k != "model_kind"}, run / "nokind.pt")
    with pytest.raises(UserError, match=r"nokind\.pt lacks the key 'model_kind'"):
        load_checkpoint(run / "nokind.pt")
