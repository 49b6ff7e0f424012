#!/usr/bin/env bash
# The single list of what uavplan needs on a Debian 12 machine. Idempotent: when every package is
# already installed it only checks (dpkg-query) and returns within a second.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config clang libclang-rt-14-dev clang-format
  # required by the paper's system (see README)
  liboctomap-dev libfcl-dev libeigen3-dev libnlopt-cxx-dev libgtest-dev libgmock-dev libosmesa6-dev
  # JSON, CLI, PNG / 2D drawing, fonts for figure labels
  nlohmann-json3-dev libcli11-dev libcairo2-dev libpng-dev fonts-dejavu-core
  # geo-referencing (WGS84 <-> local ENU, geodesics) and the station-file CSV parser
  libgeographiclib-dev libcsv-dev
  # the Python module (python/, optional: built when pybind11 is found) and NumPy for its arrays
  pybind11-dev python3-dev python3-numpy
  # OMPL: benchmarks only (its CMake config names these Boost libraries without depending on them)
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  # MPI for `uavplan sweep --mpi` (UAVPLAN_MPI; mpirun for its test)
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
