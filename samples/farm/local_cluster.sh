#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, all of it inside one folder (configuration, munge
# key and socket, state, spool, logs, pids): for trying the array script and for the farm test.
#   bash samples/farm/local_cluster.sh start DIR   # prints the export that points sbatch at it
#   bash samples/farm/local_cluster.sh stop DIR
# Needs root and Debian's slurmctld, slurmd, slurm-client and munge (scripts/setup.sh installs
# them); no systemd, no cgroups, no accounting (finished jobs are read with scontrol, which keeps
# them for MinJobAge seconds). Ports come from the folder's name hash, so two clusters (two test
# runs) on one machine do not clash; SLURM_PORT_BASE overrides.
set -euo pipefail
cmd="${1:-}" dir="${2:-}"
[[ "$cmd" == start || "$cmd" == stop ]] && [[ -n "$dir" ]] ||
  { echo "local_cluster.sh: usage: local_cluster.sh start|stop DIR" >&2; exit 2; }

stop() {
  local f pid
  for f in slurmd.pid slurmctld.pid munged.pid; do
    [[ -s "$dir/$f" ]] || continue
    pid="$(cat "$dir/$f")"
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$f"
  done
}
if [[ "$cmd" == stop ]]; then stop; exit 0; fi

[[ "$(id -u)" == 0 ]] || { echo "local_cluster.sh: needs root (slurmd runs the jobs as their user)" >&2; exit 2; }
for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$tool" >/dev/null ||
    { echo "local_cluster.sh: $tool is missing (apt-get install slurmctld slurmd slurm-client munge)" >&2; exit 2; }
done
mkdir -p "$dir"/{state,spool,log,munge}
dir="$(cd "$dir" && pwd)"
chmod 700 "$dir/munge"
base="${SLURM_PORT_BASE:-$((20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 20000))}"
host="$(hostname -s)"

dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munge.seed" --force

cat > "$dir/slurm.conf" <<CONF
ClusterName=inkwell-local
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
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
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"
slurmctld -c -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
# Ready when the node is idle: slurmd registered with slurmctld.
for _ in $(seq 100); do
  if [[ "$(sinfo -h -N -o %t 2>/dev/null)" == idle* ]]; then
    echo "export SLURM_CONF=$SLURM_CONF"
    exit 0
  fi
  sleep 0.2
done
echo "local_cluster.sh: the node did not come up in 20 s; logs in $dir/log:" >&2
tail -n 5 "$dir"/log/*.log >&2 || true
stop
exit 1
