#!/bin/sh
# Configures and builds LIGGGHTS-Clay into build/.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
# Debian's interpreter: the one that sees Debian's numpy/scipy/matplotlib/vtk
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
cmake --build "$here/build" -j"$(nproc)"
