#!/usr/bin/env bash
# fl6-sim interrupted (SIGTERM, SIGINT) leaves its earlier outputs as they were and no
# temporaries; the temporaries of a run killed outright (SIGKILL) go with the next run.
# Usage: vehicle_signal_test.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: vehicle_signal_test.sh BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
sim=("$build/models/fl6-sim" --quiet --loads "$work/loads.csv" --out "$work/history.csv")
"${sim[@]}" --duration 0.5
earlier=$(md5sum "$work/loads.csv" "$work/history.csv")
for signal in TERM INT KILL; do
  "${sim[@]}" --duration 60 &
  pid=$!
  for _ in $(seq 100); do
    compgen -G "$work/loads.csv.tmp*" >/dev/null && break
    sleep 0.05
  done
  kill -s "$signal" "$pid" 2>/dev/null || fail "SIG$signal: the run ended before the signal"
  wait "$pid" 2>/dev/null || true
  [ "$(md5sum "$work/loads.csv" "$work/history.csv")" = "$earlier" ] ||
    fail "SIG$signal: the earlier outputs changed"
  if [ "$signal" != KILL ]; then
    ! compgen -G "$work/*.tmp*" >/dev/null || fail "SIG$signal: temporaries left: $(ls "$work")"
  else
    compgen -G "$work/*.tmp*" >/dev/null || fail "SIGKILL: expected temporaries to be left"
  fi
done
"${sim[@]}" --duration 0.4
! compgen -G "$work/*.tmp*" >/dev/null || fail "the next run left the killed one's temporaries"
echo "fl6-sim: outputs kept through SIGTERM and SIGINT; a killed run's temporaries swept"
