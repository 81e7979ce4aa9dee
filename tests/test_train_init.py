"""Fine-tuning from a checkpoint (init_from) and the weights-only export that ships in the package."""

import dataclasses

import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.dataset.sample import SyntheticDataset
from nmp_sumo.model.config import TrainConfig, apply_overrides
from nmp_sumo.model.checkpoint import export_checkpoint, load_checkpoint
from nmp_sumo.training.train import train

torch.set_num_threads(1)
TINY = get_preset("tiny")


def quick(**kw) -> TrainConfig:
    base = TrainConfig(preset="tiny", batch_size=2, steps=3, lr=1e-3, warmup_steps=1, val_every=0,
                       ckpt_every=0, progress=False, tensorboard=False)
    return apply_overrides(dataclasses.replace(base, **kw), ["loss.num_negatives=16"])


def test_export_is_weights_only_and_loads_like_the_original(tmp_path):
    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "run")
    src = tmp_path / "run" / "last.pt"
    dst = export_checkpoint(src, tmp_path / "shipped.pt")
    assert dst.stat().st_size < 0.6 * src.stat().st_size  # no optimizer state, half precision
    m1, p1, c1, s1 = load_checkpoint(src)
    m2, p2, c2, s2 = load_checkpoint(dst)
    assert (p1, c1, s1) == (p2, c2, s2)
    for (k, a), (_, b) in zip(m1.state_dict().items(), m2.state_dict().items()):
        if a.is_floating_point():
            torch.testing.assert_close(a, b, atol=2e-3, rtol=2e-3, msg=k)


def test_init_from_starts_from_those_weights_and_checks_the_model(tmp_path):
    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    export_checkpoint(tmp_path / "a" / "last.pt", tmp_path / "a.pt")
    # zero steps of fine-tuning beyond the warm start: the weights are the exported ones
    cfg = quick(init_from=str(tmp_path / "a.pt"), lr=1e-12, warmup_steps=0, steps=1)
    train(cfg, ds, None, tmp_path / "b")
    ma, *_ = load_checkpoint(tmp_path / "a.pt")
    mb, *_ = load_checkpoint(tmp_path / "b" / "last.pt")
    wa = dict(ma.named_parameters())
    for k, v in mb.named_parameters():
        torch.testing.assert_close(v, wa[k], atol=2e-3, rtol=2e-3, msg=k)
    with pytest.raises(UserError, match="init_from"):
        train(quick(init_from=str(tmp_path / "a.pt"), model="ego-motion"), ds, None, tmp_path / "c")


def test_the_five_sweep_ablation_starts_from_a_full_input_nmp(tmp_path):
    """init_from a T'-sweep NMP into the fewer-sweeps ablation: block 1 keeps the filters of the
    newest sweeps and of the map; everything else is copied."""
    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    cfg = quick(init_from=str(tmp_path / "a" / "last.pt"), input_sweeps=2, lr=1e-12, warmup_steps=0, steps=1)
    train(cfg, ds, None, tmp_path / "b")
    ma, *_ = load_checkpoint(tmp_path / "a" / "last.pt")
    mb, *_ = load_checkpoint(tmp_path / "b" / "last.pt")
    z, m = TINY.grid.Z, ds.map_channels
    wa, wb = ma.block1[0].weight, mb.block1[0].weight
    assert wb.shape[1] == 2 * z + m and wa.shape[1] == TINY.time.num_sweeps * z + m
    torch.testing.assert_close(wb, torch.cat([wa[:, :2 * z], wa[:, wa.shape[1] - m:]], 1), atol=1e-6, rtol=0)
    torch.testing.assert_close(mb.block2[0].weight, ma.block2[0].weight, atol=1e-6, rtol=0)


def _strip_input_norm(src, dst):
    """A checkpoint as written before InputNorm existed (no ``input_norm.scale``)."""
    ck = torch.load(src, map_location="cpu", weights_only=True)
    ck["model"] = {k: v for k, v in ck["model"].items() if not k.endswith("input_norm.scale")}
    torch.save(ck, dst)
    return dst


def test_new_models_scale_the_map_and_a_checkpoint_without_input_norm_is_refused(tmp_path):
    from nmp_sumo.model.network import MAP_SCALE

    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    m_new, *_ = load_checkpoint(tmp_path / "a" / "last.pt")
    c, m = m_new.in_channels, ds.map_channels
    assert m_new.input_norm.scale[c - m:].eq(MAP_SCALE).all() and m_new.input_norm.scale[:c - m].eq(1).all()
    old = _strip_input_norm(tmp_path / "a" / "last.pt", tmp_path / "old.pt")
    with pytest.raises(UserError, match=r"old\.pt: its weights do not fit.*input_norm\.scale"):
        load_checkpoint(old)
    with pytest.raises(UserError, match=r"init_from: .*old\.pt lacks 1 of this model's tensors \(input_norm\.scale\)"):
        train(quick(init_from=str(old), steps=1), ds, None, tmp_path / "b")


