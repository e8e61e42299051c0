#!/bin/sh
# The cohesive-column demo: a clay column that stands where the same soil
# without cohesion slumps (input/demo/column.liggghts, friable soil state),
# on 2 MPI ranks. Writes out/demo-column/{cohesive,cohesionless}/ and column.png.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
np=${NP:-2}
out=$here/out/demo-column
for case in cohesive cohesionless; do
  mkdir -p "$out/$case"
  c=1; [ $case = cohesionless ] && c=0
  echo "== column, $case, $np MPI ranks (about a minute)"
  (cd "$here" && mpirun --allow-run-as-root -np "$np" "$here/build/liggghts-clay" \
      -in input/demo/column.liggghts -var cohesive $c -var out "$out/$case" -log "$out/$case/log.lammps" \
      | grep -E "^ +[0-9]+ +[0-9]+ |RESULT|settled|ERROR")
done
/usr/bin/python3 "$here/postprocess/plot_column.py" "$out/cohesive" "$out/cohesionless" "$out/column.png"
echo
echo "plot:       $out/column.png"
echo "CSV:        $out/cohesive/column.csv  $out/cohesionless/column.csv"
echo "VTK (open in ParaView): $out/cohesive/column_*.vtk  $out/cohesionless/column_*.vtk"
