#!/usr/bin/env bash
# Installs the Debian packages tactex needs (only the missing ones) and builds the Release tree.
# Usage: scripts/setup.sh [--no-build | --target NAME...]
#   (default) build everything: libraries, the tactex program, tests, benchmarks, examples
#   --target NAME   build NAME and what it needs only (may be repeated; scripts/run.sh: tactex)
#   --no-build      install the packages only
# Silent when everything is present and built; uses sudo only when not root.
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${TACTEX_BUILD_DIR:-$root_dir/build}
# shellcheck source=scripts/lib/build.sh
source "$root_dir/scripts/lib/build.sh"

build=true
targets=()
while (($#)); do
  case $1 in
    --no-build) build=false ;;
    --target) targets+=("$2"); shift ;;
    *) echo "setup.sh: unknown argument '$1' (usage: setup.sh [--no-build | --target NAME...])" >&2
       exit 2 ;;
  esac
  shift
done

# The packages of debian-packages.txt that are not installed, one dpkg-query for all of them
# (a package dpkg does not know at all prints nothing and so counts as missing; on a bare
# system that is every one of them).
missing_packages() {
  local wanted package status
  mapfile -t wanted < <(grep -v -E '^\s*(#|$)' "$root_dir/scripts/debian-packages.txt")
  local -A installed=()
  while read -r package status; do
    [[ $status == ii ]] && installed[$package]=1
  done < <(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "${wanted[@]}" 2>/dev/null || true)
  for package in "${wanted[@]}"; do
    [[ -n ${installed[$package]:-} ]] || echo "$package"
  done
}

install_missing() {
  local missing
  mapfile -t missing < <(missing_packages)
  ((${#missing[@]})) || return 0
  local sudo=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null ||
      { echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  local apt=("${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get)
  # On a terminal dpkg draws a progress bar; in a log apt prints plain lines (-q drops the
  # download meter, which only makes sense on a terminal).
  local style=(-q)
  [[ -t 1 ]] && style=(-o Dpkg::Progress-Fancy=1)
  echo "setup.sh: ${#missing[@]} of the packages tactex needs are missing: ${missing[*]}"
  echo "setup.sh: updating the package lists"
  "${apt[@]}" "${style[@]}" update
  local with_dependencies
  with_dependencies=$("${apt[@]}" install -s --no-install-recommends "${missing[@]}" |
    grep -c '^Inst ' || true)
  echo "setup.sh: installing ${#missing[@]} packages" \
    "(${with_dependencies} in all, with their dependencies)"
  # Unpacking, not downloading, is what takes the time on a bare system (937 packages, 3.6 GB
  # from 0.8 GB of archives fetched in seconds), so dpkg skips the sync after every file. A
  # power cut during the install can then leave a package half written; rerunning apt repairs it.
  "${apt[@]}" "${style[@]}" -o Dpkg::Options::=--force-unsafe-io \
    install -y --no-install-recommends "${missing[@]}"
}

install_missing
if $build; then
  tactex_configure "$build_dir" -DCMAKE_BUILD_TYPE=Release
  tactex_build "$build_dir" "${targets[@]}"
fi
