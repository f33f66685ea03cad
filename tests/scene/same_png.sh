#!/usr/bin/env bash
# same_png.sh APP SCENE_FILE: APP's image of its own scene and APP --scene SCENE_FILE's image must
# be the same file, byte for byte.
set -euo pipefail
app="$1"
scene_file="$2"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
RST_HEADLESS=1 "$app" "$dir/own.png" >/dev/null
RST_HEADLESS=1 "$app" --scene "$scene_file" "$dir/scene.png" >/dev/null
if ! cmp -s "$dir/own.png" "$dir/scene.png"; then
  echo "$app --scene $scene_file draws a different image than $app" >&2
  exit 1
fi
echo "$app and $app --scene $scene_file write the same PNG"
