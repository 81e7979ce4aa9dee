"""Trajectory sampler (Fresnel clothoids, stops, limits) and planner scoring (Eq. (1))."""

import numpy as np
import pytest
import torch
from scipy.integrate import quad
from scipy.special import fresnel

from nmp_sumo.config import GridConfig, TimeConfig, get_preset
from nmp_sumo.model.sampler import CLOTHOID, SamplerConfig, arc_length, path_points, plan, \
    sample_trajectories, score, waypoint_costs

TIME = TimeConfig()


@pytest.mark.parametrize("x", [0.0, 0.3, 1.0, 2.5, -1.7, 4.2])
def test_fresnel_matches_numerical_integration(x):
    s, c = fresnel(x)
    s_num = quad(lambda u: np.sin(np.pi * u * u / 2), 0, x, limit=200)[0]
    c_num = quad(lambda u: np.cos(np.pi * u * u / 2), 0, x, limit=200)[0]
    assert s == pytest.approx(s_num, abs=1e-10)
    assert c == pytest.approx(c_num, abs=1e-10)


@pytest.mark.parametrize("v0,k0", [(8.0, 0.02), (0.0, 0.0), (12.0, -0.03), (3.0, 0.15)])
def test_paths_start_at_the_ego_state_never_reverse_and_respect_limits(v0, k0):
    cfg = SamplerConfig()
    tr = sample_trajectories(4000, v0, k0, TIME, np.random.default_rng(1), cfg)
    assert tr.xy.shape == (4000, 7, 2)
    np.testing.assert_allclose(tr.xy[:, 0], 0.0, atol=1e-9)
    np.testing.assert_allclose(tr.heading[:, 0], 0.0, atol=1e-9)
    np.testing.assert_allclose(tr.speed[:, 0], v0)
    clo = tr.kind == CLOTHOID
    assert clo.sum() > 500
    np.testing.assert_allclose(tr.curvature[clo, 0], k0, atol=1e-9)
    assert (tr.speed >= 0).all()
    # never reverse: distance along the heading grows monotonically
    step = np.diff(tr.xy, axis=1)
    along = step[..., 0] * np.cos(tr.heading[:, :-1]) + step[..., 1] * np.sin(tr.heading[:, :-1])
    assert (along >= -1e-6).all()
    assert (np.abs(tr.curvature) <= max(cfg.max_curvature, abs(k0)) + 1e-9).all()
    lat = tr.speed ** 2 * np.abs(tr.curvature)
    assert (lat <= max(cfg.max_lateral_accel, v0 * v0 * abs(k0)) + 1e-6).all()
    counts = np.bincount(tr.kind, minlength=3) / len(tr)
    np.testing.assert_allclose(counts, [0.5, 0.25, 0.25], atol=0.05)


