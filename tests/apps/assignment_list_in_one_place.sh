#!/usr/bin/env bash
# The assignment list is written in one place: the folders of assignments/ that hold a
# CMakeLists.txt. CMake collects them into KIT_ASSIGNMENTS (the top-level CMakeLists.txt), the
# grader's manifest is written from that property, and everything else derives the list from one
# of these: setup.sh from `grader list`, the tests' CMake from the property, the C++ tests from the
# manifest or from a definition made of the property.
#   tests/apps/assignment_list_in_one_place.sh <repo> <grader> <KIT_ASSIGNMENTS, space-separated>
# Fails when the property, the folders and `grader list` differ, or when a script, CMake file or
# C++ source of the kit spells the list out again.
set -euo pipefail
repo=$1 grader=$2 property=$3
fail() { echo "FAILED: $*" >&2; exit 1; }

folders=$(cd "$repo/assignments" && ls -d */ | tr -d / | while read -r a; do
  [[ -f $a/CMakeLists.txt ]] && echo "$a"
done | sort -V | tr '\n' ' ')
[[ ${folders% } == "$property" ]] || fail "KIT_ASSIGNMENTS is '$property', the folders of assignments/ are '${folders% }'"

# setup.sh's list, as setup.sh reads it.
listed=$(sed -n 's/^assignments=\$(\(.*\))$/\1/p' "$repo/setup.sh")
[[ -n $listed ]] || fail "setup.sh does not read its assignments from the grader (assignments=\$(...))"
from_grader=$(cd "$repo" && eval "${listed/build\/bin\/grader/\"$grader\"}" | sort -V | tr '\n' ' ')
[[ ${from_grader% } == "$property" ]] || fail "setup.sh's list is '${from_grader% }', KIT_ASSIGNMENTS '$property'"

# The whole list written out (the names in a row, separated by spaces, commas or quotes); examples
# of a name or two ("a0, a1, ...") are not a list.
set -- $property
[[ $# -ge 2 ]] || { echo "one assignment: no list to look for"; echo PASSED; exit 0; }
pattern="\\b$1"
shift
for a in "$@"; do pattern+="[\", ]+$a"; done
pattern+="\\b"
spelled=$(grep -rnE "$pattern" "$repo" --include='*.sh' --include='*.cmake' --include='CMakeLists.txt' \
            --include='*.cpp' --include='*.h' --include='*.yml' --include=run \
            --exclude-dir='build*' --exclude-dir=.git --exclude-dir=out || true)
[[ -z $spelled ]] || fail "the assignment list is spelled out again (derive it instead):
$spelled"
echo "the assignments: $property (from assignments/, KIT_ASSIGNMENTS, grader list); spelled out nowhere else"
echo PASSED
