#!/usr/bin/env bash
# The control study of docs/control.md: the reference scene with a realistic depth sensor and
# servo, controlled by the paper's gains, with anti-windup, with a filtered derivative and with
# robustly tuned gains, in the paper's regular head waves and in a JONSWAP sea over 8 seeds.
# Writes out/control_study/: cases (towsim sweep), tune/ (towsim tune), study.md (the tables
# docs/control.md shows) and plots/*.png. Needs a built towsim (scripts/run-reference.sh or
# scripts/test.sh build it) and gnuplot. About 6 minutes on 2 cores (the tuning is serial).
set -euo pipefail
cd "$(dirname "$0")/.."
towsim=${TOWSIM:-./build/cli/towsim}
out=${1:-out/control_study}
scene=scenes/paper_head_waves.yaml
mkdir -p "$out"

# The sensor: 0.05 % of a 300 kPa full scale is 150 Pa, 150 / (1025 × 9.80665) = 0.0149 m of
# sea water, read at 2 Hz through a 16-bit converter (300 kPa / 65 536 = 4.6 Pa = 0.46 mm).
# The servo: 0.2 m/s² (full speed in 1 s), 50 ms of delay, a 2 mm/s dead band.
realistic=(
  --set sensor.depth.noise_std=0.0149 --set sensor.depth.sample_period=0.5
  --set sensor.depth.resolution=0.0005
  --set vehicle.weight.max_acceleration=0.2 --set vehicle.weight.delay=0.05
  --set vehicle.weight.dead_band=0.002
)
jonswap=(--set waves.type=jonswap --set waves.hs=0.5 --set waves.tp=4.8)

# Robust tuning: IAE over 4 JONSWAP seeds with the realistic sensor, checked on 4 others; the
# start is the paper's gains with clamp anti-windup and a 0.5 s derivative filter. The tuning
# sea has 16 components (a run costs a quarter of the 64-component sea's); the study below
# evaluates the tuned gains in the 64-component sea, on seeds the tuning never saw.
"$towsim" tune "$scene" --out "$out/tune" "${realistic[@]}" "${jonswap[@]}" \
  --set waves.spectrum_components=16 \
  --set controller.anti_windup=clamp --set controller.derivative_filter=0.5 \
  --seeds 1:4 --holdout 101:104 --budget "${TUNE_BUDGET:-15}" --quiet
read -r kp ki kd < <(/usr/bin/python3 scripts/control_study.py gains "$out/tune")

# The variants × seeds, as sweep case lists (scene `name` carries the variant).
"$towsim" sweep "$scene" --out "$out/ideal" --grid name=ideal --jobs 1 --quiet
for sea in regular jonswap; do
  extra=()
  if [ "$sea" = jonswap ]; then extra=("${jonswap[@]}"); fi
  /usr/bin/python3 scripts/control_study.py cases "$sea" "$kp" "$ki" "$kd" >"$out/$sea.csv"
  "$towsim" sweep "$scene" --out "$out/$sea" --cases "$out/$sea.csv" "${realistic[@]}" \
    "${extra[@]}" --jobs 2 --quiet
done
/usr/bin/python3 scripts/control_study.py report "$out"
echo "study: $out/study.md; plots: $out/plots/"
