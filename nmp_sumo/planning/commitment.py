"""Plan commitment: temporal consistency for a sampling planner that replans in closed loop.

The paper's planner (Eq. (1)) is evaluated open loop, one frame at a time.  Replanning it at
10 Hz in closed loop exposes a failure the paper never meets: where the learned cost has two
near-equal valleys — the two lanes of a multi-lane route, which the edge-level route channel
does not tell apart — successive argmins, each drawn from a fresh set of samples, alternate
between them.  The tracker executes the first tenth of a second of each, so the ego neither
stays nor changes lanes: it drives on the lane line, beside the traffic of the next lane.

The remedy is the consistency term of sampling and lattice planners that replan (Werling et al.,
ICRA 2010, and the lattice planners after it): a candidate is charged for how far it strays
*sideways* from the previous plan at the same instants,

    J(s) = sum_t c_t(s_t) + w * sum_t d_lat(s_t, p_t)^2,

``p_t`` the previous plan at the same absolute time (extrapolated at its last velocity past its
end) and ``d_lat`` the offset across its direction of travel.  Along-track deviation is free, so
braking, stopping and speeding up are never resisted; only a lateral switch must pay for itself,
which a lane the cost prefers clearly does and an obstacle in the path does by far.  ``w = 0``
is the paper's planner exactly.
"""

from __future__ import annotations

import numpy as np

from nmp_sumo.geometry import ego_to_world


class PlanCommitment:
    """Remembers the last plan of an episode and charges candidates for leaving it sideways.

    ``weight`` [cost / m^2]; 0 turns it off (the penalty is then identically 0)."""

    def __init__(self, weight: float) -> None:
        if not (weight >= 0 and np.isfinite(weight)):
            raise ValueError(f"commitment: the weight must be a finite number >= 0, got {weight}")
        self.weight = float(weight)
        self._prev: tuple[np.ndarray, np.ndarray] | None = None  # absolute times (T,), world xy (T, 2)

    def reset(self) -> None:
        """Forget the previous plan (a new episode)."""
        self._prev = None

    def remember(self, now: float, rel_t: np.ndarray, xy_world: np.ndarray) -> None:
        """The plan chosen at ``now`` [s]: waypoints ``xy_world (T, 2)`` at ``now + rel_t``."""
        if self.weight > 0:
            self._prev = (now + np.asarray(rel_t, np.float64), np.asarray(xy_world, np.float64).copy())

    def _reference(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """The previous plan at absolute ``times (T,)``: positions (T, 2) and unit directions of
        travel (T, 2), or None where it says nothing (no plan yet, or it has expired)."""
        if self._prev is None:
            return None
        pt, pxy = self._prev
        if times[0] > pt[-1]:
            return None
        seg = np.diff(pxy, axis=0)
        dt = np.diff(pt)
        k = np.clip(np.searchsorted(pt, times, side="right") - 1, 0, len(pt) - 2)
        frac = (times - pt[k])[:, None] / dt[k][:, None]
        pos = pxy[k] + frac * seg[k]  # frac > 1 past the end: the last segment's velocity
        norm = np.linalg.norm(seg, axis=1)
        if not np.any(norm > 1e-3):
            return None  # a standing plan has no direction of travel
        # a segment that barely moves takes the direction of the last moving one before it
        # (the first moving one for leading standstill)
        moving = np.flatnonzero(norm > 1e-3)
        idx = np.searchsorted(moving, np.arange(len(seg)), side="right") - 1
        idx = moving[np.clip(idx, 0, len(moving) - 1)]
        direction = seg[idx] / norm[idx][:, None]
        return pos, direction[k]

    def for_input(self, inp, time_cfg):
        """The ``extra_cost`` callable for :func:`nmp_sumo.model.sampler.plan` at planner input ``inp``
        (``time_cfg``: the preset's :class:`~nmp_sumo.config.TimeConfig`)."""
        rel_t = np.asarray(time_cfg.plan_times, np.float64)
        ego_xy = np.array([inp.ego.x, inp.ego.y], np.float64)
        return lambda cands: self.penalty(inp.time, rel_t, ego_xy, inp.ego.heading, cands.xy)

    def penalty(self, now: float, rel_t: np.ndarray, ego_xy: np.ndarray, ego_heading: float,
                candidates_ego: np.ndarray) -> np.ndarray | None:
        """``w * sum_t d_lat^2`` for candidates ``(N, T, 2)`` in the ego frame at ``now`` (ego at
        ``ego_xy``, ``ego_heading``); None when there is nothing to be consistent with."""
        if self.weight == 0:
            return None
        ref = self._reference(now + np.asarray(rel_t, np.float64))
        if ref is None:
            return None
        pos, direction = ref
        c = np.asarray(candidates_ego, np.float64)
        world = ego_to_world(c.reshape(-1, 2), np.asarray(ego_xy, np.float64), float(ego_heading))
        d = world.reshape(c.shape) - pos[None]
        lat = d[..., 1] * direction[None, :, 0] - d[..., 0] * direction[None, :, 1]
        return (self.weight * np.square(lat).sum(axis=1)).astype(np.float32)
