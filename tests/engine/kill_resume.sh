#!/usr/bin/env bash
# A `tap` killed (SIGKILL) at random moments and restarted until done gives
# the results of a run that was never interrupted (equal results digests):
# equal disks, and a mixture between periodic sides on a rough floor (whose
# bodies the resumed tap reads from the run file).
set -euo pipefail
bin=$1 scene=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin/settle" --scene "$scene" --run 0 --out "$work/whole.db"
"$bin/tap" "$work/whole.db"
"$bin/settle" --scene "$scene" --run 0 --out "$work/killed.db"
taps=$(sqlite3 "$work/whole.db" "SELECT max(tap) FROM taps")
kills=0
for delay in 0.05 0.11 0.02 0.17 0.08 0.13 0.03 0.3 0.5 1 2 4; do
  "$bin/tap" "$work/killed.db" & pid=$!
  sleep "$delay"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
  [ "$(sqlite3 "$work/killed.db" "SELECT max(tap) FROM taps")" = "$taps" ] && break
done
"$bin/tap" "$work/killed.db"
a=$("$bin/runinfo" "$work/whole.db" --digest) b=$("$bin/runinfo" "$work/killed.db" --digest)
echo "killed $kills times; digests $a / $b"
[ "$kills" -ge 2 ] || { echo "FAIL: the run finished before it could be killed twice"; exit 1; }
[ "$a" = "$b" ] || { echo "FAIL: the resumed run differs from the uninterrupted one"; exit 1; }
