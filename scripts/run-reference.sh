#!/usr/bin/env bash
# Sets up (Debian packages), builds and runs the reference scenario of the paper's Section 5.
# Results go to out/paper_head_waves/: timeseries.csv, summary.json, scene.yaml, the comparison
# with the paper (reproduction.md), the plots (plots/*.png) and the four Figure-13 snapshots
# (figure13/*.png). The Python module is built and installed under /usr/local too, so
# `import towsim` works for /usr/bin/python3 from any folder (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target towsim towsim_python
cmake --install build --prefix /usr/local
./build/cli/towsim run scenes/paper_head_waves.yaml --out out/paper_head_waves
./build/cli/towsim report out/paper_head_waves
./build/cli/towsim plot out/paper_head_waves
./build/cli/towsim render --from-run out/paper_head_waves --out out/paper_head_waves/figure13 \
  --snapshots figure13 --quiet
echo "summary: out/paper_head_waves/summary.json; report: out/paper_head_waves/reproduction.md"
