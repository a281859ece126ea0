#!/usr/bin/env bash
# Fault injection for the long commands: collect, train ego, train allo, eval, sweep run and run,
# each on a tiny workload, under four faults, each compared with an uninterrupted run:
#   sigkill   SIGKILL at a random moment, then the same command again (train: --resume once a
#             checkpoint exists): the same outputs, no record lost or doubled, no temporary left;
#   sigterm   SIGTERM once the command has made progress: it stops with one line and exit 143,
#             and the rerun gives the same outputs;
#   writers   a second process on the same folder while the first runs (held by SIGSTOP until
#             the second has exited): refused (exit 1, one line naming the folder and the holder's
#             pid; the time it took is printed); the first's outputs are the uninterrupted ones;
#   full-disk the output folder on a tmpfs of half the outputs' size: one-line error, exit 1, no
#             temporary or partial file left (run: no file at all); after growing the tmpfs the same
#             command gives the same outputs. Needs root (mount); skipped without it.
# Prints one line per case and the wall time; exit 1 if any case failed. FAULTS_SEED fixes the
# kill moments (printed, so a failure can be replayed).
# Usage: tools/faults.sh HAIF_BINARY WORKDIR [COMMAND...]   (commands: collect train-ego train-allo eval sweep run)
set -uo pipefail
if (($# < 2)); then echo "usage: $0 HAIF_BINARY WORKDIR [COMMAND...]" >&2; exit 2; fi
haif=$(realpath "$1") work=$(realpath -m "$2")
shift 2
commands=("$@")
((${#commands[@]} > 0)) || commands=(collect train-ego train-allo eval sweep run)
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"
seed=${FAULTS_SEED:-$((($(date +%s) * 7919 + $$) % 32768))}
RANDOM=$seed
python=/usr/bin/python3
started=$(date +%s%N)
failures=0
mounts=()

cleanup() {
  for m in "${mounts[@]}"; do mountpoint -q "$m" && umount "$m"; done
}
trap cleanup EXIT

rm -rf "$work" && mkdir -p "$work" || exit 2
available=$("$haif" --help 2>&1)
has_command() { grep -qE "^  $1( |$)" <<<"$available"; }

# --- the workloads --------------------------------------------------------------------------
cat >"$work/ego.json" <<'J'
{"train": {"steps": 24, "batch": 4, "window": 6, "open_loop_context": 3, "validate_every": 8, "checkpoint_every": 8, "log_every": 4, "validation_batches": 2}}
J
cat >"$work/allo.json" <<'J'
{"train": {"steps": 16, "batch": 2, "views": 12, "min_query": 2, "max_query": 4, "validate_every": 4, "checkpoint_every": 4, "log_every": 2, "validation_batches": 1}}
J
cat >"$work/spec.json" <<'J'
{"suites": ["exploration"], "agents": ["random", "count"], "rooms": ["2x2", "3x3"], "seeds": "1:9",
 "grid": {"random:forward_probability": [0.5, 0.9]}}
J

# The command of each workload, writing OUT; the rerun is the same command, except that a run
# whose checkpoint exists is resumed.
command_of() {
  local name=$1 out=$2
  case $name in
    collect) echo "collect --out $out --mazes-per-width 3 --steps 40 --first-maze-seed 100300 --jobs 1 --quiet" ;;
    train-ego)
      if [[ -f $out/checkpoint.pt ]]; then echo "train ego --resume $out --data $work/data --config $work/ego.json --threads 1 --quiet"
      else echo "train ego --out $out --data $work/data --config $work/ego.json --threads 1 --quiet"; fi ;;
    train-allo)
      if [[ -f $out/checkpoint.pt ]]; then echo "train allo --resume $out --config $work/allo.json --threads 1 --quiet"
      else echo "train allo --out $out --config $work/allo.json --threads 1 --quiet"; fi ;;
    eval) echo "eval --suite exploration --agents frontier,count,random --rooms 3x3 --seeds 1:31 --steps 3 --jobs 2 -q --out $out" ;;
    sweep) echo "sweep run $work/spec.json --out $out --jobs 2 -q" ;;
    run) echo "run --agent count --rooms 2x2 --seed 100000 --out $out -q" ;;
  esac
}

