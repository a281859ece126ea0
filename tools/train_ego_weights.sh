#!/usr/bin/env bash
# Reproduces weights/ego.pt and weights/ego.json from scratch on a CPU: collects the training and
# held-out datasets, trains (10212 steps, one thread: 55 minutes on this 2-core machine when it is
# otherwise idle), evaluates on the held-out mazes and writes the card. The budget is a number of
# steps, not minutes, and final.pt records neither the time nor the paths: the same thread count
# rebuilds the same bytes on any machine.
# Usage: tools/train_ego_weights.sh [WORK_DIR]   (default: out/ego; about 2 GB of data)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work="${1:-out/ego}"
tools/setup.sh
haif=./build/haif
$haif collect --out "$work/data-train" --quiet
# Mazes 100100.. were never looked at while choosing the training settings (100000.. were: see docs/RESULTS.md).
$haif collect --out "$work/data-heldout" --first-maze-seed 100100 --mazes-per-width 10 --quiet
$haif train ego --data "$work/data-train" --out "$work/run" --config training/configs/ego.json --threads 1
$haif eval ego --checkpoint "$work/run/final.pt" --data "$work/data-heldout" --out "$work/run/eval.json" \
  --strip docs/figures/ego_strip.png
$haif export ego --run "$work/run" --eval "$work/run/eval.json" --out weights/ego.pt
