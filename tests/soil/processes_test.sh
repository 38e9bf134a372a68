#!/usr/bin/env bash
# soilfe on two MPI processes against one: the FL6's tyre loads (with the static state under
# the initial loads, the damped ground's memory variables and the border's absorbing layer), and
# the same on a coarsened mesh (hanging nodes), a pulse over two coarser levels, a test pulse on
# the whole hemisphere (receivers on both sides of the road, surface
# snapshots), and the truck's loads on a layered box, with a trench and a block on another, a
# foundation slab whose bottom plane ends beside it on another (its implicit system solved by
# one process alone), and
# on a paved one (local time stepping, and its stiff elements implicit, their system solved by
# both processes), on an embankment and in
# a cutting; the transfer run on the
# first. The one process steps on 2 OpenMP threads, the two on 1 each (tools/test sets 1 for
# every test).
# Every receiver's history must be the same to the last digit written (the bar is
# 1e-10 relative; the sums run in the same order on any number of processes, so they are bit
# for bit equal); snapshots to 1e-10 of each field's largest value (components that vanish by
# symmetry can differ at 1e-14 of it: docs/soil-engine.md).
# Usage: processes_test.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: processes_test.sh BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# The numbers of a VTU file as "array value" lines.
vtu_values() {
  awk '/<DataArray/ { match($0, /Name="[^"]*"/); name = substr($0, RSTART + 6, RLENGTH - 7); next }
       /<\/DataArray>/ { name = ""; next }
       name != "" { for (i = 1; i <= NF; ++i) print name, $i }' "$1"
}
# Whether two VTU files hold the same numbers to 1e-10 of each array's largest magnitude.
vtu_close() {
  paste -d' ' <(vtu_values "$1") <(vtu_values "$2") | awk '
    $1 != $3 { bad = 1 }
    { a[NR] = $2; b[NR] = $4; n[NR] = $1; d = $2 < 0 ? -$2 : $2; if (d > top[$1]) top[$1] = d }
    END { if (bad || NR == 0) exit 1
          for (i = 1; i <= NR; ++i) { e = a[i] - b[i]; if (e < 0) e = -e
            if (e > 1e-10 * top[n[i]]) exit 1 } }'
}
mpi=(mpirun --allow-run-as-root --oversubscribe -np 2)

"$build/models/fl6-sim" --speed-kmh 30 --bump trapezoid:height=0.054,length=1.7,ramp=0.4,at=3 \
  --duration 1.0 --loads "$work/loads.csv" --quiet
cat >"$work/truck.json" <<'JSON'
{"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
 "domain": {"radius": 16, "centre": [3, 0]}, "resolution": {"fmax": 25},
 "time": {"duration": 0.3}, "load": {"file": "loads.csv"},
 "receivers": {"line": {"x": 3, "distances": [2, 4, 8]}}}
