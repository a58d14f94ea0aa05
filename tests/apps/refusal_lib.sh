# shellcheck shell=bash
# Shared by the command-line tests (source it after setting `work` and `command_prefix`).
# The caller sets work and command_prefix and reads the refusal_* results:
# shellcheck disable=SC2154,SC2034

fail() { echo "FAIL: $*" >&2; exit 1; }

# run_refusing NAME EXPECTED... -- ARGS: runs "${command_prefix[@]}" ARGS --out $work/out_NAME,
# stdout and stderr into $work/NAME.out and .err, and fails unless stderr holds every EXPECTED
# text (fixed strings). Sets refusal_out (the --out folder), refusal_code (the exit status),
# refusal_seconds (the wall time) and refusal_message (stderr up to the usage text a usage
# error adds), for the caller's own checks.
run_refusing() {
  local name=$1
  shift
  local expected=()
  while [[ $1 != -- ]]; do expected+=("$1"); shift; done
  shift
  refusal_out="$work/out_$name"
  local start
  start=$(date +%s.%N)
  set +e
  "${command_prefix[@]}" "$@" --out "$refusal_out" > "$work/$name.out" 2> "$work/$name.err"
  refusal_code=$?
  set -e
  refusal_seconds=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { print e - s }')
  refusal_message=$(awk 'NF == 0 { exit } { print }' "$work/$name.err")
  local text
  for text in "${expected[@]}"; do
    grep -qF -- "$text" "$work/$name.err" ||
      fail "$name: the message lacks '$text': $refusal_message"
  done
}

# refused_as_usage NAME EXPECTED... -- ARGS: run_refusing, then the command must have exited 64
# (a usage error) without writing results.csv into its --out folder.
refused_as_usage() {
  local name=$1
  run_refusing "$@"
  [[ $refusal_code == 64 ]] || fail "$name: exit $refusal_code, expected 64: $refusal_message"
  [[ ! -e $refusal_out/results.csv ]] || fail "$name: an evaluation ran (results.csv written)"
  echo "$name: $refusal_message"
}
