"""Training loop: overfitting, resume, DDP under torchrun, and the clear errors."""

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.training.train import NonFiniteLoss, train
from nmp_sumo.training.batches import StepBatches
from nmp_sumo.training.cli import main
from nmp_sumo.model.config import TrainConfig, apply_overrides
from nmp_sumo.model.checkpoint import load_checkpoint

torch.set_num_threads(1)
ROOT = Path(__file__).resolve().parents[1]
TINY = get_preset("tiny")


def quick(**kw) -> TrainConfig:
    base = TrainConfig(preset="tiny", batch_size=2, steps=6, lr=1e-3, warmup_steps=2,
                       val_every=0, ckpt_every=0, progress=False, tensorboard=False)
    cfg = dataclasses.replace(base, **kw)
    return apply_overrides(cfg, ["loss.num_negatives=32"])


def losses(run: Path) -> list[float]:
    return [json.loads(line)["total"] for line in open(run / "losses.jsonl")]


def test_overfits_a_batch_of_four():
    cfg = apply_overrides(quick(batch_size=4, steps=300, lr=3e-3, warmup_steps=10),
                          ["loss.num_negatives=64", "loss.beta=1"])
    res = train(cfg, SyntheticDataset(TINY, 4, seed=0), None, Path(os.environ.get("TMPDIR", "/tmp")) /
                f"overfit_{os.getpid()}")
    recs = [json.loads(line) for line in open(res.out_dir / "losses.jsonl")]
    for key in ("total", "cls", "reg", "planning"):
        first = np.mean([r[key] for r in recs[:3]])
        last = np.mean([r[key] for r in recs[-10:]])
        assert last < first / 10, (key, first, last)


class _InterruptedDataset(SyntheticDataset):
    """Raises KeyboardInterrupt at the ``limit``-th item (a run killed mid-way)."""

    limit = 10 ** 9

    def __getitem__(self, i):
        self.limit -= 1
        if self.limit < 0:
            raise KeyboardInterrupt
        return super().__getitem__(i)


def test_resume_reproduces_the_uninterrupted_run(tmp_path):
    ds = SyntheticDataset(TINY, 6, seed=3)
    full = train(quick(steps=6), ds, None, tmp_path / "full")
    cut = _InterruptedDataset(TINY, 6, seed=3)
    cut.limit = 4 * 2  # four steps of batch 2, then the fifth step's data is never read
    with pytest.raises(KeyboardInterrupt):
        train(quick(steps=6, ckpt_every=3), cut, None, tmp_path / "cut")
    assert load_checkpoint(tmp_path / "cut" / "last.pt")[3] == 3
    assert len(losses(tmp_path / "cut")) == 4  # step 4 was logged after the last checkpoint
    with open(tmp_path / "cut" / "losses.jsonl", "a") as f:
        f.write('{"step": 5, "tot')  # and a line torn by the kill
    res = train(quick(steps=6, ckpt_every=3), ds, None, tmp_path / "cut", resume=True)
    assert res.step == 6
    steps = [json.loads(line)["step"] for line in open(tmp_path / "cut" / "losses.jsonl")]
    assert steps == [1, 2, 3, 4, 5, 6]  # each step once: the resume wrote 4 again, not twice
    assert losses(tmp_path / "cut") == full.losses  # bit-identical
    model, preset, cfg, step = load_checkpoint(tmp_path / "cut" / "last.pt")
    assert step == 6 and preset.name == "tiny" and cfg.steps == 6
    a = load_checkpoint(tmp_path / "full" / "last.pt")[0].state_dict()
    for k, v in model.state_dict().items():
        assert torch.equal(v, a[k]), k


def test_ddp_two_processes_match_one(tmp_path):
    args = ["--data", "synthetic:8", "--preset", "tiny", "--steps", "4", "--set", "batch_size=4",
            "--set", "val_every=0", "--set", "progress=false", "--set", "tensorboard=false",
            "--set", "loss.num_negatives=32", "--set", "ckpt_every=0",
            # fp32: on a CPU with bf16 units "auto" trains in bf16, whose rounding differs between
            # a batch of 4 and two of 2 by more than the 1e-4 this test holds DDP to
            "--set", "precision=fp32"]
    env = dict(os.environ, OMP_NUM_THREADS="1", PYTHONPATH=str(ROOT))
    torchrun = Path(sys.executable).parent / "torchrun"
    subprocess.run([str(torchrun), "--nproc_per_node", "2", "--master_port", str(29500 + os.getpid() % 1000),
                    str(ROOT / "training/train.py"), *args, "--out", str(tmp_path / "ddp")],
                   check=True, env=env, cwd=tmp_path, timeout=120, capture_output=True)
    assert main([*args, "--out", str(tmp_path / "one")]) == 0
    np.testing.assert_allclose(losses(tmp_path / "ddp"), losses(tmp_path / "one"), rtol=1e-4)


