#!/usr/bin/env bash
# Sets up (Debian packages), builds everything warnings-as-errors, installs it under /usr/local
# (so `import towsim` works for /usr/bin/python3 from any folder) and runs the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTOWSIM_WERROR=ON
cmake --build build -j2
cmake --install build --prefix /usr/local
ctest --test-dir build --output-on-failure -j2
