#!/usr/bin/env bash
# A traffic population (tools/traffic): the draw follows the given shares and speed
# distributions (binomial and sampling bounds, 4 sigma) and is reproducible by its seed; a tiny
# population runs to its report, whose percentiles are those of its passages (computed here
# again by awk), each passage's PPV its vehicle run's, a truck's above a car's; the same
# population again reuses its transfer functions; bad populations are refused by field with
# nothing written.
# Usage: traffic_population_test.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: traffic_population_test.sh BUILD_DIR}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
traffic() { "$here/tools/traffic" "$@" --build-dir "$build"; }

# The draw alone: 4000 passages.
cat >"$work/draw.json" <<'JSON'
{"road": {"bump": "halfsine:height=0.05,length=1.5,at=3"},
 "traffic": {"seed": 7,
  "vehicles": [
    {"vehicle": "fl6", "share": 0.5, "speed_kmh": {"min": 20, "max": 40}},
    {"vehicle": "city_bus", "share": 0.3, "speed_kmh": {"min": 15, "max": 60, "mean": 30, "sd": 5}},
    {"vehicle": "passenger_car", "share": 0.2, "speed_kmh": {"min": 30, "max": 50}}],
  "bumps": [{"name": "plateau", "bump": "trapezoid:height=0.05,length=1.7,ramp=0.4,at=3"},
            {"name": "none", "bump": "flat", "share": 3}],
  "roughness": [{"class": "B", "seeds": [1, 2, 3], "share": 0.7}, {"class": "smooth", "share": 0.3}]}}
JSON
traffic "$work/draw.json" --out "$work/draw" --passages 4000 --draw-only >/dev/null
awk -F, 'NR > 1 {
    n++; count[$2]++; speed[$2] += $3
    if ($2 == "fl6" && ($3 < 20 || $3 > 40)) bad = bad " fl6 at " $3
    if ($2 == "passenger_car" && ($3 < 30 || $3 > 50)) bad = bad " car at " $3
    bump[$4]++; road[$5]++
  }
  function near(observed, p, what) {  # binomial, 4 sigma
    if ((observed - n * p)^2 > 16 * n * p * (1 - p)) bad = bad " " what " drawn " observed " of " n
  }
  END {
    near(count["fl6"], 0.5, "fl6"); near(count["city_bus"], 0.3, "bus")
    near(count["passenger_car"], 0.2, "car"); near(bump["none"], 0.75, "no bump")
    near(road["B"], 0.7, "class B")
    m = speed["fl6"] / count["fl6"]  # uniform 20-40: sd 5.77, rounded to 1 km/h
    if ((m - 30)^2 > 16 * 5.8^2 / count["fl6"]) bad = bad " fl6 mean speed " m
    m = speed["city_bus"] / count["city_bus"]
    if ((m - 30)^2 > 16 * 5.1^2 / count["city_bus"]) bad = bad " bus mean speed " m
    if (bad) { print bad; exit 1 }
  }' "$work/draw/passages.csv" || fail "the draw does not follow the population"
grep -q ',none,B,[123],[a-z_0-9]*_none_B[123]$' "$work/draw/passages.csv" ||
  fail "no rough passage without a bump"
traffic "$work/draw.json" --out "$work/again" --passages 4000 --draw-only >/dev/null
cmp -s "$work/draw/passages.csv" "$work/again/passages.csv" || fail "the same seed drew other passages"
traffic "$work/draw.json" --out "$work/other" --passages 4000 --seed 8 --draw-only >/dev/null
! cmp -s "$work/draw/passages.csv" "$work/other/passages.csv" || fail "another seed drew the same passages"

# A tiny population to its report.
cat >"$work/tiny.json" <<'JSON'
{"road": {"bump": "trapezoid:height=0.054,length=1.7,ramp=0.4,at=3", "receivers_x": 3.85},
 "receivers": {"line": {"x": 3.85, "distances": [2, 4]}},
 "soil": {"fmax": 12, "radius": 25},
 "traffic": {"passages": 6, "seed": 5,
  "vehicles": [
    {"vehicle": "fl6", "share": 0.5, "speed_kmh": {"min": 28, "max": 32}},
    {"vehicle": "passenger_car", "share": 0.5, "speed_kmh": {"min": 28, "max": 32}}],
  "roughness": [{"class": "B", "seeds": [1]}], "rough_from": 1, "rough_length": 4,
  "day": {"passages": 100}, "night": {"passages": 10}}}
JSON
traffic "$work/tiny.json" --out "$work/tiny" >/dev/null
out=$work/tiny
for f in passages.csv passage_ppv.csv percentiles.csv report.md ppv_exceedance.png transfer.tf; do
  [ -s "$out/$f" ] || fail "$f is missing or empty"