JSON
# The same loads on a ground twice as fast below 2 m: coarser cells there, whose hanging nodes
# sit on faces of cells of the other process too.
cat >"$work/coarse.json" <<'JSON'
{"site": {"layers": [{"thickness": 2, "cs": 100, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.03}],
          "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0.02}},
 "domain": {"shape": "hemisphere", "radius": 16, "centre": [3, 0]}, "resolution": {"fmax": 25, "coarsening_depth": 2},
 "time": {"duration": 0.3}, "load": {"file": "loads.csv"},
 "receivers": {"line": {"x": 3, "distances": [2, 4, 8]}}}
JSON
# Two coarser levels on the whole hemisphere (order 2, to stay quick).
cat >"$work/levels.json" <<'JSON'
{"site": {"layers": [{"thickness": 1, "cs": 100, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.03}],
          "halfspace": {"cs": 450, "nu": 0.3333333333333333, "rho": 2000, "damping": 0.02}},
 "domain": {"shape": "hemisphere", "radius": 20, "symmetry": false},
 "resolution": {"fmax": 25, "element_size": 1.0, "order": 2, "coarsening_depth": [2, 4]},
 "time": {"duration": 0.15},
 "load": {"pulse": {"kind": "ricker", "amplitude": 1000, "frequency": 12, "x": 0.5, "y": 0.3}},
 "receivers": {"points": [[2, 0], [3, 4], [-5, -1], [0, -6]]}}
JSON
cat >"$work/pulse.json" <<'JSON'
{"site": {"layers": [{"thickness": 2, "cs": 100, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.04}],
          "halfspace": {"cs": 150, "nu": 0.3333333333333333, "rho": 1900, "damping": 0.02}},
 "domain": {"shape": "hemisphere", "radius": 12}, "resolution": {"fmax": 15},
 "time": {"duration": 0.2},
 "load": {"pulse": {"kind": "ricker", "amplitude": 1000, "frequency": 10, "x": 0.5, "y": 0.3}},
 "receivers": {"points": [[2, 0], [3, 4], [-5, -1], [0, -6]]},
 "outputs": {"snapshots": 0.05}}
JSON
# The box: the truck's loads on a layered box (its perfectly matched layer, the cells halved near
# the loads and coarser below 4 m, hanging nodes of both).
cat >"$work/box.json" <<'JSON'
{"site": {"layers": [{"thickness": 2, "cs": 100, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.03}],
          "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0.02}},
 "domain": {"shape": "box", "radius": 14, "centre": [3, 0]},
 "resolution": {"fmax": 25, "coarsening_depth": 4},
 "time": {"duration": 0.3}, "load": {"file": "loads.csv"},
 "receivers": {"line": {"x": 3, "distances": [2, 4, 8]}}}
JSON
# Features: an open trench and a block beside the road on a layered box (whole: the trench on
# one side only), the truck's loads.
cat >"$work/features.json" <<'JSON'
{"site": {"layers": [{"thickness": 2, "cs": 100, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.03}],
          "halfspace": {"cs": 250, "nu": 0.3333333333333333, "rho": 1900, "damping": 0.02},
          "features": [{"kind": "trench", "x": [0, 6], "y": [3, 4], "depth": 1.5},
                       {"kind": "block", "x": [0, 4], "y": [-5, -4], "depth": [0, 1],
                        "cs": 300, "nu": 0.25, "rho": 2200, "damping": 0.01}]},
 "domain": {"radius": 12, "centre": [3, 0]},
 "resolution": {"fmax": 20},
 "time": {"duration": 0.2}, "load": {"file": "loads.csv"},
 "receivers": {"points": [[3, 2], [3, 6], [3, -6]]}}
JSON
# A paved road (a stiff thin layer over the whole box, damped): its elements substepped
# (local time stepping) under the truck's loads.
cat >"$work/paved.json" <<'JSON'
{"site": {"layers": [{"thickness": 0.15, "cs": 800, "nu": 0.35, "rho": 2300, "damping": 0.02},
                     {"thickness": 0.3, "cs": 250, "nu": 0.3, "rho": 2000, "damping": 0.03}],
          "halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
 "domain": {"radius": 14, "centre": [3, 0]},
 "resolution": {"fmax": 20},
 "time": {"duration": 0.1, "local_steps": true}, "load": {"file": "loads.csv"},
 "receivers": {"line": {"x": 3, "distances": [2, 4, 8]}}}
JSON
# The same stepped implicitly (the default): the asphalt's and base's elements by the
# trapezoidal rule, their system solved on every process alike (asked for: the timed choice
# could go either way).
sed 's/"duration": 0.1, "local_steps": true/"duration": 0.1, "implicit_solve": "every_process"/' \
  "$work/paved.json" >"$work/implicit.json"
# The road on an embankment (the truck's loads on its crest, a half box; fill cells leaning
# towards the crest, receivers on the crest, the slope and beyond) and in a cutting (a pulse off
# the centre line on its floor, a whole box).
cat >"$work/embankment.json" <<'JSON'
{"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02},
          "topography": {"kind": "embankment", "height": 1.5, "crest_width": 6, "slope": 1.5,
                         "cs": 250, "nu": 0.3, "rho": 1900, "damping": 0.03}},
 "domain": {"radius": 14, "centre": [3, 0]},
 "resolution": {"fmax": 20, "element_size": 2},
 "time": {"duration": 0.15}, "load": {"file": "loads.csv"},
 "receivers": {"line": {"x": 3, "distances": [2, 4, 8]}}}
JSON
cat >"$work/cutting.json" <<'JSON'
{"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02},
          "topography": {"kind": "cutting", "depth": 1.5, "bottom_width": 6, "slope": 1}},
 "domain": {"radius": 12, "half_width": 14, "centre": [0, 0]},
 "resolution": {"fmax": 15, "element_size": 2},
 "time": {"duration": 0.1},
 "load": {"pulse": {"kind": "ricker", "amplitude": 1000, "frequency": 10, "x": 0.5, "y": 1.3}},
 "receivers": {"points": [[2, 0], [1, 3.5], [-3, -6]]}}
JSON
# A foundation slab beside the road, 0.3 m of concrete whose bottom plane ends beside it (the
# cells under it cut, their nodes hanging), its elements implicit, the truck's loads.
cat >"$work/slab.json" <<'JSON'
{"site": {"halfspace": {"cs": 100, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02},
          "features": [{"kind": "block", "x": [0, 5], "y": [3, 6], "depth": [0, 0.3],
                        "cs": 2200, "nu": 0.2, "rho": 2400, "damping": 0.01}]},
 "domain": {"radius": 12, "centre": [3, 0], "symmetry": false},
 "resolution": {"fmax": 20},
 "time": {"duration": 0.2, "implicit_solve": "one_process"}, "load": {"file": "loads.csv"},
 "receivers": {"points": [[3, 2], [2, 4.5], [3, -6]]}}
JSON
for run in truck coarse levels pulse box features slab paved implicit embankment cutting; do
  OMP_NUM_THREADS=2 "$build/soil/soilfe" "$work/$run.json" --out "$work/$run-1" --quiet >"$work/$run-1.log"
  OMP_NUM_THREADS=1 "${mpi[@]}" "$build/soil/soilfe" "$work/$run.json" --out "$work/$run-2" --quiet >"$work/$run-2.log"
  grep -q "on 2 processes" "$work/$run-2.log" || fail "$run: soilfe did not run on 2 processes"
  [ "$run" != coarse ] || grep -q "coarser cells" "$work/$run-1.log" || fail "coarse: no coarser cells"
  [ "$run" != box ] || grep -q "half box.*near the loads" <(tr '\n' ' ' <"$work/$run-1.log") ||
    fail "box: not a half box refined near the loads"
  [ "$run" != paved ] || grep -q "local time stepping: .* substeps" "$work/$run-1.log" ||
    fail "paved: no local time stepping"
  [ "$run" != implicit ] || grep -q "implicit elements: [0-9]* of" "$work/$run-1.log" ||
    fail "implicit: no implicit elements"
  # The slab's system solved by one process, the paved site's by both (time.implicit_solve; the
  # timed choice itself: element_partition_test.cpp): each way the same bits as one process.
  [ "$run" != slab ] || grep -q "solved by process [0-9]* alone" "$work/$run-2.log" ||
    fail "slab: its implicit system not solved by one process alone"
  [ "$run" != implicit ] || grep -q "solved by every process alike" "$work/$run-2.log" ||
    fail "implicit: its system not solved by every process alike"
  [ "$run" != embankment ] || grep -q "site.topography: embankment" "$work/$run-1.log" ||
    fail "embankment: not meshed"
  [ "$run" != levels ] || [ "$(grep -c "coarser cells" "$work/$run-1.log")" -eq 2 ] ||
    fail "levels: not two coarser levels"
  files=(receivers.csv ppv.csv spectra.csv)
  [ "$run" = pulse ] && files+=(snapshots/surface.pvd)
  for f in "${files[@]}"; do
    cmp -s "$work/$run-1/$f" "$work/$run-2/$f" || fail "$run: $f differs between 1 and 2 processes"
  done
  if [ "$run" = pulse ]; then
    f=snapshots/surface_00002.vtu
    vtu_close "$work/$run-1/$f" "$work/$run-2/$f" ||
      fail "$run: $f differs by more than 1e-10 between 1 and 2 processes"
  fi
  echo "$run: 1 and 2 processes agree ($(wc -l <"$work/$run-1/receivers.csv") rows)"
done

# The transfer run (transfer/): the truck's loads by reciprocity on the hemisphere (the box's
# reciprocity: transfer_test.cpp), the impulses stepped on 1 and on 2 processes: the same file
# to the byte, and the same receivers from it.
for run in truck; do
  "$build/soil/soilfe" "$work/$run.json" --out "$work/$run-t1" --quiet \
    --transfer "$work/$run-1.transfer" >"$work/$run-t1.log"
  "${mpi[@]}" "$build/soil/soilfe" "$work/$run.json" --out "$work/$run-t2" --quiet \
    --transfer "$work/$run-2.transfer" >"$work/$run-t2.log"
  grep -q "computed in" "$work/$run-t2.log" || fail "$run: no transfer run on 2 processes"
  cmp -s "$work/$run-1.transfer" "$work/$run-2.transfer" ||
    fail "$run: the transfer functions differ between 1 and 2 processes"
  cmp -s "$work/$run-t1/receivers.csv" "$work/$run-t2/receivers.csv" ||
    fail "$run: the receivers by transfer differ between 1 and 2 processes"
  "$build/soil/soilfe" "$work/$run.json" --out "$work/$run-t3" --quiet \
    --transfer "$work/$run-1.transfer" >"$work/$run-t3.log"
  grep -q "reused" "$work/$run-t3.log" || fail "$run: a matching file was not reused"
  cmp -s "$work/$run-t1/receivers.csv" "$work/$run-t3/receivers.csv" ||
    fail "$run: the receivers from a reused file differ"
  echo "$run: transfer functions alike on 1 and 2 processes, reused"
done
