"""Closed-loop evaluation: a planner drives the ego in SUMO traffic (entry point of ``nmp-sumo drive``).

    .venv/bin/python evaluation/drive.py --planner nmp --suite all --episodes 20 --seed 0 --out results/drive

Same options, outputs and exit codes as ``nmp-sumo drive`` (:mod:`nmp_sumo.closedloop.drive`).
"""

import sys

from nmp_sumo.apps.cli import main

if __name__ == "__main__":
    sys.exit(main(["drive", *sys.argv[1:]]))
