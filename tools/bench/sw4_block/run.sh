#!/bin/bash
# Independent check of soilfe's "block" feature against sw4 (geodynamics/sw4, built here from a
# snapshot of its repository: SW4_GIT names its git directory, e.g. the workplace's `fetch
# github:geodynamics/sw4`), by a helper on 2026-12-20; results in docs/validation.md. Writes
# under WORK (default /tmp/sw4_block). One heavy job at a time.
# usage: run.sh [build] [soilfe] [sw4 H_LIST] [compare]   (default: all; HS="1/3 1")
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
SOILFE=${SOILFE:-$HERE/../../../build/soil/soilfe}
ROOT=${WORK:-/tmp/sw4_block}
. "$HERE/../sw4_common/build_sw4.sh"
sw4_workspace "$HERE" "$ROOT"
HS=${HS:-"1/3 1"}
NP=${NP:-2}
steps="${*:-build soilfe sw4 compare}"
tag() { echo "$1" | tr -d '/' | sed 's/^/h/'; }   # 1/3 -> h13
[[ $steps != *build* ]] || build_sw4
find_sw4
if [[ $steps == *soilfe* ]]; then
  cd $ROOT/soilfe
  # *_dummy: the block with the half-space's own material and the block run's step: the block
  # run's mesh without the block, so block - dummy is the block's effect without a mesh change
  for f in o4_homog o4_block o5_homog o5_block o4_dummy o5_dummy o4n8_homog o4n8_block o4n8_dummy ${SOILFE_EXTRA:-}; do
    /usr/bin/time -f "$f %e s" -a -o times.txt $SOILFE $f.json --quiet --out out_$f > out_$f.log 2>&1
  done
  cd $ROOT
fi
if [[ $steps == *sw4* ]]; then
  cd $ROOT/sw4runs
  for H in $HS; do
    for b in 0 1; do
      n=$(tag $H)_$([ $b = 1 ] && echo block || echo homog)
      /usr/bin/python3 ../gen_sw4.py $n $H $b
      rm -rf $n; mkdir -p $n
      /usr/bin/time -f "$n %e s" -a -o times.txt mpirun --allow-run-as-root --oversubscribe -np $NP $SW4 $n.in > $n.log 2>&1
    done
  done
  cd $ROOT
fi
if [[ $steps == *compare* ]]; then
  cd $ROOT/sw4runs
  : > ../results.jsonl
  for H in $HS; do
    for o in o4 o5 o4n8 ${SOILFE_EXTRA_CMP:-}; do
      for c in homog block; do
        n=$(tag $H)_$c
        [ -d ../soilfe/out_${o}_$c ] && [ -f $n.json ] && \
          /usr/bin/python3 ../compare.py ../soilfe/out_${o}_$c $n "${o}_${c}_$(tag $H)" >> ../results.jsonl
      done
    done
  done
  : > ../scatter.jsonl
  for H in $HS; do for o in o4 o5 o4n8; do for ref in homog dummy; do
    [ -d ../soilfe/out_${o}_$ref ] && /usr/bin/python3 ../scatter.py ../soilfe/out_${o}_block ../soilfe/out_${o}_$ref \
      $(tag $H)_block $(tag $H)_homog ${o}_${ref}_$(tag $H) >> ../scatter.jsonl
  done; done; done
  [ -f h1_homog.json ] && /usr/bin/python3 ../sw4_selfconv.py > ../sw4_selfconv.jsonl
  cd $ROOT; /usr/bin/python3 table.py results.jsonl
fi
