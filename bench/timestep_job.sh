#!/bin/sh
# One job of bench/timestep_study.sh (KIND:N), with out, here and runner from it.
set -eu
kind=${1%%:*}; n=${1##*:}
case $kind in
  pull) $runner --out "$out/n$n" --pull-var stepsPerContact="$n" >"$out/n$n/runner.txt" 2>&1 ;;
  seed1) $runner --out "$out/seed1-n15" --seed 1 --pull-var stepsPerContact=15 >"$out/seed1-n15/runner.txt" 2>&1 ;;
  ucs) d=$out/ucs/n$n; mkdir -p "$d"
       if ! { [ -f "$d/ucs_raw.csv" ] && grep -q "UCS: done" "$d/log.lammps" 2>/dev/null; }; then
         rm -f "$d/log.lammps"
         cd "$here" && build/liggghts-clay -in input/ucs/ucs.liggghts -var r 0.0023 -var out "$d" \
           -var prepare 0 -var specimen "$out/ucs/specimen.restart" -var stepsPerContact "$n" \
           -echo none -log none >"$d/screen.txt" 2>&1
       fi ;;
  *) echo "timestep_job: unknown job $1" >&2; exit 1 ;;
esac
echo "  done: $1" >&2
