#!/usr/bin/env bash
# Starts a single-node Slurm on this machine (Debian slurm-wlm + munge), for testing the job
# arrays `towsim sweep --emit slurm` writes. Idempotent: installs what is missing, writes a
# configuration only if there is none, starts only the daemons that are not running, and waits
# until the node is idle. Must run as root. Not for production clusters: it runs jobs as root.
set -euo pipefail

need=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  # Package lists from scripts/setup-debian.sh's update are reused: update only without any.
  compgen -G '/var/lib/apt/lists/*_Packages*' >/dev/null || apt-get update
  apt-get install -y --no-install-recommends "${need[@]}"
fi

host=$(hostname)
if [ ! -f /etc/slurm/slurm.conf ]; then
  mkdir -p /etc/slurm
  mem=$(free -m | awk '/Mem:/{print int($2 * 0.9)}')
  cat > /etc/slurm/slurm.conf <<CONF
ClusterName=towsim-test
SlurmctldHost=$host
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
fi
mkdir -p /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/munge
[ -f /etc/munge/munge.key ] || mungekey --create
chown -R munge:munge /etc/munge /run/munge /var/lib/munge /var/log/munge
pgrep -x munged >/dev/null || su -s /bin/sh munge -c /usr/sbin/munged
pgrep -x slurmctld >/dev/null || slurmctld
pgrep -x slurmd >/dev/null || slurmd

for _ in $(seq 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -q idle; then
    echo "slurm: node $host idle"
    exit 0
  fi
  sleep 1
done
echo "slurm: the node did not become idle in 60 s; see /var/log/slurm/" >&2
sinfo >&2 || true
exit 1
