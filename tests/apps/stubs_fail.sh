#!/usr/bin/env bash
# The public tests built from the untouched stubs must all fail: a public test that passes on a stub
# cannot tell a student anything (it would pass before they wrote a line).
#
#   stubs_fail.sh <path to a*_tests built from assignments/>
#
# Lists the test cases, runs each one alone, and fails naming every test case that passes, that
# cannot be selected alone, or that crashes (a test must fail cleanly on a wrong answer; a crash or a
# sanitizer report means the test or the framework reads past a buffer when given one).
set -uo pipefail

binary=${1:?usage: stubs_fail.sh <tests binary>}
name=$(basename "$binary")
work=$(mktemp -d "${TMPDIR:-/tmp}/stubs_fail.XXXXXX")
trap 'rm -rf "$work"' EXIT

if ! "$binary" --list-test-names-only >"$work/names" 2>"$work/list.err"; then
  # Catch2 v2 exits with the number of test cases listed; only an empty list is a problem here.
  :
fi
mapfile -t names < <(sed -e 's/^"\(.*\)"$/\1/' -e '/^[[:space:]]*$/d' "$work/names")
if [[ ${#names[@]} -eq 0 ]]; then
  echo "FAILED: $name lists no test cases"
  cat "$work/list.err"
  exit 1
fi

# Catch2's test spec treats \ , [ ] " ~ * specially; a backslash makes the next character literal.
escape() { sed -e 's/[][\\,"~*]/\\&/g' <<<"$1"; }

passing=() unselectable=() crashing=()
for test_case in "${names[@]}"; do
  "$binary" "$(escape "$test_case")" >"$work/out" 2>&1 </dev/null
  status=$?
  if grep -q 'No test cases matched' "$work/out" || ! grep -qE '(test cases: +1 \||in 1 test case\))' "$work/out"; then
    unselectable+=("$test_case")
  elif grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|fatal error condition' "$work/out" ||
    [[ $status -gt 128 ]]; then
    crashing+=("$test_case")
    echo "--- $test_case crashed (exit status $status) ---"
    tail -n 30 "$work/out"
  elif [[ $status -eq 0 ]]; then
    passing+=("$test_case")
  fi
done

echo "$name: ${#names[@]} test cases run one by one against the stubs"
failed=0
if [[ ${#passing[@]} -gt 0 ]]; then
  failed=1
  echo "FAILED: these test cases PASS against the untouched stubs, so they cannot fail for a student who"
  echo "has not done the task (make the stub visibly wrong, or make the test check what the task computes):"
  printf '  - %s\n' "${passing[@]}"
fi
if [[ ${#crashing[@]} -gt 0 ]]; then
  failed=1
  echo "FAILED: these test cases crash against the stubs instead of failing with a message:"
  printf '  - %s\n' "${crashing[@]}"
fi
if [[ ${#unselectable[@]} -gt 0 ]]; then
  failed=1
  echo "FAILED: these test cases could not be run alone by name (rename them, or fix this script's escaping):"
  printf '  - %s\n' "${unselectable[@]}"
fi
[[ $failed -eq 0 ]] && echo "ok: every one of them fails against the stubs"
exit $failed
