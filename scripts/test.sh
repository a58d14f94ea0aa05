#!/usr/bin/env bash
# Sets up if needed, builds, and runs the tests.
#   scripts/test.sh               the Release ctest suite without its long tier (below), after
#                                 the BehaviorTree.CPP reference scenarios when
#                                 ../shared/bt-scenarios is present (a developer checkout; a
#                                 user's clone skips them): the loop to run after every change
#   scripts/test.sh --all         the whole Release ctest suite, the long tier included
#   scripts/test.sh --sanitizers  first the executive, geometry, robot, sim, estimation and control
#                                 suites once more under AddressSanitizer + UndefinedBehaviorSanitizer
#                                 (build-asan/: RelWithDebInfo, no benchmarks, no precompiled
#                                 headers), leaving out the few tests listed below, then the
#                                 whole Release suite as --all; CI runs this
# The ctest summary is the last thing printed either way.
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
sanitizers=false
long_tier=false
case ${1:-} in
  "") ;;
  --all) long_tier=true ;;
  --sanitizers) sanitizers=true; long_tier=true ;;
  *) echo "test.sh: unknown argument '$1' (usage: test.sh [--all | --sanitizers])" >&2; exit 2 ;;
esac
# The long tier: whole missions and campaigns over the simulated grasper and the 45-pair
# reconstruction sweep, each 20-40 s, about half of the suite's CPU time; every other test
# checks the parts they join. CI runs them (--sanitizers); the README lists them.
long_tests='^(MissionEndToEnd|CanonicalObjects/KinematicMission|KinematicGrasps)\.|'\
'^CampaignRun\.ResumedAndMergedRunsGiveTheDatabaseOfOneRun$|^apps\.(campaign_command|slurm_campaign)$'

"$root_dir/scripts/setup.sh"

run_sanitized_suites() {
  local asan_dir=${TACTEX_ASAN_BUILD_DIR:-$root_dir/build-asan}
  # Each file compiles alone here (no precompiled headers), which also checks its includes.
  # A build-asan/ configured by an earlier version of this script holds the executive only, or
  # uses precompiled headers: configure it anew.
  if [[ ! -f $asan_dir/build.ninja ]] ||
    grep -q '^TACTEX_EXECUTIVE_ONLY:BOOL=ON' "$asan_dir/CMakeCache.txt" ||
    ! grep -q '^CMAKE_DISABLE_PRECOMPILE_HEADERS:BOOL=ON' "$asan_dir/CMakeCache.txt"; then
    cmake -S "$root_dir" -B "$asan_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DTACTEX_SANITIZE=ON -DTACTEX_EXECUTIVE_ONLY=OFF -DTACTEX_BUILD_BENCHMARKS=OFF \
      -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON >/dev/null
  fi

  # The suites run under the sanitizers (tests/CMakeLists.txt: tactex_<suite>_tests), and what
  # each leaves out: tests that run a path the kept ones cover, again on many objects, and take
  # 20 s to 2 minutes each under ASan on the 2-core CI machine (the README lists them).
  #   sim: the one-orientation-family check of canonical tasks 1-14 (task 0 stays)
  #   reconstruction: the loop-closure scan of canonical objects 1 and 2 (object 0 stays)
  #   control: the press-per-target motion and the press on every canonical object
  #            (ReorientationMotionKinematic and SurfacePressKinematic keep their other tests)
  local sanitized_suites=(executive geometry robot sim simbody reconstruction belief scoring control)
  family=Evaluation/CanonicalTask.HoleAdmitsExactlyOneOrientationFamily
  declare -A asan_left_out=(
    [sim]="$family/1*:$family/2:$family/3:$family/4:$family/5:$family/6:$family/7:$family/8:$family/9"
    [reconstruction]="CanonicalObjects/KinematicSections.*/1:CanonicalObjects/KinematicSections.*/2"
    [control]="ReorientationMotionKinematic.CanonicalObjectsReachRandomTargetsWithOnePressEach:\
SurfacePressKinematic.EveryPressOnACanonicalObjectEndsWithThePitchChanged"
  )
  asan_targets=()
  for suite in "${sanitized_suites[@]}"; do
    asan_targets+=("tactex_${suite}_tests")
  done
  echo "== building the sanitizer suites in $asan_dir"
  # shellcheck source=scripts/lib/build.sh
  source "$root_dir/scripts/lib/build.sh"
  tactex_build "$asan_dir" "${asan_targets[@]}"
  for suite in "${sanitized_suites[@]}"; do
    echo "== $suite tests under ASan+UBSan"
    filter=()
    if [[ -n ${asan_left_out[$suite]:-} ]]; then
      filter=("--gtest_filter=-${asan_left_out[$suite]}")
    fi
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$asan_dir/bin/tactex_${suite}_tests" --gtest_brief=1 "${filter[@]}"
  done
}
$sanitizers && run_sanitized_suites

scenarios=$root_dir/../shared/bt-scenarios
if [[ -x $scenarios/compare.sh ]]; then
  echo "== BehaviorTree.CPP reference scenarios"
  "$scenarios/compare.sh" "$root_dir/build/bin/tactex" "$scenarios"
fi

if $long_tier; then
  echo "== ctest (Release), the long tier included"
  ctest --test-dir "$root_dir/build" --output-on-failure -j"$(nproc)"
else
  echo "== ctest (Release) without the long tier (scripts/test.sh --all runs it too)"
  ctest --test-dir "$root_dir/build" --output-on-failure -j"$(nproc)" -E "$long_tests"
fi
