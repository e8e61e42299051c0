#!/bin/sh
# The soil bin's build time against the press's settings (input/common/press.liggghts): the
# same bin (fragment, scale, seed) built once per variant, one rank each, side by side. A
# variant is NAME:VAR=VALUE[,VAR=VALUE...], its settings passed to the deck with -var
# (NAME: alone builds the default). Reports per variant the steps of the whole build, the
# press's chunks, the stress it stopped at, how far the platen was lifted, the bin's packing
# (porosity, dry density, mean coordination) and the wall time with the load
# average at its end. Step counts do not depend on the host's load; the wall times do (say
# how quiet the host was).
#   bench/bin_levers.sh [OUT]    (default out/bin-levers)
#   VARIANTS="default: steady:pressSteadyTo=0.9,pressLiftFree=1" SEEDS="0 1" bench/bin_levers.sh OUT
#   GAINS="0.002 0.01" bench/bin_levers.sh OUT   (the variants gain-G:pressGain=G)
# SCALE=0.5, SEEDS="0" (bins of other seeds: the packing's spread), SOIL (default
# input/soils/calibrated/hard-dry.liggghts), EXE (default build/liggghts-clay), P=2 side by side.
# Writes OUT/bin_levers.md.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
py=/usr/bin/python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 here
export soil=${SOIL:-input/soils/calibrated/hard-dry.liggghts} scale=${SCALE:-0.5}
export exe=${EXE:-$here/build/liggghts-clay}
variants=${VARIANTS:-}
if [ -z "$variants" ]; then
  for g in ${GAINS:-0.002 0.01}; do variants="$variants gain-$g:pressGain=$g"; done
fi
seeds=${SEEDS:-${SEED:-0}}
# every setting checked before a bin is built
[ -f "$soil" ] || [ -f "$here/$soil" ] || { echo "bin_levers.sh: SOIL = $soil: no such file" >&2; exit 2; }
# (the deck runs from the repository root: a path relative to here is made absolute)
[ -f "$soil" ] && soil=$(cd "$(dirname "$soil")" && pwd)/$(basename "$soil")
export soil
[ -x "$exe" ] || { echo "bin_levers.sh: EXE = $exe: not an executable" >&2; exit 2; }
for s in $seeds; do
  case $s in ''|*[!0-9]*) echo "bin_levers.sh: SEEDS = $seeds: whole numbers >= 0 expected" >&2; exit 2;; esac
done
for v in $variants; do
  case $v in
    *:*) settings=${v#*:}
         for kv in $(echo "$settings" | tr ',' ' '); do
           case $kv in [A-Za-z]*=?*) ;; *) echo "bin_levers.sh: VARIANTS: $v: settings VAR=VALUE[,VAR=VALUE] expected after NAME:" >&2; exit 2;; esac
         done ;;
    *) echo "bin_levers.sh: VARIANTS: $v: NAME:VAR=VALUE[,...] (or NAME: for the default) expected" >&2; exit 2;;
  esac
done
out=$(mkdir -p "${1:-$here/out/bin-levers}" && cd "${1:-$here/out/bin-levers}" && pwd)
export out
jobs=""
for s in $seeds; do for v in $variants; do jobs="$jobs $s/$v"; done; done
printf '%s\n' $jobs | xargs -P "${P:-2}" -n 1 sh -c '
  seed=${1%%/*}; v=${1#*/}; name=${v%%:*}; settings=${v#*:}
  d="$out/$name"; [ "$seed" = 0 ] || d="$d-seed$seed"
  if [ ! -f "$d/wall.txt" ]; then
    mkdir -p "$d"; t0=$(date +%s)
    vars=""; for kv in $(echo "$settings" | tr "," " "); do vars="$vars -var ${kv%%=*} ${kv#*=}"; done
    # shellcheck disable=SC2086
    (cd "$here" && "$exe" -in input/soilbin/soilbin.liggghts -echo none -log "$d/log.lammps" \
      -var soil "$soil" -var scale "$scale" -var out "$d" -var seed "$seed" $vars >"$d/screen.txt" 2>&1) \
      || { echo "$name (seed $seed) failed: $d/log.lammps"; exit 0; }
    echo "$(( $(date +%s) - t0 )) $(cut -d" " -f1-3 /proc/loadavg)" >"$d/wall.txt"
  fi' sh
$py - "$out" "$soil" "$scale" "$here" $variants <<'PY'
import json, os, re, subprocess, sys
out, soil, scale, here = sys.argv[1:5]
names = [v.split(":")[0] for v in sys.argv[5:]]
rows = ["| variant (, bin seed) | build steps | press chunks | stress stopped at, kPa | lifted, mm | porosity | "
        "dry density g/cm³ | mean coordination | particles | wall s (load at the end) |",
        "|---|---|---|---|---|---|---|---|---|---|"]
folders = sorted(d for d in os.listdir(out) if os.path.isdir(os.path.join(out, d))
                 and re.sub(r"-seed\d+$", "", d) in names)
for name in folders:
    d = os.path.join(out, name)
    if not os.path.exists(os.path.join(d, "wall.txt")):
        continue
    log = open(os.path.join(d, "log.lammps"), errors="replace").read()
    steps = max(int(m) for m in re.findall(r"^\s+(\d+)\s+\d+\s", log, flags=re.M))
    chunks = len(re.findall(r"compacting-\S+: platen force", log))
    stress = [float(x) for x in re.findall(r"compacted at ([0-9.eE+-]+) kPa", log)]
    lifted = re.findall(r"lifted off by ([0-9.eE+-]+) mm", log)
    pack = open(os.path.join(d, "packing.txt")).read().split()
    info = {l.split()[1]: l.split()[3] for l in open(os.path.join(d, "soilbin_info.liggghts")) if l.startswith("variable")}
    coord = json.loads(subprocess.run([sys.executable, os.path.join(here, "postprocess", "packing.py"), "--json",
                                       os.path.join(d, "packing.txt.dump")], capture_output=True, text=True,
                                      check=True).stdout)
    wall = open(os.path.join(d, "wall.txt")).read().split()
    label = re.sub(r"-seed(\d+)$", r", seed \1", name)
    rows.append(f"| {label} | {steps} | {chunks} | {', '.join(f'{s:.0f}' for s in stress)} | "
                f"{', '.join(f'{float(x):.1f}' for x in lifted) or 'fixed'} | "
                f"{float(pack[pack.index('porosity') + 1]):.4f} | {float(pack[pack.index('bulk_density_dry_g_cm3') + 1]):.4f} | "
                f"{coord['coordination_all']:.2f} | {info['binParticles']} | {wall[0]} ({' '.join(wall[1:])}) |")
text = f"Bin builds of {soil} at scale {scale}, one rank each (bench/bin_levers.sh)\n\n" + "\n".join(rows) + "\n"
open(os.path.join(out, "bin_levers.md"), "w").write(text)
print(text)
PY
