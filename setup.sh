#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the course's pictures and grades:
#   ./setup.sh            installs what is missing, builds into build/, renders every assignment
#                         with the reference solution into out/, and grades the bundled sample
#                         submissions (grader/samples/) into out/grades/, printing the score tables
#   ./setup.sh --no-demo  the same without the rendering and grading (CI)
# As root it installs the missing Debian packages itself; otherwise it prints the sudo line to run.
set -Eeuo pipefail

demo=1
for arg in "$@"; do
  case "$arg" in
    --no-demo) demo=0 ;;
    -h | --help)
      sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *)
      echo "setup.sh: unknown argument '$arg' (try --help)" >&2
      exit 2
      ;;
  esac
done

cd "$(dirname "${BASH_SOURCE[0]}")"
step="starting"
trap 'echo "setup.sh: FAILED while ${step} (exit status $?)" >&2' ERR
begin() {
  step=$1
  echo "==> $1"
}

# The compiler and build tools, the libraries the kit is built on, and what the tests use (a real
# window under Xvfb driven by xdotool, screenshots and image comparison with ImageMagick, xwininfo
# from x11-utils, bubblewrap for the grader's sandbox, unzip for .zip submissions and zip for their
# tests, and Mesa's llvmpipe through EGL and OpenGL ES as the robustness suite's independent
# rasterizer and the benchmark's comparison).
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libopencv-dev catch2 libfmt-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev zlib1g-dev
  xvfb xauth xdotool imagemagick x11-utils bubblewrap unzip zip
  libegl-mesa0 libgl1-mesa-dri libegl-dev libgles-dev
)

begin "checking the Debian packages"
bash ./install_missing_packages.sh "${packages[@]}"

jobs=$(nproc 2>/dev/null || echo 2)
begin "configuring build/ (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
begin "building with $jobs jobs (cmake --build build -j$jobs)"
cmake --build build -j"$jobs"

if [[ ! -d reference ]]; then
  # The student kit (grader export-kit): no reference to render with, no samples to grade.
  echo "built: the apps and the grader are in $(pwd)/build/bin; build/bin/grader selftest a0 runs A0's public tests on your files"
  exit 0
fi
if [[ $demo -eq 0 ]]; then
  echo "built: the apps are in $(pwd)/build/bin; run ./run_tests.sh to test everything"
  exit 0
fi

begin "rendering every assignment with the reference solution into out/"
mkdir -p out
export RST_HEADLESS=1
written=()
# render <app> <image> [args...]
render() {
  local app=$1 image=$2
  shift 2
  if [[ ! -x build/bin/$app ]]; then
    echo "note: build/bin/$app does not exist yet; skipped out/$image"
    return 0
  fi
  step="rendering out/$image with build/bin/$app $*"
  build/bin/"$app" "$@" "out/$image" >/dev/null
  written+=("$(pwd)/out/$image   ($app${*:+ $*})")
}
render a0_reference a0.png
render a1_reference a1_r20.png -r 20
render a2_reference a2.png
render a2_reference a2_msaa.png --msaa

echo
echo "The reference solution's pictures:"
for line in "${written[@]}"; do echo "  $line"; done

# The instructor's main job: grade the bundled sample submissions (grader/samples/<a>/: one
# correct, one per classic mistake) against the hidden tests, resumably, and print the scores.
for assignment in a0 a1 a2 a3; do
  begin "grading the sample submissions of $assignment (build/bin/grader batch $assignment grader/samples/$assignment --out out/grades/$assignment)"
  build/bin/grader batch "$assignment" "grader/samples/$assignment" --out "out/grades/$assignment" --jobs "$jobs"
done

echo
echo "Done. Each sample's results.json (Gradescope's format) and report.html are in out/grades/<a>/<sample>/,"
echo "the gradebooks in out/grades/<a>/gradebook.csv."
echo "Next: ./run_tests.sh runs every test; build/bin/a1 opens the A1 window (a / d rotate, Esc quits);"
echo "build/bin/grader selftest a2 runs A2's public tests on the student's files in assignments/a2/."
