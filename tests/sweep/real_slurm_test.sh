#!/usr/bin/env bash
# The Slurm executor against a real Slurm: tools/slurm_local.sh installs slurm-wlm and munge if
# missing and starts munged, slurmctld and slurmd for a one-node cluster on this host; a small
# sweep is submitted as a job array of 3 tasks, waited for, and its table must equal the local
# executor's byte for byte; a cancelled task is resubmitted by the same command. The daemons it started are stopped by their pids, however it ends.
# Usage: real_slurm_test.sh HAIF_BINARY SCRATCH_DIR   (exit 77: skipped)
set -euo pipefail
haif="$1"
scratch="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cluster="$here/../../tools/slurm_local.sh"

if [[ $(id -u) -ne 0 ]]; then
  echo "SKIP: the real-Slurm test must be root to install and start munged, slurmctld and slurmd"
  exit 77
fi
rm -rf "$scratch"
mkdir -p "$scratch"
trap '"$cluster" stop "$scratch/cluster"' EXIT
"$cluster" start "$scratch/cluster"
export SLURM_CONF="$scratch/cluster/slurm.conf"

cat >"$scratch/spec.json" <<'SPEC'
{
  "suites": ["exploration"],
  "agents": ["random", "count"],
  "rooms": ["2x2"],
  "seeds": "1:5",
  "grid": {"random:forward_probability": [0.4, 0.9]}
}
SPEC

start=$(date +%s%N)
"$haif" sweep run "$scratch/spec.json" --out "$scratch/slurm-sweep" --executor slurm --wait --poll-seconds 0.5 -q
slurm_ms=$((($(date +%s%N) - start) / 1000000))
start=$(date +%s%N)
"$haif" sweep run "$scratch/spec.json" --out "$scratch/local-sweep" --jobs 2 -q >/dev/null
local_ms=$((($(date +%s%N) - start) / 1000000))

logs=$(ls "$scratch"/slurm-sweep/slurm/submit-1/task-*.log | wc -l)
[[ $logs -eq 3 ]] || { echo "FAIL: expected 3 array task logs, found $logs"; exit 1; }
if ! cmp "$scratch/slurm-sweep/sweep.csv" "$scratch/local-sweep/sweep.csv"; then
  echo "FAIL: the Slurm table differs from the local one"
  diff "$scratch/slurm-sweep/sweep.csv" "$scratch/local-sweep/sweep.csv" || true
  exit 1
fi
"$haif" sweep status "$scratch/slurm-sweep" | tail -1 | grep -q "3 runs: 3 done" || { echo "FAIL: status does not say 3 done"; exit 1; }
# Submitting again finds nothing to do.
"$haif" sweep run "$scratch/spec.json" --out "$scratch/slurm-sweep" --executor slurm -q | grep -q "nothing to submit" ||
  { echo "FAIL: a finished sweep was submitted again"; exit 1; }

# A cancelled task's runs are resubmitted by the same command: hold the array, cancel task 0,
# release the rest, and run the command again.
out=$("$haif" sweep run "$scratch/spec.json" --out "$scratch/cancel-sweep" --executor slurm --sbatch=--hold -q)
job=$(echo "$out" | sed -n 's/^submitted job \([0-9]*\):.*/\1/p')
[[ -n "$job" ]] || { echo "FAIL: no job id in: $out"; exit 1; }
scancel "${job}_0"
scontrol release "$job"
for _ in $(seq 600); do [[ -z "$(squeue -h -j "$job" 2>/dev/null)" ]] && break; sleep 0.1; done
"$haif" sweep status "$scratch/cancel-sweep" | tail -1 | grep -q "3 runs: 2 done, 0 running, 0 failed, 1 pending" ||
  { echo "FAIL: after the cancel, status says: $("$haif" sweep status "$scratch/cancel-sweep")"; exit 1; }
"$haif" sweep run "$scratch/spec.json" --out "$scratch/cancel-sweep" --executor slurm --wait --poll-seconds 0.5 -q | grep -q "1 array tasks for 1 runs" ||
  { echo "FAIL: the cancelled run was not resubmitted alone"; exit 1; }
cmp "$scratch/cancel-sweep/sweep.csv" "$scratch/local-sweep/sweep.csv" || { echo "FAIL: the resumed table differs"; exit 1; }
echo "PASS: one job array of 3 tasks; Slurm ${slurm_ms} ms, local ${local_ms} ms; tables identical; a cancelled task was resubmitted alone"