# What must be the same after any fault: a digest of the outputs that do not hold wall-clock
# times or the folder's own name, and the counts of records (none lost, none doubled).
digest() {
  local name=$1 out=$2
  case $name in
    collect) (cd "$out" && sha256sum manifest.json collect.json shard-*) ;;
    train-ego | train-allo)
      "$python" - "$out/metrics.jsonl" <<'P'
import json, sys
records = [json.loads(line) for line in open(sys.argv[1])]
for r in records:
    print(json.dumps({k: v for k, v in r.items() if k != "seconds" and not k.endswith("_per_s")}, sort_keys=True))
P
      if [[ $name == train-ego ]]; then
        "$haif" eval ego --checkpoint "$out/final.pt" --data "$work/data" --threads 1 --json 2>&1 |
          sed -E 's/"checkpoint":"[^"]*",//; s/"checkpoint_sha256":"[^"]*",//; s/"seconds":[0-9.e+-]+,?//'
      else
        "$haif" eval place --checkpoint "$out/final.pt" --widths 4 --mazes 1 --runs 1 --views 12 --confusion-pairs 1 --threads 1 --json --quiet 2>&1 |
          sed -E 's/"checkpoint":"[^"]*",//; s/"checkpoint_sha256":"[^"]*",//; s/"seconds":[0-9.e+-]+,?//'
      fi ;;
    eval)
      (cd "$out" && sha256sum summary.json summary.csv && find steps -type f | sort | xargs sha256sum)
      episodes "$out/episodes.jsonl" ;;
    sweep)
      sha256sum <"$out/sweep.csv"
      for f in "$out"/runs/*/episodes.jsonl; do echo "${f#"$out"/}"; episodes "$f"; done ;;
    run)
      sed -E '/"video":/d' "$out/summary.json" | sha256sum
      (cd "$out" && sha256sum steps.jsonl episode.mp4 && wc -l <timing.jsonl) ;;
  esac
}

# An episodes file: its record count, its distinct keys, and its records without decision times.
episodes() {
  "$python" - "$1" <<'P'
import json, sys
records = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
print(len(records), "records", len({r["key"] for r in records}), "keys")
for r in sorted(records, key=lambda r: r["key"]):
    print(json.dumps({k: v for k, v in r.items() if not k.startswith("decision_ms")}, sort_keys=True))
P
}

# Temporary or partial files a command must never leave behind.
leftovers() { find "$1" \( -name '*.tmp.*' -o -name '*.partial*' \) 2>/dev/null | head -3; }

# Some progress to stop in the middle of: a record, a shard, a metrics line, a run's episode.
made_progress() {
  local name=$1 out=$2
  case $name in
    collect) compgen -G "$out/shard-*.pt" >/dev/null ;;
    train-ego | train-allo) [[ -s $out/metrics.jsonl ]] ;;
    eval) [[ -s $out/episodes.jsonl ]] ;;
    sweep) compgen -G "$out/runs/*/episodes.jsonl" >/dev/null && [[ -n $(cat "$out"/runs/*/episodes.jsonl 2>/dev/null) ]] ;;
    run) compgen -G "$out/*.partial.mp4" >/dev/null ;;
  esac
}

now_ms() { echo $(($(date +%s%N) / 1000000)); }

case_started=$(date +%s%N)
report() {  # CASE VERDICT DETAIL
  printf '%-11s %-10s %s (%.1f s)\n' "$1" "$2" "$3" "$((($(date +%s%N) - case_started) / 1000000))e-3"
  case_started=$(date +%s%N)
  [[ $2 == FAILED ]] && failures=$((failures + 1))
  return 0
}

