#!/usr/bin/env bash
# soilfe's bad-input corpus: each case a run file or load file gone wrong and the message it
# must give; every case exits 1 with "soilfe: error:" and the field or line named, and writes
# nothing into --out.
# Usage: bad_input_corpus.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: bad_input_corpus.sh BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
good_run='{"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
 "domain": {"radius": 12}, "resolution": {"fmax": 10}, "time": {"duration": 0.2},
 "load": {"file": "loads.csv"}, "receivers": {"line": {"x": 0, "distances": [2, 4]}}}'
good_loads='# bumpwave load file, format 1
t,wheel,x,y,fz,fx,fy,a,b
0.0,front,0,1,20000,0,0,0.15,0.15
0.0,front_r,0,-1,20000,0,0,0.15,0.15
0.1,front,0.8,1,20000,0,0,0.15,0.15
0.1,front_r,0.8,-1,20000,0,0,0.15,0.15
0.2,front,1.6,1,20000,0,0,0.15,0.15
0.2,front_r,1.6,-1,20000,0,0,0.15,0.15'
# case name | what to replace in the run file (sed expression, or -) | in the load file | message
cases=(
  "good|-|-|"
  "nu 0.5|s/\"nu\": 0.3333333333333333/\"nu\": 0.5/|-|site.halfspace.nu: must be in [0, 0.5)"
  "negative cs|s/\"cs\": 200/\"cs\": -200/|-|site.halfspace.cs"
  "duplicate key|s/\"radius\": 12/\"radius\": 12, \"radius\": 20/|-|the key \"radius\" appears twice"
  "unknown field|s/\"radius\": 12/\"radius\": 12, \"radious\": 3/|-|domain.radious: unknown field"
  "number for a list|s/\[2, 4\]/4/|-|receivers.line.distances: must be a list of numbers"
  "receiver outside|s/\[2, 4\]/[2, 40]/|-|receiver (0, 40) lies outside the domain"
  "order 9|s/\"fmax\": 10/\"fmax\": 10, \"order\": 9/|-|resolution.order: must be a whole number from 2 to 8"
  "path split 5|s/\"fmax\": 10/\"fmax\": 10, \"path_split\": 5/|-|resolution.path_split: must be a whole number from 1 to 4"
  "coarsening depth negative|s/\"fmax\": 10/\"fmax\": 10, \"coarsening_depth\": -1/|-|resolution.coarsening_depth: must lie in [0, R/2)"
  "coarsening depth a word|s/\"fmax\": 10/\"fmax\": 10, \"coarsening_depth\": \"deep\"/|-|resolution.coarsening_depth: must be a finite number"
  "coarsening depths falling|s/\"fmax\": 10/\"fmax\": 10, \"coarsening_depth\": [6, 3]/|-|resolution.coarsening_depth: the depths must rise"
  "reference frequency below the band|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"reference_frequency\": 0.5}/|-|site.reference_frequency: must lie in the damping's band [1, 10] Hz"
  "reference frequency above the band|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"reference_frequency\": 30}/|-|site.reference_frequency: must lie in the damping's band [1, 10] Hz"
  "unknown domain shape|s/\"radius\": 12/\"shape\": \"cube\", \"radius\": 12/|-|domain.shape: must be \"hemisphere\" or \"box\""
  "feature of no kind|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"features\": [{\"kind\": \"hole\", \"x\": [0, 1], \"y\": [3, 4], \"depth\": 1}]}/|-|site.features[0].kind: must be \"block\" or \"trench\""
  "features overlapping|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"features\": [{\"kind\": \"trench\", \"x\": [0, 2], \"y\": [3, 4], \"depth\": 1}, {\"kind\": \"trench\", \"x\": [1, 3], \"y\": [3, 5], \"depth\": 2}]}/|-|overlaps site.features[0]"
  "feature in the layer|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"features\": [{\"kind\": \"trench\", \"x\": [0, 2], \"y\": [3, 11.5], \"depth\": 1}]}/|-|site.features[0]: lies outside the box inside its absorbing layer"
  "receiver over a trench|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"features\": [{\"kind\": \"trench\", \"x\": [-1, 1], \"y\": [3, 5], \"depth\": 1}]}/|-|lies over the open trench site.features[0]"
  "topography of no kind|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"topography\": {\"kind\": \"mound\", \"height\": 1}}/|-|site.topography.kind: must be \"embankment\" or \"cutting\""
  "embankment without its fill|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"topography\": {\"kind\": \"embankment\", \"height\": 1, \"crest_width\": 4, \"slope\": 1.5}}/|-|site.topography.cs"
  "cutting with a material|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"topography\": {\"kind\": \"cutting\", \"depth\": 1, \"bottom_width\": 4, \"slope\": 1.5, \"cs\": 100}}/|-|site.topography.cs: is an embankment's"
  "tyres off the crest|s/\"fmax\": 10/\"fmax\": 10, \"element_size\": 1/; s/\"damping\": 0.02}}/\"damping\": 0.02}, \"topography\": {\"kind\": \"embankment\", \"height\": 1, \"crest_width\": 1, \"slope\": 1.5, \"cs\": 250, \"nu\": 0.3, \"rho\": 1900, \"damping\": 0.03}}/|-|leave the embankment's crest"
  "embankment into the layer|s/\"fmax\": 10/\"fmax\": 10, \"element_size\": 1/; s/\"damping\": 0.02}}/\"damping\": 0.02}, \"topography\": {\"kind\": \"embankment\", \"height\": 1, \"crest_width\": 16, \"slope\": 1.5, \"cs\": 250, \"nu\": 0.3, \"rho\": 1900, \"damping\": 0.03}}/|-|site.topography: the ground it shapes"
  "topography on a hemisphere|s/\"radius\": 12/\"shape\": \"hemisphere\", \"radius\": 12/; s/\"damping\": 0.02}}/\"damping\": 0.02}, \"topography\": {\"kind\": \"embankment\", \"height\": 1, \"crest_width\": 4, \"slope\": 1.5, \"cs\": 250, \"nu\": 0.3, \"rho\": 1900, \"damping\": 0.03}}/|-|a hemisphere cannot hold site.features, site.topography"
  "dip too steep|s/\"halfspace\"/\"layers\": [{\"thickness\": 3, \"cs\": 150, \"nu\": 0.3, \"rho\": 1800, \"damping\": 0.03, \"dip_deg\": 60}], \"halfspace\"/|-|site.layers[0].dip_deg: must be in [0, 45)"
  "dip direction alone|s/\"halfspace\"/\"layers\": [{\"thickness\": 3, \"cs\": 150, \"nu\": 0.3, \"rho\": 1800, \"damping\": 0.03, \"dip_direction_deg\": 90}], \"halfspace\"/|-|site.layers[0].dip_direction_deg: needs dip_deg"
  "dip to the surface|s/\"fmax\": 10/\"fmax\": 10, \"element_size\": 1/; s/\"halfspace\"/\"layers\": [{\"thickness\": 3, \"cs\": 150, \"nu\": 0.3, \"rho\": 1800, \"damping\": 0.03, \"dip_deg\": 20}], \"halfspace\"/|-|site: box mesh: a dipping interface comes within a quarter"
  "features on a hemisphere|s/\"radius\": 12/\"shape\": \"hemisphere\", \"radius\": 12/; s/\"damping\": 0.02}}/\"damping\": 0.02}, \"features\": [{\"kind\": \"trench\", \"x\": [0, 2], \"y\": [3, 4], \"depth\": 1}]}/|-|a hemisphere cannot hold site.features"
  "pavement without layers|s/\"damping\": 0.02}}/\"damping\": 0.02}, \"pavement\": {\"width\": 7}}/|-|site.pavement.layers: must be a non-empty array"
  "local steps a word|s/\"duration\": 0.2}/\"duration\": 0.2, \"local_steps\": \"yes\"}/|-|time.local_steps: must be true or false"
  "stiff elements a word|s/\"duration\": 0.2}/\"duration\": 0.2, \"stiff_elements\": \"fast\"}/|-|time.stiff_elements: must be \"implicit\", \"substeps\" or \"explicit\""
  "implicit solve a word|s/\"duration\": 0.2}/\"duration\": 0.2, \"implicit_solve\": \"one\"}/|-|time.implicit_solve: must be \"auto\", \"one_process\" or \"every_process\""
  "stiff elements twice|s/\"duration\": 0.2}/\"duration\": 0.2, \"stiff_elements\": \"implicit\", \"local_steps\": true}/|-|time.local_steps: is the older form of time.stiff_elements"
  "zero duration|s/\"duration\": 0.2/\"duration\": 0/|-|time.duration: must be positive"
  "run longer than loads|s/\"duration\": 0.2/\"duration\": 0.5/|-|before the run's time.duration = 0.5 s"
  "too large|s/\"fmax\": 10/\"fmax\": 2000/|-|of memory, more than 80 % of this machine's"
  "explicit step 1e-9|s/\"duration\": 0.2}/\"duration\": 0.2, \"step\": 1e-9}/|-|2e+08 time steps, more than 2e+07"
  "not JSON|s/}}$/}/|-|not valid JSON"
  "pulling tyre|-|s/0.1,front,0.8,1,20000/0.1,front,0.8,1,-5/|fz = -5 N: must not be negative"
  "huge force|-|s/0.1,front,0.8,1,20000/0.1,front,0.8,1,1e300/|beyond 1e+07 N"
  "no patch|-|s/0.1,front,0.8,1,20000,0,0,0.15/0.1,front,0.8,1,20000,0,0,0/|a = 0 m while the tyre presses"
  "format 2|-|s/format 1/format 2/|load file format '2' is unknown"
  "nan|-|s/0.1,front,0.8,1,20000/0.1,front,0.8,1,nan/|fz 'nan' is not a finite number"
  "time backwards|-|s/^0.2,/0.05,/|does not follow 0.1 (times must increase)"
  "late start|-|s/^0.0,/0.01,/|the loads start at t = 0.01 s"
  "missing column|-|s/^t,wheel,x,y,fz,fx,fy,a,b/t,wheel,x,y,fz,fx,fy,a/|expected the columns"
  "empty wheel|-|s/^0.1,front,/0.1,,/|wheel: the name is empty"
)
for entry in "${cases[@]}"; do
  IFS='|' read -r name run_edit loads_edit expected <<<"$entry"
  dir="$work/$(tr ' ' _ <<<"$name")"
  mkdir -p "$dir"
  if [ "$run_edit" = - ]; then echo "$good_run" >"$dir/run.json"; else sed "$run_edit" <<<"$good_run" >"$dir/run.json"; fi
  if [ "$loads_edit" = - ]; then echo "$good_loads" >"$dir/loads.csv"; else sed "$loads_edit" <<<"$good_loads" >"$dir/loads.csv"; fi
  status=0
  "$build/soil/soilfe" "$dir/run.json" --out "$dir/out" --quiet >"$dir/stdout" 2>"$dir/stderr" || status=$?
  if [ -z "$expected" ]; then
    [ "$status" = 0 ] || fail "$name: the good case failed: $(cat "$dir/stderr")"
    continue
  fi
  [ "$status" = 1 ] || fail "$name: exit $status, expected 1"
  grep -qF "soilfe: error:" "$dir/stderr" || fail "$name: no error line: $(cat "$dir/stderr")"
  grep -qF -- "$expected" "$dir/stderr" || fail "$name: expected '$expected', got: $(cat "$dir/stderr")"
  [ ! -e "$dir/out" ] || fail "$name: --out was written"
