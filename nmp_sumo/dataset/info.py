"""``nmp-sumo dataset info DIR``: counts, splits, nets, size on disk and a per-channel summary."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import numpy as np

from nmp_sumo.errors import ArgumentParser

from nmp_sumo.dataset.loader import open_dataset
from nmp_sumo.dataset.store import read_manifest
from nmp_sumo.sensors.hdmap.channels import CHANNELS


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
        for k, r in s["episodes_failed"].items():
            print(f"failed episode {k}: {r}")
        print(f"{'channel':44s} {'fraction lit':>12s}")
        for c in s["channels"]:
            print(f"{c['channel']:44s} {c['mean']:12.4f}")
    print(json.dumps({k: v for k, v in s.items() if k != "channels"}))
    return 0
