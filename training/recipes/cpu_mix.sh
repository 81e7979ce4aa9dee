#!/usr/bin/env bash
# The cpu-preset NMP fine-tuned from cpu_v3v (training/checkpoints/cpu_v3v.pt) on a mix of every bundled net: the five
# synthetic scenarios, the roundabout and the three real cities, 40 s episodes with 6 egos.
#
#   bash training/recipes/cpu_mix.sh          # from the repository root, after `make install`
#
# SKIP_GENERATE=1 or SKIP_TRAIN=1 runs one step alone. Resumable at both steps: `generate` skips
# finished episodes (the same seed gives the same bytes), and a re-run of `train` continues from
# $RUN/last.pt. EPISODES is the dataset's size (episodes are dealt round-robin over the nine
# sources, so 46 is five or six of each; 20,309 samples). STEPS is the length of the cosine
# schedule. The candidate training/checkpoints/cpu_mix.pt is this recipe's last.pt, exported with
# the best-F1 det_threshold of its validation split (its JSON beside it has the commands and the
# figures).
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${BIN:-.venv/bin}
DATA=${DATA:-data/mix}
RUN=${RUN:-runs/cpu_mix}
EPISODES=${EPISODES:-46}
STEPS=${STEPS:-4800}

if [ "${SKIP_GENERATE:-0}" != 1 ]; then
  "$BIN/nmp-sumo" generate --scenario town --scenario traffic_light --scenario unprotected_left \
    --scenario priority_yield --scenario car_following --scenario real_bologna --scenario real_hamburg \
    --scenario real_bangalore --net sumo_nets/roundabout/roundabout.net.xml \
    --routes sumo_nets/roundabout/roundabout.rou.xml --episodes "$EPISODES" --seed 3000 --duration 40 \
    --egos 6 --stride 4 --out "$DATA" --workers 2
fi

[ "${SKIP_TRAIN:-0}" = 1 ] && exit 0
RESUME=()
[ -f "$RUN/last.pt" ] && RESUME=(--resume)
"$BIN/nmp-sumo" train --data "$DATA" --preset cpu --out "$RUN" --steps "$STEPS" "${RESUME[@]}" \
  --set init_from=training/checkpoints/cpu_v3v.pt --set loss.cls_loss=focal \
  --set loss.violation_weight=1 --set rot_aug=0.3 --set rot_aug_deg=45 --set turn_balance=0.5 \
  --set lr=5e-4 --set warmup_steps=200 --set num_workers=1 --set val_every=1000 --set val_batches=8 \
  --set ckpt_every=250
