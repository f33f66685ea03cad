#!/usr/bin/env bash
# The handouts' pictures must be what the reference apps draw today.
#
#   handout_images_up_to_date.sh <bin-dir> <repository>
#
# Renders them with assignments/render_handout_images.sh into a temporary root and compares each
# pixel by pixel with the committed file (ImageMagick's compare -metric AE: the number of pixels
# that differ).
set -uo pipefail

bin=${1:?usage: handout_images_up_to_date.sh <bin-dir> <repository>}
repo=${2:?usage: handout_images_up_to_date.sh <bin-dir> <repository>}
work=$(mktemp -d "${TMPDIR:-/tmp}/handout_images.XXXXXX")
trap 'rm -rf "$work"' EXIT

if ! bash "$repo/assignments/render_handout_images.sh" "$bin" "$work" >"$work/render.log" 2>&1; then
  echo "FAILED: assignments/render_handout_images.sh $bin failed:"
  cat "$work/render.log"
  exit 1
fi

stale=()
checked=0
while IFS= read -r fresh; do
  image=${fresh#"$work"/}
  committed=$repo/$image
  checked=$((checked + 1))
  if [[ ! -f $committed ]]; then
    stale+=("$image: not committed")
    continue
  fi
  # compare prints the count on stderr; exit status 0 = same, 1 = different, 2 = error.
  differing=$(compare -metric AE "$committed" "$fresh" null: 2>&1)
  case $? in
    0) echo "ok: $image" ;;
    1) stale+=("$image: $differing pixels differ") ;;
    *) stale+=("$image: cannot compare ($differing)") ;;
  esac
done < <(cd "$work" && find assignments -name '*.png' | sort | sed "s|^|$work/|")

if [[ $checked -eq 0 ]]; then
  echo "FAILED: render_handout_images.sh rendered nothing from $bin"
  cat "$work/render.log"
  exit 1
fi
if [[ ${#stale[@]} -gt 0 ]]; then
  printf '  %s\n' "${stale[@]}"
  echo "handout images are stale: run assignments/render_handout_images.sh build/bin"
  exit 1
fi
echo "all $checked handout images match what the reference apps draw"
