#!/bin/sh
# One soil state calibrated in shear, end to end (docs/calibration.md, calibrating in shear):
# the calibration on the unconfined and the triaxial test (postprocess/calibrate_joint.py),
# the shear box on its fragment without refitting, for hard-dry the bin check at half scale
# (scripts/bin-check.sh), then the summary into docs/results/calibration-shear/ and the
# fragment into input/soils/calibrated-in-shear/. Every step is resumable: run it again after
# an interruption.
#   scripts/calibrate-in-shear.sh STATE OUT      (STATE: hard-dry, friable, hardpan-upper, soft-wet)
# The search starts from the state's unconfined-only fit (input/soils/calibrated/STATE) scaled
# as hard-dry's was: k3 0.441 times it, in 0.84 to 1.6 times the start, the bond shear ratio
# 0.8 in 0.6 to 1.0 (the defaults below). K3_START (an absolute k3, -) replaces that start, for
# a state without an unconfined-only fit (soft-wet); K3_RANGE (default 0.84:1.6) is the range
# as factors of the start. BUDGET (default 5) candidates, REPEATS (default 1) more packings of the
# best. OPTIONS: the fixed law options (default input/soils/options/shear-calibration.liggghts);
# K3_FACTOR (default 0.441): the start's k3 over the unconfined-only fit's; RS_START (default
# 0.8) and RS_RANGE (default 0.6:1.0): the bond shear ratio's start and range; EXE (default
# build/liggghts-clay): the executable every run uses; DRAINAGE (default drained; undrained:
# the triaxial tests at constant volume, c and phi of the total stresses, docs/triaxial.md);
# DENSITY_IN (default mould; core: the specimen's core pressed to the state's density,
# docs/calibration.md); EXTRA_PARAMS (space-separated NAME=LO:HI[:log], more free parameters,
# e.g. "clayBondTensileStrength=2e5:2e6:log") and EXTRA_STARTS (NAME=VALUE ...) their starts;
# PHI_WEIGHT (default 0): the weight of the friction angle's term. PARAMS (NAME=LO:HI[:log] ...)
# replaces the default free parameters (k3 and the bond shear ratio, with their K3_* and RS_*
# settings) by its own, STARTS (NAME=VALUE ...) their starts; EXTRA_PARAMS adds to either. A
# NAME is a peratomtypepair parameter of model clay or of the state's fragment (coefficientFriction:
# the soil pairs' mu, the tool's kept).
# PACKING_POROSITY (default: the state fragment's, 0.40): the porosity the spheres' density
# assumes (clay-soil --packing-porosity, docs/soil-properties.md), so that a preparation that
# packs looser keeps the state's bulk density, a number or a specimen's packing.txt (the
# porosity its press reached); COMPACTION_STRESS (Pa, default: none, the
# specimen pressed to the state's density): a preparation pressed to this stress instead, carried
# by the calibrated fragment to the box and the bin; PACKINGS (default 1): packings every
# candidate is tested on (calibrate_joint.py --packings), side by side; PEAK_WINDOW (default 0,
# the raw curve): the window of axial strain the triaxial peaks are read over (calibrate_joint.py
# --peak-window, docs/triaxial.md). About 10 core-minutes a packing (its preparation and four
# tests of the loose preparation: five packings a candidate take 25-30 min on 2 cores), 20 min
# for the box, 35 for the bin check, on 2 cores.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
[ $# -eq 2 ] || { echo "usage: scripts/calibrate-in-shear.sh STATE OUT" >&2; exit 2; }
state=$1
soil=$here/input/soils/$state.liggghts
ucs_fit=$here/input/soils/calibrated/$state.liggghts
[ -f "$soil" ] || { echo "calibrate-in-shear.sh: STATE = $state: no $soil" >&2; exit 2; }
py=/usr/bin/python3
exe=${EXE:-$here/build/liggghts-clay}
[ -x "$exe" ] || { echo "calibrate-in-shear.sh: EXE = $exe: no such executable (build first: scripts/build.sh)" >&2; exit 2; }
# a plain positive number (no sign, optional exponent)
positive() { awk -v x="$1" 'BEGIN {exit !(x ~ /^[0-9]*[.]?[0-9]+([eE][-+]?[0-9]+)?$/ && x + 0 > 0)}'; }
if [ -n "${PARAMS:-}" ]; then
  for v in K3_START K3_FACTOR K3_RANGE RS_START RS_RANGE; do
    eval "val=\${$v:-}"
    [ -z "$val" ] || { echo "calibrate-in-shear.sh: $v = $val: not used with PARAMS (which replaces k3 and the bond shear ratio as free parameters)" >&2; exit 2; }
  done
  k3=1; factor=1  # (no k3 start is read: the default range below is not used)
elif [ -n "${K3_START:-}" ]; then
  # the start as given, used as it is
  positive "$K3_START" ||
    { echo "calibrate-in-shear.sh: K3_START = $K3_START: k3 (-) must be a number > 0" >&2; exit 2; }
  k3=$K3_START; factor=1
else
  [ -f "$ucs_fit" ] || { echo "calibrate-in-shear.sh: STATE = $state: no $ucs_fit (no unconfined-only fit: give K3_START)" >&2; exit 2; }
  # the soil-soil k3 of the unconfined-only fit: the first row after 'fix cal_clayCohesionK3'
  k3=$(awk '/^fix cal_clayCohesionK3/ {getline; print $1; exit}' "$ucs_fit")
  [ -n "$k3" ] || { echo "calibrate-in-shear.sh: STATE = $state: $ucs_fit has no fitted clayCohesionK3 (give K3_START)" >&2; exit 2; }
  factor=${K3_FACTOR:-0.441}
  positive "$factor" ||
    { echo "calibrate-in-shear.sh: K3_FACTOR = $factor: the start's k3 over the unconfined-only fit's (-) must be a number > 0" >&2; exit 2; }
fi
k3range=${K3_RANGE:-0.84:1.6}
lo=${k3range%%:*}; hi=${k3range#*:}
{ positive "$lo" && positive "$hi" && awk -v a="$lo" -v b="$hi" 'BEGIN {exit !(a + 0 < b + 0 && a + 0 <= 1 && b + 0 >= 1)}'; } ||
  { echo "calibrate-in-shear.sh: K3_RANGE = $k3range: LOW:HIGH factors of the start with 0 < LOW <= 1 <= HIGH, LOW < HIGH" >&2; exit 2; }
drainage=${DRAINAGE:-drained}
case $drainage in drained|undrained) ;;
  *) echo "calibrate-in-shear.sh: DRAINAGE = $drainage: the triaxial tests' drainage must be drained or undrained" >&2; exit 2;;
