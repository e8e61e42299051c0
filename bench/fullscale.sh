#!/bin/sh
# The paper's scale, end to end: the full-scale hard-dry soil bin (650 x 400 x
# 300 mm, built once and reused when present, timed on its own) and the chisel
# pulled 500 mm through it at 2 m/min on 2 MPI ranks, through the resumable
# runner (postprocess/tillage_runner.py). Run it again after an interruption:
# the bin is reused and the pull goes on from its last checkpoint.
#   bench/fullscale.sh [OUT]     (default out/fullscale; keep it out of git)
#   RANKS=2 MASS_SCALE=9 PULL_VARS="skin=0.002 px=2" bench/fullscale.sh
#   SOILS=input/soils/calibrated-in-shear bench/fullscale.sh OUT
# SOILS: the folder of the soil fragments (the runner's --soils; default its own,
# input/soils/calibrated).
# MASS_SCALE: the pull's density scaling (docs/tillage.md, density scaling;
# the runner's default when unset); a resumed case keeps its own.
# Last line:
#   fullscale_case_h=H bin_min=M particles=N steps=S draft_mean_N=D draft_cv=C
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$here/out/fullscale}" && cd "${1:-$here/out/fullscale}" && pwd)
ranks=${RANKS:-2}
pullvars=""
if [ -n "${MASS_SCALE:-}" ]; then pullvars="--mass-scale $MASS_SCALE"; fi
for v in ${PULL_VARS:-}; do pullvars="$pullvars --pull-var $v"; done
soils=""
if [ -n "${SOILS:-}" ]; then soils="--soils $(cd "$SOILS" && pwd)"; fi
# checkpoints every 25 mm (about 17 min on 2 ranks): a working session loses at most that
runner="/usr/bin/python3 $here/postprocess/tillage_runner.py --scale 1 --travel 0.5
  --cases chisel:hard-dry --np-per-case $ranks --jobs 1 --out $out --dx-checkpoint 0.025 $soils"
bin=$out/bins/hard-dry-s1
# the runner times the bin's build (bins/.../build_wall_s.txt: s, ranks, load average)
$runner --bins-only
# shellcheck disable=SC2086
$runner $pullvars
/usr/bin/python3 - "$out" "$bin" <<'PY'
import json, sys
out, bin_ = sys.argv[1:]
s = json.load(open(f"{out}/cases/chisel-hard-dry/summary.json"))
pull = {l.split()[1]: float(l.split()[3]) for l in open(f"{out}/cases/chisel-hard-dry/pull_start.liggghts")}
bin_s = float(open(f"{bin_}/build_wall_s.txt").read().split()[0])
print(f"density scaling {s['mass_scale']:g}, dt {s['dt_s']:.4g} s, on {', '.join(map(str, s['ranks']))} ranks")
steps = round(s["travel_m"] / (2.0 / 60.0) / pull["pullDt"])
print(f"fullscale_case_h={s['wall_s'] / 3600:.2f} bin_min={bin_s / 60:.1f} particles={s['particles']} "
      f"steps={steps} draft_mean_N={s['draft_mean_N']:.0f} draft_cv={s['draft_cv']:.3f}")
PY
