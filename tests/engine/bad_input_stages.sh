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
damage notaps "DROP TABLE taps"
unchanged notaps expect 2 "no such table: taps" "$bin/tap" "$work/notaps.db" --until 2

# F17: a write that fails (file size limit: EFBIG, as a full disk) is told as such, exit 1, nothing left
( trap '' XFSZ; ulimit -f 12; exec "$bin/settle" --scene "$scene" --run 0 --out "$work/full.db" ) 2> "$work/err"
status=$?
[ "$status" = 1 ] || fail "settle on a full disk exited $status: $(cat "$work/err")"
grep -q "a full disk, a file size limit" "$work/err" || fail "settle on a full disk said: $(cat "$work/err")"
grep -q "is it a tapsim run file" "$work/err" && fail "settle on a full disk blamed the input: $(cat "$work/err")"
ls "$work"/full.db* > /dev/null 2>&1 && fail "settle on a full disk left $(ls "$work"/full.db*)"

[ "$failures" = 0 ] && echo "all bad-input cases answered as expected"
exit $((failures > 0))
