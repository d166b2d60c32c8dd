#!/usr/bin/env bash
# collect's derived numbers on inputs whose answer is known: `collect tail`
# (the pooled v0_pore) on a run file whose pore histograms are replaced by
# synthetic ones, `collect states` (A1, A2) on synthetic mean rho(t) tables;
# bad input refused with exit status 2, naming it, writing nothing.
set -uo pipefail
bin=$1 scene=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A small real run (the golden scene's 40 disks, 4 taps, with a bulk window
# that its shallow packing can hold), analysed, then histograms we know:
# at taps 2 and 4, 10 triangles in bin 50 ([0.25, 0.255)) and 30 in bin 60
# ([0.30, 0.305)), 1000 below the tail in bin 10. tail_from 0.25 (default):
# v0 = (10 x 0.0025 + 30 x 0.0525) / 40 = 0.04 per tap; pooled over both
# taps n = 80 and v0 the same, error 0.04 / sqrt(80) = 0.00447.
r=$work/run.db
sed 's/^}$/, "analysis": {"window": {"wall_margin": 0.5, "floor_margin": 0.5, "surface_margin": 0.5}}}/' "$scene" > "$work/scene.json"
"$bin/settle" --scene "$work/scene.json" --run 0 --out "$r" > /dev/null 2>&1 && "$bin/tap" "$r" > /dev/null 2>&1 &&
  "$bin/analyse" "$r" --scene "$work/scene.json" --observables pores > "$work/log" 2>&1 || fail "making the run: $(cat "$work/log")"
sqlite3 "$r" "DELETE FROM analysis_pore_histogram; INSERT INTO analysis_pore_histogram VALUES
  (2, 10, 0.05, 0.055, 1000), (2, 50, 0.25, 0.255, 10), (2, 60, 0.30, 0.305, 30),
  (4, 10, 0.05, 0.055, 1000), (4, 50, 0.25, 0.255, 10), (4, 60, 0.30, 0.305, 30);" || fail "sqlite3"
"$bin/collect" tail --taps 2:4 --every 2 --out "$work/each.tsv" "$r" || fail "collect tail --every"
[ "$(cat "$work/each.tsv")" = "$(printf 'tap\tv0_pore (v_d)\tv0_pore_error (v_d)\ttail triangles\n2\t0.04\t0.00632\t40\n4\t0.04\t0.00632\t40')" ] ||
  fail "collect tail --every: $(cat "$work/each.tsv")"
cp "$r" "$work/run2.db"  # the same histograms in a second run file
"$bin/collect" tail --taps 2:4 --every 2 --out "$work/twice.tsv" "$r" "$work/run2.db" || fail "collect tail, two runs"
"$bin/collect" tail --taps 2:4 --every 2 --out "$work/same.tsv" "$r" "$work/./run.db" 2> "$work/err" &&
  fail "collect tail pooled one run file twice"
grep -q "are one file; give each once" "$work/err" || fail "collect tail, one file twice: $(cat "$work/err")"
grep -q "^2	0.04	0.00447	80$" "$work/twice.tsv" || fail "two runs pooled: $(cat "$work/twice.tsv")"
# without --every: every tap of 2..4 must have a histogram; tap 3 has none
"$bin/collect" tail --taps 2:4 --out "$work/none.tsv" "$r" 2> "$work/err"; s=$?
[ $s = 2 ] && grep -q "no pore histogram at tap 3" "$work/err" && [ ! -e "$work/none.tsv" ] ||
  fail "a missing tap: status $s, $(cat "$work/err")"
# the intensity of the pooled taps is one value (the golden scene switches at tap 3)
"$bin/collect" tail --taps 4:4 --out "$work/xi.tsv" "$r" || fail "collect tail at one tap"
[ "$(tail -n 1 "$work/xi.tsv")" = "$(printf '0.005\t0.04\t0.00632\t40')" ] || fail "collect tail at tap 4: $(cat "$work/xi.tsv")"
# a tail_min_count above the tail: no estimate
sqlite3 "$r" "UPDATE analysis_settings SET settings = replace(settings, '\"tail_min_count\":20', '\"tail_min_count\":50') WHERE observable = 'pores'"
"$bin/collect" tail --taps 4:4 --out "$work/few.tsv" "$r" || fail "collect tail, few"
[ "$(tail -n 1 "$work/few.tsv")" = "$(printf '0.005\tNaN\tNaN\t40')" ] || fail "fewer than tail_min_count: $(cat "$work/few.tsv")"

# --where on a text column: the rows of one region, known values written in
sqlite3 "$r" "CREATE TABLE analysis_order (tap INTEGER, region TEXT, disks INTEGER, mean_psi6 REAL,
  ordered_fraction REAL, global_psi6 REAL); INSERT INTO analysis_order VALUES
  (1, 'floor', 5, 0.9, 0.8, 0.7), (1, 'bulk', 20, 0.5, 0.25, 0.125), (2, 'bulk', 20, 0.6, 0.5, 0.25);" || fail "sqlite3 order"
