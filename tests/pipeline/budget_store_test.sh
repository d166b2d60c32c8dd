#!/usr/bin/env bash
# The committed uncertainty budget is whole and current: on a copy of nothing
# but its store (figures/budget-paper/shifts, creep.tsv) and the archive (no
# run files), the budget's page is drawn without simulating, analysing or
# computing a shift, and its tables equal the committed ones. Then the keys:
# a stored result whose key line names other inputs, or a changed option of
# the budget, makes exactly the results it concerns "to compute"; one made by
# other code is kept, and the current code makes a stored result again byte
# for byte.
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
# (kept: the results stored under the key the plan gives, of this code or another)
kept() { grep -E '^(stored |older code )' "$work/status" || true; }
status > "$work/status"
total=$(kept | wc -l)
! grep -q '^to compute' "$work/status" || { grep '^to compute' "$work/status"; echo "FAIL: results not stored"; exit 1; }
# one result whose key line is another's: that one (and only it) is to compute
victim="$work/figures/shifts/A-xi3.walls6.tsv"
sed -i '1s/.*/# key 0000000000000000/' "$victim"
status > "$work/status"
[ "$(grep -c '^to compute' "$work/status")" = 1 ] && grep -q "^to compute $victim\$" "$work/status" ||
  { cat "$work/status"; echo "FAIL: a result stored under another key is not (only) the one to compute"; exit 1; }
# another number of bootstrap replicas is another command: every shift is to compute, the creep is not
status BUDGET_BOOTSTRAP=7 > "$work/status"
[ "$(kept | wc -l)" = 1 ] && kept | grep -qE "^(stored  *|older code )$work/figures/creep.tsv\$" ||
  { cat "$work/status"; echo "FAIL: BUDGET_BOOTSTRAP=7 did not make every shift (and only them) to compute"; exit 1; }
echo "keys: all $total results stored; a foreign key line and another bootstrap count make exactly theirs to compute"

# Code: a result made by other code is kept ("older code"), and made again
# under BUDGET_RECOMPUTE=code.
cp "$repo/figures/budget-paper/shifts/A-xi3.walls6.tsv" "$victim"
sed -i '2s/.*/# code 0000000000000000/' "$victim"
status > "$work/status"
grep -q "^older code $victim\$" "$work/status" && ! grep -q '^to compute' "$work/status" ||
  { cat "$work/status"; echo "FAIL: a result made by other code is not kept as older code"; exit 1; }
status BUDGET_RECOMPUTE=code > "$work/status"
grep -q "^to compute $victim\$" "$work/status" && ! grep -q '^older code' "$work/status" ||
  { cat "$work/status"; echo "FAIL: BUDGET_RECOMPUTE=code does not make the results of older code again"; exit 1; }
echo "code: a result of other code is kept as older code, and made again under BUDGET_RECOMPUTE=code"

# The current code makes a stored result again, byte for byte: grains B's own
# error of the power law (its inputs are archived), whatever code the store
# says made it.
sample=power-B.own
rm "$work/figures/shifts/$sample.tsv"
start=$(date +%s)
make -s -C "$repo" -j2 "$work/figures/shifts/$sample.tsv" budget-stored "${vars[@]}" > "$work/log" 2>&1 ||
  { tail -30 "$work/log"; echo "FAIL: make $sample"; exit 1; }
cmp -s <(sed 2d "$work/figures/shifts/$sample.tsv") <(sed 2d "$repo/figures/budget-paper/shifts/$sample.tsv") ||
  { diff "$work/figures/shifts/$sample.tsv" "$repo/figures/budget-paper/shifts/$sample.tsv"
    echo "FAIL: the current code makes $sample otherwise than the stored one: the code changed its numbers;"
    echo "      make budget BUDGET_RECOMPUTE=code makes every result again (paper/pipeline.md, The uncertainty budget)"; exit 1; }
echo "the current code makes $sample again in $(( $(date +%s) - start )) s, equal to the stored one but for its code line"
