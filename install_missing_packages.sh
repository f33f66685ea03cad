#!/usr/bin/env bash
# install_missing_packages.sh GROUP...: the Debian packages of the named groups that are not
# installed (dpkg-query), installed with apt-get (after apt-get update) when run as root; otherwise
# prints the sudo line to run and exits 1. With all of them installed it needs no network.
#   build  what building the apps and the grader, and grading, need (setup.sh; the student kit;
#          the Gradescope autograder's setup.sh, grader/gradescope/)
#   tests  what the repository's tests use besides (setup.sh, where tests/ exists)
set -euo pipefail

# The compiler and build tools (ccache makes a rebuild after a fresh clone take seconds), the
# libraries the kit is built on, bubblewrap for the grader's sandbox and unzip for .zip submissions.
build=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libopencv-dev catch2 libfmt-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev zlib1g-dev
  bubblewrap unzip
)
# A real window under Xvfb driven by xdotool, screenshots and image comparison with ImageMagick,
# xwininfo from x11-utils, zip for the tests' submissions, and Mesa's llvmpipe through EGL and
# OpenGL ES as the robustness suite's independent rasterizer and the benchmark's comparison.
tests=(
  xvfb xauth xdotool imagemagick x11-utils zip
  libegl-mesa0 libgl1-mesa-dri libegl-dev libgles-dev
)

wanted=()
for group in "$@"; do
  case $group in
    build) wanted+=("${build[@]}") ;;
    tests) wanted+=("${tests[@]}") ;;
    *)
      echo "install_missing_packages.sh: unknown group '$group' (build, tests)" >&2
      exit 2
      ;;
  esac
done
[[ ${#wanted[@]} -gt 0 ]] || { echo "usage: install_missing_packages.sh build [tests]" >&2; exit 2; }

command -v dpkg-query >/dev/null || {
  echo "install_missing_packages.sh: dpkg-query not found: these are Debian packages (Debian 12 or a derivative)." >&2
  echo "  Install these by other means, then run: cmake -S . -B build && cmake --build build" >&2
  echo "  ${wanted[*]}" >&2
  exit 1
}
missing=()
for package in "${wanted[@]}"; do
  if [[ $(dpkg-query -W -f='${Status}' "$package" 2>/dev/null) != "install ok installed" ]]; then
    missing+=("$package")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "all ${#wanted[@]} packages are installed"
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
