#!/usr/bin/env bash
# Installs cloglb's build and test dependencies from Debian 12 packages (run as root).
# VTK comes from paraview-dev (VTK 9.2): libvtk9-dev conflicts with ParaView's Python module,
# and ParaView (pvpython/pvbatch) is the peer the VTK output is tested against; LIGGGHTS (the
# reference study's DEM) the peer of the DEM
# Already-installed packages make this a quick no-op.
set -euo pipefail
packages=(build-essential cmake libeigen3-dev libhdf5-dev libtomlplusplus-dev libgtest-dev
          libbenchmark-dev libcli11-dev paraview paraview-dev python3-numpy python3-matplotlib python3-h5py
          xvfb xauth liggghts libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
fi
