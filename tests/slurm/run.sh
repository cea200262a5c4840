#!/usr/bin/env bash
# make test-slurm: config/ci.yaml on a one-node SLURM cluster on localhost, through
# `snakemake --executor slurm` and workflow/profiles/slurm, and the same config with
# `snakemake --cores 2`. The points' values and errors must agree bit for bit, and the
# points must have gone to SLURM in the planned batches, each asking for what it needs.
# Needs root (apt-get, /etc/slurm) and no systemd: munged, slurmctld and slurmd are started
# here and stopped by PID on any exit, after their jobs are cancelled.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
export PATH="$ROOT/.venv/bin:$PATH"
CONF=/etc/slurm/slurm.conf # the job step strips SLURM_CONF, so only the default path works
MARK="# written by yielding tests/slurm/run.sh"
TIMEOUT=${SLURM_TEST_TIMEOUT:-1800} # seconds for each Snakemake run (the SLURM one took 774 to 852 s)

fail() {
    echo "test-slurm: $*" >&2
    exit 1
}
[ "$(id -u)" = 0 ] || fail "needs root (apt-get, $CONF, the daemons)"
if ! command -v slurmctld slurmd munged >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi
if [ -e "$CONF" ] && ! grep -qxF "$MARK" "$CONF"; then
    fail "$CONF exists and is not ours; refusing to replace it"
fi

retry() { # TRIES PAUSE COMMAND...: run COMMAND until it succeeds, at most TRIES times
    local tries=$1 pause=$2
    shift 2
    for ((n = 1; n <= tries; n++)); do
        "$@" && return 0
        sleep "$pause"
    done
    return 1
}
gone() { ! kill -0 "$1" 2>/dev/null; }
queue_empty() { [ -z "$(squeue -h -o %i 2>/dev/null)" ]; }
munge_up() { munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; }
node_idle() { [ "$(sinfo -h -N -o %T 2>/dev/null)" = idle ]; }

WORK=$(mktemp -d /tmp/yielding-slurm.XXXXXX)
PIDS=()  # munged, slurmctld, slurmd
CHILD="" # the running Snakemake's timeout, leader of its process group
cleanup() {
    local rc=$?
    set +e
    if [ -n "$CHILD" ] && ! gone "$CHILD"; then # interrupted: Snakemake cancels its jobs
        kill -INT "$CHILD"
        retry 60 1 gone "$CHILD" || kill -KILL -- "-$CHILD"
        wait "$CHILD"
    fi
    if [ ${#PIDS[@]} -gt 1 ]; then # slurmctld is up: end the jobs before their daemons
        scancel --full --user=root 2>/dev/null
        retry 30 1 queue_empty
    fi
    for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
        kill -TERM "${PIDS[i]}" 2>/dev/null
        retry 50 0.2 gone "${PIDS[i]}" || kill -KILL "${PIDS[i]}"
        wait "${PIDS[i]}"
    done
    rm -f "$CONF"
    if [ "$rc" = 0 ]; then
        rm -rf "$WORK"
    else
        for log in "$WORK"/*.log "$WORK"/*.err; do
            [ -f "$log" ] && echo "== $log" && tail -n 30 "$log"
        done
        echo "test-slurm: FAILED (rc $rc); everything is kept in $WORK" >&2
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

HOST=$(hostname -s)
MEM_MB=$(awk '/^MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
mkdir -p "$WORK"/{state,spool} /etc/slurm
cat >"$CONF" <<EOF
$MARK
ClusterName=yielding
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MinJobAge=65000
ReturnToService=2
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=2 RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

mkdir -p /run/munge
chown munge:munge /run/munge
setpriv --reuid=munge --regid=munge --init-groups munged --foreground 2>"$WORK/munged.err" &
PIDS+=($!)
retry 50 0.2 munge_up || fail "munged did not come up"
slurmctld -D 2>"$WORK/slurmctld.err" &
PIDS+=($!)
slurmd -D 2>"$WORK/slurmd.err" &
PIDS+=($!)
retry 60 1 node_idle || fail "node $HOST did not come up"
echo "test-slurm: SLURM $(sinfo --version | cut -d' ' -f2) on $HOST, 2 CPUs, $MEM_MB MB"

ci_run() { # DIR SNAKEMAKE_ARGS...: config/ci.yaml into DIR/results, Snakemake's output in DIR.log
    local dir=$1
    shift
    # In the background, so that a signal reaches the traps at once; SIGINT on timeout makes
    # Snakemake cancel its SLURM jobs (SIGTERM would wait for them to finish).
    timeout -s INT -k 60 "$TIMEOUT" snakemake -s "$ROOT/Snakefile" -d "$dir" --configfile "$ROOT/config/ci.yaml" \
        "$@" >"$dir.log" 2>&1 &
    CHILD=$!
    wait "$CHILD"
}
ci_run "$WORK/local" --cores 2
echo "test-slurm: local run done (${SECONDS} s)"
# the SLURM run plans its FFTs from the local run's wisdom, so that the two compare bit for bit
mkdir -p "$WORK/slurm/results" "$WORK/plan/results"
cp -rp "$WORK/local/results/fftw" "$WORK/slurm/results/"
cp -rp "$WORK/local/results/fftw" "$WORK/plan/results/"
on_slurm=(--workflow-profile "$ROOT/workflow/profiles/slurm")
ci_run "$WORK/plan" "${on_slurm[@]}" -n
ci_run "$WORK/slurm" "${on_slurm[@]}" --slurm-keep-successful-logs \
    --slurm-status-command squeue --slurm-init-seconds-before-status-checks 8
echo "test-slurm: SLURM run done (${SECONDS} s)"

python "$ROOT/tests/slurm/compare_points.py" "$WORK/local/results" "$WORK/slurm/results"
python "$ROOT/tests/slurm/check_batches.py" "$WORK/plan.log" "$WORK/slurm/.snakemake/slurm_logs"
