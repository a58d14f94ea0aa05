#!/usr/bin/env bash
# End to end through the tools a user runs: canonical objects and holes, a simulated roll,
# reconstruction from the recorded frames, scoring against the hole; then the errors a user
# meets with a bad file. Usage: tools_chain_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }
# Width and height from a PNG's header (IHDR), as "W H".
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'; }

"$tactex" sim objects --out "$work/objects" --count 2 > "$work/objects.json" 2> "$work/objects.err"
[[ ! -s $work/objects.err ]] || fail "sim objects printed to stderr: $(cat "$work/objects.err")"
for f in object_00.stl object_01.stl hole_00.txt hole_01.txt object_00.png tasks.json; do
  [[ -s $work/objects/$f ]] || fail "sim objects did not write $f"
done
head -c 8 "$work/objects/object_00.png" | od -An -c | grep -q 'P   N   G' || fail "object_00.png is not a PNG"
[[ $(png_size "$work/objects/object_00.png") == "800 760" ]] || fail "object_00.png is $(png_size "$work/objects/object_00.png")"
grep -q '"tasks": 2' "$work/objects.json" || fail "sim objects summary: $(cat "$work/objects.json")"

"$tactex" sim roll --object 0 --seconds 2.5 --slip 0.1 --out "$work/roll" > "$work/roll.json"
[[ -s $work/roll/frames.bin ]] || fail "sim roll wrote no frames"
grep -q '"frames": 250' "$work/roll.json" || fail "sim roll summary: $(cat "$work/roll.json")"

"$tactex" reconstruct --frames "$work/roll" --out "$work/belief" > "$work/belief.json"
for f in mean_mesh.ply cloud.ply hyperparameters.json reconstructed_cloud.ply; do
  [[ -s $work/belief/$f ]] || fail "reconstruct did not write $f"
done

"$tactex" score --belief "$work/belief" --hole "$work/objects/hole_00.txt" --samples 8 \
  --tilt-step 18 --axial-step 10 --top 3 > "$work/score.json" 2> "$work/score.err"
[[ ! -s $work/score.err ]] || fail "score printed to stderr: $(cat "$work/score.err")"
[[ $(grep -c '"rank"' "$work/score.json") == 3 ]] || fail "score printed: $(cat "$work/score.json")"
[[ -s $work/belief/score_map.png ]] || fail "score wrote no heat map"
[[ $(png_size "$work/belief/score_map.png") == "1000 1000" ]] || fail "score_map.png is $(png_size "$work/belief/score_map.png")"

# Bad input: the message names the file, the exit code says it was not a usage error.
printf 'tactex-hole 1\n0 0.01\n' > "$work/bad_hole.txt"
set +e
"$tactex" score --belief "$work/belief" --hole "$work/bad_hole.txt" 2> "$work/err.txt"
code=$?
set -e
[[ $code == 3 ]] || fail "a bad hole file exited with $code"
grep -q "bad_hole.txt" "$work/err.txt" || fail "the error does not name the file: $(cat "$work/err.txt")"
grep -q "at least 16" "$work/err.txt" || fail "the error does not say what was expected"

set +e
"$tactex" reconstruct "$work/missing.ply" --out "$work/x" 2> "$work/err.txt"
code=$?
set -e
[[ $code == 3 ]] || fail "a missing cloud exited with $code"
grep -q "missing.ply" "$work/err.txt" || fail "the error does not name the file"
echo "tools chain: ok"
