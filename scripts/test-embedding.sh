#!/usr/bin/env bash
# Installs towsim into a temporary prefix and, from separate build directories as a host project
# would: builds and runs examples/embed_host against the installed CMake package and again with
# pkg-config alone, and runs tests/embed/package_host (the package leaves the host's scope alone
# and towsim::engine's link interface names Bullet and Eigen only).
# Usage: scripts/test-embedding.sh [double|single]   (Bullet precision, default double)
set -euo pipefail
cd "$(dirname "$0")/.."
precision=${1:-double}
bullet_pc=$([ "$precision" = double ] && echo bullet-float64 || echo bullet)
work=$(mktemp -d /tmp/towsim-embed-XXXXXX)
cmake -S . -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DTOWSIM_BULLET_PRECISION="$precision" \
  -DTOWSIM_BUILD_TESTS=OFF -DTOWSIM_BUILD_BENCHMARKS=OFF -DTOWSIM_PYTHON=OFF -DTOWSIM_WERROR=ON
# The installed libraries only: what a host links (the Python module is not built here, so it
# must not be installed either: TOWSIM_PYTHON=OFF).
cmake --build "$work/build" -j2 --target towsim_hydro towsim_engine towsim_scene towsim_meshio
cmake --install "$work/build" --prefix "$work/prefix"

# The example host through CMake.
cmake -S examples/embed_host -B "$work/host" -DCMAKE_PREFIX_PATH="$work/prefix"
cmake --build "$work/host" -j2
"$work/host/embed_host"

# The same host through pkg-config alone: Bullet and Eigen are all it needs.
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
requires=$(pkg-config --print-requires towsim | tr '\n' ' ' | sed 's/ *$//')
if [ "$requires" != "eigen3 $bullet_pc" ]; then
  echo "towsim.pc requires '$requires', not Eigen and Bullet only" >&2
  exit 1
fi
# shellcheck disable=SC2046
g++ -std=c++20 -O2 examples/embed_host/main.cc -o "$work/embed_host_pc" \
  $(pkg-config --cflags --libs towsim)
"$work/embed_host_pc"

# What the package promises a host (tests/embed/package_host/CMakeLists.txt).
cmake -S tests/embed/package_host -B "$work/package_host" -DCMAKE_PREFIX_PATH="$work/prefix"
cmake --build "$work/package_host" -j2
"$work/package_host/package_host"
echo "embedding ($precision precision): the installed package builds and runs the hosts ($work)"
