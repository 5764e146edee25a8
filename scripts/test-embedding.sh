#!/usr/bin/env bash
# Installs towsim into a temporary prefix and builds and runs examples/embed_host against the
# installed CMake package from a separate build directory, as a host project would.
# Usage: scripts/test-embedding.sh [double|single]   (Bullet precision, default double)
set -euo pipefail
cd "$(dirname "$0")/.."
precision=${1:-double}
work=$(mktemp -d /tmp/towsim-embed-XXXXXX)
cmake -S . -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DTOWSIM_BULLET_PRECISION="$precision" \
  -DTOWSIM_BUILD_TESTS=OFF -DTOWSIM_BUILD_BENCHMARKS=OFF -DTOWSIM_WERROR=ON
cmake --build "$work/build" -j2 --target towsim_engine
cmake --install "$work/build" --prefix "$work/prefix"
cmake -S examples/embed_host -B "$work/host" -DCMAKE_PREFIX_PATH="$work/prefix"
cmake --build "$work/host" -j2
"$work/host/embed_host"
# The pkg-config file describes the same library.
PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --cflags --libs towsim
echo "embedding ($precision precision): the installed package builds and runs the host ($work)"
