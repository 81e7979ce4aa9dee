"""Benchmark of the map raster: ms per frame of the ego-centred crop with the dynamic channels
(every traffic-light link of the net, the ego's route), single-threaded, on the grid town.

    nmp-sumo bench raster            # table, then one JSON line
    nmp-sumo bench raster --json     # only the JSON line

The ego drives the catalog's ego route at 10 m/s, one frame per 0.1 s; tile rendering on first
visit is included in the mean (the first frame is reported apart).  Also timed: the batched map
queries of a training loss (100 trajectories x 7 footprints).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from nmp_sumo.config import get_preset
from nmp_sumo.sensors.hdmap import channels as ch
from nmp_sumo.sensors.hdmap.queries import MapQueries, route_lane_indices
from nmp_sumo.sensors.hdmap.raster import MapRasterizer
from nmp_sumo.sensors.hdmap.vector import VectorMap, load_vector_map
from nmp_sumo.sim.state import SignalLink

ROOT = Path(__file__).resolve().parents[3]
GRID_TOWN = ROOT / "sumo_nets" / "grid_town" / "grid_town.net.xml"
CATALOG = ROOT / "sumo_nets" / "catalog.json"


def _net(tmp: Path) -> tuple[Path, str]:
    if GRID_TOWN.is_file():
        return GRID_TOWN, "sumo_nets/grid_town"
    exe = Path(sys.executable).parent / "netgenerate"
    out = tmp / "grid.net.xml"
    subprocess.run([str(exe if exe.exists() else "netgenerate"), "--grid", "--grid.number", "4",
                    "--grid.length", "150", "-L", "2", "--tls.guess", "true", "-o", str(out)],
                   check=True, capture_output=True)
    return out, "netgenerate 4x4 grid (grid_town not found)"


def _route(vm: VectorMap) -> list[str]:
    """The longest ego route of the catalog for this net, or a chain of edges from the first."""
    if CATALOG.is_file():
        cat = json.loads(CATALOG.read_text())
        for n in cat.get("nets", []):
            if Path(n.get("net", "")).name == Path(vm.net_path).name:
                routes = [r["edges"] for r in n.get("ego_routes", {}).values()]
                if routes:
                    return max(routes, key=len)
    edges, e = [], str(vm.edge_ids[0])
    for _ in range(8):
        edges.append(e)
        nxt = [str(vm.lane_edge[vm.link_to[c]]) for i in vm.edge_lanes[e] for c in vm.links_from.get(i, ())
               if vm.lane_kind[vm.link_to[c]] == 0 and str(vm.lane_edge[vm.link_to[c]]) not in edges]
        if not nxt:
            break
        e = nxt[0]
    return edges


def _poses(vm: VectorMap, route: list[str], step: float = 1.0) -> np.ndarray:
    """Poses ``(F, 3)`` ``[x, y, heading]`` every ``step`` [m] along the route's lanes."""
    pts = np.concatenate([vm.lane_polyline(i) for i in route_lane_indices(vm, route)
                          if vm.lane_index[i] == 0])
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-6])
    pts = pts[keep]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    q = np.arange(0.0, s[-1], step)
    x, y = np.interp(q, s, pts[:, 0]), np.interp(q, s, pts[:, 1])
    h = np.arctan2(np.gradient(y), np.gradient(x))
    return np.stack([x, y, h], axis=1)


