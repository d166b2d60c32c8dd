#!/usr/bin/env bash
# deps.sh PACKAGE...: what `make deps` runs (the Makefile lists the packages).
# Installs the Debian packages that are missing (apt-get as root, else through
# sudo), without starting any service they bring (policy-rc.d says no for the
# time of the install, if the machine has no policy of its own), then makes
# sure no system munge or Slurm service runs: tests/pipeline/slurm_test.sh
# starts daemons of its own in a scratch folder, and a system one would clash.
set -euo pipefail
services=(slurmctld slurmd munge)
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi

missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "deps: installing ${missing[*]}"
  policy=/usr/sbin/policy-rc.d own_policy=
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' | "${sudo[@]}" tee "$policy" > /dev/null
    "${sudo[@]}" chmod 755 "$policy"
    own_policy=1
    trap '"${sudo[@]}" rm -f "$policy"' EXIT
  fi
  log=$(mktemp)
  { "${sudo[@]}" apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"; } > "$log" 2>&1 ||
    { cat "$log"; rm -f "$log"; echo "deps: could not install ${missing[*]}; install them and rerun" >&2; exit 1; }
  rm -f "$log"
  if [ -n "$own_policy" ]; then "${sudo[@]}" rm -f "$policy"; trap - EXIT; fi
fi

# Whatever the service manager, leave the packaged services stopped and off.
for s in "${services[@]}"; do
  if [ -d /run/systemd/system ] && command -v systemctl > /dev/null; then
    "${sudo[@]}" systemctl disable --now "$s" > /dev/null 2>&1 || true
  elif [ -x "/etc/init.d/$s" ]; then
    "${sudo[@]}" "/etc/init.d/$s" stop > /dev/null 2>&1 || true
    command -v update-rc.d > /dev/null && "${sudo[@]}" update-rc.d "$s" disable > /dev/null 2>&1 || true
  fi
done
for pidfile in /run/munge/munged.pid /run/slurmctld.pid /run/slurmd.pid /run/slurm/slurmctld.pid /run/slurm/slurmd.pid; do
  if [ -s "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2> /dev/null; then
    echo "deps: a system daemon still runs (pid $(cat "$pidfile"), $pidfile); stop it, then run make deps again" >&2
    exit 1
  fi
done
