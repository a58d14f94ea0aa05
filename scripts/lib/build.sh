# shellcheck shell=bash
# Configuring and building a CMake/Ninja tree, shared by the scripts (source it; bash only).
#
#   tactex_configure BUILD_DIR [CMAKE_ARGS...]   configure BUILD_DIR once (nothing if it is)
#   tactex_build BUILD_DIR [TARGET...]           build TARGETs (all when none) with every core
#
# Progress: on a terminal ninja keeps one status line updating in place, with the compiler's
# warnings and errors printed above it in full. Elsewhere (CI, a log file) ninja would print
# one line per compiled file; those are thinned to about one line per tenth of the build, and
# every other line (warnings, errors, the failing command) is kept.

TACTEX_ROOT=${TACTEX_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}

tactex_jobs() {
  nproc 2>/dev/null || echo 2
}

tactex_configure() {
  local build_dir=$1
  shift
  [[ -f $build_dir/build.ninja ]] && return 0
  mkdir -p "$build_dir"
  local log=$build_dir/configure.log
  echo "configuring $build_dir (log: $log)"
  if ! cmake -S "$TACTEX_ROOT" -B "$build_dir" -G Ninja "$@" >"$log" 2>&1; then
    cat "$log" >&2
    # A failed configuration leaves a build.ninja behind only sometimes; the next run retries.
    rm -f "$build_dir/build.ninja"
    echo "cmake could not configure $build_dir (the output above is in $log)" >&2
    return 1
  fi
}

tactex_build() {
  local build_dir=$1
  shift
  local targets=()
  (($#)) && targets=(--target "$@")
  # %f/%t finished/total edges, %p percent, %e seconds elapsed.
  if [[ -t 1 ]]; then
    NINJA_STATUS='[%f/%t %p %es] ' cmake --build "$build_dir" "${targets[@]}" -- -j"$(tactex_jobs)"
  else
    NINJA_STATUS='[%f/%t %p %es] ' cmake --build "$build_dir" "${targets[@]}" \
      -- -j"$(tactex_jobs)" | tactex_thin_progress
  fi
}

# Reads ninja's non-terminal output: status lines pass when the build has moved on by a tenth
# (and the last one), every other line passes unchanged.
tactex_thin_progress() {
  awk '
    /^\[[0-9]+\/[0-9]+ / {
      split(substr($1, 2), count, "/")
      done = count[1] + 0; total = count[2] + 0
      # A rerun of cmake ends one ninja pass and starts another from step 1.
      if (total != last_total || done < last_done) next_tenth = 1
      last_total = total; last_done = done
      if (done == total || done * 10 >= next_tenth * total) {
        print; fflush()
        while (done * 10 >= next_tenth * total) next_tenth++
      }
      next
    }
    { print; fflush() }
    BEGIN { next_tenth = 1 }
  '
}