done
for s in "## PPV of the passages" "## Vibration dose" "## What governs"; do
  grep -q "$s" "$out/report.md" || fail "report.md has no '$s'"
done
# Each passage's PPV is its run's, from the run's own ppv.csv.
awk -F, 'FNR == 1 {file++; next}
  file == 1 {ppv[$5 "/" $6] = $8; next}
  {split(FILENAME, p, "/"); run = p[length(p) - 1]; want = 1e3 * $8
   if (!((run "/" $1) in ppv)) {print "no passage of", run; exit 1}
   if ((ppv[run "/" $1] - want)^2 > 1e-8) {print run, $1, ppv[run "/" $1], want; exit 1}
   ++checked}
  END {exit !(checked == 2 * (file - 1))}' \
  "$out/passage_ppv.csv" "$out"/soil/*/ppv.csv || fail "a passage's PPV is not its run's"
# The percentiles, again: linear between the sorted passages (h = p (n - 1)).
for k in 0 1; do
  mapfile -t sorted < <(awk -F, -v k=$k 'NR > 1 && $6 == k {print $8}' "$out/passage_ppv.csv" | sort -g)
  n=${#sorted[@]}
  [ "$n" -eq 6 ] || fail "receiver $k: $n passages, expected 6"
  for column in 3:0.50 4:0.90 5:0.95 6:0.99; do
    expected=$(printf '%s\n' "${sorted[@]}" | awk -v p="${column#*:}" -v n="$n" \
      '{v[NR - 1] = $1} END {h = p * (n - 1); i = int(h); print v[i] + (h - i) * (v[i + 1] - v[i])}')
    got=$(awk -F, -v k=$k -v c="${column%%:*}" 'NR > 1 && $1 == k {print $c}' "$out/percentiles.csv")
    awk -v a="$got" -v b="$expected" 'BEGIN {exit !((a - b)^2 < 1e-6)}' ||
      fail "receiver $k: the ${column#*:} percentile is $got, the passages give $expected"
  done
done
# A 7.5 t truck shakes the ground more than a 1.45 t car at the same speed and road.
awk -F, 'NR > 1 && $6 == 0 {if ($2 == "fl6") t = (t > $8 ? t : $8); else if (c == "" || $8 > c) c = $8}
  END {exit !(t > 2 * c)}' "$out/passage_ppv.csv" || fail "the truck's PPV is not above twice the car's"
# The same population again: its transfer functions reused.
traffic "$work/tiny.json" --out "$work/tiny" >/dev/null
grep -q '"reused": true' "$(ls -d "$out"/soil/*/ | head -1)run_record.json" ||
  fail "the same population did not reuse its transfer functions"

# Bad populations: refused by field, nothing written.
bad() {  # JSON of the traffic section, expected message
  printf '%s' '{"road": {"bump": "flat"}, "traffic": '"$1"'}' >"$work/bad.json"
  if traffic "$work/bad.json" --out "$work/bad" --draw-only 2>"$work/bad.err"; then
    fail "accepted: $1"
  fi
  grep -qF "$2" "$work/bad.err" || fail "for $1: expected '$2', got: $(cat "$work/bad.err")"
  [ ! -e "$work/bad" ] || fail "$1: something was written"
}
bad '{"vehicles": [{"vehicle": "fl6", "share": -1, "speed_kmh": {"min": 20, "max": 30}}]}' \
  'traffic.vehicles[0].share: must be positive'
bad '{"vehicles": [{"vehicle": "tank", "speed_kmh": {"min": 20, "max": 30}}]}' \
  "traffic.vehicles[0].vehicle: must be one of"
bad '{"vehicles": [{"vehicle": "fl6", "speed_kmh": {"min": 40, "max": 30}}]}' \
  'traffic.vehicles[0].speed_kmh.max: must be at least min'
bad '{"vehicles": [{"vehicle": "fl6", "speed_kmh": {"min": 20, "max": 30, "mean": 25}}]}' \
  'traffic.vehicles[0].speed_kmh.sd: missing'
bad '{"vehicles": [{"vehicle": "fl6", "speed_kmh": {"min": 20, "max": 30}}], "roughness": [{"class": "F"}]}' \
  'traffic.roughness[0].class: must be one of A, B, C, D, E or smooth'
bad '{"vehicles": []}' 'traffic.vehicles: must be a list of at least one'
bad '{"vehicles": [{"vehicle": "fl6", "speed_kmh": {"min": 20, "max": 30}}], "passages": 0}' \
  'traffic.passages: must be a whole number from 1'
printf '%s' '{"road": {"bump": "flat"}}' >"$work/none.json"
! traffic "$work/none.json" --out "$work/bad" 2>"$work/bad.err" || fail "a scenario without traffic ran"
grep -qF 'traffic: missing' "$work/bad.err" || fail "no traffic section: $(cat "$work/bad.err")"
echo "traffic population: passed"
