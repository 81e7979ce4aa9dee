#!/usr/bin/env bash
# The paper's learned baselines (Table 1: ego-motion and imitation learning) trained on the data
# the shipped planner's last stage saw (data/mix + data/syn + data/py05, turns and moving off
# from a stand balanced the same way; the rotation augmentation trains the NMP's detector and
# does not apply), and exported next to it as training/checkpoints/baselines/il.pt and
# training/checkpoints/baselines/ego_motion.pt for `drive --planner il|ego-motion --checkpoint ...`.
#
#   bash training/recipes/baselines.sh      # from the repository root, after the datasets of
#                                           # training/recipes/cpu_mix_start.sh exist
#
# Resumable: a re-run of `train` continues from $RUN/last.pt; a finished run is only exported.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${BIN:-.venv/bin}
MIX=${MIX:-data/mix}
SYN=${SYN:-data/syn}
PY=${PY:-data/py05}
RUNS=${RUNS:-runs}
IL_STEPS=${IL_STEPS:-1000}
EM_STEPS=${EM_STEPS:-2000}
COMMON=(--data "$MIX" --data "$SYN" --data "$PY" --preset cpu --set turn_balance=0.5 --set start_class=true --set num_workers=1 --set val_batches=8)

train() {  # model run steps extra-settings...
  local model=$1 run=$2 steps=$3; shift 3
  local resume=()
  [ -f "$run/last.pt" ] && resume=(--resume)
  "$BIN/nmp-sumo" train --model "$model" "${COMMON[@]}" --out "$run" --steps "$steps" "${resume[@]}" "$@"
}

train il "$RUNS/il_mix" "$IL_STEPS" --set warmup_steps=30 --set val_every=500 --set ckpt_every=200
train ego-motion "$RUNS/ego_motion_mix" "$EM_STEPS" --set val_every=1000 --set ckpt_every=500
mkdir -p training/checkpoints/baselines
"$BIN/python" -c "from nmp_sumo.model.checkpoint import export_checkpoint as e; \
e('$RUNS/il_mix/last.pt', 'training/checkpoints/baselines/il.pt'); \
e('$RUNS/ego_motion_mix/last.pt', 'training/checkpoints/baselines/ego_motion.pt')"
