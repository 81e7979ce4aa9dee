#!/usr/bin/env bash
# The cpu_mix_yield candidate fine-tuned on its two datasets plus priority_junction episodes under
# the current demand (major road 0.05 veh/s per direction), with moving off from a stand balanced
# as a manoeuvre of its own (--set start_class=true): the older datasets' priority_yield episodes
# came from an oversaturated demand in which the side road almost never went, and the models
# trained on them stand at the yield line in closed loop.
#
#   bash training/recipes/cpu_mix_start.sh      # from the repository root, after `make install`
#
# Stage 2 is training/recipes/cpu_mix_yield.sh (its datasets at $MIX / $SYN, its exported model
# at $INIT). SKIP_GENERATE=1 or SKIP_TRAIN=1 runs one step alone. Resumable: `generate` skips
# finished episodes, a re-run of `train` continues from $RUN/last.pt.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${BIN:-.venv/bin}
MIX=${MIX:-data/mix}
SYN=${SYN:-data/syn}
PY=${PY:-data/py05}
RUN=${RUN:-runs/cpu_mix_start}
INIT=${INIT:-training/checkpoints/cpu_mix_yield.pt}
STEPS=${STEPS:-1000}

if [ "${SKIP_GENERATE:-0}" != 1 ]; then
  SKIP_TRAIN=1 bash training/recipes/cpu_mix_yield.sh
  "$BIN/nmp-sumo" generate --scenario priority_yield --episodes 16 --seed 7000 --duration 120 \
    --egos 12 --stride 8 --out "$PY" --workers 2
fi

[ "${SKIP_TRAIN:-0}" = 1 ] && exit 0

RESUME=()
[ -f "$RUN/last.pt" ] && RESUME=(--resume)
"$BIN/nmp-sumo" train --data "$MIX" --data "$SYN" --data "$PY" --preset cpu --out "$RUN" --steps "$STEPS" \
  "${RESUME[@]}" --set init_from="$INIT" --set loss.cls_loss=focal --set loss.violation_weight=1 \
  --set loss.yield_violations=true --set rot_aug=0.15 --set rot_aug_deg=45 --set turn_balance=0.5 \
  --set start_class=true --set lr=3e-4 --set warmup_steps=100 --set num_workers=1 --set val_every=500 \
  --set val_batches=8 --set ckpt_every=200
