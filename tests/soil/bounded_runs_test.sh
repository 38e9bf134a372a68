#!/usr/bin/env bash
# Every run bounded: soilfe --check answers at once with exit 3 on runs it would refuse
# (absurd f_max, element size, radius), exit 0 on one it would run; SIGTERM ends soilfe
# during its set-up (before any stepping) with exit 143 and nothing written; a vehicle over a
# step higher than its tyres can roll over ends with the reason instead of crawling for hours.
# The `timeout`s only catch a hang; no wall time is asserted.
# Usage: bounded_runs_test.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: bounded_runs_test.sh BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
run() {  # RESOLUTION DOMAIN
  echo "{\"site\": {\"halfspace\": {\"cs\": 200, \"nu\": 0.3333333333333333, \"rho\": 1800, \"damping\": 0.02}},
  \"domain\": $2, \"resolution\": $1, \"time\": {\"duration\": 0.5},
  \"load\": {\"pulse\": {\"kind\": \"hann\", \"amplitude\": 1000, \"duration\": 0.01, \"x\": 0, \"y\": 0}},
  \"receivers\": {\"points\": [[4, 0]]}}"
}
check() {  # NAME EXPECTED_STATUS RESOLUTION DOMAIN
  run "$3" "$4" >"$work/$1.json"
  status=0
  timeout -s KILL 60 "$build/soil/soilfe" "$work/$1.json" --check >"$work/$1.out" 2>&1 || status=$?
  [ "$status" = "$2" ] || fail "$1: --check exited $status, expected $2: $(tail -2 "$work/$1.out")"
  [ "$2" = 0 ] || grep -q "TOO LARGE" "$work/$1.out" || fail "$1: no TOO LARGE in the check"
}
check "f_max 1e5" 3 '{"fmax": 1e5}' '{"radius": 32}'
check "element size 1e-4" 3 '{"fmax": 50, "element_size": 1e-4}' '{"radius": 32}'
check "radius 1e5" 3 '{"fmax": 50}' '{"radius": 1e5}'
check "a runnable one" 0 '{"fmax": 30}' '{"radius": 16}'

# SIGTERM in the set-up (the static solve and the stable step come before any stepping).
run '{"fmax": 50}' '{"radius": 32}' >"$work/setup.json"
"$build/soil/soilfe" "$work/setup.json" --out "$work/setup" --quiet >"$work/setup.log" 2>&1 &
pid=$!
for _ in $(seq 200); do
  grep -q "element size" "$work/setup.log" 2>/dev/null && break
  sleep 0.05
done
kill -TERM "$pid"
status=0
timeout -s KILL 30 tail --pid="$pid" -f /dev/null || fail "SIGTERM did not end soilfe"
wait "$pid" || status=$?
[ "$status" = 143 ] || fail "SIGTERM in the set-up: exit $status, expected 143: $(tail -1 "$work/setup.log")"
! compgen -G "$work/setup/*.csv" >/dev/null || fail "SIGTERM in the set-up: results written"

# A 0.5 m step under tyres of radius 0.48 m.
status=0
timeout -s KILL 120 "$build/models/fl6-sim" --speed-kmh 30 --bump step:height=0.5 \
  --loads "$work/loads.csv" --quiet 2>"$work/step.err" || status=$?
[ "$status" = 1 ] || fail "fl6-sim over a 0.5 m step: exit $status, expected 1"
grep -q "integration stalled at t = " "$work/step.err" || fail "no reason given: $(cat "$work/step.err")"
[ ! -e "$work/loads.csv" ] || fail "fl6-sim over a 0.5 m step wrote its load file"
echo "bounded: 4 checks answered, SIGTERM in the set-up honoured, the stalled vehicle run ended"