def test_a_stopping_trajectory_stays_stopped():
    xi, v = arc_length(np.array([4.0]), np.array([-4.0]), np.array(TIME.plan_times))
    np.testing.assert_allclose(v[0], [4, 2, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(xi[0], [0, 1.5, 2, 2, 2, 2, 2])


def test_physics_20_mps_for_2_s_is_40_m():
    xi, _ = arc_length(np.array([20.0]), np.array([0.0]), np.array([2.0]))
    assert xi[0, 0] == pytest.approx(40.0)


def test_clothoid_geometry_is_consistent():
    """Heading is the direction of travel, curvature its derivative, and steps are arc lengths."""
    xi = np.linspace(0, 30, 3001)[None]
    xy, h, k = path_points(np.array([CLOTHOID]), np.array([0.02]), np.array([20.0]),
                           np.array([-1.0]), np.array([0.0]), xi)
    d = np.diff(xy[0], axis=0)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 0.01, rtol=1e-5)
    np.testing.assert_allclose(np.arctan2(d[:, 1], d[:, 0]), 0.5 * (h[0, 1:] + h[0, :-1]), atol=1e-6)
    np.testing.assert_allclose(np.diff(h[0]) / 0.01, 0.5 * (k[0, 1:] + k[0, :-1]), atol=1e-6)
    np.testing.assert_allclose(k[0], 0.02 - np.pi * xi[0] / 400, atol=1e-12)


def test_same_seed_same_bytes():
    a = sample_trajectories(100, 5.0, 0.01, TIME, np.random.default_rng(7))
    b = sample_trajectories(100, 5.0, 0.01, TIME, np.random.default_rng(7))
    assert a.xy.tobytes() == b.xy.tobytes()


GRID = GridConfig(x_min=-2.0, x_max=2.0, y_min=-2.0, y_max=2.0, voxel=1.0)  # 4 x 4 cells


def test_indexing_a_hand_made_cost_volume():
    cost = torch.zeros(2, 4, 4)
    cost[0] = torch.arange(16.0).view(4, 4)  # c[r, c] = 4 r + c
    cost[1] = 100.0
    # pixel centre of (row 1, col 2) is x = 2 - 1.5 = 0.5, y = 2 - 2.5 = -0.5
    xy = torch.tensor([[[0.5, -0.5], [0.0, 0.0]],
                       # half-way between centres (1, 2), (1, 3), (2, 2), (2, 3): mean of 6, 7, 10, 11
                       [[0.0, -1.0], [0.0, 0.0]],
                       # a quarter of the way from (0, 0) to (0, 1): 0.75 * 0 + 0.25 * 1
                       [[1.5, 1.25], [0.0, 0.0]]])
    c = waypoint_costs(cost, xy, GRID)
    assert c[0, 0].item() == pytest.approx(6.0)
    assert c[1, 0].item() == pytest.approx(8.5)
    assert c[2, 0].item() == pytest.approx(0.25)
    np.testing.assert_allclose(score(cost, xy, GRID).numpy(), [106.0, 108.5, 100.25])


def test_indexing_is_differentiable_in_the_cost():
    cost = torch.zeros(1, 4, 4, requires_grad=True)
    waypoint_costs(cost, torch.tensor([[[0.0, -1.0]]]), GRID).sum().backward()
    assert cost.grad[0, 1:3, 2:4].sum().item() == pytest.approx(1.0)
    assert (cost.grad[0, 1:3, 2:4] == 0.25).all()


def test_planner_picks_the_planted_low_cost_corridor():
    p = get_preset("cpu")
    g = p.grid
    cost = torch.full((p.time.num_plan_steps, g.H, g.W), 50.0)
    # corridor: a left curve of radius 40 m at 8 m/s -> waypoints (40 sin(v t / 40), 40 (1 - cos(.)))
    t = np.asarray(p.time.plan_times)
    th = 8.0 * t / 40.0
    target = np.stack([40 * np.sin(th), 40 * (1 - np.cos(th))], -1)
    rows = torch.arange(g.H)[:, None] + 0.5
    cols = torch.arange(g.W)[None, :] + 0.5
    for i, (x, y) in enumerate(target):
        r, c = (g.x_max - x) / g.voxel, (g.y_max - y) / g.voxel
        cost[i] = torch.minimum(cost[i], torch.hypot(rows - r, cols - c) * 5.0)
    pl = plan(cost, 8.0, 1 / 40.0, g, p.time, num_samples=10_000, seed=0)
    assert np.abs(pl.xy - target).max() < 1.0
    assert pl.cost == pytest.approx(float(score(cost, torch.from_numpy(pl.candidates.xy).float(), g).min()))


@pytest.mark.parametrize("preset", ["cpu", "tiny"])
def test_the_planners_compiled_scorer_is_the_differentiable_score(preset):
    """plan() ranks candidates with a compiled kernel; it must agree with score() everywhere,
    waypoints off the grid (clamped to the border) included."""
    from nmp_sumo.model.sampler import _score_kernel

    p = get_preset(preset)
    g = p.grid
    cost = torch.randn(p.time.num_plan_steps, g.H, g.W, generator=torch.Generator().manual_seed(0)) * 50
    xy = sample_trajectories(3000, 9.0, 0.02, p.time, np.random.default_rng(5)).xy.astype(np.float32)
    xy[:100] *= 25.0  # far outside the grid, on every side
    xy[100:200, :, 1] -= 40.0
    fast = _score_kernel(cost.numpy(), xy, g.x_max, g.y_max, g.voxel)
    ref = score(cost, torch.from_numpy(xy), g).numpy()
    np.testing.assert_allclose(fast, ref, rtol=1e-5, atol=1e-3)
    assert int(np.argmin(fast)) == int(np.argmin(ref))
