#!/usr/bin/env bash
# Runs the same commands with two haif binaries and compares their outputs byte for byte: the
# harness summaries (exploration, goal, aliasing; haif and baselines), the shipped weights'
# evaluations (eval ego on a small collected dataset, eval place), and a tiny training run of each
# model (its metrics without wall-clock fields, and the evaluation of its final weights). For
# changes that must not change behaviour: copy the old binary aside before rebuilding.
# --mask-agent-config: the harness summaries are compared with the haif agent's config
# fingerprint (haif@<10 hex>) masked, for a change that renames or adds config keys but must not
# change what the agent does; say so when you report the comparison.
# Usage: tools/compare_outputs.sh [--mask-agent-config] OLD_HAIF NEW_HAIF WORKDIR   (WORKDIR is emptied first)
set -uo pipefail
mask=false
if [[ "${1:-}" == "--mask-agent-config" ]]; then mask=true; shift; fi
if (($# != 3)); then echo "usage: $0 [--mask-agent-config] OLD_HAIF NEW_HAIF WORKDIR" >&2; exit 2; fi
old=$(realpath "$1") new=$(realpath "$2") work=$(realpath -m "$3")
for bin in "$old" "$new"; do [[ -x "$bin" ]] || { echo "compare_outputs: $bin is not an executable" >&2; exit 2; }; done
# Only a folder this script made is emptied.
if [[ -e "$work" && ! -f "$work/.compare_outputs" ]]; then echo "compare_outputs: $work exists and was not made by this script" >&2; exit 2; fi
rm -rf "$work"; mkdir -p "$work"; touch "$work/.compare_outputs"
cd "$(dirname "${BASH_SOURCE[0]}")/.."
"$old" collect --out "$work/data" --mazes-per-width 2 --steps 60 --first-maze-seed 100100 --jobs 2 --quiet >/dev/null 2>&1 || echo "collect failed"
cat > "$work/tiny_ego.json" <<'J'
{"train": {"steps": 12, "batch": 4, "window": 6, "open_loop_context": 3, "validate_every": 6, "checkpoint_every": 6, "log_every": 3, "validation_batches": 2}}
J
cat > "$work/tiny_allo.json" <<'J'
{"train": {"steps": 6, "batch": 2, "views": 12, "min_query": 2, "max_query": 4, "validate_every": 3, "checkpoint_every": 3, "log_every": 3, "validation_batches": 2}}
J
for side in old new; do
  bin=${!side}; out="$work/$side"; mkdir -p "$out"
  "$bin" eval --suite exploration --agents haif,frontier,oracle,count --rooms 3x3 --seeds 100000:100003 -q --out "$out/explore" >/dev/null 2>&1 || echo "$side eval explore failed"
  "$bin" eval --suite goal --agents haif,frontier --rooms 3x4 --seeds 100000:100002 -q --out "$out/goal" >/dev/null 2>&1 || echo "$side eval goal failed"
  "$bin" eval --suite aliasing --agents haif --seeds 100000:100003 -q --out "$out/alias" >/dev/null 2>&1 || echo "$side eval alias failed"
  "$bin" eval ego --checkpoint weights/ego.pt --data "$work/data" --threads 1 --json > "$out/eval_ego.json" 2>/dev/null || echo "$side eval ego failed"
  "$bin" eval place --checkpoint weights/allo.pt --widths 4 5 --mazes 2 --runs 2 --views 16 --confusion-pairs 2 --threads 1 --json --quiet 2>/dev/null | sed -E 's/"seconds":[0-9.e+-]+,?//' > "$out/eval_place.json" || echo "$side eval place failed"
  "$bin" train ego --data "$work/data" --config "$work/tiny_ego.json" --out "$out/run_ego" --threads 1 --quiet >/dev/null 2>&1 || echo "$side train ego failed"
  "$bin" eval ego --checkpoint "$out/run_ego/final.pt" --data "$work/data" --threads 1 --json 2>/dev/null | sed -E 's/"checkpoint":"[^"]*",//; s/"checkpoint_sha256":"[^"]*",//; s/"seconds":[0-9.e+-]+,?//' > "$out/trained_ego.json" || echo "$side eval trained ego failed"
  "$bin" train allo --config "$work/tiny_allo.json" --out "$out/run_allo" --threads 1 --quiet >/dev/null 2>&1 || echo "$side train allo failed"
  "$bin" eval place --checkpoint "$out/run_allo/final.pt" --widths 4 --mazes 1 --runs 1 --views 12 --confusion-pairs 1 --threads 1 --json --quiet 2>/dev/null | sed -E 's/"checkpoint":"[^"]*",//; s/"checkpoint_sha256":"[^"]*",//; s/"seconds":[0-9.e+-]+,?//' > "$out/trained_allo.json" || echo "$side eval trained allo failed"
  # metrics without wall-clock fields
  for r in run_ego run_allo; do
    /usr/bin/python3 -c "
import json,sys
for line in open('$out/$r/metrics.jsonl'):
    d=json.loads(line)
    for k in list(d):
        if k in ('seconds',) or k.endswith('_per_s'): del d[k]
    print(json.dumps(d, sort_keys=True))" > "$out/$r.metrics" || echo "$side metrics $r failed"
  done
done
if $mask; then
  for side in old new; do
    for f in explore/summary.json goal/summary.json alias/summary.json; do
      [[ -f "$work/$side/$f" ]] && sed -i -E 's/haif@[0-9a-f]{10}/haif@<config>/g' "$work/$side/$f"
    done
  done
  echo "masked: the haif agent's config fingerprint in the harness summaries"
fi
status=0
for f in explore/summary.json goal/summary.json alias/summary.json eval_ego.json eval_place.json trained_ego.json trained_allo.json run_ego.metrics run_allo.metrics; do
  if cmp -s "$work/old/$f" "$work/new/$f"; then echo "same  $f ($(wc -c < "$work/new/$f") bytes)"; else echo "DIFF  $f"; status=1; fi
done
exit $status
