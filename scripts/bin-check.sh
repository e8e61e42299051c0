#!/bin/sh
# The bin check of a soil calibrated in shear (docs/calibration.md, calibrating in shear): the
# chisel in the calibrated hard-dry bin at half scale (the bin's radii, the tool and bin at half
# size), 500 mm of full-scale travel, density scaling 9, in the bins of seeds 0 and 1, one rank
# each, side by side. Resumable (the runner skips a finished case).
#   scripts/bin-check.sh OUT FRAGMENT
# FRAGMENT: the calibrated hard-dry soil fragment (calibrate_joint.py's calibrated.liggghts).
# Writes OUT/bin-check.md and OUT/bin-check.json: per bin its draft over McKyes-Ali (Table 2's
# c and phi, the tool at that scale), the far-field displacement over the path's, and the
# bin's dry density over the specimen's, both of the core (the specimen's packing.txt, if given
# as SPECIMEN_PACKING). About 35 min on 2 cores. PULL_VARS="NAME=VALUE ..." passes deck variables
# to the pulls only (the runner's --pull-var), e.g. PULL_VARS="clayTestBondGrowth=0": the bonds as
# the bin's preparation left them (input/common/test_bonds.liggghts).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
[ $# -eq 2 ] || { echo "usage: scripts/bin-check.sh OUT FRAGMENT" >&2; exit 2; }
[ -f "$2" ] || { echo "bin-check.sh: FRAGMENT = $2: no such file" >&2; exit 2; }
mkdir -p "$1/soils"
out=$(cd "$1" && pwd)
cp "$2" "$out/soils/hard-dry.liggghts"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
pullvars=""
for v in ${PULL_VARS:-}; do pullvars="$pullvars --pull-var $v"; done
# shellcheck disable=SC2086
/usr/bin/python3 "$here/postprocess/tillage_runner.py" --scale 0.5 --travel 0.5 --mass-scale 9 \
  --cases chisel:hard-dry:0,chisel:hard-dry:1 --soils "$out/soils" --np-per-case 1 --jobs 2 \
  --no-report --dx-dump 0.1 --out "$out" --exe "${EXE:-$here/build/liggghts-clay}" $pullvars
PYTHONPATH="$here/postprocess" /usr/bin/python3 - "$out" "${SPECIMEN_PACKING:-}" <<'PY'
import glob, json, os, re, sys
out, packing = sys.argv[1], sys.argv[2]
specimen = None
if packing:
    w = open(packing).read().split()
    # the core's dry bulk density, as the bin's is measured (the density under the platen
    # while pressing counts the looser layers along the mould's walls: lower by up to 7 %)
    specimen = float(w[w.index("bulk_density_dry_g_cm3") + 1])
rows, result = [], []
for path in sorted(glob.glob(os.path.join(out, "cases", "chisel-hard-dry*", "summary.json"))):
    s = json.load(open(path))
    ma = s["analytical"]["mckyes_ali_N"]
    # the bin deck's line "soil-bin: porosity P, bulk density W g/cm^3 wet = D g/cm^3 dry"
    # in the screen output of the bin the case ran in (its bin.txt names the bin's folder)
    bin_dir = open(os.path.join(os.path.dirname(path), "bin.txt")).readline().strip()
    m = re.search(r"([0-9.]+) g/cm\^3 dry", open(os.path.join(bin_dir, "screen.txt"), errors="replace").read())
    dry = float(m.group(1)) if m else None
    r = {"case": s["case"], "seed": s["seed"], "draft_mean_N": s["draft_mean_N"], "draft_cv": s["draft_cv"],
         "mckyes_ali_N": ma, "draft_over_mckyes_ali": s["draft_mean_N"] / ma,
         "far_field_m": s["background_displacement_m"], "path_m": s["path_displacement_m"],
         "far_over_path": s["background_displacement_m"] / s["path_displacement_m"],
         "bin_dry_density_g_cm3": dry, "bin_over_specimen_density": dry / specimen if dry and specimen else None,
         "bin_wall_s": s["bin_wall_s"], "wall_s": s["wall_s"], "particles": s["particles"]}
    result.append(r)
    rows.append(f"| {r['seed']} | {r['draft_mean_N']:.0f} | {ma:.0f} | {r['draft_over_mckyes_ali']:.2f} | "
                f"{1000 * r['far_field_m']:.1f} / {1000 * r['path_m']:.1f} = {100 * r['far_over_path']:.0f} % | "
                f"{dry:.3f} g/cm³" + (f" ({100 * (r['bin_over_specimen_density'] - 1):+.1f} %)" if specimen else "")
                + f" | {r['particles']} | {r['bin_wall_s'] / 60:.0f} + {r['wall_s'] / 60:.0f} |")
json.dump({"cases": result, "specimen_dry_density_g_cm3": specimen}, open(os.path.join(out, "bin-check.json"), "w"), indent=1)
table = ("| bin seed | draft, N | McKyes-Ali, N | ratio (aim 0.5-1.5) | far field / path (aim < 20 %) | "
         "bin dry density (vs the specimen, aim 2 %) | spheres | bin + pull, min |\n"
         "|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
open(os.path.join(out, "bin-check.md"), "w").write(table)
print(table)
PY
