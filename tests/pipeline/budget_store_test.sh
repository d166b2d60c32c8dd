#!/usr/bin/env bash
# The committed uncertainty budget is whole and current: on a copy of nothing
# but its store (figures/budget-paper/shifts, creep.tsv) and the archive (no
# run files), the budget's page is drawn without simulating, analysing or
# computing a shift, and its tables equal the committed ones. Then the keys:
# a stored result whose key line names other inputs, or a changed option of
# the budget, makes exactly the results it concerns "to compute".
# Skipped (status 77) while the repository holds no archive.
set -euo pipefail
repo=$1 build=$2
if [ ! -f "$repo/data/archive/SHA256SUMS" ]; then
  echo "SKIPPED: $repo/data/archive holds no archive yet"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/figures"
cp -r "$repo/figures/budget-paper/shifts" "$repo/figures/budget-paper/creep.tsv" "$work/figures/"
vars=(SCALE=paper SCENES_DIR=data/budget BUILD="$build" PLAN_DIR="$work/plan" ARCHIVE_DIR=data/archive MODEL=
      RUNS_DIR="$work/no-runs" ARCHIVE_UNPACKED="$work/unpacked" FIT_CACHE="$work/fit-cache"
      FIG_OUT="$work/figures" FIG_WORK="$work/work" BUDGET_PAGE="$work/budget-paper.md")
start=$(date +%s)
make -s -C "$repo" -j2 budget-page "${vars[@]}" > "$work/log" 2>&1 ||
  { tail -30 "$work/log"; echo "FAIL: make budget-page from the store"; exit 1; }
echo "the budget's page from the store and the archive in $(( $(date +%s) - start )) s"
if grep -E '^(run|analyse) |^budget  +([AB]-|grains|the slow)' "$work/log"; then echo "FAIL: drawing the budget from its store computed the lines above"; exit 1; fi
for t in budget.tsv budget-holds.tsv budget-ends.tsv; do
  cmp -s "$work/figures/$t" "$repo/figures/budget-paper/$t" ||
    { diff "$work/figures/$t" "$repo/figures/budget-paper/$t" | head; echo "FAIL: $t drawn from the store differs from the committed one"; exit 1; }
done
rows=$(($(wc -l < "$work/figures/budget.tsv") - 1))
[ "$rows" -ge 100 ] || { echo "FAIL: only $rows rows in the budget's table"; exit 1; }
echo "budget.tsv ($rows rows), budget-holds.tsv and budget-ends.tsv equal the committed ones"

status() { make -s -C "$repo" budget-stored "${vars[@]}" "$@" 2> "$work/status.err" | grep -v '^tapsim:' || true; }
status > "$work/status"
total=$(grep -c '^stored ' "$work/status")
! grep -q '^to compute' "$work/status" || { grep '^to compute' "$work/status"; echo "FAIL: results not stored"; exit 1; }
# one result whose key line is another's: that one (and only it) is to compute
victim="$work/figures/shifts/A-xi3.walls6.tsv"
sed -i '1s/.*/# key 0000000000000000/' "$victim"
status > "$work/status"
[ "$(grep -c '^to compute' "$work/status")" = 1 ] && grep -q "^to compute $victim\$" "$work/status" ||
  { cat "$work/status"; echo "FAIL: a result stored under another key is not (only) the one to compute"; exit 1; }
# another number of bootstrap replicas is another command: every shift is to compute, the creep is not
status BUDGET_BOOTSTRAP=7 > "$work/status"
[ "$(grep -c '^stored ' "$work/status")" = 1 ] && grep -q "^stored  *$work/figures/creep.tsv\$" "$work/status" ||
  { cat "$work/status"; echo "FAIL: BUDGET_BOOTSTRAP=7 did not make every shift (and only them) to compute"; exit 1; }
echo "keys: all $total results stored; a foreign key line and another bootstrap count make exactly theirs to compute"
