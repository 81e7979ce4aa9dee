"""Benchmark of the LiDAR: our raycaster against Open3D's ``RaycastingScene`` (Embree), same scene,
same run; and the 10-sweep voxelization at the paper grid.

    nmp-sumo bench lidar                 # table, then one JSON line
    nmp-sumo bench lidar --json          # only the JSON line
    nmp-sumo bench lidar --threads 1 --repeats 50 --png /tmp/sweep.png
    NUMBA_THREADING_LAYER=omp nmp-sumo bench lidar     # OpenMP instead of numba's workqueue

Scene: 120 vehicle boxes within 100 m of the ego plus the ground (``random_scene``), a 64-beam
HDL-64-like sensor at 64 x 2048 rays, noise-free so that the timed output is the one compared.
Our time is a whole :func:`cast_sweep` (boxes into the sensor frame, culling, casting, points
out); Open3D's is ``cast_rays`` alone on a scene and a ray tensor built beforehand (the scene
build, which moving actors need every sweep, is reported separately and not charged).  Both use
the same thread count; each is warmed up before timing (numba's JIT included); medians.
JSON fields: ``rays_per_s``, ``open3d_rays_per_s``, ``ratio``, ``agreement``, ``voxelize_ms``.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numba
import numpy as np

from nmp_sumo.config import get_preset
from nmp_sumo.sensors.lidar.raycast import cast_ranges, cast_sweep
from nmp_sumo.sensors.lidar.reference import ReferenceScene, agreement
from nmp_sumo.sensors.lidar.scenes import random_scene
from nmp_sumo.sensors.lidar.sensor import HDL64
from nmp_sumo.sensors.lidar.sweeps import points_in_ego_frame, voxelize


def _median_s(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def _threading_layer() -> str:
    """numba's threading layer once its threads have started (set NUMBA_THREADING_LAYER to pick:
    under CPU contention 'omp' pays milliseconds per parallel launch, 'workqueue' does not)."""
    try:
        return numba.threading_layer()
    except ValueError:  # no parallel region has run (only --threads 1)
        return "not started"


def _parse(argv):
    p = argparse.ArgumentParser(prog="nmp-sumo bench lidar", description=__doc__.splitlines()[0])
    p.add_argument("--json", action="store_true", help="print only the JSON line")
    p.add_argument("--threads", type=int, default=numba.config.NUMBA_NUM_THREADS,
                   help="threads for both raycasters (default: all cores)")
    p.add_argument("--repeats", type=int, default=20, help="timed repetitions (median)")
    p.add_argument("--boxes", type=int, default=120, help="vehicle boxes in the scene")
    p.add_argument("--azimuth", type=int, default=2048, help="columns per sweep")
    p.add_argument("--seed", type=int, default=0, help="seed of the random scene")
    p.add_argument("--png", default=None, help="also write a BEV picture of the sweep here")
    p.add_argument("--threading-layer", default="workqueue", choices=["workqueue", "omp", "tbb"],
                   help="numba threading layer, unless NUMBA_THREADING_LAYER is set (default "
                        "workqueue: under CPU contention OpenMP's idle threads cost ms per launch)")
    a = p.parse_args(argv)
    if not 1 <= a.threads <= numba.config.NUMBA_NUM_THREADS:
        p.error(f"--threads must lie in [1, {numba.config.NUMBA_NUM_THREADS}]")
    if a.repeats < 1:
        p.error("--repeats must be >= 1")
    return a


def _raycast_rows(boxes, heights, pose, cfg, threads: int, repeats: int) -> dict:
    ref = ReferenceScene(boxes, heights, pose, cfg, exclude=0)

    def ours():
        return cast_sweep(boxes, heights, pose, cfg, seed=0, exclude=0, threads=threads)

    ours()  # warm-up (and JIT)
    ref.cast(threads)
    ours_s = _median_s(ours, repeats)
    o3d_s = _median_s(lambda: ref.cast(threads), repeats)
    build_s = _median_s(lambda: ReferenceScene(boxes, heights, pose, cfg, exclude=0),
                        max(3, repeats // 4))
    return dict(threads=threads, ours_s=ours_s, o3d_s=o3d_s, build_s=build_s,
                rays_per_s=cfg.num_rays / ours_s, open3d_rays_per_s=cfg.num_rays / o3d_s)


def run(args) -> tuple[list[str], dict]:
    cfg = HDL64.replace(num_azimuth=args.azimuth, range_noise_std=0.0, dropout=0.0)
    pose = (0.0, 0.0, 0.0)
    boxes, heights = random_scene(args.boxes, seed=args.seed, radius=100.0, ego_pose=pose)

    ours_rng, _ = cast_ranges(boxes, heights, pose, cfg, exclude=0)
    ref_rng = ReferenceScene(boxes, heights, pose, cfg, exclude=0).ranges(args.threads)
    agree = agreement(ours_rng, ref_rng, tol=0.01)

    thread_counts = sorted({1, args.threads})
    rows = [_raycast_rows(boxes, heights, pose, cfg, t, args.repeats) for t in thread_counts]
    main = rows[-1]  # the requested thread count

    # 10 sweeps while the ego drives 1 m per sweep, voxelized at the paper grid
    grid = get_preset("paper").grid
    num_sweeps = get_preset("paper").time.num_sweeps
    sweeps = []
    for k in range(num_sweeps):
        p = (k - num_sweeps + 1.0, 0.0, 0.0)
        sweeps.append((cast_sweep(boxes, heights, p, cfg, seed=k, exclude=0).points, p))
    voxelize(sweeps, pose, grid, cfg, num_sweeps)  # warm-up
    vox_s = _median_s(lambda: voxelize(sweeps, pose, grid, cfg, num_sweeps),
                      max(3, args.repeats // 2))
    n_points = sum(len(s[0]) for s in sweeps)

    if args.png:
        from nmp_sumo.geometry import boxes_world_to_ego
        from nmp_sumo.sensors.lidar.viz import draw_sweep_bev, save_png
        sw = cast_sweep(boxes, heights, pose, cfg, seed=0, exclude=0)
        pts = points_in_ego_frame(sw.points, cfg)
        ego_boxes = boxes_world_to_ego(boxes[1:], np.array(pose[:2]), pose[2])
        save_png(args.png, draw_sweep_bev(pts, ego_boxes, grid, sw.point_counts[1:]))

    lines = [
        f"LiDAR raycast: {args.boxes} vehicle boxes within 100 m + ground, "
        f"{cfg.num_beams} x {cfg.num_azimuth} = {cfg.num_rays} rays (seed {args.seed})",
        f"{'threads':>7} | {'ours ms':>8} | {'Open3D ms':>9} | {'ours Mrays/s':>12} | "
        f"{'Open3D Mrays/s':>14} | {'ratio':>6} | {'O3D build ms':>12}",
    ]
    for r in rows:
        lines.append(f"{r['threads']:>7} | {r['ours_s'] * 1e3:8.2f} | {r['o3d_s'] * 1e3:9.2f} | "
                     f"{r['rays_per_s'] / 1e6:12.2f} | {r['open3d_rays_per_s'] / 1e6:14.2f} | "
                     f"{r['rays_per_s'] / r['open3d_rays_per_s']:6.2f} | "
                     f"{r['build_s'] * 1e3:12.2f}")
    layer = _threading_layer()
    lines += [
        f"threads: ours = numba {numba.__version__} (1: serial kernel, >1: prange over columns, "
        f"threading layer {layer}), Open3D = cast_rays(nthreads=) with the same count; "
        f"{numba.config.NUMBA_NUM_THREADS} cores; Open3D's scene build is not charged to it",
        f"agreement vs Open3D: {agree.agreement * 100:.3f} % of rays (hit/no-hit "
        f"{agree.hit_agreement * 100:.3f} %, both-hit within 1 cm {agree.within_tol * 100:.3f} %, "
        f"median |dr| {agree.median_error * 1e3:.4f} mm)",
        f"voxelize: {num_sweeps} sweeps ({n_points} points) -> {num_sweeps * grid.Z} x {grid.H} x "
        f"{grid.W}: {vox_s * 1e3:.2f} ms (1 thread)",
    ]
    result = dict(rays_per_s=round(main["rays_per_s"], 1),
                  open3d_rays_per_s=round(main["open3d_rays_per_s"], 1),
                  ratio=round(main["rays_per_s"] / main["open3d_rays_per_s"], 3),
                  agreement=round(agree.agreement, 6), voxelize_ms=round(vox_s * 1e3, 3),
                  threads=main["threads"], threading_layer=layer, rays=cfg.num_rays,
                  boxes=args.boxes)
    return lines, result


def main(argv: list[str] | None = None) -> int:
    args = _parse(argv if argv is not None else [])
    if "NUMBA_THREADING_LAYER" not in os.environ:
        # this process's choice, made before numba starts threads (no effect once they run)
        numba.config.THREADING_LAYER = args.threading_layer
    lines, result = run(args)
    if not args.json:
        print("\n".join(lines))
    print(json.dumps(result))
    return 0
