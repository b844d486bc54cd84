#!/usr/bin/env bash
# Installs what TopoRoot needs on Debian 12 (only the missing packages), then
# configures and builds it in ./build. Safe to run again: it only does what is
# left to do. Needs root (or sudo) the first time, for apt-get.
set -euo pipefail
cd "$(dirname "$0")/.."

# ParaView (and its VTK), ITK for image IO, Eigen, GoogleTest; the -dev
# packages ParaView's CMake config asks for; xvfb for rendering tests;
# python3-gudhi and python3-scipy for the topology oracle tests; ccache and
# ninja to keep rebuilds (and CI) fast; matplotlib for the accuracy plot;
# scikit-image, the peer of the skeleton benchmark (and slice reading in the
# Betti peer); clang with its sanitizer and libFuzzer runtime for the fuzz
# targets (Testing/Fuzz); Qhull for convex hulls; nlohmann-json for JSON;
# Slurm, whose daemons the job-array test starts on localhost.
packages=(
  cmake g++ make ninja-build ccache
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5x11extras5-dev libqt5svg5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools
  libinsighttoolkit5-dev libeigen3-dev libgtest-dev
  libutfcpp-dev libogg-dev libtheora-dev libavcodec-dev libavformat-dev libavutil-dev
  libswscale-dev libdouble-conversion-dev libfreetype-dev libgdal-dev libgl1-mesa-dev
  libgl2ps-dev libglew-dev libhdf5-dev libjpeg-dev liblz4-dev liblzma-dev libnetcdf-dev
  libpng-dev libtiff-dev libx11-dev libxt-dev libxml2-dev zlib1g-dev libexpat1-dev
  mpi-default-dev python3-mpi4py libboost-dev
  xvfb xauth python3-gudhi python3-scipy python3-numpy libxml2-utils python3-matplotlib python3-skimage
  clang libclang-rt-14-dev
  libqhull-dev nlohmann-json3-dev
  slurm-wlm
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

build_dir="${TOPOROOT_BUILD_DIR:-build}"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
if [ ! -f "$build_dir/build.ninja" ]; then
  # Debian's python3 (not a pyenv one on PATH) is the one that sees ParaView.
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}"
fi
cmake --build "$build_dir" -j "$(nproc)"
