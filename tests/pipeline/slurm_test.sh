#!/usr/bin/env bash
# The pipeline on a real Slurm: a one-node cluster of Debian's slurm-wlm and
# munge on loopback (key, munged, slurmctld, slurmd), everything of theirs in
# one scratch folder (config, ports found free, spool, state, munge key,
# socket, pid and log files), beside whatever the machine runs: its own
# munged, slurmctld and slurmd, if any, are left as they were (checked at the
# end). Every daemon of the test is stopped by its pid at the end, pass or
# fail. Then:
#  1. `make -j2 figures SCALE=smoke LAUNCH='srun -N1 -n1 --exclusive'` in a
#     batch job of two tasks (as in the README's recipe) gives every run file the
#     results digest of a plain local `make figures SCALE=smoke`, and the
#     figures' data files byte for byte; two runs ran at once.
#  2. A run whose tap job is cancelled mid-way by scancel leaves no run file
#     that looks complete; the next `make runs` resumes it from its last tap
#     (the taps before it kept as they were) to the same digest, every tap
#     counted once.
#  3. A failing run fails make with one line naming the run and its log.
# Without the Slurm binaries it exits 77, which CTest reports as skipped;
# `make test` installs Debian's where none are found (.ci/deps.sh).
set -euo pipefail
repo=$1 build=$2
skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged mungekey munge slurmctld slurmd srun sbatch squeue scancel scontrol sinfo; do
  command -v "$tool" > /dev/null ||
    skip "no $tool on PATH: Slurm and munge are not installed (make test installs Debian's slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "this test runs its Slurm daemons as root, and it runs as $(id -un)"

