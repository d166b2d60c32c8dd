#!/usr/bin/env bash
# Every committed budget result keeps its key (stages/budget/Store.h): with
# the paper scale's budget variables, (1) `make -n budget-shifts` lists no
# work; (2) `budget store status` finds every file of the store and the creep
# under the key the plan gives (none to compute, none without a rule); (3)
# each of those keys, the SHA-256 of the plan's identity without the build's
# folders, is also what the shell's sha256sum gives for that text, byte for
# byte. Nothing is written in the repository (the plan and the work files go
# to the build folder). Skipped (status 77) while the repository holds no archive.
set -euo pipefail
repo=$1 build=$2
if [ ! -f "$repo/data/archive/SHA256SUMS" ]; then
  echo "SKIPPED: $repo/data/archive holds no archive yet"
  exit 77
fi
out=figures/budget-paper
vars=(SCALE=paper SCENES_DIR=data/budget BUILD="$build" PLAN_DIR="$build/plan/budget-keys" ARCHIVE_DIR=data/archive MODEL=
      FIG_OUT="$out" FIG_WORK="$build/figures/budget-keys")
"$repo/tests/pipeline/nothing_to_do.sh" "$repo" budget-shifts "${vars[@]}"

status=$(make -s -C "$repo" budget-stored "${vars[@]}" | grep -v '^tapsim:')
stored=$(cd "$repo" && ls "$out"/shifts/*.tsv "$out"/creep.tsv)
if grep -E '^(to compute|no rule)' <<< "$status"; then echo "FAIL: the results above lost their keys"; exit 1; fi
kept=$(grep -E '^(stored |older code )' <<< "$status" | sed -E 's/^(stored +|older code )//' | sort)
[ "$kept" = "$(sort <<< "$stored")" ] ||
  { diff <(echo "$kept") <(sort <<< "$stored") | head; echo "FAIL: the store's files and the results kept differ"; exit 1; }
echo "budget store status: all $(wc -l <<< "$kept") stored results under the key the plan gives"

# The same keys by the shell, from the plan's text (budget.mk, BUDGET_PLAN).
plan="$build/figures/budget-keys/budget/store-plan.txt"
mapfile -t folders < <(sed -n 's/^folder //p' "$plan")
checked=0
while IFS= read -r line; do
  rest=${line#result } file=${rest%% *}
  identity=${rest#* } identity=${identity#* }
  for f in "${folders[@]}"; do identity=${identity//"$f"/}; done
  key=$(printf '%s' "$identity" | sha256sum | cut -c1-16)
  read -r _ _ stored_key < "$repo/$file"
  [ "$key" = "$stored_key" ] || { echo "FAIL: $file: stored key $stored_key, the plan's identity gives $key"; exit 1; }
  checked=$((checked + 1))
done < <(grep '^result ' "$plan")
[ "$checked" = "$(wc -l <<< "$stored")" ] || { echo "FAIL: $checked results planned, $(wc -l <<< "$stored") stored"; exit 1; }
echo "sha256sum of each planned identity: all $checked keys equal the stored ones"
