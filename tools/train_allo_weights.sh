#!/usr/bin/env bash
# Reproduces weights/allo.pt and weights/allo.json from scratch on a CPU: trains the allocentric
# model on place sequences generated from training mazes, half inside one room and half from a
# corridor start through the room and its corridors (24891 steps, one thread: about 45 minutes on
# this 2-core machine), evaluates it on
# the held-out mazes (100000..) and writes the card, the curve figure and the strip.
# Usage: tools/train_allo_weights.sh [WORK_DIR]   (default: out/allo; no dataset on disk)
# The budget is a number of steps, not minutes, and final.pt records neither the time nor the
# paths: the same thread count rebuilds the same bytes on any machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work="${1:-out/allo}"
tools/setup.sh
haif=./build/haif
$haif train allo --config training/configs/allo.json --out "$work/run" --threads 1
$haif eval place --checkpoint "$work/run/final.pt" --out "$work/run/eval.json" --csv docs/figures/allo_curve.csv \
  --plot docs/figures/allo_curve.png --strip docs/figures/allo_strip.png
$haif export allo --run "$work/run" --eval "$work/run/eval.json" --out weights/allo.pt
