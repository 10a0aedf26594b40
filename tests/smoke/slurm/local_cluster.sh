#!/usr/bin/env bash
# A single-node Slurm cluster in a folder, without systemd, for tests and trying sweeps:
#   local_cluster.sh up DIR     starts munged, slurmctld and slurmd (as root), waits until
#                               the node is idle, prints the SLURM_CONF line to export
#   local_cluster.sh down DIR   stops them (by the pids they wrote into DIR)
# Exit 77 when it cannot run here (not root, packages missing, no cgroup file system: in a
# chroot, slurmd 22.05 stops at "Unable to initialize cgroup plugin"), 1 when it fails to
# come up.
# Fixed unusual ports (16817/16818) so it cannot meet a real cluster's daemons; two clusters
# at once on one machine would collide (the ctest that uses it holds a RESOURCE_LOCK).
set -euo pipefail
readonly kSkip=77 kCtldPort=16817 kSlurmdPort=16818 kUpTimeoutS=90

usage() { echo "usage: $0 up|down DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
dir=$2

down() {
  for name in slurmd slurmctld munged; do
    local pidfile="$dir/$name.pid"
    [ -s "$pidfile" ] || continue
    local pid
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

check_can_run() {
  if [ "$(id -u)" -ne 0 ]; then echo "local_cluster: SKIP: needs root (slurmd runs jobs as their user)" >&2; exit $kSkip; fi
  if ! mountpoint -q /sys/fs/cgroup 2>/dev/null; then
    echo "local_cluster: SKIP: no cgroup file system at /sys/fs/cgroup (a chroot?); slurmd cannot start without one" >&2
    exit $kSkip
  fi
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
    if ! command -v "$tool" >/dev/null && [ ! -x "/usr/sbin/$tool" ]; then
      echo "local_cluster: SKIP: $tool not found (Debian packages slurm-wlm and munge, see tools/packages.txt)" >&2
      exit $kSkip
    fi
  done
}

write_conf() {
  local cpus memory_mb
  cpus=$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' | head -1)
  # Without RealMemory a node has 1 MB and any `sbatch --mem` is refused.
  memory_mb=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -1)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=inlane-test
SlurmctldHost=localhost
SlurmctldPort=$kCtldPort
SlurmdPort=$kSlurmdPort
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=localhost NodeHostname=localhost CPUs=${cpus:-1} RealMemory=${memory_mb:-1} State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

start_munge() {
  mkdir -p "$dir/munge"
  chmod 700 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed"
}

up() {
  check_can_run
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  down
  mkdir -p "$dir/state" "$dir/spool"
  write_conf
  start_munge
  export SLURM_CONF="$dir/slurm.conf"
  # -D keeps them in the foreground of their own background jobs; setsid detaches them
  # from the caller's terminal so that they survive the script and are stopped by `down`.
  setsid slurmctld -D -f "$SLURM_CONF" >"$dir/slurmctld.out" 2>&1 </dev/null &
  local ctld=$!
  setsid slurmd -D -N localhost -f "$SLURM_CONF" >"$dir/slurmd.out" 2>&1 </dev/null &
  local slurmd=$!
  local start=$SECONDS
  until timeout 10 sinfo -h -N -o '%t' 2>/dev/null | grep -qx 'idle'; do
    local why=""
    kill -0 $ctld 2>/dev/null || why="slurmctld exited: $(tail -n 1 "$dir/slurmctld.out")"
    kill -0 $slurmd 2>/dev/null || why="slurmd exited: $(tail -n 1 "$dir/slurmd.out")"
    [ $((SECONDS - start)) -lt $kUpTimeoutS ] || why="the node is not idle after ${kUpTimeoutS} s"
    if [ -n "$why" ]; then
      echo "local_cluster: $why (logs in $dir)" >&2
      down
      exit 1
    fi
    sleep 1
  done
  local waited=$((SECONDS - start))
  echo "local_cluster: up after ${waited} s" >&2
  echo "export SLURM_CONF=$SLURM_CONF"
}

case $action in
  up) up ;;
  down) down ;;
  *) usage ;;
esac
