#!/usr/bin/env bash
# compare_lammps.sh BUILD_DIR: our event-driven engine against soft-particle
# DEM in LAMMPS (GRANULAR package) on the standard tap scene (N = 1000,
# grains A, xi = 3 %), one core each, taps interleaved (ours, theirs, ours,
# ...). Part of `make bench`, not of `make test`.
#
# Both start from the same packing: our engine's zero tap (settle, run 0 of
# the scene below), exported with runinfo and converted to a LAMMPS data
# file. Then for t = 1..TAPS: our tap t (stages/tap --until t; its CPU
# seconds from the run file's timings table), then LAMMPS tap t
# (tests/bench/lammps/tap.in, one lmp process per tap; its seconds are the
# "Loop time" LAMMPS reports for the runs of that tap, so process start-up
# and file I/O are excluded on both sides).
#
# Prints the median seconds per tap (ours; LAMMPS with the three halting
# rules of tap.in), the ratios, the packing fraction after the last tap of
# each, measured by the one project definition (engine/analysis/Window.h
# through tests/bench/lammps/packing_tool, cross-checked against `analyse`),
# and the largest overlaps seen in LAMMPS.
#
# Environment: TAPS (default 20, at least 5). Installs Debian's `lammps`
# package if `lmp` is missing (as root, else through sudo).
set -euo pipefail

BUILD=${1:-build}
TAPS=${TAPS:-20}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
BUILD=$(cd "$BUILD" && pwd)
BIN=$BUILD/bin
WORK=$BUILD/bench-lammps
D=0.01784
XI=0.03

[ "$TAPS" -ge 5 ] || { echo "compare_lammps: TAPS must be >= 5" >&2; exit 2; }

# --- LAMMPS, installed only here (not by make test), if no lmp is found ---
"$ROOT/.ci/deps.sh" lammps:lmp || { echo "compare_lammps: blocked: no LAMMPS" >&2; exit 1; }
if ! lmp -h | sed -n '/Installed packages/,/List of individual/p' | grep -qw GRANULAR; then
  echo "compare_lammps: blocked: this lmp has no GRANULAR package" >&2; exit 1
fi
LMP_VERSION=$(lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -1)

rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"

# --- the glue tool, built against the project's window definition ----------
g++ -O2 -std=c++20 -I"$ROOT/engine" -I"$ROOT/engine/analysis" \
    "$HERE/lammps/packing_tool.cpp" "$ROOT/engine/analysis/Window.cpp" -o packing_tool

# --- the scene: engine_bench's grains A at xi = 3 % ---------------------------
cat > scene.json <<JSON
{
  "description": "benchmark against LAMMPS: grains A at xi = 3 %",
  "grains": {"eps0": 0.6, "mu": 0.4, "beta0": 0.5, "v0": 0.02},
  "N": 1000, "d": $D,
  "box": {"width": 1, "fill_height": 0.5},
  "intensity": [{"from_tap": 0, "xi": $XI}],
  "taps": $TAPS, "seed": 1, "runs": 1,
  "keep_positions": [0, $TAPS]
}
JSON
"$BIN/settle" --scene scene.json --run 0 --out run.db
"$BIN/runinfo" run.db --export 0 --out p0.json
./packing_tool to-data p0.json state0.data
YMREF=$(jq '[.positions[][1]] | add / length' p0.json)

