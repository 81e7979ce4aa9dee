"""The yield term of gamma: a negative trajectory that enters a junction through a yielding link
in front of a vehicle with priority is charged from its entry step on, by the closed loop's
PET / DRAC rule (:mod:`nmp_sumo.dataset.rules`, :mod:`nmp_sumo.dataset.conflicts`).

Synthetic crossing (no SUMO): the negative drives east along y = 0 from x = -20 m at 10 m/s for
3 s (steps every 0.5 s), 4.5 m x 1.8 m; a priority car drives north along x = 0.  Half widths
1.8 m: the corridor on the negative's footprint path (30 m of centre line + 2.25 m to its front)
is x in [-1.75, 1.75] sampled every 0.25 m, i.e. arclength [18.25, 21.75] m, so its front enters
at (18.25 - 2.25) / 10 = 1.6 s (first step at or after: k = 4, t = 2.0 s) and its rear leaves at
(21.75 + 2.25) / 10 = 2.4 s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from nmp_sumo.dataset.conflicts import PriorityVehicle, YieldContext
from nmp_sumo.dataset.rules import yield_violations
from nmp_sumo.dataset.yield_rule import (ConflictTrack, conflict_area, conflict_areas, encounter, encounters,
                                         failures, is_failure)
from nmp_sumo.model.losses import LossConfig

L, W = 4.5, 1.8
STEPS = np.arange(7) * 0.5


def _car(arrival: float, speed: float = 10.0, t_end: float = 12.0) -> PriorityVehicle:
    """A priority car north along x = 0 from y = -30 m whose front reaches the corridor of the
    negative (y = -1.75 m, arclength 28.25 m on its path) at ``arrival`` [s]."""
    t = np.round(np.arange(0.0, t_end + 1e-9, 0.1), 6)
    s0 = 28.25 - 0.5 * L - speed * arrival
    return PriorityVehicle("car", 7, np.array([[0.0, -30.0], [0.0, 30.0]]), 0.0, t, s0 + speed * t,
                           np.full(len(t), speed), np.zeros(len(t)), L, W)


def _negative(speed: float = 10.0, stop_at: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """World positions (1, 7, 2) and headings (1, 7): east from x = -20 m at ``speed``, or braking
    to a stop at x = ``stop_at``."""
    if stop_at is None:
        x = -20.0 + speed * STEPS
    else:
        d = stop_at + 20.0
        x = -20.0 + np.minimum(speed * STEPS - speed ** 2 * STEPS ** 2 / (4 * d), d)
    return np.stack([x, np.zeros(7)], -1)[None], np.zeros((1, 7))


def test_constant_speed_in_front_of_a_priority_car_is_charged_from_the_entry_step():
    yc = YieldContext(0.5, (_car(arrival=2.9),))  # arrives 0.5 s after the negative's rear left
    xy, h = _negative()
    bad = yield_violations(yc, xy, h, (L, W))
    assert bad[0].tolist() == [False, False, False, False, True, True, True]
    # the same car 3 s behind it: PET 3.5 s, DRAC 10^2 / (2 x 34) < 3.35: no failure
    assert not yield_violations(YieldContext(0.5, (_car(arrival=5.9),)), xy, h, (L, W)).any()
    # the car through the corridor before the negative gets there: the negative yielded
    assert not yield_violations(YieldContext(0.5, (_car(arrival=0.5),)), xy, h, (L, W)).any()
    # braking to a stop 10 m before the corridor never enters it
    xs, hs = _negative(stop_at=-12.0)
    assert not yield_violations(yc, xs, hs, (L, W)).any()


def test_vectorised_conflict_areas_and_encounters_equal_the_closed_loop_functions():
    rng = np.random.default_rng(3)
    other = np.array([[0.0, -30.0], [0.0, -4.0], [3.0, 0.0], [12.0, 2.0], [40.0, 2.0]])
    n = 60
    v = rng.uniform(0.0, 18.0, n)
    h = rng.uniform(-0.5, 0.5, n)[:, None] + rng.uniform(-0.05, 0.05, n)[:, None] * v[:, None] * STEPS
    step = np.stack([np.cos(h), np.sin(h)], -1) * (v[:, None, None] * 0.5)
    paths = np.concatenate([np.zeros((n, 1, 2)), np.cumsum(step[:, :-1], 1)], 1) + [[[-20.0, 0.0]]]
    paths[:3] = paths[:3, :1]  # standing still
    got = conflict_areas(paths, other, 1.8)
    hits = 0
    for i in range(n):
        ref = conflict_area(paths[i], other, 1.8)
        if ref is None:
            assert np.isnan(got[i]).all(), i
        else:
            hits += 1
            np.testing.assert_allclose(got[i], ref, atol=1e-9)
    assert 10 < hits < n
    # encounters: rows against encounter of the same tracks
    car = _car(arrival=2.0)
    s = np.cumsum(rng.uniform(0.0, 8.0, (n, 7)), 1) - rng.uniform(0.0, 10.0, (n, 1))
    a_in = rng.uniform(5.0, 25.0, n)
    a_out = a_in + rng.uniform(0.5, 6.0, n)
    b_in = rng.uniform(20.0, 35.0, n)
    b_out = b_in + 3.6
    enc = encounters(STEPS, s, L, a_in, a_out, car.conflict_track(0.0, 0.0), b_in, b_out)
    fail = failures(enc)
    for i in range(n):
        ego = ConflictTrack(STEPS, s[i], np.zeros(7), np.zeros(7), L, a_in[i], a_out[i])
        r = encounter(ego, car.conflict_track(b_in[i], b_out[i]))
        assert bool(enc.ego_entered_first[i]) == r.ego_entered_first
        for name in ("pet", "drac", "drac_kinematic", "drac_applied"):
            x, y = float(getattr(enc, name)[i]), getattr(r, name)
            assert (math.isnan(x) and math.isnan(y)) or x == pytest.approx(y, rel=1e-9, abs=1e-12), (i, name)
        assert bool(fail[i]) == is_failure(r)
    assert 0 < fail.sum() < n


def test_the_flag_is_a_checked_loss_setting():
    from nmp_sumo.model.config import TrainConfig, apply_overrides
    from nmp_sumo.errors import UserError

    assert LossConfig().yield_violations is False
    assert apply_overrides(TrainConfig(), ["loss.yield_violations=true"]).loss.yield_violations is True
    with pytest.raises(UserError):
        apply_overrides(TrainConfig(), ["loss.yield_violations=maybe"])
    with pytest.raises(ValueError, match="yield_violations"):
        LossConfig(yield_violations=1)
