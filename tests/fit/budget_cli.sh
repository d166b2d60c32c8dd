#!/usr/bin/env bash
# The budget executable: the paired shift recovers a known change of the data
# (an offset of rho, a longer tau, a scaled tau(xi)), is exactly zero with a
# zero error for two equal readings, and bad input is refused with exit
# status 2, writing nothing.
set -uo pipefail
budget=$1/budget fit=$1/fit work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# runs(TAU, OFFSET): rho(t) = 0.84 + OFFSET - 0.04 E_0.8[-(t/TAU)^0.8] (Eq. 6, the Mittag-Leffler
# function from `fit mlf`), four runs with small wiggles
runs() {
  awk -v tau="$1" 'BEGIN { for (t = 0; t <= 200; ++t) printf "%.17g\n", -(t / tau) ^ 0.8 }' | "$fit" mlf --alpha 0.8 |
    awk -v off="$2" '{ e[NR - 1] = $1 } END { print "run\ttap\trho"; for (r = 0; r < 4; ++r) for (t = 0; t <= 200; ++t)
      printf "%d\t%d\t%.12f\n", r, t, 0.84 + off - 0.04 * e[t] + 2e-5 * (r - 1.5) * ((t % 3) - 1) }'
}
# row(TABLE, QUANTITY, COLUMN): one cell of a budget table
row() { awk -v q="$2" -v c="$3" -F'\t' 'NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k } $1 == q { print $col[c] }' "$1"; }
near() { awk -v x="$1" -v y="$2" -v tol="$3" 'BEGIN { d = x - y; exit !(d <= tol && -d <= tol) }'; }

runs 20 0 > "$work/base.tsv"
runs 20 0.01 > "$work/offset.tsv"
runs 22 0 > "$work/slower.tsv"
common=(--model mittag-leffler --base "$work/base.tsv" --base-from 5 --variant-from 5 --bootstrap 20)

"$budget" shift "${common[@]}" --variant "$work/base.tsv" --out "$work/same.tsv" || fail "equal readings: exit status"
[ "$(head -1 "$work/same.tsv")" = "$(printf 'quantity\tbase\tvariant\tshift\tshift_error\treplicas\tbase_error')" ] || fail "header"
for q in rho_inf rho_0 tau alpha; do
  [ "$(row "$work/same.tsv" $q shift)" = 0 ] && [ "$(row "$work/same.tsv" $q shift_error)" = 0 ] ||
    fail "equal readings: $q shift $(row "$work/same.tsv" $q shift) +- $(row "$work/same.tsv" $q shift_error), expected exactly 0 +- 0"
done

"$budget" shift "${common[@]}" --variant "$work/offset.tsv" --out "$work/offset.out" || fail "offset: exit status"
for q in rho_inf rho_0; do
  near "$(row "$work/offset.out" $q shift)" 0.01 1e-7 || fail "offset: $q shifted by $(row "$work/offset.out" $q shift), expected 0.01"
  near "$(row "$work/offset.out" $q shift_error)" 0 1e-7 || fail "offset: the error of $q's shift is $(row "$work/offset.out" $q shift_error), expected 0 (the same runs)"
done
near "$(row "$work/offset.out" tau shift)" 0 1e-4 || fail "offset: tau shifted by $(row "$work/offset.out" tau shift), expected 0"
[ "$(row "$work/offset.out" tau replicas)" = 20 ] || fail "offset: $(row "$work/offset.out" tau replicas) of 20 replicas"

"$budget" shift "${common[@]}" --variant "$work/slower.tsv" --out "$work/slower.out" || fail "slower: exit status"
near "$(row "$work/slower.out" tau shift)" 2 0.01 || fail "slower: tau shifted by $(row "$work/slower.out" tau shift), expected 2"
echo "shift: rho + 0.01 gives rho_inf $(row "$work/offset.out" rho_inf shift) +- $(row "$work/offset.out" rho_inf shift_error); tau 20 -> 22 gives $(row "$work/slower.out" tau shift) +- $(row "$work/slower.out" tau shift_error)"

# the fit range: the data follow the law at every t, so starting at t = 15 moves nothing
"$budget" shift --model mittag-leffler --base "$work/base.tsv" --variant "$work/base.tsv" --base-from 5 --variant-from 15 \
  --bootstrap 10 --out "$work/range.tsv" || fail "range: exit status"
near "$(row "$work/range.tsv" tau shift)" 0 0.01 || fail "range: tau shifted by $(row "$work/range.tsv" tau shift), expected 0"

