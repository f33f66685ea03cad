#!/usr/bin/env bash
# The app's real window, driven from outside like a student would: under a private Xvfb server,
#   window_test.sh <app> <window title>
# starts <app> with no arguments, waits for its window, and checks that
#   - the window shows, pixel for pixel, what the app writes to a PNG at angle 0 (a visible triangle),
#   - key 'a' prints "angle: 10" and the picture changes to the PNG at 10 degrees,
#   - key 'd' twice prints "angle: -10" and shows the picture at -10 degrees,
#   - Escape ends the process with exit status 0 within a few seconds.
# Everything it starts is killed on any exit.
set -uo pipefail

app=$(realpath "${1:?usage: window_test.sh <app> <window title>}")
title=${2:?usage: window_test.sh <app> <window title>}
for tool in Xvfb xdotool import convert compare; do
  command -v "$tool" >/dev/null || { echo "FAILED: $tool is not installed (run ./setup.sh)"; exit 1; }
done

work=$(mktemp -d "${TMPDIR:-/tmp}/window_test.XXXXXX")
xvfb_pid="" app_pid=""
cleanup() {
  [[ -n $app_pid ]] && kill "$app_pid" 2>/dev/null
  [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

fail() {
  echo "FAILED: $*"
  # Keep the pictures for a look: what the app wrote and what the screen showed.
  local keep="${WINDOW_TEST_KEEP:-$PWD/window_test_failure_$title}"
  mkdir -p "$keep" && cp "$work"/*.png "$keep"/ 2>/dev/null && echo "the expected pictures and the screenshots are in $keep"
  echo "--- $(basename "$app") stdout ---"
  cat "$work/stdout" 2>/dev/null
  echo "--- $(basename "$app") stderr ---"
  head -c 4000 "$work/stderr" 2>/dev/null
  exit 1
}

# wait_for <seconds> <command...>: polls the command every 0.2 s until it succeeds.
wait_for() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    [[ $SECONDS -lt $deadline ]] || return 1
    sleep 0.2
  done
}

# The pictures the window must show, from the app's own PNG mode.
for angle in 0 10 -10; do
  RST_HEADLESS=1 "$app" --rotation="$angle" "$work/expected_$angle.png" >/dev/null 2>"$work/stderr" ||
    fail "$app --rotation=$angle $work/expected_$angle.png did not write its PNG"
done

# A private X server on a free display (Xvfb picks it and writes its number to fd 3), white behind
# the windows (-wr) so that only the picture is black.
Xvfb -displayfd 3 -wr -screen 0 1280x1024x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
wait_for 15 test -s "$work/display" || { cat "$work/xvfb.log"; fail "Xvfb did not start"; }
export DISPLAY=":$(head -n1 "$work/display")"
export XDG_RUNTIME_DIR="$work/runtime"
mkdir -m 700 "$XDG_RUNTIME_DIR"
unset RST_HEADLESS WAYLAND_DISPLAY

env -C "$work" "$app" >"$work/stdout" 2>"$work/stderr" </dev/null &
app_pid=$!

# The process has ended when it is gone or a zombie (not yet reaped by this shell's wait).
exited() {
  local stat
  stat=$(cat "/proc/$app_pid/stat" 2>/dev/null) || return 0
  [[ ${stat##*) } == Z* ]]
}
# find_window: the app's visible top-level window (xdotool search --sync, a second at a time, so
# an app that dies first is reported at once).
window=""
find_window() {
  window=$(timeout 1 xdotool search --sync --onlyvisible --name "^${title}\$" 2>/dev/null | head -n1)
  [[ -n $window ]] || exited
}
wait_for 30 find_window || fail "no visible window titled '$title' appeared within 30 s"
if [[ -z $window ]]; then
  wait "$app_pid"
  status=$?
  app_pid=""
  fail "$app exited (status $status) before opening its window titled '$title'"
fi

# The picture's place on screen: OpenCV's Qt window puts a toolbar above it. The picture is the
# one large black area (its corners are black): erode the mask of black pixels by a 15 x 15 square,
# so text and thin gaps vanish, and grow the bounding box of what is left back by 7.
size=$(identify -format '%wx%h' "$work/expected_0.png")
place=""
locate() {
  import -window root "$work/shot_0.png" 2>>"$work/import.log" || return 1
  local box
  box=$(convert "$work/shot_0.png" -alpha off -fill white +opaque black -negate -morphology Erode Square:7 \
    -bordercolor black -border 1 -format '%@' info: 2>/dev/null) || return 1
  [[ $box =~ ^([0-9]+)x([0-9]+)\+([0-9]+)\+([0-9]+)$ ]] || return 1
  [[ "$((BASH_REMATCH[1] + 14))x$((BASH_REMATCH[2] + 14))" == "$size" ]] || return 1
  place="$size+$((BASH_REMATCH[3] - 8))+$((BASH_REMATCH[4] - 8))"
}
# shows <angle>: a screenshot, cut to the picture's place, equals the app's PNG at that angle.
differing=""
shows() {
  import -window root "$work/shot_$1.png" 2>>"$work/import.log" || return 1
  convert "$work/shot_$1.png" -alpha off -crop "$place" +repage "$work/window_$1.png" || return 1
  differing=$(compare -metric AE "$work/expected_$1.png" "$work/window_$1.png" null: 2>&1)
  [[ $differing == 0 ]]
}
printed() { grep -qx "angle: $1" "$work/stdout"; }

[[ $(identify -format '%[max]' "$work/expected_0.png") != 0 ]] || fail "the app's PNG at angle 0 is all black"
wait_for 10 locate || fail "cannot find a black $size picture in the window (see shot_0.png)"
wait_for 10 shows 0 || fail "the window at $place does not show the app's PNG at angle 0: $differing pixels differ"
[[ $(identify -format '%[max]' "$work/window_0.png") != 0 ]] || fail "the window shows no triangle (all black)"
echo "ok: the window '$title' shows the triangle, pixel for pixel the app's PNG at angle 0 (at $place)"

xdotool key --window "$window" a 2>/dev/null
wait_for 10 printed 10 || fail "after key 'a' stdout did not print 'angle: 10'"
wait_for 10 shows 10 || fail "after key 'a' the window does not show the PNG at 10 degrees: $differing pixels differ"
changed=$(compare -metric AE "$work/shot_0.png" "$work/shot_10.png" null: 2>&1)
[[ $changed != 0 ]] || fail "after key 'a' the screenshot did not change"
echo "ok: 'a' printed angle: 10 and the picture changed ($changed pixels) to the PNG at 10 degrees"

# One key at a time, as a person types: OpenCV's waitKey keeps only the last key pressed between
# two frames, so two keys sent at once can arrive as one.
angles() { grep -c '^angle: ' "$work/stdout"; }
xdotool key --window "$window" d 2>/dev/null
wait_for 10 eval '[[ $(angles) -ge 3 ]]' || fail "after key 'd' stdout did not print 'angle: 0'"
xdotool key --window "$window" d 2>/dev/null
wait_for 10 printed -10 || fail "after key 'd' twice stdout did not print 'angle: -10'"
wait_for 10 shows -10 || fail "after key 'd' twice the window does not show the PNG at -10 degrees: $differing pixels differ"
echo "ok: 'd' twice printed angle: -10 and shows the PNG at -10 degrees"

xdotool key --window "$window" Escape 2>/dev/null
wait_for 5 exited || fail "Escape did not end the process within 5 s"
wait "$app_pid"
status=$?
app_pid=""
[[ $status -eq 0 ]] || fail "after Escape the process exited with status $status, not 0"
echo "ok: Escape ended it with exit status 0"
