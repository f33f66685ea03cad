#!/usr/bin/env bash
# install_missing_packages.sh PACKAGE...: the Debian packages of the list that are not installed
# (dpkg-query), installed with apt-get (after apt-get update) when run as root; otherwise prints
# the sudo line to run and exits 1. With all of them installed it needs no network.
# Used by setup.sh and by the Gradescope autograder's setup.sh (grader/gradescope/).
set -euo pipefail

command -v dpkg-query >/dev/null || {
  echo "install_missing_packages.sh: dpkg-query not found: these are Debian packages (Debian 12 or a derivative)." >&2
  echo "  Install these by other means, then run: cmake -S . -B build && cmake --build build" >&2
  echo "  $*" >&2
  exit 1
}
missing=()
for package in "$@"; do
  if [[ $(dpkg-query -W -f='${Status}' "$package" 2>/dev/null) != "install ok installed" ]]; then
    missing+=("$package")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "all $# packages are installed"
elif [[ $(id -u) -eq 0 ]]; then
  echo "installing ${missing[*]}"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "these packages are missing: ${missing[*]}" >&2
  echo "Install them with:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  echo "then run this again." >&2
  exit 1
fi
