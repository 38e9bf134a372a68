#!/usr/bin/env bash
# The whole prediction on a tiny configuration (coarse soil, short run): every output is
# there with finite numbers, PPV falls with distance, and a higher bump gives a higher PPV.
# The same two scenarios as a study give the same PPV as the two predictions apart: to the
# last digit stepped together, within 1 % by the ground's transfer functions.
# Usage: prediction_pipeline_test.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: prediction_pipeline_test.sh BUILD_DIR}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
tiny=(--fmax 15 --radius 14 --duration 0.6 --distances "2, 4, 8" --centre 0.5 --build-dir "$build")
"$here/tools/predict" --out "$work/low" --height 0.04 "${tiny[@]}" >/dev/null
"$here/tools/predict" --out "$work/high" --height 0.08 "${tiny[@]}" >/dev/null
for f in loads.csv axle_loads.csv axle_loads.png axle_spectra.png report.md report.html \
  soil/receivers.csv soil/ppv.csv soil/spectra.csv soil/third_octaves.csv \
  soil/velocity_history.png soil/velocity_spectrum.png soil/third_octaves.png \
  soil/ppv_distance.png soil/site_section.png; do
  [ -s "$work/low/$f" ] || fail "$f is missing or empty"
done
for f in loads.csv soil/receivers.csv soil/ppv.csv soil/spectra.csv; do
  awk -F, '!/^#/ && NR > 1 {for (i = 1; i <= NF; ++i) if ($i ~ /nan|inf/) exit 1}' \
    "$work/low/$f" || fail "$f holds a non-finite value"
