#!/usr/bin/env bash
# Re-writes weights/ego.json and weights/allo.json from the shipped bytes, without retraining:
# each weights file is evaluated as it is (the egocentric one on the held-out dataset that
# tools/train_ego_weights.sh collects, the allocentric one with `haif eval place` defaults) and
# exported again, so every figure on a card was measured on the bytes beside it.
# Usage: tools/reship_cards.sh [WORK_DIR]   (default out/reship; about 5 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work="${1:-out/reship}"
haif=./build/haif
[[ -x $haif ]] || tools/setup.sh
for model in ego allo; do
  mkdir -p "$work/$model-run"
  cp "weights/$model.pt" "$work/$model-run/final.pt"
done
$haif collect --out "$work/data-heldout" --first-maze-seed 100100 --mazes-per-width 10 --quiet
$haif eval ego --checkpoint "$work/ego-run/final.pt" --data "$work/data-heldout" --out "$work/ego-run/eval.json"
$haif export ego --run "$work/ego-run" --eval "$work/ego-run/eval.json" --out weights/ego.pt
$haif eval place --checkpoint "$work/allo-run/final.pt" --out "$work/allo-run/eval.json" --quiet
$haif export allo --run "$work/allo-run" --eval "$work/allo-run/eval.json" --out weights/allo.pt
