#!/usr/bin/env bash
# Installs towsim's build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are skipped; `apt-get update` runs at most once.
# Must run as root (or through sudo) on a Debian-family system.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev          # Bullet physics; we use the double-precision build (bullet-float64.pc)
  libeigen3-dev          # linear algebra for hydro/
  libyaml-cpp-dev        # scene files
  libcli11-dev           # command line
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev       # tests/bench
  gnuplot-nox            # `towsim plot`: PNG plots (pngcairo terminal)
  libosmesa6-dev         # render/: off-screen OpenGL (llvmpipe), no display or GPU
  libassimp-dev          # models/: mesh loading
  libstb-dev             # render/: PNG writing (stb_image_write)
  ffmpeg                 # `towsim render --video`
  libnlopt-cxx-dev       # `towsim tune`: derivative-free optimisers
  clang libclang-rt-dev  # scripts/fuzz.sh: libFuzzer
  pybind11-dev python3-dev   # python/: the module `import towsim` (docs/python.md)
  python3-numpy python3-pandas python3-pytest  # its arrays, DataFrames and tests
  python3-matplotlib     # examples/python/run_and_plot.py
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
