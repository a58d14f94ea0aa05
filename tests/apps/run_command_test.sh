#!/usr/bin/env bash
# `tactex run` refuses bad input before anything moves: a missing hole file, a broken mesh, a
# tree naming an unknown policy, a tree that leaves out a port a node requires, a negative
# noise level. Each exits non-zero within 5 s (a mission takes longer than that), writes no
# report, and names the file, the line or the value. Then a mission that scores once writes
# its report folder with the score map of that step.
# Usage: run_command_test.sh TACTEX_BINARY
set -euo pipefail
tactex=$1
trees=$(cd "$(dirname "$0")/../../trees" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command_prefix=("$tactex" run)
# shellcheck source=tests/apps/refusal_lib.sh
source "$(dirname "$0")/refusal_lib.sh"

# refused NAME EXPECTED... -- ARGS: runs `tactex run ARGS`, which must fail quickly, write no
# report.json, and print every EXPECTED text (fixed strings) on stderr.
refused() {
  local name=$1
  run_refusing "$@"
  [[ $refusal_code != 0 ]] || fail "$name: tactex run succeeded"
  ((refusal_code < 128)) ||
    fail "$name: tactex run died with signal $((refusal_code - 128)): $refusal_message"
  awk -v t="$refusal_seconds" 'BEGIN { exit !(t < 5) }' ||
    fail "$name: took $refusal_seconds s, expected < 5"
  [[ ! -e $refusal_out/report.json ]] || fail "$name: a mission ran (report.json written)"
  echo "$name: exit $refusal_code: $refusal_message"
}

"$tactex" sim objects --out "$work/objects" --count 1 > /dev/null
mesh=$work/objects/object_00.stl
hole=$work/objects/hole_00.txt

refused missing_hole "$work/no_such_hole.txt" "cannot open" -- \
  --mesh "$mesh" --hole "$work/no_such_hole.txt" --sim kinematic

# A PLY whose body stops in the middle of the second vertex, and one whose vertices have no y
# and z (both crashed VTK's reader); an STL cut off inside a facet.
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0.01 0\n' \
  > "$work/truncated.ply"
refused truncated_ply "$work/truncated.ply" "element 'vertex' (header line 3, 3 rows): row 2" -- \
  --mesh "$work/truncated.ply" --hole "$hole" --sim kinematic
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n0\n1\n2\n' \
  > "$work/no_y.ply"
refused no_coordinates_ply "$work/no_y.ply" "no scalar property 'y'" -- \
  --mesh "$work/no_y.ply" --hole "$hole" --sim kinematic
printf 'solid broken\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n' > "$work/broken.stl"
refused broken_stl "$work/broken.stl" "line 4" -- \
  --mesh "$work/broken.stl" --hole "$hole" --sim kinematic
# A well-formed mesh that is not a solid (one open triangle).
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0.01 0 0\n0 0.01 0\n3 0 1 2\n' \
  > "$work/open.ply"
refused open_mesh "$work/open.ply" "boundary edge" -- \
  --mesh "$work/open.ply" --hole "$hole" --sim kinematic

# Tree errors: copies of the shipped trees with one edit each, so the includes still resolve.
cp -r "$trees" "$work/trees"
sed 's/policy="ucb"/policy="thompson"/' "$trees/insert_unknown_object.xml" \
  > "$work/trees/unknown_policy.xml"
policy_line=$(grep -n 'policy="thompson"' "$work/trees/unknown_policy.xml" | cut -d: -f1)
refused unknown_policy "unknown_policy.xml:$policy_line" "'thompson'" "ucb" "exploit" "explore" \
  "random" -- "$work/trees/unknown_policy.xml" --sim kinematic

cp -r "$trees" "$work/trees_without_port"
step_tree=$work/trees_without_port/subtrees/exploration_step.xml
sed -i 's/<UpdateBelief points="{points}" /<UpdateBelief /' "$step_tree"
port_line=$(grep -n '<UpdateBelief ' "$step_tree" | cut -d: -f1)
refused missing_port "exploration_step.xml:$port_line" "UpdateBelief" "'points'" -- \
  "$work/trees_without_port/insert_unknown_object.xml" --sim kinematic

refused negative_noise "--noise-depth" "-0.001" ">= 0" -- --noise-depth -0.001 --sim kinematic
refused negative_cloud_noise "--noise-cloud" "-1e-4" -- --noise-cloud -1e-4 --sim ideal

# The report folder of a mission that scores once: one exploration step, no insertion (the
# mission then fails by the truth, and says so with exit code 1).
cat > "$work/trees/explore_once.xml" <<'XML'
<root BTCPP_format="4" main_tree_to_execute="ExploreOnce">
  <include path="subtrees/reorient_to_target.xml"/>
  <include path="subtrees/exploration_step.xml"/>
  <BehaviorTree ID="ExploreOnce">
    <Sequence>
      <Script code="has_section := false"/>
      <Grasp reason="{reason}"/>
      <SubTree ID="ExplorationStep" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
</root>
XML
set +e
"$tactex" run "$work/trees/explore_once.xml" --sim ideal --object 2 --out "$work/once" \
  > "$work/once.out" 2> "$work/once.err"
code=$?
set -e
[[ $code == 1 ]] || fail "explore_once exited with $code: $(cat "$work/once.err")"
grep -q '"steps": 1' "$work/once/report.json" || fail "report.json: $(cat "$work/once/report.json")"
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'; }
for figure in score_map.png reconstruction.png; do
  [[ -s $work/once/$figure ]] || fail "tactex run wrote no $figure"
  head -c 8 "$work/once/$figure" | od -An -c | grep -q 'P   N   G' || fail "$figure is not a PNG"
done
[[ $(png_size "$work/once/score_map.png") == "1000 1000" ]] ||
  fail "score_map.png is $(png_size "$work/once/score_map.png")"
echo "run command: ok"