esac
density_in=${DENSITY_IN:-mould}
case $density_in in mould|core) ;;
  *) echo "calibrate-in-shear.sh: DENSITY_IN = $density_in: where the preparation measures its density must be mould or core" >&2; exit 2;;
esac
peak_window=${PEAK_WINDOW:-0}
awk -v x="$peak_window" 'BEGIN {exit !((x ~ /^[0-9]*[.]?[0-9]+([eE][-+]?[0-9]+)?$/ || x == "0") && x + 0 <= 0.03)}' ||
  { echo "calibrate-in-shear.sh: PEAK_WINDOW = $peak_window: the window of axial strain the peaks are read over (-) must be in [0, 0.03]" >&2; exit 2; }
phi_weight=${PHI_WEIGHT:-0}
awk -v x="$phi_weight" 'BEGIN {exit !(x ~ /^[0-9]*[.]?[0-9]+([eE][-+]?[0-9]+)?$/ || x == "0")}' ||
  { echo "calibrate-in-shear.sh: PHI_WEIGHT = $phi_weight: the friction angle's weight (-) must be a number >= 0" >&2; exit 2; }
# the free parameters a search may move: model clay's peratomtypepair table
# (read by the calibration's own parser of the law's table: one reader of src/law/clay_parameters.h)
pair_names=$(PYTHONPATH=$here/postprocess $py -c \
  "from clay_workflow.lab.joint_calibration import clay_pair_parameters; print('\n'.join(sorted(clay_pair_parameters())))")
# and the state fragment's own peratomtypepair properties (coefficientFriction: the soil's mu)
soil_pair_names=$(awk '$1 == "fix" && $4 == "property/global" && $6 == "peratomtypepair" {print $5}' "$soil")
number='[0-9]*[.]?[0-9]+([eE][-+]?[0-9]+)?'
extra=""; extra_names=""
for p in ${PARAMS:-} ${EXTRA_PARAMS:-}; do
  name=${p%%=*}
  { echo "$p" | grep -Eq "^[A-Za-z0-9]+=$number:$number(:log)?\$" &&
    { echo "$pair_names" | grep -qx "$name" || echo "$soil_pair_names" | grep -qx "$name"; }; } ||
    { echo "calibrate-in-shear.sh: PARAMS or EXTRA_PARAMS: $p: must be NAME=LO:HI[:log] with NAME a peratomtypepair parameter of model clay (docs/reference/model_clay.md) or of the state's fragment (e.g. coefficientFriction)" >&2; exit 2; }
  extra="$extra --param $p"; extra_names="$extra_names $name"
done
for p in ${STARTS:-} ${EXTRA_STARTS:-}; do
  name=${p%%=*}
  { echo "$p" | grep -Eq "^[A-Za-z0-9]+=$number\$" && echo "$extra_names" | tr ' ' '\n' | grep -qx "$name"; } ||
    { echo "calibrate-in-shear.sh: STARTS or EXTRA_STARTS: $p: must be NAME=VALUE with NAME one of PARAMS and EXTRA_PARAMS ($extra_names )" >&2; exit 2; }
  extra="$extra --start $p"
