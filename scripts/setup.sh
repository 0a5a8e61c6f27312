#!/usr/bin/env bash
# Installs the Debian packages jamdem needs to build and test, when they are missing.
# Usage: setup.sh [fuzz]
set -euo pipefail
packages=(g++ cmake ninja-build pkg-config zlib1g-dev libfmt-dev libcli11-dev
          libtomlplusplus-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libopenmpi-dev openmpi-bin python3-matplotlib python3-numpy lammps
          pybind11-dev python3-dev python3-pytest python3-gsd python3-vtk9)
# `setup.sh fuzz`: also Debian's clang and its libFuzzer runtime, for the fuzz preset.
if [ "${1:-}" = fuzz ]; then packages+=(clang-14 libclang-rt-14-dev); fi
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    sudo_cmd=""
    [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi
