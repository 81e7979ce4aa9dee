#!/usr/bin/env bash
# training/checkpoints/cpu_long.pt fine-tuned on its union (data/mix + data/syn + data/py05, the
# datasets of training/recipes/cpu_mix_start.sh) plus data/yl24: 24 more episodes of the two
# yielding suites (priority_yield and unprotected_left, 120 s, 12 egos each), which put a larger
# share of the samples at a yield line or in an unprotected turn, where cpu_long failed to yield on
# calibration seeds 100-109. The same loss and balancing, a fresh cosine schedule of $STEPS steps at
# half cpu_long's learning rate.
#
#   bash training/recipes/cpu_long_yield.sh      # from the repository root, after `make install`
#
# Resumable: a re-run of `generate` skips finished episodes and changes no byte (SKIP_GENERATE=1
# skips it), and a re-run of `train` continues from $RUN/last.pt.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${BIN:-.venv/bin}
MIX=${MIX:-data/mix}
SYN=${SYN:-data/syn}
PY=${PY:-data/py05}
YL=${YL:-data/yl24}
RUN=${RUN:-runs/cpu_long_yield}
INIT=${INIT:-training/checkpoints/cpu_long.pt}
STEPS=${STEPS:-2000}

if [ "${SKIP_GENERATE:-0}" != 1 ]; then
  BIN="$BIN" MIX="$MIX" SYN="$SYN" PY="$PY" SKIP_TRAIN=1 bash training/recipes/cpu_mix_start.sh
  "$BIN/nmp-sumo" generate --scenario priority_yield --scenario unprotected_left --episodes 24 --seed 7100 \
    --duration 120 --egos 12 --stride 8 --out "$YL" --workers 2
fi

RESUME=()
[ -f "$RUN/last.pt" ] && RESUME=(--resume)
"$BIN/nmp-sumo" train --data "$MIX" --data "$SYN" --data "$PY" --data "$YL" --preset cpu --out "$RUN" \
  --steps "$STEPS" "${RESUME[@]}" --set init_from="$INIT" --set loss.cls_loss=focal \
  --set loss.violation_weight=1 --set loss.yield_violations=true --set rot_aug=0.15 --set rot_aug_deg=45 \
  --set turn_balance=0.5 --set start_class=true --set lr=1.5e-4 --set warmup_steps=50 --set num_workers=1 \
  --set val_every=500 --set val_batches=8 --set ckpt_every=250
