#!/bin/sh
# Installs what LIGGGHTS-Clay needs from Debian 12's archive, if missing (as root).
# ParaView as Debian ships it: python3-paraview brings VTK's Python modules
# (`import vtk` under /usr/bin/python3, which postprocess/ uses) with it, and
# conflicts with python3-vtk9, which is therefore not installed (apt removes it
# where an older setup put it). The plug-in includes no VTK header, so
# libvtk9-dev is not needed. xvfb lets pvpython render on a machine without a
# display (the ParaView test, `xvfb-run -a pvpython ...`).
# --no-install-recommends keeps the install small: nothing recommended is used.
set -eu
packages="cmake g++ make libgtest-dev liggghts libliggghts-dev libopenmpi-dev openmpi-bin
  python3-numpy python3-scipy python3-matplotlib paraview python3-paraview xvfb xauth"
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
