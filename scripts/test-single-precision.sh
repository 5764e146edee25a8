#!/usr/bin/env bash
# Builds towsim against Debian's single-precision Bullet (build-float/), runs the test suite
# there, and builds and runs the embedding example against that build's installed package.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake -S . -B build-float -DCMAKE_BUILD_TYPE=Release -DTOWSIM_BULLET_PRECISION=single \
  -DTOWSIM_BUILD_BENCHMARKS=OFF -DTOWSIM_WERROR=ON
cmake --build build-float -j2
ctest --test-dir build-float --output-on-failure -j2
bash scripts/test-embedding.sh single
