"""Shapes of the NMP network for every preset, and its compute count."""

import pytest
import torch

from nmp_sumo.config import get_preset
from nmp_sumo.model.network import NMP, count_macs

torch.set_num_threads(1)


@pytest.mark.parametrize("name,grid_hw", [("tiny", None), ("cpu", None),
                                          # paper preset: batch 1 on a reduced 64 x 48 grid
                                          # (the full 704 x 400 needs ~10 GB of activations)
                                          ("paper", (64, 48))])
def test_output_shapes(name, grid_hw):
    p = get_preset(name)
    h, w = grid_hw or (p.grid.H, p.grid.W)
    c = p.grid.Z * p.time.num_sweeps + 14
    torch.manual_seed(0)
    model = NMP(p, c).eval()
    with torch.no_grad():
        out = model(torch.rand(1 if name == "paper" else 2, c, h, w))
    b = out.cost.shape[0]
    t, a = p.time.num_plan_steps, p.model.num_anchors
    assert out.cls_logits.shape == (b, a, h // 4, w // 4)
    assert out.reg.shape == (b, a, t, 6, h // 4, w // 4)
    assert out.cost.shape == (b, t, h, w)


def test_cost_volume_is_clipped():
    p = get_preset("tiny")
    c = p.grid.Z * p.time.num_sweeps + 2
    model = NMP(p, c).eval()
    with torch.no_grad():
        model.cost_head[-1].bias.fill_(5000.0)
        out = model(torch.zeros(1, c, p.grid.H, p.grid.W))
    assert float(out.cost.max()) == p.model.cost_clip


def test_macs_of_a_single_conv_by_hand():
    conv = torch.nn.Conv2d(3, 5, 3, padding=1)
    assert count_macs(conv, torch.zeros(1, 3, 8, 4)) == 8 * 4 * 5 * 3 * 9


def test_grid_not_multiple_of_8_is_an_error():
    p = get_preset("tiny")
    model = NMP(p, 4)
    with pytest.raises(ValueError, match="multiples of 8"):
        model(torch.zeros(1, 4, 20, 16))


def test_the_inference_copy_gives_the_models_cost_volume():
    """BN folded into the convolutions + channels-last: the same cost volume as the model in eval
    mode, with BN statistics that are not the identity (a few training-mode passes first)."""
    from nmp_sumo.model.network import for_inference

    p = get_preset("tiny")
    torch.manual_seed(0)
    model = NMP(p, 23)
    model.train()
    with torch.no_grad():
        for _ in range(3):
            model(torch.rand(2, 23, p.grid.H, p.grid.W) * 3 + 1)
    model.eval()
    fast = for_inference(model)
    assert not any(isinstance(m, torch.nn.BatchNorm2d) for m in fast.modules())
    x = torch.rand(1, 23, p.grid.H, p.grid.W)
    with torch.no_grad():
        ref = model(x).cost
        got = fast.cost_volume(x.contiguous(memory_format=torch.channels_last))
    assert ref.abs().max() > 1e-3  # not a degenerate all-zero output
    torch.testing.assert_close(got, ref, rtol=1e-4, atol=1e-4)
    assert model.training is False and all(q.requires_grad for q in model.parameters())


def test_input_norm_divides_only_the_map_channels_by_255_and_folds_into_the_first_conv():
    """The map (0..255) is scaled to the LiDAR's 0/1 range inside the network: a model with map
    channels gives what a model without normalization gives on the input with the map divided by
    255, and the inference copy (scale folded into block 1) gives the same again."""
    from nmp_sumo.model.network import MAP_SCALE, for_inference

    p = get_preset("tiny")
    c, m = 23, 5
    torch.manual_seed(0)
    model = NMP(p, c, map_channels=m).eval()
    assert model.input_norm.scale[: c - m].eq(1).all() and model.input_norm.scale[c - m:].eq(MAP_SCALE).all()
    raw = NMP(p, c).eval()
    raw.load_state_dict({**model.state_dict(), "input_norm.scale": torch.ones(c)})
    x = torch.rand(1, c, p.grid.H, p.grid.W).round()
    x[:, c - m:] = torch.randint(0, 256, (1, m, p.grid.H, p.grid.W)).float()
    pre = x.clone()
    pre[:, c - m:] /= 255.0
    with torch.no_grad():
        got, ref = model(x).cost, raw(pre).cost
        fast = for_inference(model)(x.contiguous(memory_format=torch.channels_last)).cost
    torch.testing.assert_close(got, ref, atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(fast, ref, atol=1e-4, rtol=1e-4)
    with torch.no_grad():  # the check can fail: unscaled, the map changes the features
        assert (raw.backbone(x) - raw.backbone(pre)).abs().max() > 1e-2
    with pytest.raises(ValueError, match="map_channels"):
        NMP(p, c, map_channels=c + 1)