def _signals(vm: VectorMap, frame: int) -> list[SignalLink]:
    k = np.nonzero(vm.link_tls != "")[0]
    states = "rrryGGGg"
    return [SignalLink(str(vm.link_tls[c]), int(vm.link_tls_index[c]), str(vm.lane_ids[vm.link_from[c]]),
                       str(vm.lane_ids[vm.link_to[c]]),
                       str(vm.lane_ids[vm.link_via[c]]) if vm.link_via[c] >= 0 else "",
                       states[(frame // 30 + int(vm.link_tls_index[c])) % len(states)]) for c in k]


def _time_preset(vm: VectorMap, preset: str, poses: np.ndarray, route: list[str],
                 signals: list[list[SignalLink]]) -> dict:
    grid = get_preset(preset).grid
    ras = MapRasterizer(vm, grid)
    times = []
    for f, (x, y, h) in enumerate(poses):
        t0 = time.perf_counter()
        ras.render((x, y), h, signals[f % len(signals)], None, route)
        times.append(time.perf_counter() - t0)
    t = np.asarray(times) * 1e3
    return {"grid": f"{grid.H}x{grid.W}", "voxel": grid.voxel, "first": float(t[0]),
            "mean": float(t[1:].mean()), "p50": float(np.median(t[1:])),
            "p95": float(np.percentile(t[1:], 95)), "frames": len(t)}


def _time_queries(vm: VectorMap, poses: np.ndarray) -> float:
    q = MapQueries(vm)
    rng = np.random.default_rng(0)
    n, T = 100, 7
    base = poses[rng.integers(0, len(poses), n)]
    ts = np.arange(T) * 0.5
    v = rng.uniform(0.0, 15.0, n)
    dh = rng.uniform(-0.3, 0.3, n)
    h = base[:, 2:3] + dh[:, None] * ts
    x = base[:, 0:1] + v[:, None] * ts * np.cos(h)
    y = base[:, 1:2] + v[:, None] * ts * np.sin(h)
    boxes = np.stack([x, y, np.full_like(x, 4.5), np.full_like(x, 1.8), h], axis=-1)  # (N, T, 5)
    reps = 10
    t0 = time.perf_counter()
    for _ in range(reps):
        q.touches_solid_yellow(boxes)
        q.on_drivable(boxes)
    return (time.perf_counter() - t0) / reps * 1e3


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="nmp-sumo bench raster", description=__doc__.splitlines()[0])
    p.add_argument("--json", action="store_true", help="print only the JSON line")
    p.add_argument("--frames", type=int, default=300, help="frames per grid (default 300)")
    args = p.parse_args(argv)
    cv2.setNumThreads(1)
    with tempfile.TemporaryDirectory() as tmp:
        net, source = _net(Path(tmp))
        vm = load_vector_map(net)
    route = _route(vm)
    poses = _poses(vm, route)[: args.frames]
    signals = [_signals(vm, f) for f in range(0, 240, 30)]
    rows = {name: _time_preset(vm, name, poses, route, signals) for name in ("paper", "cpu")}
    q_ms = _time_queries(vm, poses)
    if not args.json:
        print(f"map raster on {source}: {vm.num_lanes} lanes, {len(vm.link_from)} links, "
              f"{int((vm.link_tls != '').sum())} signalled; route of {len(route)} edges; "
              f"{ch.NUM_CHANNELS} channels; 1 thread")
        print(f"{'preset':8s} {'grid':>9s} {'voxel':>6s} {'frames':>7s} {'first ms':>9s} "
              f"{'mean ms':>8s} {'p50 ms':>7s} {'p95 ms':>7s}")
        for name, r in rows.items():
            print(f"{name:8s} {r['grid']:>9s} {r['voxel']:6.2f} {r['frames']:7d} {r['first']:9.2f} "
                  f"{r['mean']:8.3f} {r['p50']:7.3f} {r['p95']:7.3f}")
        print(f"queries (solid yellow + drivable) on 100 x 7 footprints: {q_ms:.2f} ms")
        print("target: <= 2 ms per frame at the paper grid:",
              "met" if rows["paper"]["mean"] <= 2.0 else "NOT met")
    print(json.dumps({"ms_per_frame": {k: round(r["mean"], 3) for k, r in rows.items()},
                      "grid": {k: r["grid"] for k, r in rows.items()},
                      "channels": ch.NUM_CHANNELS, "net": source,
                      "first_frame_ms": {k: round(r["first"], 2) for k, r in rows.items()},
                      "query_ms_100x7": round(q_ms, 3)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
