#!/bin/bash
# Independent check of soilfe's embankment (site.topography) against sw4 (geodynamics/sw4, its
# curvilinear grid under a Cartesian topography file), built here from a snapshot of its
# repository (SW4_GIT names its git directory, e.g. the workplace's `fetch github:geodynamics/sw4`),
# following tools/bench/sw4_block/. Writes under WORK (default /tmp/sw4_embankment). One heavy
# job at a time (2 cores).
# usage: run.sh [build] [soilfe] [sw4] [compare]   (default: all)
#   RUNS="..."   sw4 runs NAME:H:REFINE_ZMAX:MARGIN:SG_WIDTH (gen_sw4.py; see the default below)
#   SOILFE_RUNS="o4_e1 o5_e1"                   soilfe run files in soilfe/ (o4_e075 also there, ~30 min)
#   REF=s0.25                                    the sw4 run the others are compared with
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
SOILFE=${SOILFE:-$HERE/../../../build/soil/soilfe}
ROOT=${WORK:-/tmp/sw4_embankment}
. "$HERE/../sw4_common/build_sw4.sh"
sw4_workspace "$HERE" "$ROOT"
RUNS=${RUNS:-"h0.5:0.5:0:15:10 s0.5:0.5:0:8:8 s13:1/3:0:8:8 s0.25:0.25:0:8:8"}
SOILFE_RUNS=${SOILFE_RUNS:-"o4_e1 o5_e1"}
REF=${REF:-s0.25}
NP=${NP:-2}
steps="${*:-build soilfe sw4 compare}"
[[ $steps != *build* ]] || build_sw4
find_sw4
if [[ $steps == *soilfe* ]]; then
  cd $ROOT/soilfe
  for f in $SOILFE_RUNS; do
    /usr/bin/time -f "$f %e s %M kB" -a -o times.txt $SOILFE $f.json --quiet --out out_$f > out_$f.log 2>&1
  done
  cd $ROOT
fi
if [[ $steps == *sw4* ]]; then
  cd $ROOT/sw4runs
  for R in $RUNS; do
    IFS=: read n H RZ D L <<< "$R"
    /usr/bin/python3 ../gen_sw4.py $n $H $RZ $D $L
    rm -rf $n; mkdir -p $n
    /usr/bin/time -f "$n %e s %M kB" -a -o times.txt mpirun --allow-run-as-root --oversubscribe -np $NP -x OMP_NUM_THREADS=1 $SW4 $n.in > $n.log 2>&1
  done
  cd $ROOT
fi
if [[ $steps == *compare* ]]; then
  cd $ROOT/sw4runs
  : > ../results.jsonl
  for o in $SOILFE_RUNS; do
    for R in $RUNS; do
      n=${R%%:*}
      [ -d ../soilfe/out_$o ] && [ -d $n ] && /usr/bin/python3 ../compare.py ../soilfe/out_$o $n "${o}_vs_$n" >> ../results.jsonl
    done
  done
  # sw4's self-convergence: each run against the reference
  for R in $RUNS; do
    n=${R%%:*}
    [ $n != $REF ] && [ -d $n ] && [ -d $REF ] && /usr/bin/python3 ../compare.py $n $REF "${n}_vs_$REF" >> ../results.jsonl
  done
  # soilfe's: each run against the first
  set -- $SOILFE_RUNS; first=$1; shift
  for o in "$@"; do
    [ -d ../soilfe/out_$o ] && /usr/bin/python3 ../compare.py ../soilfe/out_$o ../soilfe/out_$first "${o}_vs_$first" >> ../results.jsonl
  done
  cd $ROOT; /usr/bin/python3 table.py results.jsonl
fi
