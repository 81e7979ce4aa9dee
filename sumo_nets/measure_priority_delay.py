"""Measure the minor road's delay at priority_junction under SUMO's own junction model.

    python sumo_nets/measure_priority_delay.py [--major 0.05 0.10] [--seeds 8] [--seconds 900]

For each major-road through rate [veh/s per direction] it rewrites the two major through flows
of priority_junction.rou.xml (every other flow as committed), runs the SUMO binary of the
eclipse-sumo wheel for each seed (step 0.1 s, no teleports, the vehicle types of vtypes.add.xml)
and reads the trip info of the minor-road vehicles (flows from SC and NC) that depart between 60
and 300 s: their time loss [s] (the time lost against driving at the desired speed, SUMO's
``timeLoss``), over every minor movement and for the south approach's left turn (SC -> CW, the
ego's movement in the priority_yield scenario). The last column is the HCM level of service of a
two-way-stop approach for the left turn's mean (HCM 7th ed., Exhibit 20-2: A <= 10 s, B <= 15,
C <= 25, D <= 35, E <= 50, F above).
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from build import find_tool  # sumo_nets/build.py: the eclipse-sumo wheel's binaries

NETS_DIR = Path(__file__).resolve().parent
NET = NETS_DIR / "priority_junction" / "priority_junction.net.xml"
ROUTES = NETS_DIR / "priority_junction" / "priority_junction.rou.xml"
TYPES = NETS_DIR / "vtypes.add.xml"
MAJOR_THROUGH = ("WC_CE", "EC_CW")
EGO_MOVEMENT = "SC_CW"
WINDOW = (60.0, 300.0)  # [s] departures measured
LOS = ((10, "A"), (15, "B"), (25, "C"), (35, "D"), (50, "E"))


def with_major_rate(text: str, rate: float) -> str:
    """The route file with the major through flows' Poisson rate set to ``rate`` [veh/s]."""
    for fid in MAJOR_THROUGH:
        text, n = re.subn(rf'(<flow id="{fid}"[^>]*period=")exp\([0-9.]+\)', rf"\g<1>exp({rate:g})", text)
        if n != 1:
            raise SystemExit(f"{ROUTES}: flow {fid} with period=exp(rate) not found")
    return text


def los(delay: float) -> str:
    return next((grade for bound, grade in LOS if delay <= bound), "F")


def quantile(values: list[float], q: float) -> float:
    v = sorted(values)
    return v[min(len(v) - 1, int(q * len(v)))]


def measure(rate: float, seeds: int, seconds: float, sumo: str) -> dict:
    minor: list[float] = []
    left: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        rou = Path(tmp) / "demand.rou.xml"
        rou.write_text(with_major_rate(ROUTES.read_text(), rate))
        for seed in range(seeds):
            trips = Path(tmp) / f"trips{seed}.xml"
            subprocess.run([sumo, "-n", str(NET), "-r", str(rou), "-a", str(TYPES), "--end", f"{seconds:g}",
                            "--step-length", "0.1", "--seed", str(seed), "--time-to-teleport", "-1",
                            "--lanechange.duration", "3", "--collision.action", "none",
                            "--no-step-log", "true", "--no-warnings", "true",
                            "--tripinfo-output", str(trips)], check=True)
            for trip in ET.parse(trips).getroot():
                flow = trip.get("id").rsplit(".", 1)[0]
                if flow[:2] not in ("SC", "NC") or not WINDOW[0] <= float(trip.get("depart")) <= WINDOW[1]:
                    continue
                minor.append(float(trip.get("timeLoss")))
                if flow == EGO_MOVEMENT:
                    left.append(float(trip.get("timeLoss")))
    mean_left = statistics.mean(left)
    return {"major_through_veh_s": rate, "minor_trips": len(minor),
            "minor_mean_s": round(statistics.mean(minor), 1), "minor_p90_s": round(quantile(minor, 0.9), 1),
            "left_trips": len(left), "left_mean_s": round(mean_left, 1),
            "left_p90_s": round(quantile(left, 0.9), 1), "left_max_s": round(max(left), 1), "los": los(mean_left)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--major", type=float, nargs="+", default=[0.05, 0.10],
                    help="major-road through rates [veh/s per direction] (default 0.05 0.10)")
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=900.0)
    args = ap.parse_args()
    sumo = str(find_tool("sumo"))
    rows = [measure(r, args.seeds, args.seconds, sumo) for r in args.major]
    print("| major through [veh/s/dir] | minor trips | minor time loss mean / p90 [s] "
          "| SC->CW trips | SC->CW mean / p90 / max [s] | LOS |")
    print("|---:|---:|---:|---:|---:|---|")
    for r in rows:
        print(f"| {r['major_through_veh_s']:g} | {r['minor_trips']} | {r['minor_mean_s']} / {r['minor_p90_s']} "
              f"| {r['left_trips']} | {r['left_mean_s']} / {r['left_p90_s']} / {r['left_max_s']} | {r['los']} |")
    print(json.dumps({"priority_delay": rows}))


if __name__ == "__main__":
    main()
