"""``nmp-sumo dataset info DIR``: counts, splits, nets, size on disk, the traffic around the egos
and a per-channel summary.

The traffic per net is the mean number of other vehicles per sample that the LiDAR sees (labelled
boxes with at least one point at t = 0, ``gt_points > 0``), over every sample of the net's
episodes: a dataset of an ego alone in an empty world shows 0.00 and a warning line.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from nmp_sumo.errors import ArgumentParser
from nmp_sumo.jsonio import dumps as json_dumps

from nmp_sumo.dataset.loader import open_dataset
from nmp_sumo.dataset.store import read_manifest
from nmp_sumo.sensors.hdmap.channels import CHANNELS


def vehicles_per_sample(ds) -> dict[str, dict]:
    """``{net: {"samples": n, "mean": m}}``: ``m`` the mean number of other vehicles with LiDAR
    points (``gt_points > 0``) per sample of the net's episodes (None without samples)."""
    seen: dict[str, list[int]] = {}
    for ep in ds.episodes:
        labels = ds.shard(ep).labels  # checked against the manifest when first opened
        counts = seen.setdefault(ds.manifest["episodes"][ep].get("net", "?"), [0, 0])
        counts[0] += int(len(labels["step"]))
        counts[1] += int((labels["points"] > 0).sum())  # padding boxes have 0 points
    return {net: {"samples": n, "mean": round(v / n, 3) if n else None} for net, (n, v) in sorted(seen.items())}


def summary(root: Path, probe: int = 64) -> dict:
    m = read_manifest(root)
    eps = m["episodes"]
    ok = {k: e for k, e in eps.items() if e["status"] == "ok"}
    size = sum(f.stat().st_size for f in root.rglob("*") if f.is_file())
    splits = Counter()
    for e in ok.values():
        splits[e.get("split", "?")] += e["samples"]
    nets = Counter(e.get("net", "?") for e in ok.values())
    ds = open_dataset(root, "all")
    n = len(ds)
    chan = []
    if n:
        idx = np.linspace(0, n - 1, min(probe, n)).astype(int)
        x = np.stack([ds[int(i)].inputs for i in idx]).astype(np.float32)
        g = ds.grid
        nl = g.Z * ds.time.num_sweeps
        occ = x[:, :nl].reshape(len(idx), ds.time.num_sweeps, g.Z, g.H, g.W)
        for s in range(ds.time.num_sweeps):
            chan.append({"channel": f"lidar sweep -{s} (all {g.Z} z bins)", "mean": float(occ[:, s].mean())})
        for c in CHANNELS[: ds.map_channels]:
            chan.append({"channel": f"map {c.index} {c.name}", "mean": float((x[:, nl + c.index] > 0).mean())})
    samples = sum(e["samples"] for e in ok.values())
    return {"dir": str(root), "preset": m["preset"]["name"], "episodes": len(eps), "episodes_ok": len(ok),
            "episodes_failed": {k: e["reason"] for k, e in eps.items() if e["status"] != "ok"},
            "samples": samples, "splits": dict(splits), "nets": dict(nets), "bytes": size,
            "bytes_per_sample": round(size / max(1, samples), 1), "channels": chan,
            "vehicles_per_sample": vehicles_per_sample(ds),
            "grid": f"{ds.grid.H}x{ds.grid.W}x{ds.grid.Z * ds.time.num_sweeps + ds.map_channels}"}


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo dataset info", description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    s = summary(Path(a.dir))
    if not a.json:
        print(f"dataset {s['dir']}  preset {s['preset']}  input {s['grid']} (C = Z*T' + M)")
        print(f"episodes {s['episodes_ok']}/{s['episodes']} ok, samples {s['samples']}, "
              f"{s['bytes'] / 1e6:.1f} MB on disk ({s['bytes_per_sample'] / 1e3:.1f} kB/sample)")
        print("splits: " + ", ".join(f"{k} {v}" for k, v in sorted(s["splits"].items())))
        print("nets:   " + ", ".join(f"{k} ({v} episodes)" for k, v in sorted(s["nets"].items())))
        print("other vehicles with LiDAR points per sample (mean):")
        for net, v in s["vehicles_per_sample"].items():
            mean = "–" if v["mean"] is None else f"{v['mean']:.2f}"
            print(f"  {net}: {mean} ({v['samples']} samples)")
            if v["mean"] == 0:
                print(f"  warning: {net}: no other vehicle in the LiDAR in any sample (an ego alone: "
                      f"check the scenario's time window and demand, and the grid's size)")
        for k, r in s["episodes_failed"].items():
            print(f"failed episode {k}: {r}")
        print(f"{'channel':44s} {'fraction lit':>12s}")
        for c in s["channels"]:
            print(f"{c['channel']:44s} {c['mean']:12.4f}")
    print(json_dumps({k: v for k, v in s.items() if k != "channels"}))
    return 0
