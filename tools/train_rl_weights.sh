#!/usr/bin/env bash
# Reproduces weights/rl/METHOD.pt and its card from scratch on a CPU (docs/RL_BASELINES.md):
# trains the method on the training mazes within its wall-clock budget (55 minutes; C-BET:
# 27 minutes of intrinsic-only pre-training, then 27 of transfer) and exports the final policy
# with the run's last validation (seeds 90000.., below the held-out boundary).
# Usage: tools/train_rl_weights.sh count|rnd|icm|cbet|noveld|e3b   (runs in out/rl/)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
method="${1:?usage: tools/train_rl_weights.sh count|rnd|icm|cbet|noveld|e3b}"
case "$method" in count|rnd|icm|cbet|noveld|e3b) ;; *) echo "train_rl_weights: error: unknown method '$method'" >&2; exit 2 ;; esac
work=out/rl
tools/setup.sh
haif=./build/haif
if [[ "$method" == cbet ]]; then
  # training/configs/rl_cbet.json names out/rl/cbet-explore/final.pt as the explorer it transfers.
  $haif train rl --method cbet --config training/configs/rl_cbet_explore.json --out "$work/cbet-explore" --threads 1
fi
$haif train rl --method "$method" --config "training/configs/rl_$method.json" --out "$work/$method" --threads 1
mkdir -p weights/rl
$haif export rl --run "$work/$method" --out "weights/rl/$method.pt" --command "tools/train_rl_weights.sh $method"
