#!/usr/bin/env bash
# The cpu_mix candidate fine-tuned on its all-nets mix plus as many episodes again of the six
# closed-loop scenario sources (the five synthetic scenarios and the roundabout), with the
# failure-to-yield term of gamma on and less rotation augmentation.
#
#   bash training/recipes/cpu_mix_yield.sh      # from the repository root, after `make install`
#
# Stage 1 is training/recipes/cpu_mix.sh (its dataset at $MIX, its exported model at $INIT).
# SKIP_GENERATE=1 or SKIP_TRAIN=1 runs one step alone. Resumable: `generate` skips finished episodes (the same seed gives the same bytes), and a re-run
# of `train` continues from $RUN/last.pt. The two datasets train as one (a repeated --data).
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${BIN:-.venv/bin}
MIX=${MIX:-data/mix}
SYN=${SYN:-data/syn}
RUN=${RUN:-runs/cpu_mix_yield}
INIT=${INIT:-training/checkpoints/cpu_mix.pt}
SYN_EPISODES=${SYN_EPISODES:-36}
STEPS=${STEPS:-2800}

if [ "${SKIP_GENERATE:-0}" != 1 ]; then
  SKIP_TRAIN=1 DATA="$MIX" bash training/recipes/cpu_mix.sh
  "$BIN/nmp-sumo" generate --scenario town --scenario traffic_light --scenario unprotected_left \
    --scenario priority_yield --scenario car_following --net sumo_nets/roundabout/roundabout.net.xml \
    --routes sumo_nets/roundabout/roundabout.rou.xml --episodes "$SYN_EPISODES" --seed 5000 \
    --duration 40 --egos 6 --stride 4 --out "$SYN" --workers 2
fi

[ "${SKIP_TRAIN:-0}" = 1 ] && exit 0

RESUME=()
[ -f "$RUN/last.pt" ] && RESUME=(--resume)
"$BIN/nmp-sumo" train --data "$MIX" --data "$SYN" --preset cpu --out "$RUN" --steps "$STEPS" "${RESUME[@]}" \
  --set init_from="$INIT" --set loss.cls_loss=focal --set loss.violation_weight=1 \
  --set loss.yield_violations=true --set rot_aug=0.15 --set rot_aug_deg=45 --set turn_balance=0.5 \
  --set lr=3e-4 --set warmup_steps=100 --set num_workers=1 --set val_every=700 --set val_batches=8 \
  --set ckpt_every=200
