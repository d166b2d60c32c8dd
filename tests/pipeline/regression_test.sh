#!/usr/bin/env bash
# Regression tests of the pipeline, archive and stage options (issue 16: a
# bad-input and fault audit; issue 33: cases N1-N9). One case per defect, each a CTest test of its
# own (label `regression`, tests/CMakeLists.txt):
#   regression_test.sh CASE REPO BUILD
# Each case works in a scratch folder on tiny scenes (tests/data/dag-scenes:
# 150 disks, 3 taps) and asserts what the tool answers: exit status, the
# message (file, key or option named, what to do) and that nothing is
# half-written.
set -uo pipefail
case_=$1 repo=$2 build=$3
bin=$build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL ($case_): $*"; exit 1; }

# expect STATUS PATTERN CMD...: CMD exits with STATUS and its output matches
# the extended regular expression PATTERN.
expect() {
  local status=$1 pattern=$2; shift 2
  local out got
  out=$("$@" 2>&1); got=$?
  [ "$got" = "$status" ] || fail "$* exited $got, expected $status: $out"
  grep -qE -- "$pattern" <<< "$out" || fail "$*: the message does not match '$pattern': $out"
}

# make_ ARGS...: make in the repository on scratch folders (none shared with
# another test, which may run at the same time), at smoke scale.
make_() {
  make -s -C "$repo" SCALE=smoke BUILD="$build" SCENES_DIR="$work/scenes" RUNS_DIR="$work/runs" \
       PLAN_DIR="$work/plan" VERIFY_WORK="$work/verify" "$@"
}

# One run file of a tiny scene, analysed: $work/run.db, its scene $work/scene.json.
analysed_run() {
  sed '/"scales"/,$d' "$repo/tests/data/dag-scenes/small-a.json" | sed '$ s/,$//' > "$work/scene.json"
  echo '}' >> "$work/scene.json"
  "$bin/settle" --scene "$work/scene.json" --run 0 --out "$work/run.db" > /dev/null &&
    "$bin/tap" "$work/run.db" 2> /dev/null && "$bin/analyse" "$work/run.db" --scene "$work/scene.json" ||
    fail "could not make an analysed run of $work/scene.json"
}

# A small archive of the two dag scenes (small-a: 2 runs, small-b: 1) at
# $work/archive, made by the Makefile's own targets from analysed runs.
small_archive() {
  cp -r "$repo/tests/data/dag-scenes" "$work/scenes"
  make_ -j2 archive-entries archive-index ARCHIVE_DIR="$work/archive" ARCHIVE_WORK="$work/entries" \
    > "$work/archive.log" 2>&1 || { cat "$work/archive.log"; fail "make archive-entries archive-index"; }
  [ "$(ls "$work/archive/runs" | wc -l)" = 3 ] || fail "the small archive does not hold 3 entries"
}
verify_() {
  make_ -j2 verify ARCHIVE_DIR="$work/archive" ARCHIVE_UNPACKED="$work/unpacked" "$@"
}

# A smoke-scale archive of the study's scenes (data/scenes) with its fits, as
# make archive makes it, at $work/archive; `paper` holds the make variables
# that read it.
paper=(SCALE=smoke BUILD="$build" ARCHIVE_DIR="$work/archive" RUNS_DIR="$work/runs" PLAN_DIR="$work/plan"
       FIG_OUT="$work/figures" FIG_WORK="$work/figwork" REPORT="$work/report.md" ARCHIVE_UNPACKED="$work/unpacked"
       ARCHIVE_WORK="$work/entries" FIT_CACHE="$work/fit-cache" VERIFY_WORK="$work/verify")
smoke_archive() {
  make -s -C "$repo" -j2 archive "${paper[@]}" > "$work/archive.log" 2>&1 || { tail -30 "$work/archive.log"; fail "make archive"; }
}

case $case_ in
F1)  # make verify VERIFY=all re-simulates runs of index >= 1 (their scene gives enough runs)
  small_archive
  verify_ VERIFY=all > "$work/verify.log" 2>&1 || { cat "$work/verify.log"; fail "make verify VERIFY=all"; }
  grep -q 'small-a run 2/2, taps 0..3: every archived value identical; results digest identical; analysis digest identical' \
    "$work/verify.log" || { cat "$work/verify.log"; fail "run 2 of small-a was not re-simulated identical"; }
  [ "$(grep -c 'results digest identical; analysis digest identical' "$work/verify.log")" = 3 ] ||
    { cat "$work/verify.log"; fail "not every run re-simulated in full"; }
  ;;

