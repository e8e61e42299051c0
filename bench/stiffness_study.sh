#!/bin/sh
# Stiff against fast contacts in the soil bin (docs/soil-properties.md, stiffness factor;
# docs/calibration.md, the stiffness question): the hard-dry state with its calibrated k3 at
# stiffness factor F = 1 (Table 2's E on the contacts: fast, E50 about a tenth of E) and
# F = 10 (E50 near E, a time step / sqrt(10)), the chisel pulled through a bin at scale 0.5
# (the bin's full radii, 4-10 mm; tool and bin at half size), 300 mm of full-scale travel
# (150 mm) at 2 m/min, in bins of two seeds per F, so that the difference between F = 1 and
# F = 10 is judged against the run-to-run spread. Each run is a resumable runner case: run the
# script again after an interruption and it goes on where it stopped.
#   bench/stiffness_study.sh [OUT]   (default out/stiffness; K3=0.00115702 the F = 1 k3,
#                                     FS="1 10", SEEDS="0 1", P=2 runs side by side)
# Writes OUT/stiffness.csv and OUT/stiffness.md.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$here/out/stiffness}" && cd "${1:-$here/out/stiffness}" && pwd)
k3=${K3:-0.00115702}
fs=${FS:-1 10}
seeds=${SEEDS:-0 1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
py=/usr/bin/python3
# the fragments: clay-soil's hard-dry at F, with the calibrated soil-soil k3 / F
for f in $fs; do
  mkdir -p "$out/soils-F$f"
  "$here/build/clay-soil" --name hard-dry --density 1.4 --water 10 --stiffness-factor "$f" \
    --liggghts "$out/soils-F$f/clay-soil.liggghts" >/dev/null
  PYTHONPATH="$here/postprocess" $py - "$out/soils-F$f" "$k3" "$f" <<'EOF'
import os, sys
from clay_workflow.io.deck_io import fix_prefix, property_line, read_fragment
folder, k3, f = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
base = os.path.join(folder, "clay-soil.liggghts")
m = read_fragment(base)[1]["clayCohesionK3"]
for i in (0, 1):
    for j in (0, 1):
        m[i][j] = k3 / f
text = open(base).read() + f"\n# the calibrated soil-soil k3 ({k3:g} at F = 1) / F\n" + \
    property_line("clayCohesionK3", m, fix_prefix(base))
path = os.path.join(folder, "hard-dry.liggghts")
if not os.path.exists(path) or open(path).read() != text:
    open(path, "w").write(text)
EOF
done
jobs=""
for s in $seeds; do for f in $fs; do jobs="$jobs $f:$s"; done; done
export out here py
printf '%s\n' $jobs | xargs -P "${P:-2}" -n 1 sh -c '
  f=${1%%:*}; s=${1##*:}
  $py "$here/postprocess/tillage_runner.py" --scale 0.5 --travel 0.3 --cases chisel:hard-dry \
    --np-per-case 1 --jobs 1 --no-report --seed "$s" --soils "$out/soils-F$f" --out "$out/F$f-seed$s" \
    > "$out/F$f-seed$s.txt" 2>&1 || echo "F $f seed $s failed: $out/F$f-seed$s.txt"' sh
PYTHONPATH="$here/postprocess" $py - "$out" "$fs" "$seeds" <<'EOF'
import csv, os, sys
from clay_workflow.tillage.metrics import read_case_summary
out, fs, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
rows = []
for f in fs:
    for s in seeds:
        try:
            d = read_case_summary(os.path.join(out, f"F{f}-seed{s}"))
        except FileNotFoundError as e:
            print(e)
            continue
        rows.append({"F": f, "seed": s, "dt_us": d["dt_s"] * 1e6, "draft_mean_N": d["draft_mean_N"],
                     "draft_cv": d["draft_cv"], "vertical_mean_N": d["vertical_mean_N"],
                     "wall_s": d["wall_s"], "particles": d["particles"]})
with open(os.path.join(out, "stiffness.csv"), "w") as fh:
    w = csv.DictWriter(fh, fieldnames=list(rows[0]) if rows else ["F"])
    w.writeheader()
    w.writerows(rows)
lines = ["| F | seed | dt µs | particles | draft N | CV | vertical N | wall s |", "|---|---|---|---|---|---|---|---|"]
lines += [f"| {r['F']} | {r['seed']} | {r['dt_us']:.2f} | {r['particles']} | {r['draft_mean_N']:.0f} | "
          f"{r['draft_cv']:.3f} | {r['vertical_mean_N']:.0f} | {r['wall_s']} |" for r in rows]
mean = {f: [r["draft_mean_N"] for r in rows if r["F"] == f] for f in fs}
for f in fs[1:]:
    if mean[f] and mean[fs[0]]:
        a, b = sum(mean[fs[0]]) / len(mean[fs[0]]), sum(mean[f]) / len(mean[f])
        lines.append(f"\nMean draft over the seeds: F = {fs[0]} {a:.0f} N, F = {f} {b:.0f} N: {100 * (b / a - 1):+.1f} %.")
for f in fs:
    if len(mean[f]) > 1:
        lines.append(f"Spread over the seeds at F = {f}: {100 * (max(mean[f]) / min(mean[f]) - 1):.1f} %.")
open(os.path.join(out, "stiffness.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
