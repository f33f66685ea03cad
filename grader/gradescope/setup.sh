#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image; the zip that
# `grader package gradescope <a>` wrote is unpacked in /autograder/source. It
#   1. installs the Debian packages that building and running the grader need (only the missing
#      ones: with all of them installed it needs no network);
#   2. builds the grader (and the framework it links) in Release into /autograder/build;
#   3. builds the reference's side of the assignment: its objects, its driver and its expected
#      outputs for every test and mistake model (`grader reference <a>`), so that grading one
#      submission only compiles, links and runs the student's files;
#   4. closes to every user but root the sources (reference/, the hidden tests) and, in the build,
#      the reference's driver and outputs. The sandbox reads the headers and objects it links.
# $AUTOGRADER_ROOT (default /autograder) stands in for /autograder, to run it elsewhere.
set -Eeuo pipefail

root=${AUTOGRADER_ROOT:-/autograder}
source=$root/source
build=$root/build
assignment=$(<"$source/assignment")
jobs=$(nproc 2>/dev/null || echo 2)
step="starting"
trap 'echo "setup.sh: FAILED while ${step} (exit status $?)" >&2' ERR
begin() {
  step=$1
  echo "==> $1"
}

# The compiler and CMake, the libraries the build finds (the top CMakeLists.txt also finds
# Catch2), bubblewrap for the grader's sandbox and unzip for submitted .zip files. The repository's
# own setup.sh lists these and what its tests use besides.
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libopencv-dev catch2 libfmt-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev zlib1g-dev
  bubblewrap unzip
)
begin "checking the Debian packages"
bash "$source/kit/install_missing_packages.sh" "${packages[@]}"

begin "configuring $build (Release)"
cmake -S "$source/kit" -B "$build" -DCMAKE_BUILD_TYPE=Release
begin "building the grader with $jobs jobs"
cmake --build "$build" --target grader -j"$jobs"
begin "building the reference's side of $assignment"
"$build/bin/grader" reference "$assignment" --jobs "$jobs"

begin "closing the sources and the reference's outputs to student code"
if [[ $(id -u) -eq 0 ]]; then
  # The sandbox hands writable folders to the user it runs as; take back what it wrote.
  chown -R root:root "$source" "$build"
fi
chmod -R go-rwx "$source"
# <build>/grader-cache/<a>/<hash>/: bin/ (the reference's driver) and runs/ (its outputs) closed;
# kit/ (headers) and obj/ (the objects the sandboxed linker reads) stay readable.
find "$build/grader-cache" -mindepth 3 -maxdepth 3 \( -name bin -o -name runs \) -exec chmod -R go-rwx {} +
echo "set up: $build/bin/grader grades $assignment (run_autograder)"
