#!/bin/sh
# The host's ceiling for a 2-rank speedup: the contact-cost deck run alone on one core,
# then as two independent serial runs at once (both cores busy, nothing shared but the
# machine's caches and memory bandwidth), then on 2 MPI ranks; per model the medians of
# REPEAT interleaved repeats. Two ranks cannot beat two serial runs at once, so
#   ceiling = 2 t_alone / t_both    (the speedup a perfectly split run could reach here)
#   speedup = t_alone / t_2ranks    (what contact_cost.sh reports as speedup_2ranks)
# and speedup / ceiling is what the split itself costs (halo, imbalance, waiting).
# Ends with one line per model: MODEL ceiling=C speedup=S efficiency=E
# usage: bench/core_ceiling.sh [build-dir]   (N=35 STEPS=2000 REPEAT=3 MODELS="clay spring hertz_sjkr")
set -eu
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../build}/liggghts-clay
N=${N:-35}; STEPS=${STEPS:-2000}; REPEAT=${REPEAT:-3}
# every setting checked before the first run
[ -x "$exe" ] || { echo "core_ceiling.sh: build-dir = ${1:-$here/../build}: no executable liggghts-clay in it" >&2; exit 2; }
for kv in "N=$N" "STEPS=$STEPS" "REPEAT=$REPEAT"; do
  case ${kv#*=} in ''|*[!0-9]*|0) echo "core_ceiling.sh: ${kv%%=*} = ${kv#*=}: a whole number >= 1 expected" >&2; exit 2;; esac
done
for model in ${MODELS:-clay spring hertz_sjkr}; do
  [ -f "$here/models/$model.liggghts" ] || {
    echo "core_ceiling.sh: MODELS: $model: no bench/models/$model.liggghts (there are: $(cd "$here/models" && ls | sed 's/.liggghts//' | tr '\n' ' '))" >&2; exit 2; }
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$here"
results=$(mktemp); both=$(mktemp)
loop_time() { awk '/^Loop time of/ {t=$4} END {print t}'; }
serial() { "$exe" -in contact_cost.liggghts -log none -var n "$N" -var steps "$STEPS" -var model "$1" | loop_time; }
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for r in $(seq "$REPEAT"); do
  for model in ${MODELS:-clay spring hertz_sjkr}; do
    echo "$model alone $(serial "$model")" >>"$results"
    serial "$model" >"$both.a" & serial "$model" >"$both.b" & wait
    echo "$model both $(cat "$both.a")" >>"$results"; echo "$model both $(cat "$both.b")" >>"$results"
    t=$(mpirun --allow-run-as-root -np 2 "$exe" -in contact_cost.liggghts -log none \
          -var n "$N" -var steps "$STEPS" -var model "$model" | loop_time)
    echo "$model ranks2 $t" >>"$results"
    echo "  run $r: $(grep "^$model " "$results" | tail -4 | tr '\n' ' ')" >&2
  done
done
/usr/bin/python3 - "$results" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
models = list(dict.fromkeys(r[0] for r in rows))
print(f"{'model':12s} {'alone s':>8s} {'both s':>8s} {'2 ranks s':>9s} {'ceiling':>8s} {'speedup':>8s} {'efficiency':>10s}")
lines = []
for m in models:
    t = {k: statistics.median(float(r[2]) for r in rows if r[0] == m and r[1] == k)
         for k in ("alone", "both", "ranks2")}
    ceiling, speedup = 2 * t["alone"] / t["both"], t["alone"] / t["ranks2"]
    print(f"{m:12s} {t['alone']:8.3f} {t['both']:8.3f} {t['ranks2']:9.3f} {ceiling:8.3f} {speedup:8.3f} {speedup / ceiling:10.3f}")
    lines.append(f"{m} ceiling={ceiling:.3f} speedup={speedup:.3f} efficiency={speedup / ceiling:.3f}")
print("\n".join(lines))
PY
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
rm -f "$results" "$both" "$both.a" "$both.b"
