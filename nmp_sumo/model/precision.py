"""Numeric precision of the network: fp32, or bf16 mixed precision where the hardware has bf16
matrix units.

``precision="auto"`` (the default of training, evaluation and the planner) means bf16 where the
device computes it natively -- a CPU with AMX tiles or AVX512-BF16 instructions, a CUDA GPU that
supports bf16 -- and fp32 elsewhere: on a CPU without them (an AVX512F-only Xeon, for one) oneDNN
emulates bf16 and it runs about 3x *slower* than fp32.  ``"bf16"`` asks for it anyway (tests of
the numerics), ``"fp32"`` turns it off.

Mixed precision here is ``torch.autocast``: convolutions and matrix products run in bf16, the
parameters, the optimizer's state and BatchNorm's running statistics stay fp32, and the network's
outputs are cast back to fp32 (:meth:`nmp_sumo.model.network.NMPOutput.float`) before any loss or
planning step reads them.
"""

from __future__ import annotations

import contextlib
from functools import lru_cache

import torch

PRECISIONS = ("auto", "fp32", "bf16")


@lru_cache(maxsize=1)
def cpu_has_bf16() -> bool:
    """The CPU computes bf16 natively: AMX tiles or AVX512-BF16 (torch's own probe, then the
    kernel's CPU flags)."""
    probe = getattr(torch.backends.cpu, "get_cpu_capability", None)
    if probe is not None and "AMX" in str(probe()).upper():
        return True
    for name in ("_is_amx_tile_supported", "_is_avx512_bf16_supported"):
        fn = getattr(torch.cpu, name, None)
        if fn is not None and fn():
            return True
    try:
        with open("/proc/cpuinfo") as f:
            flags = f.read()
    except OSError:
        return False
    return "amx_bf16" in flags or "avx512_bf16" in flags


def check_precision(name: str) -> str:
    """``name`` if it is one of :data:`PRECISIONS`, else a ValueError naming the field."""
    if name not in PRECISIONS:
        raise ValueError(f"precision: expected one of {', '.join(PRECISIONS)}, got {name!r}")
    return name


def resolve_precision(name: str, device: torch.device | str = "cpu") -> str:
    """``"fp32"`` or ``"bf16"``: ``name`` itself, or for ``"auto"`` what ``device`` runs fastest."""
    check_precision(name)
    if name != "auto":
        return name
    dev = torch.device(device)
    if dev.type == "cuda":
        return "bf16" if torch.cuda.is_bf16_supported() else "fp32"
    return "bf16" if cpu_has_bf16() else "fp32"


def autocast(precision: str, device: torch.device | str = "cpu"):
    """The context that runs the network at ``precision`` (``"fp32"``: a no-op)."""
    dev = torch.device(device)
    if resolve_precision(precision, dev) == "fp32":
        return contextlib.nullcontext()
    return torch.autocast(dev.type, dtype=torch.bfloat16)
