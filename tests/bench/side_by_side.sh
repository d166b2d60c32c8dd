#!/usr/bin/env bash
# The engine against the engine of the previous model version, side by side
# (`make bench`): both benchmarks run on the same workloads (the standard
# scene, grains A at 3 % and grains B at 0.1 %, 20 taps each), interleaved
# round by round so that the machine's load falls on both alike; prints the
# median over the rounds of events per second and CPU ms per tap, and the
# ratios the engine is judged by (issue: >= 2 x model 2's events per second;
# a model-4 tap of grains A at 3 % at most 1.5 x model 2's).
#
# usage: side_by_side.sh NEW_BENCH OLD_BENCH [--long]
#   NEW_BENCH  this build's tests/engine_bench
#   OLD_BENCH  the previous engine's (make engine MODEL=tapsim-model-3 builds it)
#   --long     10 rounds instead of 3
set -euo pipefail
new=$1 old=$2
rounds=3
[ "${3:-}" = --long ] && rounds=10
for b in "$new" "$old"; do
  [ -x "$b" ] || { echo "side_by_side: $b is not an executable benchmark (make build; make engine MODEL=tapsim-model-3)" >&2; exit 2; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "engine side by side: $rounds rounds, interleaved, one core each (~$((rounds * 15)) s)"
for r in $(seq 1 "$rounds"); do
  "$old" > "$out/old.$r"
  "$new" > "$out/new.$r"
  printf '  round %d/%d done\n' "$r" "$rounds" >&2
done
# Each benchmark line: "<workload>, model N   events/tap E (median)  collisions/tap C  X M events/s  median T ms/tap ..."
cat "$out"/old.* "$out"/new.* | awk '
  / events\/tap / {
    name = substr($0, 1, index($0, "events/tap") - 1); sub(/ +$/, "", name)
    for (k = 1; k <= NF; ++k) {
      if ($k == "events/tap") ev[name] = $(k + 1)
      if ($k == "collisions/tap") co[name] = $(k + 1)
      if ($k == "M" && $(k + 1) == "events/s") rate[name, ++nr[name]] = $(k - 1)
      if ($k == "ms/tap") ms[name, ++nm[name]] = $(k - 1)
    }
    if (!(name in seen)) { seen[name] = 1; order[++n] = name }
  }
  function median(a, key, m,   i, j, t, v) {
    for (i = 1; i <= m; ++i) v[i] = a[key, i]
    for (i = 2; i <= m; ++i) for (j = i; j > 1 && v[j - 1] > v[j]; --j) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
    return m % 2 ? v[(m + 1) / 2] : (v[m / 2] + v[m / 2 + 1]) / 2
  }
  END {
    printf "\n%-34s %12s %14s %10s %16s\n", "workload, model", "events/tap", "collisions/tap", "M events/s", "CPU ms/tap"
    for (k = 1; k <= n; ++k) {
      x = order[k]; R[x] = median(rate, x, nr[x]); T[x] = median(ms, x, nm[x])
      printf "%-34s %12d %14d %10.2f %16.1f\n", x, ev[x], co[x], R[x], T[x]
    }
    printf "\nratios (medians of the rounds):\n"
    for (k = 1; k <= n; ++k) {
      x = order[k]; if (x !~ /model 4/) continue
      w = x; sub(/, model 4$/, "", w)
      m2 = w ", model 2"; m3 = w ", model 3"
      if (m2 in R) printf "  %-22s events/s: model 4 / model 2 = %.2f (goal >= 2); CPU per tap: model 4 / model 2 = %.2f (goal <= 1.5)\n", w, R[x] / R[m2], T[x] / T[m2]
      if (m3 in R) printf "  %-22s events/s: model 4 / model 3 = %.2f; CPU per tap: model 4 / model 3 = %.2f (the same physics)\n", w, R[x] / R[m3], T[x] / T[m3]
    }
  }'
