#!/bin/sh
# Time-step study: dt = t_c/N for N = 10, 15, 20, 30 (N = stepsPerContact,
# input/common/timestep.liggghts) on cases with the full particle sizes:
#  - the chisel pulled through the hard-dry bin at scale 0.5 (the bin's radii,
#    4-10 mm; the tool and bin at half size), 300 mm of full-scale travel
#    (150 mm), draft mean and CV over the steady window; the same bin with
#    another seed at N = 15 gives the run-to-run spread;
#  - the unconfined compression of the hard-dry specimen (r = 2.3 mm, prepared
#    once at N = 15, compressed at each N), peak stress.
# Two jobs side by side on one rank each. Writes OUT/timestep.csv and
# OUT/timestep.md (the table of bench/README.md).
#   bench/timestep_study.sh [OUT]    (default out/timestep; NS="10 15 20 30")
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$here/out/timestep}" && cd "${1:-$here/out/timestep}" && pwd)
ns=${NS:-10 15 20 30}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
py=/usr/bin/python3
runner="$py $here/postprocess/tillage_runner.py --scale 0.5 --travel 0.3 --cases chisel:hard-dry --np-per-case 1 --jobs 1 --no-report"
# the bins (default seed and seed 1), built once, shared by every N
$runner --out "$out/bins-shared" --bins-only --jobs 2 >"$out/bins.txt" 2>&1 &
$runner --out "$out/bins-shared" --bins-only --seed 1 >"$out/bins-seed1.txt" 2>&1 &
# the UCS specimen, prepared once
(cd "$here" && mkdir -p "$out/ucs" && [ -f "$out/ucs/specimen.restart" ] ||
  build/liggghts-clay -in input/ucs/ucs.liggghts -var r 0.0023 -var out "$out/ucs" \
    -var compress 0 -echo none -log none >"$out/ucs/prepare.txt" 2>&1)
wait
# the slowest first, two at a time
jobs="pull:30 pull:20 pull:15 seed1:15 pull:10"
for n in $ns; do
  mkdir -p "$out/n$n"
  ln -sfn "$out/bins-shared/bins" "$out/n$n/bins"
  jobs="$jobs ucs:$n"
done
mkdir -p "$out/seed1-n15"
ln -sfn "$out/bins-shared/bins" "$out/seed1-n15/bins"
export out here runner
printf '%s\n' $jobs | xargs -P 2 -n 1 sh "$here/bench/timestep_job.sh"
$py "$here/postprocess/timestep_table.py" "$out" $ns
