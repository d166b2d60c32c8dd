#!/usr/bin/env bash
# deps.sh [--configure COMMAND] NEED...: what the build (the Makefile's
# BUILD_NEEDS, with its CMake configure) and the tests (TEST_NEEDS) need,
# checked first and installed only where missing.
#   PACKAGE          a Debian package of a library or tool CMake looks for:
#                    needed only if COMMAND (the configure) fails
#   PACKAGE:PROGRAM  needed only if PROGRAM is not on PATH
#   PACKAGE%MODULE   needed only if Debian's python3 cannot import MODULE
# A need is met when the configure succeeds or the program is found, whatever
# installed it (apt, modules, a cluster's own Slurm); then nothing is
# installed and nothing asked. Otherwise the packages dpkg does not list as
# installed are installed with apt-get (as root, else through sudo), no
# service they bring started (policy-rc.d says no for the time of the
# install, if the machine has no policy of its own); on a machine without
# apt-get their names are printed. No service is ever started or stopped.
set -euo pipefail
configure=
if [ "${1:-}" = --configure ]; then configure=$2; shift 2; fi

installed() { dpkg-query -W -f='${Status}\n' "$1" 2> /dev/null | grep -q 'install ok installed'; }
missing=()
want() { case " ${missing[*]} " in *" $1 "*) ;; *) installed "$1" || missing+=("$1") ;; esac; }

log=$(mktemp)
trap 'rm -f "$log"' EXIT
configured=1
[ -z "$configure" ] || bash -c "$configure" > "$log" 2>&1 || configured=
for need in "$@"; do
  case $need in
    *:*) command -v "${need#*:}" > /dev/null || want "${need%%:*}" ;;
    *%*) /usr/bin/python3 -c "import ${need#*%}" 2> /dev/null || want "${need%%\%*}" ;;
    *) [ -n "$configured" ] || want "$need" ;;
  esac
done

if [ ${#missing[@]} -eq 0 ]; then
  [ -n "$configured" ] && exit 0
  cat "$log"
  echo "deps: the configure failed (above) although every package it needs is installed" >&2
  exit 1
fi
if ! command -v apt-get > /dev/null; then
  echo "deps: missing (as Debian names them): ${missing[*]}; install them, or make them found, and rerun" >&2
  exit 1
fi
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
echo "deps: installing ${missing[*]}"
policy=/usr/sbin/policy-rc.d
if [ ! -e "$policy" ]; then
  printf '#!/bin/sh\nexit 101\n' | "${sudo[@]}" tee "$policy" > /dev/null
  "${sudo[@]}" chmod 755 "$policy"
  trap '"${sudo[@]}" rm -f "$policy"; rm -f "$log"' EXIT
fi
{ "${sudo[@]}" apt-get update -qq &&
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"; } > "$log" 2>&1 ||
  { cat "$log"; echo "deps: could not install ${missing[*]}; install them and rerun" >&2; exit 1; }
[ -z "$configure" ] || bash -c "$configure" > "$log" 2>&1 ||
  { cat "$log"; echo "deps: the configure still fails (above) after installing ${missing[*]}" >&2; exit 1; }
