#!/bin/bash
# Independent check of soilfe's embankment (site.topography) against sw4 (geodynamics/sw4, its
# curvilinear grid under a Cartesian topography file), built here from a snapshot of its
# repository (SW4_GIT names its git directory, e.g. the workplace's `fetch github:geodynamics/sw4`),
# following tools/bench/sw4_block/. Writes under WORK (default /tmp/sw4_embankment). One heavy
# job at a time (2 cores).
# usage: run.sh [build] [soilfe] [sw4] [compare]   (default: all)
#   RUNS="h0.5:0.5:0 h0.25:0.25:0 r125:0.125:4"  sw4 runs NAME:H:REFINE_ZMAX (gen_sw4.py)
#   SOILFE_RUNS="o4_e1 o5_e1 o4_e075"           soilfe run files in soilfe/
#   REF=r125                                     the sw4 run the others are compared with
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
SOILFE=${SOILFE:-$HERE/../../../build/soil/soilfe}
ROOT=${WORK:-/tmp/sw4_embankment}
mkdir -p "$ROOT/soilfe" "$ROOT/sw4runs"
cp "$HERE"/*.py "$ROOT/" && cp "$HERE"/soilfe/*.json "$ROOT/soilfe/"
cd "$ROOT"
RUNS=${RUNS:-"h0.5:0.5:0 h0.25:0.25:0 r125:0.125:4"}
SOILFE_RUNS=${SOILFE_RUNS:-"o4_e1 o5_e1 o4_e075"}
REF=${REF:-r125}
NP=${NP:-2}
steps="${*:-build soilfe sw4 compare}"
if [[ $steps == *build* ]] && [ ! -x build-sw4/sw4 ]; then
  G=${SW4_GIT:-/work/.mirror/geodynamics+sw4/repo}
  mkdir -p sw4 build-sw4
  git --git-dir=$G archive HEAD src CMakeLists.txt configs wave.txt > /tmp/sw4src.$$.tar || true
  tar -x -C sw4 -f /tmp/sw4src.$$.tar; rm -f /tmp/sw4src.$$.tar
  (cd build-sw4 && cmake ../sw4 -DCMAKE_BUILD_TYPE=Release > cmake.log && make -j2 > make.log)
  [ -x build-sw4/sw4 ] || ln -sf bin/sw4 build-sw4/sw4 2>/dev/null || true
fi
SW4=$(ls $ROOT/build-sw4/bin/sw4 2>/dev/null || ls $ROOT/build-sw4/sw4)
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
    IFS=: read n H RZ <<< "$R"
    /usr/bin/python3 ../gen_sw4.py $n $H $RZ
    rm -rf $n; mkdir -p $n
    /usr/bin/time -f "$n %e s %M kB" -a -o times.txt mpirun --allow-run-as-root --oversubscribe -np $NP $SW4 $n.in > $n.log 2>&1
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
