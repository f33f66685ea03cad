#!/usr/bin/env bash
# The Gradescope package run as Gradescope runs it, in a folder that stands in for /autograder
# (issue 8: "grades the bundled samples with the same scores as grader grade"):
#   tests/kit/gradescope_package.sh [<build dir> [<assignment>]]   (default: build, a1)
#   1. <build>/bin/grader package gradescope <a> writes the zip; it holds the scripts, the sources,
#      the assignment's tests, hidden ones included, and of assignments/ and reference/ the folders
#      of the assignment and of those upstream of it only; no samples, repository tests, docs,
#      build trees or other assignments' tests;
#   2. the zip is unpacked into <root>/source and its setup.sh runs with AUTOGRADER_ROOT=<root>
#      (the packages are installed already: no network);
#   3. as root: the sources, the reference's driver and outputs and the results folder are closed to
#      another user id (setpriv), and the grading runs with $GRADER_SANDBOX=rlimits-no-landlock
#      (and GRADER_ALLOW_UNSAFE_SANDBOX=1, without which the grader refuses that mode), as in
#      a container where bubblewrap cannot run: student code under a throwaway user id, which must
#      still reach the headers and objects it compiles and links with;
#   4. correct/ and three other samples of grader/samples/<a>/ are each copied into <root>/submission whole, as a student
#      would upload it (correct/'s files, then the sample's over them), and graded by
#      run_autograder; results.json's total and each test's name and score must equal those of
#      `<build>/bin/grader grade` on the sample's own folder (which the grader overlays on correct/);
#   5. when grading times out, the grader fails on its own side (a broken test file) or is gone,
#      run_autograder still writes results.json with score 0 and a message saying what went wrong.
# The last line is PASSED or FAILED. It took 416 to 756 s on 2 busy cores, 336 to 595 s of it
# setup.sh's build.
set -Eeuo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
assignment=${2:-a1}
grader=$build/bin/grader
work=$(mktemp -d "${TMPDIR:-/tmp}/gradescope-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
# The stand-in root's parents must let the sandbox's user through, as / does for /autograder.
chmod 755 "$work"
root=$work/autograder
fail() {
  echo "$1"
  echo FAILED
  exit 1
}
begin() { echo "==> $1"; }

begin "packaging $assignment ($grader package gradescope $assignment)"
"$grader" package gradescope "$assignment" -o "$work/autograder.zip" || fail "packaging failed"
listing=$(unzip -Z1 "$work/autograder.zip")
hidden_test=""
for test in "$repo/grader/tests/$assignment"/*.json; do
  if ! grep -q '"visibility": *"visible"' "$test"; then hidden_test=$(basename "$test") && break; fi
done
[[ -n $hidden_test ]] || fail "$assignment has no hidden test to look for"
reference_files=("$repo/reference/$assignment"/*.cpp)
reference_file=$(basename "${reference_files[0]}")
for wanted in setup.sh run_autograder assignment kit/CMakeLists.txt kit/install_missing_packages.sh kit/framework/course/rasterizer.cpp \
  kit/grader/cli/main.cpp "kit/reference/$assignment/$reference_file" "kit/grader/tests/$assignment/$hidden_test"; do
  grep -qxF "$wanted" <<<"$listing" || fail "the zip lacks $wanted"
done
unwanted='^kit/(grader/samples|tests|docs|build[^/]*|grader/gradescope)/|(^|/)\.git/|CMakeCache\.txt$'
if grep -qE "$unwanted" <<<"$listing"; then fail "the zip holds what it must not: $(grep -E "$unwanted" <<<"$listing" | sed -n 1,3p)"; fi
if grep -E '^kit/grader/tests/[^/]+/' <<<"$listing" | grep -qv "^kit/grader/tests/$assignment/"; then
  fail "the zip holds other assignments' tests"
fi
# with_upstream <a>: <a> and the assignments it builds on (UPSTREAM in its CMakeLists.txt), transitively.
with_upstream() {
  echo "$1"
  local up
  for up in $(sed -n 's/^ *UPSTREAM //p' "$repo/assignments/$1/CMakeLists.txt"); do with_upstream "$up"; done
}
wanted_assignments=$(with_upstream "$assignment" | sort -u | tr '\n' ' ')
for tree in assignments reference; do
  in_zip=$(grep -oE "^kit/$tree/[^/]+/" <<<"$listing" | cut -d/ -f3 | sort -u | tr '\n' ' ')
  [[ $in_zip == "$wanted_assignments" ]] || fail "the zip's $tree/ holds ${in_zip:-nothing}, not $wanted_assignments"
done
for script in setup.sh run_autograder; do
  zipinfo "$work/autograder.zip" "$script" | grep -q '^-rwx' || fail "$script is not executable in the zip"
done
echo "zip: $(stat -c %s "$work/autograder.zip") bytes, $(wc -l <<<"$listing") entries"

as_root=0
if [[ $(id -u) -eq 0 ]]; then
  as_root=1
  export GRADER_SANDBOX=rlimits-no-landlock GRADER_ALLOW_UNSAFE_SANDBOX=1  # refused unless allowed
else
  echo "note: not root: student code runs as this user, and the closed folders are not checked"
fi

begin "setup.sh in $root (AUTOGRADER_ROOT)"
mkdir -p "$root/source"
(cd "$root/source" && unzip -q "$work/autograder.zip")
start=$SECONDS
AUTOGRADER_ROOT=$root bash "$root/source/setup.sh" >"$work/setup.log" 2>&1 || {
  tail -30 "$work/setup.log"
  fail "setup.sh failed"
}
echo "set up in $((SECONDS - start)) s"

# as_other <command...>: runs it as a user id that no account uses, as the sandbox does.
other=2000099999
as_other() { setpriv --reuid="$other" --regid="$other" --clear-groups -- "$@" 2>/dev/null; }
closed() {
  if as_other "$@" >/dev/null; then fail "user $other can: $*"; fi
}
if [[ $as_root -eq 1 ]]; then
  begin "what is closed to another user"
  as_other cat "$root/build/grader/manifest.json" >/dev/null || fail "the check itself is broken: user $other cannot read the manifest"
  closed ls "$root/source"
  closed cat "$root/source/kit/grader/tests/$assignment/$hidden_test"
  closed cat "$root/source/kit/reference/$assignment/$reference_file"
  run_file=$(find "$root/build/grader-cache/$assignment" -path '*/runs/*' -type f -print -quit)
  driver=$(find "$root/build/grader-cache/$assignment" -path '*/bin/driver' -print -quit)
  [[ -n $run_file && -n $driver ]] || fail "setup.sh made no reference driver or outputs"
  closed cat "$run_file"
  closed cat "$driver"
fi

# scores <results.json>: the total and each test's number, name, score and max_score, one a line.
scores() { grep -E '^ {2}"score"|^ {6}"(max_score|name|number|score)"' "$1"; }
# grade_here <submission folder>: run_autograder on it; its output in $work/run.log.
grade_here() {
  rm -rf "$root/submission"
  mkdir -p "$root/submission"
  cp -r "$1"/. "$root/submission/"
  local status=0
  AUTOGRADER_ROOT=$root "$root/source/run_autograder" >"$work/run.log" 2>&1 || status=$?
  if [[ $status -ne 0 ]]; then
    tail -20 "$work/run.log"
    fail "run_autograder exited with status $status"
  fi
  [[ -s $root/results/results.json ]] || fail "run_autograder wrote no results.json"
}
# zero_with <text>: results.json scores 0 and its output says <text>.
zero_with() {
  grep -qE '^ {2}"score": 0(\.0)?,?$' "$root/results/results.json" || fail "expected score 0: $(head -c 600 "$root/results/results.json")"
  grep -q "\"output\": \".*$1" "$root/results/results.json" || fail "expected an output saying \"$1\": $(head -c 600 "$root/results/results.json")"
}

# correct/ and the first three others by name: the package's verdicts on every sample's own
# mistake are the samples test's (tests/grader/cli/grading_tests.cpp); here each costs two gradings.
samples=("$repo/grader/samples/$assignment/correct/")
for other in "$repo/grader/samples/$assignment"/*/; do
  [[ $other == */correct/ || ${#samples[@]} -ge 4 ]] || samples+=("$other")
done
[[ ${#samples[@]} -gt 1 ]] || fail "no samples in grader/samples/$assignment"
for sample in "${samples[@]}"; do
  name=$(basename "$sample")
  begin "sample $name: run_autograder against grader grade"
  start=$SECONDS
  rm -rf "$work/whole" && mkdir -p "$work/whole"
  cp -r "$repo/grader/samples/$assignment/correct"/. "$sample"/. "$work/whole/"
  grade_here "$work/whole"
  echo "run_autograder: $((SECONDS - start)) s"
  if [[ $as_root -eq 1 ]]; then
    grep -q 'sandbox (rlimits mode[);]' "$root/results/results.json" || fail "the grading did not run in the rlimits mode"
    closed cat "$root/results/results.json"
    closed touch "$root/results/forged.json"
  fi
  (unset GRADER_SANDBOX; "$grader" grade "$assignment" "$sample" --out "$work/expected/$name" >"$work/grade.log" 2>&1) || {
    tail -20 "$work/grade.log"
    fail "grader grade failed on $name"
  }
  scores "$root/results/results.json" >"$work/got"
  scores "$work/expected/$name/results.json" >"$work/want"
  [[ $(wc -l <"$work/want") -gt 3 ]] || fail "no scores in grader grade's results.json"
  diff "$work/want" "$work/got" || fail "$name: run_autograder's scores differ from grader grade's (above)"
  echo "$name: $(sed -n 1p "$work/got" | tr -d ' ,') in both, $(grep -c '"number"' "$work/got") tests"
done

begin "failures still write results.json"
AUTOGRADER_TIMEOUT=1 grade_here "${samples[0]}"
zero_with "took longer than 1 s"
echo "time limit: score 0, \"took longer than 1 s\""

some_test=$root/source/kit/grader/tests/$assignment/$hidden_test
cp "$some_test" "$work/test.json"
echo '{"id": ' >"$some_test"
grade_here "${samples[0]}"
zero_with "failed on its own side"
cp "$work/test.json" "$some_test"
echo "a broken test file: score 0, \"failed on its own side\""

mv "$root/build/bin/grader" "$work/grader.moved"
grade_here "${samples[0]}"
zero_with "the grader is not built"
echo "no grader: score 0, \"the grader is not built\""
echo PASSED
