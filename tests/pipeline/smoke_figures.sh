#!/usr/bin/env bash
# `make figures SCALE=smoke` from nothing: every run, analysis, fit, the 11
# figures (PNG, PDF and the TSV beside them) and the report, in a scratch
# folder; then `make -n` lists no work, and a second make does none.
set -euo pipefail
repo=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
vars=(SCALE=smoke BUILD="$build" RUNS_DIR="$work/runs" PLAN_DIR="$work/plan" FIG_OUT="$work/figures"
      FIG_WORK="$work/work" REPORT="$work/report.md")
start=$(date +%s)
make -s -C "$repo" -j2 figures "${vars[@]}" > "$work/log" 2>&1 || { tail -30 "$work/log"; exit 1; }
echo "smoke figures from nothing in $(( $(date +%s) - start )) s"
for n in $(seq 1 11); do
  for ext in png pdf tsv; do
    [ -s "$work/figures/fig$n.$ext" ] || { echo "FAIL: fig$n.$ext missing or empty"; exit 1; }
  done
done
grep -q '^| A-xi3 |' "$work/report.md" || { echo "FAIL: the report has no row for A-xi3"; exit 1; }
[ "$(grep -c '!\[Figure' "$work/report.md")" = 11 ] || { echo "FAIL: the report does not embed 11 figures"; exit 1; }
"$(dirname "$0")/nothing_to_do.sh" "$repo" figures "${vars[@]}"
make -s -C "$repo" -j2 figures "${vars[@]}" > "$work/log2" 2>&1
if grep -qE '^(run|analyse|fit|figure) ' "$work/log2"; then echo "FAIL: a second make redid work:"; cat "$work/log2"; exit 1; fi
echo "all 11 figures and the report; a second make did nothing"
