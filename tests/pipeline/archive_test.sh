#!/usr/bin/env bash
# The archive round trip at smoke scale, in a scratch folder:
#  1. make figures, then make archive: entries, scenes, metadata, SHA256SUMS
#     that sha256sum -c accepts;
#  2. make figures from the archive alone (no run files): nothing simulated,
#     every figure's data file byte-identical to step 1;
#  3. make verify re-simulates every archived run: identical;
#  4. a changed archived value is found by `archive compare`;
#  5. one scene changed: only its run is simulated, the rest still come from
#     the archive;
#  6. make archive from the archive alone (no run files) re-packs nothing:
#     every entry and the metadata byte-identical, SHA256SUMS still accepted.
set -euo pipefail
repo=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
common=(SCALE=smoke BUILD="$build" ARCHIVE_DIR="$work/archive")
first=("${common[@]}" RUNS_DIR="$work/runs" PLAN_DIR="$work/plan1" FIG_OUT="$work/fig1" FIG_WORK="$work/work1"
       REPORT="$work/report1.md" ARCHIVE_UNPACKED="$work/unpacked1" ARCHIVE_WORK="$work/entries")
make -s -C "$repo" -j2 figures "${first[@]}" > "$work/log1" 2>&1 || { tail -30 "$work/log1"; fail "make figures"; }
make -s -C "$repo" -j2 archive "${first[@]}" > "$work/log-archive" 2>&1 || { tail -30 "$work/log-archive"; fail "make archive"; }
tail -1 "$work/log-archive"

# 1. what the archive holds
runs=$(ls "$work/archive/runs" | grep -c '\.db\.xz$')
scenes=$(ls "$repo/data/scenes" | grep -c '\.json$')
[ "$runs" = "$scenes" ] || fail "$runs archived runs for $scenes scenes (smoke: one run each)"
[ "$(ls "$work/archive/scenes" | wc -l)" = "$scenes" ] || fail "the archive does not hold every scene file"
(cd "$work/archive" && sha256sum -c --quiet SHA256SUMS) || fail "sha256sum -c SHA256SUMS"
[ "$(wc -l < "$work/archive/SHA256SUMS")" = "$(find "$work/archive" -type f ! -name SHA256SUMS | wc -l)" ] ||
  fail "SHA256SUMS does not list every file of the archive"
grep -q '"@context": "https://w3id.org/ro/crate/1.1/context"' "$work/archive/ro-crate-metadata.json" ||
  fail "ro-crate-metadata.json is not an RO-Crate 1.1"
[ "$(grep -c '"encodingFormat": "application/x-xz"' "$work/archive/ro-crate-metadata.json")" = "$runs" ] ||
  fail "the RO-Crate does not list every run file"
grep -q '"resourceTypeGeneral": "Dataset"' "$work/archive/datacite.json" || fail "datacite.json is not a dataset record"
echo "archive: $runs runs, $scenes scenes, metadata and SHA256SUMS consistent"

# 2. figures from the archive alone
second=("${common[@]}" RUNS_DIR="$work/no-runs" PLAN_DIR="$work/plan2" FIG_OUT="$work/fig2" FIG_WORK="$work/work2"
        REPORT="$work/report2.md" ARCHIVE_UNPACKED="$work/unpacked2")
