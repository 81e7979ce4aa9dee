"""The Neural Motion Planner network (paper section 3.1): backbone, perception header, cost volume head.

Input ``(B, C, H, W)`` with ``C = Z*T' + M`` (layout: :mod:`nmp_sumo.dataset.sample`).  Every filter count
is the paper's times ``ModelConfig.width`` (``paper`` 1.0, ``cpu`` 0.25, ``tiny`` 0.125).

Backbone (adapted from PIXOR): five blocks of {2, 2, 3, 6, 5} 3x3 stride-1 convolutions (BN + ReLU)
with {32, 64, 128, 256, 256} filters, a 2x2 MaxPool after each of the first three blocks.  The
outputs of the first four blocks (block 1 pooled to 1/2, block 2 pooled to 1/4, block 3 pooled to
1/8, block 4 at 1/8) are resized to 1/4 of the input -- block 1 by a 2x2 max-pool, blocks 3 and 4
by bilinear upsampling -- concatenated and fed to block 5: overall downsampling 4.

Perception header: two branches, each a 3x3 conv (BN + ReLU) then a 1x1 conv to the outputs:
classification ``A`` logits and regression ``A x T x 6`` per 1/4-resolution location.

Cost volume head: two 3x3 stride-2 ConvTranspose2d {128, 64} (output_padding 1, so the size
doubles), each followed by a 3x3 conv {128, 64} (BN + ReLU after each), then a 1x1 conv with
``T`` filters -> the cost volume ``(B, T, H, W)``, clipped to ``[-cost_clip, cost_clip]``.

Deviations (named in the README): the paper does not give the kernel size of the header output
layers nor of the final cost conv; they are 1x1 here (a 3x3 regression output with 504 channels
would be half the cpu preset's compute).  Normalization is :class:`SyncableBatchNorm`, ordinary
BatchNorm that averages its batch statistics over the DDP processes when there are several, so
that N processes train like one with the same global batch.

Compute (multiply-accumulates counted by :func:`count_macs` with M = 14 map channels, batch 1):
``cpu`` (192 x 96 x 104 in) 0.751 GMAC = 1.50 GFLOP; ``tiny`` (40 x 16 x 23) 0.0062 GMAC =
0.012 GFLOP; ``paper`` (704 x 400 x 284) 165.6 GMAC = 331 GFLOP.  Block 1 at full resolution
with ``Z*T' + M`` input channels is the largest single cost.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import torch
import torch.distributed as dist
import torch.nn.functional as F
from torch import nn

from nmp_sumo.config import ModelConfig, Preset


@dataclass
class NMPOutput:
    """What the network outputs; ``h, w = H/4, W/4``."""

    cls_logits: torch.Tensor  # (B, A, h, w) logit of "a vehicle at anchor k of cell (i, j)"
    reg: torch.Tensor  # (B, A, T, 6, h, w) (l_x, l_y, s_w, s_h, a_sin, a_cos) per timestep
    # (B, T, H, W) cost volume, clipped to [-cost_clip, cost_clip]; None from NMP.perception
    cost: torch.Tensor | None = None

    def float(self) -> "NMPOutput":
        """The outputs in fp32 (what a bf16 autocast forward hands to the losses and the planner)."""
        return NMPOutput(cls_logits=self.cls_logits.float(), reg=self.reg.float(),
                         cost=None if self.cost is None else self.cost.float())


class SyncableBatchNorm(nn.BatchNorm2d):
    """BatchNorm2d whose training statistics span every DDP process (plain BN in one process).

    ``torch.nn.SyncBatchNorm`` needs a GPU; this one works with gloo on CPU as well, through the
    autograd-aware ``torch.distributed.nn.functional.all_reduce``.
    """

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if not (self.training and dist.is_available() and dist.is_initialized()
                and dist.get_world_size() > 1):
            return super().forward(x)
        from torch.distributed.nn.functional import all_reduce

        c = x.shape[1]
        n_local = torch.tensor([x.numel() / c], dtype=x.dtype, device=x.device)
        stats = torch.cat([x.sum(dim=(0, 2, 3)), (x * x).sum(dim=(0, 2, 3)), n_local])
        stats = all_reduce(stats)
        n = stats[-1]
        mean = stats[:c] / n
        var = stats[c:2 * c] / n - mean * mean
        with torch.no_grad():
            self.num_batches_tracked += 1
            m = self.momentum
            self.running_mean.mul_(1 - m).add_(m * mean.detach())
            self.running_var.mul_(1 - m).add_(m * var.detach() * n / (n - 1))
        y = (x - mean[None, :, None, None]) * torch.rsqrt(var[None, :, None, None] + self.eps)
        return y * self.weight[None, :, None, None] + self.bias[None, :, None, None]


MAP_SCALE = 1.0 / 255.0  # map channels are stored 0..255, LiDAR occupancy 0/1


class InputNorm(nn.Module):
    """Per-channel input scale, the first thing the backbone does: LiDAR occupancy (0/1) as is,
    the last ``map_channels`` channels (0..255) times :data:`MAP_SCALE`, so that both start on
    the same footing.  Without it the map's values are 255 times the LiDAR's, every block-1
    filter's response (and its BatchNorm statistics) is the map's, and the network learns next
    to nothing from the LiDAR.  ``scale`` is a buffer saved with the weights: a checkpoint
    carries the normalization it was trained with."""

    def __init__(self, in_channels: int, map_channels: int = 0) -> None:
        super().__init__()
        if not 0 <= map_channels <= in_channels:
            raise ValueError(f"map_channels: must be in [0, {in_channels}], got {map_channels}")
        scale = torch.ones(in_channels)
        if map_channels:
            scale[in_channels - map_channels:] = MAP_SCALE
        self.register_buffer("scale", scale)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.scale[None, :, None, None].to(x.dtype)


def _conv_bn_relu(cin: int, cout: int) -> list[nn.Module]:
    return [nn.Conv2d(cin, cout, 3, padding=1, bias=False), SyncableBatchNorm(cout),
            nn.ReLU(inplace=True)]


def _block(cin: int, cout: int, layers: int) -> nn.Sequential:
    mods: list[nn.Module] = []
    for i in range(layers):
        mods += _conv_bn_relu(cin if i == 0 else cout, cout)
    return nn.Sequential(*mods)


def scaled(filters: int, width: float) -> int:
    """The paper's filter count times the width multiplier (at least 1)."""
    return max(1, int(round(filters * width)))


