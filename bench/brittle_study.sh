#!/bin/sh
# Brittle bonds (clayBrittleBond 1: a bond breaks for good when its contact
# slides; docs/contact-model.md) against the paper's ductile ones in the soil
# bin: the chisel pulled through the calibrated hard-dry bin at scale 0.5 (the
# bin's radii, 4-10 mm; tool and bin at half size), 300 mm of full-scale travel
# (150 mm) at 2 m/min, with the published fragment (ductile) and with the same
# fragment and brittle bonds for every pair (bin preparation and pull alike),
# each in two bins of different seeds, so that a change of the draft's mean
# and fluctuation (CV) is seen against the run-to-run spread.
# Single-rank jobs, two at a time; density scaling F (MASS_SCALE, default 9,
# docs/tillage.md) in the pulls of both variants alike.
# Writes OUT/brittle.csv and OUT/brittle.md.
#   bench/brittle_study.sh [OUT]    (default out/brittle; about 35 min on 2 cores at F = 9)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$here/out/brittle}" && cd "${1:-$here/out/brittle}" && pwd)
f=${MASS_SCALE:-9}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
published=$here/input/soils/calibrated/hard-dry.liggghts
mkdir -p "$out/soils-ductile" "$out/soils-brittle"
cp "$published" "$out/soils-ductile/hard-dry.liggghts"
# the published fragment with the switch set for every type pair (soil-soil and
# soil-tool), the way the calibration overrides a parameter (deck_io.property_line)
PYTHONPATH="$here/postprocess" /usr/bin/python3 - "$published" "$out/soils-brittle/hard-dry.liggghts" <<'PY'
import sys
from clay_workflow.io.deck_io import fix_prefix, property_line, read_fragment
src, dest = sys.argv[1:]
n = len(read_fragment(src)[1]["clayBrittleBond"])
with open(dest, "w") as f:
    f.write(open(src).read() + "# bench/brittle_study.sh: brittle bonds for every pair\n"
            + property_line("clayBrittleBond", [[1] * n] * n, fix_prefix(src), "brittle"))
PY
job() {  # VARIANT SEED
  /usr/bin/python3 "$here/postprocess/tillage_runner.py" --scale 0.5 --travel 0.3 --cases chisel:hard-dry \
    --np-per-case 1 --jobs 1 --no-report --mass-scale "$f" --soils "$out/soils-$1" --seed "$2" \
    --out "$out/$1-seed$2" >"$out/$1-seed$2.txt" 2>&1
  echo "  done: $1 seed $2" >&2
}
job ductile 0 & job brittle 0 & wait
job ductile 1 & job brittle 1 & wait
/usr/bin/python3 - "$out" "$f" <<'PY'
import glob, json, os, sys
out, f = sys.argv[1], sys.argv[2]
rows = []
for variant in ("ductile", "brittle"):
    for path in sorted(glob.glob(f"{out}/{variant}-seed*/cases/*/summary.json")):
        s = json.load(open(path))
        rows.append((variant, s["seed"], s["draft_mean_N"], s["draft_std_N"], s["draft_cv"], s["particles"],
                     s["wall_s"]))
with open(f"{out}/brittle.csv", "w") as c:
    c.write("bonds,bin_seed,draft_mean_N,draft_std_N,draft_cv,particles,pull_wall_s\n")
    for r in rows:
        c.write(",".join(str(x) for x in r) + "\n")
lines = [f"Chisel, calibrated hard-dry bin at scale 0.5, 150 mm of travel, density scaling F = {f}.", "",
         "| bonds | bin seed | particles | draft mean N | sd N | CV | pull wall s (1 rank) |",
         "|---|---|---|---|---|---|---|"]
lines += [f"| {v} | {seed} | {n} | {m:.0f} | {sd:.0f} | {cv:.3f} | {w:.0f} |" for v, seed, m, sd, cv, n, w in rows]
open(f"{out}/brittle.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
