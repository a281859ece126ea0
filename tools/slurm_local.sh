#!/usr/bin/env bash
# A one-node Slurm on this machine, for trying `haif sweep run --executor slurm` and for the
# real-Slurm test: installs slurm-wlm and munge from Debian if missing, and starts munged (when
# none answers), slurmctld and slurmd with every state, spool, pid and log file in DIR and ports
# of their own (16817/16818), so an existing Slurm is left alone. Needs root.
#   tools/slurm_local.sh start DIR   # then: export SLURM_CONF=DIR/slurm.conf
#   tools/slurm_local.sh stop DIR    # stops what `start` started, by the pids in DIR/started.pids
# Facts behind the setup: shared/docs/SLURM.md.
set -euo pipefail
action="${1:-}"
dir="${2:-}"
[[ ( "$action" == start || "$action" == stop ) && -n "$dir" ]] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
pids="$dir/started.pids"

if [[ "$action" == stop ]]; then
  [[ -f "$pids" ]] || exit 0
  mapfile -t started <"$pids"
  for pid in "${started[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${started[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  rm -f "$pids"
  exit 0
fi

[[ $(id -u) -eq 0 ]] || { echo "slurm_local: error: must be root to install and start munged, slurmctld and slurmd" >&2; exit 1; }
missing=()
for package in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]} > 0)); then
  echo "slurm_local: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null 2>&1 ||
    { apt-get update -qq >/dev/null 2>&1 || true; apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; }
fi

mkdir -p "$dir"/{state,spool,log}
dir="$(cd "$dir" && pwd)"
pids="$dir/started.pids"
: >"$pids"
record() { echo "$1" >>"$pids"; }
wait_for_file() { for _ in $(seq 100); do [[ -s "$1" ]] && return 0; sleep 0.1; done; return 1; }

# munged runs as the munge user and refuses folders it does not own.
if ! (munge -n | unmunge) >/dev/null 2>&1; then
  mkdir -p /run/munge /var/log/munge /var/lib/munge /etc/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge /etc/munge
  chmod 0755 /run/munge
  [[ -f /etc/munge/munge.key ]] || runuser -u munge -- mungekey --create >/dev/null
  rm -f /run/munge/munged.pid
  runuser -u munge -- munged
  wait_for_file /run/munge/munged.pid || { echo "slurm_local: error: munged did not start" >&2; exit 1; }
  record "$(cat /run/munge/munged.pid)"
  (munge -n | unmunge) >/dev/null || { echo "slurm_local: error: munged does not answer" >&2; exit 1; }
fi

host=$(hostname -s)
conf="$dir/slurm.conf"
cat >"$conf" <<CONF
ClusterName=haiflocal
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
MpiDefault=none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=haif Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
rm -f "$dir/slurmctld.pid" "$dir/slurmd.pid"
slurmctld -f "$conf"
wait_for_file "$dir/slurmctld.pid" || { echo "slurm_local: error: slurmctld did not start ($dir/log/slurmctld.log)" >&2; exit 1; }
record "$(cat "$dir/slurmctld.pid")"
slurmd -f "$conf"
wait_for_file "$dir/slurmd.pid" || { echo "slurm_local: error: slurmd did not start ($dir/log/slurmd.log)" >&2; exit 1; }
record "$(cat "$dir/slurmd.pid")"
for _ in $(seq 300); do
  sinfo -h -o '%T' 2>/dev/null | grep -q idle && break
  sleep 0.1
done
sinfo -h -o '%T' | grep -q idle || { echo "slurm_local: error: the node never became idle ($dir/log/)" >&2; exit 1; }
echo "slurm_local: one-node Slurm up; export SLURM_CONF=$conf" >&2
