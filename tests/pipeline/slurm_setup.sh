#!/usr/bin/env bash
# Installs what tests/pipeline/slurm_test.sh needs, Debian's slurm-wlm and
# munge, if they are missing (apt-get as root, else through sudo), and makes
# sure no system munge or Slurm service runs: the test starts its own daemons
# in a scratch folder. Only CI calls it (.ci/run); without it the test skips.
set -euo pipefail
packages=(slurm-wlm munge)
services=(slurmctld slurmd munge)
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
start=$(date +%s)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "slurm_setup: installing ${missing[*]}"
  # Debian starts a package's service on install unless policy-rc.d says no:
  # say no for the time of this install, if the machine has no policy of its own.
  policy=/usr/sbin/policy-rc.d own_policy=
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' | "${sudo[@]}" tee "$policy" > /dev/null
    "${sudo[@]}" chmod 755 "$policy"
    own_policy=1
    trap '"${sudo[@]}" rm -f "$policy"' EXIT
  fi
  "${sudo[@]}" apt-get update -qq
  log=$(mktemp)
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" > "$log" 2>&1 ||
    { cat "$log"; rm -f "$log"; echo "slurm_setup: could not install ${missing[*]}" >&2; exit 1; }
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
    echo "slurm_setup: a system daemon still runs (pid $(cat "$pidfile"), $pidfile); stop it" >&2
    exit 1
  fi
done
version() { dpkg-query -W -f='${Version}' "$1"; }
echo "slurm_setup: slurm-wlm $(version slurm-wlm) and munge $(version munge) ready in $(( $(date +%s) - start )) s"