done
# --transfer FILE: another file in its place is refused, not overwritten; a transfer functions
# file cut short is refused with the reason; neither writes --out.
dir="$work/transfer"
mkdir -p "$dir"
echo "$good_run" >"$dir/run.json"
echo "$good_loads" >"$dir/loads.csv"
cp "$dir/loads.csv" "$dir/kept.csv"
expect_refused() {  # what, expected message, soilfe's arguments...
  local what=$1 expected=$2 status=0
  shift 2
  "$build/soil/soilfe" "$dir/run.json" --out "$dir/out" --quiet "$@" >"$dir/stdout" \
    2>"$dir/stderr" || status=$?
  [ "$status" = 1 ] || fail "$what: exit $status, expected 1"
  grep -qF -- "$expected" "$dir/stderr" || fail "$what: expected '$expected', got: $(cat "$dir/stderr")"
  [ ! -e "$dir/out" ] || fail "$what: --out was written"
}
expect_refused "transfer over a load file" "is not a transfer functions file" \
  --transfer "$dir/loads.csv"
cmp -s "$dir/loads.csv" "$dir/kept.csv" || fail "transfer over a load file: the file was changed"
"$build/soil/soilfe" "$dir/run.json" --out "$dir/made" --quiet --transfer "$dir/run.transfer" \
  >/dev/null || fail "transfer: the good run failed"
truncate -s -100 "$dir/run.transfer"
expect_refused "transfer file cut short" "cut short" --transfer "$dir/run.transfer"
echo "soilfe: ${#cases[@]} cases of bad input refused as expected (and the good one ran), and 2 of --transfer"
