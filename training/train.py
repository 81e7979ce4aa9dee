"""Train the Neural Motion Planner (thin entry point of :func:`nmp_sumo.training.cli.main`).

    .venv/bin/python training/train.py --data synthetic:64 --preset tiny --out runs/tiny --steps 200
    .venv/bin/torchrun --nproc_per_node 2 training/train.py --data DIR --preset cpu --out runs/cpu
"""

import sys

from nmp_sumo.errors import UserError
from nmp_sumo.training.cli import main

if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except UserError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
