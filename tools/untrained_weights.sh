#!/usr/bin/env bash
# Untrained weights for the ablation "untrained models": the shipped architectures and configs,
# trained for a single step, then evaluated and exported exactly like weights/ego.pt,
# weights/allo.pt and weights/view.pt (cards included), so the agent loads them the same way.
# Usage: tools/untrained_weights.sh [WORK_DIR]   (default: out/untrained; a few minutes on 2 cores)
# Writes WORK_DIR/ego.pt, WORK_DIR/allo.pt, WORK_DIR/view.pt and their .json cards.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work="${1:-out/untrained}"
haif=./build/haif
[[ -x $haif ]] || tools/setup.sh
mkdir -p "$work"
# A small dataset is enough: one optimizer step, and an evaluation whose only job is the card.
$haif collect --out "$work/data" --mazes-per-width 1 --first-maze-seed 90000 --quiet
$haif train ego --data "$work/data" --out "$work/ego-run" --config training/configs/ego.json --steps 1 --quiet
$haif eval ego --checkpoint "$work/ego-run/final.pt" --data "$work/data" --out "$work/ego-run/eval.json"
$haif export ego --run "$work/ego-run" --eval "$work/ego-run/eval.json" --out "$work/ego.pt" \
  --command tools/untrained_weights.sh
$haif train allo --config training/configs/allo.json --out "$work/allo-run" --steps 1 --quiet
$haif eval place --checkpoint "$work/allo-run/final.pt" --mazes 2 --runs 2 --confusion-pairs 4 \
  --out "$work/allo-run/eval.json" --quiet
$haif export allo --run "$work/allo-run" --eval "$work/allo-run/eval.json" --out "$work/allo.pt" \
  --command tools/untrained_weights.sh
$haif train view --config training/configs/view.json --out "$work/view-run" --steps 1 --quiet
$haif eval view --checkpoint "$work/view-run/final.pt" --walks 4 --out "$work/view-run/eval.json"
$haif export view --run "$work/view-run" --eval "$work/view-run/eval.json" --out "$work/view.pt" \
  --command tools/untrained_weights.sh