def test_unknown_set_key_is_named():
    with pytest.raises(UserError, match="'lrr'"):
        apply_overrides(TrainConfig(), ["lrr=1"])
    with pytest.raises(UserError, match="loss.gamm"):
        apply_overrides(TrainConfig(), ["loss.gamm=1"])
    with pytest.raises(UserError, match="violation_weight: must be >= 0, got -1"):
        apply_overrides(TrainConfig(), ["loss.violation_weight=-1"])
    cfg = apply_overrides(TrainConfig(), ["loss.use_gamma=false", "input_sweeps=5", "lr=3e-4"])
    assert cfg.loss.use_gamma is False and cfg.input_sweeps == 5 and cfg.lr == 3e-4


def test_checkpoint_of_another_preset_and_existing_run_are_errors(tmp_path):
    ds = SyntheticDataset(TINY, 4)
    train(quick(steps=1), ds, None, tmp_path / "r")
    before = (tmp_path / "r" / "last.pt").read_bytes()
    with pytest.raises(UserError, match="already holds a run"):
        train(quick(steps=1), ds, None, tmp_path / "r")
    ck = torch.load(tmp_path / "r" / "last.pt", weights_only=False)
    ck["preset"] = get_preset("cpu").to_dict()
    ck["train_cfg"]["preset"] = "cpu"
    torch.save(ck, tmp_path / "r" / "last.pt")
    with pytest.raises(UserError, match="preset"):
        train(quick(steps=2), ds, None, tmp_path / "r", resume=True)
    assert before != (tmp_path / "r" / "last.pt").read_bytes()  # only our own edit changed it


def test_dataset_of_another_grid_is_an_error(tmp_path):
    with pytest.raises(UserError, match="grid"):
        train(quick(preset="cpu"), SyntheticDataset(TINY, 4), None, tmp_path / "r")
    assert not (tmp_path / "r").exists()


class _PoisonedDataset(SyntheticDataset):
    bad = -1

    def __getitem__(self, i):
        s = super().__getitem__(i)
        if i == self.bad:
            s = dataclasses.replace(s, inputs=np.full(s.inputs.shape, np.nan, np.float32))
        return s


def test_nan_loss_stops_with_step_and_batch_after_saving_last_good(tmp_path):
    cfg = quick(steps=6)
    ds = _PoisonedDataset(TINY, 8, seed=0)
    ds.bad = int(StepBatches(8, cfg, 0, 6, 0, 1).global_indices(2)[0])
    with pytest.raises(NonFiniteLoss, match=rf"step 2 .*{ds.bad}"):
        train(cfg, ds, None, tmp_path / "r")
    _, _, _, step = load_checkpoint(tmp_path / "r" / "last.pt")
    assert step == 2


def test_five_sweep_ablation_changes_the_input_channels(tmp_path):
    cfg = quick(steps=1, input_sweeps=2)
    train(cfg, SyntheticDataset(TINY, 2), None, tmp_path / "r")
    model, preset, _, _ = load_checkpoint(tmp_path / "r" / "last.pt")
    assert preset.time.num_sweeps == 2
    assert model.in_channels == TINY.grid.Z * 2 + 2


def test_validation_samples_span_the_whole_split():
    """Validation draws from every part of the split (its first samples are one episode)."""
    from nmp_sumo.model.config import TrainConfig
    from nmp_sumo.training.train import _val_batches

    batches = list(_val_batches(list(range(100)), TrainConfig(batch_size=8, val_batches=3)))
    flat = [i for b in batches for i in b]
    assert [len(b) for b in batches] == [8, 8, 8]
    assert flat[0] == 0 and flat[-1] == 99 and flat == sorted(set(flat))
    assert list(_val_batches(list(range(5)), TrainConfig(batch_size=8, val_batches=3))) == [[0, 1, 2, 3, 4]]
    assert list(_val_batches([], TrainConfig())) == []


def test_optimizer_step_returns_the_norm_before_clipping_and_steps():
    """The one step the loop and the benchmarks share: clear, backpropagate, clip, step."""
    import torch

    from nmp_sumo.training.train import optimizer_step

    w = torch.nn.Linear(2, 1, bias=False)
    with torch.no_grad():
        w.weight.copy_(torch.tensor([[1.0, 2.0]]))
    opt = torch.optim.SGD(w.parameters(), lr=0.1)
    w.weight.grad = torch.full_like(w.weight, 100.0)  # a stale gradient: cleared first
    loss = w(torch.tensor([[3.0, 4.0]])).sum()  # gradient (3, 4): norm 5
    gnorm = optimizer_step(w, opt, loss, grad_clip=1.0)
    assert float(gnorm) == pytest.approx(5.0)
    # clipped to norm 1: (0.6, 0.8), one SGD step of 0.1
    assert w.weight.detach()[0].tolist() == pytest.approx([1.0 - 0.06, 2.0 - 0.08])
