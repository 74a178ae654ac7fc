#!/usr/bin/env bash
# make test-cluster: the CI config (config/ci.yaml) through Snakemake's Slurm executor
# (profiles/slurm) on a single-node Slurm cluster started here, and its gathered datasets
# checked against the committed baselines (= a local run), as tests/test_pipeline.py does.
#
# Steps: install Slurm and MUNGE from Debian's packages if missing; write a private munge
# key and a single-node slurm.conf for this machine; start munged, slurmctld and slurmd
# (their pids recorded, all stopped again by the EXIT trap, even on failure); wait for the
# node to be idle; run the workflow in a temporary copy; compare.  Every wait is bounded
# and every command has a timeout: when Slurm cannot start this prints one line and
# exits non-zero.
#
# Needs root (apt-get, daemons, /etc/slurm/slurm.conf).  Refuses to run beside a Slurm or
# a slurm.conf that it did not write itself.  Keeps its directory (logs) when it fails, or
# always with KEEP_WORK=1.
set -euo pipefail
shopt -s extglob

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=$ROOT/.venv/bin
CONF=/etc/slurm/slurm.conf
MARK="# written by wingstore tests/cluster/run_cluster_test.sh (make test-cluster)"
SNAKEMAKE_TIMEOUT=${SNAKEMAKE_TIMEOUT:-1200}  # seconds for the whole Slurm run
START=$SECONDS

WORK=""
say() { echo "test-cluster: $*"; }
# One line on stderr, then exit 1 (the EXIT trap stops what was started).
fail() { echo "test-cluster: FAILED: $*${WORK:+ (logs: $WORK)}" >&2; exit 1; }

# --- cleanup: everything this script started, by pid ---------------------------------
WROTE_CONF=0
MUNGED_PID="" CTLD_PID="" SLURMD_PID="" SNAKEMAKE_PID=""

# stop_pid PID NAME [GRACE [SIGNAL]]: SIGNAL (TERM), up to GRACE s (10), then KILL it and
# its children.
stop_pid() {
    local pid=$1 name=$2 grace=${3:-10} signal=${4:-TERM} i
    [[ -n $pid ]] && kill -0 "$pid" 2>/dev/null || return 0
    kill -"$signal" "$pid" 2>/dev/null || true
    for i in $(seq 1 $((2 * grace))); do
        kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null || true; return 0; }
        sleep 0.5
    done
    echo "test-cluster: $name (pid $pid) did not stop on TERM, killing it" >&2
    pkill -KILL -P "$pid" 2>/dev/null || true
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
}

