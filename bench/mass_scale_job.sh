#!/bin/sh
# One job of bench/mass_scale_study.sh (pull:SEED:F or ucs:F), with out, here,
# runner and ucs from it.
set -eu
kind=${1%%:*}
case $kind in
  pull) seed=$(echo "$1" | cut -d: -f2); f=$(echo "$1" | cut -d: -f3)
        d=$out/seed$seed-f$f; mkdir -p "$d"; ln -sfn "$out/bins-shared/bins" "$d/bins"
        $runner --out "$d" --seed "$seed" --mass-scale "$f" >"$d/runner.txt" 2>&1 ;;
  ucs) f=${1##*:}; d=$out/ucs/f$f; mkdir -p "$d"
       if ! { [ -f "$d/ucs_raw.csv" ] && grep -q "UCS: done" "$d/log.lammps" 2>/dev/null; }; then
         rm -f "$d/log.lammps"
         cd "$here" && $ucs -var out "$d" -var prepare 0 -var specimen "$out/ucs/specimen.restart" \
           -var massScale "$f" >"$d/screen.txt" 2>&1
       fi ;;
  *) echo "mass_scale_job: unknown job $1" >&2; exit 1 ;;
esac
echo "  done: $1" >&2
