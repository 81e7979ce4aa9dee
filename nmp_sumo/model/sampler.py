"""The trajectory sampler and the planner (paper section 3.2, Eq. (1)).

A trajectory is a path (straight line, circle or clothoid, probabilities 0.5 / 0.25 / 0.25) and a
velocity profile along it (constant acceleration ``~ U[-5, 5] m/s^2`` from the initial speed; the
speed is clamped at 0, so a trajectory that stops stays stopped).  Every path starts at the ego
pose: origin, heading 0, in the ego frame.

Clothoid (Eq. (clothoid)): ``s(xi) = s0 + a [C(xi/a) T0 + S(xi/a) N0]`` with the Fresnel integrals
``C, S`` (exact, ``scipy.special.fresnel``, whose convention is the paper's ``cos/sin(pi u^2 / 2)``).
On the canonical curve the curvature at parameter ``u`` is ``pi u / a``; the start point is where
it equals the ego's current curvature, ``u0 = kappa0 a / pi``; the scale ``a ~ U[6, 80] m``; a
fair coin mirrors the curve (turning right instead of left).  Along the path the curvature is
then ``kappa0 +- pi xi / a^2``.

Straight lines and circles are sampled separately, as in the paper; a circle's curvature is
uniform within the limits.  Neither follows the ego's current curvature (only clothoids do).

Drivability (bicycle model): a candidate is kept only if ``|kappa| <= max_curvature`` and
``v^2 |kappa| <= max_lateral_accel`` on a 0.1 s grid over the horizon (an initial state that
already exceeds the lateral limit is tolerated up to its own level); rejected candidates are
replaced by new draws of the same kind (so the kind mix stays 0.5 / 0.25 / 0.25), and, should
eight draws fail, by straight lines (always drivable).  A circle's curvature is drawn within what
its fastest point allows.

The planner scores a candidate by bilinear indexing of ``c_t`` at its waypoint ``s_t`` (between
pixel centres, clamped at the border) summed over ``t`` and returns the argmin (Eq. (1)).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
import torch
from numba import njit
from scipy.special import fresnel

from nmp_sumo.config import GridConfig, TimeConfig

STRAIGHT, CIRCLE, CLOTHOID = 0, 1, 2


@dataclass(frozen=True)
class SamplerConfig:
    """Sampling distribution and drivability limits."""

    p_straight: float = 0.5
    p_circle: float = 0.25  # the clothoid gets the rest (0.25)
    min_scale: float = 6.0  # [m] clothoid scale a
    max_scale: float = 80.0  # [m]
    min_accel: float = -5.0  # [m/s^2]
    max_accel: float = 5.0  # [m/s^2]
    max_curvature: float = 0.2  # [1/m] ~ 0.5 rad steering on a 2.7 m wheelbase
    max_lateral_accel: float = 6.0  # [m/s^2]
    check_dt: float = 0.1  # [s] grid on which the limits are checked

    def __post_init__(self) -> None:
        if not (0 <= self.p_straight and 0 <= self.p_circle and self.p_straight + self.p_circle <= 1):
            raise ValueError("p_straight: p_straight, p_circle must be >= 0 with a sum <= 1")
        if not 0 < self.min_scale <= self.max_scale:
            raise ValueError(f"min_scale: need 0 < min_scale <= max_scale [m], got "
                             f"{self.min_scale}, {self.max_scale}")
        if self.min_accel > self.max_accel:
            raise ValueError("min_accel: must be <= max_accel [m/s^2]")
        if self.max_curvature <= 0:
            raise ValueError(f"max_curvature: must be > 0 [1/m], got {self.max_curvature}")
        if self.max_lateral_accel <= 0:
            raise ValueError(f"max_lateral_accel: must be > 0 [m/s^2], got {self.max_lateral_accel}")
        if self.check_dt <= 0:
            raise ValueError(f"check_dt: must be > 0 [s], got {self.check_dt}")


@dataclass(frozen=True)
class Trajectories:
    """``N`` candidate trajectories at the ``T`` output times."""

    xy: np.ndarray  # (N, T, 2) [m] ego frame
    heading: np.ndarray  # (N, T) [rad]
    speed: np.ndarray  # (N, T) [m/s], >= 0
    curvature: np.ndarray  # (N, T) [1/m]
    kind: np.ndarray  # (N,) int8: STRAIGHT, CIRCLE or CLOTHOID
    accel: np.ndarray  # (N,) [m/s^2] the sampled constant acceleration
    init_speed: np.ndarray  # (N,) [m/s] the initial speed each one starts from

    def __len__(self) -> int:
        return int(self.xy.shape[0])


def arc_length(v0: np.ndarray, accel: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance ``xi`` [m] and speed [m/s] at times ``t`` ``(T,)`` for ``(N,)`` profiles; stops at 0."""
    v0 = np.asarray(v0, np.float64)[:, None]
    a = np.asarray(accel, np.float64)[:, None]
    t = np.asarray(t, np.float64)[None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        t_stop = np.where(a < 0, v0 / np.where(a < 0, -a, 1.0), np.inf)
    te = np.minimum(t, t_stop)
    return v0 * te + 0.5 * a * te * te, np.maximum(v0 + a * te, 0.0)


def path_points(kind: np.ndarray, kappa0: np.ndarray, scale: np.ndarray, mirror: np.ndarray,
                circle_kappa: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points ``(N, T, 2)``, heading and curvature ``(N, T)`` at arc lengths ``xi`` ``(N, T)``.

    ``mirror`` is +1 (curvature increasing along the path, the canonical clothoid) or -1.
    """
    kappa = np.zeros_like(xi)
    k_const = np.where(kind == CIRCLE, circle_kappa, 0.0)[:, None]
    kappa[:] = k_const
    x = xi.copy()
    y = np.zeros_like(xi)
    # circles (and the straight limit): x = sin(k xi)/k, y = (1 - cos(k xi))/k
    circ = kind == CIRCLE
    if circ.any():
        k = k_const[circ]
        kx = k * xi[circ]
        small = np.abs(k) < 1e-9
        safe = np.where(small, 1.0, k)
        x[circ] = np.where(small, xi[circ], np.sin(kx) / safe)
        y[circ] = np.where(small, 0.5 * k * xi[circ] ** 2, (1 - np.cos(kx)) / safe)
    heading = kappa * xi
    clo = kind == CLOTHOID
    if clo.any():
        a = scale[clo, None]
        m = mirror[clo, None]
        u0 = m * kappa0[clo, None] * a / np.pi  # canonical parameter of the start point
        u = u0 + xi[clo] / a
        s_u, c_u = fresnel(u)
        s_0, c_0 = fresnel(u0)
        dx, dy = a * (c_u - c_0), a * (s_u - s_0)
        th0 = 0.5 * np.pi * u0 * u0
        cs, sn = np.cos(th0), np.sin(th0)
        x[clo] = cs * dx + sn * dy  # rotate by -th0 so the start heading is 0
        y[clo] = m * (-sn * dx + cs * dy)  # mirror flips the lateral side
        heading[clo] = m * (0.5 * np.pi * (u * u - u0 * u0))
        kappa[clo] = m * np.pi * u / a
    return np.stack([x, y], -1), heading, kappa


def sample_trajectories(n: int, init_speed: float | np.ndarray, init_curvature: float | np.ndarray,
                        time: TimeConfig, rng: np.random.Generator,
                        cfg: SamplerConfig = SamplerConfig()) -> Trajectories:
    """``n`` drivable candidates from the ego state (scalars, or ``(n,)`` arrays: one per candidate)."""
    if n < 1:
        raise ValueError(f"n: must be >= 1, got {n}")
    v0_all = np.broadcast_to(np.asarray(init_speed, np.float64), (n,)).copy()
    k0_all = np.broadcast_to(np.asarray(init_curvature, np.float64), (n,)).copy()
    if (v0_all < 0).any():
        raise ValueError("init_speed: must be >= 0 [m/s]")
    t_out = np.asarray(time.plan_times, np.float64)
    n_check = int(np.ceil(time.horizon / cfg.check_dt)) + 1
    t_chk = np.linspace(0.0, time.horizon, n_check)
    u = rng.random(n)
    kind_all = np.where(u < cfg.p_straight, STRAIGHT,
                        np.where(u < cfg.p_straight + cfg.p_circle, CIRCLE, CLOTHOID)).astype(np.int8)
    keep: list[dict] = []
    need = np.arange(n)  # candidate slots still to fill; a slot keeps its kind across redraws
    for _ in range(8):
        m = len(need)
        v0, k0, kind = v0_all[need], k0_all[need], kind_all[need]
        scale = rng.uniform(cfg.min_scale, cfg.max_scale, m)
        mirror = np.where(rng.random(m) < 0.5, 1.0, -1.0)
        accel = rng.uniform(cfg.min_accel, cfg.max_accel, m)
        # a circle's curvature: uniform within what its fastest point allows
        v_top = np.maximum(v0, v0 + accel * time.horizon)
        k_top = np.minimum(cfg.max_curvature, cfg.max_lateral_accel / np.maximum(v_top, 1e-3) ** 2)
        circle_k = rng.uniform(-1.0, 1.0, m) * k_top
        ok = _drivable(kind, k0, scale, mirror, circle_k, v0, accel, t_chk, cfg)
        keep.append(dict(slot=need[ok], kind=kind[ok], scale=scale[ok], mirror=mirror[ok],
                         circle_k=circle_k[ok], accel=accel[ok]))
        need = need[~ok]
        if len(need) == 0:
            break
    if len(need):  # fall back to straight lines, always drivable
        keep.append(dict(slot=need, kind=np.full(len(need), STRAIGHT, np.int8),
                         scale=np.full(len(need), cfg.min_scale), mirror=np.ones(len(need)),
                         circle_k=np.zeros(len(need)),
                         accel=rng.uniform(cfg.min_accel, cfg.max_accel, len(need))))
    cat = {k: np.concatenate([d[k] for d in keep]) for k in keep[0]}
    order = np.argsort(cat["slot"], kind="stable")
    cat = {k: v[order] for k, v in cat.items()}
    xi, speed = arc_length(v0_all, cat["accel"], t_out)
    xy, heading, kappa = path_points(cat["kind"], k0_all, cat["scale"], cat["mirror"],
                                     cat["circle_k"], xi)
    return Trajectories(xy=xy, heading=heading, speed=speed, curvature=kappa, kind=cat["kind"],
                        accel=cat["accel"], init_speed=v0_all)


def _drivable(kind, k0, scale, mirror, circle_k, v0, accel, t_chk, cfg: SamplerConfig) -> np.ndarray:
    """``(m,)`` bool: curvature and lateral acceleration within the limits on the check grid."""
    f = lambda a: np.ascontiguousarray(a, np.float64)  # noqa: E731
    return _drivable_kernel(np.ascontiguousarray(kind, np.int8), f(k0), f(scale), f(mirror),
                            f(circle_k), f(v0), f(accel), f(t_chk), float(cfg.max_curvature),
                            float(cfg.max_lateral_accel))


@njit(cache=True)
def _drivable_kernel(kind, k0, scale, mirror, circle_k, v0, accel, t_chk, max_k, max_lat):
    # One candidate at a time, leaving at its first violation; the same arithmetic as
    # :func:`arc_length` (a stop clamps the distance and speed), so the verdicts are those of the
    # vectorised check it replaced.
    m = kind.shape[0]
    out = np.ones(m, np.bool_)
    for i in range(m):
        a = accel[i]
        t_stop = v0[i] / -a if a < 0 else np.inf
        lat_limit = max(max_lat, v0[i] * v0[i] * abs(k0[i]) + 1e-9)
        k_limit = max(max(max_k, 0.0), abs(k0[i]) + 1e-9)
        for j in range(t_chk.shape[0]):
            te = min(t_chk[j], t_stop)
            xi = v0[i] * te + 0.5 * a * te * te
            v = max(v0[i] + a * te, 0.0)
            if kind[i] == CLOTHOID:
                kap = k0[i] + mirror[i] * np.pi * xi / scale[i] ** 2
            elif kind[i] == CIRCLE:
                kap = circle_k[i]
            else:
                kap = 0.0
            if abs(kap) > k_limit or v * v * abs(kap) > lat_limit:
                out[i] = False
                break
    return out


# --- scoring and planning ---------------------------------------------------------------------

def _bilinear_index(cost: torch.Tensor, xy: torch.Tensor, grid: GridConfig) -> torch.Tensor:
    """cost ``(B, T, H, W)``, xy ``(B, N, T, 2)`` [m] -> per-waypoint cost ``(B, N, T)``."""
    b, t, h, w = cost.shape
    # continuous pixel coordinates with pixel centres at integers
    r = (grid.x_max - xy[..., 0]) / grid.voxel - 0.5
    c = (grid.y_max - xy[..., 1]) / grid.voxel - 0.5
    r = r.clamp(0.0, h - 1.0)
    c = c.clamp(0.0, w - 1.0)
    r0 = r.floor().clamp(max=h - 2 if h > 1 else 0)
    c0 = c.floor().clamp(max=w - 2 if w > 1 else 0)
    fr, fc = r - r0, c - c0
    r0l, c0l = r0.long(), c0.long()
    r1l, c1l = (r0l + 1).clamp(max=h - 1), (c0l + 1).clamp(max=w - 1)
    base = (torch.arange(b, device=cost.device)[:, None, None] * t
            + torch.arange(t, device=cost.device)[None, None, :]) * (h * w)  # (B, 1, T)
    flat = cost.reshape(-1)
    g = lambda rr, cc: flat[base + rr * w + cc]  # noqa: E731
    return ((1 - fr) * (1 - fc) * g(r0l, c0l) + (1 - fr) * fc * g(r0l, c1l)
            + fr * (1 - fc) * g(r1l, c0l) + fr * fc * g(r1l, c1l))


def waypoint_costs(cost: torch.Tensor, xy: torch.Tensor, grid: GridConfig) -> torch.Tensor:
    """Bilinear ``c_t(s_t)``: cost ``(T, H, W)`` with xy ``(N, T, 2)`` -> ``(N, T)``; or batched
    cost ``(B, T, H, W)`` with xy ``(B, N, T, 2)`` -> ``(B, N, T)``.  Differentiable in ``cost``."""
    xy = torch.as_tensor(xy, dtype=cost.dtype, device=cost.device)
    if cost.dim() == 3:
        return _bilinear_index(cost[None], xy[None], grid)[0]
    return _bilinear_index(cost, xy, grid)


def score(cost: torch.Tensor, trajectories: torch.Tensor | np.ndarray, grid: GridConfig) -> torch.Tensor:
    """Eq. (1)'s objective: ``sum_t c_t(s_t)`` of each of ``(N, T, 2)`` candidates -> ``(N,)``."""
    return waypoint_costs(cost, trajectories, grid).sum(-1)


@dataclass(frozen=True)
class Plan:
    """The planner's answer."""

    xy: np.ndarray  # (T, 2) [m] chosen trajectory, ego frame
    heading: np.ndarray  # (T,) [rad]
    speed: np.ndarray  # (T,) [m/s]
    index: int  # its index among the candidates
    cost: float  # its summed cost
    candidates: Trajectories  # every candidate that was scored


def plan(cost: torch.Tensor, init_speed: float, init_curvature: float, grid: GridConfig,
         time: TimeConfig, num_samples: int = 10_000, seed: int = 0,
         cfg: SamplerConfig = SamplerConfig(),
         extra_cost: Callable[[Trajectories], np.ndarray | None] | None = None) -> Plan:
    """Sample ``num_samples`` candidates from the ego state, score them in ``cost`` ``(T, H, W)``,
    return the cheapest (Eq. (1)).  ``extra_cost``, given the candidates (:class:`Trajectories`,
    ego frame), adds a term to each score before the argmin (closed loop: plan commitment,
    :mod:`nmp_sumo.planning.commitment`, and the collision guard, :mod:`nmp_sumo.planning.guard`);
    ``Plan.cost`` stays the cost volume's sum."""
    if cost.dim() != 3 or cost.shape[0] != time.num_plan_steps:
        raise ValueError(f"cost: expected (T={time.num_plan_steps}, H, W), got {tuple(cost.shape)}")
    cands = sample_trajectories(num_samples, max(0.0, float(init_speed)), float(init_curvature),
                                time, np.random.default_rng(seed), cfg)
    c = cost.detach().to("cpu", torch.float32).contiguous().numpy()
    s = _score_kernel(c, np.ascontiguousarray(cands.xy, np.float32), float(grid.x_max),
                      float(grid.y_max), float(grid.voxel))
    extra = extra_cost(cands) if extra_cost is not None else None
    i = int(np.argmin(s if extra is None else s + extra))
    return Plan(xy=cands.xy[i], heading=cands.heading[i], speed=cands.speed[i], index=i,
                cost=float(s[i]), candidates=cands)


@njit(cache=True)
def _score_kernel(cost, xy, x_max, y_max, voxel):
    # :func:`score` without autograd, for the planner's argmin: the same bilinear rule (pixel
    # centres at integers, clamped at the border) in float32, one candidate at a time.
    t_n, h, w = cost.shape
    n = xy.shape[0]
    out = np.zeros(n, np.float32)
    r_hi = np.float32(h - 2 if h > 1 else 0)
    c_hi = np.float32(w - 2 if w > 1 else 0)
    for i in range(n):
        acc = np.float32(0.0)
        for t in range(t_n):
            r = min(max((np.float32(x_max) - xy[i, t, 0]) / np.float32(voxel) - np.float32(0.5),
                        np.float32(0.0)), np.float32(h - 1))
            c = min(max((np.float32(y_max) - xy[i, t, 1]) / np.float32(voxel) - np.float32(0.5),
                        np.float32(0.0)), np.float32(w - 1))
            r0 = min(np.floor(r), r_hi)
            c0 = min(np.floor(c), c_hi)
            fr, fc = r - r0, c - c0
            r0i, c0i = int(r0), int(c0)
            r1i, c1i = min(r0i + 1, h - 1), min(c0i + 1, w - 1)
            acc += ((1 - fr) * (1 - fc) * cost[t, r0i, c0i] + (1 - fr) * fc * cost[t, r0i, c1i]
                    + fr * (1 - fc) * cost[t, r1i, c0i] + fr * fc * cost[t, r1i, c1i])
        out[i] = acc
    return out
