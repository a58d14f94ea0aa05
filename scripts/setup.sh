#!/usr/bin/env bash
# Installs the Debian packages tactex needs (only the missing ones) and builds the Release tree.
# Usage: scripts/setup.sh [--no-build]
# Idempotent and quiet when everything is present; uses sudo only when not root.
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${TACTEX_BUILD_DIR:-$root_dir/build}

missing_packages() {
  local pkg
  grep -v -E '^\s*(#|$)' "$root_dir/scripts/debian-packages.txt" | while read -r pkg; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
      echo "$pkg"
    fi
  done
}

install_missing() {
  local missing
  missing=$(missing_packages | tr '\n' ' ')
  [[ -z ${missing// /} ]] && return 0
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root or sudo to install: $missing" >&2; exit 1; }
    sudo=(sudo)
  fi
  echo "setup.sh: installing $missing" >&2
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  # shellcheck disable=SC2086
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
}

build_release() {
  if [[ ! -f $build_dir/build.ninja ]]; then
    cmake -S "$root_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  # Ninja's progress lines are dropped; warnings and errors still show, and pipefail keeps
  # the build's exit status.
  cmake --build "$build_dir" -- -j"$(nproc)" | { grep -v -E '^\[[0-9]+/[0-9]+\]' || true; }
}

install_missing
[[ ${1:-} == --no-build ]] || build_release
