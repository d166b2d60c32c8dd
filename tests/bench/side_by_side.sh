#!/usr/bin/env bash
# This engine against a base engine, side by side (`make bench`; the base is
# the engine of commit BENCH_BASE of the Makefile): both benchmarks run on the
# same workloads (the standard scene, grains A at 3 % and grains B at 0.1 %,
# 20 taps each), interleaved round by round so that the machine's load falls
# on both alike; prints the median over the rounds of events per second and
# CPU ms per tap of each, their ratios, and whether both made the same
# events (the same bits: the same events per tap).
#
# usage: side_by_side.sh NEW_BENCH OLD_BENCH [--long]
#   NEW_BENCH  this build's tests/engine_bench
#   OLD_BENCH  the base engine's (make bench builds it from commit BENCH_BASE)
#   --long     10 rounds instead of 3
set -euo pipefail
new=$1 old=$2
rounds=3
[ "${3:-}" = --long ] && rounds=10
for b in "$new" "$old"; do
  [ -x "$b" ] || { echo "side_by_side: $b is not an executable benchmark (make build; make bench builds it)" >&2; exit 2; }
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
awk '
  / events\/tap / {
    name = substr($0, 1, index($0, "events/tap") - 1); sub(/ +$/, "", name)
    name = (FILENAME ~ /\/old\./ ? "base: " : "this: ") name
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
    printf "\n%-40s %12s %14s %10s %16s\n", "engine: workload, model", "events/tap", "collisions/tap", "M events/s", "CPU ms/tap"
    for (k = 1; k <= n; ++k) {
      x = order[k]; R[x] = median(rate, x, nr[x]); T[x] = median(ms, x, nm[x])
      printf "%-40s %12d %14d %10.2f %16.1f\n", x, ev[x], co[x], R[x], T[x]
    }
    printf "\nratios, this engine / the base (medians of the rounds):\n"
    for (k = 1; k <= n; ++k) {
      x = order[k]; if (x !~ /^this: /) continue
      w = x; sub(/^this: /, "", w); b = "base: " w
      if (b in R) printf "  %-34s events/s %.3f, CPU per tap %.3f, %s\n", w, R[x] / R[b], T[x] / T[b], ev[x] == ev[b] && co[x] == co[b] ? "the same events and collisions per tap" : "OTHER EVENTS: the results differ"
    }
  }' "$out"/old.* "$out"/new.*
