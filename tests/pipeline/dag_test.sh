#!/usr/bin/env bash
# The DAG decides reruns by content: a second make reruns nothing; new
# timestamps (a fresh clone) rerun nothing; one changed value in one scene
# reruns that scene's runs only; a changed analysis setting reanalyses without
# simulating; a scene that differs from another only in its analysis (a
# variant_of file, as data/budget's) shares its runs and leaves the other's
# analysis as it was; rebuilt binaries rerun
# nothing; every simulation goes through LAUNCH.
# It runs its own copy of the binaries (BIN), so that "rebuilding" them (new
# timestamps) does not touch the build the other tests run at the same time:
# a newer collect or fit redraws their figures.
set -euo pipefail
repo=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$repo/tests/data/dag-scenes" "$work/scenes"
cp -a "$build/bin" "$work/bin"
printf '#!/bin/sh\necho launched >> %s/launch.log\nexec "$@"\n' "$work" > "$work/launch.sh"
chmod +x "$work/launch.sh"
step() {  # step NAME EXPECTED_RUNS EXPECTED_ANALYSES
  : > "$work/launch.log"
  make -s -C "$repo" analyses SCALE=smoke BUILD="$build" BIN="$work/bin" SCENES_DIR="$work/scenes" RUNS_DIR="$work/runs" \
       PLAN_DIR="$work/plan" LAUNCH="$work/launch.sh" > "$work/out.log" 2>&1 || { cat "$work/out.log"; exit 1; }
  local runs analyses launched
  runs=$(grep -c '^run ' "$work/out.log" || true)
  analyses=$(grep -c '^analyse ' "$work/out.log" || true)
  launched=$(wc -l < "$work/launch.log")
  echo "$1: $runs runs, $analyses analyses, $launched launched"
  [ "$runs" = "$2" ] && [ "$analyses" = "$3" ] && [ "$launched" = $(($2 * 2)) ] ||
    { echo "FAIL: expected $2 runs and $3 analyses"; cat "$work/out.log"; exit 1; }
}
step "from nothing" 3 3
step "again" 0 0
touch "$work"/scenes/* "$work"/runs/*
step "new timestamps" 0 0
sed -i 's/"seed": 1,/"seed": 11,/' "$work/scenes/small-a.json"
step "one value of one scene" 2 2
sed -i 's/"observables": \[/"contacts": {"cutoffs": [1.03]}, "observables": [/' "$work/scenes/small-b.json"
step "an analysis setting" 0 1
before=$(sha256sum "$work"/runs/*.*.db | sort)
printf '{"variant_of": ["small-b.json"], "analysis": {"window": {"surface_margin": 3}}}\n' > "$work/scenes/window.json"
step "a second analysis of the same runs" 0 1
after=$(sha256sum "$work"/runs/*.*.db | sort)
[ "$(comm -23 <(echo "$before") <(echo "$after"))" = "" ] ||
  { echo "FAIL: the second analysis changed the first one's analysis files"; exit 1; }
[ "$(ls "$work"/runs/*.*.db | wc -l)" = "$(( $(echo "$before" | wc -l) + 1 ))" ] ||
  { echo "FAIL: the second analysis did not get a file of its own"; ls "$work/runs"; exit 1; }
touch "$work"/bin/*
step "rebuilt binaries" 0 0
