#!/usr/bin/env bash
# The fit executable: values to 17 digits, a law recovered from a TSV, and
# bad input refused with exit status 2, naming what is wrong, writing nothing.
set -uo pipefail
fit=$1/fit work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# E_1(-1) = exp(-1); E_{1/2}(-1) = e erfc(1) = 0.42758357615580700441...
[ "$("$fit" mlf --alpha 1 -1)" = "0.36787944117144233" ] || fail "E_1(-1)"
awk -v v="$("$fit" mlf --alpha 0.5 -1)" 'BEGIN { d = v - 0.42758357615580700441; exit !(d < 2e-16 && d > -2e-16) }' ||
  fail "E_1/2(-1)"
[ "$(printf -- '-1\n-2\n' | "$fit" mlf --alpha 1 | wc -l)" = 2 ] || fail "Z values from standard input"

# rho(t) = 0.84 - 0.04 exp(-t/20) (alpha = 1), three runs with tiny offsets
awk 'BEGIN { print "t\trho\trun"; for (r = 0; r < 3; ++r) for (t = 0; t <= 200; ++t)
             printf "%d\t%.12f\t%d\n", t, 0.84 - 0.04 * exp(-t / 20) + 1e-5 * (r - 1) * ((t % 3) - 1), r }' > "$work/rho.tsv"
"$fit" --model mittag-leffler --in "$work/rho.tsv" --x t --y rho --run run --out "$work/ml.json" \
  --curve "$work/curve.tsv" 2>/dev/null || fail "fit exit status"
grep -q '"converged": true' "$work/ml.json" || fail "not converged: $(cat "$work/ml.json")"
tau=$(sed -n '/"tau"/,/}/s/.*"value": \([0-9.e+-]*\).*/\1/p' "$work/ml.json" | head -1)
awk -v t="$tau" 'BEGIN { exit !(t > 19.9 && t < 20.1) }' || fail "tau = $tau, expected 20"
# (each read as a double: 17 digits and the JSON's shortest form name the same one)
same_double() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 == b + 0) }'; }
same_double "$("$fit" param "$work/ml.json" tau)" "$tau" || fail "fit param tau"
# its two errors, each as stored (the bootstrap over the three runs: --bootstrap 200 by default)
for e in error bootstrap_error; do
  v=$(sed -n '/"tau"/,/}/s/.*"'$e'": \([0-9.e+-]*\).*/\1/p' "$work/ml.json" | head -1)
  [ -n "$v" ] && same_double "$("$fit" param "$work/ml.json" tau --${e/_/-})" "$v" || fail "fit param tau --${e/_/-}"
done
# the curve: the fitted law on the fit range t = 5 .. 200, equal to the data's law
[ "$(head -1 "$work/curve.tsv")" = "$(printf 't\trho')" ] || fail "curve header"
awk 'NR > 1 { d = $2 - (0.84 - 0.04 * exp(-$1 / 20)); if (d > 1e-9 || d < -1e-9) bad = 1; n++ }
     END { exit !(n == 196 && !bad) }' "$work/curve.tsv" || fail "curve values"

# coverage: three sets of three runs (tau 19, 20, 21) against the fit of all
awk 'BEGIN { print "t\trho\trun"; for (k = 0; k < 3; ++k) for (r = 0; r < 3; ++r) for (t = 0; t <= 200; ++t)
             printf "%d\t%.12f\t%d\n", t, 0.84 - 0.04 * exp(-t / (19 + k)) + 1e-5 * (r - 1) * ((t % 3) - 1), 3 * k + r }' > "$work/all.tsv"
for k in 0 1 2; do
  awk -v k=$k 'NR == 1 || int($3 / 3) == k' "$work/all.tsv" > "$work/set$k.tsv"
  "$fit" --model mittag-leffler --in "$work/set$k.tsv" --x t --y rho --run run --bootstrap 20 --out "$work/set$k.json" 2>/dev/null ||
    fail "set $k: exit status"
done
"$fit" --model mittag-leffler --in "$work/all.tsv" --x t --y rho --run run --bootstrap 20 --out "$work/all.json" 2>/dev/null ||
  fail "all sets: exit status"
"$fit" coverage --reference "$work/all.json" --scene S --out "$work/coverage.tsv" "$work"/set{0,1,2}.json || fail "coverage: exit status"
# tau: the spread of 19, 20, 21 is 1 (to the fits' precision), far beyond the errors the sets
# quote (their runs differ by 1e-5): coverage 0. A row for each parameter of the reference
# with an error: rho_inf, tau and rho_0, measured (alpha reaches its bound 1 and is held fixed there).
awk -F'\t' '/^#/ { next } !c["scene"] { for (i = 1; i <= NF; ++i) c[$i] = i; next }
     { rows++; if ($c["sets_converged"] != 3 || $c["of_sets"] != 3 || $c["runs_per_set"] != 3) bad = 1 }
     $c["parameter"] == "tau" { s = $c["spread"]; if (s < 0.98 || s > 1.02 || $c["bootstrap_coverage"] != 0) bad = 1 }
     END { exit !(rows == 3 && !bad) }' "$work/coverage.tsv" || fail "coverage table: $(cat "$work/coverage.tsv")"

# a curve without a plateau (rho = 0.75 + 0.002 t^1/2): no fit, and the message says why
awk 'BEGIN { print "t\trho"; for (t = 0; t <= 300; ++t) printf "%d\t%.10f\n", t, 0.75 + 0.002 * sqrt(t) }' > "$work/slow.tsv"
"$fit" --model mittag-leffler --in "$work/slow.tsv" --x t --y rho --out "$work/slow.json" 2>/dev/null || fail "slow: exit status"
grep -q '"converged": false' "$work/slow.json" && grep -q 'does not approach a steady state' "$work/slow.json" ||
  fail "a curve without plateau: $(grep message "$work/slow.json")"

# bad input: exit 2, a message naming the problem, no output file
expect2() {
  local what=$1; shift
  out=$("$fit" "$@" 2>&1); status=$?
  [ "$status" = 2 ] || fail "$what: exit status $status, expected 2"
  echo "$out" | grep -q "$what" || fail "message does not name '$what': $out"
  [ ! -e "$work/bad.json" ] || fail "$what: an output file was written"
}
expect2 'unknown model' --model nope --in "$work/rho.tsv" --x t --y rho --out "$work/bad.json"
expect2 'no column "zz"' --model power --in "$work/rho.tsv" --x t --y zz --out "$work/bad.json"
printf 't\trho\n1\t0.8\n2\tnan\n' > "$work/nan.tsv"
expect2 'nan.tsv' --model power --in "$work/nan.tsv" --x t --y rho --out "$work/bad.json"
expect2 'missing.tsv' --model power --in "$work/missing.tsv" --x t --y rho --out "$work/bad.json"
expect2 'parameters.nope: missing (this mittag-leffler fit has alpha, rho_0, rho_inf, tau)' param "$work/ml.json" nope
expect2 'excludes' param "$work/ml.json" tau --error --bootstrap-error
expect2 'the sets must be of equal size' coverage --reference "$work/all.json" --scene S --out "$work/bad.json" \
  "$work/set0.json" "$work/all.json"
echo "fit executable: values, recovery and bad input as expected"
