"""Uncertainty of closed-loop scores: seeded bootstrap intervals of a suite's mean, and paired
comparisons of two planners over the seeds they share.

Both are over episodes (one seed = one episode).  The interval is the percentile bootstrap of
the mean (Efron & Tibshirani, *An Introduction to the Bootstrap*, 1993, ch. 13): ``n_boot``
resamples of the episodes with replacement, the 2.5th and 97.5th percentiles of their means.  For
a count (collisions) it is the interval of the mean count per episode.  The resampling is seeded
from the metric's and the suite's names, so the same episodes give the same bytes.

A paired comparison takes, per shared seed, the difference ``a - b``: its mean, the bootstrap
interval of that mean, and the two-sided exact sign test of the non-zero differences (binomial,
p = 0.5).  Seeds are shared between planners (the same traffic, the same ego route), so pairing
removes the between-seed variance that dominates 20-seed suites.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np

# the suite means that carry an interval (key "<metric>_ci95" in summary.json)
CI_METRICS = ("route_completion", "driving_score", "cls", "collisions", "collisions_at_fault")
N_BOOT = 10_000


def stable_seed(*names: str) -> int:
    """A seed from names (the same on every machine and run, unlike ``hash``)."""
    return zlib.crc32("/".join(names).encode())


def bootstrap_ci(values, seed: int, n_boot: int = N_BOOT, level: float = 0.95) -> tuple[float, float] | None:
    """The percentile-bootstrap ``level`` interval of the mean of ``values``; None when empty."""
    v = np.asarray([float(x) for x in values], np.float64)
    if len(v) == 0:
        return None
    if not 0 < level < 1:
        raise ValueError(f"level: must be in (0, 1), got {level}")
    rng = np.random.default_rng(seed)
    means = v[rng.integers(0, len(v), size=(n_boot, len(v)))].mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, (1 + level) / 2])
    return float(lo), float(hi)


def sign_test(diffs) -> float:
    """Two-sided exact sign test p-value of the non-zero differences (1.0 when there are none)."""
    d = [x for x in diffs if x != 0]
    n, k = len(d), sum(1 for x in d if x > 0)
    if n == 0:
        return 1.0
    tail = sum(math.comb(n, i) for i in range(0, min(k, n - k) + 1)) / 2 ** n
    return min(1.0, 2 * tail)


@dataclass(frozen=True)
class Paired:
    """``a - b`` over the seeds both planners ran."""

    seeds: int
    mean_a: float
    mean_b: float
    diff: float
    ci95: tuple[float, float]
    wins: int  # seeds where a > b
    losses: int
    ties: int
    p_sign: float


def paired(a: dict[int, float], b: dict[int, float], seed: int) -> Paired | None:
    """The paired comparison of per-seed values ``{seed: value}``; None without a shared seed."""
    shared = sorted(set(a) & set(b))
    if not shared:
        return None
    va = np.array([a[s] for s in shared], np.float64)
    vb = np.array([b[s] for s in shared], np.float64)
    d = va - vb
    return Paired(len(shared), float(va.mean()), float(vb.mean()), float(d.mean()),
                  bootstrap_ci(d, seed), int((d > 0).sum()), int((d < 0).sum()), int((d == 0).sum()),
                  sign_test(d.tolist()))
