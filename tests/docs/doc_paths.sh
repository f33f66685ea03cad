#!/usr/bin/env bash
# Every path that the project's pages name exists (README.md, docs/, the handouts, the grader's
# pages): `framework/course/rasterizer.h` in backquotes (from the repository's root) and
# [text](relative/link.md) links (from the page's folder; from the root for the kit's front page,
# grader/kit_readme.md, which the kit ships as its README.md). What a build, a grading or an export writes (build/, out/, a results folder, the
# exported kit's own files) is listed in generated_paths.txt, one prefix per line.
# Usage: doc_paths.sh <repository root>; prints each missing path with its page, exits 1 if any.
set -u
root=${1:?usage: doc_paths.sh <repository root>}
cd "$root" || exit 2
generated=()
while IFS= read -r line; do
  [[ -z $line || $line == \#* ]] || generated+=("$line")
done < tests/docs/generated_paths.txt

is_generated() {
  local p
  for p in "${generated[@]}"; do [[ $1 == "$p"* ]] && return 0; done
  return 1
}

top_level=" $(ls -A | tr '\n' ' ') "
missing=0
check() {  # page path-as-written path-to-test
  local page=$1 named=$2 path=$3
  is_generated "$named" && return
  if [[ $path == *[*?]* ]]; then
    compgen -G "$path" > /dev/null && return
  elif [[ -e $path ]]; then
    return
  fi
  echo "$page: $named does not exist"
  missing=$((missing + 1))
}

for page in README.md docs/*/*.md assignments/*/README.md grader/*.md grader/tests/README.md; do
  dir=$(dirname "$page")
  [[ $page == grader/kit_readme.md ]] && dir=.
  # `a/b/c.h`, `a/b/`, `a/*.cpp`: a path from the root whose first part is a top-level entry.
  while IFS= read -r named; do
    named=${named%%[:#]*}
    named=${named%[.,;)]}
    [[ -z $named || $named == /* || $named == *[\<\>\{\}\$\ ]* ]] && continue  # absolute: the sandbox's, Gradescope's
    first=${named%%/*}
    [[ $top_level == *" $first "* ]] || continue
    check "$page" "$named" "$named"
  done < <(grep -o '`[^` ]*/[^` ]*`' "$page" | tr -d '`' | sed 's/^\.\///')
  # [text](target): relative to the page.
  while IFS= read -r target; do
    target=${target%%#*}
    [[ -z $target || $target == *://* || $target == mailto:* ]] && continue
    check "$page" "$target" "$dir/$target"
  done < <(grep -o '\]([^) ]*)' "$page" | sed 's/^\](//; s/)$//')
done
if ((missing > 0)); then
  echo "$missing paths named in the pages do not exist"
  exit 1
fi
echo "every path named in the pages exists"
