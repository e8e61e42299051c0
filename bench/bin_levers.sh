#!/bin/sh
# The soil bin's build time against the press servo's gain (input/common/press.liggghts,
# pressGain): the same bin (fragment, scale, seed) built once per gain, one rank each, side
# by side. Reports per gain the steps of the whole build and of the press (its chunks), the
# stress the press stopped at, the bin's packing (porosity, dry density) and the wall time
# with the load average at its end. Step counts do not depend on the host's load; the wall
# times do (say how quiet the host was).
#   bench/bin_levers.sh [OUT]    (default out/bin-levers; GAINS="0.002 0.01", SCALE=0.5, SEED=0
#                                 (the bin's seed: another bin of the same soil, for the spread),
#                                 SOIL=input/soils/calibrated/hard-dry.liggghts, P=2 side by side)
# Writes OUT/bin_levers.md.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$here/out/bin-levers}" && cd "${1:-$here/out/bin-levers}" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 here out
export soil=${SOIL:-input/soils/calibrated/hard-dry.liggghts} scale=${SCALE:-0.5} seed=${SEED:-0}
printf '%s\n' ${GAINS:-0.002 0.01} | xargs -P "${P:-2}" -n 1 sh -c '
  d="$out/gain-$1"; [ "$seed" = 0 ] || d="$d-seed$seed"
  if [ ! -f "$d/wall.txt" ]; then
    mkdir -p "$d"; t0=$(date +%s)
    (cd "$here" && build/liggghts-clay -in input/soilbin/soilbin.liggghts -echo none -log "$d/log.lammps" \
      -var soil "$soil" -var scale "$scale" -var out "$d" -var pressGain "$1" -var seed "$seed" >"$d/screen.txt" 2>&1) \
      || { echo "gain $1 failed: $d/log.lammps"; exit 0; }
    echo "$(( $(date +%s) - t0 )) $(cut -d" " -f1-3 /proc/loadavg)" >"$d/wall.txt"
  fi' sh
/usr/bin/python3 - "$out" "$soil" "$scale" <<'PY'
import glob, os, re, sys
out, soil, scale = sys.argv[1:]
rows = ["| gain (, bin seed) | build steps | press chunks | stress stopped at, kPa | porosity | dry density g/cm³ | "
        "particles | wall s (load at the end) |", "|---|---|---|---|---|---|---|---|"]
for d in sorted(glob.glob(os.path.join(out, "gain-*")), key=lambda p: os.path.basename(p)):
    if not os.path.exists(os.path.join(d, "wall.txt")):
        continue
    log = open(os.path.join(d, "log.lammps"), errors="replace").read()
    steps = max(int(m) for m in re.findall(r"^\s+(\d+)\s+\d+\s", log, flags=re.M))
    chunks = len(re.findall(r"compacting-\S+: platen force", log))
    stress = [float(x) for x in re.findall(r"compacted at ([0-9.eE+-]+) kPa", log)]
    pack = open(os.path.join(d, "packing.txt")).read().split()
    info = {l.split()[1]: l.split()[3] for l in open(os.path.join(d, "soilbin_info.liggghts")) if l.startswith("variable")}
    wall = open(os.path.join(d, "wall.txt")).read().split()
    rows.append(f"| {os.path.basename(d)[5:].replace('-seed', ', seed ')} | {steps} | {chunks} | {', '.join(f'{s:.0f}' for s in stress)} | "
                f"{float(pack[pack.index('porosity') + 1]):.4f} | {float(pack[pack.index('bulk_density_dry_g_cm3') + 1]):.4f} | "
                f"{info['binParticles']} | {wall[0]} ({' '.join(wall[1:])}) |")
text = f"Bin builds of {soil} at scale {scale}, one rank each (bench/bin_levers.sh)\n\n" + "\n".join(rows) + "\n"
open(os.path.join(out, "bin_levers.md"), "w").write(text)
print(text)
PY