# uniform weights: the runs scatter alike at every tap, so weighting the mean
# curve by its standard errors or equally gives the same fit
"$budget" shift "${common[@]}" --variant "$work/slower.tsv" --variant-weights uniform --out "$work/uniform.tsv" ||
  fail "uniform weights: exit status"
near "$(row "$work/uniform.tsv" tau shift)" 2 0.01 || fail "uniform weights: tau shifted by $(row "$work/uniform.tsv" tau shift), expected 2"
near "$(row "$work/uniform.tsv" alpha variant)" 0.8 0.001 || fail "uniform weights: alpha $(row "$work/uniform.tsv" alpha variant), expected 0.8"

# the fit ended at the plateau (the end of the fast rise, fit/Drift.h): the data follow the law at every t,
# so ending there moves nothing; the plateau and --variant-to together are refused
"$budget" shift "${common[@]}" --variant "$work/base.tsv" --variant-to-plateau --out "$work/plateau.tsv" ||
  fail "plateau: exit status"
near "$(row "$work/plateau.tsv" tau shift)" 0 0.01 || fail "plateau: tau shifted by $(row "$work/plateau.tsv" tau shift), expected 0"
"$budget" shift "${common[@]}" --variant "$work/base.tsv" --variant-to-plateau --variant-to 100 --out "$work/both.tsv" 2>/dev/null
[ $? = 2 ] && [ ! -e "$work/both.tsv" ] || fail "--variant-to with --variant-to-plateau: expected exit 2 and no table"

# the levels of Eq. 6: the data follow the law with rho_0 = 0.80 (the mean at t = 0) and rho_inf = 0.84,
# so fitting rho_0 freely moves nothing, and holding rho_inf at the mean over taps 160..200 holds it
# below 0.84 (the law's algebraic tail), by exactly that mean's distance from it
"$budget" shift "${common[@]}" --variant "$work/base.tsv" --variant-rho-0 free --out "$work/rho0.tsv" ||
  fail "rho_0 free: exit status"
near "$(row "$work/rho0.tsv" rho_0 base)" 0.80 1e-9 || fail "rho_0 measured: $(row "$work/rho0.tsv" rho_0 base), expected 0.80"
near "$(row "$work/rho0.tsv" rho_0 shift)" 0 1e-6 || fail "rho_0 free: shifted by $(row "$work/rho0.tsv" rho_0 shift), expected 0"
near "$(row "$work/rho0.tsv" tau shift)" 0 1e-3 || fail "rho_0 free: tau shifted by $(row "$work/rho0.tsv" tau shift), expected 0"
"$budget" shift "${common[@]}" --variant "$work/base.tsv" --variant-rho-inf steady --out "$work/rhoinf.tsv" ||
  fail "rho_inf steady: exit status"
steady=$(awk -F'\t' 'NR > 1 && $2 >= 160 { s += $3; n++ } END { printf "%.12f", s / n }' "$work/base.tsv")
near "$(row "$work/rhoinf.tsv" rho_inf variant)" "$steady" 1e-9 ||
  fail "rho_inf steady: $(row "$work/rhoinf.tsv" rho_inf variant), expected the mean over taps 160..200, $steady"
near "$(row "$work/rhoinf.tsv" rho_inf shift)" "$(awk -v s="$steady" 'BEGIN { print s - 0.84 }')" 1e-6 ||
  fail "rho_inf steady: shifted by $(row "$work/rhoinf.tsv" rho_inf shift), expected $steady - 0.84"
echo "levels: rho_0 free shifts tau by $(row "$work/rho0.tsv" tau shift); rho_inf held at $steady shifts tau by $(row "$work/rhoinf.tsv" tau shift)"

# the mean over taps 50..150: 0.5 + run / 100 (mean 0.515) in the base, 0.25 more in
# the variant; taps outside the range hold 9, which would show
awk 'BEGIN { print "run\ttap\tN_c"; for (r = 0; r < 4; ++r) for (t = 0; t <= 200; ++t)
  printf "%d\t%d\t%.3f\n", r, t, (t < 50 || t > 150) ? 9 : 0.5 + r / 100 }' > "$work/nc.tsv"
awk -F'\t' -v OFS='\t' 'NR > 1 && $3 != 9 { $3 += 0.25 } 1' "$work/nc.tsv" > "$work/nc2.tsv"
"$budget" mean --name 'N_c (A 3 %)' --y N_c --base "$work/nc.tsv" --variant "$work/nc2.tsv" --base-from 50 --base-to 150 \
  --variant-from 50 --variant-to 150 --bootstrap 20 --out "$work/mean.tsv" || fail "mean: exit status"
