#!/usr/bin/env bash
# Every CTest test of the build BUILD carries exactly one tier label
# (tests/CMakeLists.txt): the tests of the five tiers add up to all tests,
# and none is outside them.
set -euo pipefail
build=$1
count() { ctest --test-dir "$build" -N "$@" | sed -n 's/^Total Tests: //p'; }
all=$(count) sum=0
for tier in unit integration validation pipeline regression; do
  n=$(count -L "^$tier\$")
  echo "$tier: $n"
  sum=$((sum + n))
done
none=$(ctest --test-dir "$build" -N -LE '^(unit|integration|validation|pipeline|regression)$' | grep -E '^ *Test +#' || true)
[ -z "$none" ] || { echo "FAIL: tests in no tier:"; echo "$none"; exit 1; }
[ "$sum" -eq "$all" ] || { echo "FAIL: $all tests, $sum tier labels: a test is in more than one tier"; exit 1; }
echo "all $all tests in exactly one tier"
