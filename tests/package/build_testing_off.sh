#!/usr/bin/env bash
# BUILD_TESTING=OFF: the project configures with GoogleTest made unfindable
# (CMAKE_DISABLE_FIND_PACKAGE_GTest), and the build defines the CLI and the
# libraries but no test program.  Usage: build_testing_off.sh SOURCE_DIR
set -euo pipefail
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake -S "$src" -B "$tmp" -DBUILD_TESTING=OFF -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON > "$tmp/log" 2>&1 ||
  { cat "$tmp/log" >&2; echo "BUILD_TESTING=OFF does not configure without GoogleTest" >&2; exit 1; }
targets=$(cmake --build "$tmp" --target help)
for t in sphconv sphconv_method sphconv_harness sphconv_reference; do
  grep -qw "$t" <<< "$targets" || { echo "target $t missing with BUILD_TESTING=OFF" >&2; exit 1; }
done
for t in lib_tests reference_tests regression_tests method_only_test; do
  ! grep -qw "$t" <<< "$targets" || { echo "test target $t defined with BUILD_TESTING=OFF" >&2; exit 1; }
done
# A build type given by the user is kept (not forced to Release).
cmake -S "$src" -B "$tmp" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$tmp/log" 2>&1
grep -q '^CMAKE_BUILD_TYPE:STRING=RelWithDebInfo$' "$tmp/CMakeCache.txt" ||
  { echo "the build type RelWithDebInfo was not kept" >&2; exit 1; }
echo "BUILD_TESTING=OFF: libraries and CLI only; a user's build type is kept"
