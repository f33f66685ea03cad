#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the course's pictures and grades:
#   ./setup.sh            installs what is missing, builds the apps, the reference apps and the
#                         grader into build/, renders every assignment with the reference solution
#                         into out/, and grades the bundled sample submissions (grader/samples/) into
#                         out/grades/, printing the score tables
#   ./setup.sh --no-demo  the same without the rendering and grading (CI)
# It builds no test or benchmark: ./run_tests.sh builds and runs those. Each phase prints one line
# with its time; the packages' and the compiler's output go to out/setup.log (printed when a phase
# fails). As root it installs the missing Debian packages itself; otherwise it prints the sudo line.
set -Eeuo pipefail

demo=1
for arg in "$@"; do
  case "$arg" in
    --no-demo) demo=0 ;;
    -h | --help)
      sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *)
      echo "setup.sh: unknown argument '$arg' (try --help)" >&2
      exit 2
      ;;
  esac
done

cd "$(dirname "${BASH_SOURCE[0]}")"
mkdir -p out
log=$(pwd)/out/setup.log
: >"$log"
step="starting"
step_start=$SECONDS
trap 'status=$?; echo " FAILED (exit status $status)"; echo; echo "setup.sh: FAILED while ${step}; the last lines of $log:" >&2; tail -n 40 "$log" >&2; exit $status' ERR
# phase <what>: prints what the next phase does; done_phase ends its line with its time.
phase() {
  step=$1
  step_start=$SECONDS
  printf '==> %s ...' "$1"
  printf '\n==> %s\n' "$1" >>"$log"
}
done_phase() { echo " $((SECONDS - step_start)) s${1:+ ($1)}"; }
# quietly <command...>: runs it with its output in the log.
quietly() { "$@" >>"$log" 2>&1; }

# The packages (install_missing_packages.sh lists them): what the build needs, and in the
# instructor's repository what its tests use besides.
groups=(build)
[[ -d tests ]] && groups+=(tests)

phase "checking the Debian packages"
if ! bash ./install_missing_packages.sh "${groups[@]}" >>"$log" 2>&1; then
  echo " FAILED"
  # Not root: the sudo line to run (install_missing_packages.sh's own words).
  sed -n '/these packages are missing/,$p' "$log" >&2
  exit 1
fi
installed=$(sed -n 's/^installing //p' "$log" | wc -w)
done_phase "$([[ $installed -gt 0 ]] && echo "installed $installed packages" || echo "all installed")"

jobs=$(nproc 2>/dev/null || echo 2)
generator=()
if [[ ! -f build/CMakeCache.txt ]] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
phase "configuring build/ (cmake -S . -B build -DCMAKE_BUILD_TYPE=Release)"
quietly cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
done_phase

# kit_apps: every assignment's app and its reference (framework/kit.cmake); the tests and the
# benchmarks are built by run_tests.sh.
phase "building the apps and the grader with $jobs jobs (cmake --build build --target kit_apps grader)"
quietly cmake --build build --target kit_apps grader -j"$jobs"
done_phase

if [[ ! -d reference ]]; then
  # The student kit (grader export-kit): no reference to render with, no samples to grade.
  echo "Built: the apps and the grader are in $(pwd)/build/bin; build/bin/grader selftest a0 runs A0's public tests on your files."
  exit 0
fi
if [[ $demo -eq 0 ]]; then
  echo "Built: the apps are in $(pwd)/build/bin; ./run_tests.sh builds and runs the tests (full log: $log)."
  exit 0
fi

phase "rendering every assignment with the reference solution into out/"
export RST_HEADLESS=1
written=()
# render <app> <image> [args...]
render() {
  local app=$1 image=$2
  shift 2
  quietly build/bin/"$app" "$@" "out/$image"
  written+=("out/$image ($app${*:+ $*})")
}
render a0_reference a0.png
render a1_reference a1_r20.png -r 20
render a2_reference a2.png
render a2_reference a2_msaa.png --msaa
done_phase
for line in "${written[@]}"; do echo "    $line"; done

# The instructor's main job: grade the bundled sample submissions (grader/samples/<a>/: one
# correct, one per classic mistake, which the grader overlays on correct/) against the hidden
# tests, resumably, and print the scores. The assignments are the grader's (`grader list`: those
# the build found in assignments/, CMake's KIT_ASSIGNMENTS).
assignments=$(build/bin/grader list | sed -n 's/^\([^ :]*\): [0-9]* tests, .*/\1/p')
[[ -n $assignments ]] || { echo "build/bin/grader list names no assignment" >&2; exit 1; }
for assignment in $assignments; do
  [[ -d grader/samples/$assignment ]] || continue
  phase "grading the sample submissions of $assignment (build/bin/grader batch $assignment grader/samples/$assignment --out out/grades/$assignment)"
  build/bin/grader batch "$assignment" "grader/samples/$assignment" --out "out/grades/$assignment" --jobs "$jobs" \
    >"out/grades.$assignment.txt" 2>>"$log"
  done_phase
  cat "out/grades.$assignment.txt"
  rm "out/grades.$assignment.txt"
done

echo
echo "Done in $SECONDS s (full log: $log). Each sample's results.json (Gradescope's format) and"
echo "report.html are in out/grades/<a>/<sample>/, the gradebooks in out/grades/<a>/gradebook.csv."
echo "Next: ./run_tests.sh --quick runs the quick tests (./run_tests.sh all of them); build/bin/a1 opens"
echo "the A1 window (a / d rotate, Esc quits); build/bin/grader selftest a2 runs A2's public tests on"
echo "the student's files in assignments/a2/."
