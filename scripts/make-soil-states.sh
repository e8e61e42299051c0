#!/bin/sh
# Writes the named soil states of input/soils/ with clay-soil.
#   scripts/make-soil-states.sh [--check] [path/to/clay-soil]
# --check: regenerate into a temporary folder and fail if a committed file differs.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
clay_soil=${1:-$here/build/clay-soil}
out=$here/input/soils
[ $check -eq 1 ] && out=$(mktemp -d)
mkdir -p "$out"
# name               dry density g/cm3, water %   (paper section 2.2)
"$clay_soil" --name soft-wet --density 1.1 --water 30 --liggghts "$out/soft-wet.liggghts" >/dev/null
"$clay_soil" --name friable  --density 1.2 --water 18 --liggghts "$out/friable.liggghts" >/dev/null
"$clay_soil" --name hard-dry --density 1.4 --water 10 --liggghts "$out/hard-dry.liggghts" >/dev/null
# hardpan: loose, soft upper layer (1.1 g/cm3, 18 %) over a hard-dry pan
# (1.4 g/cm3, 10 %) from 0.15 m depth to the bottom of the 0.3 m bin
"$clay_soil" --name hardpan --density 1.1 --water 18 \
  --pan-density 1.4 --pan-water 10 --pan-top 0.15 --liggghts "$out/hardpan.liggghts" >/dev/null
# the hardpan's upper layer on its own, for its calibration (its lower layer is hard-dry)
"$clay_soil" --name hardpan-upper --density 1.1 --water 18 --liggghts "$out/hardpan-upper.liggghts" >/dev/null
if [ $check -eq 1 ]; then
  status=0
  for f in soft-wet friable hard-dry hardpan hardpan-upper; do
    if ! diff -u "$here/input/soils/$f.liggghts" "$out/$f.liggghts"; then
      echo "input/soils/$f.liggghts is not what clay-soil writes now: run scripts/make-soil-states.sh" >&2
      status=1
    fi
  done
  rm -rf "$out"
  exit $status
fi
echo "wrote $out/{soft-wet,friable,hard-dry,hardpan,hardpan-upper}.liggghts"