# The rerun after a fault, and the comparison with the uninterrupted outputs.
rerun_and_compare() {  # NAME OUT -> prints why it differs, returns 1 when it does
  local name=$1 out=$2 log
  log=$("$haif" $(command_of "$name" "$out") 2>&1) || { echo "the rerun failed: $(tail -1 <<<"$log")"; return 1; }
  local left
  left=$(leftovers "$out")
  [[ -z $left ]] || { echo "left behind: $left"; return 1; }
  digest "$name" "$out" >"$out.digest" 2>&1
  cmp -s "$work/$name.reference" "$out.digest" || { echo "outputs differ from the uninterrupted run (diff $work/$name.reference $out.digest)"; return 1; }
}

case_sigkill() {
  local name=$1 out="$work/$1-sigkill"
  local delay_ms=$((reference_ms[$name] * (5 + RANDOM % 90) / 100))
  "$haif" $(command_of "$name" "$out") >/dev/null 2>&1 &
  local pid=$!
  sleep "$(printf '%d.%03d' $((delay_ms / 1000)) $((delay_ms % 1000)))"
  kill -KILL $pid 2>/dev/null
  { wait $pid; } 2>/dev/null
  local status=$? why
  why=$(rerun_and_compare "$name" "$out") && report "$name" survived "same outputs (SIGKILL after ${delay_ms} ms$([[ $status -eq 0 ]] && echo ', it had finished'))" ||
    report "$name" FAILED "sigkill after ${delay_ms} ms: $why"
}

case_sigterm() {
  local name=$1 out="$work/$1-sigterm"
  local errors="$out.stderr"
  "$haif" $(command_of "$name" "$out") >/dev/null 2>"$errors" &
  local pid=$!
  for _ in $(seq 3000); do made_progress "$name" "$out" && break; kill -0 $pid 2>/dev/null || break; sleep 0.005; done
  kill -TERM $pid 2>/dev/null
  wait $pid
  local status=$? line why
  line=$(tail -1 "$errors")
  if [[ $status -eq 0 ]]; then
    line="it had finished"
  elif [[ $status -ne 143 || $(wc -l <"$errors") -ne 1 || $line != "haif: stopped by SIGTERM: "* ]]; then
    report "$name" FAILED "sigterm: exit $status, expected 143 and one line 'haif: stopped by SIGTERM: ...': $(head -c 300 "$errors")"
    return
  fi
  why=$(rerun_and_compare "$name" "$out") && report "$name" survived "same outputs (${line#haif: })" || report "$name" FAILED "sigterm: $why"
}

case_writers() {
  local name=$1 out="$work/$1-writers"
  "$haif" $(command_of "$name" "$out") >/dev/null 2>"$out.first" &
  local pid=$!
  for _ in $(seq 3000); do [[ -s $out/haif.lock ]] && break; kill -0 $pid 2>/dev/null || break; sleep 0.002; done
  # The first is held (SIGSTOP) while the second tries, so the second always meets it mid-run,
  # however fast the workload; SIGCONT lets it finish undisturbed.
  kill -STOP $pid 2>/dev/null || { wait $pid; report "$name" FAILED "writers: the first finished before it took the lock"; return; }
  local begin second status second_ms
  begin=$(now_ms)
  second=$("$haif" $(command_of "$name" "$out") 2>&1)
  status=$?
  second_ms=$(($(now_ms) - begin))
  kill -CONT $pid
  wait $pid
  local first=$?
  if [[ $first -ne 0 ]]; then
    report "$name" FAILED "writers: the first process failed: $(tail -1 "$out.first")"
  elif [[ $status -ne 1 || $(wc -l <<<"$second") -ne 1 || $second != *"$out is being written by another haif process (pid $pid)"* ]]; then
    report "$name" FAILED "writers: the second got exit $status: $(head -c 300 <<<"$second")"
  else
    digest "$name" "$out" >"$out.digest" 2>&1
    if cmp -s "$work/$name.reference" "$out.digest"; then
      # The refusal's time is reported, not asserted: it is mostly the process's start-up.
      report "$name" refused "the second exited 1 after ${second_ms} ms: '${second#haif: error: }'; the first's outputs are the same"
    else
      report "$name" FAILED "writers: the first's outputs differ (diff $work/$name.reference $out.digest)"
    fi
  fi
}

