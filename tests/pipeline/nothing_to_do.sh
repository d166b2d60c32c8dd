#!/usr/bin/env bash
# nothing_to_do.sh REPO GOAL MAKE_VARIABLE...: after a completed `make GOAL`,
# `make -n GOAL` lists no work: every line it prints is one of make's own
# messages, the pipeline's banner (tapsim: ...) or a recipe line that only
# echoes a message (as the summary lines of `figures` and `runs` do); any
# other recipe line (a run, an analysis, a fit, a figure, a build) fails.
set -euo pipefail
repo=$1 goal=$2
shift 2
out=$(make -n -C "$repo" "$goal" "$@" 2>&1) || { echo "$out"; echo "FAIL: make -n $goal"; exit 1; }
work=$(grep -vE '^(make(\[[0-9]+\])?: |tapsim: |echo "[^"$`\\]*"$)' <<< "$out" || true)
[ -z "$work" ] || { echo "FAIL: after make $goal, make -n $goal lists work:"; head -20 <<< "$work"; exit 1; }
echo "make -n $goal after make $goal: nothing to do ($(wc -l <<< "$out") lines, none of them work)"
