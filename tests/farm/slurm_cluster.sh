#!/usr/bin/env bash
# A single-node Slurm cluster of its own for the farm test: munged, slurmctld and slurmd in the
# foreground, configuration, state, spool, logs and the munge key in one temporary folder, free
# ports, stopped by PID. Source it, then `cluster_start DIR` (returns 1 with the reason in
# $CLUSTER_WHY when the daemons cannot start) and `cluster_stop`. Clients find the cluster
# through SLURM_CONF, exported by cluster_start.

CLUSTER_PIDS=()

# A TCP port nothing listens on, from a range unlikely to be in use.
free_port() {
    local p
    for p in $(shuf -i 20000-40000 -n 50); do
        (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return 0; }
    done
    return 1
}

cluster_start() {
    local dir=$1 host
    host=$(hostname -s)
    CLUSTER_WHY=
    for tool in munged slurmctld slurmd sbatch squeue scontrol; do
        command -v "$tool" >/dev/null ||
            { CLUSTER_WHY="$tool is not installed (./tfs.sh deps installs it)"; return 1; }
    done
    mkdir -p "$dir"/{munge,state,spool,log}
    chmod 700 "$dir/munge"
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$dir/munge/munge.key"
    munged -F --force --socket="$dir/munge/socket" --key-file="$dir/munge/munge.key" \
        --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
        --seed-file="$dir/munge/seed" >"$dir/log/munged.out" 2>&1 &
    CLUSTER_PIDS+=($!)
    local ctld_port slurmd_port cpus mem
    ctld_port=$(free_port) && slurmd_port=$(free_port) ||
        { CLUSTER_WHY="no free TCP port"; return 1; }
    cpus=$(nproc)
    mem=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2))
    cat >"$dir/slurm.conf" <<CONF
ClusterName=tfsfarm
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=600
KillWait=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=farmtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF=$dir/slurm.conf
    local i
    for i in $(seq 50); do [[ -S $dir/munge/socket ]] && break; sleep 0.1; done
    [[ -S $dir/munge/socket ]] ||
        { CLUSTER_WHY="munged did not start: $(tail -1 "$dir/log/munged.out" "$dir/log/munged.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
    slurmctld -D -i -f "$dir/slurm.conf" >"$dir/log/slurmctld.out" 2>&1 &
    CLUSTER_PIDS+=($!)
    slurmd -D -N "$host" -f "$dir/slurm.conf" >"$dir/log/slurmd.out" 2>&1 &
    CLUSTER_PIDS+=($!)
    # Up when the node is idle (slurmd registered with the controller).
    for i in $(seq 150); do
        if sinfo -h -N -o '%t' 2>/dev/null | grep -q '^idle'; then return 0; fi
        local pid
        for pid in "${CLUSTER_PIDS[@]}"; do
            kill -0 "$pid" 2>/dev/null || {
                CLUSTER_WHY="a Slurm daemon exited: $(tail -n 1 "$dir"/log/slurm*.log 2>/dev/null | grep -v '^==' | grep . | tail -1)"
                return 1
            }
        done
        sleep 0.2
    done
    CLUSTER_WHY="the node did not become idle in 30 s: $(sinfo -h -N -o '%t %E' 2>&1 | head -1)"
    return 1
}

cluster_stop() {
    local pid
    # slurmd and slurmctld first (reverse order of start), then munged.
    for ((i = ${#CLUSTER_PIDS[@]} - 1; i >= 0; i--)); do
        pid=${CLUSTER_PIDS[i]}
        kill -TERM "$pid" 2>/dev/null || continue
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -KILL "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
    CLUSTER_PIDS=()
}
