#!/usr/bin/env bash
# Every tool answers --help without side effects (no setup, no build, nothing written), and
# every program answers --version with Bumpwave's version.
# Usage: help_version_test.sh SOURCE_DIR BUILD_DIR VERSION
set -euo pipefail
source=${1:?usage: help_version_test.sh SOURCE_DIR BUILD_DIR VERSION}
build=$2 version=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A copy of the tools with a setup that would fail: --help must not reach it.
mkdir -p "$work/tree/tools"
cp "$source"/tools/{run,study,test,predict,traffic} "$work/tree/tools/"
printf '#!/bin/sh\necho "setup ran" >&2; exit 9\n' >"$work/tree/tools/setup"
chmod +x "$work/tree/tools/setup"
for tool in run study test predict traffic; do
  for flag in --help -h; do
    (cd "$work" && "$work/tree/tools/$tool" "$flag" >"$work/out" 2>"$work/err") ||
      fail "tools/$tool $flag: exit $? ($(cat "$work/err"))"
    grep -q "tools/$tool" "$work/out" || fail "tools/$tool $flag: no usage line"
  done
done
[ "$(ls -A "$work" | sort | tr '\n' ' ')" = "err out tree " ] || fail "--help wrote files"
[ ! -e "$work/tree/build" ] || fail "--help built"
for program in generator/mbsgen models/fl6-sim models/quarter_car-sim soil/soilfe \
  tools/report/prediction_report tools/plots/axle_loads tools/bumpwave/bumpwave; do
  "$build/$program" --version >"$work/out" || fail "$program --version: exit $?"
  grep -q "(Bumpwave $version)" "$work/out" || fail "$program --version: $(cat "$work/out")"
done
echo "help and version: answered by every tool and program"