done
grep -q "## Assessment" "$work/low/report.md" || fail "report.md has no assessment"
grep -q "Conclusion" "$work/low/report.md" || fail "report.md has no conclusion"
grep -q "## Assumptions and limits" "$work/low/report.md" || fail "report.md has no assumptions"
[ "$(grep -c 'src="data:image/png;base64,' "$work/low/report.html")" -ge 6 ] ||
  fail "report.html does not embed its plots"
! compgen -G "$work/low.*" >/dev/null || fail "a staging folder was left beside the prediction"
# The report refuses soil results of other loads (a stage of another run).
if "$build/tools/report/prediction_report" --loads "$work/high/loads.csv" \
  --axles "$work/low/axle_loads.csv" --soil "$work/low/soil" --site test \
  --out "$work/mixed.md" 2>"$work/mixed.err"; then
  fail "the report mixed the loads of one run with the soil results of another"
fi
grep -q "computed from another load file" "$work/mixed.err" || fail "mixed stages: $(cat "$work/mixed.err")"
[ ! -e "$work/mixed.md" ] || fail "mixed stages: a report was written"
ppv() { awk -F, 'NR > 1 {print $8}' "$1/soil/ppv.csv"; }
mapfile -t low < <(ppv "$work/low")
mapfile -t high < <(ppv "$work/high")
[ "${#low[@]}" -eq 3 ] || fail "expected 3 receivers, got ${#low[@]}"
for i in 0 1 2; do
  awk -v a="${low[$i]}" -v b="${high[$i]}" 'BEGIN {exit !(a > 0 && b > a)}' ||
    fail "receiver $i: PPV ${high[$i]} over the 80 mm bump is not above ${low[$i]} over 40 mm"
done
for i in 0 1; do
  awk -v a="${low[$i]}" -v b="${low[$((i + 1))]}" 'BEGIN {exit !(b < a)}' ||
    fail "PPV does not fall with distance: ${low[*]}"
done
# By the ground's transfer functions (--transfer; reciprocity; the same mesh here): within
# 1 % (the study's bar; on this tiny model the absorbing layer, not quite symmetric in its
# discrete form, gives 0.7 % at 4 m); stepped (the default for 2 scenarios), to the last digit.
"$here/tools/study" --out "$work/study" --shapes trapezoid --speeds 30 --heights "0.04 0.08" \
  --transfer "${tiny[@]}" >/dev/null
"$here/tools/study" --out "$work/stepped" --shapes trapezoid --speeds 30 --heights "0.04 0.08" \
  "${tiny[@]}" >/dev/null  # (2 scenarios: stepped by default)
[ -s "$work/study/transfer.tf" ] || fail "the study made no transfer functions"
grep -q '"reused": false' "$work/study/trapezoid_h0.04_v30/soil/run_record.json" ||
  fail "the study's soil run does not record its transfer functions"
for case in low:0.04 high:0.08; do
  paste -d, "$work/${case%%:*}/soil/ppv.csv" "$work/study/trapezoid_h${case#*:}_v30/soil/ppv.csv" |
    awk -F, 'NR > 1 {d = $8 - $16; if (d < 0) d = -d; if (d > 1e-2 * $8) exit 1}' ||
    fail "the study's PPV for the ${case#*:} m bump is not within 1 % of the prediction's alone"
  paste -d, "$work/${case%%:*}/soil/ppv.csv" "$work/stepped/trapezoid_h${case#*:}_v30/soil/ppv.csv" |
    awk -F, 'NR > 1 {d = $8 - $16; if (d < 0) d = -d; if (d > 1e-9 * $8) exit 1}' ||
    fail "the stepped study's PPV for the ${case#*:} m bump differs from the prediction's alone"
done
[ -s "$work/study/summary.md" ] && [ -s "$work/study/ppv_distance.png" ] || fail "study outputs missing"
# A prediction's --transfer FILE: made by the first (of the 40 mm bump), reused by the next (the
# same site, mesh and receivers: 80 mm), whose PPV is the direct prediction's within 1 %.
"$here/tools/predict" --out "$work/low-t" --height 0.04 --transfer "$work/site.tf" "${tiny[@]}" >/dev/null
"$here/tools/predict" --out "$work/high-t" --height 0.08 --transfer "$work/site.tf" "${tiny[@]}" >/dev/null
grep -q "computed in" "$work/low-t/soil/soilfe.log" || fail "--transfer: the first prediction made no file"
grep -q "reused" "$work/high-t/soil/soilfe.log" || fail "--transfer: the second prediction did not reuse it"
grep -q "Receivers by reciprocity" "$work/high-t/report.md" || fail "--transfer: the report does not say so"
paste -d, "$work/high/soil/ppv.csv" "$work/high-t/soil/ppv.csv" |
  awk -F, 'NR > 1 {d = $8 - $16; if (d < 0) d = -d; if (d > 1e-2 * $8) exit 1}' ||
  fail "--transfer: the 80 mm prediction's PPV is not within 1 % of the direct one's"

# Each scenario of a study steps its own window (until its loads have settled), as its
# prediction alone does: a slow vehicle's rear axle is not cut off by a faster one's window.
coarse=(--fmax 6 --radius 40 --distances "2, 4" --build-dir "$build")
"$here/tools/predict" --out "$work/slow" --shape cleat --height 0.05 --speed 20 "${coarse[@]}" >/dev/null
"$here/tools/study" --out "$work/windows" --shapes cleat --heights 0.05 --speeds "20 60" \
  --no-transfer "${coarse[@]}" >/dev/null
cmp -s "$work/slow/soil/ppv.csv" "$work/windows/cleat_h0.05_v20/soil/ppv.csv" ||
  fail "the study's slow scenario differs from its prediction: $(grep duration "$work/windows/cleat_h0.05_v20/soil/run.json")"
# By transfer functions, one model for both: each case its own window (its receivers' record
# as long as its prediction's).
"$here/tools/study" --out "$work/windows-t" --shapes cleat --heights 0.05 --speeds "20 60" \
  --transfer "${coarse[@]}" >/dev/null
for speed in 20 60; do
  [ "$(wc -l <"$work/windows/cleat_h0.05_v$speed/soil/receivers.csv")" = \
    "$(wc -l <"$work/windows-t/cleat_h0.05_v$speed/soil/receivers.csv")" ] ||
    fail "the transfer study's $speed km/h case does not keep its own window"
done
# The report's statements are those of its run (its record): the border it stepped with, its
# damping, the convergence claim for its kind of site, the vehicle data's source in the project.
report_says() {  # PREDICTION
  local record=$1/soil/run_record.json report=$1/report.md
  [ -s "$record" ] || fail "$1: no run record"
  if grep -q '"absorbing_layer_m"' "$record"; then
    grep -q "while stepping, a perfectly matched layer" "$report" || fail "$1: the report does not name the layer"
    ! grep -q "dashpots and springs while stepping\|about 7 %" "$report" || fail "$1: the report names a border it did not use"
  else
    grep -q "dashpots and springs" "$report" || fail "$1: the report does not name the dashpots"
  fi
  if grep -q '"model": "none"' "$record"; then
    grep -q "undamped" "$report" || fail "$1: an undamped run reported as damped"
  else
    grep -q "constant Q over 1-" "$report" || fail "$1: the damping is not named"
  fi
  # (The record is indented: a list of features opens at the end of its line.)
  if grep -q '"layers": \[\]' "$record" && ! grep -q '"features": \[$' "$record" &&
    ! grep -q '"topography": {' "$record"; then
    grep -q "on the homogeneous reference site the PPV at 2-16 m across the bump's middle is within 2 %" "$report" || fail "$1: no convergence statement"
  else
    grep -q "for this layered or shaped site the convergence of the PPV with the order has not been shown" "$report" ||
      fail "$1: a layered or shaped site given the homogeneous site's convergence claim"
  fi
  ! grep -q "shared/reference" "$report" || fail "$1: the report cites a path outside the project"
}
report_says "$work/low"
# A scenario of one's own: a two-layer site and receivers at 3, 6, 12 m, no script edited.
cat >"$work/mine.json" <<'JSON'
{"description": "two layers", "speed_kmh": 35,
 "road": {"bump": "halfsine:height=0.05,length=1.5,at=3"},
 "site": {"layers": [{"thickness": 2, "cs": 140, "nu": 0.35, "rho": 1750, "damping": 0.04}],
          "halfspace": {"cs": 260, "nu": 0.3, "rho": 1950, "damping": 0.02}},
 "receivers": {"line": {"x": 3.75, "distances": [3, 6, 12]}},
 "soil": {"fmax": 10, "radius": 18, "duration": 0.6, "centre": 0.5}}
JSON
"$here/tools/predict" "$work/mine.json" --out "$work/mine" --build-dir "$build" >/dev/null
[ "$(awk -F, 'NR > 1 {printf "%s ", $4 + 0}' "$work/mine/soil/ppv.csv")" = "3 6 12 " ] ||
  fail "the scenario's receivers are not at 3, 6, 12 m"
grep -q '"thickness": 2' "$work/mine/soil/run.json" || fail "the scenario's site did not reach soilfe"
grep -q "2 m of c_s 140 m/s" "$work/mine/report.md" || fail "the report does not name the scenario's site"
report_says "$work/mine"
# The same scenario as a study over its own axes: its site and receivers in every case.
sed 's/^ "soil"/ "study": {"shapes": ["halfsine"], "heights": [0.03, 0.06], "speeds": [35]},\n&/' \
  "$work/mine.json" >"$work/mine-study.json"
"$here/tools/study" "$work/mine-study.json" --out "$work/mine-study" --build-dir "$build" >/dev/null
for h in 0.03 0.06; do
  [ "$(awk -F, 'NR > 1 {printf "%s ", $4 + 0}' "$work/mine-study/halfsine_h${h}_v35/soil/ppv.csv")" = "3 6 12 " ] ||
    fail "the study's $h m case lost the scenario's receivers"
done
grep -q "2 m of c_s 140 m/s" "$work/mine-study/halfsine_h0.06_v35/report.md" ||
  fail "the study's report does not name the scenario's site"
paste -d, "$work/mine-study/halfsine_h0.03_v35/soil/ppv.csv" "$work/mine-study/halfsine_h0.06_v35/soil/ppv.csv" |
  awk -F, 'NR > 1 && !($16 > $8) {exit 1}' || fail "the study's heights did not reach the road"
# Other vehicles, from their model files alone: the three-axle truck's six tyres grouped by
# its declared axles; the bus over a cushion under its left wheels, whose loads are not
# mirror-symmetric, so soilfe meshes the whole hemisphere.
cat >"$work/tandem.json" <<'JSON'
{"vehicle": "tandem_truck", "speed_kmh": 30,
 "soil": {"fmax": 10, "radius": 15, "duration": 0.6, "centre": 0.5},
 "receivers": {"line": {"x": 3.85, "distances": [3, 6]}}}
JSON
"$here/tools/predict" "$work/tandem.json" --out "$work/tandem" --build-dir "$build" >/dev/null
[ "$(head -1 "$work/tandem/axle_loads.csv")" = "t,front_kN,rear1_kN,rear2_kN" ] ||
  fail "the tandem's axles: $(head -1 "$work/tandem/axle_loads.csv")"
grep -q "Three-axle 26 t rigid truck" "$work/tandem/report.md" || fail "the report does not name the tandem"
"$here/tools/predict" --vehicle city_bus --speed 20 --out "$work/bus" "${tiny[@]}"   --bump "trapezoid:height=0.065,length=3.0,ramp=0.52,width=1.9,side=0.26,y=1,at=3" >/dev/null
grep -q '"kind": "hemisphere"' "$work/bus/soil/run_record.json" || fail "soilfe used symmetry under a one-sided cushion"
grep -q '"line": {"x": 4.5,' "$work/bus/soil/run.json" || fail "the receivers' line is not at the 3 m cushion's middle"
awk -F, 'NR > 1 && !($8 > 0) {exit 1}' "$work/bus/soil/ppv.csv" || fail "the bus's PPV"
if "$here/tools/predict" --vehicle bicycle --out "$work/none" --build-dir "$build" 2>"$work/none.err"; then fail "an unknown vehicle ran"; fi
grep -q "must be one of: quarter_car, fl6, truck3d" "$work/none.err" || fail "unknown vehicle: $(cat "$work/none.err")"
# A mitigation side by side: an open trench beside the road, the same run without it, and the
# insertion loss in the report, as 20 log10(without / with) of the two runs' PPV files say.
cat >"$work/trench.json" <<'JSON'
{"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02},
          "features": [{"kind": "trench", "x": [-5, 7], "y": [3, 4], "depth": 3},
                       {"kind": "trench", "x": [-5, 7], "y": [-4, -3], "depth": 3}]},
 "soil": {"fmax": 15, "radius": 14, "duration": 0.6, "centre": 0.5, "without_features": true},
 "receivers": {"line": {"x": 3.85, "distances": [2, 6]}}}