F2)  # plain make verify says what it checked and finds what its checksums alone miss
  small_archive
  verify_ > "$work/verify.log" 2>&1 || { cat "$work/verify.log"; fail "make verify on an untouched archive"; }
  # 7 files: 3 entries, 2 scenes, datacite.json, ro-crate-metadata.json
  for said in 'SHA256SUMS lists 7 files, 7 of them present with that SHA-256; the folder holds 7 files besides it' \
              'ro-crate-metadata.json records 3 entries, 3 of them with the SHA-256 and size of the file' \
              '3 entries for the 3 runs of the 2 scenes in scenes/; 3 of them named by the hash' \
              '2 of 3 archived runs re-simulated from their seeds .*the other runs and taps are checked by their checksums only'; do
    grep -qE "$said" "$work/verify.log" || { cat "$work/verify.log"; fail "make verify does not say: $said"; }
  done
  cp -r "$work/archive" "$work/pristine"
  restore() { rm -rf "$work/archive"; cp -r "$work/pristine" "$work/archive"; }
  # a value changed in the run the sample does not re-simulate, SHA256SUMS regenerated
  sample=" $(sed -n 's/^VERIFY_SAMPLE :=//p' "$work/plan/plan.mk") "
  for v in $(sed -n 's/^VERIFY_ALL :=//p' "$work/plan/plan.mk"); do
    case $sample in *" $v "*) ;; *) hash=${v#verify-} ;; esac
  done
  entry=$(basename "$(ls "$work/archive/runs/$hash".*)")
  xz -dc "$work/archive/runs/$entry" > "$work/e.db"
  sqlite3 "$work/e.db" "UPDATE analysis_rho SET rho = rho * (1 + 1e-15) WHERE tap = 3"
  xz -9e -c "$work/e.db" > "$work/archive/runs/$entry"
  (cd "$work/archive" && find . -type f ! -name SHA256SUMS | sed 's|^\./||' | LC_ALL=C sort | xargs sha256sum > SHA256SUMS)
  expect 2 "PROBLEM runs/$entry: its SHA-256 or size is not the one ro-crate-metadata.json records" verify_
  restore
  # the entry's line deleted from SHA256SUMS
  sed -i "/$entry/d" "$work/archive/SHA256SUMS"
  expect 2 "PROBLEM runs/$entry: not listed in SHA256SUMS" verify_
  restore
  # an unlisted extra file
  echo extra > "$work/archive/scenes/extra.txt"
  expect 2 'PROBLEM scenes/extra.txt: not listed in SHA256SUMS' verify_
  restore
  # an entry copied over another (one run counted twice)
  other=$(ls "$work/archive/runs" | grep -v "$entry" | head -1)
  cp "$work/archive/runs/$other" "$work/archive/runs/$entry"
  (cd "$work/archive" && find . -type f ! -name SHA256SUMS | sed 's|^\./||' | LC_ALL=C sort | xargs sha256sum > SHA256SUMS)
  expect 2 "PROBLEM runs/$entry: its content .* hashes to another name" verify_
  ;;

F3)  # reading an entry checks its checksum first: plan, and the rules that unpack
  small_archive
  entry=$(ls "$work/archive/runs" | head -1)
  plan_() { "$bin/plan" --scale smoke --scenes "$work/scenes" --out-dir "$work/plan2" --runs-dir "$work/runs" \
              --archive-dir "$work/archive"; }
  plan_ || fail "plan on the untouched archive"
  grep -q '^ARCHIVED_RUNS := 3$' "$work/plan2/plan.mk" || fail "plan does not read the 3 entries"
  hash=${entry%%.*}
  make_ "verify-$hash" ARCHIVE_DIR="$work/archive" ARCHIVE_UNPACKED="$work/unpacked" > "$work/v.log" 2>&1 ||
    { cat "$work/v.log"; fail "make verify-$hash of the untouched entry"; }
  cp "$work/archive/runs/$entry" "$work/entry.xz"
  printf 'x' >> "$work/archive/runs/$entry"  # changed after the checksums were written
  expect 2 "$work/archive/runs/$entry: its SHA-256 is $(sha256sum < "$work/archive/runs/$entry" | cut -c1-64), .*SHA256SUMS lists [0-9a-f]{64}: the entry is damaged or was changed; restore it" plan_
  # the rules that read an entry check it too (the entry changed after planning)
  expect 2 "$work/archive/runs/$entry: not the file .*SHA256SUMS lists .*restore it" \
    make_ "verify-$hash" ARCHIVE_DIR="$work/archive" ARCHIVE_UNPACKED="$work/unpacked"
  cp "$work/entry.xz" "$work/archive/runs/$entry"
  sed -i "/$entry/d" "$work/archive/SHA256SUMS"
  expect 2 "$work/archive/runs/$entry: not listed in .*SHA256SUMS, so it cannot be checked" plan_
  ;;