echo "LAMMPS against our engine: N = 1000, grains A, xi = 3 %, $TAPS taps each, interleaved, one core each"
echo "  LAMMPS: lmp ($LMP_VERSION), input tests/bench/lammps/tap.in; zero-tap packing <y> = $YMREF"
printf '  %4s %10s %10s %10s %10s\n' tap "ours s" "L rule1 s" "L rule1r s" "L static s"
: > times.tsv
for t in $(seq 1 "$TAPS"); do
  "$BIN/tap" run.db --until "$t"
  ours=$(sqlite3 run.db "SELECT cpu_seconds FROM timings WHERE tap = $t")
  lmp -in "$HERE/lammps/tap.in" -log "tap$t.log" -screen none \
      -var in "state$((t - 1)).data" -var out "state$t.data" \
      -var gen "gen$t.txt" -var genr "genr$t.txt" -var fin "fin$t.txt" -var ovfile "ov$t.txt" \
      -var tap "$t" -var ymref "$YMREF"
  # the three runs of the tap (rules 1, 1r, 2), loop times cumulated
  read -r l1 l1r l2 < <(awk '/^Loop time of/ {s += $4; printf "%s ", s} END {print ""}' "tap$t.log")
  printf '%s\t%s\t%s\t%s\t%s\n' "$t" "$ours" "$l1" "$l1r" "$l2" >> times.tsv
  printf '  %4d %10.4f %10.2f %10.2f %10.2f\n' "$t" "$ours" "$l1" "$l1r" "$l2"
  rm -f "state$((t - 1)).data"
done

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1])}'; }
m_ours=$(cut -f2 times.tsv | median)
m_l1=$(cut -f3 times.tsv | median)
m_l1r=$(cut -f4 times.tsv | median)
m_l2=$(cut -f5 times.tsv | median)

# --- packing fractions after the last tap, one definition ---------------------
"$BIN/analyse" run.db --observables rho >/dev/null
"$BIN/runinfo" run.db --export "$TAPS" --out "ours$TAPS.json"
read -r rho_ours _ < <(./packing_tool rho "ours$TAPS.json")
rho_analyse=$(sqlite3 run.db "SELECT * FROM analysis_rho" | awk -F'|' -v t="$TAPS" '$1 == t {print $2}')
read -r rho_l1 _ < <(./packing_tool rho "gen$TAPS.txt" "$D" 1)
read -r rho_l1r _ < <(./packing_tool rho "genr$TAPS.txt" "$D" 1)
read -r rho_l2 _ < <(./packing_tool rho "fin$TAPS.txt" "$D" 1)
read -r rho0 _ < <(./packing_tool rho p0.json)

# --- overlaps in LAMMPS (sampled every 25 steps), in units of d ---------------
read -r ovp ovw < <(cat ov*.txt | awk -v d="$D" '!/^#/ {
    if ($2 > p) p = $2; for (i = 3; i <= 5; i++) if ($i > w) w = $i }
    END {printf "%.3g %.3g\n", p / d, w / d}')

echo
printf 'seconds per tap (median over %d taps)\n' "$TAPS"
printf '  ours (event-driven, every disk stopped)          %10.4f s\n' "$m_ours"
printf '  LAMMPS, rule 1  (mean KE_tr per disk < E_tr)     %10.2f s   ratio LAMMPS/ours %8.0f\n' "$m_l1" "$(awk -v a="$m_l1" -v b="$m_ours" 'BEGIN {print a / b}')"
printf '  LAMMPS, rule 1r (and mean KE_rot < E_tr^(r))     %10.2f s   ratio LAMMPS/ours %8.0f\n' "$m_l1r" "$(awk -v a="$m_l1r" -v b="$m_ours" 'BEGIN {print a / b}')"
printf '  LAMMPS, static  (both thresholds / 100)          %10.2f s   ratio LAMMPS/ours %8.0f\n' "$m_l2" "$(awk -v a="$m_l2" -v b="$m_ours" 'BEGIN {print a / b}')"
printf 'packing fraction in the bulk window (engine/analysis/Window.h), zero tap %.4f, after tap %d:\n' "$rho0" "$TAPS"
printf '  ours %.4f (analyse: %s)   LAMMPS rule 1 %.4f   rule 1r %.4f   static %.4f\n' \
       "$rho_ours" "$rho_analyse" "$rho_l1" "$rho_l1r" "$rho_l2"
printf 'LAMMPS overlaps (largest sampled, every 25 steps): disk-disk %s d, disk-wall %s d\n' "$ovp" "$ovw"
echo "per-tap table: $WORK/times.tsv (tap, ours, LAMMPS rule 1, 1r, static; seconds)"
