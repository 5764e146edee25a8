#!/usr/bin/env bash
# Potential-flow (NEMOH) reference for the reference ship's box hull: radiation coefficients,
# excitation and RAOs at zero speed in deep water, for the periods in box.py, on three meshes
# (720, 1444 and 2880 panels on the full hull, cosine-spaced towards the edges; NEMOH solves
# half of each, using the xOz symmetry). tabulate.py then writes
# tests/data/potential_flow/box_barge_nemoh.csv from the finest mesh, with the checks and the
# convergence between the two finest meshes in its header.
#
#   run-nemoh-box.sh NEMOH_BUILD_DIR OUT_DIR [CSV]     (JOBS=2 cases at a time, all niced)
#
# NEMOH_BUILD_DIR is a NEMOH v2 source checkout, built here with `make build` if bin/ is
# missing. On a fresh Debian 12:
#   apt-get install -y gfortran make git python3
#   git clone https://github.com/LHEEA/Nemoh && git -C Nemoh checkout 22ff60c06a4c
# (LHEEA's GitHub master, the v2.03 code; later versions live at gitlab.com/lheea/Nemoh and
# read a different Nemoh.cal). One NEMOH case per period, as v2 only takes evenly spaced
# frequencies; 13 headings 0..180 deg in each, for the Haskind check. About 15 min on 2 cores.
set -euo pipefail
NEMOH=$(cd "$1" && pwd)
OUT=$(mkdir -p "$2" && cd "$2" && pwd)
HERE=$(cd "$(dirname "$0")" && pwd)
CSV=${3:-$HERE/../../tests/data/potential_flow/box_barge_nemoh.csv}
JOBS=${JOBS:-2}
[ -x "$NEMOH/bin/solver" ] || nice -n 10 make -C "$NEMOH" build
ZG=$(python3 "$HERE/box.py" zg)

# run_case DIR MESH.dat OMEGA Z_REF: one NEMOH case, rotations and moments about (0, 0, Z_REF).
run_case() {
  local dir=$1 mesh=$2 w=$3 zr=$4 counts
  mkdir -p "$dir" && cd "$dir"
  cp "$mesh" hull.dat
  read -r -a counts < "${mesh%.dat}.counts"
  printf '1\n.\n' > ID.dat
  printf -- '--- NEMOH v2 solver parameters (line skipped; direct Gauss solver)\n' > input.txt
  {
    echo "--- Environment"
    echo "1025.0   ! RHO"
    echo "9.80665  ! G"
    echo "0.       ! DEPTH (0 = infinite)"
    echo "0. 0.    ! XEFF YEFF: incident wave phase reference"
    echo "--- Description of floating bodies"
    echo "1        ! number of bodies"
    echo "--- Body 1"
    echo "hull.dat"
    echo "${counts[0]} ${counts[1]}  ! points, panels (half hull)"
    echo "6        ! degrees of freedom: surge sway heave, roll pitch yaw about (0,0,z_ref)"
    for i in "1. 0. 0." "0. 1. 0." "0. 0. 1."; do echo "1 $i 0. 0. 0."; done
    for i in "1. 0. 0." "0. 1. 0." "0. 0. 1."; do echo "2 $i 0. 0. $zr"; done
    echo "6"
    for i in "1. 0. 0." "0. 1. 0." "0. 0. 1."; do echo "1 $i 0. 0. 0."; done
    for i in "1. 0. 0." "0. 1. 0." "0. 0. 1."; do echo "2 $i 0. 0. $zr"; done
    echo "0        ! additional lines"
    echo "--- Load cases to be solved"
    echo "1 $w $w  ! frequencies (rad/s)"
    echo "13 0. 180. ! headings (deg)"
    echo "--- Post processing"
    echo "0 0.1 10. ! IRF"
    echo "0        ! pressure"
    echo "0 0. 180. ! Kochin"
    echo "0 50 400. 400. ! free surface"
  } > Nemoh.cal
  { nice -n 10 "$NEMOH/bin/preProc" && nice -n 10 "$NEMOH/bin/solver" &&
    nice -n 10 "$NEMOH/bin/postProc"; } > nemoh.log 2>&1 || { echo "NEMOH failed in $dir" >&2; return 1; }
}

start=$(date +%s)
for m in 36x12x3 50x18x4 72x24x6; do
  mkdir -p "$OUT/mesh_$m"
  python3 "$HERE/make-box-mesh.py" ${m//x/ } "$OUT/mesh_$m/hull.dat" 1 > "$OUT/mesh_$m/hull.counts"
  for w in $(python3 "$HERE/box.py" omegas); do
    ( run_case "$OUT/mesh_$m/w_$w" "$OUT/mesh_$m/hull.dat" "$w" "$ZG" ) &
    while (( $(jobs -rp | wc -l) >= JOBS )); do wait -n; done
  done
  wait
  echo "mesh $m done after $(( $(date +%s) - start )) s" | tee -a "$OUT/timing.txt"
done
# Check of the transfer of the coefficients from one reference point to another: coarse mesh,
# 4.8 s, rotations about the origin (on the calm surface) instead of the CG.
run_case "$OUT/check_ref_origin" "$OUT/mesh_36x12x3/hull.dat" "$(python3 -c 'import math; print(repr(2*math.pi/4.8))')" 0.
python3 "$HERE/tabulate.py" "$OUT" "$CSV" "$NEMOH" "scripts/potential-flow/run-nemoh-box.sh $*"
