"""Open-loop evaluation: the paper's Tables 1-4 and Figure 4 (entry point of ``nmp-sumo eval``).

    .venv/bin/python evaluation/openloop.py --checkpoint nmp_sumo/model/weights/nmp_cpu.pt --data DIR --out report/ol --acc --manual

Same options, outputs and exit codes as ``nmp-sumo eval`` (:mod:`nmp_sumo.evaluation.openloop`).
"""

import sys

from nmp_sumo.apps.cli import main

if __name__ == "__main__":
    sys.exit(main(["eval", *sys.argv[1:]]))
