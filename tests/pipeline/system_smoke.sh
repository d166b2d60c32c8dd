#!/usr/bin/env bash
# `make system` at the smoke scale from nothing, in a scratch folder: a
# mixture, periodic sides and a rough floor each go through settle, tap,
# analyse, archive pack, fit and the figure, and one tap of the mixture is
# filmed (its frames through the archive entry into an animated GIF); the mixture's entry keeps its
# bodies, the drawn packings hold what the scenes say (two species; a row of
# fixed disks; x within the period); a second make does nothing.
set -euo pipefail
repo=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
vars=(BUILD="$build" RUNS_DIR="$work/runs")
sub=(SCALE=smoke SCENES_DIR=data/system PLAN_DIR="$work/plan" ARCHIVE_DIR= MODEL= FIG_OUT="$work/figures"
     FIG_WORK="$work/work" "${vars[@]}")
start=$(date +%s)
make -s -C "$repo" -j2 system-figure "${sub[@]}" > "$work/log" 2>&1 || { tail -30 "$work/log"; exit 1; }
echo "the system figure from nothing in $(( $(date +%s) - start )) s"
for ext in png pdf tsv; do
  [ -s "$work/figures/system.$ext" ] || { echo "FAIL: system.$ext missing or empty"; exit 1; }
done
[ "$(head -c 6 "$work/figures/tap.gif" 2>/dev/null)" = GIF89a ] || { echo "FAIL: tap.gif missing or not a GIF"; exit 1; }
frames=$(grep -c '^# frame' "$work/work/system/tap.tsv")
[ "$frames" -gt 10 ] || { echo "FAIL: the filmed tap has $frames frames"; exit 1; }
echo "one tap filmed: $frames frames"
for s in A-xi3-bidisperse A-xi3-periodic A-xi3-rough; do
  [ -s "$work/work/series/$s.ml.json" ] || { echo "FAIL: no Mittag-Leffler fit of $s"; exit 1; }
done
# the drawn packings: blocks 4-6 of system.tsv (x y radius species)
awk -v RS= 'NR == 5' "$work/figures/system.tsv" | awk '!/^#/ { s[$4] = 1 } END { exit !(0 in s && 1 in s && !(-1 in s)) }' ||
  { echo "FAIL: the mixture's packing does not hold two species"; exit 1; }
awk -v RS= 'NR == 6' "$work/figures/system.tsv" | awk '!/^#/ && ($1 < 0 || $1 >= 1) { bad = 1 } END { exit bad }' ||
  { echo "FAIL: a disk of the periodic packing lies outside the period"; exit 1; }
awk -v RS= 'NR == 7' "$work/figures/system.tsv" | awk '!/^#/ && $4 == -1 { n++ } END { exit !(n == 37) }' ||
  { echo "FAIL: the rough floor does not have round(1 / (1.5 d)) = 37 fixed disks"; exit 1; }
entry=
for e in "$work"/plan/entries/*.db; do
  # (the export whole to a file first: grep -q would stop reading early, and
  # runinfo's SIGPIPE fail the pipe)
  "$build/bin/runinfo" "$e" --export 100 --out "$work/export.json" 2>/dev/null || continue
  if grep -q '"species"' "$work/export.json"; then entry=$e; fi
done
[ -n "$entry" ] || { echo "FAIL: no archive entry of the mixture exports its species"; exit 1; }
"$(dirname "$0")/nothing_to_do.sh" "$repo" system-figure "${sub[@]}"
echo "a mixture, periodic sides and a rough floor: run, analysed, fitted, drawn; a second make does nothing"
