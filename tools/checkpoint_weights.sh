#!/usr/bin/env bash
# The checkpoints of docs/sweeps/checkpoints.json: the egocentric and place models at four points
# of the shipped weights' own training runs (1, 250, 1000 and 3000 steps for the egocentric model
# of its 10212; 1, 250, 1000 and 5000 for the place model of its 24891), each evaluated on the
# held-out data and exported with its card (WORK_DIR/KIND-STEP.pt and .json) as the shipped
# weights were. The fifth point of the sweep is weights/ itself. Same configs, data, seed and
# thread count as tools/train_ego_weights.sh and tools/train_allo_weights.sh, and each stage
# resumes the one before (a resumed run's weights equal the straight run's, byte for byte), so
# every stage lies on the shipped weights' own trajectory.
# Usage: tools/checkpoint_weights.sh [WORK_DIR]   (default: out/ckpt; about 40 minutes on 2 cores,
# the two models in parallel; about 2 GB of data).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
tools/setup.sh
haif=./build/haif work="${1:-out/ckpt}"
mkdir -p "$work"

# Copies the run's current final weights aside, evaluates them with $3, exports WORK/KIND-STEP.pt.
ship_stage() {
  local kind=$1 step=$2 evaluate=$3
  local stage="$work/$kind-stage-$step"
  rm -rf "$stage" && mkdir -p "$stage"
  cp "$work/$kind-run/final.pt" "$work/$kind-run/checkpoint.pt" "$stage/"
  $evaluate --checkpoint "$stage/final.pt" --out "$stage/eval.json"
  $haif export "$kind" --run "$stage" --eval "$stage/eval.json" --out "$work/$kind-$step.pt" --command tools/checkpoint_weights.sh
}

train_stages() {
  local kind=$1 evaluate=$2 config=$3; shift 3
  local data_flags=()
  [[ $kind == ego ]] && data_flags=(--data "$work/data-train")
  rm -rf "$work/$kind-run"
  local first=1
  for step in "$@"; do
    # The two models train side by side, so one line per stage rather than two progress bars.
    echo "$(date +%H:%M:%S) $kind: training to step $step"
    if ((first)); then
      $haif train "$kind" "${data_flags[@]}" --config "$config" --out "$work/$kind-run" --steps "$step" --threads 1 --quiet
      first=0
    else
      $haif train "$kind" --resume "$work/$kind-run" "${data_flags[@]}" --steps "$step" --threads 1 --quiet
    fi
    echo "$(date +%H:%M:%S) $kind: evaluating and exporting step $step to $work/$kind-$step.pt"
    ship_stage "$kind" "$step" "$evaluate"
  done
}

$haif collect --out "$work/data-train" --jobs 1 --quiet
$haif collect --out "$work/data-heldout" --first-maze-seed 100100 --mazes-per-width 10 --jobs 1 --quiet
train_stages ego "$haif eval ego --data $work/data-heldout --threads 1" training/configs/ego.json 1 250 1000 3000 &
ego_pid=$!
train_stages allo "$haif eval place --threads 1 --quiet" training/configs/allo.json 1 250 1000 5000
wait "$ego_pid"
echo "checkpoints: $work/ego-{1,250,1000,3000}.pt, $work/allo-{1,250,1000,5000}.pt (cards beside); sweep: docs/sweeps/checkpoints.json"
