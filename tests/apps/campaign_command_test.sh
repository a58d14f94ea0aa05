#!/usr/bin/env bash
# `tactex campaign` as a user runs it: bad input is refused before anything runs; a small
# campaign (2 objects x 2 grasps x 2 policies, ideal sensing, test trees with a budget of 2 and
# no insertion) killed with SIGKILL at a random moment and run again gives the same database as
# an uninterrupted run, and leaves no worker behind; a worker killed in a mission makes that
# mission an error and the campaign goes on; two shards merge into the unsharded database; a
# mismatched merge, a duplicate merge and a changed configuration are refused naming what
# differs; the report writes its Markdown and figures.
# Usage: campaign_command_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$1
here=$(cd "$(dirname "$0")" && pwd)
trees=$here/../evaluation/campaign_trees
work=$(mktemp -d)
background=""
cleanup() {
  if [[ -n $background ]]; then kill -KILL "$background" 2> /dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

campaign=(--trees "bo=$trees/short_ucb.xml,random=$trees/short_random.xml" --objects 0-1
          --grasps 2 --budget 2 --sim ideal)

# The database's contents but the wall times (wall_seconds, stage_wall_seconds) and the runs
# table, one line per row.
dump() { python3 "$(dirname "$0")/campaign_dump.py" "$1/campaign.sqlite"; }
missions() { python3 -c "import sqlite3, sys; print(sqlite3.connect(sys.argv[1]).execute('SELECT COUNT(*) FROM missions').fetchone()[0])" "$1/campaign.sqlite" 2> /dev/null || echo 0; }

# refused NAME EXPECTED -- ARGS: `tactex campaign ARGS` fails within 5 s naming EXPECTED.
refused() {
  local name=$1 expected=$2
  shift 3
  local start code
  start=$(date +%s)
  set +e
  "$tactex" campaign "$@" > "$work/$name.out" 2> "$work/$name.err"
  code=$?
  set -e
  [[ $code != 0 ]] || fail "$name: accepted"
  (( code < 128 )) || fail "$name: died with signal $((code - 128))"
  (( $(date +%s) - start < 5 )) || fail "$name: took more than 5 s"
  grep -qF -- "$expected" "$work/$name.err" || fail "$name: no '$expected' in: $(head -3 "$work/$name.err")"
  echo "$name: exit $code: $(head -1 "$work/$name.err")"
}

refused no_out "--out DIR is required" -- "${campaign[@]}"
refused bad_shard "shard '3/2'" -- "${campaign[@]}" --shard 3/2 --out "$work/x"
refused bad_noise "'2mm' is not a number" -- "${campaign[@]}" --noise-depth 0,2mm --out "$work/x"
refused bad_object "object 15" -- "${campaign[@]}" --objects 14-15 --out "$work/x"
refused bad_grasps "grasps = 0" -- "${campaign[@]}" --grasps 0 --out "$work/x"
refused paper_tree_deployable "--protocol paper" -- --trees "bo=$trees/short_paper.xml" \
  --objects 0 --grasps 1 --out "$work/x"
refused shipped_tree_paper "no TrulyFits node" -- --protocol paper --objects 0 --grasps 1 \
  --trees "bo=$trees/short_ucb.xml" --out "$work/x"
[[ ! -e $work/x/campaign.sqlite ]] || fail "a refused campaign wrote a database"
# TrulyFits reads the truth: only the campaign's paper protocol registers it.
set +e
"$tactex" run "$here/../../trees/paper_protocol/insert_unknown_object.xml" --sim ideal \
  --out "$work/run" > /dev/null 2> "$work/run.err"
code=$?
set -e
[[ $code == 2 ]] && grep -qF "unknown node type 'TrulyFits'" "$work/run.err" ||
  fail "tactex run loaded a paper-protocol tree (exit $code): $(head -2 "$work/run.err")"
echo "tactex run refuses the paper protocol's trees"

# ---- one uninterrupted run ----
whole_start=$(date +%s.%N)
"$tactex" campaign "${campaign[@]}" --jobs 2 --out "$work/whole" 2> "$work/whole.err" ||
  fail "the campaign failed: $(tail -3 "$work/whole.err")"
[[ $(missions "$work/whole") == 8 ]] || fail "the whole run recorded $(missions "$work/whole") missions"
grep -q "8/8 missions" "$work/whole.err" || fail "no progress line: $(cat "$work/whole.err")"
dump "$work/whole" > "$work/whole.dump"
whole_seconds=$(awk -v a="$whole_start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')

# ---- killed at a random moment after its first mission, then run again ----
"$tactex" campaign "${campaign[@]}" --jobs 2 --out "$work/killed" 2> "$work/killed.err" &
background=$!
disown "$background"  # no job notice when it is killed
for _ in $(seq 600); do
  [[ $(missions "$work/killed") -ge 1 ]] && break
  sleep 0.1
done
# A random moment within the first quarter of what a whole run takes here, so the kill lands
# before the last mission however busy the machine is.
sleep "$(awk -v r=$RANDOM -v t="$whole_seconds" 'BEGIN { printf "%.2f", r / 32767 * t / 4 }')"
kill -KILL "$background"
while kill -0 "$background" 2> /dev/null; do sleep 0.05; done
background=""
done_at_kill=$(missions "$work/killed")
echo "killed with $done_at_kill of 8 missions recorded"
(( done_at_kill >= 1 && done_at_kill < 8 )) || fail "the kill came too late ($done_at_kill recorded)"
# Workers get SIGKILL from the kernel when their coordinator dies; on a busy machine they may
# take a moment to go.
for _ in $(seq 100); do
  pgrep -f -- "--out $work/killed" > /dev/null || break
  sleep 0.1
done
if pgrep -f -- "--out $work/killed" > /dev/null; then
  fail "workers outlived their coordinator: $(pgrep -af -- "--out $work/killed")"
fi
"$tactex" campaign "${campaign[@]}" --jobs 2 --out "$work/killed" > "$work/resumed.out" 2>&1 ||
  fail "the resumed campaign failed: $(tail -3 "$work/resumed.out")"
grep -qF "$done_at_kill already recorded" "$work/resumed.out" ||
  fail "the rerun did not skip the recorded missions: $(tail -1 "$work/resumed.out")"
dump "$work/killed" > "$work/killed.dump"
diff "$work/whole.dump" "$work/killed.dump" > /dev/null ||
  fail "killed and resumed differs from one run: $(diff "$work/whole.dump" "$work/killed.dump" | head -5)"
echo "killed and resumed: the same database as one run"

# ---- a worker killed inside a mission ----
"$tactex" campaign "${campaign[@]}" --objects 0 --grasps 1 --jobs 1 --out "$work/worker" \
  > "$work/worker.out" 2>&1 &
background=$!
worker=""
for _ in $(seq 100); do
  worker=$(pgrep -P "$background" || true)
  [[ -n $worker ]] && break
  sleep 0.05
done
[[ -n $worker ]] || fail "no worker process appeared"
sleep 0.5
kill -KILL "$worker"
wait "$background" || fail "the campaign stopped with its worker: $(tail -3 "$work/worker.out")"
background=""
[[ $(missions "$work/worker") == 2 ]] || fail "$(missions "$work/worker") of 2 missions recorded"
python3 - "$work/worker/campaign.sqlite" << 'EOF' || fail "the killed worker's mission is not an error"
import sqlite3, sys
rows = list(sqlite3.connect(sys.argv[1]).execute("SELECT outcome, detail FROM missions"))
errors = [detail for outcome, detail in rows if outcome == "error"]
assert len(errors) == 1 and "signal 9" in errors[0], rows
EOF
echo "a killed worker: its mission recorded as an error, the campaign went on"

# ---- shards and merges ----
for k in 1 2; do
  "$tactex" campaign "${campaign[@]}" --shard "$k/2" --out "$work/shard$k" 2> /dev/null > /dev/null ||
    fail "shard $k/2 failed"
  [[ $(missions "$work/shard$k") == 4 ]] || fail "shard $k/2 recorded $(missions "$work/shard$k")"
done
"$tactex" campaign merge "$work/merged" "$work/shard1" "$work/shard2" > /dev/null
dump "$work/merged" > "$work/merged.dump"
diff "$work/whole.dump" "$work/merged.dump" > /dev/null ||
  fail "the merged shards differ from one run: $(diff "$work/whole.dump" "$work/merged.dump" | head -5)"
echo "two shards merged: the same database as one run"
refused duplicate_merge "is in both" -- merge "$work/dup" "$work/shard1" "$work/whole"
# The same campaign in another mode, each mission halted at once (only its configuration
# matters here).
"$tactex" campaign "${campaign[@]}" --sim kinematic --timeout 0.01 --jobs 2 \
  --out "$work/other" > /dev/null 2>&1 || fail "the kinematic campaign failed"
refused mismatched_merge "field 'sim'" -- merge "$work/mixed" "$work/shard1" "$work/other"
[[ ! -e $work/mixed/campaign.sqlite && ! -e $work/dup/campaign.sqlite ]] ||
  fail "a refused merge wrote a database"
refused changed_configuration "field 'sim'" -- "${campaign[@]}" --sim kinematic --out "$work/whole"
refused changed_tree "field 'tree random'" -- --trees "bo=$trees/short_ucb.xml,random=$trees/short_ucb.xml" \
  --objects 0-1 --grasps 2 --budget 2 --out "$work/whole"

# ---- the report ----
"$tactex" campaign report "$work/whole" > /dev/null
for file in report.md steps_per_policy.png; do
  [[ -s $work/whole/$file ]] || fail "the report has no $file"
done
[[ $(head -c 4 "$work/whole/steps_per_policy.png" | od -An -c | tr -d ' ') == '211PNG' ]] ||
  fail "steps_per_policy.png is not a PNG"
grep -q '^| bo | 4 |' "$work/whole/report.md" || fail "report.md has no row for bo"
grep -q '^| random | 4 |' "$work/whole/report.md" || fail "report.md has no row for random"
echo "PASS"
