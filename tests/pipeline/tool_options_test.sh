#!/usr/bin/env bash
# tools/predict and tools/study refuse bad options themselves, before any program runs: each
# case exits 2 with a message naming the option and its valid range, and writes nothing.
# Usage: tool_options_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
here=${1:?usage: tool_options_test.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: tool_options_test.sh SOURCE_DIR BUILD_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
echo '{"vehicle": "fl6", "soil": {"fmax": 40, "depth": 3}}' >"$work/unknown-field.json"
echo '{"soil": {"coarsening_depth": "deep"}}' >"$work/word.json"
# name|tool|arguments|expected message (a fixed string)
cases=(
  "speed nan|predict|--speed nan|--speed must be a number in (0, 250]"
  "speed negative|predict|--speed -30|--speed must be a number in (0, 250]"
  "bump 2 m high|predict|--height 2|--height must be a number in (0, 0.5]"
  "fmax zero|predict|--fmax 0|--fmax must be a number in (0, 200]"
  "radius a word|predict|--radius far|--radius must be a number in (0, 500]"
  "coarsening beyond R/2|predict|--coarsening-depth 20|--coarsening-depth must be a number in [0, R/2) m"
  "coarsening negative|predict|--coarsening-depth -1|--coarsening-depth must be a number in [0, R/2) m"
  "option without a value|predict|--speed|--speed needs a value"
  "unknown option|predict|--sped 30|unknown option --sped"
  "unknown vehicle|predict|--vehicle lorry|--vehicle must be one of"
  "scenario's unknown field|predict|$work/unknown-field.json|unknown-field.json: soil.depth: unknown field"
  "scenario's word for a number|predict|$work/word.json|soil.coarsening_depth: must be a number"
  "study: coarsening beyond R/2|study|--coarsening-depth 20 --speeds 30|--coarsening-depth must be a number in [0, R/2) m"
  "study: unknown shape|study|--shapes triangle --speeds 30|--shape must be trapezoid, halfsine, arc or cleat"
  "study: speed nan|study|--speeds nan|--speed must be a number in (0, 250]"
  "study: no jobs|study|--jobs 0|--jobs must be a whole number from 1"
)
for c in "${cases[@]}"; do
  IFS='|' read -r name tool arguments expected <<<"$c"
  read -ra args <<<"$arguments"
  status=0
  # --out before the options (a scenario file stays first), so a missing value stays missing.
  if [[ ${args[0]} == *.json ]]; then args=("${args[0]}" --build-dir "$build" --out "$work/out" "${args[@]:1}"); else
    args=(--build-dir "$build" --out "$work/out" "${args[@]}"); fi
  "$here/tools/$tool" "${args[@]}" >"$work/stdout" 2>"$work/stderr" || status=$?
  [ "$status" -eq 2 ] || fail "$name: exit $status, expected 2: $(cat "$work/stderr")"
  grep -qF -- "$expected" "$work/stderr" || fail "$name: expected '$expected', got: $(cat "$work/stderr")"
  [ ! -e "$work/out" ] && ! compgen -G "$work/out.*" >/dev/null || fail "$name: something was written"
done
echo "${#cases[@]} bad options refused by the tools themselves"
