#!/usr/bin/env bash
# `tactex evaluate reconstruction` refuses bad arguments before anything rolls, naming the value
# and what was expected (exit 64, the usage error's code); then a one-object, one-grasp run
# writes its files, a progress line per pair on stderr and a summary line on stdout, and takes
# a world setting by its parameter name. `sim roll --grasp` takes the same grid.
# Usage: evaluate_command_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command_prefix=("$tactex" evaluate reconstruction)
# shellcheck source=tests/apps/refusal_lib.sh
source "$(dirname "$0")/refusal_lib.sh"

refused_as_usage object_out_of_range "--objects '0-20'" "object 20 out of range" "0..14" -- --objects 0-20
refused_as_usage object_not_a_number "--objects 'two'" "'two' is not a number" -- --objects two
refused_as_usage objects_backwards "range 5-3 runs backwards" -- --objects 5-3
refused_as_usage no_grasps "--grasps 0" "expected 1..72" -- --grasps 0
refused_as_usage too_many_grasps "--grasps 73" "expected 1..72" -- --grasps 73
refused_as_usage grasps_not_a_count "--grasps expects a non-negative integer, got 'some'" -- --grasps some
refused_as_usage unknown_world "world 'mujoco'" "expected kinematic or simbody" -- --world mujoco
refused_as_usage negative_seconds "--seconds -1" "expected a positive number" -- --seconds -1
refused_as_usage slip_out_of_range "--slip-fraction" "WorldConfig.slip.fraction = 1.5" "expected in [0, 1]" -- \
  --slip-fraction 1.5
refused_as_usage noise_not_a_number "--encoder-noise-sigma" "expected a number" -- --encoder-noise-sigma lots
refused_as_usage unknown_flag "unknown option --slip" -- --slip 0.1
refused_as_usage unknown_mismatch "--mismatch" "known: none, realistic" -- --mismatch strong
refused_as_usage simbody_mismatch "the Simbody world" -- --world simbody --mismatch realistic
refused_as_usage no_sub_command_argument "unexpected argument extra" -- extra
set +e
"$tactex" evaluate reconstruction --objects 0 > /dev/null 2> "$work/no_out.err"
code=$?
"$tactex" evaluate campaign --out "$work/x" > /dev/null 2> "$work/sub.err"
sub_code=$?
set -e
[[ $code == 64 ]] && grep -qF -- "--out is required" "$work/no_out.err" || fail "no --out: exit $code"
[[ $sub_code == 64 ]] && grep -qF "unknown sub-command 'campaign', expected reconstruction" \
  "$work/sub.err" || fail "unknown sub-command: exit $sub_code: $(cat "$work/sub.err")"

# One pair: object 2 from the grid's first grasp, a short roll with slip set by its name.
out=$work/one
"$tactex" evaluate reconstruction --objects 2 --grasps 1 --seconds 2.5 --slip-fraction 0.05 \
  --figures 1 --out "$out" > "$work/one.out" 2> "$work/one.err"
for f in results.csv closures.csv summary.json; do
  [[ -s $out/$f ]] || fail "the run did not write $f"
done
[[ $(wc -l < "$out/results.csv") == 2 ]] || fail "results.csv: $(cat "$out/results.csv")"
head -1 "$out/results.csv" | grep -q '^object,grasp,grasp_polar_deg,grasp_azimuth_deg,world,points,median_mm,p90_mm,beyond_3mm_share,drift_deg,closures,false_closures,holds,seconds,true_turn_deg,coverage,error$' ||
  fail "results.csv header: $(head -1 "$out/results.csv")"
# object 2, grasp 0 (polar 15, azimuth 0), kinematic, a cloud with numbers in every column and no error.
sed -n 2p "$out/results.csv" | grep -Eq '^2,0,15\.0,0\.0,kinematic,[1-9][0-9]*,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9]+,[0-9]+,[01],[0-9.]+,[0-9.]+,[0-9.]+,""$' ||
  fail "results.csv row: $(sed -n 2p "$out/results.csv")"
[[ $(grep -c '^\[1/1\] object 2 grasp 0 ' "$work/one.err") == 1 ]] ||
  fail "progress on stderr: $(cat "$work/one.err")"
grep -q '"pairs": 1' "$work/one.out" || fail "summary line: $(cat "$work/one.out")"
grep -q '"--slip-fraction": "0.05"' "$out/summary.json" || fail "summary.json lacks the slip setting"
grep -q '"holding_share"' "$out/summary.json" || fail "summary.json lacks holding_share"
png=$(ls "$out"/worst_01_object_02_grasp_00.png) || fail "no figure of the worst pair"
head -c 8 "$png" | od -An -c | grep -q 'P   N   G' || fail "$png is not a PNG"

# sim roll takes the same grid, and refuses an index beyond it.
"$tactex" sim roll --object 2 --grasp 0 --seconds 0.5 --out "$work/roll" > /dev/null
[[ -s $work/roll/frames.bin ]] || fail "sim roll --grasp wrote no frames"
set +e
"$tactex" sim roll --object 2 --grasp 72 --seconds 0.5 --out "$work/roll72" > /dev/null 2> "$work/roll72.err"
code=$?
set -e
[[ $code == 64 ]] && grep -qF -- "--grasp expects 0..71, got 72" "$work/roll72.err" ||
  fail "sim roll --grasp 72: exit $code: $(cat "$work/roll72.err")"
echo "evaluate command: ok"
