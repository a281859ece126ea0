#!/usr/bin/env bash
# Reproduces weights/view.pt and weights/view.json from scratch on a CPU: trains the view reader
# on views of training mazes drawn as it trains (a quarter of the walks exact, a quarter at each
# of the mild, moderate and severe perturbations), evaluates it on held-out mazes (100000..) at
# each level and writes the card. No dataset on disk.
# Usage: tools/train_view_weights.sh [WORK_DIR]   (default: out/view)
# The budget is a number of steps, not minutes, and final.pt records neither the time nor the
# paths: the same thread count rebuilds the same bytes on any machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work="${1:-out/view}"
tools/setup.sh
haif=./build/haif
$haif train view --config training/configs/view.json --out "$work/run" --threads 1
$haif eval view --checkpoint "$work/run/final.pt" --walks 200 --out "$work/run/eval.json"
$haif export view --run "$work/run" --eval "$work/run/eval.json" --out weights/view.pt
