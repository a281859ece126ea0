#!/usr/bin/env bash
# The RL baselines' learning curves as one figure (docs/RL_BASELINES.md): for each run folder of
# `haif train rl`, the training episodes' goal rate and mean intrinsic bonus, and the validation
# mazes' goal success and coverage, against frames. Reads RUN/curves.csv; needs gnuplot.
# Usage: tools/rl_curves.sh OUT.png NAME=RUN [NAME=RUN ...]
set -euo pipefail
out="${1:?usage: tools/rl_curves.sh OUT.png NAME=RUN [NAME=RUN ...]}"
shift
[[ $# -ge 1 ]] || { echo "rl_curves: error: name at least one NAME=RUN" >&2; exit 2; }
command -v gnuplot >/dev/null || { echo "rl_curves: error: gnuplot is not installed (tools/setup.sh installs it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
names=()
for pair in "$@"; do
  name="${pair%%=*}"
  run="${pair#*=}"
  [[ -f "$run/curves.csv" ]] || { echo "rl_curves: error: $run/curves.csv: no such file (a finished haif train rl run writes it)" >&2; exit 1; }
  # Columns: 2 frames, 6 episode goal rate, 9 bonus, 12 validation goal success, 15 validation coverage.
  awk -F, 'NR > 1 && $3 == "training" && $6 != "" {print $2, $6}' "$run/curves.csv" >"$work/$name.train"
  # A C-BET transfer earns no bonus: it has no line on the (logarithmic) bonus plot.
  awk -F, 'NR > 1 && $3 == "training" && $9 > 0 {print $2, $9}' "$run/curves.csv" >"$work/$name.bonus"
  awk -F, 'NR > 1 && $3 == "validation" {print $2, $12, $15}' "$run/curves.csv" >"$work/$name.valid"
  names+=("$name")
done
plot_of() {  # file suffix, column, smoothing
  local line="" name
  for name in "${names[@]}"; do
    [[ -s "$work/$name.$1" ]] || continue
    line+="${line:+, }'$work/$name.$1' using (\$1/1e6):$2 $3 with lines lw 2 title '$name'"
  done
  echo "plot $line"
}
tmp="$out.tmp.$$"
gnuplot <<GP
set terminal pngcairo size 1200,800 font ",10"
set output '$tmp'
set multiplot layout 2,2
set xlabel 'frames (millions)'
set key top left
set grid
set title 'training episodes: goal rate (per 10 updates, bezier-smoothed)'
set yrange [0:1]
$(plot_of train 2 "smooth bezier")
set title 'training: mean intrinsic bonus per step (bezier-smoothed)'
set autoscale y
set logscale y
$(plot_of bonus 2 "smooth bezier")
unset logscale y
set title 'validation mazes (greedy): goal success'
set yrange [0:1]
$(plot_of valid 2 "")
set title 'validation mazes (greedy): coverage'
$(plot_of valid 3 "")
unset multiplot
GP
mv "$tmp" "$out"
echo "rl_curves: $out"
