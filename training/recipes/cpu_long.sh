#!/usr/bin/env bash
# The shipped planner (nmp_sumo/model/weights/nmp_cpu.pt) trained on, as long as the machine
# allows, on the shipped model's stage-6 union (data/mix + data/syn + data/py05, the datasets of
# training/recipes/cpu_mix_start.sh) with the same loss and balancing, a fresh cosine schedule of
# $STEPS steps. The datasets are made by the current nmp-sumo: their route channel draws the lanes
# from which the route goes on, where the shipped model's drew every lane of the route's edges
# (manifest key route_lanes), so the first steps also adapt it to that input.
#
#   bash training/recipes/cpu_long.sh      # from the repository root, after `make install`
#
# STEPS=3200 made training/checkpoints/cpu_long.pt (its JSON has the provenance; 62 minutes on
# 2 cores), which was not shipped: see docs/results.md, How the trained models were made.
# Resumable: a re-run of `generate` skips finished episodes and changes no byte (SKIP_GENERATE=1
# skips it), and a re-run of `train` continues from $RUN/last.pt. A run that outlives a session
# resumes from the resumable checkpoint committed at $RESUME_FROM (copied to $RUN/last.pt when
# $RUN has none).
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${BIN:-.venv/bin}
MIX=${MIX:-data/mix}
SYN=${SYN:-data/syn}
PY=${PY:-data/py05}
RUN=${RUN:-runs/cpu_long}
INIT=${INIT:-nmp_sumo/model/weights/nmp_cpu.pt}
STEPS=${STEPS:-3200}
RESUME_FROM=${RESUME_FROM:-training/checkpoints/cpu_long_resume.pt}

if [ "${SKIP_GENERATE:-0}" != 1 ]; then
  BIN="$BIN" MIX="$MIX" SYN="$SYN" PY="$PY" SKIP_TRAIN=1 bash training/recipes/cpu_mix_start.sh
fi

if [ ! -f "$RUN/last.pt" ] && [ -f "$RESUME_FROM" ]; then
  mkdir -p "$RUN" && cp "$RESUME_FROM" "$RUN/last.pt"
fi
RESUME=()
[ -f "$RUN/last.pt" ] && RESUME=(--resume)
"$BIN/nmp-sumo" train --data "$MIX" --data "$SYN" --data "$PY" --preset cpu --out "$RUN" --steps "$STEPS" \
  "${RESUME[@]}" --set init_from="$INIT" --set loss.cls_loss=focal --set loss.violation_weight=1 \
  --set loss.yield_violations=true --set rot_aug=0.15 --set rot_aug_deg=45 --set turn_balance=0.5 \
  --set start_class=true --set lr=3e-4 --set warmup_steps=100 --set num_workers=1 --set val_every=1000 \
  --set val_batches=8 --set ckpt_every=250
