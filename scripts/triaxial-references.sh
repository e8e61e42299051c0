#!/bin/sh
# The triaxial test checked on packings whose answer is known (docs/triaxial.md, validation):
# the hard-dry soil's spheres, stiffness and preparation without cohesion (c must come out
# about 0) and, in addition, without friction (phi must fall in the range published for
# frictionless sphere packs, about 5-7 degrees), each at sigma3 = 25, 50, 100 and 200 kPa;
# then the table docs/results/lab-validation/ commits. Resumable (postprocess/triaxial.py).
#   scripts/triaxial-references.sh OUT [RADIUS_M]     (JOBS=2, MASS_SCALE=9, STRAIN_END=0.12)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: triaxial-references.sh OUT [RADIUS_M]}
radius=${2:-0.004}
# the frictionless packing is prepared as the cohesionless one and made frictionless for the test
for ref in cohesionless frictionless; do
  test_params=""
  [ "$ref" = frictionless ] && test_params="--test-params $here/input/soils/reference/frictionless.liggghts"
  # shellcheck disable=SC2086
  /usr/bin/python3 "$here/postprocess/triaxial.py" --soil "$here/input/soils/hard-dry.liggghts" \
    --params "$here/input/soils/reference/cohesionless.liggghts" $test_params --radius "$radius" \
    --sigma3 25e3 50e3 100e3 200e3 --mass-scale "${MASS_SCALE:-9}" --strain-end "${STRAIN_END:-0.12}" \
    --jobs "${JOBS:-2}" --out "$out/$ref"
done
PYTHONPATH="$here/postprocess" /usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
rows = ["| packing | c, kPa | φ, ° | R² | tests failed | σ3 held (mean deviation) | expected |", "|---|---|---|---|---|---|---|"]
expect = {"cohesionless": "c within 5 kPa of 0", "frictionless": "c about 0, φ about 5-7° (Peyneau & Roux 2008)"}
for ref in ("cohesionless", "frictionless"):
    s = json.load(open(os.path.join(out, ref, "summary.json")))
    f = s["fit"]
    hold = max(r["sigma3_deviation"] for r in s["runs"])
    rows.append(f"| {ref} | {f['c_kPa']:.1f} ± {f['c_se_kPa']:.1f} | {f['phi_deg']:.2f} ± {f['phi_se_deg']:.2f} | "
                f"{f['r2']:.4f} | {sum(r['failed'] for r in s['runs'])} of {len(s['runs'])} | "
                f"{100 * hold:.1f} % | {expect[ref]} |")
table = "\n".join(rows) + "\n"
open(os.path.join(out, "validation.md"), "w").write(table)
print(table)
PY
