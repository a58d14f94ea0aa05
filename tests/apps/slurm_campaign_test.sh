#!/usr/bin/env bash
# The shipped Slurm scripts on a real single-node Slurm: starts munged, slurmctld and slurmd
# for this host with a minimal slurm.conf (keys, state, spool and logs in a temporary folder),
# submits a small campaign (2 objects x 2 grasps x 2 policies, ideal sensing, test trees) as a
# 4-task job array with its merge job through scripts/slurm/submit_campaign.sh, waits, checks
# that the merged database equals an unsharded run and that the report was written, and stops
# the daemons it started (by their process IDs). Without root, or without Debian's slurm-wlm
# and munge, it says so and exits 77 (ctest: skipped).
# Usage: slurm_campaign_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
trees=$here/../evaluation/campaign_trees

skip() { echo "SKIPPED: $*"; exit 77; }
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/*.log "$work"/out/logs/*; do
    [[ -f $log ]] && { echo "--- $log" >&2; tail -20 "$log" >&2; }
  done
  exit 1
}

(( $(id -u) == 0 )) || skip "starting munged, slurmctld and slurmd needs root (uid $(id -u))"
for program in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$program" > /dev/null ||
    skip "no $program: install Debian's slurm-wlm and munge (scripts/setup.sh does)"
done

work=$(mktemp -d /tmp/tactex_slurm.XXXXXX)
chmod 755 "$work"
daemons=()
cleanup() {
  local pid
  for pid in "${daemons[@]}"; do
    kill "$pid" 2> /dev/null || true
  done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.1
    done
    kill -KILL "$pid" 2> /dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT

# A daemon's PID from its PID file, once it has written it.
pid_of() {
  for _ in $(seq 100); do
    [[ -s $1 ]] && { cat "$1"; return; }
    sleep 0.1
  done
  fail "no PID file $1"
}

# ---- munge: a fresh key and a daemon on a private socket ----
mkdir -p "$work/munge"
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munged.log" \
  --seed-file="$work/munge/munged.seed" ||
  fail "munged did not start"
daemons+=("$(pid_of "$work/munge/munged.pid")")

# ---- slurm: one controller and one node, this host ----
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" << EOF
ClusterName=tactextest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$work/slurm.conf
slurmctld -c || fail "slurmctld did not start"
daemons+=("$(pid_of "$work/slurmctld.pid")")
slurmd || fail "slurmd did not start"
daemons+=("$(pid_of "$work/slurmd.pid")")
for _ in $(seq 150); do
  state=$(sinfo -h -N -o '%t' 2> /dev/null || true)
  [[ $state == idle* ]] && break
  sleep 0.2
done
[[ ${state:-} == idle* ]] || fail "the node did not come up (state '${state:-none}')"
echo "single-node Slurm up on $host (port $port)"

# ---- the campaign through the shipped scripts ----
campaign=(--trees "bo=$trees/short_ucb.xml,random=$trees/short_random.xml" --objects 0-1
          --grasps 2 --budget 2 --sim ideal)
started=$(date +%s)
ids=$(TACTEX=$tactex "$source_dir/scripts/slurm/submit_campaign.sh" "$work/out" 4 "${campaign[@]}")
echo "submitted: $ids"
merge=${ids##* }
for _ in $(seq 1200); do
  [[ -z $(squeue -h 2> /dev/null) ]] && break
  sleep 0.5
done
[[ -z $(squeue -h) ]] || fail "jobs still queued after 10 minutes: $(squeue)"
merge_state=$(scontrol show job "$merge" 2> /dev/null | grep -o 'JobState=[A-Z]*' || true)
[[ $merge_state == JobState=COMPLETED ]] || fail "the merge job ended in '$merge_state'"
echo "the array and the merge job ran in $(( $(date +%s) - started )) s"

"$tactex" campaign "${campaign[@]}" --jobs 2 --out "$work/unsharded" > /dev/null 2>&1 ||
  fail "the unsharded campaign failed"
dump() { python3 "$(dirname "$0")/campaign_dump.py" "$1/campaign.sqlite"; }
[[ $(dump "$work/out/merged" | grep -c '^missions ') == 8 ]] ||
  fail "the merged database holds $(dump "$work/out/merged" | grep -c '^missions ') missions"
diff <(dump "$work/out/merged") <(dump "$work/unsharded") > /dev/null ||
  fail "merged shards differ from the unsharded run: $(diff <(dump "$work/out/merged") <(dump "$work/unsharded") | head -5)"
shards=$(python3 -c "import sqlite3, sys; print(sorted(r[0] for r in sqlite3.connect(sys.argv[1]).execute('SELECT shard FROM runs')))" "$work/out/merged/campaign.sqlite")
[[ $shards == "['1/4', '2/4', '3/4', '4/4']" ]] || fail "the merged runs are $shards"
[[ -s $work/out/merged/report.md && -s $work/out/merged/steps_per_policy.png ]] ||
  fail "the merge job wrote no report"
echo "PASS: 4 shards on Slurm merged into the unsharded database"
