#!/usr/bin/env bash
# Runs every test of the kit:
#   1. build/ (Release): configures and builds incrementally, then runs all of its CTest tests;
#   2. build-asan/ (Debug, -DKIT_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer, any
#      report aborts): the same tests, minus those that cannot run under the sanitizers (below).
# Prints a summary; the last line is "<N> passed, <N> failed" summed over both runs (a build that
# fails counts as one failed test). Exits non-zero if anything failed.
set -uo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
jobs=$(nproc 2>/dev/null || echo 2)
logs=$(mktemp -d "${TMPDIR:-/tmp}/run_tests.XXXXXX")
trap 'rm -rf "$logs"' EXIT

# Tests left out of the sanitizer run, by CTest label:
#   window  the real window under Xvfb: at exit LeakSanitizer reports allocations that OpenCV's Qt
#           backend leaves in libdbus and libfontconfig (code we don't own) and turns the exit status
#           after Escape into 1. The keys and pictures themselves pass under the sanitizers, and the
#           apps' command-line modes run under ASan/UBSan in the other "apps" tests.
#   no_asan for any other test that cannot run under the sanitizers, or whose result does not depend
#           on the build and that would cost CI many minutes there (say why where it is declared).
asan_exclude='^(window|no_asan)$'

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

  echo "==> $name: configuring $dir"
  if ! cmake -S . -B "$dir" "${configure[@]}"; then
    summary+=("$name: configuring $dir FAILED")
    total_failed=$((total_failed + 1))
    return
  fi
  echo "==> $name: building $dir with $jobs jobs"
  if ! cmake --build "$dir" -j"$jobs"; then
    summary+=("$name: building $dir FAILED (see the compiler errors above)")
    total_failed=$((total_failed + 1))
    return
  fi
  echo "==> $name: ctest --test-dir $dir --output-on-failure ${ctest_args[*]}"
  ctest --test-dir "$dir" --output-on-failure -j"$jobs" "${ctest_args[@]}" 2>&1 | tee "$logs/$name.log"
  local line
  line=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$logs/$name.log" | tail -n1)
  if [[ $line =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
    local failed=${BASH_REMATCH[1]} all=${BASH_REMATCH[2]}
    total_passed=$((total_passed + all - failed))
    total_failed=$((total_failed + failed))
    summary+=("$name: $line")
    if [[ $failed -gt 0 ]]; then
      while IFS= read -r t; do summary+=("    $t"); done < <(sed -n '/^The following tests FAILED:/,/^Errors while running CTest/p' "$logs/$name.log" | grep -E '^\s+[0-9]+ - ')
    fi
  else
    summary+=("$name: ctest found no tests or did not finish")
    total_failed=$((total_failed + 1))
  fi
}

run release build -DCMAKE_BUILD_TYPE=Release --
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  run sanitizers build-asan -DCMAKE_BUILD_TYPE=Debug -DKIT_SANITIZE=ON -- -LE "$asan_exclude"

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
