#!/usr/bin/env bash
# Runs one command in a fresh, empty working directory and checks how it ended.
#
#   expect_run.sh [checks...] -- command [args...]
#
#   --status N       the exit status must be N (default 0)
#   --fails          the exit status must be a clean failure: 1..125, not a signal
#   --stdout REGEX   stdout must match this extended regular expression
#   --stderr REGEX   stderr must match it
#   --png FILE       afterwards FILE (relative to the working directory) must be a PNG
#   --drawn FILE     ... and must not be all black (something was drawn)
#   --only FILE      FILE must be the only file the command left in its working directory
#   --set VAR=VALUE  run with this environment variable set
#   --unset VAR      run with this environment variable removed
#
# Always: a sanitizer report (AddressSanitizer, LeakSanitizer, UBSan's "runtime error:") or death by
# a signal fails the check. The directory is removed afterwards.
set -uo pipefail

status_expected=0
clean_failure=0
stdout_regex=""
stderr_regex=""
pngs=()
drawn=()
only=""
env_args=()  # env(1) wants its -u options before the assignments
set_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --status) status_expected=$2; shift 2 ;;
    --fails) clean_failure=1; shift ;;
    --stdout) stdout_regex=$2; shift 2 ;;
    --stderr) stderr_regex=$2; shift 2 ;;
    --png) pngs+=("$2"); shift 2 ;;
    --drawn) pngs+=("$2"); drawn+=("$2"); shift 2 ;;
    --only) only=$2; shift 2 ;;
    --set) set_args+=("$2"); shift 2 ;;
    --unset) env_args+=("-u" "$2"); shift 2 ;;
    --) shift; break ;;
    *) echo "expect_run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ $# -gt 0 ]] || { echo "expect_run.sh: no command given" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/tmp}/expect_run.XXXXXX")
trap 'rm -rf "$work"' EXIT

(cd "$work" && exec env "${env_args[@]}" "${set_args[@]}" "$@" >"$work/.stdout" 2>"$work/.stderr" </dev/null)
status=$?

problems=()
if [[ $status -gt 128 ]]; then
  problems+=("died from signal $((status - 128)) ($(kill -l $((status - 128)) 2>/dev/null || echo '?')): a crash, not an error message")
elif [[ $clean_failure -eq 1 ]]; then
  [[ $status -ge 1 && $status -le 125 ]] || problems+=("expected a clean failure (exit status 1..125), got $status")
elif [[ $status -ne $status_expected ]]; then
  problems+=("expected exit status $status_expected, got $status")
fi
if grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$work/.stderr"; then
  problems+=("a sanitizer reported undefined behaviour or a memory error (see stderr)")
fi
if [[ -n $stdout_regex ]] && ! grep -qE -- "$stdout_regex" "$work/.stdout"; then
  problems+=("stdout does not match /$stdout_regex/")
fi
if [[ -n $stderr_regex ]] && ! grep -qE -- "$stderr_regex" "$work/.stderr"; then
  problems+=("stderr does not match /$stderr_regex/")
fi
for f in "${pngs[@]}"; do
  if [[ ! -s $work/$f ]]; then
    problems+=("expected the file $f in the working directory; it was not written")
  elif [[ $(head -c 8 "$work/$f" | od -An -tx1 | tr -d ' \n') != 89504e470d0a1a0a ]]; then
    problems+=("$f is not a PNG file")
  fi
done
for f in "${drawn[@]}"; do
  if [[ -s $work/$f ]]; then
    max=$(identify -format '%[max]' "$work/$f" 2>/dev/null || echo "?")
    [[ $max != 0 ]] || problems+=("$f is all black: nothing was drawn")
  fi
done
if [[ -n $only ]]; then
  left=$(cd "$work" && find . -mindepth 1 -maxdepth 1 ! -name .stdout ! -name .stderr -printf '%P\n' | sort)
  [[ $left == "$only" ]] || problems+=("expected only $only in the working directory, found: $(echo ${left:-nothing})")
fi

if [[ ${#problems[@]} -eq 0 ]]; then
  echo "ok: $* (exit status $status)"
  exit 0
fi
echo "FAILED: $*"
if [[ $((${#env_args[@]} + ${#set_args[@]})) -gt 0 ]]; then
  echo "  in an empty working directory, with env ${env_args[*]} ${set_args[*]}"
else
  echo "  in an empty working directory"
fi
for p in "${problems[@]}"; do echo "  - $p"; done
echo "--- stdout ---"
head -c 4000 "$work/.stdout"
echo "--- stderr ---"
head -c 4000 "$work/.stderr"
exit 1
