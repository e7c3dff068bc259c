#!/bin/sh
# What the corpus files cannot say: a run whose outputs cannot all be written
# leaves none of them (DIR/summary.json a directory: before, particles.csv,
# particles.vtu (then .vtk) and a .tmp stayed), and the command line's usage errors exit 2
# while --help exits 0 (before: CLI11's 105/106/109).
# Usage: outputs_and_usage.sh SPHCONV SCENE   (SCENE: any valid, quick scene)
set -u
sphconv=$1
scene=$2
fail=0
check() {  # name expected observed
  if [ "$2" != "$3" ]; then echo "$1: expected $2, observed $3"; fail=1; fi
}
work=$(mktemp -d "${TMPDIR:-/tmp}/sphconv_outputs.XXXXXX")
trap 'rm -rf "$work"' EXIT

mkdir -p "$work/out/summary.json"
"$sphconv" run "$scene" --out "$work/out" >/dev/null 2>"$work/stderr"
check "run with summary.json a directory: exit" 1 $?
check "run with summary.json a directory: DIR afterwards" "summary.json" "$(ls -A "$work/out" | tr '\n' ' ' | sed 's/ $//')"

"$sphconv" run "$scene" --out "$work/good" >/dev/null 2>&1
check "a good run: exit" 0 $?
check "a good run: DIR" "particles.csv particles.vtu summary.json" "$(ls -A "$work/good" | sort | tr '\n' ' ' | sed 's/ $//')"

"$sphconv" >/dev/null 2>&1
check "no subcommand" 2 $?
"$sphconv" run >/dev/null 2>&1
check "run without SCENE" 2 $?
"$sphconv" run "$scene" --no-such-option >/dev/null 2>&1
check "an unknown option" 2 $?
"$sphconv" --help >/dev/null 2>&1
check "--help" 0 $?
"$sphconv" run --help >/dev/null 2>&1
check "run --help" 0 $?
[ $fail -eq 0 ] || cat "$work/stderr"
exit $fail
