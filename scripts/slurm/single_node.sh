#!/usr/bin/env bash
# A single-node Slurm on this host, for running the shipped Slurm scripts (submit_campaign.sh)
# without a cluster: munged, slurmctld and slurmd with a minimal slurm.conf, everything (munge
# key, state, spool, logs, PID files) inside DIR.
#
#   scripts/slurm/single_node.sh start DIR [--nice N]
#   scripts/slurm/single_node.sh stop DIR
#
# start prints the one line to evaluate before using sbatch/squeue/sinfo:
#   eval "$(scripts/slurm/single_node.sh start /tmp/slurm)"   # export SLURM_CONF=...
# and writes DIR/daemons.pid ("NAME PID" per line), then waits until the node is idle.
# --nice N puts every job step at autogroup nice N. On a kernel with sched_autogroup a
# process's own nice value only ranks it against its autogroup, not against other sessions,
# and slurmstepd starts a session (so an autogroup) of its own for each step: a TaskProlog
# (DIR/task_prolog.sh) writes N into the step's /proc/self/autogroup before its tasks start,
# and slurmd's own autogroup gets N too.
# stop ends exactly the daemons listed in DIR/daemons.pid (TERM, then KILL after 5 s), checking
# that each PID still runs that program, and removes the list; the rest of DIR stays (logs).
#
# Exit status: 0 done, 64 usage, 77 cannot run here (not root, or slurm-wlm / munge missing:
# the reason is printed), 1 a daemon did not come up (its log's end is printed).
set -euo pipefail

usage() {
  echo "usage: single_node.sh start DIR [--nice N] | single_node.sh stop DIR" >&2
  exit 64
}
(($# >= 2)) || usage
action=$1
dir=$2
shift 2
nice_value=
while (($# > 0)); do
  case $1 in
    --nice)
      (($# >= 2)) || usage
      if ! [[ $2 =~ ^-?[0-9]+$ ]] || (($2 < -20 || $2 > 19)); then
        echo "single_node.sh: --nice '$2' is not a nice value (-20..19)" >&2
        exit 64
      fi
      nice_value=$2
      shift 2
      ;;
    *) usage ;;
  esac
done
[[ $action == start || $action == stop ]] || usage
[[ $action == start || -z $nice_value ]] || usage

pid_list=$dir/daemons.pid

# Ends the daemons of DIR/daemons.pid, the last started first. Jobs still queued or running are
# cancelled first (for up to 30 s): a job step whose slurmd and slurmctld are gone would go on
# retrying its completion message instead of ending. A PID whose process is gone, or now runs
# another program (the PID was reused), is left alone.
stop_daemons() {
  [[ -f $pid_list ]] || return 0
  local name pid alive=() jobs
  if [[ -f $dir/slurm.conf ]] && grep -q '^slurmctld ' "$pid_list"; then
    export SLURM_CONF=$dir/slurm.conf
    jobs=$(squeue -h -o %A 2> /dev/null || true)
    if [[ -n $jobs ]]; then
      echo "single_node.sh: cancelling the jobs still in $dir: ${jobs//$'\n'/ }" >&2
      # shellcheck disable=SC2086 # one argument per job ID
      scancel $jobs 2> /dev/null || true
      for _ in $(seq 300); do
        [[ -z $(squeue -h -o %A 2> /dev/null) ]] && break
        sleep 0.1
      done
    fi
  fi
  while read -r name pid; do
    if [[ -n $pid && $(cat "/proc/$pid/comm" 2> /dev/null) == "$name" ]] &&
      kill "$pid" 2> /dev/null; then
      alive+=("$pid")
    fi
  done < <(tac "$pid_list")
  for pid in "${alive[@]}"; do
    for _ in $(seq 50); do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.1
    done
    kill -KILL "$pid" 2> /dev/null || true
  done
  rm -f "$pid_list"
}

if [[ $action == stop ]]; then
  [[ -d $dir ]] || { echo "single_node.sh: no folder $dir" >&2; exit 1; }
  stop_daemons
  exit 0
fi

cannot() {
  echo "single_node.sh: $*" >&2
  exit 77
}
(($(id -u) == 0)) || cannot "starting munged, slurmctld and slurmd needs root (uid $(id -u))"
for program in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$program" > /dev/null ||
    cannot "no $program: install Debian's slurm-wlm and munge (scripts/setup.sh does)"
done

mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
pid_list=$dir/daemons.pid
if [[ -f $pid_list ]]; then
  while read -r name pid; do
    if [[ $(cat "/proc/$pid/comm" 2> /dev/null) == "$name" ]]; then
      echo "single_node.sh: $name (PID $pid) of $dir still runs: stop it first" >&2
      exit 1
    fi
  done < "$pid_list"
  rm -f "$pid_list"
fi
# slurmd runs job steps as the submitting user, who must reach the scripts' logs here.
chmod 755 "$dir"

# Stops what this start has started, shows the end of every log, and fails.
fail() {
  echo "single_node.sh: $*" >&2
  stop_daemons
  local log
  for log in "$dir"/*.log; do
    [[ -f $log ]] && { echo "--- $log" >&2; tail -20 "$log" >&2; }
  done
  exit 1
}

# Records a daemon's PID from its PID file, once it has written it.
record() {
  local name=$1 file=$2
  for _ in $(seq 100); do
    if [[ -s $file ]]; then
      echo "$name $(cat "$file")" >> "$pid_list"
      return
    fi
    sleep 0.1
  done
  fail "$name wrote no PID file $file"
}

# ---- munge: a fresh key and a daemon on a private socket ----
rm -rf "$dir/munge"
mkdir -p "$dir/munge"
chmod 700 "$dir/munge"
dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/munged.log" \
  --seed-file="$dir/munge/munged.seed" ||
  fail "munged did not start"
record munged "$dir/munge/munged.pid"

# ---- slurm: one controller and one node, this host ----
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
rm -f "$dir/slurmctld.pid" "$dir/slurmd.pid"
mkdir -p "$dir/state" "$dir/spool"
task_prolog=
if [[ -n $nice_value ]]; then
  # Runs in the step's autogroup, which the step's tasks share; prints nothing, since Slurm
  # reads a TaskProlog's output as environment changes for the task.
  cat > "$dir/task_prolog.sh" << EOF
#!/bin/sh
echo $nice_value > /proc/self/autogroup
EOF
  chmod 755 "$dir/task_prolog.sh"
  task_prolog="TaskProlog=$dir/task_prolog.sh"
fi
cat > "$dir/slurm.conf" << EOF
ClusterName=tactex
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
$task_prolog
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf
slurmctld -c || fail "slurmctld did not start"
record slurmctld "$dir/slurmctld.pid"
slurmd || fail "slurmd did not start"
record slurmd "$dir/slurmd.pid"
if [[ -n $nice_value ]]; then
  slurmd_pid=$(awk '$1 == "slurmd" { print $2 }' "$pid_list")
  echo "$nice_value" > "/proc/$slurmd_pid/autogroup" ||
    fail "cannot set the autogroup nice of slurmd (PID $slurmd_pid) to $nice_value"
fi
for _ in $(seq 150); do
  state=$(sinfo -h -N -o '%t' 2> /dev/null || true)
  [[ $state == idle* ]] && break
  sleep 0.2
done
[[ ${state:-} == idle* ]] || fail "the node did not come up (state '${state:-none}')"
echo "single_node.sh: Slurm up on $host (port $port; daemons in $pid_list)" >&2
echo "export SLURM_CONF=$dir/slurm.conf"
