"""``nmp-sumo demo [--quick] [--from-scratch] [--out demo_out]``: the main job end to end.

1. generates a small demonstration dataset on two bundled nets (grid town's ``traffic_light``,
   ``unprotected_left``) plus a held-out episode of each for open-loop evaluation;
2. fine-tunes the shipped cpu-preset NMP on it (``--from-scratch``: trains a new one);
3. drives ``traffic_light`` and ``unprotected_left`` in closed loop with that planner and with
   two baselines (``acc``, ``pdm``), with videos of the NMP episodes;
4. evaluates open loop (the paper's planning table) on the held-out episodes with figures;
5. writes everything under ``--out`` and prints a summary with the paths.

Every step is one of the project's own commands (``generate``, ``train``, ``drive``, ``eval``),
run in this process with the arguments printed before it starts.
"""

from __future__ import annotations

import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from nmp_sumo import jsonio
from nmp_sumo.errors import ArgumentParser, UserError
from nmp_sumo.fileio import atomic_write_text


@dataclass(frozen=True)
class DemoSize:
    """How much the demo does (full vs ``--quick``)."""

    train_episodes: int
    duration: float  # [s] per generated episode
    egos: int
    finetune_steps: int
    scratch_steps: int
    drive_episodes: int
    drive_steps: int  # simulation steps per closed-loop episode
    eval_samples: int
    minutes_cpu: int  # what the demo says before it starts
    minutes_gpu: int


FULL = DemoSize(4, 40.0, 6, 150, 400, 2, 400, 400, 10, 3)  # measured: 7.7 min on the 2-core CPU
QUICK = DemoSize(2, 8.0, 2, 4, 8, 1, 60, 32, 3, 1)


def _run(what: str, module_main, argv: list[str]) -> None:
    print(f"\n== {what}: nmp-sumo {' '.join(argv)}", flush=True)
    t0 = time.time()
    rc = module_main(argv[1:])
    if rc not in (0, None):
        raise UserError(f"demo: step '{what}' failed (exit code {rc}); its output is above")
    print(f"   ({time.time() - t0:.0f} s)", flush=True)


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="nmp-sumo demo", description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="the same in about 3 minutes on a CPU (tests use it)")
    p.add_argument("--from-scratch", action="store_true", help="train a new NMP instead of fine-tuning the shipped one")
    p.add_argument("--out", default="demo_out")
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--workers", type=int, default=2)
    a = p.parse_args(argv)
    import torch

    from nmp_sumo.closedloop import drive
    from nmp_sumo.dataset import generate
    from nmp_sumo.evaluation import openloop
    from nmp_sumo.model.checkpoint import load_checkpoint
    from nmp_sumo.model.shipped import shipped_checkpoint
    from nmp_sumo.training import cli as train_cli

    size = QUICK if a.quick else FULL
    gpu = torch.cuda.is_available()
    print(f"nmp-sumo demo{' --quick' if a.quick else ''}: about {size.minutes_gpu if gpu else size.minutes_cpu} "
          f"minutes on this machine ({'GPU' if gpu else 'CPU'}; {size.minutes_cpu} on a 2-core CPU, "
          f"{size.minutes_gpu} with a GPU). Output: {a.out}/", flush=True)
    t_start = time.time()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    data, held, run = out / "data", out / "data_heldout", out / "run"
    scen = ["--scenario", "traffic_light", "--scenario", "unprotected_left"]
    # one sample per ego every 0.5 s: a few minutes of fine-tuning sees more distinct scenes
    common = ["--preset", "cpu", "--duration", str(size.duration), "--egos", str(size.egos),
              "--stride", "5", "--workers", str(a.workers)]
    _run("generate", generate.main, ["generate", *scen, "--episodes", str(size.train_episodes), "--seed",
                                     str(a.seed), "--split", "train", "--out", str(data), *common])
    _run("generate held-out", generate.main, ["generate", *scen, "--episodes", "2", "--seed",
                                              str(a.seed + 1000), "--split", "test", "--out", str(held), *common])
    if run.exists():  # a demo re-run trains again from the same start
        shutil.rmtree(run)
    steps = size.scratch_steps if a.from_scratch else size.finetune_steps
    targs = ["train", "--data", str(data), "--preset", "cpu", "--out", str(run), "--steps", str(steps),
             "--set", "val_every=0", "--set", f"ckpt_every={steps}", "--set", "warmup_steps=0"]
    if not a.from_scratch:
        # fine-tune with the losses the shipped model was trained with (its stored config)
        shipped = shipped_checkpoint()
        recipe = load_checkpoint(shipped)[2].loss
        targs += ["--set", f"init_from={shipped}", "--set", "lr=2e-4",
                  "--set", f"loss.cls_loss={recipe.cls_loss}",
                  "--set", f"loss.violation_weight={recipe.violation_weight}"]
    _run("train" if a.from_scratch else "fine-tune", train_cli.main, targs)
    ckpt = run / "last.pt"
    drive_out = out / "closed_loop"
    for planner in ("nmp", "acc", "pdm"):
        dargs = ["drive", "--planner", planner, "--suite", "traffic_light,unprotected_left", "--episodes",
                 str(size.drive_episodes), "--seed", str(a.seed), "--out", str(drive_out), "--steps",
                 str(size.drive_steps), "--workers", str(a.workers)]
        if planner == "nmp":
            dargs += ["--checkpoint", str(ckpt), "--video"]
        else:
            dargs += ["--no-reference"]
        _run(f"drive {planner}", drive.main, dargs)
    ol = out / "open_loop"
    _run("eval", openloop.main, ["eval", "--checkpoint", str(ckpt), "--label", "NMP (demo)", "--data", str(held),
                                 "--split", "test", "--out", str(ol), "--acc", "--max-samples", str(size.eval_samples),
                                 "--figures", "4"])
    videos = sorted(str(v) for v in drive_out.rglob("*.mp4"))
    figures = sorted(str(f) for f in ol.rglob("*.png"))
    summary = {
        "closed_loop_table": str(drive_out / "results.md"), "closed_loop_json": str(drive_out / "summary.json"),
        "open_loop_tables": str(ol / "tables.md"), "videos": videos, "figures": figures,
        "checkpoint": str(ckpt), "minutes": round((time.time() - t_start) / 60, 1)}
    atomic_write_text(out / "summary.json", jsonio.dumps(summary, indent=1) + "\n")
    print("\n== demo done in {:.1f} min".format(summary["minutes"]))
    for k, v in summary.items():
        print(f"  {k}: {v}")
    if (drive_out / "results.md").is_file():
        print("\n" + (drive_out / "results.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
