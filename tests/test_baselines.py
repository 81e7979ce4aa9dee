"""Learned baselines (ego-motion MLP, IL): they overfit a few synthetic samples, reload from the
checkpoint file alone, and train through the same CLI as the NMP."""

import dataclasses
import json

import numpy as np
import pytest
import torch

from nmp_sumo.model.baselines.ego_motion import EgoMotionMLP, imitation_loss
from nmp_sumo.model.baselines.il import ILPlanner
from nmp_sumo.config import get_preset
from nmp_sumo.errors import UserError
from nmp_sumo.model.network import NMP, Backbone
from nmp_sumo.dataset.sample import SyntheticDataset, collate
from nmp_sumo.model.config import TrainConfig
from nmp_sumo.model.checkpoint import load_checkpoint, predict_positions
from nmp_sumo.training.cli import main
from nmp_sumo.training.train import train

torch.set_num_threads(1)
TINY = get_preset("tiny")


def quick(model: str, **kw) -> TrainConfig:
    base = TrainConfig(preset="tiny", model=model, batch_size=4, steps=150, lr=3e-3,
                       warmup_steps=5, val_every=0, ckpt_every=0, progress=False, tensorboard=False)
    return dataclasses.replace(base, **kw)


def test_shapes_and_origin():
    past = torch.zeros(3, TINY.time.num_sweeps, 2)
    out = EgoMotionMLP(TINY.time.num_sweeps, 7)(past)
    assert out.shape == (3, 7, 2) and torch.equal(out[:, 0], torch.zeros(3, 2))
    il = ILPlanner(TINY, 23)
    assert il(torch.zeros(2, 23, TINY.grid.H, TINY.grid.W), past[:2]).shape == (2, 7, 2)
    n_il = sum(p.numel() for p in Backbone(TINY.model, 23).parameters())
    nmp = NMP(TINY, 23, map_channels=3).eval()
    n_nmp = sum(p.numel() for name, p in nmp.named_parameters() if name.startswith("block"))
    assert n_il == n_nmp and isinstance(nmp, Backbone)  # the very same backbone
    # IL's backbone weights (keys backbone.block1...) are the NMP's (block1...): same features
    il = ILPlanner(TINY, 23, map_channels=3).eval()
    torch.manual_seed(0)
    with torch.no_grad():
        for p in il.backbone.parameters():
            p.normal_(0, 0.1)
    missing, unexpected = nmp.load_state_dict(il.backbone.state_dict(), strict=False)
    assert not unexpected and all(not k.startswith(("block", "input_norm")) for k in missing)
    x = torch.rand(1, 23, TINY.grid.H, TINY.grid.W) * 255
    with torch.no_grad():
        assert torch.equal(nmp.backbone(x), il.backbone(x))
    with pytest.raises(ValueError, match="ego_past"):
        EgoMotionMLP(3, 7)(torch.zeros(2, 4, 2))


def test_imitation_loss_by_hand():
    demo = torch.zeros(1, 3, 2)
    pred = torch.tensor([[[0.0, 0.0], [3.0, 4.0], [0.0, 1.0]]])
    assert imitation_loss(pred, demo).item() == pytest.approx((25 + 1) / 2)


@pytest.mark.parametrize("model", ["ego-motion", "il"])
def test_overfits_and_reloads_from_the_file_alone(tmp_path, model):
    ds = SyntheticDataset(TINY, 4, seed=0)
    res = train(quick(model), ds, None, tmp_path / "run")
    recs = [json.loads(line) for line in open(res.out_dir / "losses.jsonl")]
    first = np.mean([r["total"] for r in recs[:3]])
    last = np.mean([r["total"] for r in recs[-5:]])
    assert last < first / 10, (first, last)
    net, preset, cfg, step = load_checkpoint(res.out_dir / "last.pt")
    assert cfg.model == model and step == 150 and preset.name == "tiny"
    assert isinstance(net, ILPlanner if model == "il" else EgoMotionMLP)
    b = collate([ds[i] for i in range(4)])
    with torch.no_grad():
        pred = predict_positions(net, model, b.inputs, b.ego_past)
    reloaded = imitation_loss(pred, b.demo).mean().item()
    assert reloaded < first / 5, (first, reloaded)  # the file alone carries what was learnt


