#!/bin/sh
# The paper's Fig. 4: unconfined compression of the 50 x 100 mm specimen with
# particle radii 2.3, 1.8 and 0.6 mm (hard-dry soil state), then one plot and
# the summary table (peak, strain at peak, secant modulus, particles, run
# time) beside the Mohr-Coulomb strength. RADII="2.3 1.8" to skip the 0.6 mm
# case (about 10^5 particles: hours on 2 cores). NP ranks (default 2).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
soil=${SOIL:-input/soils/hard-dry.liggghts}
out=$here/out/ucs
dirs=""
for r in ${RADII:-2.3 1.8 0.6}; do
  d=$out/r$r
  mkdir -p "$d"
  if [ ! -s "$d/ucs_raw.csv" ] || ! grep -q "UCS: done" "$d/log.lammps" 2>/dev/null; then
    rm -f "$d/log.lammps"
    echo "== UCS, radius $r mm"
    (cd "$here" && mpirun --allow-run-as-root -np "${NP:-2}" build/liggghts-clay -in input/ucs/ucs.liggghts \
        -var r "$(echo "$r" | awk '{print $1/1000}')" -var soil "$soil" -var out "$d" -echo none \
        | grep -E "UCS")
  fi
  dirs="$dirs $d"
done
# shellcheck disable=SC2086
/usr/bin/python3 "$here/postprocess/plot_ucs.py" $dirs --soil "$here/$soil" --out "$out/fig4.png"
