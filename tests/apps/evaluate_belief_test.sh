#!/usr/bin/env bash
# `tactex evaluate belief` refuses bad arguments before anything is fitted, naming the value and
# what was expected (exit 64); then a one-task, one-count run writes a row per task and count,
# a progress line on stderr and the summary, and takes a belief option by its parameter name.
# Usage: evaluate_belief_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command_prefix=("$tactex" evaluate belief)
# shellcheck source=tests/apps/refusal_lib.sh
source "$(dirname "$0")/refusal_lib.sh"

refused_as_usage too_few_points "--points: 5, expected >= 8" -- --points 5
refused_as_usage points_not_a_list "--points '150,,600'" "is not a count" -- --points 150,,600
refused_as_usage unknown_source "calibration points 'inside'" "expected surface or outline" -- --from inside
refused_as_usage unknown_kernel "--kernel" "ShapeBeliefOptions.kernel = 'rbf'" "matern32" -- --kernel rbf
refused_as_usage known_without_noise "expected a positive noise or floor" -- --noise known \
  --noise-floor-sd 0
refused_as_usage few_directions "--directions 10" "expected 100..1000000" -- --directions 10
refused_as_usage bad_fit_option "--fit-restarts" "GpFitOptions.restarts = -1" -- --fit-restarts -1
set +e
"$tactex" evaluate belief --seeds 1000 > /dev/null 2> "$work/no_out.err"
code=$?
set -e
[[ $code == 64 ]] && grep -qF -- "--out is required" "$work/no_out.err" || fail "no --out: exit $code"

# One held-out task, 60 outline points, the paper's kernel by name.
out=$work/one
"$tactex" evaluate belief --seeds 1000 --points 60 --from outline --directions 500 \
  --kernel squared_exponential --out "$out" > "$work/one.out" 2> "$work/one.err"
for f in results.csv summary.json; do
  [[ -s $out/$f ]] || fail "the run did not write $f"
done
[[ $(wc -l < "$out/results.csv") == 2 ]] || fail "results.csv: $(cat "$out/results.csv")"
head -1 "$out/results.csv" | grep -q '^task_seed,points,directions,missed,coverage,coverage_noisy,median_error_mm,p90_error_mm,max_error_mm,p90_overshoot_mm,median_sd_mm,p90_sd_mm,confidently_wrong,length_scale,signal_sd_mm,noise_sd_mm,mean_mm,fit_seconds,best_true_error_mm,best_fit_probability,error$' ||
  fail "results.csv header: $(head -1 "$out/results.csv")"
sed -n 2p "$out/results.csv" | grep -Eq '^1000,60,500,0,(0|1)\.[0-9]{4},(0|1)\.[0-9]{4},[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,,,""$' ||
  fail "results.csv row: $(sed -n 2p "$out/results.csv")"
[[ $(grep -c '^\[1/1\] task 1000, 60 points: calibration ' "$work/one.err") == 1 ]] ||
  fail "progress on stderr: $(cat "$work/one.err")"
grep -q '"kernel": "squared_exponential"' "$out/summary.json" ||
  fail "summary.json lacks the kernel: $(cat "$out/summary.json")"
grep -q '"from": "outline"' "$out/summary.json" || fail "summary.json lacks the point source"
grep -q '"coverage_mean"' "$work/one.out" || fail "summary line: $(cat "$work/one.out")"
echo "one task: $(sed -n 2p "$out/results.csv")"

# Scored: the best orientation of a belief fitted to 300 surface points, judged by the truth.
out=$work/scored
"$tactex" evaluate belief --seeds 1001 --points 300 --directions 500 --score --out "$out" \
  > "$work/scored.out" 2> "$work/scored.err"
row=$(sed -n 2p "$out/results.csv")
[[ $row =~ ,([0-9]+\.[0-9]{3}),([01]\.[0-9]{3}),\"\"$ ]] || fail "scored row: $row"
error_mm=${BASH_REMATCH[1]}
grep -q "best orientation misses by " "$work/scored.err" || fail "scored progress: $(cat "$work/scored.err")"
# The summary counts the task as truly fitting exactly when its best misses by less than 2 mm.
expected=$(awk -v e="$error_mm" 'BEGIN { print (e < 2.0) ? 1 : 0 }')
grep -q "\"best_orientation_truly_fits\":$expected" "$work/scored.out" ||
  fail "summary's count for a best missing by $error_mm mm: $(cat "$work/scored.out")"
echo "scored: $row"