start=$(date +%s)
make -s -C "$repo" -j2 figures "${second[@]}" > "$work/log2" 2>&1 || { tail -30 "$work/log2"; fail "figures from the archive"; }
echo "figures from the archive in $(( $(date +%s) - start )) s"
! grep -q '^run ' "$work/log2" || fail "figures from the archive simulated: $(grep '^run ' "$work/log2" | head -3)"
[ ! -e "$work/no-runs" ] || fail "figures from the archive wrote run files"
for f in "$work"/fig1/*.tsv; do
  cmp -s "$f" "$work/fig2/$(basename "$f")" || fail "$(basename "$f") from the archive differs from the one from the runs"
done
echo "all $(ls "$work"/fig1/*.tsv | wc -l) figure data files from the archive byte-identical to those from the runs"

# 3. re-simulation from the seeds
make -s -C "$repo" -j2 verify VERIFY=all "${second[@]}" > "$work/log3" 2>&1 || { tail -30 "$work/log3"; fail "make verify"; }
[ "$(grep -c '^verify .*: every archived value identical; results digest identical; analysis digest identical' "$work/log3")" = "$runs" ] ||
  { cat "$work/log3"; fail "make verify did not find every run identical"; }
tail -1 "$work/log3"

# 4. a changed value is found
entry=$(ls "$work/archive/runs" | grep '\.db\.xz$' | head -1)
run="$work/runs/${entry%%.*}.db" analysis="$work/runs/${entry%.xz}"
xz -dc "$work/archive/runs/$entry" > "$work/tampered.db"
"$build/bin/archive" compare "$work/tampered.db" "$run" --analysis "$analysis" > /dev/null ||
  fail "the untouched entry does not compare identical"
sqlite3 "$work/tampered.db" "UPDATE analysis_rho SET rho = rho * (1 + 1e-15) WHERE tap = 3"
set +e; "$build/bin/archive" compare "$work/tampered.db" "$run" --analysis "$analysis" > "$work/compare" 2>&1; status=$?; set -e
[ "$status" = 1 ] && grep -q 'DIFFER (in analysis_rho)' "$work/compare" || fail "a changed rho (1 ulp) was not found (status $status)"
echo "a changed archived value is found: $(cat "$work/compare" | sed 's/.*): //')"
# another run's analysis file is refused, naming it
other=$(ls "$work/runs" | grep -E '^[0-9a-f]+\.[0-9a-f]+\.db$' | grep -v "^${entry%%.*}\." | head -1)
set +e; "$build/bin/archive" compare "$work/tampered.db" "$run" --analysis "$work/runs/$other" > /dev/null 2> "$work/err"; status=$?; set -e
[ "$status" = 2 ] && grep -q "is the analysis of another run" "$work/err" ||
  fail "another run's analysis file was not refused (status $status): $(cat "$work/err")"

# 5. a changed scene is simulated, the others come from the archive
cp -r "$repo/data/scenes" "$work/scenes"
sed -i 's/"eps0": 0.6/"eps0": 0.61/' "$work/scenes/A-xi5.json"
third=("${common[@]}" SCENES_DIR="$work/scenes" RUNS_DIR="$work/runs3" PLAN_DIR="$work/plan3" FIG_OUT="$work/fig3"
       FIG_WORK="$work/work3" REPORT="$work/report3.md" ARCHIVE_UNPACKED="$work/unpacked3")
make -s -C "$repo" -j2 figures "${third[@]}" > "$work/log4" 2>&1 || { tail -30 "$work/log4"; fail "figures with one scene changed"; }
simulated=$(grep -c '^run ' "$work/log4" || true)
[ "$simulated" = 1 ] && grep -q '^run .* A-xi5 run' "$work/log4" || { grep '^run ' "$work/log4"; fail "$simulated runs simulated, expected A-xi5's only"; }
echo "one scene changed: its run simulated, $(( runs - 1 )) from the archive"

# 6. the archive re-indexed from itself: nothing simulated, analysed or packed
cp "$work/archive/SHA256SUMS" "$work/sums-before"
cp "$work/archive/ro-crate-metadata.json" "$work/crate-before"
make -s -C "$repo" -j2 archive "${second[@]}" ARCHIVE_WORK="$work/entries2" > "$work/log5" 2>&1 ||
  { tail -30 "$work/log5"; fail "make archive from the archive alone"; }
! grep -qE '^(run|analyse|pack) ' "$work/log5" || fail "re-indexing the archive made: $(grep -E '^(run|analyse|pack) ' "$work/log5" | head -3)"
[ ! -e "$work/no-runs" ] || fail "re-indexing the archive wrote run files"
diff <(grep ' runs/' "$work/sums-before") <(grep ' runs/' "$work/archive/SHA256SUMS") > /dev/null ||
  fail "re-indexing changed archived entries"
cmp -s "$work/crate-before" "$work/archive/ro-crate-metadata.json" ||
  fail "the metadata from the archived entries differs from the metadata from the packed ones"
(cd "$work/archive" && sha256sum -c --quiet SHA256SUMS) || fail "sha256sum -c SHA256SUMS after re-indexing"
echo "re-indexed from the archive alone: $runs entries kept byte-identical, the metadata identical"
