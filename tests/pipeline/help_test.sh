#!/usr/bin/env bash
# Every stage (and subcommand) explains itself with --help, exit status 0; an
# unknown option, a missing value and a stray argument are bad input: exit
# status 2, the message naming them.
set -uo pipefail
bin=$1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect STATUS TEXT CMD...: CMD exits with STATUS and its output contains TEXT.
expect() {
  local status=$1 text=$2; shift 2
  local out got
  out=$("$@" 2>&1); got=$?
  [ "$got" = "$status" ] || fail "$* exited $got, expected $status: $out"
  grep -qF -- "$text" <<< "$out" || fail "$*: no \"$text\" in: $out"
}

stages="settle tap runinfo analyse plan collect archtrack fit report archive"
for s in $stages; do
  [ -x "$bin/$s" ] || { fail "no executable $bin/$s"; continue; }
  expect 0 "Usage: $s" "$bin/$s" --help
  expect 0 "Exit status" "$bin/$s" -h
  expect 2 "$s: unknown option --no-such-option (see --help)" "$bin/$s" --no-such-option
done
# no stage is left out of the list above
for f in "$bin"/*; do
  case " $stages " in *" $(basename "$f") "*) ;; *) fail "$(basename "$f") is not checked here: add it to the list" ;; esac
done
for sub in mlf param; do expect 0 "Usage: fit $sub" "$bin/fit" $sub --help; done
for sub in pack scene compare metadata check; do expect 0 "Usage: archive $sub" "$bin/archive" $sub --help; done

expect 2 "settle: --scene: 1 required FILE missing" "$bin/settle" --scene
expect 2 "settle: --out is required" "$bin/settle" --scene s.json --run 0
expect 2 "settle: option --run: expected an integer in [0, 1000000], got \"-1\"" "$bin/settle" --scene s.json --run -1 --out r.db
expect 2 "tap: RUN.db is required" "$bin/tap"
expect 2 "tap: unexpected argument \"second.db\"" "$bin/tap" first.db second.db
expect 2 "fit: --model is required" "$bin/fit" --in d.tsv --x t --y rho --out f.json
expect 2 "fit: option --alpha: expected a number in [1e-300, 1], got \"2\"" "$bin/fit" mlf --alpha 2 -1
expect 2 "archive: A subcommand is required" "$bin/archive"
expect 2 "report: --fits is required" "$bin/report" --scale smoke --out r.md
# negative numbers are values, not options
[ "$("$bin/fit" mlf --alpha 1 -1 -2 | wc -l)" = 2 ] || fail "fit mlf --alpha 1 -1 -2 did not print two values"

[ "$failures" = 0 ] && echo "every stage: --help, and bad command lines answered with exit status 2"
exit $((failures > 0))
