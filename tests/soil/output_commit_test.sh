#!/usr/bin/env bash
# A run's outputs are one unit: soilfe interrupted (SIGTERM, SIGINT) leaves the earlier
# complete set as it was and no staging folder; killed outright (SIGKILL) it leaves a staging
# folder that the next run removes, the earlier set again intact until that run commits its own.
# Usage: output_commit_test.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: output_commit_test.sh BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
run_file() {  # AMPLITUDE DURATION
  cat <<JSON
{"site": {"halfspace": {"cs": 200, "nu": 0.3333333333333333, "rho": 1800, "damping": 0.02}},
 "domain": {"radius": 12}, "resolution": {"fmax": 30}, "time": {"duration": $2},
 "load": {"pulse": {"kind": "ricker", "amplitude": $1, "frequency": 10}},
 "receivers": {"line": {"distances": [2, 4]}}, "outputs": {"snapshots": 0.01}}
JSON
}
run_file 1000 0.1 >"$work/a.json"
run_file 2000 30 >"$work/long.json"
run_file 3000 0.1 >"$work/b.json"
"$build/soil/soilfe" "$work/a.json" --out "$work/out" --quiet >/dev/null
(cd "$work/out" && find . -type f | sort | xargs md5sum) >"$work/a.sums"

for signal in TERM INT KILL; do
  "$build/soil/soilfe" "$work/long.json" --out "$work/out" --quiet >/dev/null 2>"$work/err" &
  pid=$!
  # Until the run is stepping and writing snapshots into its staging folder.
  for _ in $(seq 100); do
    compgen -G "$work/out/.soilfe-staging-*/snapshots/surface_00003.vtu" >/dev/null && break
    sleep 0.1
  done
  kill -s "$signal" "$pid" 2>/dev/null || fail "SIG$signal: the run ended before the signal"
  status=0
  wait "$pid" 2>/dev/null || status=$?
  case $signal in
    TERM) [ "$status" = 143 ] || fail "SIGTERM: exit $status, expected 143" ;;
    INT) [ "$status" = 130 ] || fail "SIGINT: exit $status, expected 130" ;;
    KILL) [ "$status" = 137 ] || fail "SIGKILL: exit $status" ;;
  esac
  (cd "$work/out" && find . -type f -not -path './.soilfe-staging-*' | sort | xargs md5sum) |
    cmp -s - "$work/a.sums" || fail "SIG$signal: the earlier outputs changed"
  if [ "$signal" != KILL ]; then
    grep -q "interrupted (signal" "$work/err" || fail "SIG$signal: no message"
    ! compgen -G "$work/out/.soilfe-*" >/dev/null || fail "SIG$signal: staging folder left"
  else
    compgen -G "$work/out/.soilfe-staging-*" >/dev/null || fail "SIGKILL: expected a staging folder"
  fi
done
# The next run cleans up after the killed one and commits its own set whole.
"$build/soil/soilfe" "$work/b.json" --out "$work/out" --quiet >/dev/null
! compgen -G "$work/out/.soilfe-*" >/dev/null || fail "staging folder left after the next run"
! compgen -G "$work/out/*.tmp*" >/dev/null || fail "temporaries left"
old=$(awk '$2 == "./ppv.csv" { print $1 }' "$work/a.sums")
[ -n "$old" ] && [ "$(md5sum <"$work/out/ppv.csv" | cut -d' ' -f1)" != "$old" ] ||
  fail "the new run did not replace ppv.csv"
[ "$(ls "$work/out/snapshots" | wc -l)" -gt 5 ] || fail "snapshots missing"
echo "outputs: kept whole through SIGTERM, SIGINT and SIGKILL; the next run cleaned up"
