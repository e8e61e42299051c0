#!/bin/sh
# Contact-cost benchmark: the same settled bed of about 40,000
# spheres timed with model clay (cohesion and plasticity active), LIGGGHTS'
# hertz + history + sjkr, and hooke/stiffness as a bare spring, on 1 and 2
# MPI ranks (model clay on the plug-in's own contact loop, and as clay_generic on
# LIGGGHTS' generic loop); each number the median of REPEAT runs. Ends with one line
#   clay/hertz_sjkr=R1 clay/spring=R2 speedup_2ranks=S generic/own=G
# usage: bench/contact_cost.sh [build-dir]   (N=35 STEPS=2000 REPEAT=5 MODELS=... to change)
#   BEFORE=other-build-dir adds "clay_before": model clay of another build
#   (an earlier commit), interleaved with the rest, for before/after records.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../build}/liggghts-clay
N=${N:-35}; STEPS=${STEPS:-2000}; REPEAT=${REPEAT:-5}
# every setting checked before the first run
[ -x "$exe" ] || { echo "contact_cost.sh: build-dir = ${1:-$here/../build}: no executable liggghts-clay in it" >&2; exit 2; }
[ -z "${BEFORE:-}" ] || [ -x "$BEFORE/liggghts-clay" ] || { echo "contact_cost.sh: BEFORE = $BEFORE: no executable liggghts-clay in it" >&2; exit 2; }
for kv in "N=$N" "STEPS=$STEPS" "REPEAT=$REPEAT"; do
  case ${kv#*=} in ''|*[!0-9]*|0) echo "contact_cost.sh: ${kv%%=*} = ${kv#*=}: a whole number >= 1 expected" >&2; exit 2;; esac
done
for model in ${MODELS:-clay clay_generic clay_nohistory hertz_sjkr spring}; do
  [ -f "$here/models/$model.liggghts" ] || {
    echo "contact_cost.sh: MODELS: $model: no bench/models/$model.liggghts (there are: $(cd "$here/models" && ls | sed 's/.liggghts//' | tr '\n' ' '))" >&2; exit 2; }
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$here"
results=$(mktemp)
# interleaved (repeat, model, ranks) so that drifts of the machine hit all models alike
for r in $(seq "$REPEAT"); do
  for model in ${MODELS:-clay clay_generic clay_nohistory hertz_sjkr spring} ${BEFORE:+clay_before}; do
    for np in 1 2; do
      e=$exe; m=$model
      if [ "$model" = clay_before ]; then e=$BEFORE/liggghts-clay; m=clay; fi
      t=$(mpirun --allow-run-as-root -np "$np" "$e" -in contact_cost.liggghts -log none \
            -var n "$N" -var steps "$STEPS" -var model "$m" |
          awk '/^Loop time of/ {t=$4} END {print t}')
      echo "$model $np $t" >>"$results"
      echo "  $model, $np rank(s), run $r: $t s" >&2
    done
  done
done
/usr/bin/python3 - "$results" "$N" "$STEPS" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
n, steps = int(sys.argv[2]), int(sys.argv[3])
atoms = n ** 3
med = {}
for m, np in {(r[0], r[1]) for r in rows}:
    med[m, np] = statistics.median(float(r[2]) for r in rows if r[0] == m and r[1] == np)
print(f"{atoms} spheres, {steps} steps, median of the runs")
print(f"{'model':16s} {'ranks':>5s} {'time s':>8s} {'Mparticle-steps/s':>18s}")
for (m, np), t in sorted(med.items()):
    print(f"{m:16s} {np:>5s} {t:8.3f} {atoms * steps / t / 1e6:18.2f}")
r1 = med["clay", "1"] / med["hertz_sjkr", "1"]
r2 = med["clay", "1"] / med["spring", "1"]
s = med["clay", "1"] / med["clay", "2"]
g = f" generic/own={med['clay_generic', '1'] / med['clay', '1']:.3f}" if ("clay_generic", "1") in med else ""
print(f"clay/hertz_sjkr={r1:.3f} clay/spring={r2:.3f} speedup_2ranks={s:.3f}{g}")
PY
rm -f "$results"