work=$(mktemp -d)
chmod 755 "$work"  # munged wants every folder above its socket searchable by all
mkdir -p "$work"/{etc,munge,state,spool,log,run}
export SLURM_CONF=$work/etc/slurm.conf
# Every program this test starts carries this variable (the daemons, make and
# through srun the runs); the cleanup finds what is left by it.
mark=(env "TAPSIM_SLURM_TEST=$work")
marked() {
  local e p
  for e in /proc/[0-9]*/environ; do
    p=${e#/proc/} p=${p%/environ}
    { tr '\0' '\n' < "$e" | grep -qxF "TAPSIM_SLURM_TEST=$work"; } 2> /dev/null && echo "$p"
  done
  return 0
}
# The machine's own munge and Slurm daemons ("pid name", not this test's):
# the same before and after it.
system_daemons() {
  local ours
  ours=" $(marked | tr '\n' ' ') "
  ps -eo pid=,comm= | while read -r pid name; do
    case $name in munged | slurmctld | slurmd | slurmdbd) [[ $ours == *" $pid "* ]] || echo "$pid $name" ;; esac
  done
}
machine_daemons=$(system_daemons)
daemons=()  # "name pid", in the order started
watcher=    # the background loop that counts job steps
stop_pid() {  # stop_pid PID: TERM, up to 10 s, then KILL
  local i
  kill "$1" 2> /dev/null || return 0
  for i in $(seq 100); do kill -0 "$1" 2> /dev/null || return 0; sleep 0.1; done
  kill -9 "$1" 2> /dev/null || true
}
cleanup() {
  local status=$? i name pid ppid left
  trap - EXIT INT TERM
  [ -z "$watcher" ] || kill "$watcher" 2> /dev/null || true
  if [ ${#daemons[@]} -ge 3 ]; then  # the controller runs: cancel what it still has
    squeue -h -o %A 2> /dev/null | xargs -r scancel 2> /dev/null || true
    for i in $(seq 50); do [ -z "$(squeue -h -o %A 2> /dev/null)" ] && break; sleep 0.2; done
  fi
  for pid in $(marked); do  # make, srun and runs of a test that stopped half-way, not the daemons' own
    ppid=$(awk '{print $4}' "/proc/$pid/stat" 2> /dev/null) || continue
    case " ${daemons[*]} " in *" $pid "* | *" $ppid "*) ;; *) stop_pid "$pid" ;; esac
  done
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
    read -r name pid <<< "${daemons[i]}"
    stop_pid "$pid"
    wait "$pid" 2> /dev/null || true
  done
  left=$(marked)
  if [ -n "$left" ]; then
    echo "FAIL: processes of this test outlived the cleanup: $left"
    kill -9 $left 2> /dev/null || true
    status=1
  fi
  if [ "$(system_daemons)" != "$machine_daemons" ]; then
    echo "FAIL: the machine's own daemons changed: before: ${machine_daemons:-none}; after: $(system_daemons | tr '\n' ' ')"
    status=1
  fi
  if [ $status -ne 0 ] && [ -d "$work/log" ]; then
    for f in "$work"/log/*; do echo "--- last lines of $f"; tail -15 "$f"; done
  fi
  rm -rf "$work"
  exit $status
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
fail() { echo "FAIL: $*"; exit 1; }
wait_for() {  # wait_for SECONDS WHAT COMMAND...: until the command succeeds
  local limit=$1 what=$2 i
  shift 2
  for i in $(seq $((limit * 10))); do "$@" > /dev/null 2>&1 && return 0; sleep 0.1; done
  fail "$what within $limit s"
}
free_port() {  # a loopback TCP port that nothing listens on
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 40000))
    [ "$p" != "${1:-}" ] && ! (exec 3<> "/dev/tcp/127.0.0.1/$p") 2> /dev/null && { echo "$p"; return; }
  done
  fail "no free TCP port"
}

# ---- the cluster --------------------------------------------------------------
start=$(date +%s)
mungekey --create --keyfile="$work/munge/munge.key"
"${mark[@]}" munged --foreground --socket="$work/munge/munge.socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/run/munged.pid" --seed-file="$work/munge/munged.seed" --log-file="$work/log/munged.log" \
  > "$work/log/munged.out" 2>&1 &
daemons+=("munged $!")
wait_for 10 "munged did not answer" munge --socket="$work/munge/munge.socket" --no-input

host=$(hostname -s)
ctld_port=$(free_port) slurmd_port=$(free_port "$ctld_port")
node=$(slurmd -C | sed -n 1p)  # NodeName=<host> CPUs=... RealMemory=...: this machine as slurmd sees it
cat > "$SLURM_CONF" <<EOF
ClusterName=tapsim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
PlugStackConfig=$work/etc/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
KillWait=5
MailProg=/bin/true
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
: > "$work/etc/plugstack.conf"
"${mark[@]}" slurmctld -D > "$work/log/slurmctld.log" 2>&1 &  # -D: in the foreground, logging to stderr
daemons+=("slurmctld $!")
"${mark[@]}" slurmd -D > "$work/log/slurmd.log" 2>&1 &
daemons+=("slurmd $!")
node_idle() { [ "$(sinfo -h -o %T)" = idle ]; }
wait_for 30 "the node did not come up idle" node_idle
echo "cluster up in $(($(date +%s) - start)) s: $(sinfo -h -o '%N, %c CPUs, %m MB, %T'), ports $ctld_port and $slurmd_port"

# ---- 1. the same results through Slurm as here ----------------------------------
out() {  # out DIR: make's variables of a pipeline whose files all go to $work/DIR
  local d=$work/$1
  vars=(SCALE=smoke BUILD="$build" RUNS_DIR="$d/runs" PLAN_DIR="$d/plan" FIG_OUT="$d/figures" FIG_WORK="$d/work"
        REPORT="$d/report.md")
}
out local
here_vars=("${vars[@]}")
out slurm
slurm_vars=("${vars[@]}")
t=$(date +%s)
"${mark[@]}" make -s -C "$repo" -j2 figures "${here_vars[@]}" > "$work/local.log" 2>&1 || { tail -30 "$work/local.log"; fail "local make figures"; }
echo "local make figures SCALE=smoke in $(($(date +%s) - t)) s"

cat > "$work/figures.sbatch" <<EOF
#!/bin/sh
exec make -s -C $(printf %q "$repo") -j2 figures $(printf '%q ' "${slurm_vars[@]}")LAUNCH='srun -N1 -n1 --exclusive'
EOF
steps_seen() {  # the most job steps (not the batch step) that ran at once
  local most=0 n
  while :; do
    n=$(squeue -h -s -o %i 2> /dev/null | grep -c '\.[0-9]' || true)
    [ "$n" -gt "$most" ] && most=$n && echo "$most" > "$work/steps_seen"
    sleep 0.2
  done
}
echo 0 > "$work/steps_seen"
steps_seen &
watcher=$!
t=$(date +%s)
job=$("${mark[@]}" sbatch --parsable -N1 -n2 --mem-per-cpu=100M -J tapsim-figures -o "$work/slurm.log" "$work/figures.sbatch")
job_state() { scontrol show job "$job" | grep -o 'JobState=[A-Z]*'; }
while [[ $(job_state) =~ =(PENDING|CONFIGURING|RUNNING|COMPLETING)$ ]]; do sleep 0.5; done  # sbatch --wait polls slowly
[ "$(job_state)" = JobState=COMPLETED ] || { tail -30 "$work/slurm.log"; fail "make figures through Slurm: job $job $(job_state)"; }
kill "$watcher"
wait "$watcher" 2> /dev/null || true
watcher=
echo "make -j2 figures through srun in an sbatch job of 2 tasks in $(($(date +%s) - t)) s;" \
  "at most $(cat "$work/steps_seen") runs at once"
[ "$(cat "$work/steps_seen")" -ge 2 ] || fail "the two tasks of the job never ran two runs at once"

run_files() {  # run_files DIR: the run files <hash>.db in DIR (not the analysis files <hash>.<analysis hash>.db)
  ls "$1" | grep -E '^[0-9a-f]+\.db$' | sed "s#^#$1/#"
}
digests() {  # digests DIR: "file digest" for every run file in DIR
  local f
  for f in $(run_files "$1"); do echo "$(basename "$f") $("$build/bin/runinfo" --digest "$f")"; done
}
digests "$work/local/runs" > "$work/local.digests"
digests "$work/slurm/runs" > "$work/slurm.digests"
runs=$(wc -l < "$work/local.digests")
[ "$runs" -gt 0 ] || fail "the local make made no run file"
diff "$work/local.digests" "$work/slurm.digests" > /dev/null ||
  { diff "$work/local.digests" "$work/slurm.digests"; fail "the run files made through Slurm differ from the local ones"; }
[ -z "$(find "$work/slurm/runs" -name '*.part')" ] || fail "a finished make left a .part file"
for f in "$work"/local/figures/*.tsv; do  # the same but for the folder names in their block headers
  g=$work/slurm/figures/$(basename "$f")
  cmp -s <(sed "s#$work/local/#DIR/#g" "$f") <(sed "s#$work/slurm/#DIR/#g" "$g") ||
    { diff <(sed "s#$work/local/#DIR/#g" "$f") <(sed "s#$work/slurm/#DIR/#g" "$g") | head; fail "figure data $(basename "$f") differs through Slurm"; }
done
echo "all $runs run files have the local results digest; $(ls "$work"/local/figures/*.tsv | wc -l) figure data files are identical"

# ---- 2. a run cancelled mid-way ---------------------------------------------------
# The longest run of the smoke scale, made anew through srun from the login node.
runs_dir=$work/slurm/runs
label_of() { grep -A1 -F "$1: " "$work/slurm/plan/plan.mk" | sed -n 's/.*simulate,.*,\$@,\([^,)]*\).*$/\1/p'; }
longest=$(sed -n 's/^TAPS_\(.*\) := \([0-9]*\)$/\2 \1/p' "$work/slurm/plan/plan.mk" | sort -n | tail -1)
taps=${longest%% *}
entry=$(sed -n "/^RUNS_${longest#* } :=/{n;p}" "$work/slurm/plan/plan.mk" | tr -d ' \\')  # the entry of its first run
run=$runs_dir/$(basename "${entry%%.*}").db
[ -n "$run" ] && [ -f "$run" ] || fail "could not find the run file of the longest scene ($longest) in plan.mk"
label=$(label_of "$run")
rm "$run"
"${mark[@]}" make -s -C "$repo" runs "${slurm_vars[@]}" LAUNCH='srun -N1 -n1' > "$work/cancel.log" 2>&1 &
maker=$!
taps_in() { sqlite3 -cmd '.timeout 2000' "$1" 'SELECT count(*) - 1 FROM taps' 2> /dev/null || echo 0; }
tap_job() { squeue -h -n tap -t R -o %A; }
halfway() { [ -n "$(tap_job)" ] && [ -f "$run.part" ] && [ "$(taps_in "$run.part")" -ge $((taps / 5)) ]; }
wait_for 60 "the run $label did not get a fifth of its taps done through srun" halfway
job=$(tap_job)
scancel "$job"
if wait "$maker"; then fail "make succeeded although the job of $label was cancelled"; fi
done_taps=$(taps_in "$run.part")
echo "cancelled job $job of $label after $done_taps of $taps taps: make failed"
[ ! -e "$run" ] || fail "a cancelled run looks complete: $run"
[ -f "$run.part" ] || fail "the cancelled run's part file is gone"
[ "$done_taps" -lt "$taps" ] || fail "the run was complete before it was cancelled ($done_taps taps)"
grep -qF "run  $label  FAILED, its log: $run.log" "$work/cancel.log" ||
  { cat "$work/cancel.log"; fail "make did not name the cancelled run and its log"; }
for f in $(run_files "$runs_dir"); do  # every file that looks complete is: its digest is the local one
  grep -qxF "$(basename "$f") $("$build/bin/runinfo" --digest "$f")" "$work/local.digests" ||
    fail "$f looks complete but is not the local run"
done
timings() { sqlite3 -cmd '.timeout 2000' "$1" 'SELECT tap, cpu_seconds, host FROM timings ORDER BY tap'; }
kept=$(timings "$run.part")  # when and where each tap done before the cancel was made
"${mark[@]}" make -s -C "$repo" runs "${slurm_vars[@]}" LAUNCH='srun -N1 -n1' > "$work/resume.log" 2>&1 ||
  { cat "$work/resume.log"; fail "the make after the cancel"; }
[ -f "$run" ] && [ ! -e "$run.part" ] || fail "the next make did not finish $label"
[ "$(grep -c '^run ' "$work/resume.log")" -eq 1 ] || { cat "$work/resume.log"; fail "the make after the cancel ran other runs"; }
grep -qxF "$(basename "$run") $("$build/bin/runinfo" --digest "$run")" "$work/local.digests" ||
  fail "$label resumed after the cancel differs from the local run"
[ "$(timings "$run" | head -n "$(wc -l <<< "$kept")")" = "$kept" ] ||
  fail "the taps done before the cancel were made again (their timings changed), not resumed"
# one row of taps and of timings for each of the settling (tap -1) and taps 0..taps
counted=$(sqlite3 "$run" "SELECT (SELECT count(*) || ' ' || min(tap) || ' ' || max(tap) FROM taps) || ' ' ||
                                 (SELECT count(*) FROM timings)")
[ "$counted" = "$((taps + 2)) -1 $taps $((taps + 2))" ] ||
  fail "$label after the resume: rows, first and last tap, timings $counted; expected $((taps + 2)) -1 $taps $((taps + 2))"
echo "the next make resumed it from tap $done_taps (taps 0..$done_taps kept as they were) to the local digest;" \
  "taps 0..$taps each counted once"

# ---- 3. a failing run ---------------------------------------------------------------
run=$(sed -n 's/^\(.*\.db\): .*/\1/p' "$work/slurm/plan/plan.mk" | head -1)
label=$(label_of "$run")
rm "$run"
echo "this is not a run file" > "$run.part"
if "${mark[@]}" make -s -C "$repo" runs "${slurm_vars[@]}" LAUNCH='srun -N1 -n1' > "$work/fail.log" 2>&1; then
  fail "make succeeded with a broken run"
fi
line=$(grep -F "FAILED" "$work/fail.log" || true)
case "$line" in "run  $label  FAILED, its log: $run.log"*) ;; *)
  cat "$work/fail.log"; fail "make's failure does not name the run and its log in one line";; esac
grep -q "is not the run" "$run.log" || { cat "$run.log"; fail "the log of the failed run does not say why"; }
[ ! -e "$run" ] || fail "the failed run looks complete"
echo "a broken run fails make with: $line"
echo "its log ends: $(tail -3 "$run.log" | tr '\n' ' ')"
echo "passed in $(($(date +%s) - start)) s"
