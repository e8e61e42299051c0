#!/bin/sh
# pvpython on a Debian 12 machine that also has python3-vtk9 (which the rest of
# postprocess/ uses): Debian's python3-paraview conflicts with python3-vtk9, so
# it is unpacked to /opt/pvpy instead of installed, and pvpython runs in a
# private mount namespace where python3-vtk9's vtkmodules is covered by
# ParaView's own. Renders offscreen through xvfb. As root (apt, unshare).
#
#   scripts/pvpython-debian.sh postprocess/paraview_case.py out/demo/cases/chisel-hard-dry --screenshot view.png
set -eu
need=""
command -v pvbatch > /dev/null || need="$need paraview"
command -v xvfb-run > /dev/null || need="$need xvfb xauth"
if [ -n "$need" ]; then
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $need
fi
pv=/opt/pvpy
if [ ! -x $pv/usr/bin/pvpython ]; then
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get download python3-paraview)
  mkdir -p $pv
  dpkg -x "$tmp"/python3-paraview_*.deb $pv
  rm -rf "$tmp"
fi
site=/usr/lib/python3/dist-packages
if [ -d $site/vtkmodules ]; then
  cover="mount --bind $pv$site/vtkmodules $site/vtkmodules &&"
else
  cover=""
fi
exec unshare --mount sh -c "$cover PYTHONPATH=$pv$site exec xvfb-run -a -s '-screen 0 1600x1000x24' \
  $pv/usr/bin/pvpython \"\$@\"" pvpython "$@"
