#!/usr/bin/env bash
# The shipped Slurm scripts on a real single-node Slurm: starts munged, slurmctld and slurmd
# for this host with scripts/slurm/single_node.sh (keys, state, spool and logs in a temporary
# folder; the jobs at autogroup nice 19, like the nice command this is run under), submits a
# small campaign (2 objects x 2 grasps x 2 policies, ideal sensing, test trees) as a 4-task job
# array with its merge job through scripts/slurm/submit_campaign.sh, waits, checks that the
# merged database equals an unsharded run and that the report was written, and stops the
# daemons it started (single_node.sh stop). Without root, or without Debian's slurm-wlm and
# munge, single_node.sh says so and this exits 77 (ctest: skipped).
# Usage: slurm_campaign_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
trees=$here/../evaluation/campaign_trees

skip() { echo "SKIPPED: $*"; exit 77; }
fail() {
  echo "FAIL: $*" >&2
  for log in "$work"/slurm/*.log "$work"/out/logs/*; do
    [[ -f $log ]] && { echo "--- $log" >&2; tail -20 "$log" >&2; }
  done
  exit 1
}

work=$(mktemp -d /tmp/tactex_slurm.XXXXXX)
chmod 755 "$work"
single_node=$source_dir/scripts/slurm/single_node.sh
cleanup() {
  [[ -d $work/slurm ]] && "$single_node" stop "$work/slurm"
  rm -rf "$work"
}
trap cleanup EXIT

# ---- munged, slurmctld and slurmd for this host (it says why when it cannot) ----
if slurm_env=$("$single_node" start "$work/slurm" --nice 19); then
  eval "$slurm_env"
else
  status=$?
  ((status == 77)) && skip "no single-node Slurm here (the reason is above)"
  fail "single_node.sh start exited with $status"
fi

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
