#!/usr/bin/env bash
# The committed paper-scale figures match the archive: on a copy of nothing
# but the archive (no run files), make figures SCALE=paper draws every figure
# without simulating, each data file equals the committed one under
# figures/paper/, and the report equals paper/paper.md (but for where its
# figures are: it holds nothing of the checkout, so a fresh clone's make
# figures leaves git status clean), and every fit is read from the archive's
# fits/ (none computed, which would cost a fresh clone about 20 min); then
# `make -n figures` lists no work.
# Skipped (status 77) while the repository holds no archive.
set -euo pipefail
repo=$1 build=$2
archive="$repo/data/archive"
if [ ! -f "$archive/SHA256SUMS" ]; then
  echo "SKIPPED: $archive holds no archive yet (make archive SCALE=paper makes it)"
  exit 77
fi
(cd "$archive" && sha256sum -c --quiet SHA256SUMS) || { echo "FAIL: sha256sum -c $archive/SHA256SUMS"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
start=$(date +%s)
vars=(SCALE=paper BUILD="$build" RUNS_DIR="$work/no-runs" PLAN_DIR="$work/plan" FIG_OUT="$work/figures"
      FIG_WORK="$work/work" REPORT="$work/paper.md" ARCHIVE_UNPACKED="$work/unpacked" FIT_CACHE="$work/fit-cache")
make -s -C "$repo" -j2 figures "${vars[@]}" \
  > "$work/log" 2>&1 || { tail -30 "$work/log"; echo "FAIL: make figures SCALE=paper from the archive"; exit 1; }
echo "paper-scale figures and report from the archive in $(( $(date +%s) - start )) s"
"$(dirname "$0")/nothing_to_do.sh" "$repo" figures "${vars[@]}"
if grep -q '^run ' "$work/log"; then echo "FAIL: drawing from the archive simulated:"; grep '^run ' "$work/log" | head; exit 1; fi
# (a fit read from the archive is not written to FIT_CACHE: what is there was
# fitted, which a bump of the fit version, which names every cached fit,
# causes for all of them)
fitted=0
[ ! -d "$work/fit-cache" ] || fitted=$(find "$work/fit-cache" -name '*.json' | wc -l)
if [ "$fitted" -gt 0 ]; then
  echo "FAIL: $fitted fits were computed instead of read from $archive/fits: the fit version (fit/VERSION)"
  echo "      or a fit's input changed since they were made; refresh them (make archive-fits), then commit"
  echo "      data/archive and paper/paper.md"
  exit 1
fi
echo "every fit read from $archive/fits"
n=0
for f in "$work"/figures/*.tsv; do
  committed="$repo/figures/paper/$(basename "$f")"
  [ -f "$committed" ] || { echo "FAIL: $committed is not committed"; exit 1; }
  cmp -s "$f" "$committed" || { echo "FAIL: $committed differs from the one drawn from the archive"; exit 1; }
  n=$((n + 1))
done
[ "$n" -ge 11 ] || { echo "FAIL: only $n data files drawn"; exit 1; }
echo "all $n committed data files of figures/paper equal those drawn from the archive"
# (a file of the checkout, as the budget's figure, is named relative to the
# report: from $work, the checkout's path; from paper/, ..)
checkout=$(realpath --relative-to="$work" "$repo")
sed -e "s|](figures/|](../figures/paper/|" -e "s|\`$work/figures/|\`figures/paper/|" -e "s|]($checkout/|](../|" \
  "$work/paper.md" > "$work/paper.mapped.md"
cmp -s "$work/paper.mapped.md" "$repo/paper/paper.md" ||
  { diff "$work/paper.mapped.md" "$repo/paper/paper.md" | head -20; echo "FAIL: the report drawn from the archive differs from paper/paper.md"; exit 1; }
echo "the report drawn from the archive equals paper/paper.md"
