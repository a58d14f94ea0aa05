#!/usr/bin/env bash
# Sets up if needed, builds, and runs every test:
#   1. the executive suite once more under AddressSanitizer + UndefinedBehaviorSanitizer,
#   2. the BehaviorTree.CPP reference scenarios, when ../shared/bt-scenarios is present
#      (a developer checkout; a user's clone has no such folder and skips it),
#   3. the whole ctest suite of the Release build (its summary is the last thing printed).
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root_dir/scripts/setup.sh"

asan_dir=${TACTEX_ASAN_BUILD_DIR:-$root_dir/build-asan}
if [[ ! -f $asan_dir/build.ninja ]]; then
  cmake -S "$root_dir" -B "$asan_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTACTEX_SANITIZE=ON -DTACTEX_EXECUTIVE_ONLY=ON -DTACTEX_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$asan_dir" --target tactex_executive_tests -- -j"$(nproc)" |
  { grep -v -E '^\[[0-9]+/[0-9]+\]' || true; }
echo "== executive tests under ASan+UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  "$asan_dir/bin/tactex_executive_tests" --gtest_brief=1

scenarios=$root_dir/../shared/bt-scenarios
if [[ -x $scenarios/compare.sh ]]; then
  echo "== BehaviorTree.CPP reference scenarios"
  "$scenarios/compare.sh" "$root_dir/build/bin/tactex" "$scenarios"
fi

echo "== ctest (Release)"
ctest --test-dir "$root_dir/build" --output-on-failure -j"$(nproc)"
