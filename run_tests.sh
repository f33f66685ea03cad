#!/usr/bin/env bash
# Runs the kit's tests (the README lists the labels; docs/instructors/performance.md what each run costs):
#   ./run_tests.sh              everything: the Release build's whole suite in build/, then what the
#                               sanitizers can find in build-asan/ (Debug, AddressSanitizer and
#                               UndefinedBehaviorSanitizer: the framework, the exact core, the
#                               loaders, the evaluation, the sandbox and a few whole gradings)
#   ./run_tests.sh --quick      the Release build without the long end-to-end tests (label slow):
#                               the loop to run while changing the kit
#   ./run_tests.sh --release    the Release build's whole suite only
#   ./run_tests.sh --sanitizers the sanitizer build's tests only
#   ./run_tests.sh -L LABEL     only the tests with that CTest label, in each run (the README lists them)
# Each run configures and builds its folder incrementally first. The last line is
# "<N> passed, <N> failed", summed over the runs (a build that fails counts as one failed test);
# the exit status is non-zero if anything failed. Measured times: docs/instructors/performance.md.
set -uo pipefail

usage() {
  cat <<'USAGE'
Usage: ./run_tests.sh [--quick | --release | --sanitizers] [-L LABEL] [-j N]

  (no option)    the whole suite: Release in build/, then the sanitizer run in build-asan/
                 from a fresh clone 15 to 21 min on 2 cores with ccache warm (builds included),
                 34 min when most sources are new to ccache;
                 warm and incremental about 14 min
  --quick        Release, without the long end-to-end tests (label slow); no sanitizer build
                 about 1.5 to 1.8 min warm
  --release      Release only, every test; about 11 to 14 min warm
  --sanitizers   the sanitizer build only (ASan + UBSan, -O1 -g1); about 3.5 min warm
  -L LABEL       only the tests with CTest label LABEL (framework, reference, robustness, scene,
                 effects, accuracy, grader, kit, apps, window, docs, slow)
  -j N           parallel jobs for the build and the tests (default: the number of cores)
  -h, --help     this text

The figures are from docs/instructors/performance.md (2-core Debian 12 machine). The last line of the output is
"<N> passed, <N> failed".
USAGE
}

runs=(release sanitizers)
quick=0
label=""
jobs=$(nproc 2>/dev/null || echo 2)
while [[ $# -gt 0 ]]; do
  case $1 in
    --quick) runs=(release); quick=1 ;;
    --release) runs=(release) ;;
    --sanitizers) runs=(sanitizers) ;;
    -L)
      [[ $# -ge 2 ]] || { echo "run_tests.sh: -L needs a label (try --help)" >&2; exit 2; }
      label=$2
      shift
      ;;
    -j)
      [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || { echo "run_tests.sh: -j needs a positive number (try --help)" >&2; exit 2; }
      jobs=$2
      shift
      ;;
    -h | --help) usage; exit 0 ;;
    *)
      echo "run_tests.sh: unknown option '$1' (try --help)" >&2
      exit 2
      ;;
  esac
  shift
done

cd "$(dirname "${BASH_SOURCE[0]}")"
logs=$(mktemp -d "${TMPDIR:-/tmp}/run_tests.XXXXXX")
trap 'rm -rf "$logs"' EXIT

# A folder configured before keeps its generator; a new one uses Ninja where it is installed.
generator_for() {
  if [[ ! -f $1/CMakeCache.txt ]] && command -v ninja >/dev/null; then echo "-GNinja"; fi
}

total_passed=0
total_failed=0
summary=()

# run <name> <build dir> <cmake configure args...> -- <ctest args...>
run() {
  local name=$1 dir=$2
  shift 2
  local configure=() ctest_args=()
  while [[ $# -gt 0 && $1 != -- ]]; do configure+=("$1"); shift; done
  [[ $# -gt 0 ]] && shift
  ctest_args=("$@")
  [[ -n $label ]] && ctest_args+=(-L "$label")
  local start=$SECONDS phase

  echo "==> $name: configuring $dir"
  # shellcheck disable=SC2046
  if ! cmake -S . -B "$dir" $(generator_for "$dir") "${configure[@]}" >"$logs/$name.configure.log" 2>&1; then
    cat "$logs/$name.configure.log"
    summary+=("$name: configuring $dir FAILED")
    total_failed=$((total_failed + 1))
    return
  fi
  echo "==> $name: building $dir with $jobs jobs"
  phase=$SECONDS
  if ! cmake --build "$dir" -j"$jobs" >"$logs/$name.build.log" 2>&1; then
    grep -E -B2 -A12 'error|FAILED' "$logs/$name.build.log" | head -150
    summary+=("$name: building $dir FAILED (the compiler's errors are above)")
    total_failed=$((total_failed + 1))
    return
  fi
  local built=$((SECONDS - phase))
  echo "    built in ${built} s"
  echo "==> $name: ctest --test-dir $dir --output-on-failure -j$jobs ${ctest_args[*]}"
  phase=$SECONDS
  ctest --test-dir "$dir" --output-on-failure -j"$jobs" "${ctest_args[@]}" 2>&1 | tee "$logs/$name.log"
  local line
  line=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$logs/$name.log" | tail -n1)
  if [[ $line =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
    local failed=${BASH_REMATCH[1]} all=${BASH_REMATCH[2]}
    total_passed=$((total_passed + all - failed))
    total_failed=$((total_failed + failed))
    summary+=("$name: $line (build ${built} s, tests $((SECONDS - phase)) s, in all $((SECONDS - start)) s)")
    # CTest's own summed time of each label's tests (they ran in parallel: a sum, not a wall time).
    while IFS= read -r t; do summary+=("    $t"); done < <(sed -n '/^Label Time Summary:/,/^$/{/^Label Time/d;/^$/d;p}' "$logs/$name.log")
    if [[ $failed -gt 0 ]]; then
      while IFS= read -r t; do summary+=("    $t"); done < <(sed -n '/^The following tests FAILED:/,/^Errors while running CTest/p' "$logs/$name.log" | grep -E '^\s+[0-9]+ - ')
    fi
  elif grep -q 'No tests were found' "$logs/$name.log"; then
    summary+=("$name: no test has the label '$label'")
  else
    summary+=("$name: ctest did not finish")
    total_failed=$((total_failed + 1))
  fi
}

for r in "${runs[@]}"; do
  case $r in
    release)
      if [[ $quick -eq 1 ]]; then
        run release build -DCMAKE_BUILD_TYPE=Release -- -LE '^slow$'
      else
        run release build -DCMAKE_BUILD_TYPE=Release --
      fi
      ;;
    sanitizers)
      # The sanitizer build configures only what the sanitizers can find (tests/CMakeLists.txt).
      # Left out here, by label: window, the real window under Xvfb (at exit LeakSanitizer reports
      # what OpenCV's Qt backend leaves in libdbus and libfontconfig, code we don't own); no_asan,
      # any other test that cannot run under the sanitizers (each says why where it is declared).
      ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0} \
        UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
        run sanitizers build-asan -DCMAKE_BUILD_TYPE=Debug -DKIT_SANITIZE=ON -- -LE '^(window|no_asan)$'
      ;;
  esac
done

echo
echo "==================== summary ===================="
for line in "${summary[@]}"; do echo "$line"; done
if [[ $total_failed -eq 0 ]]; then
  echo "ALL TESTS PASSED"
else
  echo "SOME TESTS FAILED"
fi
echo "$total_passed passed, $total_failed failed"
[[ $total_failed -eq 0 ]]
