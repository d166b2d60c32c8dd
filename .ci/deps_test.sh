#!/usr/bin/env bash
# deps.sh on made-up machines: dpkg-query, apt-get, sudo and id are stand-ins
# that say which packages are installed and record what would be run with
# privileges (nothing is); the configure is a command that fails until the
# stand-in apt-get has "installed" something.
#  1. every need met: nothing printed, nothing run through sudo
#  2. the configure fails: only the libraries dpkg lacks, and the programs not
#     found, are installed, in one apt-get install; a program found is not;
#     a Python module's package only where python3 cannot import the module
#  3. the configure fails with every package installed: exit 1, its log shown
#  4. no apt-get: exit 1, naming the missing packages
#  5. the Makefile's wiring (make -n on an empty build folder): the build
#     asks only for the build's needs, never Slurm or munge; make test
#     asks for those besides
set -euo pipefail
deps=$(cd "$(dirname "$0")" && pwd)/deps.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$work/base" "$work/apt"
for tool in bash grep mktemp rm cat touch; do ln -s "$(command -v "$tool")" "$work/base/$tool"; done
# dpkg-query: every package installed but those in $work/absent (one a line)
cat > "$work/base/dpkg-query" <<EOF
#!/bin/bash
grep -qxF "\${@: -1}" "$work/absent" && exit 1
echo 'install ok installed'
EOF
# sudo records its command; an apt-get install through it "installs"
cat > "$work/apt/sudo" <<EOF
#!/bin/bash
echo "\$*" >> "$work/sudo.log"
case " \$* " in *" apt-get install "*) touch "$work/installed" ;; esac
cat > /dev/null
EOF
printf '#!/bin/bash\necho 1000\n' > "$work/apt/id"
printf '#!/bin/bash\nexit 0\n' > "$work/apt/apt-get"
chmod +x "$work"/base/dpkg-query "$work"/apt/*
run() {  # run PATH ARGS...: deps.sh on that PATH, its output in $work/out
  local path=$1
  shift
  rm -f "$work/sudo.log" "$work/installed"
  PATH=$path "$work/base/bash" "$deps" "$@" > "$work/out" 2>&1
}
configure="test -e $work/installed"

printf 'libabsent-dev\n' > "$work/absent"
run "$work/apt:$work/base" --configure true libabsent-dev tool-pkg:bash || { cat "$work/out"; fail "1: exit status"; }
[ ! -s "$work/out" ] || { cat "$work/out"; fail "1: deps printed something with every need met"; }
[ ! -e "$work/sudo.log" ] || fail "1: deps ran $(cat "$work/sudo.log") with every need met"

printf 'libabsent-dev\nprog-pkg\nslurm-wlm\n' > "$work/absent"
run "$work/apt:$work/base" --configure "$configure" libabsent-dev libpresent-dev prog-pkg:no-such-program \
  slurm-wlm:bash || { cat "$work/out"; fail "2: exit status"; }
grep -qxF 'deps: installing libabsent-dev prog-pkg' "$work/out" || { cat "$work/out"; fail "2: what deps says it installs"; }
installs=$(grep -c 'apt-get install' "$work/sudo.log" || true)
[ "$installs" -eq 1 ] || fail "2: $installs apt-get installs"
grep -q 'apt-get install -y -qq --no-install-recommends libabsent-dev prog-pkg$' "$work/sudo.log" ||
  { cat "$work/sudo.log"; fail "2: the apt-get install"; }

# a Python module: wanted only where Debian's python3 cannot import it
printf 'py-absent\n' > "$work/absent"
run "$work/apt:$work/base" py-absent%no_such_module_here py-present%json || { cat "$work/out"; fail "2b: exit status"; }
grep -qxF 'deps: installing py-absent' "$work/out" || { cat "$work/out"; fail "2b: what deps says it installs for a module"; }

printf '' > "$work/absent"
if run "$work/apt:$work/base" --configure 'echo the configure says why; false' libpresent-dev; then
  fail "3: a failing configure passed"
fi
grep -qxF 'the configure says why' "$work/out" || { cat "$work/out"; fail "3: the configure's log is not shown"; }
[ ! -e "$work/sudo.log" ] || fail "3: deps ran $(cat "$work/sudo.log") with every package installed"

printf 'libabsent-dev\n' > "$work/absent"
if run "$work/base" --configure false libabsent-dev libpresent-dev; then fail "4: passed without apt-get"; fi
grep -qF 'missing (as Debian names them): libabsent-dev;' "$work/out" || { cat "$work/out"; fail "4: the message"; }
repo=$(cd "$(dirname "$0")/.." && pwd)
make -n -s -C "$repo" build BUILD="$work/build" > "$work/build.n" 2>&1 || { cat "$work/build.n"; fail "5: make -n build"; }
grep -q '^\.ci/deps\.sh --configure .* libcgal-dev .*gnuplot-nox:gnuplot' "$work/build.n" ||
  { cat "$work/build.n"; fail "5: make build does not check the build's needs"; }
! grep -qE 'slurm|munge|sqlite3:' "$work/build.n" || { cat "$work/build.n"; fail "5: make build asks for a test's needs"; }
make -n -s -C "$repo" test BUILD="$work/build" > "$work/test.n" 2>&1 || { cat "$work/test.n"; fail "5: make -n test"; }
grep -qE '^\.ci/deps\.sh .*munge:munged .*slurm-wlm:slurmctld' "$work/test.n" ||
  { cat "$work/test.n"; fail "5: make test does not check the tests' needs"; }
echo "passed: nothing installed when every need is met; only the missing packages otherwise; Slurm and munge for make test only"
