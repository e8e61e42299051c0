#!/bin/sh
# Installs what LIGGGHTS-Clay needs from Debian 12's archive, if missing (as root).
# --no-install-recommends: the recommends pull python3-paraview, which
# conflicts with python3-vtk9 (Debian's packages; docs/tillage.md, ParaView).
set -eu
packages="cmake g++ make libgtest-dev liggghts libliggghts-dev libopenmpi-dev openmpi-bin
  libvtk9-dev python3-numpy python3-scipy python3-matplotlib python3-vtk9"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing
fi
