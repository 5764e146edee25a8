#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/) and
# runs it. Leaks inside Mesa's llvmpipe (a system library) are suppressed by name in
# tests/sanitizers/lsan.supp; everything of ours is checked. The Python module is not built
# here (an instrumented extension needs the ASan runtime preloaded into python3; docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTOWSIM_SANITIZE=ON \
  -DTOWSIM_BUILD_BENCHMARKS=OFF -DTOWSIM_WERROR=ON -DTOWSIM_PYTHON=OFF
cmake --build build-asan -j2
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
ctest --test-dir build-asan --output-on-failure -j2 --timeout 600
