#!/bin/sh
# The paper's study at the paper's scale (docs/results/full-scale/README.md): the seven cases
# and the spread cases (chisel and knife in two more hard-dry bins), 650 x 400 x 300 mm bins, 500 mm of travel at 2 m/min, density
# scaling 9, on RANKS ranks a case, one case after another, through the resumable runner.
# A case took 0.4-3.3 hours and a bin 23-76 minutes on 2 cores, so the study spans many working
# sessions, and a machine that starts anew has lost OUT: this script picks it up from
# whatever is left.
#   scripts/fullscale-study.sh OUT [PUBLISHED]
#   OUT        the output folder (outside build/ and out of git); bins, cases, checkpoints
#   PUBLISHED  the study's published folder (default docs/results/full-scale)
# - every case finished in PUBLISHED and missing in OUT is restored (tillage_runner.py
#   --restore), the targeted experiments' too: nothing finished is pulled again;
# - a case under way in OUT goes on first from its last checkpoint; then the cases are
#   pulled bin by bin, the bin with the most cases first (a bin is built once, its cases
#   follow it);
# - after every case that finishes, OUT is published to PUBLISHED again (report, plots,
#   summaries, forces CSV, one ParaView picture per case): commit PUBLISHED then, and a
#   machine lost later loses only the case under way.
# Pause: touch OUT/STOP (the case under way stops after its segment; nothing is lost), run
# the script again to go on. EXE: the liggghts-clay to run (default build/liggghts-clay).
# COMPARE_WITH: an earlier study's folder, which the report sets beside this one (the
# runner's --compare-with), e.g. the published folder of the study before a change of the soil.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 1 ] || { echo "usage: scripts/fullscale-study.sh OUT [PUBLISHED]" >&2; exit 2; }
compare=""
if [ -n "${COMPARE_WITH:-}" ]; then
  [ -d "$COMPARE_WITH" ] || { echo "fullscale-study.sh: COMPARE_WITH = $COMPARE_WITH: no such folder" >&2; exit 2; }
  compare="--compare-with $(cd "$COMPARE_WITH" && pwd)"
fi
mkdir -p "$1"
out=$(cd "$1" && pwd)
published=$(cd "${2:-$here/docs/results/full-scale}" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
runner="/usr/bin/python3 $here/postprocess/tillage_runner.py --out $out --exe ${EXE:-$here/build/liggghts-clay}"
study="--scale 1 --travel 0.5 --mass-scale 9 --np-per-case ${RANKS:-2} --jobs 1 --dx-checkpoint 0.025
  --pull-var px=1 --pull-var py=2"
# the targeted experiments (half scale, one rank each): taken back only; one not published
# gets its bin built and is left for `tillage_runner.py --experiments all` to pull
$runner --experiments all --mass-scale 9 --np-per-case 1 --restore "$published" --bins-only
# the study's cases (the runner's own matrix and spread cases): one under way first, then by bin
cases=$(PYTHONPATH=$here/postprocess /usr/bin/python3 - "$out" <<'PY'
import argparse, sys
from clay_workflow.study.runner import parse_cases, study_order
print(" ".join(f"{t}:{s}:{n}" for t, s, n in study_order(argparse.Namespace(out=sys.argv[1], seed=0), parse_cases("all"))))
PY
)
for c in $cases; do
  echo "=== $c $(date -u +%FT%TZ) load $(cut -d' ' -f1-3 /proc/loadavg)"
  rc=0
  # shellcheck disable=SC2086
  $runner $study --cases "$c" --restore "$published" --pictures --no-report || rc=$?
  # a finished case is published at once (status 3: paused by OUT/STOP before its end)
  # shellcheck disable=SC2086
  if [ "$rc" -eq 0 ]; then $runner --scale 1 --publish "$published" $compare; fi
  if [ -e "$out/STOP" ]; then
    if [ "$rc" -eq 0 ]; then where="after $c (finished)"; else where="in $c, before its next segment"; fi
    echo "=== paused $where: remove $out/STOP and run again"; exit 0
  fi
  [ "$rc" -eq 0 ] || exit "$rc"
done
$runner --scale 1 --status
echo "=== study done $(date -u +%FT%TZ): commit $published"
