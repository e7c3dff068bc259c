#!/bin/bash
# A sweep whose points run as separate commands gives the tables of an
# in-process sweep: errors.csv without its timing columns (every *_seconds
# column), fits.csv and rates.csv must be equal byte for byte.
#   run.sh parallel SPHCONV STUDY   the commands of --print-commands through
#                                   GNU parallel (2 at a time), then --collect
#   run.sh slurm SPHCONV STUDY      scripts/slurm-sweep: `bash -n`, its
#                                   --dry-run (the array covers every point),
#                                   then its batch tasks run here as Slurm
#                                   would run them (SLURM_ARRAY_TASK_ID = i,
#                                   then the collect task).  sbatch itself
#                                   cannot run here and is not tested.
# Both pass `--set` and `--quick` through.  Exit 77 (ctest: skipped) only if
# GNU parallel is missing (scripts/install-deps installs it).
set -u
mode=$1 sphconv=$2 study=$3
here=$(cd "$(dirname "$0")" && pwd)
options=(--set discretization.cfl=0.4 --quick)
work=$(mktemp -d "${TMPDIR:-/tmp}/sphconv_distributed.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail=0

"$sphconv" sweep "$study" "${options[@]}" --out "$work/inprocess" > /dev/null || { echo "in-process sweep failed"; exit 1; }

case $mode in
  parallel)
    if ! parallel --version > /dev/null 2>&1; then
      echo "SKIPPED: GNU parallel is not installed (scripts/install-deps installs it)"
      exit 77
    fi
    "$sphconv" sweep "$study" "${options[@]}" --print-commands --out "$work/split" > "$work/commands" || exit 1
    # The printed lines start with `sphconv`: this build's executable instead.
    grep -v '^#' "$work/commands" | sed "s|^sphconv |$sphconv |" > "$work/points"
    [ "$(wc -l < "$work/points")" -eq 3 ] || { echo "expected 3 point commands (--quick), got:"; cat "$work/commands"; exit 1; }
    parallel --will-cite --jobs 2 --halt now,fail=1 < "$work/points" > /dev/null || { echo "a point command failed"; exit 1; }
    collect=$(sed -n 's|^# then: sphconv |'"$sphconv"' |p' "$work/commands")
    eval "$collect" > /dev/null || { echo "collect failed: $collect"; exit 1; }
    ;;
  slurm)
    script=$here/../../scripts/slurm-sweep
    bash -n "$script" || { echo "bash -n $script failed"; exit 1; }
    dry=$(SPHCONV=$sphconv "$script" --dry-run "$study" "$work/split" "${options[@]}" -- --time=00:05:00) ||
      { echo "slurm-sweep --dry-run failed"; exit 1; }
    echo "$dry" | head -1 | grep -q -- ' --array=0-2 ' || { echo "the array does not cover points 0-2: $dry"; fail=1; }
    echo "$dry" | grep -q -- '--dependency=afterok:' || { echo "no dependent collect job: $dry"; fail=1; }
    [ "$(echo "$dry" | grep -c -- '--time=00:05:00')" -eq 2 ] || { echo "sbatch options not on both jobs: $dry"; fail=1; }
    for i in 0 1 2; do
      SPHCONV=$sphconv SLURM_ARRAY_TASK_ID=$i "$script" --task point "$study" "$work/split" "${options[@]}" > /dev/null ||
        { echo "array task $i failed"; exit 1; }
    done
    SPHCONV=$sphconv "$script" --task collect "$study" "$work/split" "${options[@]}" > /dev/null || { echo "collect task failed"; exit 1; }
    ;;
  *) echo "usage: $0 parallel|slurm SPHCONV STUDY"; exit 2 ;;
esac

# errors.csv without the columns whose names end in _seconds.
untimed() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) drop[i] = ($i ~ /_seconds$/) }
           { line = ""; for (i = 1; i <= NF; ++i) if (!drop[i]) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}
for f in errors.csv fits.csv rates.csv; do
  [ -s "$work/split/$f" ] || { echo "$f: not written by --collect"; fail=1; continue; }
  if [ $f = errors.csv ]; then
    a=$(untimed "$work/inprocess/$f") b=$(untimed "$work/split/$f")
  else
    a=$(cat "$work/inprocess/$f") b=$(cat "$work/split/$f")
  fi
  [ "$(echo "$a" | wc -l)" -ge 2 ] || { echo "$f: no rows"; fail=1; }
  if [ "$a" != "$b" ]; then
    echo "$f differs between the in-process and the $mode sweep:"
    diff <(echo "$a") <(echo "$b")
    fail=1
  fi
done
[ $fail -eq 0 ] && echo "$mode: errors.csv (untimed), fits.csv, rates.csv equal to the in-process sweep's"
exit $fail
