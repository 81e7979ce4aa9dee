"""``nmp-sumo render``: one logged frame as a picture a person can check at a glance.

    nmp-sumo render --log run.parquet --frame 120 --out frame.png [--preset paper] [--layers map,lidar]

Left: the map channels (road, lanes, boundaries, the solid yellow divider, stop lines, live
signal states, the ego's route) with every actor's box; right: the LiDAR sweep cast at that frame,
points coloured by height, boxes green with points and red without (occlusion check).  Both are
ego-centred, row 0 = far front.  ``--layers map`` or ``lidar`` draws one panel only.
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from nmp_sumo.config import get_preset
from nmp_sumo.errors import ArgumentParser, UserError
from nmp_sumo.geometry import boxes_world_to_ego, box_corners
from nmp_sumo.sensors.hdmap.viz import map_to_bgr
from nmp_sumo.sensors.lidar.sweeps import points_in_ego_frame
from nmp_sumo.sensors.lidar.viz import draw_sweep_bev, save_png
from nmp_sumo.sim.log import read_log
from nmp_sumo.sim.nets import sumocfg_inputs
from nmp_sumo.sensors.renderer import InputRenderer


def _boxes_on(img: np.ndarray, boxes_ego: np.ndarray, grid, colour=(255, 255, 0)) -> None:
    ps = (grid.x_max - grid.x_min) / img.shape[0]
    for c in box_corners(boxes_ego):
        uv = np.stack([(grid.y_max - c[:, 1]) / ps, (grid.x_max - c[:, 0]) / ps], axis=-1)
        cv2.polylines(img, [np.round(uv * 16).astype(np.int32)], True, colour, 1, cv2.LINE_AA, 4)


def render_frame(log_path: Path, frame: int, preset_name: str = "cpu", layers: str = "map,lidar") -> np.ndarray:
    log = read_log(log_path)
    steps = log.steps
    if not 0 <= frame < len(steps):
        raise UserError(f"--frame: {frame} is outside the log's {len(steps)} frames (0..{len(steps) - 1})")
    ep = log.meta["episode"]
    net = Path(ep["net"]) if ep.get("net") else sumocfg_inputs(Path(ep["sumocfg"]))[0]
    preset = get_preset(preset_name)
    ws = log.world_state(int(steps[frame]))
    if ws.ego_index < 0:
        raise UserError(f"{log_path}: no ego at frame {frame}")
    r = InputRenderer(preset, net, seed=int(ep.get("seed", 0)))
    e, a = ws.ego_index, ws.actors
    pose = (float(a.x[e]), float(a.y[e]), float(a.heading[e]))
    others = np.array([j for j in range(len(a)) if j != e], dtype=np.int64)
    boxes = boxes_world_to_ego(a.boxes()[others], np.array(pose[:2]), pose[2]) if len(others) else np.zeros((0, 5))
    panels = []
    want = [s.strip() for s in layers.split(",") if s.strip()]
    bad = set(want) - {"map", "lidar"}
    if bad or not want:
        raise UserError(f"--layers: expected map and/or lidar, got {layers!r}")
    scale = max(1, int(round(2 * preset.grid.voxel / 0.2)))  # ~0.1 m per pixel for the cpu grid
    if "map" in want:
        route = ws.ego.route_edges[ws.ego.route_index:] if ws.ego else None
        img = map_to_bgr(r.map_raster(ws, e, route))
        img = cv2.resize(img, (img.shape[1] * scale, img.shape[0] * scale), interpolation=cv2.INTER_NEAREST)
        _boxes_on(img, boxes, preset.grid)
        panels.append(img)
    if "lidar" in want:
        sw = r.sweep(ws, e)
        pts = points_in_ego_frame(sw.points, r.lidar)
        img = draw_sweep_bev(pts, boxes, preset.grid, sw.point_counts[others] if len(others) else None,
                             pixel_size=preset.grid.voxel / scale,
                             ego_size=(float(a.length[e]), float(a.width[e])))
        panels.append(img)
    h = max(p.shape[0] for p in panels)
    panels = [cv2.copyMakeBorder(p, 0, h - p.shape[0], 0, 4, cv2.BORDER_CONSTANT, value=(40, 40, 40)) for p in panels]
    out = np.concatenate(panels, axis=1)
    cv2.putText(out, f"t={ws.time:.1f}s  ego {ws.ego.id if ws.ego else '?'}  v={a.speed[e]:.1f} m/s", (6, 16),
                cv2.FONT_HERSHEY_SIMPLEX, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
    return out


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo render", description=__doc__.splitlines()[0])
    p.add_argument("--log", required=True, help="a world-state log (nmp-sumo simulate --log)")
    p.add_argument("--frame", type=int, required=True, help="frame index into the log (0 = first)")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--preset", default="cpu", help="grid to draw: paper | cpu | tiny")
    p.add_argument("--layers", default="map,lidar")
    a = p.parse_args(argv)
    img = render_frame(Path(a.log), a.frame, a.preset, a.layers)
    save_png(a.out, img)
    print(json.dumps({"out": a.out, "size": [int(img.shape[1]), int(img.shape[0])]}))
    return 0
