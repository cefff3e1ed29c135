#!/usr/bin/env bash
# A one-node SLURM cluster on this machine for `make test-slurm`: Debian's munge, slurmctld and
# slurmd, accounting off (as many small clusters run), every file under one state directory.
#
#   tools/slurm-cluster.sh start DIR   # writes DIR/slurm.conf, DIR/env; starts munged, slurmctld, slurmd
#   tools/slurm-cluster.sh stop DIR    # stops exactly the daemons whose pid files are in DIR
#
# Use the cluster with `. DIR/env` (sets SLURM_CONF).  Needs root and the Debian packages
# munge, slurmctld, slurmd, slurm-client (`apt-get install` them, or let `make test-slurm`
# say so).  No containers, no systemd.  Nothing outside DIR is written or stopped, except one
# symlink: /etc/slurm/slurm.conf -> DIR/slurm.conf, made only if no slurm.conf is there and
# removed by `stop`.  It is needed because the executor's job step (snakemake-executor-plugin-
# slurm-jobstep) drops SLURM_CONF before its inner `srun`, which then finds no configuration
# ("Could not establish a configuration source") unless it is at the default path.
set -euo pipefail
cmd=${1:?usage: slurm-cluster.sh start|stop DIR}
dir=$(realpath -m "${2:?usage: slurm-cluster.sh start|stop DIR}")

stop() {
    local name pid
    for name in slurmd slurmctld munged; do
        [[ -f "$dir/$name.pid" ]] || continue
        pid=$(cat "$dir/$name.pid")
        if kill -0 "$pid" 2>/dev/null; then
            kill "$pid" 2>/dev/null || true
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
            kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null || true
        fi
        rm -f "$dir/$name.pid"
    done
    if [[ -L /etc/slurm/slurm.conf && $(readlink /etc/slurm/slurm.conf) == "$dir/slurm.conf" ]]; then
        rm -f /etc/slurm/slurm.conf
    fi
}

start() {
    for exe in munged slurmctld slurmd sbatch squeue; do
        command -v "$exe" >/dev/null || {
            echo "slurm-cluster: '$exe' not found; install Debian's packages:" >&2
            echo "  apt-get install -y munge slurmctld slurmd slurm-client" >&2
            exit 2
        }
    done
    [[ $(id -u) == 0 ]] || { echo "slurm-cluster: needs root (slurmd runs jobs as users)" >&2; exit 2; }
    mkdir -p "$dir"/{spool,state,log,munge}
    chmod 700 "$dir/munge"
    local host cpus mem port
    host=$(hostname -s)
    cpus=$(nproc)
    mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))
    port=${CAMLESS_SLURM_PORT:-16817}
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$dir/munge/munge.key"
    munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
        --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
        --seed-file="$dir/munge/munged.seed"
    cat > "$dir/slurm.conf" <<CONF
# one-node test cluster written by tools/slurm-cluster.sh
ClusterName=camless
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MinJobAge=300
SchedulerParameters=sched_interval=1
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
    printf 'export SLURM_CONF=%q\n' "$dir/slurm.conf" > "$dir/env"
    if [[ -e /etc/slurm/slurm.conf || -L /etc/slurm/slurm.conf ]]; then
        echo "slurm-cluster: /etc/slurm/slurm.conf exists (a real cluster's?); not replacing it." >&2
        echo "  Job steps will not find $dir/slurm.conf; remove it or run on another machine." >&2
        stop
        exit 2
    fi
    mkdir -p /etc/slurm
    ln -s "$dir/slurm.conf" /etc/slurm/slurm.conf
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -f "$dir/slurm.conf"
    slurmd -f "$dir/slurm.conf"
    for _ in $(seq 60); do
        if sinfo -h -o %T 2>/dev/null | grep -q idle; then
            echo "slurm-cluster: up (node $host, $cpus CPUs, partition debug; . $dir/env)"
            return 0
        fi
        sleep 0.5
    done
    echo "slurm-cluster: the node did not come up; logs in $dir/log" >&2
    sinfo >&2 || true
    tail -n 5 "$dir"/log/*.log >&2 || true
    stop
    exit 1
}

case $cmd in
    start) start ;;
    stop) stop ;;
    *) echo "usage: slurm-cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