case_full_disk() {
  local name=$1 mnt="$work/$1-disk"
  if [[ $(id -u) -ne 0 ]]; then
    report "$name" skipped "full disk: needs root to mount a tmpfs"
    return
  fi
  mkdir -p "$mnt"
  local size_kb=$((reference_kb[$name] / 2 > 8 ? reference_kb[$name] / 2 : 8))
  mount -t tmpfs -o size=${size_kb}k tmpfs "$mnt" || { report "$name" skipped "full disk: cannot mount a tmpfs here"; return; }
  mounts+=("$mnt")
  local out="$mnt/out" errors status left
  errors=$("$haif" $(command_of "$name" "$out") 2>&1 >/dev/null)
  status=$?
  left=$(leftovers "$mnt")
  if [[ $status -ne 1 || $(wc -l <<<"$errors") -ne 1 || $errors != "haif: error: "* ]]; then
    report "$name" FAILED "full disk (${size_kb} kB): exit $status, expected 1 and one error line: $(head -c 300 <<<"$errors")"
  elif [[ -n $left ]]; then
    report "$name" FAILED "full disk (${size_kb} kB): left behind: $left"
  elif [[ $name == run && -n $(ls -A "$mnt") ]]; then
    report "$name" FAILED "full disk (${size_kb} kB): haif run left $(ls -A "$mnt" "$out" 2>/dev/null | tr '\n' ' ')"
  else
    mount -o remount,size=$((reference_kb[$name] * 4 + 1024))k "$mnt"
    local why
    why=$(rerun_and_compare "$name" "$out") && report "$name" survived "same outputs after '${errors#haif: error: }' on ${size_kb} kB and a rerun with space" ||
      report "$name" FAILED "full disk: $why"
  fi
  umount "$mnt"
}

# --- the grid ------------------------------------------------------------------------------
echo "faults: $haif, seed $seed (FAULTS_SEED=$seed replays the kill moments)"
declare -A reference_ms reference_kb
needs_data=0
for name in "${commands[@]}"; do [[ $name == train-ego ]] && needs_data=1; done
for name in "${commands[@]}"; do
  verb=${name%%-*}
  if ! has_command "$verb"; then
    report "$name" skipped "not in this build (HAIF_WITH_TORCH=OFF)"
    continue
  fi
  if [[ $name == train-ego && ! -f $work/data/manifest.json ]]; then
    "$haif" collect --out "$work/data" --mazes-per-width 2 --steps 40 --first-maze-seed 100200 --jobs 2 --quiet >/dev/null 2>&1 ||
      { report "$name" FAILED "cannot collect its dataset"; continue; }
  fi
  begin=$(now_ms)
  if ! log=$("$haif" $(command_of "$name" "$work/$name-reference") 2>&1); then
    report "$name" FAILED "the uninterrupted run failed: $(tail -1 <<<"$log")"
    continue
  fi
  reference_ms[$name]=$(($(now_ms) - begin))
  report "$name" reference "uninterrupted: $((reference_ms[$name])) ms"
  reference_kb[$name]=$(du -sk "$work/$name-reference" | cut -f1)
  digest "$name" "$work/$name-reference" >"$work/$name.reference" 2>&1
  case_sigkill "$name"
  case_sigterm "$name"
  case_writers "$name"
  case_full_disk "$name"
done
wall_s=$((($(date +%s%N) - started) / 1000000000))
echo "faults: ${#commands[@]} commands, $failures failed, ${wall_s} s"
((failures == 0))