"$bin/collect" --table analysis_order --x tap --y ordered_fraction --where region=bulk --out "$work/bulk.tsv" "$r" ||
  fail "collect --where region=bulk"
[ "$(cat "$work/bulk.tsv")" = "$(printf 'run\ttap\tordered_fraction\n0\t1\t0.25\n0\t2\t0.5')" ] ||
  fail "--where region=bulk: $(cat "$work/bulk.tsv")"
"$bin/collect" --table analysis_order --x tap --y ordered_fraction --where 'region=bulk;' --out "$work/bad.tsv" "$r" 2> "$work/err"; s=$?
[ $s = 2 ] && grep -q "expected a number, A:B or a name" "$work/err" && [ ! -e "$work/bad.tsv" ] ||
  fail "a --where value that is no name: status $s, $(cat "$work/err")"

# States: the switched mean reaches 0.83 at t_w = 30; the constant one first
# reaches 0.83 at tap 44.
{ printf 'tap\trho\trho_sem\trows\n'; for t in 0 10 20 30 40; do printf '%s\t0.8%s\t0.001\t8\n' $t $((t / 10)); done; } > "$work/sw.tsv"
{ printf 'tap\trho\trho_sem\trows\n'; for t in 40 42 44 46; do printf '%s\t0.%s\t0.001\t8\n' $t $((790 + t - 4)); done; } > "$work/c.tsv"
"$bin/collect" states --tw 30 --switched "$work/sw.tsv" --constant "$work/c.tsv" --out "$work/st.tsv" || fail "collect states"
[ "$(cat "$work/st.tsv")" = "$(printf 'state\ttap\trho\nA1\t30\t0.83\nA2\t44\t0.83')" ] || fail "states: $(cat "$work/st.tsv")"
"$bin/collect" states --tw 40 --switched "$work/sw.tsv" --constant "$work/c.tsv" --out "$work/st2.tsv" || fail "states, never reached"
[ "$(tail -n 1 "$work/st2.tsv")" = "$(printf 'A2\tNaN\tNaN')" ] || fail "A2 never reached: $(cat "$work/st2.tsv")"
"$bin/collect" states --tw 35 --switched "$work/sw.tsv" --constant "$work/c.tsv" --out "$work/st3.tsv" 2> "$work/err"; s=$?
[ $s = 2 ] && grep -q "no tap 35" "$work/err" && [ ! -e "$work/st3.tsv" ] || fail "no tap t_w: status $s"
"$bin/collect" states --tw 30 --switched "$r" --constant "$work/c.tsv" --out "$work/st4.tsv" 2> "$work/err"; s=$?
[ $s = 2 ] && grep -q "expected the header" "$work/err" && [ ! -e "$work/st4.tsv" ] || fail "not a mean table: status $s"
echo "collect tail, collect states and --where on text: known answers and bad input"
