"""Mixed precision: which precision "auto" picks, that a run records it, that a bf16 training
step keeps the master weights, BatchNorm statistics and losses in fp32, and that the planner's
bf16 forward stays close to fp32 on recorded inputs (the shipped model on a generated dataset)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.dataset import open_dataset
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.model.checkpoint import load_checkpoint, read_checkpoint
from nmp_sumo.model.config import TrainConfig, apply_overrides
from nmp_sumo.model.network import for_inference
from nmp_sumo.model.precision import autocast, cpu_has_bf16, resolve_precision
from nmp_sumo.model.sampler import _score_kernel, plan
from nmp_sumo.model.shipped import shipped_checkpoint
from nmp_sumo.training.train import train
from nmp_sumo.errors import UserError

EXE = str(Path(sys.executable).parent / "nmp-sumo")


def test_auto_is_bf16_only_where_the_cpu_has_bf16_units():
    assert resolve_precision("fp32") == "fp32"
    assert resolve_precision("bf16") == "bf16"
    assert resolve_precision("auto", "cpu") == ("bf16" if cpu_has_bf16() else "fp32")
    flags = Path("/proc/cpuinfo").read_text() if Path("/proc/cpuinfo").exists() else ""
    if "amx_bf16" in flags or "avx512_bf16" in flags:
        assert cpu_has_bf16()
    with pytest.raises(ValueError, match="precision"):
        resolve_precision("fp16")
    with pytest.raises(ValueError, match="precision"):
        TrainConfig(precision="half")
    assert apply_overrides(TrainConfig(), ["precision=bf16"]).precision == "bf16"
    with pytest.raises(UserError, match="precision"):
        apply_overrides(TrainConfig(), ["precision=int8"])


def _run(tmp_path, precision: str) -> dict:
    cfg = TrainConfig(preset="tiny", steps=2, batch_size=2, val_every=0, ckpt_every=0,
                      tensorboard=False, progress=False, precision=precision)
    ds = SyntheticDataset(get_preset("tiny"), 8)
    res = train(cfg, ds, None, tmp_path / precision)
    assert all(np.isfinite(res.losses))
    return read_checkpoint(tmp_path / precision / "last.pt")


def test_a_run_records_the_precision_it_trained_at(tmp_path):
    ck = _run(tmp_path, "auto")
    assert ck["train_cfg"]["precision"] == resolve_precision("auto")  # never "auto"


def test_a_bf16_step_keeps_weights_statistics_and_losses_in_fp32(tmp_path):
    ck = _run(tmp_path, "bf16")
    assert ck["train_cfg"]["precision"] == "bf16"
    floats = {k: v.dtype for k, v in ck["model"].items() if v.is_floating_point()}
    assert floats and set(floats.values()) == {torch.float32}  # weights and running mean / var
    assert any(k.endswith("running_var") for k in floats)
    state = ck["optimizer"]["state"]
    assert state and all(s["exp_avg"].dtype == torch.float32 for s in state.values())


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """Inputs recorded at the cpu preset: a short traffic_light episode, 2 egos."""
    out = tmp_path_factory.mktemp("rec") / "data"
    subprocess.run([EXE, "generate", "--scenario", "traffic_light", "--seed", "3", "--preset", "cpu",
                    "--duration", "20", "--egos", "2", "--stride", "10", "--episodes", "1",
                    "--split", "train", "--out", str(out), "--workers", "1"], check=True,
                   capture_output=True)
    return out


@pytest.mark.slow
def test_bf16_planner_forward_stays_close_to_fp32(recorded):
    """Tolerance: the cost volume within 1.5 % of the fp32 volume's span (max - min) everywhere
    (bf16 keeps 8 bits of mantissa, 0.4 %; the shipped costs span about -60..+57 and differ by up
    to 0.97, 0.8 %).  The argmin of 10,000 candidates is the same, or one whose fp32
    cost is within 1 % of the candidates' cost spread of the fp32 optimum, in at least 95 % of
    the inputs; bit-identical argmins happen in 70-95 % (near-ties among 10,000 candidates)."""
    model, preset, _, _ = load_checkpoint(shipped_checkpoint())
    fast = for_inference(model)
    ds = open_dataset(recorded, "train", preset)
    idx = np.linspace(0, len(ds) - 1, min(len(ds), 20)).astype(int)
    same = near = 0
    g = preset.grid
    for i in idx:
        s = ds[int(i)]
        x = torch.from_numpy(np.asarray(s.inputs, np.float32))[None].contiguous(memory_format=torch.channels_last)
        cost = {}
        for prec in ("fp32", "bf16"):
            with torch.no_grad(), autocast(prec):
                cost[prec] = fast.cost_volume(x)[0].float().contiguous()
        span = float(cost["fp32"].max() - cost["fp32"].min())
        assert float((cost["bf16"] - cost["fp32"]).abs().max()) <= 0.015 * span
        p32, p16 = (plan(cost[k], s.init_speed, s.init_curvature, g, preset.time, 10_000, seed=int(i))
                    for k in ("fp32", "bf16"))
        sc = _score_kernel(cost["fp32"].numpy(), np.ascontiguousarray(p32.candidates.xy, np.float32),
                           float(g.x_max), float(g.y_max), float(g.voxel))
        same += p16.index == p32.index
        near += sc[p16.index] - sc[p32.index] <= 0.01 * float(np.std(sc))
    assert near >= 0.95 * len(idx)
    assert same >= 0.6 * len(idx)
