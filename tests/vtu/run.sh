#!/bin/sh
# particles.vtu read back by VTK (python3-vtk9, installed by
# scripts/install-deps): runs SCENE and checks the file against particles.csv
# (check_vtu.py).  Exit 77 (ctest: skipped) with a message only if no python3
# can import vtk; Debian's python3-vtk9 is in /usr/bin/python3, which a
# python3 earlier on PATH (a virtualenv, pyenv) may not see.
# Usage: run.sh SPHCONV SCENE
set -u
sphconv=$1
scene=$2
here=$(dirname "$0")
python=
for p in python3 /usr/bin/python3; do
  if "$p" -c "import vtk" >/dev/null 2>&1; then python=$p; break; fi
done
if [ -z "$python" ]; then
  echo "SKIPPED: no python3 can import vtk (install python3-vtk9: scripts/install-deps)"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/sphconv_vtu.XXXXXX")
trap 'rm -rf "$work"' EXIT
"$sphconv" run "$scene" --out "$work/out" >/dev/null || { echo "sphconv run $scene failed"; exit 1; }
"$python" "$here/check_vtu.py" "$work/out"
