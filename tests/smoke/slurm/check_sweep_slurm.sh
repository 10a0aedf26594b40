#!/usr/bin/env bash
# ctest sweep_slurm: `inlane sweep --engine slurm` on a real single-node Slurm started
# here (local_cluster.sh), with a failing scenario repaired and rerun with --rerun-failed,
# then the same sweep with --engine local; both must give the same physics
# (compare_sweeps.py).
#   check_sweep_slurm.sh INLANE_EXE SOURCE_DIR WORK_DIR
# Exit 77 (ctest SKIP_RETURN_CODE) when Slurm cannot run here (not root, slurm-wlm or
# munge missing); the cluster is stopped however the test ends.
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: $0 INLANE_EXE SOURCE_DIR WORK_DIR" >&2; exit 2; }
inlane=$1
source_dir=$2
work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
readonly kCollectTimeoutS=600

rm -rf "$work"
mkdir -p "$work"
# A short folder for munge's socket (a Unix socket path has at most 107 bytes).
cluster=$(mktemp -d /tmp/inlane-slurm.XXXXXX)
cleanup() {
  "$here/local_cluster.sh" down "$cluster" || true
  rm -rf "$cluster"
}
trap cleanup EXIT

set +e
conf_line=$("$here/local_cluster.sh" up "$cluster")
up_status=$?
set -e
[ $up_status -eq 0 ] || exit $up_status  # 77: skipped, with local_cluster's reason on stderr
eval "$conf_line"

# Scenarios copied beside one that cannot load (its net is missing): its runs fail on
# Slurm, are repaired, and `--rerun-failed --engine slurm` resubmits only their tasks.
routes="$work/routes"
mkdir -p "$routes"
for file in "$source_dir"/routes/uturn.* "$source_dir"/routes/uturn-stop.*; do
  sed "s#value=\"../nets/#value=\"$source_dir/nets/#" "$file" >"$routes/$(basename "$file")"
done
echo '<configuration><input><net-file value="no-such.net.xml"/></input></configuration>' >"$routes/broken.sumocfg"
sweep_args=(--routes-dir "$routes" --scenarios uturn,uturn-stop,broken --presets comfort
            --controllers planner,sumo --seeds 1-2 --end 10 --no-plots)

job_id() { sed -n "s/.*$1 job \([0-9][0-9]*\).*/\1/p" <<<"$2"; }

# Waits until collect job $1 has run (its log exists and Slurm no longer lists it).
wait_for_collect() {
  local waited=0
  until [ -s "$work/slurm/slurm/collect-$1.out" ] && [ -z "$(squeue -h -j "$1" 2>/dev/null)" ]; do
    if [ $waited -ge $kCollectTimeoutS ]; then
      echo "check_sweep_slurm: collect job $1 not done after ${kCollectTimeoutS} s" >&2
      squeue >&2 || true
      tail -n 5 "$work"/slurm/slurm/*.out >&2 || true
      exit 1
    fi
    sleep 2
    waited=$((waited + 2))
  done
  echo "check_sweep_slurm: collect job $1 done after ${waited} s" >&2
  cat "$work/slurm/slurm/collect-$1.out"
}

# 12 runs in chunks of 5: tasks 0-2, the last one short; at most 2 tasks at once; the
# resource options as a real cluster needs them (sbatch refuses what the node cannot give).
echo "check_sweep_slurm: submitting" >&2
submitted=$("$inlane" sweep "${sweep_args[@]}" --out "$work/slurm" --engine slurm --chunk 5 --max-running 2 \
            --partition debug --time 0:10:00 --mem 500M --cpus-per-task 1)
echo "$submitted"
for directive in '--array=0-2%2' '--partition=debug' '--time=0:10:00' '--mem=500M' '--cpus-per-task=1'; do
  grep -qx -- "#SBATCH $directive" "$work/slurm/sweep.sbatch" ||
    { echo "check_sweep_slurm: sweep.sbatch lacks #SBATCH $directive" >&2; exit 1; }
done
array_id=$(job_id array "$submitted")
collect_id=$(job_id collect "$submitted")
[ -n "$collect_id" ] && [ -n "$array_id" ] || { echo "check_sweep_slurm: no job ids in: $submitted" >&2; exit 1; }
wait_for_collect "$collect_id"
ls "$work"/slurm/slurm/task-"$array_id"_{0,1,2}.out >/dev/null
set +e
status=$("$inlane" sweep --status "$work/slurm")
status_code=$?
set -e
echo "$status"
if [ $status_code -ne 3 ] || ! grep -q '8 complete, 4 failed, 0 started, 0 pending' <<<"$status"; then
  echo "check_sweep_slurm: expected 8 complete and the 4 broken runs failed (exit 3), got exit $status_code" >&2
  exit 1
fi

# Repaired; runs 8-11 are in tasks 1 and 2 only.
cp "$routes/uturn.sumocfg" "$routes/broken.sumocfg"
resubmitted=$("$inlane" sweep --out "$work/slurm" --rerun-failed --engine slurm --chunk 5 --time 0:10:00)
echo "$resubmitted"
grep -q '(2 of 3 tasks' <<<"$resubmitted" || { echo "check_sweep_slurm: --rerun-failed should resubmit 2 of 3 tasks" >&2; exit 1; }
wait_for_collect "$(job_id collect "$resubmitted")"
"$inlane" sweep --status "$work/slurm"

"$inlane" sweep "${sweep_args[@]}" --out "$work/local" --engine local --jobs 2
/usr/bin/python3 "$here/compare_sweeps.py" "$work/slurm" "$work/local"
