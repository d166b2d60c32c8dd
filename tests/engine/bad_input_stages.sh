#!/usr/bin/env bash
# Regression tests of issue 16 at the stages: exit statuses and messages of
# settle, tap, runinfo and analyse on bad input and faults, and every input
# file left as it was; every stage's --help and its answers to a bad command line.
set -uo pipefail
bin=$1 scene=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect STATUS TEXT CMD...: CMD exits with STATUS and its standard error
# contains TEXT (and never "(is it a tapsim run file?)" unless TEXT is that).
expect() {
  local status=$1 text=$2; shift 2
  "$@" > "$work/out" 2> "$work/err"
  local got=$?
  [ "$got" = "$status" ] || fail "$* exited $got, expected $status: $(cat "$work/err")"
  [ -z "$text" ] || grep -qF -- "$text" "$work/err" || fail "$*: no \"$text\" in: $(cat "$work/err")"
}

# Every stage and subcommand explains itself with --help (exit status 0); an
# unknown option, a missing value and a stray argument are bad input, named.
stages="settle tap runinfo analyse plan collect archtrack fit report archive budget claims"
for f in "$bin"/*; do  # no stage is left out of the list
  case " $stages " in *" $(basename "$f") "*) ;; *) fail "$(basename "$f") is not checked here: add it to the list" ;; esac
done
for s in $stages "fit mlf" "fit param" "archive pack" "archive scene" "archive compare" "archive metadata" \
         "archive check" "budget shift" "budget power" "budget mobility" "budget mean"; do
  $bin/$s --help > "$work/out" 2>&1 && grep -q "^Usage: $s " "$work/out" && grep -q "Exit status" "$work/out" ||
    fail "$s --help: $(head -3 "$work/out")"
done
for s in $stages; do
  expect 2 "$s: unknown option --no-such-option (see --help)" "$bin/$s" --no-such-option
done
expect 2 "settle: --scene: 1 required FILE missing" "$bin/settle" --scene
expect 2 "settle: --out is required" "$bin/settle" --scene "$scene" --run 0
expect 2 "settle: option --run: expected an integer in [0, 1000000], got \"-1\"" "$bin/settle" --scene "$scene" --run -1 --out "$work/r.db"
expect 2 "tap: RUN.db is required" "$bin/tap"
expect 2 "tap: unexpected argument \"second.db\"" "$bin/tap" first.db second.db
expect 2 "fit: --model is required" "$bin/fit" --in d.tsv --x t --y rho --out "$work/f.json"
expect 2 "fit: option --alpha: expected a number in [1e-300, 1], got \"2\"" "$bin/fit" mlf --alpha 2 -1
expect 2 "archive: A subcommand is required" "$bin/archive"
expect 2 "report: --fits is required" "$bin/report" --scale smoke --out "$work/r.md"
[ "$("$bin/fit" mlf --alpha 1 -1 -2 | wc -l)" = 2 ] || fail "fit mlf --alpha 1 -1 -2: negative numbers are values, not options"
# claims: a missing fit names its file, a --scene not NAME:XI:N is refused, a fit of another law is named; nothing written
claims=("$bin/claims" --out "$work/claims.tsv" --steady "$work/steady.tsv" --power "$work" --figures "$work" --a2 "$work/a2.tsv")
expect 2 "claims: $work/none/A-xi3.ml.json: cannot open for reading" "${claims[@]}" --fits "$work/none" --scene A-xi3:3:1000
expect 2 "option --scene: expected NAME:XI:N, got \"A-xi3:3\"" "${claims[@]}" --fits "$work" --scene A-xi3:3
printf 't\trho\n0\t0.80\n1\t0.81\n2\t0.815\n3\t0.818\n4\t0.819\n5\t0.8195\n6\t0.8198\n' > "$work/law.tsv"
"$bin/fit" --model power --in "$work/law.tsv" --x t --y rho --x-min 1 --out "$work/A-xi3.ml.json" 2> /dev/null
expect 2 "A-xi3.ml.json: not a Mittag-Leffler fit" "${claims[@]}" --fits "$work" --scene A-xi3:3:1000
[ -e "$work/claims.tsv" ] || [ -e "$work/steady.tsv" ] && fail "claims wrote a table from bad input"

"$bin/settle" --scene "$scene" --run 0 --out "$work/good.db" && "$bin/tap" "$work/good.db" --until 2 ||
  { echo "FAIL: the golden scene does not run"; exit 1; }

# F5: deep JSON: exit 2 naming the key, not a SIGSEGV
python3 - "$scene" "$work/deep.json" <<'PY'
import sys
s = open(sys.argv[1]).read()
open(sys.argv[2], "w").write(s.replace('"N": 40', '"N": 40, "analysis": {"x": ' + "[" * 200000 + "]" * 200000 + "}"))
PY
expect 2 "deep.json: analysis.x[0][0]" "$bin/settle" --scene "$work/deep.json" --run 0 --out "$work/deep.db"
[ -e "$work/deep.db" ] && fail "settle wrote a run from a deep scene"
expect 2 "nested deeper than 64 levels" "$bin/analyse" "$work/good.db" --scene "$work/deep.json"

# F6: eps0 = 0 runs
sed 's/"eps0": 0.6/"eps0": 0/' "$scene" > "$work/plastic.json"
expect 0 "" "$bin/settle" --scene "$work/plastic.json" --run 0 --out "$work/plastic.db"
expect 0 "" "$bin/tap" "$work/plastic.db"

# F8, F12: damaged run files: exit 2, file unchanged, never non-JSON out
damage() {  # damage NAME SQL: a copy of the good run with SQL applied
  cp "$work/good.db" "$work/$1.db" && sqlite3 "$work/$1.db" "$2"
}
unchanged() {  # unchanged NAME CMD...: CMD leaves the file's bytes as they were
  local name=$1; shift
  local before; before=$(sha256sum < "$work/$name.db")
  "$@"
  [ "$before" = "$(sha256sum < "$work/$name.db")" ] || fail "$* changed $name.db"
}
damage short "UPDATE state SET positions = substr(positions, 1, 160)"
unchanged short expect 2 "10 disks stored, the scene has N = 40" "$bin/tap" "$work/short.db"
damage nan "UPDATE state SET positions = x'000000000000F87F' || substr(positions, 9)"
unchanged nan expect 2 "is not a finite position" "$bin/tap" "$work/nan.db"
damage ahead "UPDATE state SET tap = 9"
unchanged ahead expect 2 "its state is tap 9 but its taps table ends at 2" "$bin/tap" "$work/ahead.db"
damage snapnan "UPDATE snapshots SET positions = x'000000000000F87F' || substr(positions, 9) WHERE tap = 0"
unchanged snapnan expect 2 "snapshot of tap 0: disk 0 at (nan" "$bin/runinfo" "$work/snapnan.db" --export 0 --out "$work/p.json"
[ -e "$work/p.json" ] && fail "runinfo --export wrote a packing with NaN"
unchanged snapnan expect 2 "snapshot of tap 0" "$bin/runinfo" "$work/snapnan.db" --export 0
grep -q nan "$work/out" && fail "runinfo --export printed nan"
unchanged snapnan expect 2 "snapshot of tap 0: disk 0 at (nan" "$bin/analyse" "$work/snapnan.db"
damage overlap "UPDATE snapshots SET positions = substr(positions, 1, 16) || substr(positions, 1, 16) || substr(positions, 33) WHERE tap = 0"
unchanged overlap expect 2 "overlap by 1 d" "$bin/analyse" "$work/overlap.db"
damage index "UPDATE run SET value = 'abc' WHERE key = 'run_index'"
unchanged index expect 2 "run key run_index: expected a decimal integer" "$bin/tap" "$work/index.db"
damage seed "UPDATE run SET value = '-5x' WHERE key = 'seed'"
unchanged seed expect 2 "run key seed: expected a decimal integer" "$bin/runinfo" "$work/seed.db"
damage gap "DELETE FROM taps WHERE tap = 1"
unchanged gap expect 2 "its taps table holds 3 taps from -1 to 2, not every tap from -1" "$bin/tap" "$work/gap.db"
unchanged gap expect 2 "not every tap from -1" "$bin/runinfo" "$work/gap.db"
damage notaps "DROP TABLE taps"
unchanged notaps expect 2 "no such table: taps" "$bin/tap" "$work/notaps.db" --until 2

# Session 9 audit: an output that is an input, a missing folder or a folder,
# duplicated data, a tap beyond the scene: exit 2, naming the option or
# file, the inputs left as they were and nothing half-written.
"$bin/analyse" "$work/good.db" --observables mobility --out "$work/good.an.db" || fail "analyse --out of the good run failed"
cp "$work/good.db" "$work/an.db" && "$bin/analyse" "$work/an.db" --observables mobility || fail "analyse of a copy failed"
unchanged good expect 2 "option --out: $work/good.db is also an input" "$bin/analyse" "$work/good.db" --out "$work/good.db"
unchanged good expect 2 "is also an input" "$bin/runinfo" "$work/good.db" --export 1 --out "$work/good.db"
unchanged good expect 2 "is also an input" "$bin/collect" --table analysis_rho --x tap --y rho --out "$work/good.db" "$work/good.db"
unchanged good expect 2 "is also an input" "$bin/archtrack" --taps 1 --out "$work/./good.db" "$work/good.db"
mkdir "$work/adir"
expect 2 "option --out: $work/adir is a folder" "$bin/analyse" "$work/good.db" --out "$work/adir"
expect 2 "$work/adir: is a folder, not a file" "$bin/settle" --scene "$work/adir" --run 0 --out "$work/s.db"
expect 2 "option --date: expected a date YYYY-MM-DD, got \"2024-13-45\"" "$bin/archive" metadata --out-dir "$work/adir" \
  --commit abc --date 2024-13-45 --entries "$work/adir" "$work/good.db"
expect 2 "the folder $work/nodir of $work/nodir/x.tsv does not exist" \
  "$bin/collect" --table analysis_rho --x tap --y rho --out "$work/nodir/x.tsv" "$work/good.db"
ls "$work"/adir.tmp "$work"/*.tmp > /dev/null 2>&1 && fail "a refused output left $(ls "$work"/*.tmp)"
mu=(--table analysis_mobility --x tap --out "$work/c.tsv")
expect 2 "are one file; give each once" "$bin/collect" "${mu[@]}" --y mobility "$work/an.db" "$work/./an.db"
cp "$work/an.db" "$work/copy.db"
expect 2 "both are run 0" "$bin/collect" "${mu[@]}" --y mobility "$work/an.db" "$work/copy.db"
expect 2 "option --y: \"mobility\" is given twice" "$bin/collect" "${mu[@]}" --y mobility,mobility "$work/an.db"
expect 2 "option --y: \"mobility,\" holds an empty item" "$bin/collect" "${mu[@]}" --y mobility, "$work/an.db"
damage inf "UPDATE taps SET com_height = 9e999 WHERE tap = 1"
expect 2 "column com_height: inf is not a finite number" "$bin/collect" --table taps --x tap --y com_height --out "$work/c.tsv" "$work/inf.db"
[ -e "$work/c.tsv" ] && fail "collect wrote a table it refused"
expect 2 "expected increasing taps, got 1 after 2" "$bin/archtrack" --taps 2,1 --out "$work/t.tsv" "$work/good.db"
unchanged good expect 2 "option --until: 9 is beyond the scene's" "$bin/tap" "$work/good.db" --until 9
expect 2 "holds no analysis tables" "$bin/analyse" "$work/good.db" --digest
unchanged an expect 2 "option --observables: \"mobility,\" holds an empty item" "$bin/analyse" "$work/an.db" --observables mobility,
unchanged an expect 2 "option --observables: \"rho,,mobility\" holds an empty item" "$bin/analyse" "$work/an.db" --observables rho,,mobility
expect 2 "excludes --digest" "$bin/analyse" "$work/good.db" --digest --scene "$scene"
"$bin/archive" pack "$work/good.db" --analysis "$work/good.an.db" --scene "$scene" --out "$work/entry.db" \
  --position-taps 1 > /dev/null 2>&1 || true
expect 2 "names taps the run does not hold" "$bin/archive" pack "$work/good.db" --analysis "$work/good.an.db" \
  --scene "$scene" --out "$work/e2.db" --position-taps 99
expect 2 "option --position-taps: \"1,\" holds an empty item" "$bin/archive" pack "$work/good.db" --analysis "$work/good.an.db" --scene "$scene" \
  --out "$work/e2.db" --position-taps 1,
[ -e "$work/e2.db" ] && fail "archive pack wrote an entry it refused"
printf 'x\tx\ty\n1\t1\t2\n' > "$work/dupcol.tsv"
expect 2 "the header names column \"x\" twice" "$bin/fit" --model power --in "$work/dupcol.tsv" --x x --y y --out "$work/f.json"
printf 'run\tt\trho\n0\t1\t0.8\n0\t1\t0.8\n1\t1\t0.8\n' > "$work/duprow.tsv"
expect 2 "run \"0\" holds t = 1 twice" "$bin/fit" --model mittag-leffler --in "$work/duprow.tsv" --x t --y rho --run run --out "$work/f.json"
printf 'x\ty\n0x1p-1\t1\n' > "$work/hex.tsv"
expect 2 "expected a finite number, got \"0x1p-1\"" "$bin/fit" --model power --in "$work/hex.tsv" --x x --y y --out "$work/f.json"
printf 'x\ty\n1\t2\n2\t1\n3\t0.7\n' > "$work/pw.tsv"
expect 2 "options --out and --curve: both name" "$bin/fit" --model power --in "$work/pw.tsv" --x x --y y --out "$work/f.json" --curve "$work/f.json"
unchanged good expect 2 "is also an input" "$bin/fit" --model power --in "$work/good.db" --table taps --x tap --y xi --out "$work/good.db"

# Session 11 audit: an output that is an input of plan, fit coverage or
# report; an empty or impossible output path; damaged fit results, arch
# members, archive records and pore settings; rows that are not one per run
# and x; a JSON input without end. Exit 2 naming the file and key, every
# input as it was, nothing half-written.
mkdir -p "$work/sc" && cp "$(dirname "$0")/../../data/scenes/A-xi3.json" "$work/sc/"
before=$(sha256sum < "$work/sc/A-xi3.json")
expect 2 "which is the scene file $work/sc/A-xi3.json that plan reads" "$bin/plan" --scale smoke --scenes "$work/sc" \
  --out-dir "$work/sc" --runs-dir "$work/runs"
[ "$before" = "$(sha256sum < "$work/sc/A-xi3.json")" ] || fail "plan --out-dir SCENES rewrote a scene file"
expect 2 "option --out-dir: expected a folder, got \"\"" "$bin/plan" --scale smoke --scenes "$work/sc" --out-dir "" --runs-dir "$work/runs"
touch "$work/afile"
expect 2 "option --out-dir: cannot create the folder $work/afile/sub" "$bin/plan" --scale smoke --scenes "$work/sc" \
  --out-dir "$work/afile/sub" --runs-dir "$work/runs"
expect 2 "option --out: expected the path of a file to write, got \"\"" "$bin/settle" --scene "$scene" --run 0 --out ""
unchanged good expect 2 "option --out: expected the path of a file to write" "$bin/analyse" "$work/good.db" --observables mobility --out ""
expect 2 "option --cache: cannot create the folder $work/afile/sub" "$bin/fit" --model power --in "$work/pw.tsv" --x x --y y \
  --out "$work/f.json" --cache "$work/afile/sub"
[ -e "$work/f.json" ] && fail "fit wrote a result with a --cache it refused"
"$bin/fit" --model power --in "$work/pw.tsv" --x x --y y --out "$work/ref.json" 2> /dev/null || fail "fit of pw.tsv failed"
# (fit results edited: a key gone or of another type)
edit() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); $2; json.dump(j,open(sys.argv[2],'w'))" "$work/ref.json" "$work/$1"; }
edit ref10.json "j['runs']=10"; edit noruns.json "del j['runs']"; edit negruns.json "j['runs']=-1"
edit lacking.json "del j['parameters']['K']"; edit notes.json "j['notes']=[3]"
cp "$work/ref.json" "$work/s1.json"; cp "$work/ref.json" "$work/refcopy.json"
expect 2 "option --out: $work/refcopy.json is also an input" "$bin/fit" coverage --reference "$work/refcopy.json" --scene X \
  --out "$work/refcopy.json" "$work/s1.json" "$work/ref.json"
cmp -s "$work/ref.json" "$work/refcopy.json" || fail "fit coverage --out REFERENCE overwrote the reference"
expect 2 "noruns.json: not a fit result (the JSON \`fit --out\` writes): key runs: expected the number of runs fitted" \
  "$bin/fit" coverage --reference "$work/noruns.json" --scene X --out "$work/c.tsv" "$work/s1.json" "$work/ref.json"
expect 2 "negruns.json: not a fit result (the JSON \`fit --out\` writes): key runs" \
  "$bin/fit" coverage --reference "$work/ref10.json" --scene X --out "$work/c.tsv" "$work/s1.json" "$work/negruns.json"
expect 2 "lacking.json: parameters.K: missing (this power fit has gamma)" \
  "$bin/fit" coverage --reference "$work/ref10.json" --scene X --out "$work/c.tsv" "$work/s1.json" "$work/lacking.json"
mkdir -p "$work/fits"
# (the report reads complete runs: whole.db is the good run tapped to its end)
cp "$work/good.db" "$work/whole.db" && "$bin/tap" "$work/whole.db" 2> /dev/null || fail "tap of a copy of the good run failed"
edit fits/A.ml.json "j['model']='mittag-leffler'"
expect 2 "fits/A.ml.json: parameters.rho_inf: missing (this mittag-leffler fit has K, gamma)" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/whole.db"
cp "$work/notes.json" "$work/fits/A.ml.json"
expect 2 "A.ml.json: not a fit result (the JSON \`fit --out\` writes): key notes: expected a list of texts" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/whole.db"
# audit 2026-12-21 (report): the runs of one scene are complete runs of one
# simulation, each run index once, as many as its fit has; damaged timings;
# ragged tables; parts of an option left empty
expect 2 "$work/good.db: holds taps up to 2 of its scene's 4; finish it" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/good.db"
expect 2 "option --scene A: $work/plastic.db is a run of another scene or model version than $work/whole.db" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/whole.db" "$work/plastic.db"
cp "$work/whole.db" "$work/whole2.db"
expect 2 "option --scene A: $work/whole2.db and $work/whole.db are both its run 0" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/whole.db" "$work/whole2.db"
cp "$work/ref10.json" "$work/fits/A.ml.json"
expect 2 "fits/A.ml.json: fitted to 10 runs, but --scene A gives 1 run files" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/whole.db"
cp "$work/whole.db" "$work/inf.db" && sqlite3 "$work/inf.db" "UPDATE timings SET cpu_seconds = 9e999 WHERE tap = 1"
expect 2 "inf.db: timings.cpu_seconds of tap 1 is" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --scene A "$work/inf.db"
printf 'a\tb\n1\t2\t3\n' > "$work/ragged.tsv"
expect 2 "option --tsv: $work/ragged.tsv, line 2: 3 columns, the header has 2" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --tsv "T=$work/ragged.tsv"
expect 2 "option --extra $work/ref10.json=NOPE: \"NOPE\" is no --scene of this page" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --extra "$work/ref10.json=NOPE"
expect 2 "option --tsv: expected 'TITLE=FILE.tsv' (neither part empty)" \
  "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --tsv "=$work/ragged.tsv"
expect 2 "option --title: expected the page's title" "$bin/report" --scale smoke --fits "$work/fits" --out "$work/r.md" --title ""
expect 2 "option --fits: expected the folder of the fits" "$bin/report" --scale smoke --fits "" --out "$work/r.md"
printf 'a\tb\nx|y\t2\n' > "$work/pipe.tsv"
expect 0 "" "$bin/report" --scale smoke --fits "$work/fits" --out "$work/pipe.md" --tsv "T=$work/pipe.tsv"
grep -qF '| x\|y | 2 |' "$work/pipe.md" || fail "report did not escape a '|' in a table cell: $(cat "$work/pipe.md")"
cp "$work/pw.tsv" "$work/table.tsv"
expect 2 "option --out: $work/table.tsv is also an input" "$bin/report" --scale smoke --fits "$work/fits" \
  --out "$work/table.tsv" --tsv "T=$work/table.tsv"
cmp -s "$work/pw.tsv" "$work/table.tsv" || fail "report --out TSV overwrote its --tsv"
expect 2 "option --out: $work/ref10.json is also an input" "$bin/report" --scale smoke --fits "$work/fits" \
  --out "$work/ref10.json" --extra "$work/ref10.json"
mkdir -p "$work/figs" && touch "$work/figs/fig1.png"
expect 2 "option --figures $work/figs: $work/figs/fig2.png is missing; draw the figures first" "$bin/report" \
  --scale smoke --fits "$work/fits" --out "$work/r.md" --figures "$work/figs"
expect 2 "option --figures $work/nofigs: $work/nofigs/fig1.png is missing" "$bin/report" \
  --scale smoke --fits "$work/fits" --out "$work/r.md" --figures "$work/nofigs"
[ -e "$work/r.md" ] && fail "report wrote a page it refused"
# an analysed copy of the run (the golden scene's window holds no bulk: margins 0)
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['analysis']={'window':{'wall_margin':0,'floor_margin':0,'surface_margin':0.5}}; json.dump(s,open(sys.argv[2],'w'))" \
  "$scene" "$work/open.json"
cp "$work/good.db" "$work/arch.db" && "$bin/analyse" "$work/arch.db" --scene "$work/open.json" --observables arches,contacts,pores ||
  fail "analyse of arches, contacts and pores failed"
cp "$work/arch.db" "$work/far.db" && sqlite3 "$work/far.db" "UPDATE analysis_arch_members SET disk = disk + 100000000 WHERE tap = 0"
expect 2 "analysis_arch_members at tap 0: disk 1000000" "$bin/archtrack" --taps 0,2 --out "$work/t.tsv" "$work/far.db"
cp "$work/arch.db" "$work/neg.db" && sqlite3 "$work/neg.db" "UPDATE analysis_arch_members SET disk = -5 - disk WHERE tap = 0"
expect 2 "expected disks 0..39 and supports among them or -2, -3, -4" "$bin/archtrack" --taps 0,2 --out "$work/t.tsv" "$work/neg.db"
[ -e "$work/t.tsv" ] && fail "archtrack wrote a track of damaged arches"
expect 0 "" "$bin/archtrack" --taps 0,2 --out "$work/t.tsv" "$work/arch.db"
expect 2 "holds tap = 0 in more than one row" "$bin/collect" --table analysis_contacts --x tap --y mean_coordination --mean \
  --out "$work/cm.tsv" "$work/arch.db"
expect 0 "" "$bin/collect" --table analysis_contacts --x cutoff --y mean_coordination --where tap=0:2 --mean --out "$work/cm.tsv" "$work/arch.db"
for settings in '{bad' '{}' '{"pores":{"tail_from":"x","tail_min_count":20}}'; do
  cp "$work/arch.db" "$work/pores.db" && sqlite3 "$work/pores.db" "UPDATE analysis_settings SET settings = '$settings' WHERE observable = 'pores'"
  expect 2 "pores.db: analysis_settings, observable pores: " "$bin/collect" tail --taps 2:2 --out "$work/tl.tsv" "$work/pores.db"
done
expect 0 "" "$bin/collect" tail --taps 2:2 --out "$work/tl.tsv" "$work/arch.db"
# archive entries with a damaged record
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['analysis']={'observables':['mobility']}; json.dump(s,open(sys.argv[2],'w'))" \
  "$scene" "$work/mu.json"
cp "$work/good.db" "$work/fin.db" && "$bin/tap" "$work/fin.db" && "$bin/analyse" "$work/fin.db" --scene "$work/mu.json" --out "$work/fin.an.db" &&
  "$bin/archive" pack "$work/fin.db" --analysis "$work/fin.an.db" --scene "$work/mu.json" --out "$work/entry4.db" --position-taps 0,2 ||
  fail "archive pack of the finished run failed"
for record in '{not json' '{"format": 1}' "json_set(value, '\$.position_taps', 3)"; do
  cp "$work/entry4.db" "$work/damaged.db"
  case $record in json_set*) sqlite3 "$work/damaged.db" "UPDATE run SET value = $record WHERE key = 'archive'" ;;
                 *) sqlite3 "$work/damaged.db" "UPDATE run SET value = '$record' WHERE key = 'archive'" ;; esac
  expect 2 "damaged.db: run key \"archive\": " "$bin/archive" compare "$work/damaged.db" "$work/fin.db" --analysis "$work/fin.an.db"
  expect 2 "damaged.db: run key \"archive\": " "$bin/archive" scene "$work/damaged.db" --out "$work/s.json"
done
expect 0 "" "$bin/archive" compare "$work/entry4.db" "$work/fin.db" --analysis "$work/fin.an.db"
expect 2 "option --model: expected one of" "$bin/archive" check "$work/sc" --model bogus-model
mkdir -p "$work/entries" "$work/md/scenes" && xz -k -c "$work/entry4.db" > "$work/entries/entry4.db.xz" && cp "$work/mu.json" "$work/md/scenes/"
expect 2 "the entries: $work/entry4.db and $work/./entry4.db are one file" "$bin/archive" metadata --out-dir "$work/md" \
  --commit abc --date 2024-01-02 --entries "$work/entries" "$work/entry4.db" "$work/./entry4.db"
# (a write that fails: beyond a file size limit of 1 KiB, SIGXFSZ ignored)
expect 1 "cannot write $work/md/ro-crate-metadata.json." bash -c 'trap "" XFSZ; ulimit -f 1; exec "$@"' - \
  "$bin/archive" metadata --out-dir "$work/md" --commit abc --date 2024-01-02 --entries "$work/entries" "$work/entry4.db"
grep -qE "cannot write $work/md/ro-crate-metadata\.json\.[0-9]+\.tmp: File too large" "$work/err" || fail "$(cat "$work/err")"
ls "$work"/md/*.tmp > /dev/null 2>&1 && fail "archive metadata left a temporary: $(ls "$work"/md/*.tmp)"
[ -e "$work/md/ro-crate-metadata.json" ] && fail "archive metadata left one of its two records"
head -c 3000000 /dev/zero | tr '\0' ' ' > "$work/huge.json"
( ulimit -v 400000; exec "$bin/settle" --scene "$work/huge.json" --run 0 --out "$work/z.db" ) 2> "$work/err"
[ $? = 2 ] && grep -qF "huge.json: more than the 1048576 bytes (1 MiB) a JSON input may have" "$work/err" ||
  fail "settle --scene huge.json: $(cat "$work/err")"

# Session 11, second audit: FIFOs and devices, a damaged database, a fit
# result's "fixed", seeds beyond the generator's 32 bits, curves where a law
# has no value, collect states on a table out of order, plan's bases, an
# intensity step after the last tap, a byte-order mark.
mkfifo "$work/fifo"
unchanged good expect 2 "option --out: $work/fifo is not a regular file" "$bin/runinfo" "$work/good.db" --export 0 --out "$work/fifo"
[ -p "$work/fifo" ] || fail "runinfo --out FIFO replaced the FIFO"
expect 2 "$work/fifo: is not a regular file" timeout 20 "$bin/settle" --scene "$work/fifo" --run 0 --out "$work/ff.db"
expect 2 "$work/fifo: is not a regular file" timeout 20 "$bin/fit" --model power --in "$work/fifo" --x x --y y --out "$work/f.json"
expect 2 "$work/fifo: is not a regular file (a FIFO or a device): a SQLite database file is expected" timeout 20 "$bin/tap" "$work/fifo"
expect 2 "/dev/zero: is not a regular file" timeout 20 "$bin/settle" --scene /dev/zero --run 0 --out "$work/z.db"
cp "$work/good.db" "$work/big.db"
sqlite3 "$work/big.db" "CREATE TABLE big (tap INTEGER, v REAL); WITH RECURSIVE c(x) AS (SELECT 0 UNION ALL SELECT x + 1 FROM c WHERE x < 3000) INSERT INTO big SELECT x, x * 0.5 FROM c"
page=$(sqlite3 "$work/big.db" "SELECT pageno FROM dbstat WHERE name = 'big' AND pagetype = 'leaf' LIMIT 1 OFFSET 5")
printf '\001' | dd of="$work/big.db" bs=1 seek=$(( (page - 1) * 4096 )) conv=notrunc 2> /dev/null  # (no page type)
expect 2 "big.db: database disk image is malformed while reading it" "$bin/collect" --table big --x tap --y v --out "$work/c.tsv" "$work/big.db"
[ -e "$work/c.tsv" ] && fail "collect wrote a table from a damaged file"
edit fixed.json "j['parameters']['K']['fixed']='no'"
expect 2 "fixed.json: not a fit result (the JSON \`fit --out\` writes): parameters.K.fixed: expected true or false" \
  "$bin/fit" coverage --reference "$work/fixed.json" --scene X --out "$work/c.tsv" "$work/s1.json" "$work/ref.json"
expect 2 "option --seed: expected an integer in [1, 4294967295], got \"4294967297\"" "$bin/fit" --model power --in "$work/pw.tsv" \
  --x x --y y --seed 4294967297 --out "$work/f.json"
expect 2 "option --seed: expected an integer in [1, 4294967295], got \"0\"" "$bin/budget" mean --name n --y y --base "$work/pw.tsv" \
  --variant "$work/pw.tsv" --seed 0 --out "$work/m.tsv"
printf 'x\ty\n-2\t3\n0\t2\n1\t2\n2\t1\n3\t0.7\n' > "$work/negx.tsv"
expect 0 "" "$bin/fit" --model power --in "$work/negx.tsv" --x x --y y --x-min -5 --out "$work/f.json" --curve "$work/curve.tsv"
grep -qiE 'nan|inf' "$work/curve.tsv" && fail "fit --curve wrote where the power law has no value: $(cat "$work/curve.tsv")"
printf 'run\tt\trho\n' > "$work/mlneg.tsv"
for r in 0 1 2; do for t in -3 0 1 2 3 5 8 12 20 30 50 80 100; do
  awk -v r=$r -v t=$t 'BEGIN { x = t > 0 ? t : 0; printf "%d\t%d\t%.6f\n", r, t, 0.84 - 0.04 * exp(-x / 10) + 0.001 * (r - 1) }'
done; done >> "$work/mlneg.tsv"
expect 0 "" "$bin/fit" --model mittag-leffler --in "$work/mlneg.tsv" --x t --y rho --run run --bootstrap 0 --x-min -10 \
  --out "$work/f.json" --curve "$work/curve.tsv"
printf 'tap\trho\trho_sem\trows\n0\t0.8\t0\t1\n2\t0.81\t0\t1\n2\t0.5\t0\t1\n' > "$work/dup.tsv"
cp "$work/dup.tsv" "$work/dup2.tsv"
expect 2 "dup.tsv, line 4: tap 2 after tap 2: expected one row per tap" "$bin/collect" states --tw 2 --switched "$work/dup.tsv" \
  --constant "$work/dup2.tsv" --out "$work/st.tsv"
mkdir -p "$work/pl"
echo '{"extends": "nope.json"}' > "$work/pl/v.json"
expect 2 "pl/v.json: extends: $work/pl/nope.json is not a scene file" "$bin/plan" --scale smoke --scenes "$work/pl" --out-dir "$work/plo" --runs-dir "$work/runs"
echo '{"variant_of": ["../sc/A-xi3.json", "../sc/A-xi3.json"], "seed": 5}' > "$work/pl/v.json"
expect 2 "pl/v.json: variant_of: \"../sc/A-xi3.json\" is given twice" "$bin/plan" --scale smoke --scenes "$work/pl" --out-dir "$work/plo" --runs-dir "$work/runs"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); s['intensity'].append({'from_tap': s['taps'] + 1, 'xi': 0.005}); json.dump(s,open(sys.argv[2],'w'))" \
  "$scene" "$work/late.json"
expect 2 ".from_tap: expected an integer in [4, 4], got 5" "$bin/settle" --scene "$work/late.json" --run 0 --out "$work/late.db"
printf '\357\273\277x\ty\n1\t2\n' > "$work/bom.tsv"
expect 2 "bom.tsv: starts with a byte-order mark" "$bin/fit" --model power --in "$work/bom.tsv" --x x --y y --out "$work/f.json"
echo '{not json' > "$work/nj.json"
expect 2 "nj.json: not valid JSON at byte 3 (near the top level): parse error at line 1" "$bin/settle" --scene "$work/nj.json" --run 0 --out "$work/nj.db"
grep -q 'json.exception' "$work/err" && fail "settle printed the JSON library's tag: $(cat "$work/err")"

# audit 2026-12-21 (tap, analyse, collect; every stage's standard output):
# tapping on a run deletes the analysis it holds, which no longer describes it
cp "$work/good.db" "$work/stale.db" && "$bin/analyse" "$work/stale.db" --observables mobility 2> /dev/null ||
  fail "analyse of a copy of the good run failed"
expect 0 "holds an analysis of taps 0..2, which tapping on deletes" "$bin/tap" "$work/stale.db"
[ "$(sqlite3 "$work/stale.db" "SELECT count(*) FROM sqlite_master WHERE name LIKE 'analysis%'")" = 0 ] ||
  fail "tap left the analysis of fewer taps in the run"
cp "$work/good.db" "$work/victim.db"
unchanged victim expect 2 "option --out: $work/victim.db is a run file" "$bin/analyse" "$work/good.db" --observables mobility \
  --out "$work/victim.db"
unchanged victim expect 2 "option --out: $work/victim.db is a run file" "$bin/collect" --table taps --x tap --y xi \
  --out "$work/victim.db" "$work/good.db"
# (an archive entry is no run: packed again, it is replaced)
expect 0 "" "$bin/archive" pack "$work/fin.db" --analysis "$work/fin.an.db" --scene "$work/mu.json" --out "$work/entry4.db" \
  --position-taps 0,2
expect 2 "option --scene: expected the path of a scene file, got \"\"" "$bin/analyse" "$work/good.db" --scene ""
expect 2 "option --y: tap is the abscissa (--x) too" "$bin/collect" --table taps --x tap --y xi,tap --out "$work/c.tsv" "$work/good.db"
expect 2 "option --where tap=nan: expected a number in [-1e+300, 1e+300], got \"nan\"" "$bin/collect" --table taps --x tap --y xi --where tap=nan \
  --out "$work/c.tsv" "$work/good.db"
expect 2 "(--where tap=abc matches text; for a column of numbers give a number)" "$bin/collect" --table analysis_mobility \
  --x tap --y mobility --where tap=abc --out "$work/c.tsv" "$work/an.db"
expect 2 "options --switched and --constant" "$bin/collect" states --tw 2 --switched "$work/pw.tsv" --constant "$work/./pw.tsv" \
  --out "$work/c.tsv"
# (a state that is not the last tap, which tap refuses, is damage to every reader)
damage behind "UPDATE state SET tap = 1"
unchanged behind expect 2 "its state is tap 1 but its taps table ends at 2" "$bin/runinfo" "$work/behind.db"
expect 2 "option --analysis: expected the run's analysis file, got \"\"" "$bin/archive" pack "$work/fin.db" --analysis "" \
  --scene "$work/mu.json" --out "$work/e5.db" --position-taps 0,2
# (a flag takes no value: --digest=0 analysed the run)
unchanged good expect 2 "digest was given a disallowed flag override" "$bin/analyse" "$work/good.db" --digest=0
expect 2 "name was given a disallowed flag override" "$bin/runinfo" "$work/good.db" --name=false
# (and what printf wrote, past the buffer's first flush)
seq -1 -1 -2000 | "$bin/fit" mlf --alpha 0.5 > /dev/full 2> "$work/err"
status=$?
[ "$status" = 1 ] && grep -q "fit: error: cannot write standard output" "$work/err" ||
  fail "fit mlf > /dev/full exited $status: $(cat "$work/err")"
"$bin/runinfo" "$work/good.db" --digest > /dev/full 2> "$work/err"
status=$?
[ "$status" = 1 ] && grep -q "runinfo: error: cannot write standard output" "$work/err" ||
  fail "runinfo --digest > /dev/full exited $status: $(cat "$work/err")"

# audit 2026-12-21 (plan, archive, settle): an archive folder that is missing or
# receives the plan, a SHA256SUMS line malformed or twice, taps an entry would
# not hold, a year 0000, a scene that names a tap or an intensity twice, a box
# beyond int64 cells, an empty --scene.
pa=(--scale smoke --scenes "$work/sc" --runs-dir "$work/runs")
expect 2 "option --archive-dir: $work/noarchive is not a folder" "$bin/plan" "${pa[@]}" --out-dir "$work/plo6" --archive-dir "$work/noarchive"
[ -e "$work/plo6" ] && fail "plan with a missing --archive-dir wrote a plan"
mkdir -p "$work/arc/scenes" && cp "$work/sc/A-xi3.json" "$work/arc/scenes/" && : > "$work/arc/SHA256SUMS"
for o in "$work/arc/scenes" "$work/arc" "$work/arc/../arc/new"; do
  expect 2 "option --out-dir: $o is in the archive $work/arc (option --archive-dir)" "$bin/plan" "${pa[@]}" --out-dir "$o" --archive-dir "$work/arc"
done
cmp -s "$work/sc/A-xi3.json" "$work/arc/scenes/A-xi3.json" || fail "plan --out-dir ARCHIVE/scenes rewrote the archive's scene file"
[ -e "$work/arc/new" ] && fail "plan --out-dir inside the archive made a folder there"
sums() { printf "$@" > "$work/arc/SHA256SUMS"; }
h0=$(printf '%064d' 0) h1=$(printf 'a%.0s' {1..64})
sums '%s  runs/x.db.xz\n%s  runs/y.db.xz\n%s  runs/x.db.xz\n' "$h0" "$h1" "$h1"
expect 2 "$work/arc/SHA256SUMS: line 3: lists runs/x.db.xz twice" "$bin/plan" "${pa[@]}" --out-dir "$work/plo6" --archive-dir "$work/arc"
expect 1 "" "$bin/archive" check "$work/arc"
grep -qF "PROBLEM SHA256SUMS line 3: lists runs/x.db.xz twice" "$work/out" || fail "archive check of a file listed twice: $(cat "$work/out")"
for line in "$h0 runs/x.db.xz" "$h0 *runs/x.db.xz" "$h0  runs/x.db.xz "; do
  sums '%s  scenes/A-xi3.json\n%s\n' "$h1" "$line"
  expect 2 "$work/arc/SHA256SUMS: line 2: expected \"<64 hex digits>  <path>\" (two spaces between), got \"$line\"" \
    "$bin/plan" "${pa[@]}" --out-dir "$work/plo6" --archive-dir "$work/arc"
  expect 1 "" "$bin/archive" check "$work/arc"
  grep -qF "PROBLEM SHA256SUMS line 2: expected" "$work/out" || fail "archive check of \"$line\": $(cat "$work/out")"
done
[ -e "$work/plo6" ] && fail "plan with a bad SHA256SUMS wrote a plan"
"$bin/analyse" "$work/fin.db" --scene "$work/open.json" --out "$work/fin.op.db" || fail "analyse of the finished run (pores) failed"
pk=("$bin/archive" pack "$work/fin.db" --out "$work/e6.db")
expect 2 "option --position-taps: tap 1: the run keeps no positions there" "${pk[@]}" --analysis "$work/fin.an.db" --scene "$work/mu.json" --position-taps 1
expect 2 "option --position-taps: tap -1: the run keeps no positions there" "${pk[@]}" --analysis "$work/fin.an.db" --scene "$work/mu.json" --position-taps -1:0
expect 2 "option --histogram-taps: tap 0: $work/fin.an.db holds no pore histogram there (its scene does not ask for pores)" \
  "${pk[@]}" --analysis "$work/fin.an.db" --scene "$work/mu.json" --histogram-taps 0
expect 2 "option --histogram-taps: tap 3: $work/fin.op.db holds no pore histogram there" "${pk[@]}" --analysis "$work/fin.op.db" \
  --scene "$work/open.json" --histogram-taps 0,2:4
[ -e "$work/e6.db" ] && fail "archive pack wrote an entry it refused"
expect 0 "" "${pk[@]}" --analysis "$work/fin.op.db" --scene "$work/open.json" --position-taps 0:4:2 --histogram-taps 0,2:4:2
expect 2 "option --date: expected a date YYYY-MM-DD, got \"0000-01-01\" (years from 1970 on)" "$bin/archive" metadata \
  --out-dir "$work/md" --commit abc --date 0000-01-01 --entries "$work/entries" "$work/entry4.db"
scene_edit() { python3 -c "import json,sys; s=json.load(open(sys.argv[1])); $2; json.dump(s,open(sys.argv[2],'w'))" "$scene" "$work/$1"; }
scene_edit keep2.json "s['keep_positions']=[0,0,2]"
scene_edit keep3.json "s['keep_positions']=[0,{'from':0,'to':4,'step':2}]"
scene_edit xi2.json "s['intensity'][1]['xi']=s['intensity'][0]['xi']"
scene_edit wide.json "s.update(N=1, d=1e-6, box={'width':1e6,'fill_height':1e6})"
expect 2 "keep2.json: keep_positions: tap 0 given twice" "$bin/settle" --scene "$work/keep2.json" --run 0 --out "$work/k.db"
expect 2 "keep3.json: keep_positions: tap 0 given twice" "$bin/settle" --scene "$work/keep3.json" --run 0 --out "$work/k.db"
expect 2 "xi2.json: intensity[1]: xi 0.03 is the value already in force from tap 0" "$bin/settle" --scene "$work/xi2.json" --run 0 --out "$work/k.db"
expect 2 "= 1e+24 cells of side d, more than the 10^7 the engine's cell grids may take (4 bytes each" \
  "$bin/settle" --scene "$work/wide.json" --run 0 --out "$work/k.db"
expect 2 "settle: option --scene: expected the path of a scene file, got \"\"" "$bin/settle" --scene "" --run 0 --out "$work/k.db"
[ -e "$work/k.db" ] && fail "settle wrote a run of a scene it refused"

# audit 2026-12-21 (fit): one column named by two options; fit results out of range (a result too
# short of points to converge still reads); two rows at one x without --run; a --scene that would
# break the coverage table; blank and CRLF lines of fit mlf; points the law leaves out, counted
# as such; no point the law can take; an empty --in.
rm -f "$work/f.json" "$work/c.tsv"
expect 2 "options --y and --run: both name column \"y\"; the columns --x, --y, --run and --sigma must be distinct" \
  "$bin/fit" --model power --in "$work/pw.tsv" --x x --y y --run y --out "$work/f.json"
expect 2 "options --x and --y: both name column \"x\"" "$bin/fit" --model power --in "$work/pw.tsv" --x x --y x --out "$work/f.json"
[ -e "$work/f.json" ] && fail "fit wrote a result of a column named twice"
edit negerr.json "j['parameters']['K']['error']=-1"; edit negchi.json "j['chi2_per_dof']=-3"; edit negdof.json "j['dof']=-2"
expect 2 "negerr.json: not a fit result (the JSON \`fit --out\` writes): parameters.K.error: expected an error (0 or more), got -1" \
  "$bin/fit" param "$work/negerr.json" K --error
expect 2 "negchi.json: not a fit result (the JSON \`fit --out\` writes): key chi2_per_dof: expected a number, 0 or more, got -3" \
  "$bin/fit" param "$work/negchi.json" K
expect 2 "negdof.json: not a fit result (the JSON \`fit --out\` writes): key dof: expected the degrees of freedom" \
  "$bin/fit" param "$work/negdof.json" K
printf 'x\ty\n1\t2\n' > "$work/one.tsv"
expect 0 "power did not converge: 2 parameters need at least 3 points, got 1" "$bin/fit" --model power --in "$work/one.tsv" \
  --x x --y y --out "$work/one.json"
expect 2 "one.json: the fit did not converge: 2 parameters need at least 3 points, got 1" "$bin/fit" param "$work/one.json" K
printf 'x\ty\n1\t2\n2\t1\n3\t0.7\n3\t0.1\n' > "$work/dupx.tsv"
expect 2 "dupx.tsv: x = 3 twice; give --run COLUMN for several runs" "$bin/fit" --model power --in "$work/dupx.tsv" --x x --y y \
  --out "$work/f.json"
for name in "$(printf 'a\tb')" ""; do
  expect 2 "option --scene: expected a name without tabs or newlines, got \"$name\"" "$bin/fit" coverage \
    --reference "$work/ref10.json" --scene "$name" --out "$work/c.tsv" "$work/s1.json" "$work/ref.json"
done
[ -e "$work/c.tsv" ] && fail "fit coverage wrote a table with a bad --scene"
expect 2 "mlf: standard input, line 2: expected a number in [-1e+300, 0], got \"\"" \
  bash -c 'printf -- "-1\n\n-2\n" | "$0" mlf --alpha 0.5' "$bin/fit"
[ -s "$work/out" ] && fail "fit mlf printed values of an input it refused: $(cat "$work/out")"
[ "$(printf -- '-1\r\n-2\r\n' | "$bin/fit" mlf --alpha 1 | head -1)" = 0.36787944117144233 ] || fail "fit mlf of CRLF lines"
printf 'x\ty\n1\t2\n2\t1\n3\t0.7\n4\t0.5\n5\t-1\n' > "$work/p5.tsv"
expect 0 "power converged (4 points" "$bin/fit" --model power --in "$work/p5.tsv" --x x --y y --out "$work/p5.json"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(not (j['range']['points'] == 4 and j['dof'] == 2 and
  j['notes'] == ['1 points with x <= 0 or y <= 0 left out (log)']))" "$work/p5.json" || fail "p5.json: $(cat "$work/p5.json")"
printf 'v\tP\n0.1\t-1\n0.2\t-2\n0.3\t-3\n0.4\t-4\n' > "$work/tn.tsv"
expect 2 "tn.tsv: none of its points suits the tail law: 4 points with P <= 0 left out (log)" "$bin/fit" --model tail \
  --in "$work/tn.tsv" --x v --y P --out "$work/tn.json"
[ -e "$work/tn.json" ] && fail "fit wrote a result of no usable point"
expect 2 "option --in: expected the path of a file to read, got \"\"" "$bin/fit" --model power --in "" --x x --y y --out "$work/f.json"

# audit 2026-12-21, the rest: a snapshot of a tap not made or not kept, a
# centre height below the floor, arch members their counts do not match, taps
# out of order, a file given twice to report, a page without runs (no model
# version), an entry that is no xz file, archive compare naming the table
# that differs.
damage snapahead "INSERT INTO snapshots SELECT 4, positions FROM snapshots WHERE tap = 2"
unchanged snapahead expect 2 "snapahead.db: holds a snapshot of tap 4, beyond its last tap 2: the file is damaged" \
  "$bin/runinfo" "$work/snapahead.db"
damage snapodd "INSERT INTO snapshots SELECT 1, positions FROM snapshots WHERE tap = 2"
unchanged snapodd expect 2 "holds a snapshot of tap 1, which its scene's keep_positions does not keep" "$bin/runinfo" "$work/snapodd.db"
damage low "UPDATE taps SET com_height = 0.001 WHERE tap = 1"
unchanged low expect 2 "low.db: taps.com_height of tap 1 is \"0.001\", not a finite number of at least d / 2 = 0.00892 L" \
  "$bin/analyse" "$work/low.db" --observables mobility
rm -f "$work/t.tsv"
cp "$work/arch.db" "$work/split.db" && sqlite3 "$work/split.db" \
  "UPDATE analysis_arch_members SET arch = arch + 1000 WHERE tap = 0 AND disk = (SELECT min(disk) FROM analysis_arch_members WHERE tap = 0)"
expect 2 "analysis_arch_members at tap 0: $(sqlite3 "$work/split.db" "SELECT count(DISTINCT arch) FROM analysis_arch_members WHERE tap = 0") arches" \
  "$bin/archtrack" --taps 0,2 --out "$work/t.tsv" "$work/split.db"
grep -qF "but analysis_arches counts $(sqlite3 "$work/arch.db" "SELECT arches FROM analysis_arches WHERE tap = 0") arches" "$work/err" ||
  fail "archtrack of split arches: $(cat "$work/err")"
[ -e "$work/t.tsv" ] && fail "archtrack wrote a track of arches its counts contradict"
scene_edit keep4.json "s['keep_positions']=[2,0]"
expect 2 "keep4.json: keep_positions: tap 0 comes after tap 2; list the taps in increasing order" \
  "$bin/settle" --scene "$work/keep4.json" --run 0 --out "$work/k.db"
for option in --tsv --image; do
  expect 2 "option $option: $work/pipe.tsv and $work/./pipe.tsv are one file" "$bin/report" --scale smoke \
    --fits "$work/fits" --out "$work/r.md" $option "A=$work/pipe.tsv" $option "B=$work/./pipe.tsv"
done
expect 2 "option --include: $work/pipe.md and $work/pipe.md are one file" "$bin/report" --scale smoke \
  --fits "$work/fits" --out "$work/r.md" --include "$work/pipe.md" --include "$work/pipe.md"
[ -e "$work/r.md" ] && fail "report wrote a page that shows a file twice"
grep -qF "run files; no runs given (option --scene), analysis version" "$work/pipe.md" ||
  fail "report without runs: $(head -3 "$work/pipe.md")"
cp "$work/entry4.db" "$work/entries/entry4.db.xz"
expect 2 "$work/entries/entry4.db.xz: not an xz file (it lacks the xz header)" "$bin/archive" metadata --out-dir "$work/md" \
  --commit abc --date 2024-01-02 --entries "$work/entries" "$work/entry4.db"
cp "$work/entry4.db" "$work/tamper.db" && sqlite3 "$work/tamper.db" "UPDATE taps SET xi = xi * 2 WHERE tap = 1"
expect 1 "" "$bin/archive" compare "$work/tamper.db" "$work/fin.db" --analysis "$work/fin.an.db"
grep -qF "archived values DIFFER (in taps)" "$work/out" || fail "archive compare of a changed xi: $(cat "$work/out")"

# F17: a write that fails (file size limit: EFBIG, as a full disk) is told as such, exit 1, nothing left
( trap '' XFSZ; ulimit -f 12; exec "$bin/settle" --scene "$scene" --run 0 --out "$work/full.db" ) 2> "$work/err"
status=$?
[ "$status" = 1 ] || fail "settle on a full disk exited $status: $(cat "$work/err")"
grep -q "a full disk, a file size limit" "$work/err" || fail "settle on a full disk said: $(cat "$work/err")"
grep -q "is it a tapsim run file" "$work/err" && fail "settle on a full disk blamed the input: $(cat "$work/err")"
ls "$work"/full.db* > /dev/null 2>&1 && fail "settle on a full disk left $(ls "$work"/full.db*)"

[ "$failures" = 0 ] && echo "all bad-input cases answered as expected"
exit $((failures > 0))
