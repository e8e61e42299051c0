#!/bin/sh
# Tillage speed: particle-steps per second of the chisel pull in
# hard-dry soil at bin scales 0.3, 0.4 and 0.5 (the particle count grows
# with scale^3), on 1 and 2 MPI ranks, and the wall time extrapolated to the
# full-scale scenario (scale 1, 500 mm at 2 m/min). Each pull is 20 mm of
# travel (scaled) from the compacted bin; the bins are built once (their
# build time on 2 ranks, settling and compaction, is listed too).
# usage: bench/tillage_scaling.sh   (SCALES="0.3 0.4 0.5" TRAVEL=0.04: m of travel at full scale, x each bin's scale)
#        SCALES=1 TRAVEL=0.01 bench/tillage_scaling.sh   # the full-scale bin and a 10 mm pull
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$here/out/bench-tillage
mkdir -p "$out"
scales=${SCALES:-0.3 0.4 0.5}
tag=$(echo $scales | tr ' ' '_')
results=$out/results-$tag.txt
: > "$results"
bins=$out/bins.txt
[ -e "$bins" ] || : > "$bins"
cd "$here"
for s in $scales; do
  bin=$out/bin-s$s
  if [ ! -e "$bin/soilbin.restart" ]; then
    mkdir -p "$bin"
    t0=$(date +%s)
    mpirun --allow-run-as-root -np 2 build/liggghts-clay -in input/soilbin/soilbin.liggghts -echo none \
      -log "$bin/log.lammps" -var scale "$s" -var out "$bin" -var soil input/soils/hard-dry.liggghts > /dev/null
    echo "$s $(grep binParticles "$bin/soilbin_info.liggghts" | awk '{print $4}') $(( $(date +%s) - t0 ))" >> "$bins"
  fi
  for np in 1 2; do
    case=$out/pull-s$s-np$np
    rm -rf "$case"; mkdir -p "$case"
    mpirun --allow-run-as-root -np $np build/liggghts-clay -in input/tillage/pull.liggghts -echo none \
      -log "$case/log.lammps" -var bin "$bin" -var tool chisel -var out "$case" -var travel "$(awk -v t="${TRAVEL:-0.04}" -v s="$s" 'BEGIN {print t * s}')" \
      -var dxDump 0 -var dxCheckpoint 0 > /dev/null
    awk -v s="$s" -v np="$np" '/^Loop time of/ {t=$4; n=$9; a=$12} END {print s, np, a, n, t}' \
      "$case/log.lammps" >> "$results"
  done
done
/usr/bin/python3 - "$results" "$bins" "$out/pull-s$(echo $scales | awk '{print $NF}')-np1/pull_start.liggghts" <<'PY'
import sys
measured = {r.split()[0] for r in open(sys.argv[1])}
for s, atoms, t in (l.split() for l in open(sys.argv[2])):
    if s in measured:
        print(f"bin at scale {s}: {atoms} particles, built (settled and compacted) in {t} s on 2 ranks")
rows = [l.split() for l in open(sys.argv[1])]
print("| bin scale | particles | ranks | steps | wall s | Mparticle-steps/s |")
print("|---|---|---|---|---|---|")
rate = {}
for s, np_, atoms, steps, t in rows:
    r = int(atoms) * int(steps) / float(t) / 1e6
    rate[(s, np_)] = (int(atoms), r)
    print(f"| {s} | {atoms} | {np_} | {steps} | {float(t):.1f} | {r:.2f} |")
big = max(rows, key=lambda r: float(r[0]))
atoms_full = int(big[2]) / float(big[0]) ** 3
# the pulls' own time step (pull.liggghts writes it), not a copy of it
dt = {l.split()[1]: float(l.split()[3]) for l in open(sys.argv[3]) if l.startswith("variable")}["pullDt"]
steps_full = 0.5 / (2.0 / 60.0) / dt
for np_ in ("1", "2"):
    r = rate[(big[0], np_)][1]
    print(f"full scale (about {atoms_full:,.0f} particles, {steps_full:,.0f} steps for 500 mm), {np_} rank(s): "
          f"about {atoms_full * steps_full / (r * 1e6) / 3600:.1f} h per scenario at {r:.2f} Mparticle-steps/s")
PY
