#!/bin/sh
# Runs one malformed scene or study through the command line and checks what
# its header promises:
#   # command: run | sweep        (default run)
#   # args: ...                   (extra command-line arguments)
#   # expect-exit: N
#   # expect-message: TEXT        (a substring of stderr)
# and that nothing was written: the --out directory must not exist (or be
# empty) afterwards.  Each file must end within 20 s.
# Usage: run.sh SPHCONV FILE
set -u
sphconv=$1
file=$2
header() { sed -n "s/^# $1: //p" "$file" | head -n 1; }
command=$(header command)
args=$(header args)
want_exit=$(header expect-exit)
want_message=$(header expect-message)
[ -n "$command" ] || command=run
work=$(mktemp -d "${TMPDIR:-/tmp}/sphconv_malformed.XXXXXX")
trap 'rm -rf "$work"' EXIT
# shellcheck disable=SC2086  # args are words by design
timeout 20 "$sphconv" "$command" "$file" --out "$work/out" $args >"$work/stdout" 2>"$work/stderr"
got_exit=$?
fail=0
if [ "$got_exit" != "$want_exit" ]; then
  echo "exit code: expected $want_exit, observed $got_exit"
  fail=1
fi
if ! grep -qF -- "$want_message" "$work/stderr"; then
  echo "message: expected to contain: $want_message"
  fail=1
fi
if [ -d "$work/out" ] && [ -n "$(ls -A "$work/out")" ]; then
  echo "written although the run failed:"
  ls -A "$work/out"
  fail=1
fi
if [ $fail -ne 0 ]; then
  echo "observed stderr:"
  cat "$work/stderr"
  echo "file: $file"
fi
exit $fail