done
porosity=${PACKING_POROSITY:-}
if [ -f "$porosity" ]; then  # a specimen's packing.txt: the porosity its press reached
  porosity=$(awk '{for (i = 1; i < NF; i++) if ($i == "porosity") {print $(i + 1); exit}}' "$porosity")
  [ -n "$porosity" ] || { echo "calibrate-in-shear.sh: PACKING_POROSITY = $PACKING_POROSITY: the file names no porosity (a specimen's packing.txt does)" >&2; exit 2; }
fi
if [ -n "$porosity" ]; then
  awk -v x="$porosity" 'BEGIN {exit !(x ~ /^[0-9]*[.]?[0-9]+$/ && x + 0 >= 0.2 && x + 0 <= 0.6)}' ||
    { echo "calibrate-in-shear.sh: PACKING_POROSITY = $PACKING_POROSITY: the packing's porosity (-) must be in [0.2, 0.6], it is $porosity" >&2; exit 2; }
  clay_soil=$(dirname "$exe")/clay-soil
  [ -x "$clay_soil" ] || { echo "calibrate-in-shear.sh: PACKING_POROSITY = $PACKING_POROSITY: needs clay-soil beside EXE ($clay_soil: none)" >&2; exit 2; }
  command=$(sed -n 's/^# model clay parameters for .*, written by: clay-soil //p' "$soil")
  [ -n "$command" ] || { echo "calibrate-in-shear.sh: PACKING_POROSITY = $PACKING_POROSITY: $soil names no clay-soil command" >&2; exit 2; }
fi
stress=${COMPACTION_STRESS:-}
if [ -n "$stress" ]; then
  positive "$stress" ||
    { echo "calibrate-in-shear.sh: COMPACTION_STRESS = $stress: the preparation's stress (Pa) must be a number > 0" >&2; exit 2; }
  extra="$extra --compaction-stress $stress"
fi
options=${OPTIONS:-$here/input/soils/options/shear-calibration.liggghts}
[ -f "$options" ] || { echo "calibrate-in-shear.sh: OPTIONS = $options: no such file" >&2; exit 2; }
range=$(awk -v k="$k3" -v f="$factor" -v lo="$lo" -v hi="$hi" 'BEGIN {s = f * k; printf "%.4g %.4g:%.4g", s, lo * s, hi * s}')
start=${range%% *}; bounds=${range#* }
# the default free parameters, unless PARAMS names its own
[ -n "${PARAMS:-}" ] || extra="--param clayBondShearRatio=${RS_RANGE:-0.6:1.0} --param clayCohesionK3=$bounds:log
  --start clayBondShearRatio=${RS_START:-0.8} --start clayCohesionK3=$start $extra"
# the calibration's own arguments, with the state's fragment as given (its porosity does not
# change what is checked); a bad one stops here, before any folder is made
joint() {
  # SOIL RUN_DIR [more options: --check]
  joint_soil=$1; joint_dir=$2; shift 2
  # shellcheck disable=SC2086 # $extra: the free parameters' words
  $py "$here/postprocess/calibrate_joint.py" --soil "$joint_soil" --options "$options" --phi-weight "$phi_weight" \
    --radius 0.00425 --mass-scale 9 --budget "${BUDGET:-5}" --repeats "${REPEATS:-1}" --packings "${PACKINGS:-1}" --jobs 2 \
    --drainage "$drainage" --density-in "$density_in" --peak-window "$peak_window" $extra --exe "$exe" --run-dir "$joint_dir" "$@"
}
joint "$soil" "$2/joint" --check || exit 2
# every input checked: now the output folder
mkdir -p "$2"
out=$(cd "$2" && pwd)
if [ -n "$porosity" ]; then
  # the state's fragment written again by its own clay-soil command, with the spheres' density
  # for the packing's porosity
  # shellcheck disable=SC2086 # the command's own words
  "$clay_soil" $command --packing-porosity "$porosity" --liggghts "$out/$state.liggghts" > /dev/null
  soil=$out/$state.liggghts
fi
joint "$soil" "$out/joint"
$py "$here/postprocess/shear_box.py" --soil "$out/joint/calibrated.liggghts" --radius 0.00425 \
  --sigma 50e3 100e3 200e3 --shear-end 0.15 --jobs 1 --exe "$exe" --out "$out/box"
bin=-
if [ "$state" = hard-dry ]; then
  # the best candidate's folder (best.json), whose specimen the bin is compared with
  best=$($py -c "import json, sys; print(json.load(open(sys.argv[1]))['folder'])" "$out/joint/best.json")
  SPECIMEN_PACKING=$out/joint/$best/specimen/packing.txt EXE=$exe \
    sh "$here/scripts/bin-check.sh" "$out/bin" "$out/joint/calibrated.liggghts"
  bin=$out/bin
  cp "$out/bin/bin-check.md" "$here/docs/results/calibration-shear/"
fi
$py "$here/scripts/shear-calibration-summary.py" "$state" "$out/joint" "$out/box" "$bin" \
  "$here/docs/results/calibration-shear" "$here/input/soils/calibrated-in-shear"