near "$(row "$work/mean.tsv" 'N_c (A 3 %)' base)" 0.515 1e-9 || fail "mean: base $(row "$work/mean.tsv" 'N_c (A 3 %)' base), expected 0.515"
near "$(row "$work/mean.tsv" 'N_c (A 3 %)' shift)" 0.25 1e-9 || fail "mean: shift $(row "$work/mean.tsv" 'N_c (A 3 %)' shift), expected 0.25"
near "$(row "$work/mean.tsv" 'N_c (A 3 %)' shift_error)" 0 1e-9 || fail "mean: the shift's error is $(row "$work/mean.tsv" 'N_c (A 3 %)' shift_error), expected 0"
# the base's own error: the bootstrap standard deviation of a mean of 4 runs drawn
# from 0.50 .. 0.53, sqrt(1.25e-4 / 4) = 0.00559 (2000 replicas: to about 2 %)
"$budget" mean --name N_c --y N_c --base "$work/nc.tsv" --variant "$work/nc2.tsv" --base-from 50 --base-to 150 \
  --variant-from 50 --variant-to 150 --bootstrap 2000 --out "$work/mean-error.tsv" || fail "mean, 2000 replicas: exit status"
near "$(row "$work/mean-error.tsv" N_c base_error)" 0.00559 0.00028 ||
  fail "mean: the base's bootstrap error is $(row "$work/mean-error.tsv" N_c base_error), expected 0.00559 (+- 5 %)"

# k of Eq. 13: mu(t) = -(1/k) (1/t) E_{0.8,0}[-(t/20)^0.8] with k = 2 (base) and 2.5
# (variant), four runs, beside the rho(t) of tau 20, alpha 0.8; mu at t < 5 is 9,
# which would show if the mobility law were not fitted from fit's first tap
mu() {
  awk 'BEGIN { for (t = 1; t <= 200; ++t) printf "%.17g\n", -(t / 20) ^ 0.8 }' | "$fit" mlf --alpha 0.8 --beta 0 |
    awk -v k="$1" '{ e[NR] = $1 } END { print "run\ttap\tmobility"; for (r = 0; r < 4; ++r) for (t = 1; t <= 200; ++t)
      printf "%d\t%d\t%.15g\n", r, t, t < 5 ? 9 : -e[t] / (k * t) * (1 + 1e-3 * (r - 1.5) * ((t % 3) - 1)) }'
}
mu 2 > "$work/mu2.tsv"
mu 2.5 > "$work/mu25.tsv"
"$budget" mobility --base "$work/base.tsv" --variant "$work/base.tsv" --base-mu "$work/mu2.tsv" --variant-mu "$work/mu25.tsv" \
  --base-from 5 --variant-from 5 --bootstrap 10 --out "$work/k.tsv" || fail "mobility: exit status"
near "$(row "$work/k.tsv" k base)" 2 0.01 || fail "mobility: k = $(row "$work/k.tsv" k base), expected 2"
near "$(row "$work/k.tsv" k shift)" 0.5 0.01 || fail "mobility: k shifted by $(row "$work/k.tsv" k shift), expected 0.5"
echo "mean: shift $(row "$work/mean.tsv" 'N_c (A 3 %)' shift) (0.25); mobility: k $(row "$work/k.tsv" k base) -> +$(row "$work/k.tsv" k shift) (2 -> +0.5)"

# the power law through four scenes, tau = 40 xi^(-3/4) (gamma = 1.5); the variant's tau 10 % longer
args=()
for xi in 0.5 1 2 4; do
  t=$(awk -v x=$xi 'BEGIN { printf "%.10f", 40 * x ^ -0.75 }')
  runs "$t" 0 > "$work/p$xi.tsv"
  runs "$(awk -v t="$t" 'BEGIN { printf "%.10f", 1.1 * t }')" 0 > "$work/q$xi.tsv"
  args+=(--scene "$xi:$work/p$xi.tsv:$work/q$xi.tsv")
