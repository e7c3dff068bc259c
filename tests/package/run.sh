#!/usr/bin/env bash
# The installed package as a user meets it (cmake/install.cmake):
#   install BUILD into a temporary prefix; the CLI runs from there; the studies
#   are there without their results; a small project (consumer/) finds the
#   package and builds one program per target; each program runs, and the
#   harness's L¹ error equals `sphconv run`'s on the same scene.
# Usage: run.sh BUILD_DIR SCENE
set -euo pipefail
build=$1 scene=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "package test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || { cat "$tmp/install.log" >&2; fail "cmake --install failed"; }
prefix=$tmp/prefix
[ -x "$prefix/bin/sphconv" ] || fail "bin/sphconv not installed"
"$prefix/bin/sphconv" --version | grep -q '^sphconv ' || fail "the installed sphconv --version"
for f in lib/cmake/sphconv/sphconvConfig.cmake include/sphconv/lib/method/solver.hpp \
         include/sphconv/lib/harness/scene.hpp include/sphconv/reference/riemann.hpp \
         share/sphconv/Makefile.studies share/sphconv/plots/convergence.gp share/sphconv/studies/README.md; do
  [ -e "$prefix/$f" ] || fail "$f not installed"
done
ls "$prefix"/lib*/libsphconv_method.a > /dev/null 2>&1 || fail "libsphconv_method.a not installed"
[ ! -e "$prefix/share/sphconv/studies/results" ] || fail "studies/results was installed"
ls "$prefix"/share/sphconv/studies/*.toml > /dev/null || fail "no study installed"

cmake -S "$here/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; fail "the consumer project does not configure"; }
cmake --build "$tmp/consumer" -j2 > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; fail "the consumer project does not build"; }

"$tmp/consumer/with_method" || fail "with_method"
"$tmp/consumer/with_reference" || fail "with_reference"
got=$("$tmp/consumer/with_harness" "$scene") || fail "with_harness"
echo "$got"
"$prefix/bin/sphconv" run "$scene" --out "$tmp/run" > /dev/null || fail "sphconv run"
want=$(python3 -c 'import json,sys; print("%.6e" % json.load(open(sys.argv[1]))["errors"]["L1"])' "$tmp/run/summary.json")
[ "${got##* l1 }" = "$want" ] || fail "with_harness gives L1 ${got##* l1 }, sphconv run $want"
echo "package test: installed, consumed and run (L1 $want)"
