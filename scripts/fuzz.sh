#!/usr/bin/env bash
# Fuzzes the scene loader and the --set parser with libFuzzer (clang, Debian clang and
# libclang-rt-dev) for FUZZ_SECONDS (default 60), starting from tests/fuzz/corpus/. Everything
# of towsim is built with coverage, ASan and UBSan. A crash leaves its input in build-fuzz/
# (crash-*): copy it to tests/fuzz/regressions/ with the fix, and ctest replays it for ever.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTOWSIM_FUZZ=ON \
  -DTOWSIM_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $san" \
  -DCMAKE_EXE_LINKER_FLAGS="$san"
cmake --build build-fuzz -j2 --target towsim_scene_fuzz
mkdir -p build-fuzz/corpus
cp tests/fuzz/corpus/* tests/fuzz/regressions/* build-fuzz/corpus/ 2>/dev/null || true
./build-fuzz/tests/fuzz/towsim_scene_fuzz build-fuzz/corpus -max_total_time="${FUZZ_SECONDS:-60}" \
  -max_len=16384 -timeout=10 -rss_limit_mb=2048 -artifact_prefix=build-fuzz/ -print_final_stats=1
