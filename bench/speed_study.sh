#!/bin/sh
# The tool's speed (docs/tillage.md, density scaling): the chisel pulled through the calibrated
# hard-dry bin at scale 0.5 (the bin's radii; tool and bin at half size), 300 mm of full-scale
# travel (150 mm), in two bins of different seeds, at 2, 4 and 8 m/min without density scaling
# and at 2 m/min with F = 9 (the study's), so that each setting's draft is seen against the
# run-to-run spread; the table gives each run's inertial number beside it. Single-rank jobs,
# two at a time; resumable (the runner skips a finished case).
#   bench/speed_study.sh [OUT]   (default out/speed; about 45 min on 2 cores)
#   SOILS=input/soils/calibrated-in-shear bench/speed_study.sh OUT
# SOILS: the folder of the soil fragments (the runner's --soils; default its own,
# input/soils/calibrated). A folder OUT keeps the bins of one soil: use a new OUT for another.
# Writes OUT/speed.md and OUT/speed.csv.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
py=/usr/bin/python3
soils=""
if [ -n "${SOILS:-}" ]; then
  [ -d "$SOILS" ] || { echo "speed_study.sh: SOILS = $SOILS: no such folder" >&2; exit 2; }
  soils="--soils $(cd "$SOILS" && pwd)"
fi
out=$(mkdir -p "${1:-$here/out/speed}" && cd "${1:-$here/out/speed}" && pwd)
runner="$py $here/postprocess/tillage_runner.py --scale 0.5 --travel 0.3 --cases chisel:hard-dry
  --np-per-case 1 --jobs 1 --no-report --dx-dump 0.3 $soils"
# the bins of seeds 0 and 1, each built once
$runner --out "$out/bins-shared" --bins-only >"$out/bins.txt" 2>&1 &
$runner --out "$out/bins-shared" --bins-only --seed 1 >"$out/bins-seed1.txt" 2>&1 &
wait
# SEED:SPEED_M_PER_MIN:F, the slowest last (they take longest)
jobs=""
for seed in 0 1; do
  for setting in 8:1 4:1 2:9 2:1; do jobs="$jobs $seed:$setting"; done
done
export out runner
printf '%s\n' $jobs | xargs -P 2 -n 1 sh -c '
  seed=${0%%:*}; rest=${0#*:}; v=${rest%%:*}; f=${rest#*:}
  d=$out/seed$seed-v$v-f$f; mkdir -p "$d"; ln -sfn "$out/bins-shared/bins" "$d/bins"
  # shellcheck disable=SC2086
  $runner --out "$d" --seed "$seed" --mass-scale "$f" --speed "$(awk -v v="$v" "BEGIN {print v / 60}")" >"$d/runner.txt" 2>&1
  echo "  done: seed $seed, $v m/min, F = $f" >&2'
$py - "$out" <<'PY'
import json, math, os, sys
out = sys.argv[1]
# the inertial number I = gamma_dot d sqrt(rho / p) (GDR MiDi 2004) at the tool, as docs/tillage.md
# estimates it: gamma_dot = v / (10 d) in a shear band of about ten grain diameters, d the top
# layer's 8.5 mm, rho the particle density times F, p about 50 kPa ahead of the tool
d, p, rho = 0.0085, 50e3, 2566.67
rows = []
for v in (2, 4, 8):
    for f in (1, 9):
        runs = [os.path.join(out, f"seed{s}-v{v}-f{f}", "cases", "chisel-hard-dry", "summary.json") for s in (0, 1)]
        if not all(os.path.exists(r) for r in runs):
            continue
        s0, s1 = (json.load(open(r)) for r in runs)
        inertial = (v / 60) / (10 * d) * d * math.sqrt(rho * f / p)
        rows.append({"speed_m_per_min": v, "F": f, "inertial_number": inertial,
                     "draft_seed0_N": s0["draft_mean_N"], "draft_seed1_N": s1["draft_mean_N"],
                     "cv_seed0": s0["draft_cv"], "cv_seed1": s1["draft_cv"],
                     "wall_seed0_s": s0["wall_s"], "wall_seed1_s": s1["wall_s"]})
base = next(r for r in rows if r["speed_m_per_min"] == 2 and r["F"] == 1)
spread = abs(base["draft_seed1_N"] / base["draft_seed0_N"] - 1)
lines = ["| speed, m/min | F | inertial number | draft seed 0, N | vs 2 m/min, F 1 | draft seed 1, N | vs 2 m/min, F 1 | "
         "CV seed 0 / 1 | wall s seed 0 / 1 |", "|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    r["vs_seed0"] = r["draft_seed0_N"] / base["draft_seed0_N"] - 1
    r["vs_seed1"] = r["draft_seed1_N"] / base["draft_seed1_N"] - 1
    lines.append(f"| {r['speed_m_per_min']} | {r['F']} | {r['inertial_number']:.1e} | {r['draft_seed0_N']:.0f} | "
                 f"{100 * r['vs_seed0']:+.1f} % | {r['draft_seed1_N']:.0f} | {100 * r['vs_seed1']:+.1f} % | "
                 f"{r['cv_seed0']:.3f} / {r['cv_seed1']:.3f} | {r['wall_seed0_s']:.0f} / {r['wall_seed1_s']:.0f} |")
lines += ["", f"Run-to-run spread at 2 m/min, F = 1 (seed 1 against seed 0): {100 * spread:.1f} %."]
for r in rows:
    if r is base:
        continue
    worst = max(abs(r["vs_seed0"]), abs(r["vs_seed1"]))
    lines.append(f"{r['speed_m_per_min']} m/min, F = {r['F']}: the draft moves by at most {100 * worst:.1f} % "
                 f"({'within' if worst <= spread else 'beyond'} the spread).")
text = "\n".join(lines) + "\n"
open(os.path.join(out, "speed.md"), "w").write(text)
keys = list(rows[0])
with open(os.path.join(out, "speed.csv"), "w") as fcsv:
    fcsv.write(",".join(keys) + "\n")
    for r in rows:
        fcsv.write(",".join(f"{r[k]:.6g}" for k in keys) + "\n")
print(text)
PY
