#!/usr/bin/env bash
# Sets up (Debian packages), builds everything warnings-as-errors and runs the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTOWSIM_WERROR=ON
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