done
"$budget" power "${args[@]}" --base-from 5 --variant-from 5 --bootstrap 10 --out "$work/power.tsv" || fail "power: exit status"
near "$(row "$work/power.tsv" K base)" 40 0.05 || fail "power: K = $(row "$work/power.tsv" K base), expected 40"
near "$(row "$work/power.tsv" K shift)" 4 0.05 || fail "power: K shifted by $(row "$work/power.tsv" K shift), expected 4"
near "$(row "$work/power.tsv" gamma shift)" 0 0.005 || fail "power: gamma shifted by $(row "$work/power.tsv" gamma shift), expected 0"
echo "power: K $(row "$work/power.tsv" K base) -> +$(row "$work/power.tsv" K shift), gamma $(row "$work/power.tsv" gamma base) -> $(row "$work/power.tsv" gamma shift)"

# bad input: exit status 2, the message names the cause, nothing written
bad() {  # bad WHAT EXPECTED_TEXT ARGS...
  local what=$1 text=$2; shift 2
  rm -f "$work/bad.tsv"
  "$budget" "$@" --out "$work/bad.tsv" 2> "$work/err"; local status=$?
  [ "$status" = 2 ] || fail "$what: exit status $status, expected 2"
  grep -q "$text" "$work/err" || fail "$what: the message does not say '$text': $(cat "$work/err")"
  [ ! -e "$work/bad.tsv" ] || fail "$what: wrote its output"
}
awk 'NR == 1 || $1 != 3' "$work/base.tsv" > "$work/three.tsv"
bad "unpaired runs" "the same runs" shift "${common[@]}" --variant "$work/three.tsv"
bad "no range" "base-from is required" mean --name N_c --y N_c --base "$work/nc.tsv" --variant "$work/nc2.tsv" --variant-from 50
bad "unknown law" "option --model" shift --model nope --base "$work/base.tsv" --variant "$work/base.tsv" --base-from 5 --variant-from 5
bad "missing file" "missing.tsv" shift "${common[@]}" --variant "$work/missing.tsv"
bad "two scenes" "at least 3" power --scene "1:$work/p1.tsv:$work/q1.tsv" --scene "2:$work/p2.tsv:$work/q2.tsv" --base-from 5 --variant-from 5
bad "bad scene" "XI:BASE.tsv:VARIANT.tsv" power --scene "1:$work/p1.tsv" --base-from 5 --variant-from 5
awk 'NR == 1 || $1 != 3' "$work/mu2.tsv" > "$work/mu-three.tsv"
bad "unpaired mu" "the same runs" mobility --base "$work/base.tsv" --variant "$work/base.tsv" --base-mu "$work/mu2.tsv" \
  --variant-mu "$work/mu-three.tsv" --base-from 5 --variant-from 5
bad "mean out of range" "no point with tap in the reading's range (tap >= 300" mean --name N_c --y N_c --base "$work/nc.tsv" --variant "$work/nc2.tsv" --base-from 300 --variant-from 50
bad "unknown weights" "sem or uniform" shift "${common[@]}" --variant "$work/base.tsv" --variant-weights equal
bad "shift out of range" "no point with tap in the reading's range" shift --model mittag-leffler --base "$work/base.tsv" \
  --variant "$work/base.tsv" --base-from 500 --variant-from 5
bad "one xi twice" "xi 1 is given twice" power --scene "1:$work/p1.tsv:$work/q1.tsv" --scene "1:$work/p2.tsv:$work/q2.tsv" \
  --scene "2:$work/p4.tsv:$work/q4.tsv" --base-from 5 --variant-from 5
bad "xi above 100 %" "XI (percent): expected a number in" power --scene "150:$work/p1.tsv:$work/q1.tsv" \
  --scene "1:$work/p2.tsv:$work/q2.tsv" --scene "2:$work/p4.tsv:$work/q4.tsv" --base-from 5 --variant-from 5
awk 'NR == 2 { print } { print }' "$work/base.tsv" > "$work/duprow.tsv"
bad "a row twice" "holds tap = .* twice" shift --model mittag-leffler --base "$work/duprow.tsv" --variant "$work/base.tsv" \
  --base-from 5 --variant-from 5
cp "$work/base.tsv" "$work/own.tsv"
"$budget" shift --model mittag-leffler --base "$work/own.tsv" --variant "$work/base.tsv" --base-from 5 --variant-from 5 \
  --out "$work/own.tsv" 2> "$work/err" && fail "out = base: exit status 0"
grep -q "is also an input" "$work/err" || fail "out = base: the message does not say so: $(cat "$work/err")"
cmp -s "$work/own.tsv" "$work/base.tsv" || fail "out = base: the base reading was overwritten"
echo "bad input: 14 cases refused with status 2, nothing written"
