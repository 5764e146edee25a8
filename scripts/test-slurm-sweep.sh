#!/usr/bin/env bash
# Runs a small `towsim sweep --emit slurm` through a real single-node Slurm and checks that
# `towsim sweep --collect` gives byte for byte the cases.csv of the same sweep run locally.
# Needs a build (build/cli/towsim) and root (for scripts/slurm-single-node.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
towsim=$PWD/build/cli/towsim
bash scripts/slurm-single-node.sh
work=$(mktemp -d /tmp/towsim-slurm-XXXXXX)
grid=(--grid controller.kp=-0.03,-0.045 --grid controller.kd=-4,-8.5
      --set simulation.duration=60 --set "controller.schedule=[{t: 20, z: -15.5}]")
"$towsim" sweep scenes/paper_head_waves.yaml --out "$work/slurm" "${grid[@]}" --emit slurm --quiet
job=$(sbatch --parsable "$work/slurm/sweep.sbatch")
echo "slurm: submitted job array $job"
for _ in $(seq 300); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 1
done
if [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; then
  echo "slurm: job $job still queued after 300 s" >&2
  squeue >&2
  scancel "$job" || true
  exit 1
fi
"$towsim" sweep --collect "$work/slurm"
"$towsim" sweep scenes/paper_head_waves.yaml --out "$work/local" "${grid[@]}" --quiet
cmp "$work/slurm/cases.csv" "$work/local/cases.csv"
echo "slurm: cases.csv from the job array equals the local sweep's ($work)"