class Backbone(nn.Module):
    """The backbone alone: ``(B, C, H, W)`` -> ``(B, f5, H/4, W/4)`` (module doc).  The NMP is one
    (its layers keep their top-level names ``input_norm``, ``block1`` ... in its state dict) and
    the IL baseline holds one (``backbone.block1`` ...), so the two cannot drift apart."""

    def __init__(self, mcfg: ModelConfig, in_channels: int, map_channels: int = 0) -> None:
        super().__init__()
        if in_channels < 1:
            raise ValueError(f"in_channels: must be >= 1, got {in_channels}")
        f = [scaled(n, mcfg.width) for n in mcfg.block_filters]
        self.out_channels = f[4]
        self.input_norm = InputNorm(in_channels, map_channels)
        self.block1 = _block(in_channels, f[0], mcfg.block_layers[0])
        self.block2 = _block(f[0], f[1], mcfg.block_layers[1])
        self.block3 = _block(f[1], f[2], mcfg.block_layers[2])
        self.block4 = _block(f[2], f[3], mcfg.block_layers[3])
        self.block5 = _block(f[0] + f[1] + f[2] + f[3], f[4], mcfg.block_layers[4])

    def features(self, x: torch.Tensor) -> torch.Tensor:
        """``(B, C, H, W)`` -> features ``(B, f5, H/4, W/4)``."""
        if x.shape[-2] % 8 or x.shape[-1] % 8:
            raise ValueError(f"inputs: H and W must be multiples of 8, got {tuple(x.shape[-2:])}")
        b1 = F.max_pool2d(self.block1(self.input_norm(x)), 2)  # 1/2
        b2 = F.max_pool2d(self.block2(b1), 2)  # 1/4
        b3 = F.max_pool2d(self.block3(b2), 2)  # 1/8
        b4 = self.block4(b3)  # 1/8
        size = b2.shape[-2:]
        up = lambda z: F.interpolate(z, size=size, mode="bilinear", align_corners=False)  # noqa: E731
        return self.block5(torch.cat([F.max_pool2d(b1, 2), b2, up(b3), up(b4)], dim=1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.features(x)


class NMP(Backbone):
    """Backbone + perception header + cost volume head.

    ``NMP(preset_or_model_cfg, in_channels, num_plan_steps)``: ``num_plan_steps`` (T) comes from
    the preset when a :class:`Preset` is given.  ``H`` and ``W`` of the input must be multiples of 8.
    """

    def __init__(self, cfg: Preset | ModelConfig, in_channels: int,
                 num_plan_steps: int | None = None, map_channels: int = 0) -> None:
        if isinstance(cfg, Preset):
            mcfg, t = cfg.model, cfg.time.num_plan_steps
        else:
            mcfg, t = cfg, num_plan_steps
        if t is None or t < 1:
            raise ValueError(f"num_plan_steps: must be >= 1 (or given by a Preset), got {t}")
        super().__init__(mcfg, in_channels, map_channels)
        self.cfg = mcfg
        self.in_channels = in_channels
        self.num_plan_steps = t
        f = [scaled(n, mcfg.width) for n in mcfg.block_filters]
        d = [scaled(n, mcfg.width) for n in mcfg.deconv_filters]
        a = mcfg.num_anchors
        self.cls_head = nn.Sequential(*_conv_bn_relu(f[4], f[4]), nn.Conv2d(f[4], a, 1))
        self.reg_head = nn.Sequential(*_conv_bn_relu(f[4], f[4]), nn.Conv2d(f[4], a * t * 6, 1))
        cost: list[nn.Module] = []
        cin = f[4]
        for n in d:
            cost += [nn.ConvTranspose2d(cin, n, 3, stride=2, padding=1, output_padding=1,
                                        bias=False), SyncableBatchNorm(n), nn.ReLU(inplace=True)]
            cost += _conv_bn_relu(n, n)
            cin = n
        cost.append(nn.Conv2d(cin, t, 1))
        self.cost_head = nn.Sequential(*cost)
        # A prior of 1 % vehicles per anchor keeps the first classification losses small (RetinaNet).
        nn.init.constant_(self.cls_head[-1].bias, -4.6)

    def backbone(self, x: torch.Tensor) -> torch.Tensor:
        """``(B, C, H, W)`` -> features ``(B, f5, H/4, W/4)``."""
        return self.features(x)

    def cost_volume(self, x: torch.Tensor) -> torch.Tensor:
        """Only the cost volume ``(B, T, H, W)`` (what the planner needs): no perception header."""
        clip = self.cfg.cost_clip
        return self.cost_head(self.backbone(x)).clamp(-clip, clip)

    def _perceive(self, feat: torch.Tensor) -> NMPOutput:
        b, _, h, w = feat.shape
        reg = self.reg_head(feat).view(b, self.cfg.num_anchors, self.num_plan_steps, 6, h, w)
        return NMPOutput(cls_logits=self.cls_head(feat), reg=reg)

    def perception(self, x: torch.Tensor) -> NMPOutput:
        """Only the perception header (detections + forecasts; ``cost`` is None): what the
        Manual-cost baseline needs."""
        return self._perceive(self.backbone(x))

    def forward(self, x: torch.Tensor) -> NMPOutput:
        feat = self.backbone(x)
        out = self._perceive(feat)
        clip = self.cfg.cost_clip
        out.cost = self.cost_head(feat).clamp(-clip, clip)
        return out


def for_inference(model: NMP) -> NMP:
    """A copy of ``model`` for fast CPU/GPU inference: every BatchNorm folded into the
    convolution before it (its running statistics, eval mode) and the weights in channels-last
    memory format (feed it ``x.contiguous(memory_format=torch.channels_last)``).  Outputs equal the
    original's to float rounding (about 1e-5); its parameters are frozen."""
    from torch.nn.utils.fusion import fuse_conv_bn_eval

    fast = copy.deepcopy(model).eval()
    for mod in list(fast.modules()):  # the input scale goes into block 1's first convolution
        norm, block1 = getattr(mod, "input_norm", None), getattr(mod, "block1", None)
        if isinstance(norm, InputNorm) and block1 is not None:
            with torch.no_grad():
                block1[0].weight.mul_(norm.scale[None, :, None, None])
            mod.input_norm = nn.Identity()
    for seq in fast.modules():
        if not isinstance(seq, nn.Sequential):
            continue
        mods = list(seq)
        for i in range(len(mods) - 1):
            conv, bn = mods[i], mods[i + 1]
            if isinstance(conv, (nn.Conv2d, nn.ConvTranspose2d)) and isinstance(bn, nn.BatchNorm2d):
                seq[i] = fuse_conv_bn_eval(conv, bn, transpose=isinstance(conv, nn.ConvTranspose2d))
                seq[i + 1] = nn.Identity()  # indices (e.g. ``cls_head[-1]``) stay where they were
    for p in fast.parameters():
        p.requires_grad_(False)
    return fast.to(memory_format=torch.channels_last)


def count_macs(model: nn.Module, x: torch.Tensor) -> int:
    """Multiply-accumulates of one forward pass on ``x`` (convolutions and transposed ones).

    Counted with forward hooks: a Conv2d costs ``out_pixels * Cout * Cin/groups * k*k``; a
    ConvTranspose2d ``in_pixels * Cin * Cout/groups * k*k``.  BN, ReLU, pooling and resizing are
    not counted (under 1 % here).
    """
    total = [0]

    def conv_hook(m: nn.Conv2d, inp, out) -> None:
        k = m.kernel_size[0] * m.kernel_size[1]
        total[0] += out.numel() * (m.in_channels // m.groups) * k

    def deconv_hook(m: nn.ConvTranspose2d, inp, out) -> None:
        k = m.kernel_size[0] * m.kernel_size[1]
        total[0] += inp[0].numel() * (m.out_channels // m.groups) * k

    hooks = []
    for m in model.modules():
        if isinstance(m, nn.ConvTranspose2d):
            hooks.append(m.register_forward_hook(deconv_hook))
        elif isinstance(m, nn.Conv2d):
            hooks.append(m.register_forward_hook(conv_hook))
    was_training = model.training
    model.eval()
    try:
        with torch.no_grad():
            model(x)
    finally:
        for h in hooks:
            h.remove()
        model.train(was_training)
    return total[0]
