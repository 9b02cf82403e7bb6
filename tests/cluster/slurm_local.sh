# A private single-node Slurm for a test: munged with a generated key, slurmctld and slurmd on
# localhost, every config, state, spool, socket and log file under one temporary folder, run as the
# current user (root or not), on ports of its own; slurm_stop ends exactly the processes it started.
# Sourced; after slurm_start, SLURM_CONF points the client commands (sbatch, squeue, scancel) at it.
# slurm_start returns non-zero, with the reason in SLURM_START_ERROR, when the daemons cannot start.

SLURM_PIDS=()

slurm_start() {
  local dir=$1
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" && chmod 700 "$dir/munge" || return 1
  # Munge: a fresh key (only this test's daemons share it) and a socket of our own.
  head -c 1024 /dev/urandom > "$dir/munge/munge.key" && chmod 400 "$dir/munge/munge.key"
  local sock=$dir/munge/munge.socket
  munged -F --force --key-file="$dir/munge/munge.key" --socket="$sock" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" > "$dir/munged.out" 2>&1 &
  SLURM_PIDS+=($!)
  if ! wait_for 10 sh -c "munge -n -S '$sock' 2>/dev/null | unmunge -S '$sock' > /dev/null 2>&1"; then
    SLURM_START_ERROR="munged did not start: $(tail -n 3 "$dir/munge/munged.log" "$dir/munged.out" 2>/dev/null | tr '\n' ' ')"
    return 1
  fi
  # Ports from the pid, so that two tests (or two agents) on one machine do not meet.
  local port=$((20000 + ($$ % 15000) * 2))
  local cpus mem user
  cpus=$(slurmd -C 2>/dev/null | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' | head -n 1)
  mem=$(slurmd -C 2>/dev/null | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' | head -n 1)
  user=$(id -un)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=sawtooth$$
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SlurmctldTimeout=10
SlurmdTimeout=10
MessageTimeout=5
KillWait=5
InactiveLimit=0
MinJobAge=2
SchedulerParameters=sched_min_interval=0
NodeName=localhost NodeAddr=127.0.0.1 CPUs=${cpus:-1} RealMemory=${mem:-1000} State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -D -f "$SLURM_CONF" > "$dir/slurmctld.out" 2>&1 &
  SLURM_PIDS+=($!)
  slurmd -D -N localhost -f "$SLURM_CONF" > "$dir/slurmd.out" 2>&1 &
  SLURM_PIDS+=($!)
  if ! wait_for 30 sh -c "sinfo -h -N -o %t 2>/dev/null | grep -qx 'idle'"; then
    SLURM_START_ERROR="the node did not become idle: $(tail -n 2 "$dir/slurmctld.log" "$dir/slurmd.log" \
      "$dir/slurmctld.out" "$dir/slurmd.out" 2>/dev/null | tr '\n' ' ')"
    return 1
  fi
}

# Cancels this cluster's jobs, then stops slurmd, slurmctld and munged (the pids slurm_start started).
slurm_stop() {
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --full --quiet -u "$(id -un)" 2>/dev/null
    wait_for 10 sh -c '[ -z "$(squeue -h 2>/dev/null)" ]' 2>/dev/null
  fi
  local k
  for ((k = ${#SLURM_PIDS[@]} - 1; k >= 0; k--)); do
    kill "${SLURM_PIDS[k]}" 2>/dev/null
    wait "${SLURM_PIDS[k]}" 2>/dev/null
  done
  SLURM_PIDS=()
}
