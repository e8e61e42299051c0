#!/bin/sh
# Which of the law's shear options the soil needs (docs/contact-model.md, shear options):
# the triaxial test (unconfined and at the paper's 50, 70, 100 kPa) on one soil fragment with
# the paper's law and with each option set of input/soils/options/, the same preparation and
# k3; then the table OUT/options.md, to be committed with the results: the unconfined peak, c and phi
# against Table 2's, and whether 2 c tan(45 + phi/2) is the unconfined peak. Resumable.
#   scripts/shear-options.sh OUT [SOIL] [RADIUS_M]   (JOBS=2, MASS_SCALE=9, STRAIN_END=0.1,
#                                                     OPTIONS="paper friction-on-net bond-shear")
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: shear-options.sh OUT [SOIL] [RADIUS_M]}
soil=${2:-$here/input/soils/calibrated/hard-dry.liggghts}
radius=${3:-0.00425}
options=${OPTIONS:-paper friction-on-net bond-shear}
for opt in $options; do
  params=""
  [ "$opt" = paper ] || params="--params $here/input/soils/options/$opt.liggghts"
  # shellcheck disable=SC2086
  /usr/bin/python3 "$here/postprocess/triaxial.py" --soil "$soil" $params --radius "$radius" \
    --sigma3 0 50e3 70e3 100e3 --mass-scale "${MASS_SCALE:-9}" --strain-end "${STRAIN_END:-0.1}" \
    --jobs "${JOBS:-2}" --out "$out/$opt"
done
PYTHONPATH="$here/postprocess" /usr/bin/python3 - "$out" "$options" <<'PY'
import json, os, sys
out, options = sys.argv[1], sys.argv[2].split()
rows = ["| law | unconfined peak, kPa | c, kPa | φ, ° | 2c tan(45+φ/2) / unconfined peak | E50 unconfined, MPa | specimens that peaked by 10 % strain |",
        "|---|---|---|---|---|---|---|"]
for opt in options:
    s = json.load(open(os.path.join(out, opt, "summary.json")))
    f = s["fit"]
    e50 = next(r["e50_kPa"] for r in s["runs"] if r["sigma3_target_kPa"] == 0) / 1000
    rows.append(f"| {opt} | {s['ucs_peak_kPa']:.0f} | {f['c_kPa']:.0f} ± {f['c_se_kPa']:.0f} | "
                f"{f['phi_deg']:.1f} ± {f['phi_se_deg']:.1f} | {s['mohr_coulomb_over_ucs']:.2f} | {e50:.1f} | "
                f"{sum(r['failed'] for r in s['runs'])} of {len(s['runs'])} |")
rows.append(f"| Table 2 (the state) | {2 * s['c_target_kPa'] * __import__('math').tan(__import__('math').radians(45 + s['phi_target_deg'] / 2)):.0f} | "
            f"{s['c_target_kPa']:.0f} | {s['phi_target_deg']:.1f} | 1 | | |")
table = "\n".join(rows) + "\n"
open(os.path.join(out, "options.md"), "w").write(table)
print(table)
PY