JSON
"$here/tools/predict" "$work/trench.json" --out "$work/trench" --build-dir "$build" >/dev/null
[ -s "$work/trench/soil-without/ppv.csv" ] || fail "no soil run without the trench"
! grep -q "features" "$work/trench/soil-without/run.json" || fail "the run without the trench has it"
grep -q "## With and without the ground's features" "$work/trench/report.md" ||
  fail "the report has no insertion loss"
expected=$(paste -d, "$work/trench/soil/ppv.csv" "$work/trench/soil-without/ppv.csv" | awk -F, '
  function largest(a, b, c) { return a > b ? (a > c ? a : c) : (b > c ? b : c) }
  NR == 3 { printf "%+.1f", 20 * log(largest($13, $14, $15) / largest($5, $6, $7)) / log(10) }')
grep -q "^| 6.0 | .* | .* | $expected |$" "$work/trench/report.md" ||
  fail "the report's insertion loss at 6 m is not $expected dB: $(grep '^| 6.0 |' "$work/trench/report.md")"
# Every shipped scenario reads and passes predict's checks.
for shipped in "$here"/tools/scenarios/*.json; do
  "$here/tools/predict" "$shipped" --stage check --build-dir "$build" || fail "$(basename "$shipped") does not pass the checks"
done
echo '{"speed_kmh": 35, "sight": {}}' >"$work/bad.json"
if "$here/tools/predict" "$work/bad.json" --out "$work/bad" --build-dir "$build" 2>"$work/bad.err"; then fail "a bad scenario ran"; fi
grep -q "bad.json: sight: unknown field" "$work/bad.err" || fail "bad scenario: $(cat "$work/bad.err")"
[ ! -e "$work/bad" ] || fail "a bad scenario wrote output"
echo "pipeline: PPV ${low[*]} (40 mm) and ${high[*]} (80 mm) m/s at 2, 4, 8 m"
