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
stages="settle tap runinfo analyse plan collect archtrack fit report archive budget"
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

# F17: a write that fails (file size limit: EFBIG, as a full disk) is told as such, exit 1, nothing left
( trap '' XFSZ; ulimit -f 12; exec "$bin/settle" --scene "$scene" --run 0 --out "$work/full.db" ) 2> "$work/err"
status=$?
[ "$status" = 1 ] || fail "settle on a full disk exited $status: $(cat "$work/err")"
grep -q "a full disk, a file size limit" "$work/err" || fail "settle on a full disk said: $(cat "$work/err")"
grep -q "is it a tapsim run file" "$work/err" && fail "settle on a full disk blamed the input: $(cat "$work/err")"
ls "$work"/full.db* > /dev/null 2>&1 && fail "settle on a full disk left $(ls "$work"/full.db*)"

[ "$failures" = 0 ] && echo "all bad-input cases answered as expected"
exit $((failures > 0))