def test_cli_model_flag_and_resume_of_another_kind(tmp_path):
    args = ["--data", "synthetic:4", "--preset", "tiny", "--steps", "2", "--set", "batch_size=2",
            "--set", "progress=false", "--set", "tensorboard=false", "--set", "val_every=1",
            "--set", "val_batches=1", "--out", str(tmp_path / "r")]
    assert main(["--model", "ego-motion", *args]) == 0
    assert load_checkpoint(tmp_path / "r" / "last.pt")[2].model == "ego-motion"
    val = json.loads(open(tmp_path / "r" / "val.jsonl").readline())
    assert np.isfinite(val["plan_l2_end"])
    with pytest.raises(UserError, match="ego-motion"):
        main(["--model", "il", "--resume", *args[:5], "4", *args[6:]])
    with pytest.raises(SystemExit):
        main(["--model", "pixor", *args])


def test_baseline_without_ego_past_is_a_clear_error(tmp_path):
    class NoPast(SyntheticDataset):
        def __getitem__(self, i):
            return dataclasses.replace(super().__getitem__(i), ego_past=None)

    with pytest.raises(UserError, match="ego_past"):
        train(quick("ego-motion", steps=1), NoPast(TINY, 2), None, tmp_path / "r")


# --- Manual cost ------------------------------------------------------------------------------

def test_manual_cost_volume_by_hand():
    from nmp_sumo.model.baselines.manual_cost import manual_cost_volume

    g = TINY.grid  # 0.8 m cells, x in [-12.8, 19.2], y in [-6.4, 6.4]
    road = np.zeros((g.H, g.W), bool)
    road[:, 6:10] = True  # 3.2 m wide band around y = 0
    box = np.zeros((1, 7, 5))
    box[0, :] = [4.0, 0.0, 1.6, 1.6, 0.0]  # 2 x 2 pixels at t = 0 ...
    box[0, 3:, 0] = 100.0  # ... gone out of the grid from t = 3 on
    c = manual_cost_volume(road, box, g)
    assert c.shape == (7, g.H, g.W)
    assert (c[0] == 255).sum() == 4 and (c[0] == 0).sum() == 4 * g.H - 4
    assert (c[0] == 100).sum() == g.H * g.W - 4 * g.H
    rows, cols = np.nonzero(c[0] == 255)
    assert sorted(set(rows)) == [18, 19] and sorted(set(cols)) == [7, 8]  # x 4 +- 0.8, y 0 +- 0.8
    assert (c[3] == 255).sum() == 0


def test_manual_cost_avoids_a_planted_box():
    from nmp_sumo.model.baselines.manual_cost import plan_manual

    g, tc = TINY.grid, TINY.time
    road = np.zeros((g.H, g.W), bool)
    road[:, 4:12] = True  # the lane ahead, y in [-3.2, 3.2]
    box = np.tile(np.array([10.0, 0.0, 4.5, 2.0, 0.0]), (1, 7, 1))  # a stopped car 10 m ahead
    free, _ = plan_manual(road, np.zeros((0, 7, 5)), np.zeros(0), 8.0, 0.0, g, tc, 2000, seed=1)
    assert free.xy[:, 0].max() > 12.75  # with nothing there, 8 m/s drives past x = 10
    pl, cost = plan_manual(road, box, np.array([0.9]), 8.0, 0.0, g, tc, 2000, seed=1)
    inside = (np.abs(pl.xy[:, 0] - 10.0) <= 2.25) & (np.abs(pl.xy[:, 1]) <= 1.0)
    assert not inside.any(), pl.xy  # no waypoint in the box
    assert pl.cost < 100.0  # it did not pay for the box, nor leave the road for long
    assert cost[:, 12, 8].tolist() == [255.0] * 7  # row 12 = x 9.2..10, col 8 = y 0..-0.8
    ignored, _ = plan_manual(road, box, np.array([0.3]), 8.0, 0.0, g, tc, 2000, seed=1)
    np.testing.assert_array_equal(ignored.xy, free.xy)  # under the score threshold: no obstacle


