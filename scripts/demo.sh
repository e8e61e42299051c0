#!/bin/sh
# README command 1: install what is missing, build, and run the main job on a
# small default case: a chisel subsoiler pulled 48 mm at 2 m/min through a
# hard-dry clay soil bin at 0.4 scale (about 2,500 particles, compacted, 2 MPI ranks,
# about 4 minutes with the build), with its forces, metrics, analytical drafts and report.
# Set DEMO=column for the cohesive-column demo instead.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/install-deps.sh"
"$here/scripts/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ "${DEMO:-tillage}" = column ]; then
  exec "$here/scripts/demo-column.sh"
fi
out=$here/out/demo
/usr/bin/python3 "$here/postprocess/tillage_runner.py" --out "$out" --cases chisel:hard-dry \
  --scale 0.4 --travel 0.12 --np-per-case 2 --jobs 1 --dx-dump 0.025
case=$out/cases/chisel-hard-dry
echo
echo "report:     $out/report.md"
echo "CSV:        $case/forces.csv"
echo "plots:      $case/forces.png $case/loosening.png $out/drafts.png"
echo "VTK (open in ParaView): $case/particles_*.vtk $case/tool_*.vtk"
echo "            or: pvpython postprocess/paraview_case.py $case   (no display: xvfb-run -a -s '-noreset -screen 0 1600x1000x24' pvpython ...)"
