#!/bin/sh
# Density-scaling study (input/common/mass_scale.liggghts; docs/tillage.md,
# density scaling): densities x F and gravity / F for F = 1, 4, 16 (FS="1 4 16"),
#  - the chisel pulled through the hard-dry bin at scale 0.5 (the bin's radii,
#    4-10 mm; tool and bin at half size), 300 mm of full-scale travel (150 mm)
#    at 2 m/min, in two bins of different seeds, so that the effect of F is
#    seen against the run-to-run spread: draft mean and CV over the steady window;
#  - the unconfined compression of the hard-dry specimen of the bin's top-layer
#    radius (r = 4.25 mm, 100 x 200 mm), prepared once and compressed from that
#    restart at each F: peak and secant modulus E50 (not chaotic, unlike the draft).
# Single-rank jobs, two at a time. Writes OUT/mass_scale.csv and OUT/mass_scale.md.
#   bench/mass_scale_study.sh [OUT]    (default out/massscale; about 40 min on 2 cores)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$here/out/massscale}" && cd "${1:-$here/out/massscale}" && pwd)
fs=${FS:-1 4 16}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
py=/usr/bin/python3
runner="$py $here/postprocess/tillage_runner.py --scale 0.5 --travel 0.3 --cases chisel:hard-dry --np-per-case 1 --jobs 1 --no-report"
ucs="$here/build/liggghts-clay -in input/ucs/ucs.liggghts -var r 0.00425 -var D 0.1 -var H 0.2 -echo none -log none"
# the bins (seeds 0 and 1) and the UCS specimen, each built once
$runner --out "$out/bins-shared" --bins-only >"$out/bins.txt" 2>&1 &
$runner --out "$out/bins-shared" --bins-only --seed 1 >"$out/bins-seed1.txt" 2>&1 &
wait
mkdir -p "$out/ucs"
[ -f "$out/ucs/specimen.restart" ] || (cd "$here" && $ucs -var out "$out/ucs" -var compress 0 >"$out/ucs/prepare.txt" 2>&1)
# two at a time: the reference (F = 1) beside the largest factor first, so that
# a first comparison is there early
jobs=""
for f in $fs; do jobs="pull:0:$f $jobs"; done
jobs="pull:0:1 $(echo "$jobs" | sed 's/pull:0:1 //')"
for f in $fs; do jobs="$jobs pull:1:$f"; done
for f in $fs; do jobs="$jobs ucs:$f"; done
export out here runner ucs
printf '%s\n' $jobs | xargs -P 2 -n 1 sh "$here/bench/mass_scale_job.sh"
$py "$here/postprocess/mass_scale_table.py" "$out" $fs