F4)  # names reach Make and the shell only from a safe alphabet; free text never
  mkdir -p "$work/scenes"
  cp "$repo/tests/data/dag-scenes/small-a.json" "$work/scenes/"
  plan_() { "$bin/plan" --scale smoke --scenes "$work/scenes" --out-dir "$work/plan" "$@"; }
  # a description holding a newline and a Make function is not read by Make, even under make -n
  sed -i 's|"description": "DAG test scene small-a"|"description": "x\\n$(shell touch '"$work"'/PWNED)"|' \
    "$work/scenes/small-a.json"
  grep -q 'PWNED' "$work/scenes/small-a.json" || fail "the description was not set"
  make_ -n runs RUNS_DIR="$work/runs-desc" > "$work/n.log" 2>&1 ||
    { cat "$work/n.log"; fail "make -n runs with a free-text description"; }
  make_ runs RUNS_DIR="$work/runs-desc" > "$work/runs.log" 2>&1 ||
    { cat "$work/runs.log"; fail "make runs with a free-text description"; }
  [ ! -e "$work/PWNED" ] || fail "the description ran a command"
  ! grep -q 'PWNED' "$work/plan/plan.mk" || fail "the description reached plan.mk"
  # scene names outside letters, digits and . _ -
  for bad in 'a`touch PWNED`' 'a b' 'a,b' "a'b" 'a;b' 'a$(X)' '-a' 'a:b' 'a#b' 'a%b' 'a"b' 'a\b'; do
    rm -f "$work/scenes/"*.json
    cp "$repo/tests/data/dag-scenes/small-a.json" "$work/scenes/$bad.json"
    expect 2 "$work/scenes/.*: the name .* holds a character Make or the shell would read.*rename the file" \
      plan_ --runs-dir "$work/runs"
    case $bad in *[\ \;:\`]*) expect 2 "rename the file" make_ runs ;; esac  # what Make itself reads first
  done
  [ ! -e "$work/PWNED" ] && [ ! -e "$repo/PWNED" ] || fail "a scene name ran a command"
  [ ! -e "$work/runs" ] || fail "a refused plan left runs"
  # two names, one Make variable
  rm -f "$work/scenes/"*.json
  cp "$repo/tests/data/dag-scenes/small-a.json" "$work/scenes/A-xi3.json"
  cp "$repo/tests/data/dag-scenes/small-b.json" "$work/scenes/A_xi3.json"
  expect 2 "A_xi3.json: its Make variable name A_xi3 is that of .*A-xi3.json .*rename one of them" \
    plan_ --runs-dir "$work/runs"
  # two files of one scene (the same runs and analysis): refused, and a
  # refused plan writes nothing (a plan that was there is left as it was)
  rm -f "$work/scenes/"*.json
  cp "$repo/tests/data/dag-scenes/small-a.json" "$work/scenes/A-xi3.json"
  plan_ --runs-dir "$work/runs" || fail "plan of one scene"
  before=$(cat "$work/plan/plan.mk" "$work/plan/A-xi3.json" | sha256sum)
  cp "$repo/tests/data/dag-scenes/small-a.json" "$work/scenes/B.json"
  expect 2 "scenes A-xi3 and B are one scene \(the same simulation and analysis" plan_ --runs-dir "$work/runs"
  rm "$work/scenes/B.json"
  sed -i 's/"seed": 1,/"seed": 99,/' "$work/scenes/A-xi3.json"
  echo '{"extends": "A-xi3.json", "N": -1}' > "$work/scenes/C.json"
  expect 2 "C.json" plan_ --runs-dir "$work/runs"
  [ "$before" = "$(cat "$work/plan/plan.mk" "$work/plan/A-xi3.json" | sha256sum)" ] ||
    fail "a refused plan rewrote the plan folder"
  rm -f "$work/scenes/C.json"
  cp "$repo/tests/data/dag-scenes/small-a.json" "$work/scenes/A-xi3.json"
  # a folder with a space (Make splits it) or a character the shell reads
  expect 2 'plan: option --runs-dir: ".*/runs dir" holds a character Make or the shell would read' \
    make_ runs RUNS_DIR="$work/runs dir"
  [ ! -e "$work/runs" ] || fail "RUNS_DIR with a space wrote to $work/runs"
  expect 2 "option --runs-dir: .* holds a character Make or the shell would read" plan_ --runs-dir "$work/r;touch $work/PWNED"
  expect 2 "option --runs-dir: .* holds a character Make or the shell would read" make_ runs RUNS_DIR="$work/r;touch $work/PWNED"
  [ ! -e "$work/PWNED" ] || fail "RUNS_DIR ran a command"
  # stray arguments
  expect 2 'plan: unexpected argument "extra"' plan_ --runs-dir "$work/runs" extra
  ;;

F9)  # a .part is resumed only if it is the run its name says
  cp -r "$repo/tests/data/dag-scenes" "$work/scenes"
  rm "$work/scenes/small-b.json"
  make_ runs > "$work/runs.log" 2>&1 || { cat "$work/runs.log"; fail "make runs"; }
  # its run files, named by the first part of its entries' names
  mapfile -t runs < <(sed -n '/^RUNS_small_a :=/,/^[A-Z]/p' "$work/plan/plan.mk" | grep -oE '[0-9a-f]+\.[0-9a-f]+\.db' |
                      sed "s#^\([0-9a-f]*\)\..*#$work/runs/\1.db#")
  [ "${#runs[@]}" = 2 ] || fail "small-a has not 2 runs: ${runs[*]}"
  # run 0 offered as the half-done run 1
  mv "${runs[1]}" "$work/run1.db"
  cp "${runs[0]}" "${runs[1]}.part"
  expect 2 "${runs[1]}.part is not the run $(basename "${runs[1]}" .db) .*delete it \(rm ${runs[1]}.part\)" make_ runs
  [ ! -e "${runs[1]}" ] || fail "another run's .part was published as ${runs[1]}"
  cmp -s "${runs[0]}" "${runs[1]}.part" || fail "the refused .part was changed"
  grep -q "is not the run" "${runs[1]}.log" || fail "the run log does not say why"
  # a file that is not a run file at all
  echo junk > "${runs[1]}.part"
  expect 2 "${runs[1]}.part is not the run .*delete it" make_ runs
  # deleted, as told: the run is made again, identical
  rm "${runs[1]}.part"
  make_ runs > "$work/runs.log" 2>&1 || { cat "$work/runs.log"; fail "make runs after deleting the .part"; }
  [ "$("$bin/runinfo" "${runs[1]}" --digest)" = "$("$bin/runinfo" "$work/run1.db" --digest)" ] ||
    fail "run 1 made again differs"
  ;;

F10)  # fit writes --curve and --out together: both or neither
  awk 'BEGIN { print "t\trho\trun"; for (r = 0; r < 2; ++r) for (t = 0; t <= 100; ++t)
               printf "%d\t%.12f\t%d\n", t, 0.84 - 0.04 * exp(-t / 20) + 1e-5 * r * ((t % 3) - 1), r }' > "$work/rho.tsv"
  "$bin/fit" --model mittag-leffler --in "$work/rho.tsv" --x t --y rho --run run --bootstrap 0 \
    --out "$work/missing/ml.json" --curve "$work/curve.tsv" > "$work/fit.log" 2>&1 &&
    fail "fit with an --out it cannot write exited 0"
  grep -q "option --out: the folder $work/missing of $work/missing/ml.json does not exist" "$work/fit.log" ||
    fail "the message does not name --out: $(cat "$work/fit.log")"
  [ ! -e "$work/curve.tsv" ] && ! ls "$work"/curve.tsv*.tmp > /dev/null 2>&1 || fail "the curve was written without its result"
  # a cached result: the same
  "$bin/fit" --model mittag-leffler --in "$work/rho.tsv" --x t --y rho --run run --bootstrap 0 --cache "$work/cache" \
    --out "$work/ml.json" --curve "$work/c1.tsv" 2> /dev/null || fail "fit into the cache"
  "$bin/fit" --model mittag-leffler --in "$work/rho.tsv" --x t --y rho --run run --bootstrap 0 --cache "$work/cache" \
    --out "$work/missing/ml.json" --curve "$work/c2.tsv" 2> /dev/null && fail "fit from the cache to a missing folder exited 0"
  [ ! -e "$work/c2.tsv" ] || fail "the cached curve was written without its result"
  ;;

F13)  # plan checks every scale of a scene file, not only the one planned
  mkdir -p "$work/scenes"
  plan_() { "$bin/plan" --scale smoke --scenes "$work/scenes" --out-dir "$work/plan" --runs-dir "$work/runs"; }
  scene() { sed "s/\"quick\": {/\"quick\": {$1/" "$repo/tests/data/dag-scenes/small-a.json" > "$work/scenes/s.json"; }
  scene '"taps": "5",'
  expect 2 "$work/scenes/s.json \(scale quick\).*taps.*\"5\"" plan_
  scene '"taps": -5,'
  expect 2 "$work/scenes/s.json \(scale quick\).*taps.*-5" plan_
  scene '"analysis": {"contacts": {"cutoffs": [3]}},'
  expect 2 "$work/scenes/s.json \(scale quick\).*cutoffs" plan_
  sed 's/"quick"/"quik"/' "$repo/tests/data/dag-scenes/small-a.json" > "$work/scenes/s.json"
  expect 2 "$work/scenes/s.json: scales.quik: unknown scale \(expected smoke, quick and paper\)" plan_
  sed 's/"quick": {/"quick": 5, "q": {/' "$repo/tests/data/dag-scenes/small-a.json" > "$work/scenes/s.json"
  expect 2 "$work/scenes/s.json: scales.q: unknown scale" plan_
  [ ! -e "$work/plan/plan.mk" ] || fail "a refused plan wrote plan.mk"
  ;;

F14)  # numbers are read whole; conflicting and unused options are refused
  analysed_run
  expect 2 'option --where tap=5abc: expected a number' \
    "$bin/collect" --table analysis_rho --x tap --y rho --where tap=5abc --out "$work/c.tsv" "$work/run.db"
  expect 2 'option --where tap=1:2x: expected a number' \
    "$bin/collect" --table analysis_rho --x tap --y rho --where tap=1:2x --out "$work/c.tsv" "$work/run.db"
  expect 2 'option --where tap=3:1: expected LOW:HIGH with LOW <= HIGH' \
    "$bin/collect" --table analysis_rho --x tap --y rho --where tap=3:1 --out "$work/c.tsv" "$work/run.db"
  expect 2 'option --x-min: expected a number' \
    "$bin/collect" --table analysis_rho --x tap --y rho --x-min ' 1' --out "$work/c.tsv" "$work/run.db"
  [ ! -e "$work/c.tsv" ] || fail "collect wrote its output on bad options"
  expect 2 'option --export: expected an integer in \[-1, [0-9]+\], got "2abc"' "$bin/runinfo" "$work/run.db" --export 2abc
  expect 2 'options --digest, --name and --export: one at a time' "$bin/runinfo" "$work/run.db" --digest --export 2
  expect 2 'option --out: only with --export TAP' "$bin/runinfo" "$work/run.db" --out "$work/p.json"
  [ ! -e "$work/p.json" ] || fail "runinfo wrote --out without --export"
  expect 2 'option --taps: expected an integer' "$bin/archtrack" --taps 2abc --out "$work/a.tsv" "$work/run.db"
  printf 't\trho\terr\n1\t0.8\t0.1\n2\t0.81\t0.1\n3\t0.82\t0.1\n' > "$work/p.tsv"
  expect 2 'option --bootstrap: the bootstrap is over runs; it needs --run' \
    "$bin/fit" --model power --in "$work/p.tsv" --x t --y rho --bootstrap 5 --out "$work/f.json"
  expect 2 'options --run and --sigma: not together' \
    "$bin/fit" --model power --in "$work/p.tsv" --x t --y rho --run t --sigma err --out "$work/f.json"
  expect 2 'option --alpha: expected a number' "$bin/fit" mlf --alpha 0.5x -1
  [ ! -e "$work/f.json" ] || fail "fit wrote its output on bad options"
  ;;

F15)  # collect refuses columns it cannot read as numbers
  analysed_run
  sqlite3 "$work/run.db" "CREATE TABLE t (tap INTEGER PRIMARY KEY, v REAL, w); INSERT INTO t VALUES (0, NULL, 1), (1, NULL, 'abc')"
  expect 2 "$work/run.db: table t: every one of its 2 rows in the range asked for has a NULL in v" \
    "$bin/collect" --table t --x tap --y v --out "$work/c.tsv" "$work/run.db"
  expect 2 "$work/run.db: table t, column w: expected a number, got the text \"abc\"" \
    "$bin/collect" --table t --x tap --y w --out "$work/c.tsv" "$work/run.db"
  expect 2 "column w: expected a number, got the text" \
    "$bin/collect" --table t --x tap --y w --mean --out "$work/c.tsv" "$work/run.db"
  [ ! -e "$work/c.tsv" ] || fail "collect wrote its output"
  "$bin/collect" --table t --x tap --y w --where tap=0 --out "$work/c.tsv" "$work/run.db" || fail "a numeric row"
  [ "$(tail -1 "$work/c.tsv")" = "$(printf '0\t0\t1')" ] || fail "collect of a numeric row: $(cat "$work/c.tsv")"
  ;;

F16)  # fit param reads a fit result, or says what is wrong with it
  fitjson() { printf '{"model": "power", "converged": true, "message": "", "runs": 8, "parameters": {"K": %s}}\n' "$1" > "$work/f.json"; }
  fitjson '{"error": 1}'
  expect 2 "$work/f.json: not a fit result .*parameters.K: has no value" "$bin/fit" param "$work/f.json" K
  fitjson '{"value": "3"}'
  expect 2 "$work/f.json: not a fit result .*parameters.K.value: expected a number" "$bin/fit" param "$work/f.json" K
  fitjson '{"value": null, "error": null}'
  expect 2 "$work/f.json: parameter K: has no value" "$bin/fit" param "$work/f.json" K
  fitjson '{"value": 2, "error": "x"}'
  expect 2 "parameters.K.error: expected a number" "$bin/fit" param "$work/f.json" K --error
  fitjson '{"value": 2}'
  [ "$("$bin/fit" param "$work/f.json" K)" = 2 ] || fail "fit param of a sound result"
  [ "$("$bin/fit" param "$work/f.json" K --error)" = nan ] || fail "fit param --error of a fixed parameter"
  ;;

F21)  # a LAUNCH the shell cannot read fails the run like any failure: the FAILED line, the cause in the log
  cp -r "$repo/tests/data/dag-scenes" "$work/scenes"
  rm "$work/scenes/small-b.json"
  make_ runs LAUNCH="'" > "$work/runs.log" 2>&1 && fail "make runs with LAUNCH=\"'\" exited 0"
  grep -qE '^run  \[1/2\] small-a run 1/2  FAILED, its log: .*\.db\.log$' "$work/runs.log" ||
    fail "no FAILED line naming the run and its log: $(cat "$work/runs.log")"
  log=$(grep -m1 -oE '[^ ]+\.db\.log$' "$work/runs.log")
  grep -qiE 'unterminated|syntax error' "$log" || fail "the log does not hold the shell's message: $(cat "$log")"
  grep -q '== failed (exit status 2)' "$log" || fail "the log does not say how the run ended: $(cat "$log")"
  # a LAUNCH with quoted words still works
  make_ runs LAUNCH="env 'TAPSIM_X=a b'" > "$work/runs.log" 2>&1 || { cat "$work/runs.log"; fail "a quoted LAUNCH"; }
  ;;

F22)  # report reads only fit results
  mkdir -p "$work/fits" "$work/figures"
  for n in $(seq 1 11); do touch "$work/figures/fig$n.png"; done  # (the page links them)
  analysed_run
  printf '{"model": "mittag-leffler", "converged": false, "message": "too few points", "runs": 1, "parameters": {"tau": {"value": null}}}\n' \
    > "$work/fits/s.ml.json"
  report_() { "$bin/report" --scale smoke --out "$work/r.md" --figures "$work/figures" --fits "$work/fits" "$@" \
                --scene s "$work/run.db"; }
  report_ || fail "report of a sound (unconverged) fit"
  rm "$work/r.md"
  echo '{"a": 1}' > "$work/x.json"
  expect 2 "$work/x.json: not a fit result .*key model" report_ --extra "$work/x.json"
  echo '[1, 2]' > "$work/x.json"
  expect 2 "$work/x.json: not a fit result .*expected an object" report_ --extra "$work/x.json"
  printf '{"model": "power", "converged": true, "message": "", "parameters": {"K": {"value": "big"}}}\n' > "$work/x.json"
  expect 2 "$work/x.json: not a fit result .*parameters.K.value: expected a number" report_ --extra "$work/x.json"
  printf '{"model": "power", "converged": true, "message": "", "runs": 1, "parameters": {"K": {"value": 1, "error": 1}}}\n' \
    > "$work/fits/s.ml.json"
  expect 2 "$work/fits/s.ml.json: expected a mittag-leffler fit" report_
  [ ! -e "$work/r.md" ] || fail "report wrote its output"
  ;;

N1)  # issue 33: make verify fits every cached fit again from the archived runs; archive check reads the fits
  smoke_archive
  fits=$(ls "$work/archive/fits" | grep -c '\.json$')
  [ "$fits" -gt 10 ] || fail "the smoke archive holds only $fits fits"
  pverify() { make -s -C "$repo" -j2 verify "${paper[@]}" RUNS_DIR="$work/no-runs"; }
  pverify > "$work/verify.log" 2>&1 || { cat "$work/verify.log"; fail "make verify of the untouched archive"; }
  for said in "fits/ holds $fits fit results named by their cache keys" \
              "verify: $fits fits made again from the archived runs by the figure rules" \
              "$fits of the $fits cached fits made again from the archived runs by the figure rules, every parameter, error and curve as cached" \
              're-simulated from their seeds' 'resting on their SHA-256 only: the archived runs and taps not re-simulated'; do
    grep -qF "$said" "$work/verify.log" || { cat "$work/verify.log"; fail "make verify does not say: $said"; }
  done
  tail -1 "$work/verify.log" | grep -q 'resting on their SHA-256 only' || fail "make verify does not end saying what rests on checksums"
  [ ! -e "$work/no-runs" ] || fail "make verify simulated into RUNS_DIR"
  cp -r "$work/archive" "$work/pristine"
  restore() { rm -rf "$work/archive"; cp -r "$work/pristine" "$work/archive"; }
  sums() { (cd "$work/archive" && find . -type f ! -name SHA256SUMS | sed 's|^\./||' | LC_ALL=C sort | xargs sha256sum > SHA256SUMS); }
  # the issue's reproduction: tau of A-xi3's Mittag-Leffler fit set to 99.99, SHA256SUMS regenerated
  # (make verify fails with make's status 2, its sub-make for the fits having failed)
  # (the same series is fitted by the stretched exponential too)
  key=$(grep -l '"file": ".*/series/A-xi3.runs.tsv"' "$work/archive/fits/"*.json | xargs grep -l '"model": "mittag-leffler"' |
    head -1 | xargs basename | cut -c1-64)
  [ -n "$key" ] || fail "no cached fit of A-xi3's rho(t)"
  python3 - "$work/archive/fits/$key.json" <<'PY' || fail "could not set tau"
import json, sys
j = json.load(open(sys.argv[1]))
assert isinstance(j["parameters"]["tau"]["value"], float)
j["parameters"]["tau"]["value"] = 99.99
json.dump(j, open(sys.argv[1], "w"), indent=2)
PY
  sums
  "$bin/archive" check "$work/archive" > /dev/null || fail "archive check refused a changed value of a sound fit result"
  expect 2 "PROBLEM fits/$key.json \(mittag-leffler fit of .*series/A-xi3.runs.tsv\): parameter tau: value 99.99 cached, [0-9.]+ re-derived from the archived runs" pverify
  restore
  # a cached fit no figure rule makes again (another key: other code, options or inputs)
  other=$(ls "$work/archive/fits" | grep '\.json$' | head -1 | cut -c1-64)
  sed "s/$other/$(printf '%064d' 0)/" "$work/archive/fits/$other.json" > "$work/archive/fits/$(printf '%064d' 0).json"
  sums
  expect 2 "PROBLEM fits/$(printf '%064d' 0).json .*: not made again from the archived runs by the figure rules" pverify
  restore
  # archive check: a fit result named by another key, one without parameters, a curve without its result, a stray file
  python3 - "$work/archive/fits/$other.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); j["cache_key"] = "f" * 64; json.dump(j, open(sys.argv[1], "w"))
PY
  sums
  expect 1 "PROBLEM fits/$other.json: its cache_key f{64} is not its name" "$bin/archive" check "$work/archive"
  restore
  python3 - "$work/archive/fits/$other.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); del j["parameters"]; json.dump(j, open(sys.argv[1], "w"))
PY
  sums
  expect 1 "PROBLEM fits/$other.json: is no fit result with its input .*parameters" "$bin/archive" check "$work/archive"
  restore
  printf 'tap\trho\n' > "$work/archive/fits/$(printf '%064d' 1).curve.tsv"; echo x > "$work/archive/fits/notes.txt"
  sums
  expect 1 "PROBLEM fits/$(printf '%064d' 1).curve.tsv: the curve of $(printf '%064d' 1).json, which is no fit result" \
    "$bin/archive" check "$work/archive"
  expect 1 "PROBLEM fits/notes.txt: not a fit result <key>.json or curve <key>.curve.tsv" "$bin/archive" check "$work/archive"
  ;;

N2)  # issue 33: two make figures at once in one tree both end with exit 0 and the same outputs
  smoke_archive
  # the figures drawn alone from the archive, then twice at once in one fresh tree (its plan, unpacked
  # entries, figure work, fit cache and outputs shared), reading no run file
  from=("${paper[@]}" RUNS_DIR="$work/no-runs")
  make -s -C "$repo" figures "${from[@]}" FIG_OUT="$work/n2-alone" FIG_WORK="$work/n2-alone-work" REPORT="$work/n2-alone.md" \
    PLAN_DIR="$work/n2-alone-plan" ARCHIVE_UNPACKED="$work/n2-alone-unpacked" FIT_CACHE="$work/n2-alone-cache" > "$work/n2-alone.log" 2>&1 ||
    { tail -20 "$work/n2-alone.log"; fail "make figures from the archive"; }
  twice=("${from[@]}" FIG_OUT="$work/n2-twice" FIG_WORK="$work/n2-twice-work" REPORT="$work/n2-twice.md" PLAN_DIR="$work/n2-twice-plan"
         ARCHIVE_UNPACKED="$work/n2-twice-unpacked" FIT_CACHE="$work/n2-twice-cache")
  make -s -C "$repo" figures "${twice[@]}" > "$work/one.log" 2>&1 & one=$!
  make -s -C "$repo" figures "${twice[@]}" > "$work/two.log" 2>&1 & two=$!
  wait $one; s1=$?; wait $two; s2=$?
  [ "$s1" = 0 ] && [ "$s2" = 0 ] ||
    { tail -n 20 "$work/one.log" "$work/two.log"; fail "two make figures at once exited $s1 and $s2"; }
  ! grep -q '^run ' "$work/one.log" "$work/two.log" || fail "make figures simulated"
  n=0
  for f in "$work"/n2-alone/*.tsv "$work"/n2-alone/*.png; do
    cmp -s "$f" "$work/n2-twice/$(basename "$f")" || fail "$(basename "$f") of the two makes at once differs from the one drawn alone"
    n=$((n + 1))
  done
  [ "$n" -ge 22 ] || fail "only $n figure files drawn"
  diff <(sed "s|n2-alone|X|g" "$work/n2-alone.md") <(sed "s|n2-twice|X|g" "$work/n2-twice.md") > "$work/report.diff" ||
    fail "the report of the two makes at once differs from the one made alone: $(head -20 "$work/report.diff")"
  leftover=$(find "$work"/n2-twice* -name '*.tmp')
  [ -z "$leftover" ] || fail "temporaries left: $leftover"
  ;;

N3)  # issue 33: archive check reads every analysis table of an entry, not only taps
  small_archive
  "$bin/archive" check "$work/archive" > "$work/check.log" || { cat "$work/check.log"; fail "archive check of the untouched archive"; }
  grep -q 'with every tap of their scene in every table' "$work/check.log" || fail "archive check does not say so: $(cat "$work/check.log")"
  cp -r "$work/archive" "$work/pristine"
  entry=$(ls "$work/archive/runs" | head -1)
  # damage(SQL): the entry changed by SQL, its RO-Crate record and SHA256SUMS rewritten to match
  damage() {
    rm -rf "$work/archive" && cp -r "$work/pristine" "$work/archive"
    xz -dc "$work/archive/runs/$entry" > "$work/e.db" && sqlite3 "$work/e.db" "$1" && xz -9e -c "$work/e.db" > "$work/archive/runs/$entry"
    python3 - "$work/archive" "runs/$entry" <<'PY'
import hashlib, json, os, sys
d, id_ = sys.argv[1], sys.argv[2]
p = os.path.join(d, "ro-crate-metadata.json")
crate = json.load(open(p))
data = open(os.path.join(d, id_), "rb").read()
for e in crate["@graph"]:
    if e.get("@id") == id_:
        e["sha256"], e["contentSize"] = hashlib.sha256(data).hexdigest(), str(len(data))
json.dump(crate, open(p, "w"), indent=2)
PY
    (cd "$work/archive" && find . -type f ! -name SHA256SUMS | sed 's|^\./||' | LC_ALL=C sort | xargs sha256sum > SHA256SUMS)
  }
  damage "DELETE FROM analysis_rho WHERE tap = 2"
  expect 1 "PROBLEM runs/$entry: its table analysis_rho holds no row at tap 2 \(it keeps every analysed tap 0..3\)" \
    "$bin/archive" check "$work/archive"
  damage "DELETE FROM analysis_contacts WHERE tap = 1 AND cutoff = (SELECT max(cutoff) FROM analysis_contacts)"
  expect 1 "PROBLEM runs/$entry: its table analysis_contacts holds [0-9]+ rows at one tap and [0-9]+ at another" \
    "$bin/archive" check "$work/archive"
  damage "DELETE FROM analysis_contacts WHERE tap = 3"
  expect 1 "PROBLEM runs/$entry: its table analysis_contacts holds no row at tap 3" "$bin/archive" check "$work/archive"
  damage "DROP TABLE analysis_contacts"
  expect 1 "PROBLEM runs/$entry: lacks table analysis_contacts" "$bin/archive" check "$work/archive"
  damage "INSERT INTO analysis_rho SELECT 7, rho, disks_in_window, packing_height FROM analysis_rho WHERE tap = 3"
  expect 1 "PROBLEM runs/$entry: its table analysis_rho holds a row at tap 7, which the entry does not keep" \
    "$bin/archive" check "$work/archive"
  # the damage is in the analysis alone: the checksums and the taps table agree with it
  grep -q "SHA256SUMS lists 7 files, 7 of them present" <<< "$("$bin/archive" check "$work/archive")" ||
    fail "the damaged archive's checksums do not match (the test would prove nothing)"
  ;;

N5)  # issue 33: a NUL byte anywhere in a JSON file is refused with its offset, nothing written
  analysed_run
  size=$(stat -c %s "$work/scene.json")
  cp "$work/scene.json" "$work/nul.json"
  printf '\0{"N": 1000000000}' >> "$work/nul.json"
  expect 2 "$work/nul.json: a NUL byte at byte $size; JSON text holds none" \
    "$bin/settle" --scene "$work/nul.json" --run 0 --out "$work/nul.db"
  [ ! -e "$work/nul.db" ] && [ ! -e "$work/nul.db.tmp" ] || fail "settle wrote a run of a scene with a NUL byte"
  # inside the text too (a string holding one), and in the other JSON inputs
  sed 's/"description": "DAG/"description": "\x00DAG/' "$work/scene.json" > "$work/nul2.json"
  grep -qaP '\x00' "$work/nul2.json" || fail "the NUL byte was not written"
  expect 2 "$work/nul2.json: a NUL byte at byte [0-9]+" "$bin/analyse" "$work/run.db" --scene "$work/nul2.json" --out "$work/a.db"
  [ ! -e "$work/a.db" ] || fail "analyse wrote an analysis with a scene holding a NUL byte"
  printf '{"model": "power", "converged": true, "message": "", "runs": 1, "parameters": {"K": {"value": 2}}}\0x' > "$work/f.json"
  expect 2 "$work/f.json: a NUL byte at byte 98" "$bin/fit" param "$work/f.json" K
  ;;

N6)  # issue 33: number options are decimal; hexadecimal and hex floats are refused, the option named
  analysed_run
  printf 't\trho\n1\t0.8\n2\t0.81\n3\t0.82\n20\t0.83\n' > "$work/p.tsv"
  for x in 0x10 0x1p4 0X10 1e0x; do
    expect 2 "option --x-min: expected a number in .*got \"$x\"" \
      "$bin/fit" --model power --in "$work/p.tsv" --x t --y rho --x-min "$x" --out "$work/f.json"
  done
  [ ! -e "$work/f.json" ] || fail "fit wrote a result from a hexadecimal --x-min"
  expect 2 'option --where tap=0x2: expected a number' \
    "$bin/collect" --table analysis_rho --x tap --y rho --where tap=0x2 --out "$work/c.tsv" "$work/run.db"
  expect 2 'option --where tap=0:0x2: expected a number' \
    "$bin/collect" --table analysis_rho --x tap --y rho --where tap=0:0x2 --out "$work/c.tsv" "$work/run.db"
  [ ! -e "$work/c.tsv" ] || fail "collect wrote its output from a hexadecimal --where"
  # decimal notation still reads: 1.6e1 is 16
  "$bin/fit" --model power --in "$work/p.tsv" --x t --y rho --x-min 1.6e1 --out "$work/f.json" 2> "$work/f.log" ||
    grep -q 'too few points\|did not converge' "$work/f.log" || fail "fit --x-min 1.6e1: $(cat "$work/f.log")"
  "$bin/collect" --table analysis_rho --x tap --y rho --where tap=2.0e0 --out "$work/c.tsv" "$work/run.db" ||
    fail "collect --where tap=2.0e0"
  [ "$(tail -n +2 "$work/c.tsv" | cut -f 2)" = 2 ] || fail "collect --where tap=2.0e0 did not select tap 2: $(cat "$work/c.tsv")"
  ;;

N7)  # issue 33: an empty --opt= is refused by its own name, not taken from the next word
  analysed_run
  expect 2 'settle: option --scene: expected a value after "--scene=", got none' \
    "$bin/settle" --scene= --run 0 --out "$work/q.db"
  expect 2 'option --out: expected a value after "--out="' \
    "$bin/settle" --scene "$work/scene.json" --out= --run 0
  expect 2 'option --where: expected a value after "--where="' \
    "$bin/collect" --table analysis_rho --x tap --y rho --where= --out "$work/c.tsv" "$work/run.db"
  ls "$work" | grep -q '^q\.db\|^0$\|^c\.tsv' && fail "a refused command line wrote a file: $(ls "$work")"
  # --opt=value still works
  "$bin/runinfo" "$work/run.db" --export=2 --out="$work/p.json" || fail "runinfo --export=2 --out=FILE"
  [ -s "$work/p.json" ] || fail "runinfo --out=FILE wrote nothing"
  ;;

N8)  # issue 33: a bad SCALE gives plan's message first, no shell error of the figure layer before it
  cp -r "$repo/tests/data/dag-scenes" "$work/scenes"
  for goal in runs figures; do
    make_ "$goal" SCALE=bogus 2> "$work/err.log" > /dev/null; status=$?
    [ "$status" = 2 ] || fail "make $goal SCALE=bogus exited $status: $(cat "$work/err.log")"
    head -1 "$work/err.log" | grep -qx 'plan: option --scale: expected smoke, quick or paper, got "bogus"' ||
      fail "make $goal SCALE=bogus: the first message is not plan's: $(cat "$work/err.log")"
    ! grep -q '/bin/sh' "$work/err.log" || fail "make $goal SCALE=bogus: a shell error: $(cat "$work/err.log")"
  done
  [ ! -e "$work/runs" ] || fail "a refused SCALE made runs"
  ;;

*) fail "unknown case (see the list in tests/CMakeLists.txt)" ;;
esac
echo "$case_: as expected"
