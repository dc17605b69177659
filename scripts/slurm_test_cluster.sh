#!/usr/bin/env bash
# A single-node SLURM cluster for the tests, all of its state under one folder:
#
#   scripts/slurm_test_cluster.sh start DIR [OWNER_PID]   # prints the SLURM_CONF to export
#   scripts/slurm_test_cluster.sh stop DIR
#
# start runs munged, slurmctld and slurmd (Debian's slurm-wlm and munge) with their own key,
# socket, ports, pid files, logs and spool under DIR, and waits until the node takes jobs. stop
# ends them by the pids in DIR/run (never by name: other clusters may run on the same machine)
# and waits for them to go. With OWNER_PID a watchdog stops the cluster when that process ends,
# so a crashed test leaves no daemons behind. docs/cluster.md describes the configuration.
set -euo pipefail

command_name=${1:-}
dir=${2:-}
owner_pid=${3:-}
if [ -z "$command_name" ] || [ -z "$dir" ]; then
  echo "usage: $0 start|stop DIR [OWNER_PID]" >&2
  exit 2
fi

readonly node_name=twinmix-node
readonly ready_timeout_s=30
readonly stop_timeout_s=15

# A TCP port nobody listens on, from a range away from SLURM's defaults (6817, 6818).
free_port() {
  local port
  for _ in $(seq 1 200); do
    port=$((20000 + RANDOM % 20000))
    if ! ss -Htln "sport = :$port" 2>/dev/null | grep -q .; then
      echo "$port"
      return 0
    fi
  done
  echo "no free port" >&2
  return 1
}

pid_in() {
  local file=$1 pid
  [ -f "$file" ] || return 0
  pid=$(cat "$file")
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && echo "$pid"
  return 0
}

# TERM to every pid given, KILL to those still there after stop_timeout_s.
stop_pids() {
  local pid left
  [ $# -gt 0 ] || return 0
  kill -TERM "$@" 2>/dev/null || true
  for _ in $(seq 1 $((stop_timeout_s * 10))); do
    left=0
    for pid in "$@"; do kill -0 "$pid" 2>/dev/null && left=1; done
    [ "$left" = 0 ] && return 0
    sleep 0.1
  done
  kill -KILL "$@" 2>/dev/null || true
}

# The jobs first: their slurmstepd processes outlive slurmd, so a job left running would go on
# after the cluster has stopped.
cancel_jobs() {
  local conf="$dir/etc/slurm.conf"
  [ -n "$(pid_in "$dir/run/slurmctld.pid")" ] || return 0
  SLURM_CONF=$conf scancel --user="$(id -un)" 2>/dev/null || return 0
  for _ in $(seq 1 $((stop_timeout_s * 10))); do
    [ -z "$(SLURM_CONF=$conf squeue -h -t running,completing,suspended -o %i 2>/dev/null)" ] && return 0
    sleep 0.1
  done
}

stop_cluster() {
  cancel_jobs
  # All at once: each daemon takes about 2 s to go, and none needs another to do so (slurmd ends
  # the job steps it runs by itself).
  # shellcheck disable=SC2046
  stop_pids $(pid_in "$dir/run/slurmd.pid") $(pid_in "$dir/run/slurmctld.pid") \
    $(pid_in "$dir/run/munged.pid") $(pid_in "$dir/run/watchdog.pid")
}

write_config() {
  local controller_port=$1 node_port=$2 memory_mb
  # Leave the machine half of its memory; jobs ask for memory, so the node must offer some.
  memory_mb=$(awk '/^MemTotal:/ {print int($2 / 1024 / 2)}' /proc/meminfo)
  cat >"$dir/etc/slurm.conf" <<EOF
# Written by scripts/slurm_test_cluster.sh: one node, everything under $dir.
ClusterName=twinmix-test
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.log
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
MpiDefault=none
ReturnToService=2
# Short waits, so that cancellations and the tests' clusters end quickly.
KillWait=5
MessageTimeout=10
MinJobAge=300
NodeName=$node_name NodeHostname=$(hostname -s) NodeAddr=127.0.0.1 CPUs=2 RealMemory=$memory_mb State=UNKNOWN
PartitionName=debug Nodes=$node_name Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$dir/munge/munge.key"
  munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munge.seed" --force
}

wait_until_idle_node() {
  for _ in $(seq 1 $((ready_timeout_s * 10))); do
    if SLURM_CONF="$dir/etc/slurm.conf" sinfo -h -n "$node_name" -o %T 2>/dev/null |
      grep -qx idle; then
      return 0
    fi
    sleep 0.1
  done
  echo "slurm_test_cluster: the node did not become idle in ${ready_timeout_s} s; logs in $dir/log" >&2
  return 1
}

start_watchdog() {
  (
    trap '' HUP
    while kill -0 "$owner_pid" 2>/dev/null; do sleep 1; done
    rm -f "$dir/run/watchdog.pid"
    "$0" stop "$dir" >/dev/null 2>&1
  ) </dev/null >/dev/null 2>&1 &
  echo $! >"$dir/run/watchdog.pid"
}

case "$command_name" in
  start)
    for program in munged slurmctld slurmd sinfo; do
      command -v "$program" >/dev/null || { echo "slurm_test_cluster: $program is missing" >&2; exit 3; }
    done
    mkdir -p "$dir"/{etc,state,spool,run,log,munge}
    chmod 0700 "$dir/munge"
    write_config "$(free_port)" "$(free_port)"
    trap 'stop_cluster' ERR
    start_munge
    slurmctld -f "$dir/etc/slurm.conf" -c
    slurmd -f "$dir/etc/slurm.conf" -N "$node_name"
    wait_until_idle_node
    trap - ERR
    [ -n "$owner_pid" ] && start_watchdog
    echo "$dir/etc/slurm.conf"
    ;;
  stop)
    stop_cluster
    ;;
  *)
    echo "usage: $0 start|stop DIR [OWNER_PID]" >&2
    exit 2
    ;;
esac
