#!/usr/bin/env bash
# Reproduces every held-out figure of the haif agent in docs/RESULTS.md: exploration, goal, goal
# with prior, aliasing (and its variants), the ablation table, generalisation and bench agent.
# Usage: tools/agent_results.sh [OUT_DIR]   (default out/haif; about 25 minutes on 2 cores)
# Writes one results folder per table (summary.json, summary.csv, episodes.jsonl) and
# OUT_DIR/times.txt with the seconds each command took.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${1:-out/haif}"
H=./build/haif
[[ -x $H ]] || tools/setup.sh
[[ -f out/untrained/ego.pt && -f out/untrained/allo.pt ]] || tools/untrained_weights.sh out/untrained
S=100000:100050
mkdir -p "$out"
: > "$out/times.txt"
t() { local name=$1; shift; local t0; t0=$(date +%s); "$@"; echo "$name $(( $(date +%s) - t0 )) s" >> "$out/times.txt"; }

t explore $H eval --agents haif --rooms 3x3,3x4,4x4,4x5 --seeds $S --jobs 2 --steps 2 -q --out "$out/explore"
t goal $H eval --suite goal --agents haif --rooms 3x3,3x4,4x4,4x5 --seeds $S --jobs 2 --steps 2 -q --out "$out/goal"
t alias $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 3 -q --out "$out/alias"
t alias_nomap $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 0 -q --out "$out/alias-nomap" --set relocation.map_evidence=0
t alias_door $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 0 -q --out "$out/alias-door" --set door_boundary=true
t alias_nomem $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 0 -q --out "$out/alias-nomem" --set remembered_places=false
t alias_model $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 0 -q --out "$out/alias-model" --set relocation.method=place_model
t alias_nocheck $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 0 -q --out "$out/alias-nocheck" --set relocation.recheck=0
t alias_nocolour $H eval --suite aliasing --agents haif --seeds 100000:100020 --jobs 2 --steps 0 -q --out "$out/alias-nocolour" --set relocation.floor_colour=false
t explore_door $H eval --agents haif --rooms 3x3,3x4,4x4,4x5 --seeds $S --jobs 2 --steps 0 -q --out "$out/explore-door" --set door_boundary=true
t prior $H eval --suite goal-with-prior --agents haif --rooms 3x3,3x4,4x4,4x5 --seeds $S --jobs 2 --steps 2 -q --out "$out/prior"
for suite in exploration goal; do
  A=(eval --suite $suite --agents haif --rooms 3x4 --seeds $S --jobs 2 --steps 0 -q)
  t "abl_${suite}_full" $H "${A[@]}" --out "$out/ablation/$suite"
  t "abl_${suite}_noW2" $H "${A[@]}" --out "$out/ablation/$suite" --set w_ego_gain=0
  t "abl_${suite}_W1" $H "${A[@]}" --out "$out/ablation/$suite" --set w_ego_gain=0 --set w_allo_preference=0
  t "abl_${suite}_nocoll" $H "${A[@]}" --out "$out/ablation/$suite" --set collision_check=false
  t "abl_${suite}_nomem" $H "${A[@]}" --out "$out/ablation/$suite" --set remembered_places=false
  t "abl_${suite}_nofb" $H "${A[@]}" --out "$out/ablation/$suite" --set 'fallbacks=[]'
  t "abl_${suite}_authors" $H "${A[@]}" --out "$out/ablation/$suite" --set preset=authors
  t "abl_${suite}_untrained" $H "${A[@]}" --out "$out/ablation-untrained/$suite" \
    --checkpoint-ego out/untrained/ego.pt --checkpoint-allo out/untrained/allo.pt
done
for rs in 5 6; do
  t "gen_explore_$rs" $H eval --agents haif,frontier --rooms 3x3,4x4 --room-size $rs --seeds 100000:100030 --jobs 2 --steps 0 -q --out "$out/gen-explore-$rs"
  t "gen_goal_$rs" $H eval --suite goal --agents haif,frontier --rooms 3x3,4x4 --room-size $rs --seeds 100000:100030 --jobs 2 --steps 0 -q --out "$out/gen-goal-$rs"
done
t gen_explore_6x6 $H eval --agents haif,frontier --rooms 6x6 --seeds 100000:100030 --jobs 2 --steps 0 -q --out "$out/gen-explore-6x6"
t gen_goal_6x6 $H eval --suite goal --agents haif,frontier --rooms 6x6 --seeds 100000:100030 --jobs 2 --steps 0 -q --out "$out/gen-goal-6x6"
t bench $H bench agent --json > "$out/bench_agent.json"