pids_in() {  # pids_in DIR: processes whose working directory is DIR or below
    local d
    for d in /proc/[0-9]*; do
        [[ $(readlink "$d/cwd" 2>/dev/null) == "$1"?(/*) ]] && echo "${d#/proc/}"
    done
    return 0
}
stop_leftover() {  # stop_leftover PIDFILE NAME: only a live process of that name
    local pid
    pid=$(cat "$1" 2>/dev/null) || return 0
    [[ $(ps -p "$pid" -o comm= 2>/dev/null) == "$2" ]] && stop_pid "$pid" "leftover $2"
    return 0
}
cleanup() {
    local rc=$?
    set +e
    trap - EXIT INT TERM
    # Interrupted during the run: on INT (passed on by timeout) snakemake cancels its Slurm
    # jobs and exits; on TERM it would wait for them to finish.
    stop_pid "$SNAKEMAKE_PID" snakemake 60 INT
    if [[ -n $CTLD_PID ]] && kill -0 "$CTLD_PID" 2>/dev/null; then
        # Every job on this private cluster is this test's: cancel what is left, so that
        # no slurmstepd outlives the daemons.
        timeout 10 scancel --user="$(id -un)" >/dev/null 2>&1
        for _ in $(seq 1 20); do
            [[ -z $(timeout 5 squeue -h -t running,completing,pending -o %i 2>/dev/null) ]] \
                && break
            sleep 0.5
        done
    fi
    stop_pid "$SLURMD_PID" slurmd
    stop_pid "$CTLD_PID" slurmctld
    stop_pid "$MUNGED_PID" munged
    # shellcheck disable=SC2046
    [[ -n $WORK ]] && kill -KILL $(pids_in "$WORK") 2>/dev/null  # stragglers, if any
    if [[ $WROTE_CONF == 1 ]] && head -n 1 "$CONF" 2>/dev/null | grep -qxF "$MARK"; then
        rm -f "$CONF"
    fi
    if [[ -n $WORK && $rc == 0 ]]; then
        if [[ -z ${KEEP_WORK:-} ]]; then rm -rf "$WORK"; else say "kept $WORK"; fi
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'echo "test-cluster: FAILED: interrupted${WORK:+ (logs: $WORK)}" >&2; exit 130' INT
trap 'echo "test-cluster: FAILED: terminated${WORK:+ (logs: $WORK)}" >&2; exit 143' TERM

# --- install -------------------------------------------------------------------------
[[ -x $BIN/snakemake ]] || fail "no $BIN/snakemake: run 'make test' (or the Makefile's install) first"
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null \
        || ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
    [[ $(id -u) == 0 ]] || fail "Slurm is not installed and only root can install it (apt-get install slurm-wlm munge)"
    say "installing slurm-wlm and munge from Debian's packages"
    timeout 300 apt-get update -qq >/dev/null \
        || fail "apt-get update failed or timed out: cannot install Slurm"
    DEBIAN_FRONTEND=noninteractive timeout 900 apt-get install -y -qq --no-install-recommends \
        slurm-wlm munge >/dev/null \
        || fail "apt-get install slurm-wlm munge failed or timed out"
fi
[[ $(id -u) == 0 ]] || fail "must run as root (it starts slurmctld/slurmd as root and writes $CONF)"

# --- leftovers of an earlier run that was killed before its trap ran -------------------
# Its slurm.conf (marked) names its directory and pid files.  Stop, by pid: the processes
# working in that directory (its snakemake, its jobs; on INT snakemake cancels its jobs),
# then whatever jobs are left, then its daemons, then any straggler.
if [[ -e $CONF ]] && head -n 1 "$CONF" | grep -qxF "$MARK"; then
    old=$(sed -n 's/^StateSaveLocation=//p' "$CONF")
    old=${old%/state}
    if [[ $old == /tmp/wingstore-slurm.* ]]; then
        say "stopping what an interrupted run left behind ($old)"
        # shellcheck disable=SC2046
        kill -INT $(pids_in "$old/workflow-copy") 2>/dev/null || true
        for _ in $(seq 1 20); do [[ -z $(pids_in "$old/workflow-copy") ]] && break; sleep 1; done
        timeout 10 scancel --user="$(id -un)" >/dev/null 2>&1 || true
        for _ in $(seq 1 10); do
            [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null) ]] && break
            sleep 1
        done
    fi
    stop_leftover "$(sed -n 's/^SlurmdPidFile=//p' "$CONF")" slurmd
    stop_leftover "$(sed -n 's/^SlurmctldPidFile=//p' "$CONF")" slurmctld
    sock=$(sed -n 's/^AuthInfo=socket=//p' "$CONF")
    [[ -n $sock ]] && stop_leftover "$(dirname "$sock")/munged.pid" munged
    if [[ $old == /tmp/wingstore-slurm.* ]]; then
        # shellcheck disable=SC2046
        kill -KILL $(pids_in "$old") 2>/dev/null || true
    fi
    rm -f "$CONF"
fi

# --- refuse to clash with a Slurm this script did not start ---------------------------
for daemon in slurmctld slurmd; do
    if pid=$(pgrep -x "$daemon"); then
        fail "a $daemon is already running (pid $(echo $pid | tr '\n' ' ')): this test starts its own single-node cluster; stop that one first"
    fi
done
if [[ -e $CONF ]] && ! head -n 1 "$CONF" | grep -qxF "$MARK"; then
    fail "$CONF exists and was not written by this test: not overwriting a real Slurm configuration"
fi

# --- private directory, munge key and slurm.conf ------------------------------------
WORK=$(mktemp -d /tmp/wingstore-slurm.XXXXXX)
chmod 755 "$WORK"  # munged wants its socket directory reachable by everyone
mkdir -m 755 "$WORK/munge"
mkdir -m 700 "$WORK/state" "$WORK/spool"
timeout 30 mungekey --create --keyfile="$WORK/munge/munge.key" \
    || fail "mungekey could not create a key"

NODE=$(hostname -s 2>/dev/null || uname -n)
# This machine as slurmd sees it (CPUs, sockets, cores, threads, RealMemory), less 5 % of
# the memory so that a small fluctuation cannot drain the node ("Low RealMemory").
NODELINE=$(timeout 30 slurmd -C | head -n 1) || fail "slurmd -C failed"
MEM=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$NODELINE")
[[ -n $MEM ]] || fail "slurmd -C printed no RealMemory: '$NODELINE'"
NODELINE=$(sed "s/RealMemory=[0-9]*/RealMemory=$((MEM * 95 / 100))/" <<<"$NODELINE")

mkdir -p "$(dirname "$CONF")"
cat >"$CONF" <<EOF
$MARK
# A single-node cluster on this machine, for the test only; removed when the test ends.
ClusterName=wingstoretest
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$WORK/munge/munge.socket
SlurmctldPort=6817
SlurmdPort=6818
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
# No cgroups in a container: track processes by parent pid, bind no tasks.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
# No accounting (no slurmdbd): sacct has nothing, so Snakemake asks squeue, which shows a
# finished job for MinJobAge seconds.  The Slurm executor needs MinJobAge >= 3 x its
# first status-check delay (slurm-init-seconds-before-status-checks, 40 s by default).
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MinJobAge=600
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
$NODELINE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
WROTE_CONF=1

# --- daemons ---------------------------------------------------------------------------
unset SLURM_CONF  # the client commands read $CONF
started() {  # started PID NAME LOG: still alive one second later?
    sleep 1
    kill -0 "$1" 2>/dev/null \
        || fail "$2 did not start: $(tail -n 3 "$3" 2>/dev/null | tr '\n' ' ')"
}
(cd "$WORK" && exec munged -F --socket="$WORK/munge/munge.socket" \
    --key-file="$WORK/munge/munge.key" --log-file="$WORK/munge/munged.log" \
    --pid-file="$WORK/munge/munged.pid" --seed-file="$WORK/munge/munged.seed") \
    >"$WORK/munged.out" 2>&1 &
MUNGED_PID=$!
started "$MUNGED_PID" munged "$WORK/munged.out"
timeout 10 bash -c "munge -n -S '$WORK/munge/munge.socket' | unmunge -S '$WORK/munge/munge.socket'" \
    >/dev/null 2>&1 || fail "munged does not answer on $WORK/munge/munge.socket"

(cd "$WORK" && exec slurmctld -D -i) >"$WORK/slurmctld.out" 2>&1 &
CTLD_PID=$!
started "$CTLD_PID" slurmctld "$WORK/slurmctld.log"
(cd "$WORK" && exec slurmd -D) >"$WORK/slurmd.out" 2>&1 &
SLURMD_PID=$!
started "$SLURMD_PID" slurmd "$WORK/slurmd.log"

state=""
for _ in $(seq 1 60); do  # at most ~60 s for the node to register
    kill -0 "$CTLD_PID" 2>/dev/null || fail "slurmctld died: $(tail -n 3 "$WORK/slurmctld.log" | tr '\n' ' ')"
    kill -0 "$SLURMD_PID" 2>/dev/null || fail "slurmd died: $(tail -n 3 "$WORK/slurmd.log" | tr '\n' ' ')"
    state=$(timeout 5 sinfo -h -N -n "$NODE" -o %T 2>/dev/null || true)
    [[ $state == idle ]] && break
    sleep 1
done
[[ $state == idle ]] || fail "node $NODE not idle after 60 s (state '${state:-none}'): $(tail -n 3 "$WORK/slurmctld.log" | tr '\n' ' ')"
UP_SECONDS=$((SECONDS - START))
say "Slurm up: node $NODE idle ($(timeout 5 sinfo -h -N -n "$NODE" -o '%c CPUs, %m MB'), ${UP_SECONDS} s)"

# --- the workflow through the Slurm executor, in a copy -----------------------------
WF=$WORK/workflow-copy
mkdir "$WF"
cp -r "$ROOT/Snakefile" "$ROOT/config" "$ROOT/workflow" "$ROOT/profiles" "$WF/"
export PATH="$BIN:$PATH" OPENBLAS_NUM_THREADS=1
say "snakemake --profile profiles/slurm --configfile=config/ci.yaml (timeout ${SNAKEMAKE_TIMEOUT} s)"
RUN_START=$SECONDS
# --slurm-init-seconds-before-status-checks=5: poll squeue sooner than a real cluster
# should (5 s, then +10 s per quiet poll); 3 x 5 s is well below MinJobAge.
# On time-out, INT: snakemake cancels its Slurm jobs (TERM would let them run on).
(cd "$WF" && exec timeout --signal=INT --kill-after=60 "$SNAKEMAKE_TIMEOUT" "$BIN/snakemake" \
    --profile profiles/slurm --configfile=config/ci.yaml \
    --slurm-init-seconds-before-status-checks=5 all) >"$WORK/snakemake.log" 2>&1 </dev/null &
SNAKEMAKE_PID=$!
if ! wait "$SNAKEMAKE_PID"; then
    SNAKEMAKE_PID=""
    tail -n 30 "$WORK/snakemake.log" >&2
    fail "the Slurm run failed or timed out after $((SECONDS - RUN_START)) s (its log: snakemake.log)"
fi
SNAKEMAKE_PID=""
RUN_SECONDS=$((SECONDS - RUN_START))
# What went to Slurm (squeue still lists finished jobs for MinJobAge = 600 s).
JOBS=$(timeout 10 squeue -h --states=all -o '%C CPU, %m, %l, %T' | sort | uniq -c \
    | awk '{n = $1; $1 = ""; printf "%s%d x (%s)", (NR > 1 ? "; " : ""), n, substr($0, 2)}')
say "Slurm run done in ${RUN_SECONDS} s (Slurm up in ${UP_SECONDS} s); Slurm jobs: ${JOBS:-none}"

# --- compare with the baselines (a local run); its last line counts the checks ---------
timeout 300 "$BIN/python" "$ROOT/tests/cluster/compare.py" "$WF" \
    || fail "the Slurm run does not match the local run (see above)"