def test_init_from_rescales_block1_where_the_input_scales_differ(tmp_path):
    """A checkpoint whose map channels were scaled by 1 (not 1/255): its block-1 filters of the
    map are multiplied by 255 where the new model divides by 255, so the function is kept."""
    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    ck = torch.load(tmp_path / "a" / "last.pt", map_location="cpu", weights_only=True)
    ck["model"]["input_norm.scale"] = torch.ones_like(ck["model"]["input_norm.scale"])
    torch.save(ck, tmp_path / "unscaled.pt")
    train(quick(init_from=str(tmp_path / "unscaled.pt"), lr=1e-12, warmup_steps=0, steps=1), ds, None, tmp_path / "b")
    ma, *_ = load_checkpoint(tmp_path / "unscaled.pt")
    mb, *_ = load_checkpoint(tmp_path / "b" / "last.pt")
    c, m = ma.in_channels, ds.map_channels
    wa, wb = ma.block1[0].weight, mb.block1[0].weight
    torch.testing.assert_close(wb[:, :c - m], wa[:, :c - m], atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(wb[:, c - m:], wa[:, c - m:] * 255.0, atol=1e-3, rtol=1e-4)


def test_the_detector_operating_point_travels_with_the_exported_checkpoint(tmp_path):
    from nmp_sumo.planning.learned import planner_from_checkpoint

    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    assert load_checkpoint(tmp_path / "a" / "last.pt")[2].det_threshold == 0.5
    dst = export_checkpoint(tmp_path / "a" / "last.pt", tmp_path / "a.pt", det_threshold=0.3)
    assert load_checkpoint(dst)[2].det_threshold == 0.3
    assert planner_from_checkpoint(dst, manual=True).cost_cfg.score_threshold == 0.3
    with pytest.raises(ValueError, match="det_threshold"):
        export_checkpoint(tmp_path / "a" / "last.pt", tmp_path / "b.pt", det_threshold=1.5)


def test_perception_heads_fine_tune_leaves_the_planner_bit_identical(tmp_path):
    """trainable=perception_heads: only cls_head / reg_head move; the backbone, the cost head and
    every BatchNorm statistic outside the heads stay exactly the init's, so the cost volume does."""
    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    src = tmp_path / "a" / "last.pt"
    train(quick(init_from=str(src), trainable="perception_heads", detection_only=True, lr=1e-2, steps=3),
          ds, None, tmp_path / "b")
    ma, *_ = load_checkpoint(src)
    mb, _, cb, _ = load_checkpoint(tmp_path / "b" / "last.pt")
    assert cb.trainable == "perception_heads"
    sa = ma.state_dict()
    moved = []
    for k, v in mb.state_dict().items():
        if k.split(".")[0] in ("cls_head", "reg_head"):
            moved.append(not torch.equal(v, sa[k]))
        else:
            assert torch.equal(v, sa[k]), k
    assert any(moved)
    x = torch.as_tensor(ds[0].inputs[None]).float()
    ma.eval(), mb.eval()
    with torch.no_grad():
        assert torch.equal(ma.cost_volume(x), mb.cost_volume(x))
        assert not torch.equal(ma(x).cls_logits, mb(x).cls_logits)


def test_trainable_is_checked(tmp_path):
    with pytest.raises(ValueError, match="trainable"):
        TrainConfig(trainable="backbone")
    with pytest.raises(ValueError, match="detection_only"):
        TrainConfig(trainable="perception_heads")
    with pytest.raises(ValueError, match="init_from"):
        TrainConfig(trainable="perception_heads", detection_only=True)
    with pytest.raises(UserError, match="trainable"):
        apply_overrides(TrainConfig(), ["trainable=heads"])
    # a perception_heads run resumes only as one (its optimizer holds the heads alone)
    ds = SyntheticDataset(TINY, 8, seed=0)
    train(quick(), ds, None, tmp_path / "a")
    heads = quick(init_from=str(tmp_path / "a" / "last.pt"), trainable="perception_heads", detection_only=True,
                  steps=2)
    train(heads, ds, None, tmp_path / "b")
    with pytest.raises(UserError, match="trainable"):
        train(dataclasses.replace(heads, trainable="all", steps=3), ds, None, tmp_path / "b", resume=True)