# --- planner adapters -------------------------------------------------------------------------

def test_planner_adapters_from_checkpoints(tmp_path):
    from nmp_sumo.planning.base import PlannerInput
    from nmp_sumo.planning.learned import ego_past_from_history, planner_from_checkpoint
    from nmp_sumo.sim.state import Actors, EgoState, WorldState

    hist = np.stack([np.full(3, 100.0), 50.0 + 0.5 * np.arange(3), np.full(3, np.pi / 2)], -1)
    np.testing.assert_allclose(ego_past_from_history(hist, 3), [[-1, 0], [-0.5, 0], [0, 0]], atol=1e-9)
    np.testing.assert_allclose(ego_past_from_history(hist[-1:], 2), [[0, 0], [0, 0]])
    ego = EgoState("e", 100.0, 51.0, np.pi / 2, 5.0, 0.0, 0.0, 0.0, 4.5, 1.8, "", (), 0, "external")
    inputs = SyntheticDataset(TINY, 1)[0].inputs
    inp = PlannerInput(0.0, ego, WorldState(0, 0.0, Actors.empty()), (), hist, inputs)
    for model in ("ego-motion", "il", "nmp"):
        train(quick(model, steps=1, batch_size=2), SyntheticDataset(TINY, 2), None, tmp_path / model)
        pl = planner_from_checkpoint(tmp_path / model / "last.pt", manual=model == "nmp",
                                     num_samples=200)
        out = pl.plan(inp)
        assert out.is_valid() and out.t.tolist() == list(TINY.time.plan_times)
        np.testing.assert_allclose(out.xy[0], [100.0, 51.0], atol=1e-6)  # starts at the ego
        assert (out.cost_volume is not None) == (model == "nmp")
    with pytest.raises(UserError, match="manual"):
        planner_from_checkpoint(tmp_path / "nmp" / "last.pt")


def test_manual_planner_obstacles_are_the_full_decodes_detections_above_its_threshold(tmp_path):
    """The closed-loop Manual planner lets only detections above its threshold into NMS; greedy
    NMS makes that the same set as a full decode, filtered."""
    from nmp_sumo.model.baselines.manual_cost import ManualCostConfig
    from nmp_sumo.model.decode import decode_detections
    from nmp_sumo.planning.learned import planner_from_checkpoint

    train(quick("nmp", steps=1, batch_size=2), SyntheticDataset(TINY, 2), None, tmp_path)
    pl = planner_from_checkpoint(tmp_path / "last.pt", manual=True, num_samples=200)
    with torch.no_grad():  # spread the vehicle probabilities over (0, 1): many overlapping boxes
        pl.model.cls_head[-1].bias.zero_()
        pl.model.cls_head[-1].weight.mul_(50.0)
    x = torch.from_numpy(SyntheticDataset(TINY, 1)[0].inputs[None].astype(np.float32))
    full = decode_detections(pl.model.eval()(x), TINY.grid)[0]
    k = len(full.scores) // 2  # a threshold between two detections' scores, half-way down
    thr = float(full.scores[k] + full.scores[k - 1]) / 2
    # fp32 as the full decode above (on a CPU with bf16 units "auto" would be bf16)
    pl = type(pl)(pl.model, pl.preset, pl.cfg, 200, 0, ManualCostConfig(score_threshold=thr), precision="fp32")
    want = full.scores >= thr
    assert 0 < want.sum() < len(full.scores)  # some above, some below (the test means something)
    got = pl.obstacles(x)
    assert len(got) == want.sum()
    np.testing.assert_allclose(got.scores, full.scores[want], atol=1e-4)
    np.testing.assert_allclose(got.boxes, full.boxes[want], atol=1e-3)
