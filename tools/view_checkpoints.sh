#!/usr/bin/env bash
# Better view reader, better agent: the view reader at points of its own training run (each a
# prefix of the shipped run: the same config, seed and batches, stopped early), scored by
# `haif eval view` on held-out views, and the learned preset at `moderate` on 40 validation mazes
# with each. Writes WORK_DIR/ckpt.csv and docs/figures/view_checkpoints.png (docs/RESULTS.md).
# Usage: tools/view_checkpoints.sh [WORK_DIR]   (default: out/ckpt-view; about 12 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
work="${1:-out/ckpt-view}"
haif=./build/haif
[[ -x $haif ]] || tools/setup.sh
mkdir -p "$work"
for steps in 1 30 100 300 1000 3000 30000; do
  if [[ $steps == 30000 ]]; then weights=weights/view.pt; else
    [[ -f $work/run-$steps/final.pt ]] || $haif train view --config training/configs/view.json --out "$work/run-$steps" --steps $steps --threads 1 --quiet
    weights=$work/run-$steps/final.pt
  fi
  $haif eval view --checkpoint "$weights" --walks 50 --json > "$work/eval-$steps.json"
  $haif eval --agents haif --set preset=learned --checkpoint-view "$weights" --rooms 3x3,4x4 --seeds 90100:90120 \
    --perturb moderate --jobs 2 -q --out "$work/agent-$steps"
done
/usr/bin/python3 - "$work" <<'PY'
import json, statistics, sys
work = sys.argv[1]
rows = ["steps shown_right_moderate explored median_steps_over_oracle"]
for steps in (1, 30, 100, 300, 1000, 3000, 30000):
    quality = json.load(open(f"{work}/eval-{steps}.json"))["shown_accuracy_moderate"]
    episodes = [json.loads(line) for line in open(f"{work}/agent-{steps}/episodes.jsonl")]
    ratios = [e["steps_over_oracle"] for e in episodes if e["success"]]
    median = statistics.median(ratios) if ratios else float("nan")
    rows.append(f"{steps} {quality:.4f} {sum(e['success'] for e in episodes) / len(episodes):.3f} {median:.3f}")
open(f"{work}/ckpt.csv", "w").write("\n".join(rows) + "\n")
PY
gnuplot <<GP
set terminal pngcairo size 960,400 noenhanced
set output 'docs/figures/view_checkpoints.png'
set multiplot layout 1,2 title "learned preset at moderate (40 validation mazes) against the view reader at points of its training"
set logscale x
set xlabel 'view reader training steps (batches of 64 views)'
set grid
set key center right
set yrange [0:1.05]
set ylabel 'share'
plot '$work/ckpt.csv' every ::1 using 1:3 with linespoints lw 2 pt 7 title 'mazes explored', '' every ::1 using 1:2 with linespoints lw 2 pt 5 dt 2 title 'shown cells read right'
set yrange [1:1.6]
set ylabel 'median steps to 90 % over the oracle'
set key top right
plot '$work/ckpt.csv' every ::1 using 1:4 with linespoints lw 2 pt 7 title 'learned preset'
unset multiplot
GP
echo "wrote $work/ckpt.csv and docs/figures/view_checkpoints.png"
