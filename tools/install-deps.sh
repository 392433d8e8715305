#!/usr/bin/env bash
# Installs, from Debian 12 packages, exactly what Impulse needs to build, test and plot.
set -euo pipefail
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
  build-essential cmake pkg-config \
  libbullet-dev libeigen3-dev libhwy-dev libvtk9-dev libgtest-dev libbenchmark-dev \
  nlohmann-json3-dev libcli11-dev libmuparser-dev \
  python3 python3-numpy python3-matplotlib python3-vtk9
